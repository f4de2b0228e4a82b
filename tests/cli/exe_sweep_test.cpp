// `bulkshift sweep` interrupted and resumed: a real SIGINT (or SIGTERM) after the first
// finished case keeps the finished cases (exit 130, no table yet) and the checkpoint of the
// case that was running, and the resumed sweep, which reads the finished cases back and
// continues the interrupted one from its checkpoint, ends with the same bytes as an
// uninterrupted one (table, plots, every case's outputs; no checkpoint left).
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "exe_util.hpp"
#include "sweep_test_util.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kExample = exe::kSource + "/examples/paper-barge/roll.json";

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define BULKSHIFT_TEST_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define BULKSHIFT_TEST_ASAN 1
#endif
/// Seconds simulated per case: 600 s is a third of a second of wall time a case in the normal
/// build; the sanitized executable runs the frozen roll about 20 times slower (6.4 s a case), so
/// there a case is 60 s (0.6-0.7 s). Either way a signal sent when the first result appears
/// lands well before the last case ends.
#ifdef BULKSHIFT_TEST_ASAN
constexpr int kCaseSeconds = 60;
#else
constexpr int kCaseSeconds = 600;
#endif

/// A small frozen sweep, one case at a time: 6 cases of kCaseSeconds simulated.
std::vector<std::string> sweepArgs(const std::string& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> a{exe::kExe, "sweep",    kExample, "--omega", "4.0:4.4:0.2", "--amplitude", "0.005,0.01",
                             "--cargo",  "frozen", "--duration", std::to_string(kCaseSeconds), "--set", "/roll/sample_interval_s=0.1",
                             "--jobs",   "1",      "--out", out};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

/// The uninterrupted sweep of sweepArgs, run once per test process (the first test that asks
/// for it) and shared by the tests that compare against it: the folder of its outputs.
const fs::path& wholeSweep() {
  struct Whole {
    fs::path dir = fs::temp_directory_path() / ("bulkshift_sweep_" + std::to_string(::getpid()) + "_whole");
    exe::Outcome outcome;
    Whole() {
      fs::remove_all(dir);
      fs::create_directories(dir);
      outcome = sweeptest::runProgram(dir, sweepArgs("whole"));
    }
    ~Whole() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  };
  static const Whole w;
  EXPECT_EQ(w.outcome.code, 0) << w.outcome.err;
  EXPECT_NE(w.outcome.out.find("6 cases (6 run, 0 resumed)"), std::string::npos) << w.outcome.out;
  static const fs::path out = w.dir / "whole";
  return out;
}

}  // namespace

TEST(ExeSweepInterrupt, SignalAfterTheFirstCaseThenResumeGivesTheSameBytes) {
  exe::Sandbox s("sweep");
  const fs::path& whole = wholeSweep();
  ASSERT_FALSE(::testing::Test::HasFailure());

  for (const int sig : {SIGINT, SIGTERM}) {
    const std::string name = sig == SIGINT ? "int" : "term";
    SCOPED_TRACE(name);
    // The signal as soon as the first case has finished.
    const fs::path cut = s.dir() / name;
    const exe::Outcome stopped =
        sweeptest::runProgram(s.dir(), sweepArgs(name), [&] { return sweeptest::finishedCases(cut) >= 1; }, sig);
    ASSERT_EQ(stopped.code, 130) << "the sweep ended before the signal reached it? " << stopped.err;
    EXPECT_NE(stopped.err.find("the finished cases are kept in " + name + "/cases"), std::string::npos) << stopped.err;
    const int kept = sweeptest::finishedCases(cut);
    // The case that was running when the signal came left its checkpoint (one case at a
    // time: one checkpoint; none if the signal fell between two cases).
    int checkpoints = 0;
    for (const auto& e : fs::directory_iterator(cut / "cases")) checkpoints += fs::exists(e.path() / "resume.bin") ? 1 : 0;
    std::printf("[   INFO   ] %s after the first case: %d of 6 cases kept, %d checkpoint(s), %.2f s\n", name.c_str(), kept,
                checkpoints, stopped.seconds);
    EXPECT_GE(kept, 1);
    EXPECT_LT(kept, 6);
    EXPECT_LE(checkpoints, 1);
    // No table that would read as complete.
    EXPECT_FALSE(fs::exists(cut / "sweep.csv"));
    EXPECT_FALSE(fs::exists(cut / "sweep.json"));

    const exe::Outcome resumed = sweeptest::runProgram(s.dir(), sweepArgs(name, {"--resume"}));
    ASSERT_EQ(resumed.code, 0) << resumed.err;
    const std::string counts = "6 cases (" + std::to_string(6 - kept) + " run, " + std::to_string(kept) + " resumed)";
    EXPECT_NE(resumed.out.find(counts), std::string::npos) << resumed.out;
    EXPECT_EQ(resumed.out.find("continued from a checkpoint") != std::string::npos, checkpoints == 1) << resumed.out;
    EXPECT_EQ(exe::slurp(cut / "sweep.csv"), exe::slurp(whole / "sweep.csv"));
    EXPECT_EQ(exe::slurp(cut / "sweep.json"), exe::slurp(whole / "sweep.json"));
    sweeptest::expectSameSweep(whole, cut);
  }
}

