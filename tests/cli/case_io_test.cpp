// Case and material files (assess/src/case_io.cpp): the mapping onto the core specs and
// the exact error messages "<file>: <pointer>: expected <what>, got <value>".
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "bulkshift/assess/case_io.hpp"
#include "bulkshift/assess/thread_env.hpp"
#include "bulkshift/assess/output_dir.hpp"
#include "bulkshift/assess/progress.hpp"
#include "bulkshift/assess/roll.hpp"
#include "bulkshift/assess/sweep_grid.hpp"
#include "bulkshift/core/container.hpp"
#include "bulkshift/core/material.hpp"

using bulkshift::assess::applySets;
using bulkshift::assess::CaseSpec;
using bulkshift::assess::loadCase;
using bulkshift::assess::loadMaterialFile;
using bulkshift::assess::parseCase;
using bulkshift::assess::parseMaterial;
using nlohmann::json;
namespace core = bulkshift::core;
namespace fs = std::filesystem;

namespace {

const std::string kSource = BULKSHIFT_SOURCE_DIR;

/// A minimal valid case.
json minimalCase() {
  return json::parse(R"({"container": {"type": "box", "width_m": 0.05, "height_m": 0.05}, "fill": {"height_m": 0.02}})");
}

/// The error lines of parsing `doc` as "case.json" ("" if it parses).
std::vector<std::string> caseErrors(const json& doc) {
  try {
    parseCase(doc, "case.json", "");
  } catch (const core::InputError& e) {
    std::vector<std::string> lines;
    for (const auto& d : e.diagnostics().items) lines.push_back(d.path + ": " + d.message);
    return lines;
  }
  return {};
}

/// The single error line of a case with `patch` merged into the minimal case.
std::string oneError(const json& patch) {
  json doc = minimalCase();
  doc.merge_patch(patch);
  const auto lines = caseErrors(doc);
  if (lines.size() != 1) {
    std::string all;
    for (const auto& l : lines) all += "\n  " + l;
    return "expected 1 error, got " + std::to_string(lines.size()) + ":" + all;
  }
  return lines[0];
}

class TempDir {
 public:
  TempDir() {
    m_path = fs::temp_directory_path() / ("bulkshift_case_io_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(m_path);
    fs::create_directories(m_path);
  }
  ~TempDir() { fs::remove_all(m_path); }
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = m_path / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  const fs::path& path() const { return m_path; }

 private:
  fs::path m_path;
};

std::string inputErrorText(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

}  // namespace

// ---- shipped files ---------------------------------------------------------------------
TEST(CaseIo, DefaultMaterialFileMatchesDefaultMaterial) {
  const core::MaterialSpec m = loadMaterialFile(kSource + "/examples/materials/default.json");
  const core::MaterialSpec d = core::defaultMaterial();
  EXPECT_EQ(m.name, d.name);
  EXPECT_EQ(m.density, d.density);
  EXPECT_EQ(m.youngsModulus, d.youngsModulus);
  EXPECT_EQ(m.poissonRatio, d.poissonRatio);
  EXPECT_EQ(m.restitution, d.restitution);
  EXPECT_EQ(m.restitutionSpeed, d.restitutionSpeed);
  EXPECT_EQ(m.frictionStatic, d.frictionStatic);
  EXPECT_EQ(m.frictionDynamic, d.frictionDynamic);
  EXPECT_EQ(m.rollingFriction, d.rollingFriction);
  EXPECT_EQ(m.rollingDamping, d.rollingDamping);
  EXPECT_EQ(m.tangentialDamping, d.tangentialDamping);
  EXPECT_FALSE(m.kn || m.gammaN || m.gammaS || m.kt);
}

TEST(CaseIo, SteelWallMaterial) {
  const core::MaterialSpec m = loadMaterialFile(kSource + "/examples/materials/steel-wall.json");
  EXPECT_EQ(m.youngsModulus, 2e11);
  EXPECT_EQ(m.poissonRatio, 0.3);
  EXPECT_GT(m.density, 7000.0);
  EXPECT_LE(m.frictionDynamic, m.frictionStatic);
}

TEST(CaseIo, DefaultPourExample) {
  const CaseSpec c = loadCase(kSource + "/examples/default-pour.json");
  ASSERT_EQ(c.world.materials.size(), 2u);
  EXPECT_EQ(c.world.container.wallMaterial, 1);
  EXPECT_EQ(c.world.particles.material, 0);
  EXPECT_EQ(c.world.materials[0].name, "default");
  EXPECT_EQ(c.world.materials[1].name, "default");  // the wall is the particle material
  EXPECT_EQ(c.world.particles.inertia, core::Inertia::Sphere);
  EXPECT_EQ(c.world.particles.size.distribution, core::SizeDistribution::Uniform);
  EXPECT_DOUBLE_EQ(c.world.particles.size.dMin, 2.7e-3);
  EXPECT_DOUBLE_EQ(c.world.particles.size.dMax, 3.3e-3);
  EXPECT_EQ(c.world.contact.normal, core::NormalLaw::Hertz);
  EXPECT_EQ(c.world.contact.tangential, core::TangentialLaw::Mindlin);
  EXPECT_EQ(c.world.contact.rolling, core::RollingLaw::Epsd);
  // Box 0.34 x 0.30, filled to height/width 0.36.
  const auto& pts = c.world.container.walls.at(0).points;
  double xMax = 0, yMax = 0;
  for (const auto& p : pts) {
    xMax = std::max(xMax, p.x());
    yMax = std::max(yMax, p.y());
  }
  EXPECT_DOUBLE_EQ(xMax, 0.34);
  EXPECT_DOUBLE_EQ(yMax, 0.30);
  EXPECT_NEAR(c.packing.fillHeight / 0.34, 0.36, 1e-12);
  EXPECT_EQ(c.packing.fillMass, 0.0);
  EXPECT_EQ(c.source, kSource + "/examples/default-pour.json");
  EXPECT_TRUE(c.document.is_object());
}

// ---- mapping ---------------------------------------------------------------------------
TEST(CaseIo, MinimalCaseTakesTheDefaults) {
  const CaseSpec c = parseCase(minimalCase(), "case.json", "");
  const core::WorldSpec d = core::defaultWorldSpec();
  EXPECT_EQ(c.world.materials.size(), 2u);
  EXPECT_EQ(c.world.materials[0].density, core::defaultMaterial().density);
  EXPECT_EQ(c.world.gravity, d.gravity);
  EXPECT_EQ(c.world.solver.timeStep, d.solver.timeStep);
  EXPECT_EQ(c.packing.seed, core::PackingSpec{}.seed);
  EXPECT_EQ(c.output.frames, bulkshift::assess::OutputSpec{}.frames);
  EXPECT_DOUBLE_EQ(c.packing.fillHeight, 0.02);
}

TEST(CaseIo, NoContainerIsTheDefaultHold) {
  json doc = json::parse(R"({"fill": {"height_m": 0.1}})");
  const CaseSpec c = parseCase(doc, "case.json", "");
  EXPECT_EQ(c.world.container.walls.size(), core::defaultWorldSpec().container.walls.size());
  EXPECT_EQ(caseErrors(json::parse(R"({"fill": {"height_m": 0.5}})")),
            std::vector<std::string>{"case.json: /fill/height_m: expected a number <= the container height 0.3, got 0.5"});
  EXPECT_EQ(caseErrors(json::parse(R"({"container": null, "fill": {"height_m": 0.1}})")),
            std::vector<std::string>{"case.json: /container: expected a container object, got null"});
}

TEST(CaseIo, EveryField) {
  const json doc = json::parse(R"({
    "schema": "bulkshift.case/1",
    "description": "all fields",
    "material": {"name": "sand", "density_kg_m3": 2650, "youngs_modulus_pa": 5e7, "poisson_ratio": 0.25,
                 "restitution": 0.6, "restitution_speed_m_s": 0.5, "friction_static": 0.6, "friction_dynamic": 0.4,
                 "rolling_friction": 0.1, "rolling_damping": 0.2, "tangential_damping": 0.5,
                 "kn": 1e6, "gamma_n": 2.0, "gamma_s": 3.0, "kt": 4e5},
    "wall_material": {"name": "steel", "friction": 0.3},
    "contact": {"normal": "seed", "tangential": "viscous", "rolling": "none"},
    "particles": {"inertia": "disc", "disc_thickness_m": 0.01,
                  "size": {"distribution": "discrete", "diameters_m": [0.002, 0.004], "fractions": [0.25, 0.75]}},
    "container": {"type": "polygon", "pivot_m": [0.1, 0.0],
                  "walls": [{"name": "hold", "points_m": [[0, 0.2], [0, 0], [0.2, 0], [0.2, 0.2]]},
                            {"name": "block", "points_m": [[0.05, 0.05], [0.06, 0.05], [0.06, 0.06]], "closed": true}],
                  "interior_m": [[0, 0], [0.2, 0], [0.2, 0.2], [0, 0.2]]},
    "gravity_m_s2": [1.0, -9.0],
    "solver": {"time_step_s": 1e-6, "impact_speed_m_s": 2.0, "contact_time_fraction": 40, "rayleigh_fraction": 0.1,
               "skin_m": 0.0004, "threads": 2, "sort_interval": 500, "overlap_warning": 0.02},
    "fill": {"mass_kg": 0.5, "seed": 18446744073709551615, "pour_gap": 0.1, "drop_height_m": 0.01, "strike_off": false,
             "ke_threshold": 1e-5, "drag_time_s": 0.02, "max_time_s": 5, "free_time_s": 0.1},
    "output": {"frames": 3, "csv_interval_s": 0.005}
  })");
  const CaseSpec c = parseCase(doc, "case.json", "");
  const auto& m = c.world.materials[0];
  EXPECT_EQ(m.name, "sand");
  EXPECT_EQ(m.density, 2650);
  EXPECT_EQ(m.youngsModulus, 5e7);
  EXPECT_EQ(m.poissonRatio, 0.25);
  EXPECT_EQ(m.restitution, 0.6);
  EXPECT_EQ(m.restitutionSpeed, 0.5);
  EXPECT_EQ(m.frictionStatic, 0.6);
  EXPECT_EQ(m.frictionDynamic, 0.4);
  EXPECT_EQ(m.rollingFriction, 0.1);
  EXPECT_EQ(m.rollingDamping, 0.2);
  EXPECT_EQ(m.tangentialDamping, 0.5);
  EXPECT_EQ(m.kn.value_or(0), 1e6);
  EXPECT_EQ(m.gammaN.value_or(0), 2.0);
  EXPECT_EQ(m.gammaS.value_or(0), 3.0);
  EXPECT_EQ(m.kt.value_or(0), 4e5);
  const auto& w = c.world.materials[1];
  EXPECT_EQ(w.name, "steel");
  EXPECT_EQ(w.frictionStatic, 0.3);
  EXPECT_EQ(w.frictionDynamic, 0.3);
  EXPECT_EQ(w.density, core::defaultMaterial().density);  // missing fields: the defaults
  EXPECT_EQ(c.world.contact.normal, core::NormalLaw::Seed);
  EXPECT_EQ(c.world.contact.tangential, core::TangentialLaw::ViscousCoulomb);
  EXPECT_EQ(c.world.contact.rolling, core::RollingLaw::None);
  EXPECT_EQ(c.world.particles.inertia, core::Inertia::Disc);
  EXPECT_EQ(c.world.particles.discThickness, 0.01);
  EXPECT_EQ(c.world.particles.size.distribution, core::SizeDistribution::Discrete);
  EXPECT_EQ(c.world.particles.size.diameters, (std::vector<double>{0.002, 0.004}));
  EXPECT_EQ(c.world.particles.size.fractions, (std::vector<double>{0.25, 0.75}));
  ASSERT_EQ(c.world.container.walls.size(), 2u);
  EXPECT_EQ(c.world.container.walls[0].name, "hold");
  EXPECT_FALSE(c.world.container.walls[0].closed);
  EXPECT_TRUE(c.world.container.walls[1].closed);
  EXPECT_EQ(c.world.container.pivot, core::Vec2(0.1, 0.0));
  EXPECT_EQ(c.world.container.interior.size(), 4u);
  EXPECT_EQ(c.world.container.wallMaterial, 1);
  EXPECT_EQ(c.world.gravity, core::Vec2(1.0, -9.0));
  EXPECT_EQ(c.world.solver.timeStep, 1e-6);
  EXPECT_EQ(c.world.solver.impactSpeed, 2.0);
  EXPECT_EQ(c.world.solver.contactTimeFraction, 40);
  EXPECT_EQ(c.world.solver.rayleighFraction, 0.1);
  EXPECT_EQ(c.world.solver.skin, 0.0004);
  EXPECT_EQ(c.world.solver.threads, 2);
  EXPECT_EQ(c.world.solver.sortInterval, 500);
  EXPECT_EQ(c.world.solver.overlapWarning, 0.02);
  EXPECT_EQ(c.packing.fillMass, 0.5);
  EXPECT_EQ(c.packing.fillHeight, 0.0);
  EXPECT_EQ(c.packing.seed, 18446744073709551615ull);
  EXPECT_EQ(c.packing.pourGap, 0.1);
  EXPECT_EQ(c.packing.dropHeight, 0.01);
  EXPECT_FALSE(c.packing.strikeOff);
  EXPECT_EQ(c.packing.keThreshold, 1e-5);
  EXPECT_EQ(c.packing.dragTime, 0.02);
  EXPECT_EQ(c.packing.maxTime, 5);
  EXPECT_EQ(c.packing.freeTime, 0.1);
  EXPECT_EQ(c.output.frames, 3);
  EXPECT_EQ(c.output.csvInterval, 0.005);
}

TEST(CaseIo, TiltingBoxAndTruncatedNormal) {
  const json doc = json::parse(R"({
    "container": {"type": "tilting_box", "length_m": 0.2, "height_m": 0.1, "grating_pitch_m": 0.02,
                  "bar_height_m": 0.003, "bar_width_m": 0.005},
    "particles": {"size": {"distribution": "truncated_normal", "mean_m": 0.003, "sd_m": 0.0002,
                           "d_min_m": 0.0025, "d_max_m": 0.0035}},
    "fill": {"height_m": 0.05}})");
  const CaseSpec c = parseCase(doc, "case.json", "");
  EXPECT_GT(c.world.container.walls.size(), 2u);  // box + grating bars
  const auto& s = c.world.particles.size;
  EXPECT_EQ(s.distribution, core::SizeDistribution::TruncatedNormal);
  EXPECT_EQ(s.mean, 0.003);
  EXPECT_EQ(s.sd, 0.0002);
  EXPECT_EQ(s.dMin, 0.0025);
  EXPECT_EQ(s.dMax, 0.0035);
}

