// Interruption and resume of `bulkshift tilt` and `bulkshift roll` (issue 7; docs/robustness.md,
// "Interruption and resume"), as subprocesses:
//   - a run interrupted (SIGINT or SIGTERM, raised at a reproducible progress report through
//     the BULKSHIFT_TEST_SIGNAL_AT hook, or sent by this test from outside) exits 130 with
//     DIR/resume.bin and the finished results; `--resume` continues it and every output is
//     byte for byte the uninterrupted run's (result.json up to its wall_seconds fields),
//     also when interrupted twice and when resumed with another thread count;
//   - a checkpoint of another case, of the other command, or altered, is refused (exit 2,
//     the file named);
//   - kill -9 at many moments around the cancel-time writes leaves only files that are
//     complete (JSON that parses, CSV with whole rows, SVG with its end tag, a checkpoint
//     whose checksum holds) or temporary files (*.tmp.<pid>) that nothing reads; resuming
//     from whatever is left ends identical to the uninterrupted run.
#include <gtest/gtest.h>

#include "exe_util.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

using exe::kExe;
using exe::kSource;
using exe::Outcome;
using exe::slurp;
using Env = std::vector<std::pair<std::string, std::string>>;

/// Runs `bulkshift ARGS` in `dir` with extra environment variables; `tick(pid, seconds)` is
/// called about every millisecond while it runs (to send signals).
Outcome runWith(const fs::path& dir, const std::vector<std::string>& args, const Env& env = {},
                const std::function<void(pid_t, double)>& tick = {}, double timeout = 300.0) {
  std::vector<std::string> argv{kExe};
  argv.insert(argv.end(), args.begin(), args.end());
  exe::RunOptions opt;
  opt.env = env;
  opt.tick = tick;
  opt.timeout = timeout;
  opt.pollMilliseconds = 1;
  return exe::runProgram(dir, argv, opt);
}

/// The JSON with every "wall_seconds" removed (the only fields that differ between runs).
nlohmann::json withoutWallTime(nlohmann::json j) {
  if (j.is_object()) j.erase("wall_seconds");
  if (j.is_structured())
    for (auto it = j.begin(); it != j.end(); ++it) *it = withoutWallTime(*it);
  return j;
}

/// Every output file of a folder (not the checkpoint, not hidden files), name -> bytes;
/// result.json without its wall times.
std::map<std::string, std::string> outputs(const fs::path& d) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(d)) {
    if (!e.is_regular_file()) continue;
    const std::string name = fs::relative(e.path(), d).string();
    if (name == "resume.bin" || name[0] == '.') continue;
    std::string bytes = slurp(e.path());
    if (name == "result.json") bytes = withoutWallTime(nlohmann::json::parse(bytes)).dump(1);
    m[name] = bytes;
  }
  return m;
}

void expectSameOutputs(const fs::path& ref, const fs::path& got) {
  const auto a = outputs(ref), b = outputs(got);
  std::vector<std::string> na, nb;
  for (const auto& [k, v] : a) na.push_back(k);
  for (const auto& [k, v] : b) nb.push_back(k);
  EXPECT_EQ(na, nb) << "the same files";
  for (const auto& [k, v] : a) {
    const auto it = b.find(k);
    if (it == b.end()) continue;
    EXPECT_TRUE(it->second == v) << got / k << " differs from " << ref / k << " (" << v.size() << " and "
                                 << it->second.size() << " bytes)";
  }
  EXPECT_FALSE(fs::exists(got / "resume.bin")) << "a completed run removes its checkpoint";
}

std::uint64_t fnv(const std::string& s, std::size_t n) {
  std::uint64_t h = 1469598103934665603ULL;
  for (std::size_t k = 0; k < n; ++k) {
    h ^= static_cast<unsigned char>(s[k]);
    h *= 1099511628211ULL;
  }
  return h;
}

