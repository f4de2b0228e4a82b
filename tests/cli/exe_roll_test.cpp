// `bulkshift roll` as a subprocess: a frozen run of the shipped paper-barge example, a
// small granular run, exit codes and exact error lines, SIGINT cancellation.
#include <gtest/gtest.h>

#include "exe_util.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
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

/// A fresh folder per test (exe_util.hpp).
class Sandbox : public exe::Sandbox {
 public:
  Sandbox() : exe::Sandbox("roll") {}
};

const std::string kExample = kSource + "/examples/paper-barge/roll.json";

/// The seed's barge with a 0.12 x 0.08 m hold (tests/fixtures/tiny-hold-barge.json, shared with
/// the other roll tests and the soak run).
const std::string kTinyVessel = exe::slurp(exe::kSource + "/tests/fixtures/tiny-hold-barge.json");
const char* kTinyCase = R"({
  "schema": "bulkshift.roll/1",
  "vessel": "vessel.json",
  "cargo": {"mode": "granular"},
  "material": {"youngs_modulus_pa": 1e6, "restitution": 0.5, "friction": 0.5},
  "particles": {"size": {"d_min_m": 0.0045, "d_max_m": 0.0055}},
  "fill": {"height_m": 0.03, "seed": 2},
  "wave": {"omega_rad_per_s": 4.0, "amplitude_m": 0.01},
  "roll": {"duration_s": 1.0}
})";

/// Runs the tiny case in `s` (writing its files) with `extra` arguments into `out`; returns
/// result.json, with the outcome in `o` when given.
nlohmann::json runTiny(Sandbox& s, const std::string& out, const std::vector<std::string>& extra, Outcome* o = nullptr) {
  s.write("vessel.json", kTinyVessel);
  s.write("case.json", kTinyCase);
  std::vector<std::string> a{"roll", "case.json", "--out", out};
  a.insert(a.end(), extra.begin(), extra.end());
  const Outcome r = s.run(a);
  EXPECT_EQ(r.code, 0) << r.err;
  if (o) *o = r;
  return nlohmann::json::parse(slurp(s.dir() / out / "result.json"));
}

}  // namespace

TEST(ExeRoll, FrozenPaperBargeWritesTheResult) {
  Sandbox s;
  const Outcome r = s.run({"roll", kExample, "--cargo", "frozen", "--omega", "4.4", "--amplitude", "0.01", "--duration",
                           "50", "--out", "out", "--json", "r.json"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"out/result.json", "out/roll.csv", "out/roll_history.svg", "out/energy.svg", "r.json"})
    EXPECT_TRUE(fs::exists(s.dir() / f)) << f;
  const auto j = nlohmann::json::parse(slurp(s.dir() / "out/result.json"));
  for (const char* k : {"max_abs_roll_deg", "mean_roll_amplitude_deg", "roll_bias_deg", "capsized", "capsize_time_s",
                        "dominant_frequencies_rad_per_s", "cargo_com_shift_m", "energy_residual_fraction"})
    EXPECT_TRUE(j.contains(k)) << k;
  // A frozen cargo cannot flow: no flow summary, no half-cycle table.
  EXPECT_TRUE(j["cargo_flow"].is_null());
  EXPECT_FALSE(fs::exists(s.dir() / "out/half_cycles.csv"));
  // roll.md 7.5: from rest at A = 0.01 m, 4.4 rad/s, the frozen barge exceeds 30 deg within 50 s (34 deg).
  EXPECT_GT(j["max_abs_roll_deg"].get<double>(), 30.0);
  EXPECT_LT(j["max_abs_roll_deg"].get<double>(), 40.0);
  EXPECT_FALSE(j["capsized"].get<bool>());
  EXPECT_TRUE(j["capsize_time_s"].is_null());
  EXPECT_LT(j["energy_residual_fraction"].get<double>(), 0.01);
  EXPECT_NEAR(j["dominant_frequencies_rad_per_s"][0].get<double>(), 4.4, 0.1);
}

