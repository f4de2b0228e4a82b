// The bad-input catalogue (issue 7): every malformed or hostile input in tests/bad_inputs/
// run through the `bulkshift` executable. Each must end with exit code 2 and a clear error
// line ("bulkshift: error: <file>: <pointer>: ..."), within a timeout (no hang), without a
// crash (no signal, no sanitizer report), and without leaving a result that looks complete
// in the --out folder. Checkpoints have no reader on the command line: their catalogue is
// tests/core/checkpoint_bad_input_test.cpp. The inputs are made by
// tests/bad_inputs/generate.py (committed; the script documents each one).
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
const std::string kInputs = kSource + "/tests/bad_inputs";

/// Seconds a rejected input may take: every one of them is refused before any simulation
/// (they take well under a second; the margin is for a sanitizer build on a busy machine).
constexpr double kTimeoutS = 60.0;

using exe::Outcome;
using exe::slurp;

/// Runs bulkshift with `args` in `dir`, killing it after kTimeoutS.
Outcome run(const fs::path& dir, const std::vector<std::string>& args) { return exe::run(dir, args, -1.0, kTimeoutS); }

/// One entry of the catalogue. In `args`, "{IN}" is replaced by the absolute path of
/// tests/bad_inputs/<input>, "{OUT}" by the --out folder (inside the sandbox), "{BIG}" by a
/// --set value nested 50000 arrays deep.
struct BadInput {
  const char* input;              ///< path under tests/bad_inputs
  std::vector<std::string> args;  ///< the command line
  int exit;                       ///< expected exit code
  const char* message;            ///< a substring of the expected stderr (after "{IN}" substitution)
};

