// useShortSpinWait: see thread_env.hpp.
#include "bulkshift/assess/thread_env.hpp"

#include <cstdlib>
#include <fstream>
#include <string>

#if defined(__linux__)
#include <time.h>
#include <unistd.h>
#endif

namespace bulkshift::assess {

int spinCountFor(double idleCpus, int cpus) {
  if (cpus >= 2 && idleCpus >= static_cast<double>(cpus) - 0.5) return 10000;
  return 1000;
}

namespace {
#if defined(BULKSHIFT_HAVE_OPENMP) && defined(__linux__)
// The first line of /proc/stat: idle (idle + iowait) and total jiffies over all processors.
bool readCpuTimes(unsigned long long& idle, unsigned long long& total) {
  std::ifstream f("/proc/stat");
  std::string tag;
  if (!(f >> tag) || tag != "cpu") return false;
  idle = 0;
  total = 0;
  unsigned long long v = 0;
  int k = 0;
  for (; k < 8 && (f >> v); ++k) {
    total += v;
    if (k == 3 || k == 4) idle += v;
  }
  return k >= 5;
}

// Idle processors over 100 ms, or -1 when it cannot be told.
double idleCpusNow(int cpus) {
  unsigned long long i0 = 0, t0 = 0, i1 = 0, t1 = 0;
  if (!readCpuTimes(i0, t0)) return -1.0;
  const timespec pause{0, 100'000'000};
  nanosleep(&pause, nullptr);
  if (!readCpuTimes(i1, t1) || t1 <= t0) return -1.0;
  return static_cast<double>(i1 - i0) / static_cast<double>(t1 - t0) * cpus;
}
#endif
}  // namespace

void useShortSpinWait(int argc, char** argv) {
#if defined(BULKSHIFT_HAVE_OPENMP) && defined(__linux__)
  if (argc < 1 || argv == nullptr || argv[argc] != nullptr) return;
  if (std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr) return;
  // The program's own file (not the /proc/self/exe link, whose name "exe" would become the
  // process name in ps and top).
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0 || n >= static_cast<ssize_t>(sizeof self - 1)) return;
  self[n] = '\0';
  const long online = sysconf(_SC_NPROCESSORS_ONLN);
  const int cpus = online > 0 ? static_cast<int>(online) : 1;
  const std::string spin = std::to_string(spinCountFor(idleCpusNow(cpus), cpus));
  if (setenv("GOMP_SPINCOUNT", spin.c_str(), 0) != 0) return;
  execv(self, argv);
  // Only reached when the re-execution failed: carry on with the waiting libgomp chose
  // (GOMP_SPINCOUNT is now set, so a child process would get it).
#else
  (void)argc;
  (void)argv;
#endif
}

}  // namespace bulkshift::assess
