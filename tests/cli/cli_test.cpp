// The `bulkshift` executable run as a subprocess: exit codes (0 done, 1 the run failed,
// 2 bad input or usage, 130 cancelled) and the exact error lines.
#include <gtest/gtest.h>

#include "exe_util.hpp"

#include <chrono>
#include <csignal>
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

using exe::kExe;
using exe::kSource;
using exe::Outcome;
using exe::slurp;

/// A fresh folder per test (exe_util.hpp).
class Sandbox : public exe::Sandbox {
 public:
  Sandbox() : exe::Sandbox("cli") {}
};

// A command line that must fail with exit 2, this first error line and nothing on stdout.
struct UsageCase {
  std::vector<std::string> args;
  std::string line;
};
void expectUsageErrors(Sandbox& s, const std::vector<UsageCase>& cases) {
  for (const auto& c : cases) {
    const Outcome r = s.run(c.args);
    std::string joined;
    for (const auto& a : c.args) joined += a + " ";
    EXPECT_EQ(r.code, 2) << joined;
    EXPECT_EQ(r.firstErr(), c.line) << joined;
    EXPECT_TRUE(r.out.empty()) << joined;
  }
}

/// A case small enough to pour in a second or two.
const char* kTinyCase = R"({
  "schema": "bulkshift.case/1",
  "particles": {"size": {"d_min_m": 0.0027, "d_max_m": 0.0033}},
  "container": {"type": "box", "width_m": 0.03, "height_m": 0.04},
  "fill": {"height_m": 0.012, "seed": 3},
  "output": {"frames": 2}
})";

}  // namespace

// ---- help, version, usage --------------------------------------------------------------
TEST(Cli, Version) {
  Sandbox s;
  const Outcome r = s.run({"--version"});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out.rfind("bulkshift ", 0), 0u);
  EXPECT_EQ(r.out.back(), '\n');
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
}

TEST(Cli, HelpListsCommands) {
  Sandbox s;
  for (const auto& args : {std::vector<std::string>{"--help"}, {"-h"}, {"help"}}) {
    const Outcome r = s.run(args);
    EXPECT_EQ(r.code, 0);
    for (const char* cmd : {"collide", "pour", "bench", "tilt", "help"}) EXPECT_NE(r.out.find("\n  " + std::string(cmd) + " "), std::string::npos) << cmd;
    EXPECT_TRUE(r.err.empty());
  }
}

TEST(Cli, CommandHelp) {
  Sandbox s;
  for (const char* cmd : {"collide", "pour", "bench", "tilt"}) {
    const Outcome a = s.run({"help", cmd});
    const Outcome b = s.run({cmd, "--help"});
    EXPECT_EQ(a.code, 0);
    EXPECT_EQ(b.code, 0);
    EXPECT_EQ(a.out, b.out);
    EXPECT_EQ(a.out.rfind("Usage: bulkshift " + std::string(cmd), 0), 0u) << a.out;
  }
  const Outcome p = s.run({"pour", "-h"});
  EXPECT_NE(p.out.find("--set POINTER=VALUE"), std::string::npos);
  EXPECT_NE(p.out.find("--out DIR"), std::string::npos);
}