bool endsWith(const std::string& s, const std::string& t) {
  return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

/// Every file in `d` is complete or a temporary file; returns the number of temporary
/// files. `what` labels the failures.
int checkNothingLooksCompleteThatIsNot(const fs::path& d, const std::string& what) {
  int temps = 0;
  if (!fs::exists(d)) return 0;
  nlohmann::json result;
  for (const auto& e : fs::recursive_directory_iterator(d)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    const std::string bytes = slurp(e.path());
    if (name.find(".tmp.") != std::string::npos) {  // core::writeFileAtomic's temporary: nothing reads it
      ++temps;
      continue;
    }
    if (endsWith(name, ".json")) {
      nlohmann::json j;
      EXPECT_NO_THROW(j = nlohmann::json::parse(bytes)) << what << ": " << name << " does not parse";
      if (name == "result.json") result = j;
    } else if (endsWith(name, ".csv")) {
      EXPECT_FALSE(bytes.empty()) << what << ": " << name;
      if (bytes.empty()) continue;
      EXPECT_EQ(bytes.back(), '\n') << what << ": " << name << " ends in the middle of a row";
      std::istringstream in(bytes);
      std::string line;
      std::getline(in, line);
      const auto cols = std::count(line.begin(), line.end(), ',');
      while (std::getline(in, line)) EXPECT_EQ(std::count(line.begin(), line.end(), ','), cols) << what << ": " << name;
    } else if (endsWith(name, ".svg")) {
      EXPECT_TRUE(endsWith(bytes, "</svg>\n") || endsWith(bytes, "</svg>")) << what << ": " << name << " is cut";
    } else if (name == "resume.bin") {
      EXPECT_GE(bytes.size(), 24u) << what;
      if (bytes.size() < 24) continue;
      EXPECT_EQ(bytes.substr(0, 16), "BULKSHIFT-RESUME") << what;
      std::uint64_t stored = 0;
      std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
      EXPECT_EQ(stored, fnv(bytes, bytes.size() - 8)) << what << ": resume.bin checksum";
    } else {
      ADD_FAILURE() << what << ": unexpected file " << name;
    }
  }
  // A result that says it is complete has every seed's curves beside it.
  if (result.is_object() && result.value("complete", false) && result.contains("seeds"))
    for (const auto& s : result["seeds"]) {
      const std::string seed = std::to_string(s["seed"].get<long long>());
      EXPECT_TRUE(fs::exists(d / (std::string("curves_seed") + seed + ".csv"))) << what << ": seed " << seed;
      EXPECT_TRUE(fs::exists(d / (std::string("profile_seed") + seed + ".csv"))) << what << ": seed " << seed;
    }
  return temps;
}

class Sandbox : public exe::Sandbox {
 public:
  Sandbox() : exe::Sandbox("resume") {}
  Outcome run(const std::vector<std::string>& args, const Env& env = {},
              const std::function<void(pid_t, double)>& tick = {}) const {
    return runWith(dir(), args, env, tick);
  }
};

const std::string kQuick = kSource + "/examples/quick-tilt.json";

/// The quick tilting box filled half way (15 mm, about 150 grains: 2.5x faster than the full
/// box, what is tested is the same) tilted to 5 deg (step and relax, 0.5 deg steps), two
/// seeds, one after the other (one thread), about 1 s each here.
const char* kHalfFill = "/fill/height_m=0.015";
std::vector<std::string> tiltArgs(const std::string& out, std::vector<std::string> extra = {},
                                  const std::string& threads = "1") {
  std::vector<std::string> a{"tilt",  kQuick,    "--seeds", "2",   "--threads", threads, "--set", "/tilt/max_angle_deg=5",
                             "--set", kHalfFill, "--out",   out};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

Env signalAt(const std::string& stage, const char* sig = "INT") {
  return {{"BULKSHIFT_TEST_SIGNAL_AT", stage}, {"BULKSHIFT_TEST_SIGNAL", sig}};
}

/// The seed's barge with a 0.12 x 0.08 m hold (tests/fixtures/tiny-hold-barge.json, shared with
/// the other roll tests and the soak run).
const std::string kTinyVessel = exe::slurp(exe::kSource + "/tests/fixtures/tiny-hold-barge.json");
const char* kTinyCase = R"({
  "schema": "bulkshift.roll/1",
  "vessel": "vessel.json",
  "cargo": {"mode": "granular"},
  "solver": {"threads": 1},
  "material": {"youngs_modulus_pa": 1e6, "restitution": 0.5, "friction": 0.5},
  "particles": {"size": {"d_min_m": 0.0045, "d_max_m": 0.0055}},
  "fill": {"height_m": 0.03, "seed": 2},
  "wave": {"omega_rad_per_s": 4.0, "amplitude_m": 0.01},
  "roll": {"duration_s": 1.0, "sample_interval_s": 0.005}
})";