TEST(CaseIo, FrictionStaticAloneSetsBoth) {
  json doc = minimalCase();
  doc["material"] = {{"friction_static", 0.3}};
  EXPECT_EQ(parseCase(doc, "case.json", "").world.materials[0].frictionDynamic, 0.3);
}

TEST(CaseIo, NullYoungsModulusMeansNone) {
  json doc = minimalCase();
  doc["material"] = {{"youngs_modulus_pa", nullptr}, {"kn", 1e5}};
  EXPECT_EQ(parseCase(doc, "case.json", "").world.materials[0].youngsModulus, 0.0);
}

// ---- value errors: the exact messages --------------------------------------------------
TEST(CaseIoErrors, BriefExample) {
  EXPECT_EQ(oneError({{"material", {{"friction", -0.2}}}}),
            "case.json: /material/friction: expected a number >= 0, got -0.2");
  json doc = minimalCase();
  doc["material"] = {{"friction", -0.2}};
  EXPECT_EQ(inputErrorText([&] { parseCase(doc, "case.json", ""); }),
            "error: case.json: /material/friction: expected a number >= 0, got -0.2");
}

TEST(CaseIoErrors, MaterialRanges) {
  EXPECT_EQ(oneError({{"material", {{"density_kg_m3", 0}}}}), "case.json: /material/density_kg_m3: expected a number > 0, got 0");
  // The reader's bound is core::compile's: 512 threads used to pass here and fail in the
  // compile, with no file named.
  EXPECT_EQ(oneError({{"solver", {{"threads", 512}}}}), "case.json: /solver/threads: expected an integer in [1, 256], got 512");
  EXPECT_EQ(oneError({{"material", {{"density_kg_m3", "heavy"}}}}),
            "case.json: /material/density_kg_m3: expected a number > 0, got \"heavy\"");
  EXPECT_EQ(oneError({{"material", {{"youngs_modulus_pa", -1e7}}}}),
            "case.json: /material/youngs_modulus_pa: expected a number > 0, got -10000000.0");
  EXPECT_EQ(oneError({{"material", {{"poisson_ratio", 0.5}}}}),
            "case.json: /material/poisson_ratio: expected a number in (-1, 0.5), got 0.5");
  EXPECT_EQ(oneError({{"material", {{"restitution", 0}}}}),
            "case.json: /material/restitution: expected a number in (0, 1], got 0");
  EXPECT_EQ(oneError({{"material", {{"restitution", 1.01}}}}),
            "case.json: /material/restitution: expected a number in (0, 1], got 1.01");
  EXPECT_EQ(oneError({{"material", {{"name", ""}}}}), "case.json: /material/name: expected a non-empty string, got \"\"");
  EXPECT_EQ(oneError({{"material", {{"kn", true}}}}), "case.json: /material/kn: expected a number > 0, got true");
  EXPECT_EQ(oneError({{"material", 3}}), "case.json: /material: expected a material object or a material file name, got 3");
}