TEST(ExeRoll, CapsizeIsReportedWithItsTime) {
  Sandbox s;
  const Outcome r = s.run({"roll", kExample, "--amplitude", "0.08", "--duration", "30", "--out", "out"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(s.dir() / "out/result.json"));
  EXPECT_TRUE(j["capsized"].get<bool>());
  EXPECT_GT(j["capsize_time_s"].get<double>(), 0.0);
  EXPECT_GT(std::abs(j["capsize_angle_deg"].get<double>()), j["limit_angle_deg"].get<double>());
  EXPECT_NE(r.out.find("CAPSIZED at t ="), std::string::npos);
}

TEST(ExeRoll, SmallGranularRun) {
  Sandbox s;
  s.write("vessel.json", kTinyVessel);
  s.write("case.json", kTinyCase);
  const Outcome r = s.run({"roll", "case.json", "--out", "out"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(s.dir() / "out/result.json"));
  EXPECT_EQ(j["cargo"], "granular");
  EXPECT_GT(j["cargo_body"]["particles"].get<int>(), 50);
  EXPECT_NEAR(j["cargo_body"]["mass_kg"].get<double>(), 37.4, 1e-9);
  EXPECT_LT(j["energy_residual_fraction"].get<double>(), 0.01);
  // The cargo flow per half-cycle: the summary in result.json and the table, one row a
  // half-cycle, as many as the summary counts.
  ASSERT_TRUE(j["cargo_flow"].is_object());
  EXPECT_GT(j["cargo_flow"]["threshold_m"].get<double>(), 0.0);
  const std::string table = slurp(s.dir() / "out/half_cycles.csv");
  EXPECT_EQ(table.rfind("start_s,end_s,peak_deg,com_shift_x_m,net_com_shift_x_m,max_moving_fraction,flows\n", 0), 0u);
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), j["cargo_flow"]["half_cycles"].get<int>() + 1);
  EXPECT_NE(r.out.find("cargo flow: "), std::string::npos) << r.out;
  // The largest overlap over the run, with its time, in the result and the summary; warned
  // about above /solver/overlap_warning (default 1 % of a diameter), on either side of it.
  const double ov = j["max_overlap_ratio"].get<double>();
  EXPECT_GT(ov, 0.0);
  EXPECT_LT(ov, 0.5);
  EXPECT_GE(j["max_overlap_time_s"].get<double>(), 0.0);
  EXPECT_LE(j["max_overlap_time_s"].get<double>(), 1.0 + 1e-9);
  EXPECT_NE(r.out.find("largest overlap "), std::string::npos) << r.out;
  auto warned = [](const nlohmann::json& res) {
    for (const auto& w : res["warnings"])
      if (w.get<std::string>().rfind("max overlap ", 0) == 0) return true;
    return false;
  };
  EXPECT_EQ(warned(j), ov > 0.01) << j["warnings"].dump();
  const std::string other = ov > 0.01 ? "0.5" : std::to_string(0.5 * ov);
  const Outcome r2 = s.run({"roll", "case.json", "--out", "out2", "--set", "/solver={\"overlap_warning\": " + other + "}"});
  ASSERT_EQ(r2.code, 0) << r2.err;
  const auto j2 = nlohmann::json::parse(slurp(s.dir() / "out2/result.json"));
  EXPECT_EQ(j2["max_overlap_ratio"].get<double>(), ov) << "the threshold changes the warning only";
  EXPECT_EQ(warned(j2), !(ov > 0.01)) << j2["warnings"].dump();
  EXPECT_EQ(r2.err.find("bulkshift: warning: max overlap ") != std::string::npos, !(ov > 0.01)) << r2.err;
}

// The fastest approach of a contact over the roll, and the step checked against it
// (docs/roll.md, "The step set at the impacts the roll has"). fastest_contact_steps is
// t_c(v)/dt at the run's fastest approach v, with t_c(v) = t_c(v_ref) (v/v_ref)^-1/5 from the
// model's t_c at /solver/impact_speed_m_s; both runs below are checked against that
// arithmetic (tolerance 1e-9 relative: rounding):
//   - the case's automatic step, t_c(1 m/s)/50: steps = 50 v^-1/5;
//   - the step set for impacts at 0.01 m/s (impact_speed_m_s 0.01, contact_time_fraction 20:
//     t_c(0.01 m/s)/20 = 1.1e-4 s, capped by the Rayleigh limit at 8.9e-5 s, so safe by the
//     step's own check), with the wave at 0.05 m to roll the hold to about 12 deg: the grains
//     strike at about 0.06 m/s, whose contacts last about 17 steps: warned about, by name.
TEST(ExeRoll, FastestApproachIsReportedAndCheckedAgainstTheStep) {
  Sandbox s;
  Outcome r;
  const auto a = runTiny(s, "a", {}, &r);
  const double va = a["max_approach_speed_m_s"].get<double>();
  ASSERT_GT(va, 0.0);
  EXPECT_LT(va, 1.0) << "a 1 s roll to 4 deg of a 3 cm bed";
  EXPECT_GE(a["max_approach_time_s"].get<double>(), 0.0);
  EXPECT_LE(a["max_approach_time_s"].get<double>(), 1.0 + 1e-9);
  const double stepsA = a["fastest_contact_steps"].get<double>();
  EXPECT_NEAR(stepsA, 50.0 * std::pow(va, -0.2), 1e-9 * stepsA);
  EXPECT_NE(r.out.find("fastest approach "), std::string::npos) << r.out;
  auto warned = [](const nlohmann::json& res) {
    for (const auto& w : res["warnings"])
      if (w.get<std::string>().rfind("fastest approach ", 0) == 0) return true;
    return false;
  };
  EXPECT_FALSE(warned(a)) << a["warnings"].dump();
  const double dtA = a["time_step_s"].get<double>();

  Outcome r2;
  const auto b = runTiny(s, "b", {"--amplitude", "0.05", "--set", "/solver={\"impact_speed_m_s\": 0.01, \"contact_time_fraction\": 20}"},
                         &r2);
  const double dtB = b["time_step_s"].get<double>();
  for (const auto& w : b["warnings"])
    EXPECT_EQ(w.get<std::string>().find("above the safe limit"), std::string::npos) << "the step itself is safe: " << w;
  const double vb = b["max_approach_speed_m_s"].get<double>(), stepsB = b["fastest_contact_steps"].get<double>();
  ASSERT_GT(vb, 0.0);
  // t_c(1 m/s) = 50 dtA, so t_c(vb) = 50 dtA vb^-1/5, whatever the reference speed.
  EXPECT_NEAR(stepsB, 50.0 * dtA * std::pow(vb, -0.2) / dtB, 1e-9 * stepsB);
  ASSERT_LT(stepsB, 20.0);
  EXPECT_TRUE(warned(b)) << b["warnings"].dump();
  EXPECT_NE(r2.err.find("bulkshift: warning: fastest approach "), std::string::npos) << r2.err;
  EXPECT_NE(r2.err.find("/solver/impact_speed_m_s = 0.01 m/s"), std::string::npos) << r2.err;
}