std::vector<std::string> rollArgs(const std::string& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> a{"roll", "case.json", "--out", out};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

}  // namespace

TEST(ExeResume, TiltInterruptedAndResumedIsBitIdentical) {
  Sandbox s;
  const Outcome ref = s.run(tiltArgs("ref"));
  ASSERT_EQ(ref.code, 0) << ref.err;
  std::printf("uninterrupted: %.1f s\n", ref.seconds);
  EXPECT_FALSE(fs::exists(s.dir() / "ref/resume.bin"));

  // SIGINT at seed 2's 2 deg step: seed 1 is finished and written, seed 2 checkpointed.
  const Outcome a = s.run(tiltArgs("a"), signalAt("seed 2/2 step 2.00 deg"));
  ASSERT_EQ(a.code, 130) << a.err;
  EXPECT_NE(a.err.find("resume.bin: run the same command with --resume to continue"), std::string::npos) << a.err;
  ASSERT_TRUE(fs::exists(s.dir() / "a/resume.bin"));
  {
    const auto j = nlohmann::json::parse(slurp(s.dir() / "a/result.json"));
    EXPECT_FALSE(j["complete"].get<bool>());
    EXPECT_EQ(j["seeds"].size(), 1u);
    EXPECT_EQ(slurp(s.dir() / "a/curves_seed1.csv"), slurp(s.dir() / "ref/curves_seed1.csv"));
  }
  // Refused: another case (a --set edit), an altered file, a missing one. The checkpoint stays.
  {
    const Outcome other = s.run(tiltArgs("a", {"--resume", "--set", "/material/friction=0.45"}));
    EXPECT_EQ(other.code, 2) << other.err;
    EXPECT_NE(other.err.find("bulkshift: error: a/resume.bin: the checkpoint is of a different case"), std::string::npos)
        << other.err;
    const Outcome seeds = s.run(tiltArgs("a", {"--resume", "--protocol", "continuous"}));
    EXPECT_EQ(seeds.code, 2) << seeds.err;
    EXPECT_NE(seeds.err.find("different case"), std::string::npos) << seeds.err;
    fs::create_directories(s.dir() / "bad");
    std::string bytes = slurp(s.dir() / "a/resume.bin");
    bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x10);
    std::ofstream(s.dir() / "bad/resume.bin", std::ios::binary) << bytes;
    const Outcome bad = s.run(tiltArgs("bad", {"--resume"}));
    EXPECT_EQ(bad.code, 2) << bad.err;
    EXPECT_NE(bad.err.find("bad/resume.bin: resume checkpoint checksum mismatch"), std::string::npos) << bad.err;
    std::ofstream(s.dir() / "bad/resume.bin", std::ios::binary) << bytes.substr(0, bytes.size() / 3);
    const Outcome cut = s.run(tiltArgs("bad", {"--resume"}));
    EXPECT_EQ(cut.code, 2) << cut.err;
    EXPECT_NE(cut.err.find("bad/resume.bin: "), std::string::npos) << cut.err;
    const Outcome none = s.run(tiltArgs("none", {"--resume"}));
    EXPECT_EQ(none.code, 2) << none.err;
    EXPECT_NE(none.err.find("none/resume.bin: cannot open the resume checkpoint"), std::string::npos) << none.err;
  }
  // Resumed and interrupted again (SIGTERM this time), then resumed to the end.
  const Outcome a2 = s.run(tiltArgs("a", {"--resume"}), signalAt("seed 2/2 step 3.50 deg", "TERM"));
  ASSERT_EQ(a2.code, 130) << a2.err;
  const Outcome a3 = s.run(tiltArgs("a", {"--resume"}));
  ASSERT_EQ(a3.code, 0) << a3.err;
  expectSameOutputs(s.dir() / "ref", s.dir() / "a");
  EXPECT_EQ(a3.out.substr(0, a3.out.find("seed 1:")), ref.out.substr(0, ref.out.find("seed 1:"))) << "the same table";

  // Both seeds side by side (2 threads) interrupted in seed 1 (seed 2 wherever it is), resumed
  // with 1 thread: still the same bits.
  const Outcome b = s.run(tiltArgs("b", {}, "2"), signalAt("seed 1/2 step 2.50 deg"));
  ASSERT_EQ(b.code, 130) << b.err;
  const Outcome b2 = s.run(tiltArgs("b", {"--resume"}));
  ASSERT_EQ(b2.code, 0) << b2.err;
  expectSameOutputs(s.dir() / "ref", s.dir() / "b");

  // A real signal from outside: SIGTERM once seed 1 has passed 1.5 deg (the progress line).
  bool sent = false;
  const Outcome c = s.run(tiltArgs("c"), {}, [&](pid_t pid, double) {
    if (!sent && slurp(s.dir() / ".stderr").find("seed 1/2 step 1.50 deg") != std::string::npos) {
      ::kill(pid, SIGTERM);
      sent = true;
    }
  });
  ASSERT_TRUE(sent);
  ASSERT_EQ(c.code, 130) << c.err;
  ASSERT_TRUE(fs::exists(s.dir() / "c/resume.bin"));
  const Outcome c2 = s.run(tiltArgs("c", {"--resume"}));
  ASSERT_EQ(c2.code, 0) << c2.err;
  expectSameOutputs(s.dir() / "ref", s.dir() / "c");
}