// Killed outright (SIGKILL: no cancel, no cancel-time writes) while a case runs: the periodic
// checkpoint (--checkpoint-interval, every 0.02 s of wall time here) is what the killed case
// leaves, and the sweep run again continues it and ends with the uninterrupted bytes.
TEST(ExeSweepInterrupt, KillDashNineContinuesFromThePeriodicCheckpoint) {
  exe::Sandbox s("sweep");
  const fs::path& whole = wholeSweep();
  ASSERT_FALSE(::testing::Test::HasFailure());
  const fs::path cut = s.dir() / "kill";
  auto checkpoints = [&] {
    int n = 0;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(cut / "cases", ec)) n += fs::exists(e.path() / "resume.bin") ? 1 : 0;
    return n;
  };
  const exe::Outcome killed = sweeptest::runProgram(
      s.dir(), sweepArgs("kill", {"--checkpoint-interval", "0.02"}),
      [&] { return sweeptest::finishedCases(cut) >= 1 && checkpoints() >= 1; }, SIGKILL);
  ASSERT_EQ(killed.code, 128 + SIGKILL) << "the sweep ended before the kill reached it? " << killed.err;
  const int kept = sweeptest::finishedCases(cut);
  ASSERT_EQ(checkpoints(), 1) << "the running case finished in the moment before the kill: nothing to check";
  EXPECT_FALSE(fs::exists(cut / "sweep.csv"));
  const exe::Outcome again = sweeptest::runProgram(s.dir(), sweepArgs("kill"));
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("6 cases (" + std::to_string(6 - kept) + " run, " + std::to_string(kept) + " resumed)"),
            std::string::npos)
      << again.out;
  EXPECT_NE(again.out.find("continued from a checkpoint"), std::string::npos) << again.out;
  sweeptest::expectSameSweep(whole, cut);
}

// A finished case is reused only for the same case document: another duration runs it again.
TEST(ExeSweepInterrupt, ChangedCaseIsRunAgainNotResumed) {
  exe::Sandbox s("sweep");
  std::vector<std::string> a{exe::kExe, "sweep", kExample, "--omega", "4.2", "--amplitude", "0.01",
                             "--cargo", "frozen", "--duration", "5", "--out", "o"};
  const exe::Outcome first = sweeptest::runProgram(s.dir(), a);
  ASSERT_EQ(first.code, 0) << first.err;
  const exe::Outcome same = sweeptest::runProgram(s.dir(), a);
  ASSERT_EQ(same.code, 0) << same.err;
  EXPECT_NE(same.out.find("1 cases (0 run, 1 resumed)"), std::string::npos) << same.out;
  a[10] = "6";
  const exe::Outcome longer = sweeptest::runProgram(s.dir(), a);
  ASSERT_EQ(longer.code, 0) << longer.err;
  EXPECT_NE(longer.out.find("1 cases (1 run, 0 resumed)"), std::string::npos) << longer.out;
  const auto j = nlohmann::json::parse(exe::slurp(s.dir() / "o/cases/frozen_A0.01_w4.2/result.json"));
  EXPECT_NEAR(j["duration_s"].get<double>(), 6.0, 0.01);
}