TEST(Cli, UsageErrors) {
  Sandbox s;
  const Outcome none = s.run({});
  EXPECT_EQ(none.code, 2);
  EXPECT_TRUE(none.out.empty());
  EXPECT_EQ(none.err.rfind("bulkshift ", 0), 0u);  // the help, on stderr

  const std::vector<UsageCase> cases{
      {{"foo"}, "bulkshift: error: unknown command 'foo'"},
      {{"pou"}, "bulkshift: error: unknown command 'pou'"},  // no abbreviations
      {{"help", "foo"}, "bulkshift: error: unknown command 'foo'"},
      {{"help", "pour", "bench"}, "bulkshift: error: help takes one command name, got 2 arguments"},
      {{"--verbose"}, "bulkshift: error: unrecognised option '--verbose' (expected a command first)"},
      {{"--version", "x"}, "bulkshift: error: --version takes no arguments"},
      {{"pour", "case.json"}, "bulkshift: error: the option '--out' is required but missing"},
      {{"pour", "--out", "o"}, "bulkshift: error: missing the case file (CASE.json)"},
      {{"pour", "a.json", "b.json", "--out", "o"},
       "bulkshift: error: too many positional options have been specified on the command line"},
      {{"pour", "case.json", "--ou", "o"}, "bulkshift: error: unrecognised option '--ou'"},  // no guessing
      {{"pour", "case.json", "--out", "o", "--threads", "two"},
       "bulkshift: error: the argument ('two') for option '--threads' is invalid"},
      {{"collide", "--dens", "1000"}, "bulkshift: error: unrecognised option '--dens'"},
      {{"collide", "--density", "abc"}, "bulkshift: error: the argument ('abc') for option '--density' is invalid"},
      {{"collide", "--density=-1"}, "bulkshift: error: --density: expected a number > 0, got -1"},
      {{"collide", "--restitution", "1.5"}, "bulkshift: error: --restitution: expected a number in (0, 1], got 1.5"},
      {{"collide", "--poisson-ratio", "0.5"}, "bulkshift: error: --poisson-ratio: expected a number in (-1, 0.5), got 0.5"},
      {{"collide", "--law", "hooke"}, "bulkshift: error: --law: expected one of hertz|seed|linear, got \"hooke\""},
      {{"collide", "--speed", "0.1,x"}, "bulkshift: error: --speed: expected numbers > 0 separated by commas, got \"0.1,x\""},
      {{"collide", "--speed", "0"}, "bulkshift: error: --speed: expected numbers > 0 separated by commas, got \"0\""},
      {{"collide", "--json", "no/such/dir/out.json"},
       "bulkshift: error: --json: cannot write \"no/such/dir/out.json\": the folder \"no/such/dir\" does not exist"},
      {{"collide", "extra"}, "bulkshift: error: too many positional options have been specified on the command line"},
      {{"bench", "--particles", "0"}, "bulkshift: error: --particles: expected an integer >= 1, got 0"},
      {{"bench", "--threads=0"}, "bulkshift: error: --threads: expected an integer >= 1, got 0"},
      {{"bench", "--steps=-1"}, "bulkshift: error: --steps: expected an integer >= 0, got -1"},
  };
  expectUsageErrors(s, cases);
}