// Cancelled before any seed finished, a tilt has nothing of its own to write; a result.json
// already in the folder is an earlier run's (here one that says "complete": true) and is
// removed, with a warning, so that the folder does not hold another run's finished result
// beside this run's checkpoint (before 2026-12-24 it stayed). The resumed run ends as an
// uninterrupted one.
TEST(ExeResume, TiltCancelledBeforeAnySeedFinishedLeavesNoEarlierResult) {
  Sandbox s;
  fs::create_directories(s.dir() / "a");
  std::ofstream(s.dir() / "a/result.json") << R"({"complete": true, "seeds": []})";
  const Outcome a = s.run(tiltArgs("a"), signalAt("seed 1/2 step 2.00 deg"));
  ASSERT_EQ(a.code, 130) << a.err;
  EXPECT_FALSE(fs::exists(s.dir() / "a/result.json"));
  EXPECT_NE(a.err.find("result.json: removed, an earlier run's (this run was cancelled before any seed finished)"),
            std::string::npos)
      << a.err;
  ASSERT_TRUE(fs::exists(s.dir() / "a/resume.bin"));
  const Outcome again = s.run(tiltArgs("a", {"--resume"}));
  ASSERT_EQ(again.code, 0) << again.err;
  const auto j = nlohmann::json::parse(slurp(s.dir() / "a/result.json"));
  EXPECT_TRUE(j["complete"].get<bool>());
  EXPECT_EQ(j["seeds"].size(), 2u);
}

TEST(ExeResume, TiltContinuousProtocolResumesBitIdentical) {
  // The constant-rate protocol keeps its own counters (the next sample, the steps since the
  // tilt began): 8 deg/s to 2 deg, one seed, SIGINT at the 1 deg sample.
  Sandbox s;
  const std::vector<std::string> extra{"--protocol", "continuous", "--rate", "8", "--set", "/tilt/max_angle_deg=2"};
  auto args = [&](const std::string& out, std::vector<std::string> more = {}) {
    std::vector<std::string> a{"tilt", kQuick, "--seeds", "1", "--threads", "1", "--set", kHalfFill, "--out", out};
    a.insert(a.end(), extra.begin(), extra.end());
    a.insert(a.end(), more.begin(), more.end());
    return a;
  };
  const Outcome ref = s.run(args("ref"));
  ASSERT_EQ(ref.code, 0) << ref.err;
  const Outcome a = s.run(args("a"), signalAt("seed 1/1 tilt 1.00 deg"));
  ASSERT_EQ(a.code, 130) << a.err;
  ASSERT_TRUE(fs::exists(s.dir() / "a/resume.bin"));
  const Outcome a2 = s.run(args("a", {"--resume"}));
  ASSERT_EQ(a2.code, 0) << a2.err;
  expectSameOutputs(s.dir() / "ref", s.dir() / "a");
}