// ... and only for the same files the document names: the vessel file edited (the hull's mass,
// the case document unchanged), the case runs again. Before 2026-12-24 it was reused, with the
// old vessel's numbers.
TEST(ExeSweepInterrupt, EditedVesselFileIsRunAgainNotResumed) {
  exe::Sandbox s("sweep");
  const std::string vessel = exe::slurp(exe::kSource + "/tests/fixtures/tiny-hold-barge.json");
  s.write("vessel.json", vessel);
  s.write("case.json", R"({"schema": "bulkshift.roll/1", "vessel": "vessel.json", "cargo": {"mode": "frozen"},
    "fill": {"height_m": 0.03}, "wave": {"omega_rad_per_s": 4.0, "amplitude_m": 0.01}, "roll": {"duration_s": 2.0}})");
  const std::vector<std::string> a{exe::kExe, "sweep", "case.json", "--omega", "4", "--amplitude", "0.01",
                                   "--cargo", "frozen", "--out", "o"};
  ASSERT_EQ(sweeptest::runProgram(s.dir(), a).code, 0);
  const exe::Outcome same = sweeptest::runProgram(s.dir(), a);
  ASSERT_EQ(same.code, 0) << same.err;
  EXPECT_NE(same.out.find("1 cases (0 run, 1 resumed)"), std::string::npos) << same.out;
  const std::string from = "\"hull_mass_kg\": 37.4";
  ASSERT_NE(vessel.find(from), std::string::npos);
  std::string edited = vessel;
  edited.replace(edited.find(from), from.size(), "\"hull_mass_kg\": 38.4");
  s.write("vessel.json", edited);
  const exe::Outcome again = sweeptest::runProgram(s.dir(), a);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("1 cases (1 run, 0 resumed)"), std::string::npos) << again.out;
}

// The checkpoint of an interrupted case is used only for the same case document: after a
// changed --duration it is removed and the case runs from its start.
TEST(ExeSweepInterrupt, CheckpointOfAnotherCaseDocumentIsNotContinued) {
  exe::Sandbox s("sweep");
  const fs::path cut = s.dir() / "chg";
  const exe::Outcome stopped =
      sweeptest::runProgram(s.dir(), sweepArgs("chg"), [&] { return sweeptest::finishedCases(cut) >= 1; }, SIGINT);
  ASSERT_EQ(stopped.code, 130) << stopped.err;
  int checkpoints = 0;
  for (const auto& e : fs::directory_iterator(cut / "cases")) checkpoints += fs::exists(e.path() / "resume.bin") ? 1 : 0;
  ASSERT_EQ(checkpoints, 1) << "the signal fell between two cases: nothing to check";
  std::vector<std::string> longer = sweepArgs("chg");
  const auto d = std::find(longer.begin(), longer.end(), "--duration");
  ASSERT_NE(d, longer.end());
  *(d + 1) = std::to_string(kCaseSeconds + 1);
  const exe::Outcome again = sweeptest::runProgram(s.dir(), longer);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("6 cases (6 run, 0 resumed)"), std::string::npos) << again.out;
  EXPECT_EQ(again.out.find("continued from a checkpoint"), std::string::npos) << again.out;
  for (const auto& e : fs::directory_iterator(cut / "cases")) {
    EXPECT_FALSE(fs::exists(e.path() / "resume.bin")) << e.path();
    const auto j = nlohmann::json::parse(exe::slurp(e.path() / "result.json"));
    EXPECT_NEAR(j["duration_s"].get<double>(), kCaseSeconds + 1.0, 0.01) << e.path();
  }
}