TEST(CaseIoErrors, Friction) {
  EXPECT_EQ(oneError({{"material", {{"friction_static", 0.3}, {"friction_dynamic", 0.4}}}}),
            "case.json: /material/friction_dynamic: expected a number <= friction_static (0.3), got 0.4");
  EXPECT_EQ(oneError({{"material", {{"friction", 0.3}, {"friction_static", 0.4}}}}),
            "case.json: /material/friction_static: expected nothing (friction is given, which sets both), got 0.4");
}

TEST(CaseIoErrors, UnknownKeys) {
  EXPECT_EQ(oneError({{"material", {{"frictoin", 0.3}}}}), "case.json: /material/frictoin: unknown key (did you mean \"friction\"?)");
  EXPECT_EQ(oneError({{"material", {{"density", 1000}}}}),
            "case.json: /material/density: unknown key (did you mean \"density_kg_m3\"?)");
  EXPECT_EQ(oneError({{"output", {{"zzz", 1}}}}), "case.json: /output/zzz: unknown key (known keys: frames, csv_interval_s)");
  EXPECT_EQ(oneError({{"a/b", 1}}).substr(0, 30), "case.json: /a~1b: unknown key ");
}

TEST(CaseIoErrors, CollectsAllErrors) {
  json doc = minimalCase();
  doc["material"] = {{"friction", -0.2}, {"density_kg_m3", -1}};
  doc["solver"] = {{"threads", 0}};
  doc["gravity_m_s2"] = {0, 0};
  const auto lines = caseErrors(doc);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "case.json: /material/density_kg_m3: expected a number > 0, got -1");
  EXPECT_EQ(lines[1], "case.json: /material/friction: expected a number >= 0, got -0.2");
  EXPECT_EQ(lines[2], "case.json: /gravity_m_s2: expected a non-zero vector [gx, gy], got [0,0]");
  EXPECT_EQ(lines[3], "case.json: /solver/threads: expected an integer in [1, 256], got 0");
}

TEST(CaseIoErrors, TopLevelAndSchema) {
  EXPECT_EQ(caseErrors(json::array()), std::vector<std::string>{"case.json: expected a case object, got []"});
  EXPECT_EQ(oneError({{"schema", "bulkshift.case/2"}}),
            "case.json: /schema: expected \"bulkshift.case/1\", got \"bulkshift.case/2\"");
}

TEST(CaseIoErrors, Laws) {
  EXPECT_EQ(oneError({{"contact", {{"normal", "hooke"}}}}),
            "case.json: /contact/normal: expected one of \"hertz\", \"seed\", \"linear\", got \"hooke\"");
  EXPECT_EQ(oneError({{"contact", {{"tangential", 1}}}}),
            "case.json: /contact/tangential: expected one of \"mindlin\", \"viscous\", got 1");
}

