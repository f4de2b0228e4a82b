// bulkshift hydrostatics: the upright hydrostatics and the GZ curve of a vessel file, free
// floating and about the seed's fixed axis, with the critical angles (assess/hull.hpp;
// docs/hydrostatics.md). Prints a table; --out writes gz.svg and hydrostatics.json,
// --json writes the JSON to a file.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bulkshift/assess/hull.hpp"
#include "bulkshift/core/checkpoint.hpp"
#include "cli_util.hpp"
#include "commands.hpp"

namespace bulkshift::cli {

void defineHydrostatics(CommandOptions& opts) {
  opts.visible.add_options()
      ("kg", po::value<double>()->value_name("M"), "KG of the loaded condition, m (default: the file's /kg_m)")
      ("max-heel", po::value<double>()->value_name("DEG")->default_value(180.0), "the curve's last heel, deg (0, 180]")
      ("step", po::value<double>()->value_name("DEG")->default_value(1.0), "heel step of the curve, deg")
      ("out", po::value<std::string>()->value_name("DIR"), "write gz.svg and hydrostatics.json into DIR (created if missing)")
      ("set", po::value<std::vector<std::string>>()->value_name("POINTER=VALUE")->composing(),
       "edit the vessel file before it is read, e.g. --set /hull/draft_m=0.12 (repeatable)")
      ("json", po::value<std::string>()->value_name("FILE"), "also write the results as JSON");
  opts.hidden.add_options()("vessel", po::value<std::string>(), "vessel file");
  opts.positional.add("vessel", 1);
}

namespace {

void row(const char* name, double value) { std::printf("%-28s %.6g\n", name, value); }

std::string deg(const std::optional<double>& x) {
  if (!x) return "none";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", *x * core::kRadToDeg);
  return buf;
}

std::string optNum(const std::optional<double>& x) {
  if (!x) return "none";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", *x);
  return buf;
}

void pair(const char* name, const std::string& a, const std::string& b) {
  std::printf("%-28s %-16s %s\n", name, a.c_str(), b.c_str());
}

std::string num(double x, const char* f = "%.6g") {
  char buf[32];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

}  // namespace

int runHydrostatics(const po::variables_map& vm) {
  if (!vm.count("vessel")) throw UsageError("missing the vessel file (VESSEL.json)");
  const std::string path = vm["vessel"].as<std::string>();
  std::vector<std::string> sets;
  if (vm.count("set")) sets = vm["set"].as<std::vector<std::string>>();
  std::string jsonPath, outDir;
  if (vm.count("json")) {
    jsonPath = vm["json"].as<std::string>();
    checkOutputFile("json", jsonPath);
  }
  if (vm.count("out")) {
    outDir = vm["out"].as<std::string>();
    if (outDir.empty()) throw UsageError("--out: expected a folder name, got \"\"");
    std::error_code ec;
    if (std::filesystem::exists(outDir, ec) && !std::filesystem::is_directory(outDir, ec))
      throw UsageError("--out: expected a folder, got the file \"" + outDir + "\"");
  }
  assess::GzOptions o;
  o.maxHeel = checkNumber("max-heel", vm["max-heel"].as<double>(), {NumberRule::Kind::HalfOpenInterval, 0.0, 180.0}) *
              core::kDegToRad;
  o.step = checkNumber("step", vm["step"].as<double>(), {NumberRule::Kind::HalfOpenInterval, 0.0, 90.0}) *
           core::kDegToRad;

  const assess::Vessel v = assess::loadVessel(path, sets);
  double kg = 0.0;
  if (vm.count("kg")) {
    kg = vm["kg"].as<double>();
    if (!std::isfinite(kg)) throw UsageError("--kg: expected a finite number, got " + num(kg));
  } else if (v.kg) {
    kg = *v.kg;
  } else {
    throw UsageError("no KG: give --kg M or /kg_m in " + path);
  }
  const double displacement = assess::designDisplacement(v);
  const assess::GzCurve c = assess::gzCurve(v, displacement, kg, o);
  const assess::Hydrostatics& h = c.upright;

  std::printf("%-28s %s\n", "vessel", v.name.c_str());
  row("length_m", v.length);
  row("beam_m", v.hull.beam);
  row("depth_m", v.hull.depth);
  row("draft_m", h.draft);
  row("displacement_kg", c.displacement);
  row("displaced_area_m2", h.area);
  row("displaced_volume_m3", h.volume);
  row("kb_m", h.kb);
  row("bm_m", h.bm);
  row("km_m", h.km);
  row("kg_m", c.kg);
  row("gm_m", c.gm);
  std::printf("\n");
  pair("", "free floating", "fixed axis");
  const auto& f = c.freeFloating;
  const auto& x = c.fixedAxis;
  pair("bilge_emergence_deg", deg(f.bilgeEmergence), deg(x.bilgeEmergence));
  pair("deck_edge_immersion_deg", deg(f.deckEdgeImmersion), deg(x.deckEdgeImmersion));
  pair("downflooding_deg", deg(f.downflooding), deg(x.downflooding));
  pair("loll_deg", deg(f.loll), deg(x.loll));
  pair("max_gz_m", num(f.maxGz), num(x.maxGz));
  pair("max_gz_angle_deg", num(f.maxGzAngle * core::kRadToDeg, "%.3f"), num(x.maxGzAngle * core::kRadToDeg, "%.3f"));
  pair("vanishing_stability_deg", deg(f.vanishingStability), deg(x.vanishingStability));
  pair("area_0_30_m_rad", num(f.area0to30), num(x.area0to30));
  pair("area_0_40_m_rad", num(f.area0to40), num(x.area0to40));
  pair("area_30_40_m_rad", num(f.area30to40), num(x.area30to40));
  pair("area_0_flooding_m_rad", optNum(f.area0toFlooding), optNum(x.area0toFlooding));
  std::printf("\n%-10s %-14s %-14s %s\n", "heel_deg", "gz_free_m", "gz_fixed_m", "axis_reaction_fraction");
  for (const auto& p : c.points) {
    const double d = p.heel * core::kRadToDeg;
    if (std::fabs(d / 10.0 - std::round(d / 10.0)) > 1e-9) continue;  // every 10 deg
    // + 0.0 prints a negative zero as 0.
    std::printf("%-10.1f %-14.6g %-14.6g %.4g\n", d, p.gzFree + 0.0, p.gzFixed + 0.0, p.axisReactionFraction + 0.0);
  }
  std::fflush(stdout);

  const nlohmann::json doc = assess::gzCurveToJson(v, c);
  if (!outDir.empty()) {
    std::filesystem::create_directories(outDir);
    const std::filesystem::path dir(outDir);
    core::writeFileAtomic((dir / "gz.svg").string(), assess::gzCurveSvg(v, c));
    writeJsonFile((dir / "hydrostatics.json").string(), doc);
    std::printf("\nplot                         %s\n", (dir / "gz.svg").string().c_str());
  }
  if (!jsonPath.empty()) writeJsonFile(jsonPath, doc);
  return kExitOk;
}

}  // namespace bulkshift::cli
