// `bulkshift rules list` and `bulkshift rules show ID` run as subprocesses.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

const std::string kExe = BULKSHIFT_EXE;
const std::string kSource = BULKSHIFT_SOURCE_DIR;

struct Outcome {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class Sandbox {
 public:
  Sandbox() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    m_dir = fs::temp_directory_path() /
            ("bulkshift_rules_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  ~Sandbox() { fs::remove_all(m_dir); }
  const fs::path& dir() const { return m_dir; }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(m_dir / name) << text;
    return name;
  }
  Outcome run(const std::vector<std::string>& args) const {
    const fs::path outFile = m_dir / ".stdout", errFile = m_dir / ".stderr";
    const pid_t pid = ::fork();
    if (pid == 0) {
      if (::chdir(m_dir.c_str()) != 0) ::_exit(127);
      const int o = ::open(outFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int e = ::open(errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(o, 1);
      ::dup2(e, 2);
      std::vector<char*> argv;
      argv.push_back(const_cast<char*>(kExe.c_str()));
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(kExe.c_str(), argv.data());
      ::_exit(127);
    }
    Outcome r;
    if (pid < 0) return r;
    int status = 0;
    const auto start = std::chrono::steady_clock::now();
    for (;;) {
      if (::waitpid(pid, &status, WNOHANG) == pid) break;
      if (std::chrono::steady_clock::now() - start > std::chrono::seconds(120)) ::kill(pid, SIGKILL);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(outFile);
    r.err = slurp(errFile);
    return r;
  }

 private:
  fs::path m_dir;
};

}  // namespace

TEST(ExeRules, ListShowsEveryRule) {
  Sandbox s;
  const Outcome r = s.run({"rules", "list"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* id : {"imsbc.5.3.3.trim_30_35", "is2008.a2.2.1.area_0_30", "grain.a7.heel", "solas.xii.14.hold_10pct",
                         "bulkshift.m1_residual"})
    EXPECT_NE(r.out.find(id), std::string::npos) << id;
  EXPECT_NE(r.out.find("32 rules in 5 rule sets"), std::string::npos) << r.out;
}

TEST(ExeRules, ShowOneAndUnknown) {
  Sandbox s;
  Outcome r = s.run({"rules", "show", "is2008.a2.2.4.gm0"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("2.2.4"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0.15"), std::string::npos) << r.out;
  r = s.run({"rules", "show", "no.such.rule"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no rule with the id \"no.such.rule\""), std::string::npos) << r.err;
  r = s.run({"rules", "frobnicate"});
  EXPECT_EQ(r.code, 2);
  r = s.run({"rules", "show"});
  EXPECT_EQ(r.code, 2);
}