TEST(ExeResume, RollInterruptedAndResumedIsBitIdentical) {
  Sandbox s;
  s.write("vessel.json", kTinyVessel);
  s.write("case.json", kTinyCase);
  const Outcome ref = s.run(rollArgs("ref"));
  ASSERT_EQ(ref.code, 0) << ref.err;
  std::printf("uninterrupted: %.1f s\n", ref.seconds);

  // SIGTERM at the 2nd progress report of the roll, SIGINT at the 4th after resuming, then to the end.
  const Outcome a = s.run(rollArgs("a"), signalAt("roll (granular)#2", "TERM"));
  ASSERT_EQ(a.code, 130) << a.err;
  ASSERT_TRUE(fs::exists(s.dir() / "a/resume.bin")) << a.err;
  EXPECT_FALSE(fs::exists(s.dir() / "a/result.json"));
  EXPECT_NE(a.err.find("run the same command with --resume"), std::string::npos) << a.err;
  // Refused: another case, and the checkpoint of the other command.
  const Outcome other = s.run(rollArgs("a", {"--resume", "--amplitude", "0.02"}));
  EXPECT_EQ(other.code, 2) << other.err;
  EXPECT_NE(other.err.find("a/resume.bin: the checkpoint is of a different case"), std::string::npos) << other.err;
  // ... and the same case document with its vessel file edited: the fingerprint covers the
  // files the case names (before 2026-12-24 the new vessel was run from the old state).
  {
    std::string edited = kTinyVessel;
    const std::string from = "\"hull_mass_kg\": 37.4";
    ASSERT_NE(edited.find(from), std::string::npos);
    edited.replace(edited.find(from), from.size(), "\"hull_mass_kg\": 38.4");
    s.write("vessel.json", edited);
    const Outcome changed = s.run(rollArgs("a", {"--resume"}));
    EXPECT_EQ(changed.code, 2) << changed.err;
    EXPECT_NE(changed.err.find("a/resume.bin: the checkpoint is of a different case"), std::string::npos) << changed.err;
    s.write("vessel.json", kTinyVessel);
  }
  const Outcome tilt = s.run({"tilt", kQuick, "--out", "a", "--resume"});
  EXPECT_EQ(tilt.code, 2) << tilt.err;
  EXPECT_NE(tilt.err.find("a/resume.bin: this is a checkpoint of `bulkshift roll`"), std::string::npos) << tilt.err;

  const Outcome a2 = s.run(rollArgs("a", {"--resume", "--threads", "2"}), signalAt("roll (granular)#4"));
  ASSERT_EQ(a2.code, 130) << a2.err;
  const Outcome a3 = s.run(rollArgs("a", {"--resume"}));
  ASSERT_EQ(a3.code, 0) << a3.err;
  expectSameOutputs(s.dir() / "ref", s.dir() / "a");

  // Periodic checkpoints: killed outright (SIGKILL, nothing to catch) once the run has
  // written one (every 0.05 s of wall time here; without them a kill -9 leaves nothing to
  // resume from), then resumed to the end: the same bits.
  {
    bool killed = false;
    const Outcome k = s.run(rollArgs("k", {"--checkpoint-interval", "0.05"}), {}, [&](pid_t pid, double) {
      if (!killed && fs::exists(s.dir() / "k/resume.bin")) {
        ::kill(pid, SIGKILL);
        killed = true;
      }
    });
    ASSERT_TRUE(killed) << k.err;
    EXPECT_FALSE(fs::exists(s.dir() / "k/result.json")) << "killed before the end";
    ASSERT_TRUE(fs::exists(s.dir() / "k/resume.bin"));
    const Outcome k2 = s.run(rollArgs("k", {"--resume"}));
    ASSERT_EQ(k2.code, 0) << k2.err;
    expectSameOutputs(s.dir() / "ref", s.dir() / "k");
  }

  // A real SIGINT from outside once the roll is under way.
  bool sent = false;
  const Outcome c = s.run(rollArgs("c"), {}, [&](pid_t pid, double) {
    if (!sent && slurp(s.dir() / ".stderr").find("roll (granular)") != std::string::npos) {
      ::kill(pid, SIGINT);
      sent = true;
    }
  });
  ASSERT_TRUE(sent);
  if (c.code == 130) {
    ASSERT_TRUE(fs::exists(s.dir() / "c/resume.bin")) << c.err;
    const Outcome c2 = s.run(rollArgs("c", {"--resume"}));
    ASSERT_EQ(c2.code, 0) << c2.err;
  } else {
    ASSERT_EQ(c.code, 0) << c.err;  // it had finished before the signal came
  }
  expectSameOutputs(s.dir() / "ref", s.dir() / "c");
}