// A checkpoint whose envelope is whole (magic, version, kind, case fingerprint, checksum) but
// whose contents the run refuses cost the whole sweep before 2026-12-24: the sweep's own check
// reads only the envelope, so the case threw inside the run and the sweep stopped (exit 2).
// Now that case runs again from its start, with a warning, and the sweep ends as the
// uninterrupted one. The checkpoint is re-sealed here with its body's first field (the phase,
// 0 or 1) set to 7 and the checksum made good.
TEST(ExeSweepInterrupt, ACheckpointRefusedInsideTheRunCostsOnlyItsCase) {
  exe::Sandbox s("sweep");
  const fs::path& whole = wholeSweep();
  ASSERT_FALSE(::testing::Test::HasFailure());
  const fs::path cut = s.dir() / "bad";
  const exe::Outcome stopped =
      sweeptest::runProgram(s.dir(), sweepArgs("bad"), [&] { return sweeptest::finishedCases(cut) >= 1; }, SIGINT);
  ASSERT_EQ(stopped.code, 130) << stopped.err;
  fs::path ck;
  for (const auto& e : fs::directory_iterator(cut / "cases"))
    if (fs::exists(e.path() / "resume.bin")) ck = e.path() / "resume.bin";
  ASSERT_FALSE(ck.empty()) << "the signal fell between two cases: nothing to check";
  std::string bytes = exe::slurp(ck);
  // magic 16, version 4, kind (u64 length + "roll"), fingerprint 8, body size 8: the body at 48.
  ASSERT_GT(bytes.size(), 64u);
  ASSERT_EQ(bytes.substr(28, 4), "roll");
  const std::uint64_t phase = 7;
  std::memcpy(bytes.data() + 48, &phase, 8);
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a 64 of every byte but the last 8
  for (std::size_t k = 0; k + 8 < bytes.size(); ++k) {
    h ^= static_cast<unsigned char>(bytes[k]);
    h *= 1099511628211ULL;
  }
  std::memcpy(bytes.data() + bytes.size() - 8, &h, 8);
  {
    std::ofstream f(ck, std::ios::binary | std::ios::trunc);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  const int kept = sweeptest::finishedCases(cut);
  const exe::Outcome again = sweeptest::runProgram(s.dir(), sweepArgs("bad"));
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.err.find("corrupt resume checkpoint (phase) (refused after its envelope checks passed): the checkpoint "
                           "is removed and "),
            std::string::npos)
      << again.err;
  EXPECT_NE(again.out.find("6 cases (" + std::to_string(6 - kept) + " run, " + std::to_string(kept) + " resumed)"),
            std::string::npos)
      << again.out;
  EXPECT_EQ(again.out.find("continued from a checkpoint"), std::string::npos) << again.out;
  sweeptest::expectSameSweep(whole, cut);
}