// clang-format off
const std::vector<BadInput> kCatalogue = {
  // ---- material files: bulkshift collide --material FILE --------------------------------
  {"material/wrong_type_density.json",    {"collide", "--material", "{IN}"}, 2, "{IN}: /density_kg_m3: expected a number > 0, got \"heavy\""},
  {"material/negative_density.json",      {"collide", "--material", "{IN}"}, 2, "{IN}: /density_kg_m3: expected a number > 0, got -1310"},
  {"material/nan_string_restitution.json",{"collide", "--material", "{IN}"}, 2, "{IN}: /restitution: expected a number in (0, 1], got \"NaN\""},
  {"material/huge_exponent_modulus.json", {"collide", "--material", "{IN}"}, 2, "{IN}: invalid JSON at line 1, column 23: number overflow parsing '1e999'"},
  {"material/negative_huge_exponent.json",{"collide", "--material", "{IN}"}, 2, "{IN}: invalid JSON at line 1, column 14: number overflow parsing '-1e999'"},
  {"material/poisson_half.json",          {"collide", "--material", "{IN}"}, 2, "{IN}: /poisson_ratio: expected a number in (-1, 0.5), got 0.5"},
  {"material/not_an_object.json",         {"collide", "--material", "{IN}"}, 2, "{IN}: expected a material object, got [1,2]"},
  {"material/empty.json",                 {"collide", "--material", "{IN}"}, 2, "{IN}: invalid JSON at line 1, column 1"},
  {"material/dynamic_above_static.json",  {"collide", "--material", "{IN}"}, 2, "{IN}: /friction_dynamic: expected a number <= friction_static (0.3), got 0.6"},
  {"material/unknown_key.json",           {"collide", "--material", "{IN}"}, 2, "{IN}: /frictoin: unknown key (did you mean \"friction\"?)"},
  {"material/truncated.json",             {"collide", "--material", "{IN}"}, 2, "{IN}: invalid JSON at line 1, column 37"},
  {"material/invalid_utf8.json",          {"collide", "--material", "{IN}"}, 2, "{IN}: invalid JSON at line 1, column 11: syntax error while parsing value - invalid string: ill-formed UTF-8 byte"},
  {"material/deep_nesting.json",          {"collide", "--material", "{IN}"}, 2, "{IN}: invalid JSON at line 1, column 257: nested deeper than 256 arrays or objects"},
  // ---- pour cases: bulkshift pour FILE --out DIR ----------------------------------------
  {"case/missing_fill.json",              {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /fill: expected a fill object with height_m or mass_kg, got nothing"},
  {"case/wrong_type_fill_height.json",    {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /fill/height_m: expected a number > 0, got \"high\""},
  {"case/negative_diameter.json",         {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /particles/size/d_min_m: expected a number > 0, got -0.003"},
  {"case/zero_particles.json",            {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /fill/mass_kg: expected a fill of at least one particle (the mean particle is "},
  {"case/fill_mass_1e12_particles.json",  {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /fill/mass_kg: the fill needs 5.3462e+14 particles, more than the 5e7 this build allows (got 10000000000.0)"},
  {"case/huge_box_fill_height.json",      {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /fill/height_m: the fill needs 1.29495e+15 particles, more than the 5e7 this build allows (got 100000.0)"},
  {"case/polygon_self_intersecting.json", {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /container/walls/0/points_m: expected a closed polygon whose edges do not cross"},
  {"case/polygon_open_interior.json",     {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /container/interior_m: expected an array of at least 3 points [x, y], got [[0,0],[0.03,0]]"},
  {"case/polygon_bowtie_interior.json",   {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /container/interior_m: expected a simple polygon with a non-zero area"},
  {"case/particles_larger_than_hold.json",{"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /particles/size: expected particles smaller than the container (0.03 m x 0.04 m), got a largest diameter of 0.06 m"},
  {"case/time_step_above_stability.json", {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /solver/time_step_s: expected a time step <= the stability limit t_c/2 = "},
  {"case/contact_time_fraction_above_stability.json", {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /solver/contact_time_fraction: expected a fraction >= 2, the stability limit t_c/2 (the step is t_c / this; t_c = "},
  {"case/gravity_zero.json",              {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /gravity_m_s2: expected a non-zero vector [gx, gy], got [0,0]"},
  {"case/gravity_nan_string.json",        {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /gravity_m_s2: expected a point [x, y] of two numbers, got [\"NaN\",-9.81]"},
  {"case/gravity_huge_exponent.json",     {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: invalid JSON at line 18, column 22: number overflow parsing '-1e999'"},
  {"case/threads_zero.json",              {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /solver/threads: expected an integer in [1, 256], got 0"},
  {"case/seed_fraction.json",             {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /fill/seed: expected an integer >= 0, got 2.5"},
  {"case/duplicate_key.json",             {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /fill/height_m: duplicate key"},
  {"case/missing_material_file.json",     {"pour", "{IN}", "--out", "{OUT}"}, 2, "/no-such-material.json: cannot open: No such file or directory"},
  {"case/material_is_folder.json",        {"pour", "{IN}", "--out", "{OUT}"}, 2, "cannot open: Is a directory"},
  {"case/not_an_object.json",             {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: expected a case object, got \"just a string\""},
  {"case/discrete_empty.json",            {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /particles/size/diameters_m: expected a non-empty array of diameters > 0, got []"},
  {"case/fractions_not_one.json",         {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /particles/size/fractions: expected fractions that sum to 1"},
  {"case/frames_negative.json",           {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /output/frames: expected an integer in [0, 1000000], got -1"},
  {"case/fill_above_container.json",      {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /fill/height_m: expected a number <= the container height 0.04, got 0.5"},
  {"case/polygon_point_nan_string.json",  {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /container/walls/0/points_m/1: expected a point [x, y] of two numbers, got [0,\"NaN\"]"},
  {"case/deep_nesting_in_field.json",     {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: invalid JSON at line 1, column 265: nested deeper than 256 arrays or objects"},
  {"case/deep_nesting_objects.json",      {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: invalid JSON at line 1, column 1281: nested deeper than 256 arrays or objects"},
  {"case/trailing_comma.json",            {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: invalid JSON at line 1, column 29"},
  {"case/nul_bytes.json",                 {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: invalid JSON at line 1, column 10"},
  // --set values: NaN, Inf and huge exponents are not JSON numbers, so they arrive as strings.
  {"case/tiny.json", {"pour", "{IN}", "--out", "{OUT}", "--set", "/fill/height_m=NaN"},       2, "{IN}: /fill/height_m: expected a number > 0, got \"NaN\""},
  {"case/tiny.json", {"pour", "{IN}", "--out", "{OUT}", "--set", "/fill/height_m=1e999"},     2, "{IN}: /fill/height_m: expected a number > 0, got \"1e999\""},
  {"case/tiny.json", {"pour", "{IN}", "--out", "{OUT}", "--set", "/gravity_m_s2=[0,-Infinity]"}, 2, "{IN}: /gravity_m_s2: expected a point [x, y] of two numbers, got \"[0,-Infinity]\""},
  {"case/tiny.json", {"pour", "{IN}", "--out", "{OUT}", "--set", "/fill/seed=-inf"},         2, "{IN}: /fill/seed: expected an integer >= 0, got \"-inf\""},
  {"case/tiny.json", {"pour", "{IN}", "--out", "{OUT}", "--set", "/fill={BIG}"},              2, "{IN}: /fill: cannot --set: the value is nested deeper than 256 arrays or objects"},
  {"case/tiny.json", {"pour", "{IN}", "--out", "{OUT}", "--set", "/fill={\"mass_kg\": 1e300}"}, 2, "{IN}: /fill/mass_kg: the fill needs 5.3462e+304 particles, more than the 5e7 this build allows (got 1e+300)"},
  // ---- tilt cases: bulkshift tilt FILE --out DIR ----------------------------------------
  {"case/viscous_gamma_s_above_step_limit.json", {"pour", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /material/gamma_s: expected a tangential damping the time step can integrate (gamma_s dt / m_t <= 2; here "},
  {"tilt/max_angle_95.json",              {"tilt", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /tilt/max_angle_deg: expected a number in (0, 89], got 95"},
  {"tilt/seeds_zero.json",                {"tilt", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /tilt/seeds: expected an integer in [1, 1000], got 0"},
  {"tilt/seeds_1e9.json",                 {"tilt", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /tilt/seeds: expected an integer in [1, 1000], got 1000000000.0"},
  {"tilt/rate_wrong_type.json",           {"tilt", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /tilt/rate_deg_per_s: expected a number > 0, got \"fast\""},
  {"tilt/not_an_object.json",             {"tilt", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /tilt: expected a tilt object, got [1,2,3]"},
  {"tilt/seeds_negative_in_list.json",    {"tilt", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /tilt/seeds: expected a count 1..1000 or a non-empty array of seeds (integers >= 0), got [1,-2]"},
  {"tilt/seeds_twice.json",               {"tilt", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /tilt/seeds: expected seeds given once each (1 is given twice), got [1,2,1]"},
  {"tilt/vtk_frames_huge.json",           {"tilt", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /tilt/output/vtk_frames: expected an integer in [0, 100000], got 1000000000000.0"},
  {"tilt/rate_huge_exponent.json",        {"tilt", "{IN}", "--out", "{OUT}"}, 2, "number overflow parsing '1e400'"},
  {"tilt/step_above_max.json",            {"tilt", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /tilt/step_deg: expected a number > 0 and <= max_angle_deg (50), got 60"},
  {"tilt/max_angle_95.json", {"tilt", "{IN}", "--out", "{OUT}", "--set", "/tilt/max_angle_deg=NaN"}, 2, "{IN}: /tilt/max_angle_deg: expected a number in (0, 89], got \"NaN\""},
  // ---- vessels: bulkshift hydrostatics FILE --out DIR -----------------------------------
  {"vessel/hold_self_intersecting.json",  {"hydrostatics", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /holds/0/points_m: expected a simple polygon"},
  {"vessel/hold_open_two_points.json",    {"hydrostatics", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /holds/0/points_m: expected an array of at least 3 points [x, y]"},
  {"vessel/negative_beam.json",           {"hydrostatics", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /hull/beam_m: expected a number > 0, got -0.34"},
  {"vessel/draft_above_depth.json",       {"hydrostatics", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /hull/draft_m: expected a number in (0, 0.3) (between the keel and the deck), got 0.5"},
  {"vessel/missing_hull.json",            {"hydrostatics", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /hull: expected a hull object with \"kind\" box, midship or polygon, got nothing"},
  {"vessel/nan_string_length.json",       {"hydrostatics", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /length_m: expected a number > 0, got \"NaN\""},
  {"vessel/unknown_hull_kind.json",       {"hydrostatics", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /hull/kind: expected \"box\", \"midship\" or \"polygon\", got \"catamaran\""},
  {"vessel/hold_outside_hull.json",       {"hydrostatics", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /holds/0/points_m/0: expected a hold inside the hull's breadth [-0.17, 0.17] m and above its keel (y >= 0 m), got [1.0,1.0]"},
  {"vessel/huge_exponent_mass.json",      {"hydrostatics", "{IN}", "--out", "{OUT}"}, 2, "{IN}: invalid JSON at line 1, column 166: number overflow parsing '1e999'"},
  {"vessel/deep_nesting.json",            {"hydrostatics", "{IN}", "--out", "{OUT}"}, 2, "{IN}: invalid JSON at line 1, column 266: nested deeper than 256 arrays or objects"},
  // ---- bench beds: bulkshift bench --bed FILE ----------------------------------------------
  {"bench/duplicate_centre.txt",          {"bench", "--bed", "{IN}", "--steps", "1"}, 2, "{IN}: line 4: expected a centre of its own, got line 2's (0.01, 0.01)"},
  {"bench/garbage_line.txt",              {"bench", "--bed", "{IN}", "--steps", "1"}, 2, "{IN}: line 3: expected 'id x y radius' (m), got \"2 0.02 oops 0.0015\""},
  {"bench/negative_radius.txt",           {"bench", "--bed", "{IN}", "--steps", "1"}, 2, "{IN}: line 3: expected a radius > 0 (m), got -0.0015"},
  {"bench/outside_box.txt",               {"bench", "--bed", "{IN}", "--steps", "1"}, 2, "{IN}: line 3: expected a centre inside the box (xlo < x < xhi, y > ylo), got (0.2, 0.01)"},
  {"bench/no_particles.txt",              {"bench", "--bed", "{IN}", "--steps", "1"}, 2, "{IN}: expected at least one particle line 'id x y radius' (m)"},
  // ---- roll cases: bulkshift roll FILE --out DIR (vessel.json beside them) ---------------
  {"roll/missing_vessel_file.json",       {"roll", "{IN}", "--out", "{OUT}"}, 2, "/no-such-vessel.json: cannot open: No such file or directory"},
  {"roll/negative_omega.json",            {"roll", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /wave/omega_rad_per_s: expected a number > 0, got -4.0"},
  {"roll/duration_1e12.json",             {"roll", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /roll/duration_s: expected a number in (0, 100000], got 1000000000000.0"},
  {"roll/time_step_tiny.json",            {"roll", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /roll/time_step_s: expected at most 1e9 steps (duration_s / time_step_s; 50 s / 1e-15 s), got 1e-15"},
  {"roll/critical_duration_1e12.json",    {"roll", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /margins/critical_amplitude/duration_s: expected a number in (0, 100000], got 1000000000000.0"},
  {"roll/critical_duration_many_samples.json", {"roll", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /margins/critical_amplitude/duration_s: expected at most 1e7 samples (duration_s / roll.sample_interval_s; 100000 s / 0.001 s), got 100000.0"},
  {"roll/sample_interval_tiny.json",      {"roll", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /roll/duration_s: expected at most 1e7 samples"},
  {"roll/sample_interval_zero.json",      {"roll", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /roll/sample_interval_s: expected a number > 0, got 0"},
  {"roll/flow_shift_negative.json",       {"roll", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /roll/flow_shift_diameters: expected a number > 0, got -0.1"},
  {"roll/prescribed_frozen_cargo.json",   {"roll", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /cargo/mode: expected \"granular\" (roll.prescribed drives a granular cargo; a frozen one has nothing to predict), got \"frozen\""},
  {"roll/prescribed_amplitude_95.json",   {"roll", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /roll/prescribed/amplitude_deg: expected a number in (0, 90), got 95"},
  {"roll/prescribed_growth_past_90.json", {"roll", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /roll/prescribed/growth_deg_per_period: expected an amplitude below 90 deg at the end of the run (it reaches "},
  {"roll/prescribed_with_initial_heel.json", {"roll", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /roll/initial_heel_deg: expected 0 or nothing (the roll is prescribed: it starts upright), got 5"},
  {"roll/prescribed_amplitude_95.json",   {"sweep", "{IN}", "--omega", "4", "--amplitude", "0.01", "--cargo", "granular", "--out", "{OUT}"}, 2, "/roll/prescribed/amplitude_deg: expected a number in (0, 90), got 95"},
  // a sweep's grid values name its case folders, to 5 significant digits: one folder for two cases is refused
  {"roll/negative_omega.json",            {"sweep", "{IN}", "--omega", "4.0,4", "--amplitude", "0.01", "--cargo", "frozen", "--out", "{OUT}"}, 2, "--omega: expected values distinct to 5 significant digits (they name each case's folder), got 4 twice"},
  {"roll/negative_omega.json",            {"sweep", "{IN}", "--omega", "4", "--amplitude", "0.01,0.0100000001", "--cargo", "frozen", "--out", "{OUT}"}, 2, "--amplitude: expected values distinct to 5 significant digits (they name each case's folder), got 0.01 and 0.0100000001"},
  {"roll/negative_omega.json",            {"sweep", "{IN}", "--omega", "4", "--amplitude", "0.01", "--cargo", "frozen,granular,frozen", "--out", "{OUT}"}, 2, "--cargo: expected each cargo once (frozen, granular), got frozen twice"},
  {"roll/negative_omega.json",            {"sweep", "{IN}", "--omega", "4", "--amplitude", "0.01", "--cargo", "granular", "--seeds", "1001", "--out", "{OUT}"}, 2, "--seeds: expected an integer from 1 to 1000, got 1001"},
  {"roll/particles_larger_than_hold.json",{"roll", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /particles/size: expected particles smaller than the container (0.34 m x 0.3 m), got a largest diameter of 0.6 m"},
  {"roll/time_step_above_stability.json", {"roll", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /solver/time_step_s: expected a time step <= the stability limit t_c/2 = "},
  {"roll/unknown_hold.json",              {"roll", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /hold: expected a hold name of the vessel (\"hold\") or an index 0..0, got \"no such hold\""},
  {"roll/granular_fill_mass_huge.json",   {"roll", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /fill/mass_kg: the fill needs 1.15478e+13 particles, more than the 5e7 this build allows (got 1000000000.0)"},
  {"roll/deep_nesting.json",              {"roll", "{IN}", "--out", "{OUT}"}, 2, "{IN}: invalid JSON at line 1, column 265: nested deeper than 256 arrays or objects"},
  {"roll/negative_omega.json", {"roll", "{IN}", "--out", "{OUT}", "--omega", "nan"},          2, "--omega: expected a number > 0, got nan"},
  {"roll/negative_omega.json", {"roll", "{IN}", "--out", "{OUT}", "--duration", "inf"},       2, "--duration: expected a number > 0, got inf"},
  {"roll/negative_omega.json", {"roll", "{IN}", "--out", "{OUT}", "--checkpoint-interval", "-5"}, 2, "--checkpoint-interval: expected a number >= 0, got -5"},
  // ---- loading conditions: bulkshift assess FILE --out DIR ------------------------------
  {"condition/missing_ship.json",         {"assess", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /ship: expected a ship object, got nothing"},
  {"condition/negative_mass.json",        {"assess", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /loading/masses/0/mass_t: expected a number > 0, got -42000"},
  {"condition/missing_vessel_file.json",  {"assess", "{IN}", "--out", "{OUT}"}, 2, "/no-such-vessel.json: cannot open: No such file or directory"},
  {"condition/fill_mass_huge.json",       {"assess", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /holds/0/fill/mass_t: expected at most the hold's volume"},
  {"condition/wrong_type_holds.json",     {"assess", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /holds: expected a list of holds, got \"hold 3\""},
  {"condition/unknown_vessel_hold.json",  {"assess", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /holds/0/vessel_hold: expected a hold of the vessel"},
  {"condition/nan_string_kg.json",        {"assess", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /loading/masses/1/kg_m: expected a number, got \"NaN\""},
  {"condition/bad_date.json",             {"assess", "{IN}", "--out", "{OUT}"}, 2, "{IN}: /date: expected a date YYYY-MM-DD, got \"2025-13-45\""},
  {"condition/negative_mass.json", {"assess", "{IN}", "--out", "{OUT}", "--set", "/loading/masses/0/mass_t=Infinity"}, 2, "{IN}: /loading/masses/0/mass_t: expected a number > 0, got \"Infinity\""},
  // ---- rule catalogues: bulkshift rules list --catalogue DIR ----------------------------
  {"rules/unknown_fact",                  {"rules", "list", "--catalogue", "{IN}"}, 2, "{IN}/bad/1/rules/bad.rule.json: /check/attained: column 1: unknown fact \"ship.no_such_fact_m\""},
  {"rules/invalid_json",                  {"rules", "list", "--catalogue", "{IN}"}, 2, "{IN}/bad/1/rules/bad.rule.json: /: not valid JSON"},
  {"rules/huge_exponent",                 {"rules", "list", "--catalogue", "{IN}"}, 2, "{IN}/bad/1/rules/bad.rule.json: /: not valid JSON: [json.exception.out_of_range.406] number overflow parsing '1e999'"},
  {"rules/deep_nesting",                  {"rules", "list", "--catalogue", "{IN}"}, 2, "{IN}/bad/1/rules/bad.rule.json: /: is an array; expected a rule object"},
  {"rules/manifest_missing_code",         {"rules", "list", "--catalogue", "{IN}"}, 2, "{IN}/bad/1/manifest.json: /code: missing field; expected a string"},
  {"rules/facts_not_json",                {"rules", "list", "--catalogue", "{IN}"}, 2, "{IN}/facts.json: /: not valid JSON"},
  {"rules/wrong_type_id",                 {"rules", "list", "--catalogue", "{IN}"}, 2, "{IN}/bad/1/rules/bad.rule.json: /id: is a number (42); expected a string"},
  {"rules/deep_expression",               {"rules", "list", "--catalogue", "{IN}"}, 2, "{IN}/bad/1/rules/bad.rule.json: /applicability: column 1001: longer than 1000 tokens"},
};
// clang-format on

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

/// Files that would make a rejected run look finished.
const char* const kResultNames[] = {"result.json", "summary.json", "checkpoint.bin", "report.json", "report.html",
                                    "hydrostatics.json", "gz.csv"};

class BadInputs : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = fs::temp_directory_path() / ("bulkshift_bad_inputs_" + std::to_string(::getpid()));
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  void TearDown() override { fs::remove_all(m_dir); }
  fs::path m_dir;
};

}  // namespace

TEST_F(BadInputs, CatalogueHoldsAtLeastFortyInputsOverEveryReader) {
  EXPECT_GE(kCatalogue.size(), 40u);
  for (const char* reader : {"material/", "case/", "tilt/", "vessel/", "roll/", "condition/", "rules/"}) {
    std::size_t n = 0;
    for (const auto& c : kCatalogue) n += std::string(c.input).rfind(reader, 0) == 0;
    EXPECT_GE(n, 5u) << reader;
  }
  // Every file of tests/bad_inputs is in the table (or is a helper: the vessel of the roll
  // cases, the valid base of the --set entries, the checkpoints of the core test).
  for (const auto& e : fs::recursive_directory_iterator(kInputs)) {
    if (!e.is_regular_file() || (e.path().extension() != ".json" && e.path().extension() != ".txt")) continue;
    const std::string rel = fs::relative(e.path(), kInputs).string();
    if (rel.rfind("rules/", 0) == 0 || rel == "roll/vessel.json") continue;
    bool found = false;
    for (const auto& c : kCatalogue) found = found || rel == c.input;
    EXPECT_TRUE(found) << rel << " is not in the catalogue table";
  }
}

TEST_F(BadInputs, EachIsRefusedWithExitTwoAClearMessageAndNoResult) {
  const std::string big = std::string(50000, '[') + std::string(50000, ']');
  int k = 0;
  for (const auto& c : kCatalogue) {
    const std::string in = kInputs + "/" + c.input;
    ASSERT_TRUE(fs::exists(in)) << in;
    const fs::path out = m_dir / ("out" + std::to_string(k++));
    std::vector<std::string> args;
    std::string joined;
    for (const auto& a : c.args) {
      args.push_back(replaceAll(replaceAll(replaceAll(a, "{IN}", in), "{OUT}", out.string()), "{BIG}", big));
      joined += (a == "/fill={BIG}" ? "/fill=[[[...]]]" : args.back()) + " ";
    }
    const Outcome r = run(m_dir, args);
    SCOPED_TRACE(std::string(c.input) + ": bulkshift " + joined);
    EXPECT_FALSE(r.timedOut) << "hang: killed after " << kTimeoutS << " s";
    EXPECT_LT(r.code, 128) << "crash (signal " << r.code - 128 << ")\n" << r.err;
    EXPECT_EQ(r.code, c.exit) << r.err;
    const std::string expected = replaceAll(c.message, "{IN}", in);
    EXPECT_NE(r.err.find("bulkshift: error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << "expected in stderr: " << expected << "\nstderr:\n" << r.err;
    EXPECT_EQ(r.err.find("AddressSanitizer"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("runtime error:"), std::string::npos) << r.err;  // UBSan
    for (const char* name : kResultNames) EXPECT_FALSE(fs::exists(out / name)) << name << " left in --out";
    // Nothing at all is written for an input refused before the run.
    if (fs::exists(out)) {
      EXPECT_TRUE(fs::is_empty(out)) << "partial output left in " << out;
    }
  }
}
