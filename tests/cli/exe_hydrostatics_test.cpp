// `bulkshift hydrostatics` run as a subprocess: the table, the JSON keys and units, the SVG,
// and exit code 2 with the file/pointer message on a bad vessel file.
#include <gtest/gtest.h>

#include "exe_util.hpp"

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
  Sandbox() : exe::Sandbox("hydro") {}
};

}  // namespace

TEST(ExeHydrostatics, PaperBargeJsonAndPlot) {
  Sandbox s;
  const std::string vessel = kSource + "/examples/paper-barge/vessel.json";
  const Outcome r = s.run({"hydrostatics", vessel, "--json", "h.json", "--out", "out"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("gm_m"), std::string::npos);
  EXPECT_NE(r.out.find("vanishing_stability_deg"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(slurp(s.dir() / "h.json"));
  for (const char* key : {"gz", "gz_fixed_axis", "gm_m", "kb_m", "bm_m", "km_m", "kg_m", "displacement_kg", "draft_m",
                          "deck_edge_immersion_deg", "bilge_emergence_deg", "vanishing_stability_deg",
                          "downflooding_deg", "max_gz_m", "max_gz_angle_deg", "area_0_30_m_rad", "area_0_40_m_rad",
                          "area_30_40_m_rad", "area_0_flooding_m_rad", "fixed_axis"})
    EXPECT_TRUE(j.contains(key)) << key;
  ASSERT_TRUE(j["gz"].is_array());
  EXPECT_EQ(j["gz"].size(), 181u);  // 0..180 deg in 1-deg steps
  EXPECT_TRUE(j["gz"][30].contains("heel_deg") && j["gz"][30].contains("gz_m"));
  EXPECT_NEAR(j["gz"][30]["heel_deg"].get<double>(), 30.0, 1e-12);
  // roll.md 2.3: GZ(30 deg) = 0.02359 m at KG 0.110; GM 0.0326; bilge emergence 32.9 deg.
  EXPECT_NEAR(j["gz"][30]["gz_m"].get<double>(), 0.02359, 5e-6);
  EXPECT_NEAR(j["gm_m"].get<double>(), 0.0326, 5e-5);
  EXPECT_NEAR(j["bilge_emergence_deg"].get<double>(), 32.9, 0.05);
  EXPECT_NEAR(j["displacement_kg"].get<double>(), 74.8, 1e-9);
  // The box self-rights (roll.md 2.3): no vanishing angle up to 180 deg.
  EXPECT_TRUE(j["vanishing_stability_deg"].is_null());
  EXPECT_TRUE(fs::exists(s.dir() / "out" / "hydrostatics.json"));
  const std::string svg = slurp(s.dir() / "out" / "gz.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("fixed axis"), std::string::npos);
}

TEST(ExeHydrostatics, KgOptionOverridesFile) {
  Sandbox s;
  const std::string vessel = kSource + "/examples/paper-barge/vessel.json";
  const Outcome r = s.run({"hydrostatics", vessel, "--kg", "0.12", "--json", "h.json", "--max-heel", "60"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(s.dir() / "h.json"));
  EXPECT_NEAR(j["gm_m"].get<double>(), 0.0226, 5e-5);      // roll.md 2.3
  EXPECT_NEAR(j["gz"][30]["gz_m"].get<double>(), 0.0186, 5e-5);
  EXPECT_EQ(j["gz"].size(), 61u);
}

TEST(ExeHydrostatics, HandysizeRuns) {
  Sandbox s;
  const Outcome r =
      s.run({"hydrostatics", kSource + "/examples/vessels/handysize-midship.json", "--json", "h.json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(s.dir() / "h.json"));
  EXPECT_GT(j["gm_m"].get<double>(), 0.15);
  EXPECT_FALSE(j["downflooding_deg"].is_null());
}

TEST(ExeHydrostatics, BadFileExitsTwoWithPointer) {
  Sandbox s;
  s.write("bad.json", R"({"length_m": 2, "water_density_kg_per_m3": 1000,
    "hull": {"kind": "box", "beam_m": -0.34, "depth_m": 0.3, "draft_m": 0.11},
    "hull_mass_kg": 37.4, "hull_kg_m": 0.16, "hull_radius_of_gyration_m": 0.11, "kg_m": 0.11})");
  const Outcome r = s.run({"hydrostatics", "bad.json"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.json: /hull/beam_m: expected a number > 0, got -0.34"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());

  s.write("nokg.json", R"({"length_m": 2, "water_density_kg_per_m3": 1000,
    "hull": {"kind": "box", "beam_m": 0.34, "depth_m": 0.3, "draft_m": 0.11},
    "hull_mass_kg": 37.4, "hull_kg_m": 0.16, "hull_radius_of_gyration_m": 0.11})");
  const Outcome n = s.run({"hydrostatics", "nokg.json"});
  EXPECT_EQ(n.code, 2);
  EXPECT_NE(n.err.find("no KG"), std::string::npos) << n.err;

  const Outcome m = s.run({"hydrostatics", "missing.json"});
  EXPECT_EQ(m.code, 2);
  EXPECT_NE(m.err.find("missing.json"), std::string::npos) << m.err;

  const Outcome st = s.run({"hydrostatics", kSource + "/examples/paper-barge/vessel.json", "--step", "0"});
  EXPECT_EQ(st.code, 2);
  EXPECT_NE(st.err.find("--step: expected a number in (0, 90], got 0"), std::string::npos) << st.err;
}