TEST(CaseIoErrors, Particles) {
  EXPECT_EQ(oneError({{"particles", {{"inertia", "cube"}}}}),
            "case.json: /particles/inertia: expected one of \"sphere\", \"disc\", got \"cube\"");
  EXPECT_EQ(oneError({{"particles", {{"disc_thickness_m", 0.01}}}}),
            "case.json: /particles/disc_thickness_m: expected nothing (used only with inertia \"disc\"), got 0.01");
  EXPECT_EQ(oneError({{"particles", {{"size", {{"d_min_m", 0}}}}}}),
            "case.json: /particles/size/d_min_m: expected a number > 0, got 0");
  EXPECT_EQ(oneError({{"particles", {{"size", {{"d_min_m", 0.003}, {"d_max_m", 0.002}}}}}}),
            "case.json: /particles/size/d_max_m: expected a number >= d_min_m (0.003), got 0.002");
  EXPECT_EQ(oneError({{"particles", {{"size", {{"d_min_m", 0.004}}}}}}),
            "case.json: /particles/size/d_min_m: expected a number <= d_max_m (default 0.0033), got 0.004");
  EXPECT_EQ(oneError({{"particles", {{"size", {{"distribution", "discrete"}, {"diameters_m", {0.002, 0.003}},
                                                {"fractions", {0.5, 0.4}}}}}}}),
            "case.json: /particles/size/fractions: expected fractions that sum to 1 (within 1e-9; the sum is 0.9), got "
            "[0.5,0.4]");
  EXPECT_EQ(oneError({{"particles", {{"size", {{"distribution", "discrete"}, {"diameters_m", {0.002, 0.003}},
                                                {"fractions", {1.0}}}}}}}),
            "case.json: /particles/size/fractions: expected an array of 2 fractions (one per diameter), got [1.0]");
  EXPECT_EQ(oneError({{"particles", {{"size", {{"distribution", "discrete"}, {"diameters_m", {0.002, -0.003}}}}}}}),
            "case.json: /particles/size/diameters_m/1: expected a number > 0, got -0.003");
  EXPECT_EQ(oneError({{"particles", {{"size", {{"distribution", "discrete"}, {"diameters_m", {0.002}}, {"d_min_m", 0.001}}}}}}),
            "case.json: /particles/size/d_min_m: expected nothing (not used with distribution \"discrete\"), got 0.001");
  EXPECT_EQ(oneError({{"particles", {{"size", {{"distribution", "lognormal"}}}}}}),
            "case.json: /particles/size/distribution: expected one of \"uniform\", \"truncated_normal\", \"discrete\", got "
            "\"lognormal\"");
  EXPECT_EQ(oneError({{"particles", {{"size", {{"distribution", "truncated_normal"}, {"mean_m", 0.01}}}}}}),
            "case.json: /particles/size/mean_m: expected a number in [d_min_m, d_max_m] = [0.0027, 0.0033], got 0.01");
}

TEST(CaseIoErrors, Containers) {
  EXPECT_EQ(oneError({{"container", {{"width_m", -0.1}}}}), "case.json: /container/width_m: expected a number > 0, got -0.1");
  EXPECT_EQ(caseErrors(json::parse(R"({"container": {"type": "box"}, "fill": {"height_m": 0.1}})")),
            (std::vector<std::string>{"case.json: /container/width_m: expected a number > 0, got nothing",
                                      "case.json: /container/height_m: expected a number > 0, got nothing"}));
  EXPECT_EQ(oneError({{"container", {{"type", "sphere"}}}}),
            "case.json: /container/type: expected one of \"box\", \"polygon\", \"tilting_box\", got \"sphere\"");
  EXPECT_EQ(oneError({{"container", {{"length_m", 0.1}}}}),
            "case.json: /container/length_m: expected nothing (not used with container type \"box\"), got 0.1");
  EXPECT_EQ(oneError({{"container", {{"open_top", "yes"}}}}),
            "case.json: /container/open_top: expected true or false, got \"yes\"");

  const json poly = json::parse(R"({"type": "polygon", "walls": [{"points_m": [[0, 0.1], [0, 0], [0.1, 0], [0.1, 0.1]]}]})");
  json c = poly;
  c["walls"][0]["points_m"] = json::parse("[[0, 0]]");
  json doc = minimalCase();
  doc["container"] = c;
  EXPECT_EQ(caseErrors(doc), std::vector<std::string>{"case.json: /container/walls/0/points_m: expected an array of at least 2 "
                                                      "points [x, y], got [[0,0]]"});
  c = poly;
  c["walls"][0]["closed"] = true;
  c["walls"][0]["points_m"] = json::parse("[[0, 0], [0.1, 0.1], [0.1, 0], [0, 0.1]]");  // a bow tie
  doc["container"] = c;
  EXPECT_EQ(caseErrors(doc), std::vector<std::string>{"case.json: /container/walls/0/points_m: expected a closed polygon "
                                                      "whose edges do not cross, got [[0,0],[0.1,0.1],[0.1,0],[0,0.1]]"});
  c = poly;
  c["walls"][0]["points_m"][1] = json::parse("[0, \"x\"]");
  doc["container"] = c;
  EXPECT_EQ(caseErrors(doc),
            std::vector<std::string>{"case.json: /container/walls/0/points_m/1: expected a point [x, y] of two numbers, got [0,\"x\"]"});
  c = poly;
  c["walls"] = json::array();
  doc["container"] = c;
  EXPECT_EQ(caseErrors(doc), std::vector<std::string>{"case.json: /container/walls: expected a non-empty array of walls "
                                                      "{\"points_m\": [[x, y], ...]}, got []"});
  c = poly;
  c["interior_m"] = json::parse("[[0, 0], [0.1, 0.1], [0.1, 0], [0, 0.1]]");
  doc["container"] = c;
  EXPECT_EQ(caseErrors(doc), std::vector<std::string>{"case.json: /container/interior_m: expected a simple polygon with a "
                                                      "non-zero area, got [[0,0],[0.1,0.1],[0.1,0],[0,0.1]]"});
  doc = json::parse(R"({"container": {"type": "tilting_box", "length_m": 0.2, "height_m": 0.1, "grating_pitch_m": 0.02,
                        "bar_height_m": 0.003, "bar_width_m": 0.03}, "fill": {"height_m": 0.05}})");
  EXPECT_EQ(caseErrors(doc), std::vector<std::string>{"case.json: /container/bar_width_m: expected a number in "
                                                      "(0, grating_pitch_m) = (0, 0.02), got 0.03"});
}

TEST(CaseIoErrors, Fill) {
  EXPECT_EQ(caseErrors(json::parse(R"({"container": {"width_m": 0.1, "height_m": 0.1}})")),
            std::vector<std::string>{"case.json: /fill: expected a fill object with height_m or mass_kg, got nothing"});
  EXPECT_EQ(oneError({{"fill", {{"mass_kg", 1.0}}}}),
            "case.json: /fill/mass_kg: expected nothing (height_m is given; give one of height_m and mass_kg), got 1.0");
  EXPECT_EQ(oneError({{"fill", {{"height_m", nullptr}, {"seed", 2}}}}), "case.json: /fill: expected one of height_m and mass_kg, got {\"seed\":2}");
  EXPECT_EQ(oneError({{"fill", {{"height_m", 0.06}}}}),
            "case.json: /fill/height_m: expected a number <= the container height 0.05, got 0.06");
  EXPECT_EQ(oneError({{"fill", {{"height_m", -1}}}}), "case.json: /fill/height_m: expected a number > 0, got -1");
  EXPECT_EQ(oneError({{"fill", {{"seed", -1}}}}), "case.json: /fill/seed: expected an integer >= 0, got -1");
  EXPECT_EQ(oneError({{"fill", {{"seed", 1.5}}}}), "case.json: /fill/seed: expected an integer >= 0, got 1.5");
  EXPECT_EQ(oneError({{"output", {{"frames", 2.5}}}}), "case.json: /output/frames: expected an integer in [0, 1000000], got 2.5");
}