// `--tabulate` runs nothing and writes the table and plots of what is finished: with two of
// the six cases missing they are "pending" rows (empty CSV fields, nulls, "complete": false),
// the finished rows are the uninterrupted sweep's lines, and no case is started; with every
// case there, the folder is byte for byte the uninterrupted sweep's. A case made from another
// case document counts as pending, as a sweep would run it again.
TEST(ExeSweepTabulate, TablesTheFinishedCasesAndRunsNothing) {
  exe::Sandbox s("sweep");
  const fs::path& whole = wholeSweep();
  ASSERT_FALSE(::testing::Test::HasFailure());
  const std::string wholeCsv = exe::slurp(whole / "sweep.csv");
  // A table has no "nan": not applicable (no capsize) is an empty field.
  EXPECT_EQ(wholeCsv.find("nan", wholeCsv.find('\n')), std::string::npos) << wholeCsv;  // the header has "dominant"
  EXPECT_NE(wholeCsv.find(",0,,"), std::string::npos) << wholeCsv;  // not capsized, no capsize time
  EXPECT_NE(exe::slurp(whole / "sweep.json").find("\"complete\": true"), std::string::npos);
  ASSERT_TRUE(fs::exists(whole / "response_A0.01.svg"));
  ASSERT_TRUE(fs::exists(whole / "response_A0.005.svg"));

  const fs::path part = s.dir() / "part";
  fs::create_directories(part / "cases");
  const std::vector<std::string> missing{"frozen_A0.005_w4.2", "frozen_A0.01_w4"};
  for (const auto& e : fs::directory_iterator(whole / "cases")) {
    const std::string name = e.path().filename().string();
    if (std::find(missing.begin(), missing.end(), name) == missing.end())
      fs::copy(e.path(), part / "cases" / name, fs::copy_options::recursive);
  }
  ASSERT_EQ(sweeptest::finishedCases(part), 4);

  const exe::Outcome tab = sweeptest::runProgram(s.dir(), sweepArgs("part", {"--tabulate"}));
  ASSERT_EQ(tab.code, 0) << tab.err;
  EXPECT_NE(tab.out.find("6 cases (4 finished, 2 pending; tabulated, none run)"), std::string::npos) << tab.out;
  EXPECT_EQ(sweeptest::finishedCases(part), 4);
  for (const auto& m : missing) EXPECT_FALSE(fs::exists(part / "cases" / m)) << m << ": a case was started";
  // Line by line: the finished rows are the whole sweep's, the missing ones pending.
  auto lines = [](const std::string& text) {
    std::vector<std::string> v;
    std::size_t a = 0;
    for (std::size_t b; (b = text.find('\n', a)) != std::string::npos; a = b + 1) v.push_back(text.substr(a, b - a));
    return v;
  };
  const auto w = lines(wholeCsv), p = lines(exe::slurp(part / "sweep.csv"));
  ASSERT_EQ(p.size(), w.size());
  ASSERT_EQ(p.size(), 7u);
  EXPECT_EQ(p[0], w[0]);
  int pending = 0;
  for (std::size_t k = 1; k < p.size(); ++k) {
    if (p[k].find(",pending,") != std::string::npos) {
      ++pending;
      EXPECT_EQ(p[k].substr(p[k].size() - 13), std::string(13, ',')) << p[k];
      EXPECT_EQ(std::count(p[k].begin(), p[k].end(), ','), std::count(p[0].begin(), p[0].end(), ',')) << "a field per column";
      EXPECT_TRUE(p[k].rfind("frozen,4,0.01,", 0) == 0 || p[k].rfind("frozen,4.2,0.005,", 0) == 0) << p[k];
    } else {
      EXPECT_EQ(p[k], w[k]);
    }
  }
  EXPECT_EQ(pending, 2);
  const auto j = nlohmann::json::parse(exe::slurp(part / "sweep.json"));
  EXPECT_EQ(j["complete"], false);
  EXPECT_EQ(j["pending_cases"], 2);
  int nulls = 0;
  for (const auto& c : j["cases"])
    if (c["status"] == "pending") nulls += c["max_abs_roll_deg"].is_null() && c["mean_roll_amplitude_deg"].is_null();
  EXPECT_EQ(nulls, 2);

  // The two missing cases come in (one made from another case document first: pending still).
  fs::copy(whole / "cases" / missing[0], part / "cases" / missing[0], fs::copy_options::recursive);
  {
    auto r = nlohmann::json::parse(exe::slurp(whole / "cases" / missing[1] / "result.json"));
    r["case_document"]["roll"]["duration_s"] = kCaseSeconds + 1;
    fs::create_directories(part / "cases" / missing[1]);
    std::ofstream(part / "cases" / missing[1] / "result.json") << r.dump(1);
  }
  const exe::Outcome again = sweeptest::runProgram(s.dir(), sweepArgs("part", {"--tabulate"}));
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("6 cases (5 finished, 1 pending; tabulated, none run)"), std::string::npos) << again.out;
  fs::remove_all(part / "cases" / missing[1]);
  fs::copy(whole / "cases" / missing[1], part / "cases" / missing[1], fs::copy_options::recursive);
  const exe::Outcome all = sweeptest::runProgram(s.dir(), sweepArgs("part", {"--tabulate"}));
  ASSERT_EQ(all.code, 0) << all.err;
  EXPECT_NE(all.out.find("6 cases (6 finished, 0 pending; tabulated, none run)"), std::string::npos) << all.out;
  sweeptest::expectSameSweep(whole, part);

  // Nothing to tabulate, and --tabulate with --resume: usage errors, exit 2.
  const exe::Outcome none = sweeptest::runProgram(s.dir(), sweepArgs("nowhere", {"--tabulate"}));
  EXPECT_EQ(none.code, 2) << none.err;
  EXPECT_NE(none.err.find("nothing to tabulate"), std::string::npos) << none.err;
  EXPECT_FALSE(fs::exists(s.dir() / "nowhere"));
  const exe::Outcome both = sweeptest::runProgram(s.dir(), sweepArgs("part", {"--tabulate", "--resume"}));
  EXPECT_EQ(both.code, 2) << both.err;
}