// roll.fill_step: the pour and settle at their own step, the roll at the solver's (docs/roll.md,
// "Case file"). Exact checks, no tolerance: the packing is the fill step's own, bit for bit (the
// rigid equivalent of the packing equals that of a run whose solver has the fill step) and the
// roll runs at the solver's step. A fill step equal to the roll's gives the same packing; the
// roll then starts from it with its forces recomputed (fill_step's rule, so that any run from a
// packing is a command's run), which moves the 1 s roll by round-off only: within 1e-9 deg and
// 1e-9 of the energy residual (the differences measured are about 1e-13 deg).
TEST(ExeRoll, FillStepGivesThePackingOfItsOwnStep) {
  Sandbox s;
  auto run = [&](const std::string& out, const std::vector<std::string>& extra) { return runTiny(s, out, extra); };
  const auto a = run("a", {});  // the automatic step, t_c/50, for the fill and the roll
  const auto b = run("b", {"--set", "/solver={\"contact_time_fraction\": 25}"});
  const auto c = run("c", {"--set", "/solver={\"contact_time_fraction\": 25}", "--set",
                           "/roll/fill_step={\"contact_time_fraction\": 50}"});
  const auto same = run("same", {"--set", "/roll/fill_step={\"contact_time_fraction\": 50, \"impact_speed_m_s\": 1}"});
  EXPECT_EQ(c["cargo_body"], a["cargo_body"]) << "c's packing is the t_c/50 fill";
  EXPECT_NE(b["cargo_body"]["com_from_o_m"], a["cargo_body"]["com_from_o_m"]) << "the fill depends on its step";
  EXPECT_EQ(c["time_step_s"], b["time_step_s"]) << "c rolls at t_c/25";
  EXPECT_NEAR(c["time_step_s"].get<double>(), 2.0 * a["time_step_s"].get<double>(), 1e-15);
  EXPECT_EQ(same["cargo_body"], a["cargo_body"]);
  EXPECT_EQ(same["time_step_s"], a["time_step_s"]);
  for (const char* k : {"max_abs_roll_deg", "mean_roll_amplitude_deg", "roll_bias_deg"})
    EXPECT_NEAR(same[k].get<double>(), a[k].get<double>(), 1e-9) << k;
  EXPECT_NEAR(same["energy_residual_fraction"].get<double>(), a["energy_residual_fraction"].get<double>(), 1e-9);
  const Outcome bad = s.run({"roll", "case.json", "--out", "x", "--set", "/roll/fill_step={\"contact_time_fraction\": 0}"});
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_NE(bad.err.find("case.json: /roll/fill_step/contact_time_fraction: expected a number > 0, got 0"), std::string::npos)
      << bad.err;
}