TEST(CaseIoErrors, ParseMaterialUsesPointersOnly) {
  const json doc = json::parse(R"({"walls": [{"friction": -1}]})");
  core::Diagnostics diag;
  parseMaterial(doc, "/walls/0", diag);
  ASSERT_EQ(diag.items.size(), 1u);
  EXPECT_EQ(diag.items[0].path, "/walls/0/friction");
  EXPECT_EQ(diag.items[0].message, "expected a number >= 0, got -1");
  core::Diagnostics missing;
  parseMaterial(doc, "/nothing", missing);
  EXPECT_EQ(missing.str(), "error: /nothing: expected a material object, got nothing");
  core::Diagnostics good;
  EXPECT_EQ(parseMaterial(json::parse(R"({"friction": 0.2})"), "", good).frictionStatic, 0.2);
  EXPECT_FALSE(good.hasErrors());
}

// ---- files -----------------------------------------------------------------------------
TEST(CaseIoFiles, MissingFile) {
  EXPECT_EQ(inputErrorText([] { loadCase("no/such/case.json"); }), "error: no/such/case.json: cannot open: No such file or directory");
  EXPECT_EQ(inputErrorText([] { loadMaterialFile("nope.json"); }), "error: nope.json: cannot open: No such file or directory");
  EXPECT_EQ(inputErrorText([] { loadCase("/"); }), "error: /: cannot open: Is a directory");
}

TEST(CaseIoFiles, InvalidJson) {
  TempDir t;
  const std::string p = t.write("bad.json", "{\n  \"fill\": {\"height_m\": 0.1,}\n}\n");
  EXPECT_EQ(inputErrorText([&] { loadCase(p); }),
            "error: " + p + ": invalid JSON at line 2, column 28: syntax error while parsing object key - unexpected '}'; "
            "expected string literal");
  const std::string q = t.write("big.json", "{\n  \"fill\": {\"height_m\": 1e999}}");
  EXPECT_EQ(inputErrorText([&] { loadCase(q); }),
            "error: " + q + ": invalid JSON at line 2, column 24: number overflow parsing '1e999'");
  const std::string e = t.write("empty.json", "");
  EXPECT_EQ(inputErrorText([&] { loadCase(e); }),
            "error: " + e + ": invalid JSON at line 1, column 1: syntax error while parsing value - unexpected end of input; "
            "expected '[', '{', or a literal");
}

TEST(CaseIoFiles, DuplicateKeys) {
  TempDir t;
  const std::string p = t.write("dup.json", R"({"fill": {"height_m": 0.1, "height_m": 0.2}, "container": {"walls": [], "x": [{"a": 1, "a": 2}]}})");
  EXPECT_EQ(inputErrorText([&] { loadCase(p); }),
            "error: " + p + ": /fill/height_m: duplicate key (each key may appear only once in an object)\n"
            "error: " + p + ": /container/x/0/a: duplicate key (each key may appear only once in an object)");
}

TEST(CaseIoFiles, MaterialReferences) {
  TempDir t;
  t.write("mats/sand.json", R"({"name": "sand", "friction": 0.7})");
  t.write("mats/bad.json", R"({"name": "bad", "friction": -1, "restitution": 2})");
  const std::string good = t.write("case.json", R"({"material": "mats/sand.json", "wall_material": "mats/sand.json",
    "container": {"width_m": 0.1, "height_m": 0.1}, "fill": {"height_m": 0.05}})");
  const CaseSpec c = loadCase(good);
  EXPECT_EQ(c.world.materials[0].name, "sand");
  EXPECT_EQ(c.world.materials[1].frictionStatic, 0.7);

  const std::string bad = t.write("bad_case.json", R"({"material": "mats/bad.json", "wall_material": "mats/none.json",
    "container": {"width_m": 0.1, "height_m": 0.1}, "fill": {"height_m": 0.05}})");
  const std::string dir = t.path().string();
  EXPECT_EQ(inputErrorText([&] { loadCase(bad); }),
            "error: " + dir + "/mats/bad.json: /restitution: expected a number in (0, 1], got 2\n"
            "error: " + dir + "/mats/bad.json: /friction: expected a number >= 0, got -1\n"
            "note: " + bad + ": /material: the material file " + dir + "/mats/bad.json is referenced here\n"
            "error: " + dir + "/mats/none.json: cannot open: No such file or directory\n"
            "note: " + bad + ": /wall_material: the material file " + dir + "/mats/none.json is referenced here");
}

// ---- --set -----------------------------------------------------------------------------
TEST(ApplySets, EditsTheDocument) {
  json doc = json::parse(R"({"material": {"friction": 0.5}, "walls": [1, 2]})");
  applySets(doc, {"/material/friction=0.3", "/material/name=sand", "/material/kn=\"7\"", "/fill={\"height_m\": 0.1}",
                  "/walls/1=5", "/walls/-=6", "/walls/3=7", "/flag=true", "/x=a=b", "/empty="},
            "case.json");
  EXPECT_EQ(doc["material"]["friction"], 0.3);
  EXPECT_EQ(doc["material"]["name"], "sand");  // not JSON: taken as a string
  EXPECT_EQ(doc["material"]["kn"], "7");
  EXPECT_EQ(doc["fill"]["height_m"], 0.1);
  EXPECT_EQ(doc["walls"], json::parse("[1, 5, 6, 7]"));
  EXPECT_EQ(doc["flag"], true);
  EXPECT_EQ(doc["x"], "a=b");
  EXPECT_EQ(doc["empty"], "");
}

TEST(ApplySets, Errors) {
  json doc = json::parse(R"({"material": "mats/sand.json", "walls": [1, 2]})");
  EXPECT_EQ(inputErrorText([&] {
              applySets(doc, {"material/friction=1", "/a~2=1", "nothing", "/solver/threads=2", "/material/friction=0.3",
                              "/walls/7=1", "/walls/x=1"},
                        "case.json");
            }),
            "error: case.json: --set: expected a JSON pointer such as /material/friction before the =, got \"material/friction\"\n"
            "error: case.json: --set: expected a JSON pointer such as /material/friction before the =, got \"/a~2\"\n"
            "error: case.json: --set: expected POINTER=VALUE (e.g. /material/friction=0.3), got \"nothing\"\n"
            "error: case.json: /solver/threads: cannot --set: /solver does not exist\n"
            "error: case.json: /material/friction: cannot --set: /material is string \"mats/sand.json\", not an object or array\n"
            "error: case.json: /walls/7: cannot --set: /walls is an array of 2 elements; expected an index in [0, 2] or -, got \"7\"\n"
            "error: case.json: /walls/x: cannot --set: /walls is an array of 2 elements; expected an index in [0, 2] or -, got \"x\"");
}