// ---- input errors ----------------------------------------------------------------------
TEST(Cli, CaseErrors) {
  Sandbox s;
  s.write("bad.json", R"({"material": {"friction": -0.2, "frictoin": 1}, "fill": {"height_m": 0.1}})");
  Outcome r = s.run({"pour", "bad.json", "--out", "o"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "bulkshift: error: bad.json: /material/frictoin: unknown key (did you mean \"friction\"?)\n"
            "bulkshift: error: bad.json: /material/friction: expected a number >= 0, got -0.2\n");
  EXPECT_FALSE(fs::exists(s.dir() / "o"));

  r = s.run({"pour", "missing.json", "--out", "o"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "bulkshift: error: missing.json: cannot open: No such file or directory\n");

  s.write("syntax.json", "{\"fill\": }");
  r = s.run({"pour", "syntax.json", "--out", "o"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.firstErr().rfind("bulkshift: error: syntax.json: invalid JSON at line 1, column 10: ", 0), 0u) << r.err;

  s.write("tiny.json", kTinyCase);
  r = s.run({"pour", "tiny.json", "--out", "o", "--set", "/material/friction=-0.2", "--set", "/nope/x=1", "--set", "oops"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "bulkshift: error: tiny.json: /material/friction: cannot --set: /material does not exist\n"
            "bulkshift: error: tiny.json: /nope/x: cannot --set: /nope does not exist\n"
            "bulkshift: error: tiny.json: --set: expected POINTER=VALUE (e.g. /material/friction=0.3), got \"oops\"\n");
  r = s.run({"pour", "tiny.json", "--out", "o", "--set", "/material={\"friction\": -0.2}"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "bulkshift: error: tiny.json: /material/friction: expected a number >= 0, got -0.2\n");
  r = s.run({"pour", "tiny.json", "--out", "tiny.json"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.firstErr(), "bulkshift: error: --out: expected a folder, got the file \"tiny.json\"");
  r = s.run({"pour", "tiny.json", "--out", "o", "--threads", "0"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.firstErr(), "bulkshift: error: --threads: expected an integer >= 1, got 0");

  s.write("mat.json", R"({"restitution": 0})");
  r = s.run({"collide", "--material", "mat.json"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "bulkshift: error: mat.json: /restitution: expected a number in (0, 1], got 0\n");
}

// ---- runs ------------------------------------------------------------------------------
TEST(Cli, Collide) {
  Sandbox s;
  const Outcome r = s.run({"collide", "--material", kSource + "/examples/materials/default.json", "--speed", "0.1,1",
                       "--speed", "0.5", "--json", "collide.json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("restitution"), std::string::npos);
  // One header line, one title line, 3 speeds x (particle + wall).
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 2 + 6) << r.out;
  const std::string j = slurp(s.dir() / "collide.json");
  EXPECT_NE(j.find("\"impacts\""), std::string::npos);
  EXPECT_NE(j.find("\"wall_impacts\""), std::string::npos);
}

TEST(Cli, PourTinyCase) {
  Sandbox s;
  s.write("tiny.json", kTinyCase);
  const Outcome r = s.run({"pour", "tiny.json", "--out", "out", "--set", "/fill/seed=4", "--threads", "1", "--json", "pour.json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("particles "), std::string::npos);
  EXPECT_NE(r.out.find("packing_fraction "), std::string::npos);
  EXPECT_TRUE(fs::exists(s.dir() / "out" / "summary.json"));
  EXPECT_TRUE(fs::exists(s.dir() / "out" / "checkpoint.bin"));
  EXPECT_TRUE(fs::exists(s.dir() / "pour.json"));
  // Progress goes to stderr (not a terminal here: whole lines), never to stdout.
  EXPECT_EQ(r.out.find('\r'), std::string::npos);
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
}

TEST(Cli, RunFailureExitsWithOne) {
  Sandbox s;
  s.write("tiny.json", kTinyCase);
  // Far too little simulated time to settle: the packing gives up with a RunError.
  const Outcome r = s.run({"pour", "tiny.json", "--out", "out", "--set", "/fill/max_time_s=0.001"});
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("bulkshift: error: the run failed: "), std::string::npos) << r.err;
}

TEST(Cli, SigintCancelsThePour) {
  Sandbox s;
  // The default example takes tens of seconds: interrupt it after one.
  const Outcome r = s.run({"pour", kSource + "/examples/default-pour.json", "--out", "out"}, 1.0);
  EXPECT_EQ(r.code, 130) << r.err;
  EXPECT_NE(r.err.find("bulkshift: cancelled"), std::string::npos) << r.err;
}

TEST(Cli, Bench) {
  Sandbox s;
  const Outcome r = s.run({"bench", "--particles", "300", "--steps", "20", "--json", "bench.json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\nparticle_steps_per_s "), std::string::npos) << r.out;
  EXPECT_NE(slurp(s.dir() / "bench.json").find("particle"), std::string::npos);
}

// ---- tilt ------------------------------------------------------------------------------
TEST(Cli, TiltBadInput) {
  Sandbox s;
  s.write("t.json", R"({"container": {"type": "tilting_box", "length_m": 0.09, "height_m": 0.03},
                        "fill": {"height_m": 0.03}, "tilt": {"protocl": "step", "max_angle_deg": 95}})");
  Outcome r = s.run({"tilt", "t.json", "--out", "o"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "bulkshift: error: t.json: /tilt/protocl: unknown key (did you mean \"protocol\"?)\n"
            "bulkshift: error: t.json: /tilt/max_angle_deg: expected a number in (0, 89], got 95\n");
  EXPECT_FALSE(fs::exists(s.dir() / "o"));
  const std::string q = kSource + "/examples/quick-tilt.json";
  const std::vector<UsageCase> cases{
      {{"tilt", q}, "bulkshift: error: the option '--out' is required but missing"},
      {{"tilt", "--out", "o"}, "bulkshift: error: missing the case file (CASE.json)"},
      {{"tilt", q, "--out", "o", "--protocol", "fast"},
       "bulkshift: error: --protocol: expected one of continuous|step, got \"fast\""},
      {{"tilt", q, "--out", "o", "--rate", "0"}, "bulkshift: error: --rate: expected a number > 0, got 0"},
      {{"tilt", q, "--out", "o", "--seeds", "0"}, "bulkshift: error: --seeds: expected an integer >= 1, got 0"},
      {{"tilt", q, "--out", "o", "--threads", "0"}, "bulkshift: error: --threads: expected an integer >= 1, got 0"},
      {{"tilt", q, "--out", "o", "--set", "/tilt/seeds=0"},
       "bulkshift: error: " + q + ": /tilt/seeds: expected an integer in [1, 1000], got 0"},
      {{"tilt", "missing.json", "--out", "o"}, "bulkshift: error: missing.json: cannot open: No such file or directory"},
  };
  expectUsageErrors(s, cases);
}

TEST(Cli, TiltQuickRun) {
  Sandbox s;
  // The quick box half filled (about 140 grains) with 2 deg steps while the bed is quiet: a
  // third of the full box's time (6 s against 19 s here), and it still fails (about 31 deg),
  // so both snapshots are written. What is checked is the command's output, not the angles.
  const Outcome r = s.run({"tilt", kSource + "/examples/quick-tilt.json", "--out", "out", "--seeds", "1", "--threads",
                           "1", "--json", "tilt.json", "--set", "/fill/height_m=0.015", "--set", "/tilt/coarse_step_deg=2"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("angle of repose (IMSBC)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("UNVERIFIED"), std::string::npos) << r.out;
  const std::string j = slurp(s.dir() / "out" / "result.json");
  for (const char* key : {"\"heap_formation_angle_deg\"", "\"repose_angle_deg\"", "\"surface_angle_after_failure_deg\"",
                          "\"tilt_rate_deg_per_s\"", "\"protocol\"", "\"criteria\"", "\"material\"", "\"curves\"",
                          "\"per_seed\"", "\"ci95\"", "\"mean\"", "\"std\""})
    EXPECT_NE(j.find(key), std::string::npos) << key;
  EXPECT_EQ(slurp(s.dir() / "tilt.json"), j);
  EXPECT_TRUE(fs::exists(s.dir() / "out" / "curves_seed1.csv"));
  EXPECT_TRUE(fs::exists(s.dir() / "out" / "profile_seed1.csv"));
  EXPECT_EQ(slurp(s.dir() / "out" / "com.svg").rfind("<svg", 0), 0u);
  EXPECT_TRUE(fs::exists(s.dir() / "out" / "snapshot_heap_seed1.svg"));
  EXPECT_TRUE(fs::exists(s.dir() / "out" / "snapshot_repose_seed1.svg"));
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
  EXPECT_NE(r.err.find("bulkshift: seed 1/1 "), std::string::npos) << r.err;  // the progress lines
}

TEST(Cli, SigintCancelsTheTilt) {
  Sandbox s;
  // The full IMSBC section takes minutes to pour: interrupt it after one second.
  const Outcome r = s.run({"tilt", kSource + "/examples/imsbc-tilting-box.json", "--out", "out", "--threads", "1"}, 1.0);
  EXPECT_EQ(r.code, 130) << r.err;
  EXPECT_NE(r.err.find("bulkshift: cancelled"), std::string::npos) << r.err;
}