// roll.trial_step (docs/roll.md, "A trial step"): the roll first at the step of a slower impact
// speed, stopped at the first contact that would last fewer than min_contact_steps steps (by
// default as many as the solver's reference impact lasts, t_c(1 m/s)/dt = 50 here), then run
// again at the solver's step.
// Exact checks, no tolerance: the roll the case reports is, byte for byte, the run of the step
// it names:
//   - trial at 0.1 m/s (dt = t_c(0.1 m/s)/50, 1.585x the solver's): the 1 s roll's fastest
//     approach is about 0.014 m/s, whose contact lasts about 74 steps: kept. roll.csv is that
//     of the plain run at impact_speed_m_s 0.1 from the same packing (fill_step at the
//     solver's step);
//   - trial at 0.005 m/s (2.9x the step): the grains approach faster than that within the
//     first 0.2 s: stopped, at the step of that approach (stopped_at_s = steps x the trial's
//     dt), whose contact would have lasted fewer than 50 steps; roll.csv is the plain run's at
//     the solver's step from the same packing;
//   - the same trial with min_contact_steps 20 (the safe limit): the 0.014 m/s contacts last
//     about 40 steps at its step: kept, and the plain run at impact_speed_m_s 0.005;
//   - a trial not below the solver's speed is warned about and not run, null is none (the
//     plain run's bytes); bad values are refused.
TEST(ExeRoll, TrialStepIsKeptOnlyWhileNoContactIsShorterThanItsLeastSteps) {
  Sandbox s;
  const std::string fillAtSolver = "/roll/fill_step={\"impact_speed_m_s\": 1, \"contact_time_fraction\": 50}";
  const auto base = runTiny(s, "base", {});
  const double dt = base["time_step_s"].get<double>();

  Outcome rk;
  const auto kept = runTiny(s, "kept", {"--set", "/roll/trial_step={\"impact_speed_m_s\": 0.1}"}, &rk);
  const auto plainKept = runTiny(s, "plain-kept", {"--set", "/solver={\"impact_speed_m_s\": 0.1}", "--set", fillAtSolver});
  ASSERT_TRUE(kept["trial_step"].is_object()) << kept.dump();
  EXPECT_TRUE(kept["trial_step"]["kept"].get<bool>());
  EXPECT_NEAR(kept["trial_step"]["min_contact_steps"].get<double>(), 50.0, 1e-12);
  EXPECT_NEAR(kept["time_step_s"].get<double>(), dt * std::pow(0.1, -0.2), 1e-12 * dt) << "t_c goes as v^-1/5";
  EXPECT_EQ(kept["trial_step"]["time_step_s"], kept["time_step_s"]);
  EXPECT_EQ(kept["trial_step"]["steps"], kept["steps"]);
  EXPECT_TRUE(kept["trial_step"]["stopped_at_s"].is_null());
  EXPECT_GE(kept["fastest_contact_steps"].get<double>(), 50.0);
  EXPECT_EQ(slurp(s.dir() / "kept/roll.csv"), slurp(s.dir() / "plain-kept/roll.csv"));
  EXPECT_EQ(kept["cargo_body"], base["cargo_body"]) << "the packing is the solver step's";
  EXPECT_NE(rk.out.find("trial step (impact speed 0.1 m/s"), std::string::npos) << rk.out;

  Outcome rs;
  const auto stopped = runTiny(s, "stopped", {"--set", "/roll/trial_step={\"impact_speed_m_s\": 0.005}"}, &rs);
  const auto plain = runTiny(s, "plain", {"--set", fillAtSolver});
  ASSERT_TRUE(stopped["trial_step"].is_object()) << stopped.dump();
  const auto& t = stopped["trial_step"];
  EXPECT_FALSE(t["kept"].get<bool>());
  const double tdt = t["time_step_s"].get<double>();
  EXPECT_NEAR(tdt, dt * std::pow(0.005, -0.2), 1e-12 * dt);
  EXPECT_NEAR(t["stopped_at_s"].get<double>(), t["steps"].get<double>() * tdt, 1e-12);
  EXPECT_LT(t["stopped_at_s"].get<double>(), 1.0);
  EXPECT_GT(t["approach_speed_m_s"].get<double>(), 0.005);
  EXPECT_LT(t["approach_contact_steps"].get<double>(), 50.0);
  // The contact that stopped it, at the trial's step: t_c(v) = 50 dt v^-1/5.
  EXPECT_NEAR(t["approach_contact_steps"].get<double>(), 50.0 * dt * std::pow(t["approach_speed_m_s"].get<double>(), -0.2) / tdt,
              1e-9 * 50.0);
  EXPECT_EQ(stopped["time_step_s"], base["time_step_s"]);
  EXPECT_EQ(stopped["steps"], base["steps"]);
  EXPECT_EQ(slurp(s.dir() / "stopped/roll.csv"), slurp(s.dir() / "plain/roll.csv"));
  EXPECT_NE(rs.err.find("bulkshift: warning: trial step stopped at t = "), std::string::npos) << rs.err;
  EXPECT_NE(rs.out.find("the roll ran again at the solver's step"), std::string::npos) << rs.out;

  const auto safe = runTiny(s, "safe", {"--set", "/roll/trial_step={\"impact_speed_m_s\": 0.005, \"min_contact_steps\": 20}"});
  const auto plainSafe =
      runTiny(s, "plain-safe", {"--set", "/solver={\"impact_speed_m_s\": 0.005}", "--set", fillAtSolver});
  ASSERT_TRUE(safe["trial_step"].is_object()) << safe.dump();
  EXPECT_TRUE(safe["trial_step"]["kept"].get<bool>());
  EXPECT_EQ(safe["trial_step"]["min_contact_steps"].get<double>(), 20.0);
  EXPECT_GE(safe["fastest_contact_steps"].get<double>(), 20.0);
  EXPECT_LT(safe["fastest_contact_steps"].get<double>(), 50.0);
  EXPECT_EQ(slurp(s.dir() / "safe/roll.csv"), slurp(s.dir() / "plain-safe/roll.csv"));

  Outcome rn;
  const auto none = runTiny(s, "none", {"--set", "/roll/trial_step={\"impact_speed_m_s\": 2}"}, &rn);
  EXPECT_TRUE(none["trial_step"].is_null());
  EXPECT_EQ(none["time_step_s"], base["time_step_s"]);
  EXPECT_NE(rn.err.find("roll.trial_step.impact_speed_m_s (2 m/s) gives no coarser step than solver.impact_speed_m_s (1 m/s)"),
            std::string::npos)
      << rn.err;
  const auto off = runTiny(s, "off", {"--set", "/roll/trial_step=null"});
  EXPECT_TRUE(off["trial_step"].is_null());
  EXPECT_EQ(slurp(s.dir() / "off/roll.csv"), slurp(s.dir() / "base/roll.csv")) << "null is no trial";
  const Outcome bad = s.run({"roll", "case.json", "--out", "x", "--set",
                             "/roll/trial_step={\"impact_speed_m_s\": -1, \"min_contact_steps\": 10}"});
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_NE(bad.err.find("case.json: /roll/trial_step/impact_speed_m_s: expected a number > 0, got -1"), std::string::npos)
      << bad.err;
  EXPECT_NE(bad.err.find("case.json: /roll/trial_step/min_contact_steps: expected a number >= 20, got 10"), std::string::npos)
      << bad.err;
  const Outcome missing = s.run({"roll", "case.json", "--out", "x", "--set", "/roll/trial_step={\"min_contact_steps\": 30}"});
  EXPECT_EQ(missing.code, 2) << missing.err;
  EXPECT_NE(missing.err.find("case.json: /roll/trial_step/impact_speed_m_s: expected"), std::string::npos) << missing.err;
}