// "+POINTER=VALUE" makes the missing objects on the way (the front ends' overrides, so that a
// case without a solver object takes --threads); what exists is kept, and an array or a plain
// value on the way is still an error.
TEST(ApplySets, PlusMakesTheMissingObjectsOnTheWay) {
  json doc = json::parse(R"({"roll": {"duration_s": 5, "prescribed": {"ramp_s": 2}}, "material": "mats/sand.json",
    "walls": [1, 2]})");
  applySets(doc, {"+/solver/threads=2", "+/roll/prescribed/amplitude_deg=30", "+/a/b/c=1"}, "case.json");
  EXPECT_EQ(doc["solver"], json::parse(R"({"threads": 2})"));
  EXPECT_EQ(doc["roll"], json::parse(R"({"duration_s": 5, "prescribed": {"ramp_s": 2, "amplitude_deg": 30}})"));
  EXPECT_EQ(doc["a"], json::parse(R"({"b": {"c": 1}})"));
  EXPECT_EQ(inputErrorText([&] { applySets(doc, {"+/material/friction=0.3", "+/walls/x/y=1"}, "case.json"); }),
            "error: case.json: /material/friction: cannot --set: /material is string \"mats/sand.json\", not an object or array\n"
            "error: case.json: /walls/x/y: cannot --set: /walls/x does not exist");
}

TEST(ApplySets, ThroughLoadCaseThenValidated) {
  TempDir t;
  const std::string p = t.write("case.json", R"({"container": {"width_m": 0.1, "height_m": 0.1}, "fill": {"height_m": 0.05}})");
  const CaseSpec c = loadCase(p, {"/fill/seed=42", "/material={\"friction\": 0.25}"});
  EXPECT_EQ(c.packing.seed, 42u);
  EXPECT_EQ(c.world.materials[0].frictionStatic, 0.25);
  EXPECT_EQ(c.document["fill"]["seed"], 42);
  EXPECT_EQ(inputErrorText([&] { loadCase(p, {"/fill/height_m=-3"}); }),
            "error: " + p + ": /fill/height_m: expected a number > 0, got -3");
}

// ---- output folders: the temporaries of interrupted atomic writes (assess/output_dir.hpp) ----

TEST(OutputDir, RecognisesBothTemporaryNamePatterns) {
  using bulkshift::assess::isAtomicWriteTemporary;
  long pid = 0;
  EXPECT_TRUE(isAtomicWriteTemporary("result.json.tmp.4242", &pid));
  EXPECT_EQ(pid, 4242);
  EXPECT_TRUE(isAtomicWriteTemporary("report.html.tmp-17-3", &pid));
  EXPECT_EQ(pid, 17);
  for (const char* n : {"result.json", "a.tmp.", "a.tmp.12x", "a.tmp-12", "a.tmp-12-", "a.tmp-12-x", ".tmp.12", "tmp.12",
                        "a.tmp.1234567890123"})
    EXPECT_FALSE(isAtomicWriteTemporary(n, &pid)) << n;
}

TEST(OutputDir, RemovesOnlyTheTemporariesOfProcessesThatAreGone) {
  const fs::path d = fs::temp_directory_path() / ("bulkshift_outdir_" + std::to_string(::getpid()));
  fs::remove_all(d);
  // A process that has certainly ended: a child that exited and was waited for.
  const pid_t gone = ::fork();
  if (gone == 0) ::_exit(0);
  ASSERT_GT(gone, 0);
  int status = 0;
  ::waitpid(gone, &status, 0);
  const std::string g = std::to_string(gone), self = std::to_string(::getpid());
  fs::create_directories(d / "cases");
  for (const std::string& n : std::vector<std::string>{"result.json", "roll.csv.tmp." + g, "report.html.tmp-" + g + "-0",
                                                      "resume.bin.tmp." + self, "sweep.csv.tmp.1"})  // pid 1 is alive
    std::ofstream(d / n) << "x";
  std::ofstream(d / "cases" / ("result.json.tmp." + g)) << "x";  // a subfolder is left to its own job
  auto removed = bulkshift::assess::prepareOutputDir(d);
  std::sort(removed.begin(), removed.end());
  EXPECT_EQ(removed, (std::vector<std::string>{"report.html.tmp-" + g + "-0", "roll.csv.tmp." + g}));
  EXPECT_TRUE(fs::exists(d / "result.json"));
  EXPECT_TRUE(fs::exists(d / ("resume.bin.tmp." + self)));
  EXPECT_TRUE(fs::exists(d / "sweep.csv.tmp.1"));
  EXPECT_TRUE(fs::exists(d / "cases" / ("result.json.tmp." + g)));
  // A folder that is not there yet is made.
  EXPECT_TRUE(bulkshift::assess::prepareOutputDir(d / "new" / "deeper").empty());
  EXPECT_TRUE(fs::is_directory(d / "new" / "deeper"));
  fs::remove_all(d);
}

// The waiting of the OpenMP threads (thread_env.hpp): the long spin only on a machine whose
// processors were all idle, and never on one processor (nothing to wait for there).
TEST(ThreadEnv, LongSpinOnlyWhenEveryProcessorIsIdle) {
  using bulkshift::assess::spinCountFor;
  EXPECT_EQ(spinCountFor(2.0, 2), 10000);
  EXPECT_EQ(spinCountFor(1.6, 2), 10000);  // within half a processor: start-up noise
  EXPECT_EQ(spinCountFor(1.4, 2), 1000);   // another process holds most of a core
  EXPECT_EQ(spinCountFor(0.0, 2), 1000);
  EXPECT_EQ(spinCountFor(7.9, 8), 10000);
  EXPECT_EQ(spinCountFor(6.0, 8), 1000);
  EXPECT_EQ(spinCountFor(1.0, 1), 1000);
  EXPECT_EQ(spinCountFor(-1.0, 2), 1000);  // /proc/stat unreadable
}