// A roll with a trial step (docs/roll.md, "A trial step") interrupted in each of its phases. The
// signal is raised at a progress report (every 0.05 s of the roll at this sample interval; the
// trial's are labelled "roll (granular, trial step)") and the run stops at the next one:
// signalled at the trial's 1st report, the run stops at 0.1 s, inside the trial, which would
// stop later (the reference's stopped_at_s is checked to be past 0.1 s); resumed and signalled
// at the 1st report of the run at the solver's step, it stops in that run; then to the end. The
// outputs are the uninterrupted run's.
TEST(ExeResume, RollWithATrialStepResumesBitIdenticalInEitherPhase) {
  Sandbox s;
  s.write("vessel.json", kTinyVessel);
  s.write("case.json", kTinyCase);
  const std::vector<std::string> trial{"--set", "/roll/trial_step={\"impact_speed_m_s\": 0.005}"};
  auto more = [&](std::vector<std::string> v) {
    v.insert(v.end(), trial.begin(), trial.end());
    return v;
  };
  const Outcome ref = s.run(rollArgs("ref", trial));
  ASSERT_EQ(ref.code, 0) << ref.err;
  const auto j = nlohmann::json::parse(slurp(s.dir() / "ref/result.json"));
  ASSERT_TRUE(j["trial_step"].is_object());
  ASSERT_FALSE(j["trial_step"]["kept"].get<bool>());
  ASSERT_GT(j["trial_step"]["stopped_at_s"].get<double>(), 0.1) << "the first signal falls inside the trial";

  const Outcome a = s.run(rollArgs("a", trial), signalAt("roll (granular, trial step)#1"));
  ASSERT_EQ(a.code, 130) << a.err;
  ASSERT_TRUE(fs::exists(s.dir() / "a/resume.bin"));
  EXPECT_EQ(a.err.find("trial step stopped"), std::string::npos) << "interrupted inside the trial: " << a.err;
  const Outcome a2 = s.run(rollArgs("a", more({"--resume"})), signalAt("roll (granular)#1", "TERM"));
  ASSERT_EQ(a2.code, 130) << a2.err;
  EXPECT_NE(a2.err.find("trial step stopped"), std::string::npos) << "interrupted after the trial: " << a2.err;
  const Outcome a3 = s.run(rollArgs("a", more({"--resume"})));
  ASSERT_EQ(a3.code, 0) << a3.err;
  EXPECT_EQ(a3.err.find("trial step stopped"), std::string::npos) << a3.err;
  expectSameOutputs(s.dir() / "ref", s.dir() / "a");
}

// A roll interrupted among its critical-amplitude runs (M3), after a trial step that was kept
// (0.1 m/s on the tiny hold, as in ExeRoll's kept trial). The checkpoint of that phase holds
// the finished main series and the bisection runs done; the resumed run must also know that
// the trial was kept, the steps it ran and its step (for fastest_contact_steps). Before
// 2026-12-24 it read the trial back as not kept with 0 steps and took the solver's step:
// result.json differed. SIGINT at the 1st bisection run's report, so the run stops at the
// 2nd; then to the end. Bisection runs of 0.3 s from rest between 0.05 and 0.4 m.
TEST(ExeResume, RollResumedAmongItsCriticalAmplitudeRunsIsBitIdentical) {
  Sandbox s;
  s.write("vessel.json", kTinyVessel);
  s.write("case.json", kTinyCase);
  const std::vector<std::string> extra{
      "--set", "/roll/trial_step={\"impact_speed_m_s\": 0.1}",
      "--set",
      "+/margins/critical_amplitude={\"enabled\": true, \"a_min_m\": 0.05, \"a_max_m\": 0.4, \"scan_points\": 3, "
      "\"tolerance_m\": 0.1, \"duration_s\": 0.3}"};
  auto more = [&](std::vector<std::string> v) {
    v.insert(v.end(), extra.begin(), extra.end());
    return v;
  };
  const Outcome ref = s.run(rollArgs("ref", extra));
  ASSERT_EQ(ref.code, 0) << ref.err;
  const auto j = nlohmann::json::parse(slurp(s.dir() / "ref/result.json"));
  ASSERT_TRUE(j["trial_step"].is_object());
  ASSERT_TRUE(j["trial_step"]["kept"].get<bool>()) << "the trial is kept";
  ASSERT_GT(j["trial_step"]["steps"].get<std::uint64_t>(), 0u);
  ASSERT_GE(j["m3_critical_amplitude"]["runs"].get<int>(), 3) << j["m3_critical_amplitude"].dump();

  const Outcome a = s.run(rollArgs("a", extra), signalAt("critical amplitude#1"));
  ASSERT_EQ(a.code, 130) << a.err;
  ASSERT_TRUE(fs::exists(s.dir() / "a/resume.bin"));
  const Outcome a2 = s.run(rollArgs("a", more({"--resume"})));
  ASSERT_EQ(a2.code, 0) << a2.err;
  expectSameOutputs(s.dir() / "ref", s.dir() / "a");
}