// --prescribed-roll drives the hold (docs/roll.md, "Prescribed roll"): at 4 rad/s, 20 deg after
// a ramp of one period (1.571 s) and 1 deg more per period, the largest roll is the law's at its
// last crest before 2 s, t = (pi/2 + 2 pi)/4 = 1.963 s: 20 + (1.963 - 1.571)/1.571 = 20.25 deg
// (the 0.01 s samples lie within 0.01 deg of it). The case has no solver object: --threads
// makes one. Capsize is not asked (null), the wave is not used (a warning).
TEST(ExeRoll, PrescribedRollDrivesTheHold) {
  Sandbox s;
  s.write("vessel.json", kTinyVessel);
  s.write("case.json", kTinyCase);
  const Outcome r =
      s.run({"roll", "case.json", "--out", "out", "--prescribed-roll", "20", "--growth", "1", "--duration", "2", "--threads", "1"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(s.dir() / "out/result.json"));
  EXPECT_EQ(j["motion"], "prescribed");
  EXPECT_TRUE(j["capsized"].is_null());
  EXPECT_TRUE(j["amplitude_m"].is_null());
  EXPECT_EQ(j["prescribed_roll"]["amplitude_deg"].get<double>(), 20.0);
  EXPECT_EQ(j["prescribed_roll"]["growth_deg_per_period"].get<double>(), 1.0);
  EXPECT_NEAR(j["max_abs_roll_deg"].get<double>(), 20.25, 0.02);
  EXPECT_LT(j["energy_residual_fraction"].get<double>(), 0.01);
  EXPECT_TRUE(j["cargo_flow"].is_object());
  EXPECT_NE(r.out.find("roll: prescribed, granular cargo, w = 4 rad/s, amplitude 20.00 deg (+1.00 deg per period)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("capsize not simulated (the roll is prescribed)"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("wave.amplitude_m (0.01 m) is not used: the roll is prescribed"), std::string::npos) << r.err;
  // A sweep varies the wave: a prescribed roll there is refused, before anything runs.
  const Outcome sw = s.run({"sweep", "case.json", "--omega", "4", "--amplitude", "0.01", "--cargo", "granular", "--out", "sw",
                            "--set", "+/roll/prescribed/amplitude_deg=20"});
  EXPECT_EQ(sw.code, 2);
  EXPECT_EQ(sw.firstErr(), "bulkshift: error: case.json: /roll/prescribed: expected nothing (a sweep varies the wave; run a "
                           "prescribed roll with bulkshift roll), got a prescribed roll");
  EXPECT_FALSE(fs::exists(s.dir() / "sw"));
  // --growth alone is a usage error.
  const Outcome u = s.run({"roll", "case.json", "--out", "o2", "--growth", "1"});
  EXPECT_EQ(u.code, 2);
  EXPECT_EQ(u.firstErr(), "bulkshift: error: --growth: needs --prescribed-roll");
}

TEST(ExeRoll, UsageAndInputErrors) {
  Sandbox s;
  struct Case {
    std::vector<std::string> args;
    std::string line;
  };
  const std::vector<Case> cases{
      {{"roll", kExample, "--out", "o", "--cargo", "liquid"}, "bulkshift: error: --cargo: expected one of frozen|granular, got \"liquid\""},
      {{"roll", kExample, "--out", "o", "--omega", "-1"}, "bulkshift: error: --omega: expected a number > 0, got -1"},
      {{"roll", kExample, "--out", "o", "--set", "/roll/damping_ratio=2"},
       "bulkshift: error: " + kExample + ": /roll/damping_ratio: expected a number in [0, 1), got 2"},
      {{"roll", kExample, "--out", "o", "--set", "/roll/limit=\"sideways\""},
       "bulkshift: error: " + kExample +
           ": /roll/limit: expected one of \"smallest\", \"downflooding\", \"deck_edge\", \"vanishing_stability\", \"angle\", \"none\", got \"sideways\""},
      {{"roll", kExample, "--out", "o", "--set", "/fill/height_m=0.5"},
       "bulkshift: error: " + kExample + ": /fill/height_m: expected a number <= the container height 0.3, got 0.5"},
      {{"roll", kExample, "--out", "o", "--set", "/cargo/colour=\"red\""},
       "bulkshift: error: " + kExample + ": /cargo/colour: unknown key"},
  };
  for (const auto& c : cases) {
    const Outcome r = s.run(c.args);
    EXPECT_EQ(r.code, 2) << c.line;
    EXPECT_EQ(r.firstErr().substr(0, c.line.size()), c.line);
    EXPECT_TRUE(r.out.empty()) << c.line;
  }
}

TEST(ExeRoll, SigintCancels) {
  Sandbox s;
  s.write("vessel.json", kTinyVessel);
  s.write("case.json", kTinyCase);
  const Outcome r = s.run({"roll", "case.json", "--out", "out", "--duration", "100"}, 1.0);
  EXPECT_EQ(r.code, 130) << r.err;
  EXPECT_FALSE(fs::exists(s.dir() / "out/result.json"));
}

// A sweep's table carries each granular case's largest overlap (the check that the contacts
// were stiff enough for the load, docs/roll.md), fastest approach and its contact's steps, the
// step the case ran at and whether its trial step was kept (the case here has a trial at
// 0.1 m/s, which the tiny roll keeps: ExeRoll.TrialStep... above), read from the case's
// result.json: the same numbers in sweep.json, to 4 (the step 6) significant digits in
// sweep.csv; empty (null) for a frozen cargo, which has no contacts and no trial.
TEST(ExeSweep, TableCarriesEachGranularCasesLargestOverlap) {
  Sandbox s;
  s.write("vessel.json", kTinyVessel);
  s.write("case.json", kTinyCase);
  const Outcome r = s.run({"sweep", "case.json", "--omega", "4.0", "--amplitude", "0.01", "--cargo", "frozen,granular",
                           "--set", "/roll/trial_step={\"impact_speed_m_s\": 0.1}", "--out", "sw"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto g = nlohmann::json::parse(slurp(s.dir() / "sw/cases/granular_A0.01_w4/result.json"));
  ASSERT_TRUE(g["trial_step"].is_object()) << g.dump();
  ASSERT_TRUE(g["trial_step"]["kept"].get<bool>());
  const double ov = g["max_overlap_ratio"].get<double>();
  ASSERT_GT(ov, 0.0);
  const std::string csv = slurp(s.dir() / "sw/sweep.csv");
  const std::size_t eol = csv.find('\n');
  ASSERT_NE(eol, std::string::npos);
  const std::string header = csv.substr(0, eol);
  EXPECT_EQ(header.substr(header.rfind(',') + 1), "trial_step_kept") << header;
  EXPECT_NE(header.find(",max_overlap_ratio,max_approach_speed_m_s,fastest_contact_steps,time_step_s,trial_step_kept"),
            std::string::npos)
      << header;
  const double va = g["max_approach_speed_m_s"].get<double>(), steps = g["fastest_contact_steps"].get<double>();
  const double dt = g["time_step_s"].get<double>();
  ASSERT_GT(va, 0.0);
  char want[128];
  std::snprintf(want, sizeof want, ",%.4g,%.4g,%.4g,%.6g,1\n", ov, va, steps, dt);
  int frozen = 0, granular = 0;
  for (std::size_t a = eol + 1, b; (b = csv.find('\n', a)) != std::string::npos; a = b + 1) {
    const std::string line = csv.substr(a, b - a + 1);
    if (line.rfind("granular,", 0) == 0) {
      ++granular;
      EXPECT_EQ(line.substr(line.size() - std::strlen(want)), want) << line;
    } else {
      ++frozen;
      EXPECT_EQ(line.substr(line.size() - 2), ",\n") << line;
    }
  }
  EXPECT_EQ(frozen, 1);
  EXPECT_EQ(granular, 1);
  const auto j = nlohmann::json::parse(slurp(s.dir() / "sw/sweep.json"));
  for (const auto& c : j["cases"]) {
    if (c["cargo"] == "granular") {
      EXPECT_EQ(c["max_overlap_ratio"].get<double>(), ov);
      EXPECT_EQ(c["max_overlap_time_s"].get<double>(), g["max_overlap_time_s"].get<double>());
      EXPECT_EQ(c["max_approach_speed_m_s"].get<double>(), va);
      EXPECT_EQ(c["fastest_contact_steps"].get<double>(), steps);
      EXPECT_EQ(c["time_step_s"].get<double>(), dt);
      EXPECT_EQ(c["trial_step"], g["trial_step"]);
    } else {
      EXPECT_TRUE(c["trial_step"].is_null()) << c.dump();
      EXPECT_TRUE(c["max_overlap_ratio"].is_null()) << c.dump();
      EXPECT_TRUE(c["max_approach_speed_m_s"].is_null()) << c.dump();
      EXPECT_TRUE(c["fastest_contact_steps"].is_null()) << c.dump();
    }
  }
}

// Fills: an ensemble over packings. The first fill is the case itself (a finished sweep is
// extended, not rerun); fill k is the case with /fill/seed + k, exactly; a frozen block cargo
// is not poured and has one row; the statistics are those of the fills' own results (mean,
// sample standard deviation, t_{0.975,2} = 4.303 times s / sqrt(3)), computed here again.
TEST(ExeSweep, FillsMakeAnEnsembleWhoseFirstFillIsTheCaseItself) {
  Sandbox s;
  s.write("vessel.json", kTinyVessel);
  s.write("case.json", kTinyCase);
  const std::vector<std::string> grid{"sweep", "case.json", "--omega", "4.0", "--amplitude", "0.01", "--cargo", "frozen,granular"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = grid;
    a.insert(a.end(), extra.begin(), extra.end());
    return s.run(a);
  };
  const Outcome plain = with({"--out", "sw"});
  ASSERT_EQ(plain.code, 0) << plain.err;
  // The progress counts the granular case's cost only (a frozen roll is well under 1e-3 of
  // it): the frozen case's finish leaves the sweep at 0 %, not at half way.
  EXPECT_NE(plain.err.find("bulkshift: frozen_A0.01_w4   0.0% ("), std::string::npos) << plain.err;
  EXPECT_NE(plain.err.find("bulkshift: granular_A0.01_w4 100.0% ("), std::string::npos) << plain.err;
  EXPECT_FALSE(fs::exists(s.dir() / "sw/ensemble.csv"));
  const std::string plainGranular = slurp(s.dir() / "sw/cases/granular_A0.01_w4/roll.csv");
  const Outcome ens = with({"--seeds", "3", "--jobs", "2", "--out", "sw"});
  ASSERT_EQ(ens.code, 0) << ens.err;
  EXPECT_NE(ens.out.find("4 cases (2 run, 2 resumed)"), std::string::npos) << ens.out;
  EXPECT_NE(ens.out.find("ensembles over 3 fills"), std::string::npos) << ens.out;
  EXPECT_EQ(slurp(s.dir() / "sw/cases/granular_A0.01_w4/roll.csv"), plainGranular);
  // Fill 2 (seed 4) is the plain case at seed 4, byte for byte.
  const Outcome four = s.run({"sweep", "case.json", "--omega", "4.0", "--amplitude", "0.01", "--cargo", "granular", "--set",
                              "/fill/seed=4", "--out", "s4"});
  ASSERT_EQ(four.code, 0) << four.err;
  EXPECT_TRUE(slurp(s.dir() / "s4/cases/granular_A0.01_w4/roll.csv") == slurp(s.dir() / "sw/cases/granular_A0.01_w4_seed4/roll.csv"));
  const auto r4 = nlohmann::json::parse(slurp(s.dir() / "sw/cases/granular_A0.01_w4_seed4/result.json"));
  EXPECT_EQ(r4["case_document"]["fill"]["seed"], 4);

  const auto j = nlohmann::json::parse(slurp(s.dir() / "sw/sweep.json"));
  EXPECT_EQ(j["fills_per_case"], 3);
  ASSERT_EQ(j["cases"].size(), 4u);
  EXPECT_TRUE(j["cases"][0]["fill_seed"].is_null());  // frozen block: not poured
  for (int k = 0; k < 3; ++k) EXPECT_EQ(j["cases"][1 + k]["fill_seed"], 2 + k);
  ASSERT_EQ(j["ensembles"].size(), 2u);
  const auto& fz = j["ensembles"][0];
  EXPECT_EQ(fz["fills"], 1);
  EXPECT_TRUE(fz["max_abs_roll_deg"]["std"].is_null());
  EXPECT_EQ(fz["max_abs_roll_deg"]["mean"], j["cases"][0]["max_abs_roll_deg"]);
  const auto& g = j["ensembles"][1];
  EXPECT_EQ(g["cargo"], "granular");
  {  // stdout's ensemble row: mean +/- half-width of the peak, then the worst fill's peak
    char peak[96];
    std::snprintf(peak, sizeof peak, "%.2f +/- %.2f %7.2f", g["max_abs_roll_deg"]["mean"].get<double>(),
                  g["max_abs_roll_deg"]["ci95_half_width"].get<double>(), g["max_abs_roll_deg"]["max"].get<double>());
    EXPECT_NE(ens.out.find(peak), std::string::npos) << peak << "\n" << ens.out;
  }
  EXPECT_EQ(g["fills"], 3);
  EXPECT_EQ(g["finished"], 3);
  EXPECT_EQ(g["folders"][2], "cases/granular_A0.01_w4_seed4");
  const std::string csv = slurp(s.dir() / "sw/ensemble.csv");
  const std::string head = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(head.rfind("cargo,omega_rad_per_s,amplitude_m,fills,finished,capsized,max_abs_roll_deg_mean,", 0), 0u) << head;
  for (const char* q : {"max_abs_roll_deg", "mean_roll_amplitude_deg", "roll_bias_deg"}) {
    double v[3], sum = 0;
    for (int k = 0; k < 3; ++k) {
      const auto r = nlohmann::json::parse(
          slurp(s.dir() / "sw/cases" / (k == 0 ? std::string("granular_A0.01_w4") : "granular_A0.01_w4_seed" + std::to_string(2 + k)) /
                "result.json"));
      v[k] = r[q].get<double>();
      EXPECT_EQ(g[q]["per_fill"][k].get<double>(), v[k]) << q;
      sum += v[k];
    }
    // Different packings give different rolls: an ensemble of one run three times would not.
    EXPECT_TRUE(v[0] != v[1] && v[1] != v[2]) << q;
    const double mean = sum / 3, sd = std::sqrt(((v[0] - mean) * (v[0] - mean) + (v[1] - mean) * (v[1] - mean) +
                                                 (v[2] - mean) * (v[2] - mean)) / 2);
    // Same operations, possibly in another order: to round-off.
    EXPECT_NEAR(g[q]["mean"].get<double>(), mean, 1e-12) << q;
    EXPECT_NEAR(g[q]["std"].get<double>(), sd, 1e-12) << q;
    EXPECT_NEAR(g[q]["ci95_half_width"].get<double>(), 4.302653 * sd / std::sqrt(3.0), 1e-6 * sd) << q;
    EXPECT_EQ(g[q]["min"].get<double>(), *std::min_element(v, v + 3)) << q;
    EXPECT_EQ(g[q]["max"].get<double>(), *std::max_element(v, v + 3)) << q;
    char want[96];
    std::snprintf(want, sizeof want, ",%.4f,%.4f", mean, sd);
    if (std::string(q) == "max_abs_roll_deg") {
      const std::string row = csv.substr(csv.find("granular,4,0.01,3,3,0,"));
      EXPECT_EQ(row.find(want), std::string("granular,4,0.01,3,3,0").size()) << row << " / " << want;
    }
  }
  // The table's rows carry the seed (empty for the frozen block).
  const std::string table = slurp(s.dir() / "sw/sweep.csv");
  EXPECT_NE(table.find("\nfrozen,4,0.01,,done,"), std::string::npos) << table;
  EXPECT_NE(table.find("\ngranular,4,0.01,3,done,"), std::string::npos) << table;

  const Outcome none = with({"--seeds", "0", "--out", "bad"});
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("--seeds: expected an integer from 1 to 1000, got 0"), std::string::npos) << none.err;
}

// A sweep pours each fill once (assess::PackingCache): the cases that share a fill take its
// packing, and give the same bytes as a case that poured its own (the pour is deterministic).
// One job, so the first case has poured before the second starts; with fills, one packing per
// seed.
TEST(ExeSweep, EachFillIsPouredOnceAndGivesTheSameBytes) {
  Sandbox s;
  s.write("vessel.json", kTinyVessel);
  s.write("case.json", kTinyCase);
  const Outcome both = s.run({"sweep", "case.json", "--omega", "4.0,4.4", "--amplitude", "0.01", "--cargo", "granular",
                              "--jobs", "1", "--out", "both"});
  ASSERT_EQ(both.code, 0) << both.err;
  EXPECT_NE(both.out.find("2 cases (2 run, 0 resumed), 1 packing poured"), std::string::npos) << both.out;
  const Outcome alone = s.run({"sweep", "case.json", "--omega", "4.4", "--amplitude", "0.01", "--cargo", "granular",
                               "--out", "alone"});
  ASSERT_EQ(alone.code, 0) << alone.err;
  EXPECT_NE(alone.out.find("1 cases (1 run, 0 resumed), 1 packing poured"), std::string::npos) << alone.out;
  const fs::path c = "cases/granular_A0.01_w4.4";
  EXPECT_TRUE(slurp(s.dir() / "both" / c / "roll.csv") == slurp(s.dir() / "alone" / c / "roll.csv"));
  auto result = [&](const char* dir) {
    auto j = nlohmann::json::parse(slurp(s.dir() / dir / c / "result.json"));
    j.erase("wall_seconds");
    return j;
  };
  EXPECT_EQ(result("both"), result("alone"));
  // Two fills at two frequencies: two packings for four cases.
  const Outcome fills = s.run({"sweep", "case.json", "--omega", "4.0,4.4", "--amplitude", "0.01", "--cargo", "granular",
                               "--seeds", "2", "--jobs", "1", "--out", "fills"});
  ASSERT_EQ(fills.code, 0) << fills.err;
  EXPECT_NE(fills.out.find("4 cases (4 run, 0 resumed), 2 packings poured"), std::string::npos) << fills.out;
  EXPECT_TRUE(slurp(s.dir() / "fills" / c / "roll.csv") == slurp(s.dir() / "alone" / c / "roll.csv"));
}

TEST(ExeSweep, ParallelResumableAndIndependentOfJobs) {
  Sandbox s;
  const std::vector<std::string> base{"sweep", kExample, "--omega", "4.0:4.4:0.2", "--amplitude", "0.005,0.01",
                                      "--cargo", "frozen", "--duration", "10"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = base;
    a.insert(a.end(), extra.begin(), extra.end());
    return s.run(a);
  };
  const Outcome one = with({"--jobs", "1", "--out", "one"});
  ASSERT_EQ(one.code, 0) << one.err;
  const Outcome two = with({"--jobs", "2", "--out", "two"});
  ASSERT_EQ(two.code, 0) << two.err;
  EXPECT_NE(one.out.find("6 cases (6 run, 0 resumed)"), std::string::npos) << one.out;
  // The same table whatever the number of jobs (each case is independent and deterministic).
  EXPECT_EQ(slurp(s.dir() / "one/sweep.csv"), slurp(s.dir() / "two/sweep.csv"));
  for (const char* f : {"one/sweep.json", "one/response_frozen.svg", "one/histories_A0.01.svg"})
    EXPECT_TRUE(fs::exists(s.dir() / f)) << f;
  // A finished case is not run again.
  fs::remove_all(s.dir() / "one/cases/frozen_A0.01_w4.2");
  const Outcome again = with({"--jobs", "2", "--out", "one"});
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("6 cases (1 run, 5 resumed)"), std::string::npos) << again.out;
  const Outcome bad = s.run({"sweep", kExample, "--omega", "4:3:0.1", "--amplitude", "0.01", "--out", "x"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.firstErr(), "bulkshift: error: --omega: expected LO:HI:STEP with HI >= LO and STEP > 0, got \"4:3:0.1\"");
}