// A sweep of long cases shows progress while they run, not only when one finishes: the
// overall fraction is (finished cases + the running cases' roll fractions) / all, it never
// goes back, and the stage text stays put between case events (a log gets a line every few
// seconds, not one per report).
TEST(SweepProgress, ARunningCaseMovesTheOverallFraction) {
  struct Recorder final : bulkshift::assess::ProgressSink {
    std::vector<std::pair<double, std::string>> calls;
    void progress(double f, std::string_view stage) override { calls.emplace_back(f, std::string(stage)); }
  } rec;
  const fs::path dir = fs::temp_directory_path() / ("bulkshift_sweep_progress_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  bulkshift::assess::SweepRequest req;
  req.casePath = kSource + "/examples/paper-barge/roll.json";
  req.sets = {"/roll/sample_interval_s=0.1"};
  req.omegas = {4.0, 4.4};
  req.amplitudes = {0.005};
  req.cargoes = {bulkshift::assess::CargoMode::Frozen};
  req.duration = 600.0;
  req.jobs = 1;
  req.outDir = dir.string();
  bulkshift::assess::CancelToken cancel;
  (void)bulkshift::assess::runSweep(req, rec, cancel);
  fs::remove_all(dir);
  int during = 0;
  double last = 0.0;
  for (const auto& [f, stage] : rec.calls) {
    EXPECT_GE(f, last) << stage;
    last = f;
    if (f > 0.0 && f < 0.5 && stage == "sweep: 0 of 2 cases done") ++during;
  }
  EXPECT_GE(during, 3) << rec.calls.size() << " progress calls";
  ASSERT_FALSE(rec.calls.empty());
  EXPECT_DOUBLE_EQ(rec.calls.back().first, 1.0);
}

// The time left of a progress display (assess::TimeLeft, which both front ends show). The
// samples here are exact linear ramps, so the estimate is exact up to rounding: 1e-9 s.
TEST(TimeLeft, LinearProgressGivesTheExactTimeLeftOnceTenSecondsAreIn) {
  bulkshift::assess::TimeLeft tl;
  for (double t = 0.0; t < 9.99; t += 0.5) EXPECT_FALSE(tl.update(t / 100.0, t).has_value()) << t;
  std::optional<double> left;
  for (double t = 10.0; t <= 40.0 + 1e-9; t += 0.5) left = tl.update(t / 100.0, t);
  ASSERT_TRUE(left.has_value());
  EXPECT_NEAR(*left, 60.0, 1e-9);
}

// A jump at the start (a resumed sweep reads its finished cases back at once) must not count
// as work done: the rate is taken over the later half of the stage. Here half the work is read
// back in the first 0.25 s and the rest goes at 0.004 a second; at t = 50 (0.7 done) 75 s are left. An
// estimate from the start would say (1 - 0.7) x 50 / 0.7 = 21 s.
TEST(TimeLeft, AJumpAtTheStartFadesOutOfTheRate) {
  bulkshift::assess::TimeLeft tl;
  (void)tl.update(0.0, 0.0);
  std::optional<double> left;
  for (int k = 1; k <= 200; ++k) left = tl.update(0.5 + 0.004 * (0.25 * k), 0.25 * k);
  ASSERT_TRUE(left.has_value());
  EXPECT_NEAR(*left, 75.0, 1e-9);
}

// A fraction that goes down begins a new stage (a roll's fill, then its roll): the old stage's
// rate is forgotten and the new one is timed from its own start.
TEST(TimeLeft, AFractionThatGoesDownBeginsANewStage) {
  bulkshift::assess::TimeLeft tl;
  for (double t = 0.0; t <= 30.0; t += 0.5) (void)tl.update(t / 30.0 * 0.9, t);  // fast: 0.03 a second
  EXPECT_FALSE(tl.update(0.0, 30.5).has_value());
  for (double t = 31.0; t < 40.4; t += 0.5) EXPECT_FALSE(tl.update(0.01 * (t - 30.5), t).has_value()) << t;
  std::optional<double> left;
  for (double t = 40.5; t <= 50.5 + 1e-9; t += 0.5) left = tl.update(0.01 * (t - 30.5), t);
  ASSERT_TRUE(left.has_value());
  EXPECT_NEAR(*left, 80.0, 1e-9);  // 0.2 done at 0.01 a second
  // No gain over the window: nothing to tell.
  bulkshift::assess::TimeLeft still;
  for (double t = 0.0; t <= 30.0; t += 0.5) EXPECT_FALSE(still.update(0.25, t).has_value()) << t;
  EXPECT_FALSE(still.update(std::nan(""), 31.0).has_value());
}

// The drop is taken against the last sample given, not the last one kept: the window keeps
// samples 0.1 s (and 1/1000 of the stage's age) apart. Here a ramp to 0.3 at t = 30 s, then
// 0.30005 5 ms later (not kept: too close), then 0.30002: a drop, but to above every kept
// sample. Before the fix that read as the old stage going on (an estimate at once, and later
// one over the old stage's rate, about 140 s); now it begins a stage, timed from its own start.
TEST(TimeLeft, ADropBelowTheLastSampleBeginsAStageEvenAboveTheLastKeptOne) {
  bulkshift::assess::TimeLeft tl;
  for (int k = 0; k <= 3000; ++k) (void)tl.update(0.0001 * k, 0.01 * k);
  (void)tl.update(0.30005, 30.005);
  EXPECT_FALSE(tl.update(0.30002, 30.006).has_value());
  const auto left = tl.update(0.30012, 40.5);
  ASSERT_TRUE(left.has_value());
  const double expected = (1.0 - 0.30012) * (40.5 - 30.006) / (0.30012 - 0.30002);  // about 73 400 s
  EXPECT_NEAR(*left, expected, 1e-6 * expected);
}

TEST(TimeLeft, Text) {
  using bulkshift::assess::timeLeftText;
  EXPECT_EQ(timeLeftText(40.2), "about 40 s left");
  EXPECT_EQ(timeLeftText(-3.0), "about 0 s left");
  EXPECT_EQ(timeLeftText(720.0), "about 12 min left");
  EXPECT_EQ(timeLeftText(12960.0), "about 3.6 h left");
  EXPECT_EQ(timeLeftText(50000.0), "about 14 h left");
}

// The ensemble table both front ends show, from a sweep.json's "ensembles": mean +/- the 95 %
// half-width to 2 decimals, the mean alone for one fill, "-" for none; the shift in mm; the
// worst peak is the largest fill's. Exact text (the inputs are chosen away from rounding ties).
TEST(EnsembleTable, CellsFromTheSweepJson) {
  const json sweep = json::parse(R"({"cases": [], "ensembles": [
    {"cargo": "frozen", "omega_rad_per_s": 4.3, "amplitude_m": 0.01, "fills": 1, "finished": 1, "capsized": 0,
     "max_abs_roll_deg": {"mean": 30.9201, "ci95_half_width": null, "max": 30.9201},
     "mean_roll_amplitude_deg": {"mean": 25.571, "ci95_half_width": null},
     "roll_bias_deg": {"mean": 0.0004, "ci95_half_width": null},
     "cargo_com_shift_x_m": {"mean": null, "ci95_half_width": null, "max": null}},
    {"cargo": "granular", "omega_rad_per_s": 4.3, "amplitude_m": 0.01, "fills": 5, "finished": 3, "capsized": 1,
     "max_abs_roll_deg": {"mean": 23.6541, "ci95_half_width": 1.5233, "max": 25.4139},
     "mean_roll_amplitude_deg": {"mean": 20.4321, "ci95_half_width": 1.1679},
     "roll_bias_deg": {"mean": -0.8341, "ci95_half_width": 2.3362},
     "cargo_com_shift_x_m": {"mean": -0.00123, "ci95_half_width": 0.00341}}]})");
  const auto rows = bulkshift::assess::ensembleTable(sweep);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].cargo, "frozen");
  EXPECT_EQ(rows[0].peak, "30.92");
  EXPECT_EQ(rows[0].worstPeak, "30.92");
  EXPECT_EQ(rows[0].meanAmplitude, "25.57");
  EXPECT_EQ(rows[0].bias, "0.00");
  EXPECT_EQ(rows[0].shiftX, "-");
  EXPECT_EQ(rows[1].cargo, "granular");
  EXPECT_EQ(rows[1].omega, 4.3);
  EXPECT_EQ(rows[1].amplitude, 0.01);
  EXPECT_EQ(rows[1].fills, 5);
  EXPECT_EQ(rows[1].finished, 3);
  EXPECT_EQ(rows[1].capsized, 1);
  EXPECT_EQ(rows[1].peak, "23.65 +/- 1.52");
  EXPECT_EQ(rows[1].worstPeak, "25.41");
  EXPECT_EQ(rows[1].meanAmplitude, "20.43 +/- 1.17");
  EXPECT_EQ(rows[1].bias, "-0.83 +/- 2.34");
  EXPECT_EQ(rows[1].shiftX, "-1.23 +/- 3.41");
  EXPECT_TRUE(bulkshift::assess::ensembleTable(json::parse(R"({"cases": []})")).empty());
}