TEST(ExeResume, PrescribedRollResumesBitIdentical) {
  // The prescribed roll (roll.prescribed) keeps no hull state of its own: the hold's angle,
  // rate and acceleration come from the law at the checkpoint's time. 8 deg with a ramp of
  // 0.3 s, then growing 4 deg per period, over the 1 s of the tiny case; SIGTERM at the 12th
  // progress report (one per 0.05 s simulated: t = 0.6 s, in the growth) of a run on 2
  // threads, resumed on 1 (result.json records the threads of the run that finished it).
  Sandbox s;
  s.write("vessel.json", kTinyVessel);
  s.write("case.json", kTinyCase);
  auto law = [](const char* growth) {
    return std::vector<std::string>{"--prescribed-roll", "8", "--growth", growth, "--set", "+/roll/prescribed/ramp_s=0.3"};
  };
  const std::vector<std::string> driven = law("4");
  const Outcome ref = s.run(rollArgs("ref", driven));
  ASSERT_EQ(ref.code, 0) << ref.err;
  std::printf("uninterrupted: %.1f s\n", ref.seconds);
  // 1 s at 4 rad/s crosses upright once (t = 0.785 s); a half-cycle runs from one crossing to
  // the next, so there is none to judge.
  EXPECT_NE(ref.out.find("cargo flow: not judged (the run holds no complete half-cycle of the roll)"), std::string::npos)
      << ref.out;
  auto more = [&](std::vector<std::string> extra) {
    auto a = driven;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const Outcome a = s.run(rollArgs("a", more({"--threads", "2"})), signalAt("roll (prescribed)#12", "TERM"));
  ASSERT_EQ(a.code, 130) << a.err;
  ASSERT_TRUE(fs::exists(s.dir() / "a/resume.bin")) << a.err;
  EXPECT_FALSE(fs::exists(s.dir() / "a/result.json"));
  // Refused: the same case solving eq. (2) instead, and another growth.
  const Outcome coupled = s.run(rollArgs("a", {"--resume"}));
  EXPECT_EQ(coupled.code, 2) << coupled.err;
  EXPECT_NE(coupled.err.find("a/resume.bin: the checkpoint is of a different case"), std::string::npos) << coupled.err;
  auto other = law("3");
  other.push_back("--resume");
  const Outcome growth = s.run(rollArgs("a", other));
  EXPECT_EQ(growth.code, 2) << growth.err;
  EXPECT_NE(growth.err.find("different case"), std::string::npos) << growth.err;
  const Outcome a2 = s.run(rollArgs("a", more({"--resume"})));
  ASSERT_EQ(a2.code, 0) << a2.err;
  expectSameOutputs(s.dir() / "ref", s.dir() / "a");
  const auto j = nlohmann::json::parse(slurp(s.dir() / "a/result.json"));
  EXPECT_EQ(j["motion"], "prescribed");
  EXPECT_TRUE(j["capsized"].is_null());
}

TEST(ExeResume, KillDashNineNeverLeavesAResultThatLooksComplete) {
  Sandbox s;
  s.write("vessel.json", kTinyVessel);
  s.write("case.json", kTinyCase);
  // The references, and SIGKILL at a spread of moments after the SIGINT (raised at a fixed
  // point), i.e. before, during and after the cancel-time writes of the checkpoint and of the
  // finished seeds' files; then SIGKILL around the final writes of a resumed run.
  const std::vector<std::string> extra{"--set", "/tilt/max_angle_deg=3"};
  const Outcome tref = s.run(tiltArgs("tref", extra));
  ASSERT_EQ(tref.code, 0) << tref.err;
  const Outcome rref = s.run(rollArgs("rref"));
  ASSERT_EQ(rref.code, 0) << rref.err;
  int temps = 0, checkpoints = 0, partials = 0, resumed = 0;
  const std::vector<double> delays{0.0, 0.01, 0.05};
  for (std::size_t k = 0; k < delays.size(); ++k) {
    for (const bool tilt : {true, false}) {
      if (!tilt && k == 2) continue;  // the roll's cancel writes one file: fewer moments
      std::string out = tilt ? "t" : "r";
      out += std::to_string(k);
      const auto args = tilt ? tiltArgs(out, extra) : rollArgs(out);
      double stopAt = -1.0;
      const Outcome r = s.run(args, signalAt(tilt ? "seed 2/2 step 1.50 deg" : "roll (granular)#2"), [&](pid_t pid, double t) {
        if (stopAt < 0.0 && slurp(s.dir() / ".stderr").find("stopping after the current step") != std::string::npos) stopAt = t;
        if (stopAt >= 0.0 && t >= stopAt + delays[k]) ::kill(pid, SIGKILL);
      });
      std::ostringstream label;
      label << out << " (SIGKILL " << delays[k] * 1e3 << " ms after the SIGINT, exit " << r.code << ")";
      const std::string what = label.str();
      temps += checkNothingLooksCompleteThatIsNot(s.dir() / out, what);
      if (fs::exists(s.dir() / out / "resume.bin")) ++checkpoints;
      if (fs::exists(s.dir() / out / "result.json")) ++partials;
      // Whatever is left: --resume continues from a checkpoint that is there, or says there is none.
      const Outcome again = s.run(tilt ? tiltArgs(out, {"--resume", "--set", "/tilt/max_angle_deg=3"}) : rollArgs(out, {"--resume"}));
      if (fs::exists(s.dir() / out / "resume.bin") || again.code == 0) {
        ASSERT_EQ(again.code, 0) << what << ": " << again.err;
        ++resumed;
        // The resumed run removed the temporary files the killed one left.
        for (const auto& e : fs::directory_iterator(s.dir() / out))
          EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << what << ": " << e.path();
        expectSameOutputs(s.dir() / (tilt ? "tref" : "rref"), s.dir() / out);
      } else {
        EXPECT_EQ(again.code, 2) << what << ": " << again.err;
        EXPECT_NE(again.err.find("cannot open the resume checkpoint"), std::string::npos) << what << ": " << again.err;
      }
    }
  }
  // SIGKILL while a resumed tilt writes its final outputs: at the first sign of them (a
  // temporary file, a file replaced or added), after a short and growing delay.
  for (int k = 0; k < 1; ++k) {
    std::string out = "f";
    out += std::to_string(k);
    ASSERT_EQ(s.run(tiltArgs(out, extra), signalAt("seed 2/2 step 2.50 deg")).code, 130);
    const fs::path dir = s.dir() / out;
    auto listing = [&] {
      std::map<std::string, fs::file_time_type> m;
      std::error_code ec;
      for (const auto& e : fs::directory_iterator(dir, ec)) m[e.path().filename().string()] = e.last_write_time(ec);
      return m;
    };
    const auto before = listing();
    bool killed = false;
    s.run(tiltArgs(out, {"--resume", "--set", "/tilt/max_angle_deg=3"}), {}, [&](pid_t pid, double) {
      if (killed) return;
      const auto now = listing();
      bool writing = false;
      for (const auto& [name, t] : now)
        if (name.find(".tmp.") != std::string::npos || !before.count(name) || before.at(name) != t) writing = true;
      if (!writing) return;
      std::this_thread::sleep_for(std::chrono::microseconds(500 * k));
      ::kill(pid, SIGKILL);
      killed = true;
    });
    temps += checkNothingLooksCompleteThatIsNot(dir, out + " (SIGKILL during the final writes)");
  }
  std::printf("kill -9: %d temporary files left, %d checkpoints, %d partial results, %d resumed to the reference\n", temps,
              checkpoints, partials, resumed);
}