// The packings a sweep shares: kept only while another run expects them, dropped after the
// last, bounded; the key leaves out what a sweep varies without touching the fill.
TEST(PackingCache, KeepsAPackingOnlyForTheRunsThatWillAskForIt) {
  using bulkshift::assess::PackingCache;
  PackingCache c;
  c.expect("a");
  c.poured("a", {});  // the only run that wants it: not kept
  EXPECT_EQ(c.size(), 0u);
  c.release("a");
  c.expect("b");
  c.expect("b");
  c.expect("b");
  c.poured("b", {});
  EXPECT_EQ(c.size(), 1u);
  EXPECT_NE(c.find("b"), nullptr);
  c.release("b");  // the pourer
  c.release("b");  // the second
  EXPECT_NE(c.find("b"), nullptr);
  c.release("b");  // the last
  EXPECT_EQ(c.find("b"), nullptr);
  EXPECT_EQ(c.size(), 0u);
  EXPECT_EQ(c.pours(), 2);
  for (std::size_t k = 0; k < PackingCache::kMaxEntries + 3; ++k) {
    const std::string key = "k" + std::to_string(k);
    c.expect(key);
    c.expect(key);
    c.poured(key, {});
  }
  EXPECT_EQ(c.size(), PackingCache::kMaxEntries);
  using bulkshift::assess::packingKey;
  const json doc = json::parse(R"({"schema": "bulkshift.roll/1", "cargo": {"mode": "granular", "mass_kg": 3},
    "fill": {"seed": 1}, "wave": {"omega_rad_per_s": 4.0}, "margins": {"critical_amplitude": {"enabled": true}},
    "roll": {"duration_s": 50}})");
  json other = doc;
  other["wave"]["omega_rad_per_s"] = 4.4;
  other["cargo"]["mode"] = "frozen";
  other["cargo"]["frozen_model"] = "packing";
  other.erase("margins");
  EXPECT_EQ(packingKey(doc), packingKey(other));
  for (const char* p : {"/fill/seed", "/cargo/mass_kg", "/roll/duration_s"}) {
    json changed = doc;
    changed[json::json_pointer(p)] = 2;
    EXPECT_NE(packingKey(doc), packingKey(changed)) << p;
  }
}

// The sweep grid LO:HI:STEP gives the decimal values it stands for, the same doubles as the
// list form: 2.3 + 2 x 0.2 in floating point is 2.6999999999999997, which is not the 2.7 of
// "--omega 2.7", so a grid sweep would name and fingerprint a different case and run it
// again instead of reusing the list's. Exact equality is the point (no tolerance): the
// values are compared with std::stod of their decimal text.
TEST(SweepGrid, RangeGivesTheDecimalValues) {
  using bulkshift::assess::parseSweepGrid;
  const auto fig5 = parseSweepGrid("omega", "2.3:6.5:0.2", false);
  ASSERT_EQ(fig5.size(), 22u);
  for (int k = 0; k < 22; ++k) {
    const std::string text = std::to_string(23 + 2 * k);  // tenths: "23", "25", ...
    const double decimal = std::stod(text.substr(0, text.size() - 1) + "." + text.back());
    EXPECT_EQ(fig5[k], decimal) << "value " << k;
  }
  EXPECT_EQ(fig5[2], std::stod("2.7"));
  EXPECT_EQ(fig5[4], std::stod("3.1"));
  EXPECT_EQ(fig5, parseSweepGrid("omega", "2.3,2.5,2.7,2.9,3.1,3.3,3.5,3.7,3.9,4.1,4.3,4.5,4.7,4.9,5.1,5.3,5.5,5.7,5.9,6.1,6.3,6.5", false));
  // The issue's grids: every value the decimal one, HI included when on the grid.
  EXPECT_EQ(parseSweepGrid("amplitude", "0.005:0.02:0.005", true), (std::vector<double>{0.005, 0.01, 0.015, 0.02}));
  EXPECT_EQ(parseSweepGrid("omega", "0.1:0.3:0.1", false), (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_EQ(parseSweepGrid("omega", "2.30:2.5:0.1", false), (std::vector<double>{2.3, 2.4, 2.5}));
  EXPECT_EQ(parseSweepGrid("omega", "4:6:1", false), (std::vector<double>{4, 5, 6}));
  EXPECT_EQ(parseSweepGrid("omega", "1:2:0.3", false), (std::vector<double>{1, 1.3, 1.6, 1.9}));  // HI off the grid
  EXPECT_EQ(parseSweepGrid("amplitude", "0:0.01:0.005", true), (std::vector<double>{0, 0.005, 0.01}));
  EXPECT_EQ(parseSweepGrid("omega", "4.4:4.4:0.1", false), (std::vector<double>{4.4}));
  // More digits than a double holds exactly once scaled: LO + k STEP, still in range.
  const auto fine = parseSweepGrid("omega", "1.0000000000000001:1.0000000000000003:0.0000000000000001", false);
  ASSERT_FALSE(fine.empty());
  EXPECT_EQ(fine.front(), std::stod("1.0000000000000001"));
  // Exponent form: LO + k STEP as before (not a decimal grid).
  const auto e = parseSweepGrid("amplitude", "1e-3:3e-3:1e-3", true);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[1], 1e-3 + 1e-3);
  EXPECT_EQ(e[2], 1e-3 + 2 * 1e-3);
  // The messages are unchanged.
  auto message = [](const std::string& text) {
    try {
      (void)parseSweepGrid("omega", text, false);
    } catch (const core::InputError& x) {
      return std::string(x.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("5:4:1"), "error: --omega: expected LO:HI:STEP with HI >= LO and STEP > 0, got \"5:4:1\"");
  EXPECT_EQ(message("1:2:0"), "error: --omega: expected LO:HI:STEP with HI >= LO and STEP > 0, got \"1:2:0\"");
  EXPECT_EQ(message("0:1:0.5"), "error: --omega: expected numbers > 0, got \"0:1:0.5\"");
  EXPECT_EQ(message("1:100000000:1"), "error: --omega: more than 100000 values in \"1:100000000:1\"");
  EXPECT_EQ(message("1:2:x"), "error: --omega: expected a number, got \"x\"");
}
