// bulkshift collide: head-on collision calibration (assess::runCollide).
#include <cstdio>
#include <string>
#include <vector>

#include "bulkshift/assess/case_io.hpp"
#include "bulkshift/assess/services.hpp"
#include "bulkshift/core/contact_laws.hpp"
#include "cli_util.hpp"
#include "commands.hpp"

namespace bulkshift::cli {

namespace {
std::string lawNames() {
  std::string s;
  for (const auto& l : core::lawRegistry())
    if (l.kind == "normal") {
      if (!s.empty()) s += '|';
      s += l.name;
    }
  return s;
}

void printRows(const char* pair, const std::vector<core::CollisionResult>& rows) {
  for (const auto& r : rows)
    std::printf("%-9s %12.6g %12.6f %15.6g %14.6g\n", pair, r.speed, r.restitution, r.contactTime, r.maxOverlap);
}
}  // namespace

void defineCollide(CommandOptions& opts) {
  static const std::string lawHelp = "normal contact law: " + lawNames() + " (default hertz)";
  opts.visible.add_options()
      ("material", po::value<std::string>()->value_name("FILE"), "material file (default: the default material)")
      ("law", po::value<std::string>()->value_name("NAME"), lawHelp.c_str())
      ("youngs-modulus", po::value<double>()->value_name("PA"), "Young's modulus E, Pa")
      ("poisson-ratio", po::value<double>()->value_name("NU"), "Poisson's ratio, in (-1, 0.5)")
      ("restitution", po::value<double>()->value_name("E"), "target coefficient of restitution, in (0, 1]")
      ("kn", po::value<double>()->value_name("KN"), "raw normal stiffness (seed: k_n N/m^1.5; linear: k N/m)")
      ("gamma-n", po::value<double>()->value_name("GN"), "raw normal damping (seed: gamma_n N s/m^1.5; linear: N s/m)")
      ("density", po::value<double>()->value_name("RHO"), "solid density, kg/m^3")
      ("diameter", po::value<double>()->value_name("D"), "particle diameter, m (default 0.003)")
      ("speed", po::value<std::vector<std::string>>()->value_name("V[,V...]")->composing(),
       "impact speeds, m/s (repeatable; default 0.01,0.1,1)")
      ("json", po::value<std::string>()->value_name("FILE"), "also write the results as JSON");
}

int runCollide(const po::variables_map& vm) {
  assess::CollideRequest req;
  if (vm.count("material")) req.material = assess::loadMaterialFile(vm["material"].as<std::string>());
  if (vm.count("law")) {
    const std::string& name = vm["law"].as<std::string>();
    const core::LawInfo* law = core::findLaw("normal", name);
    if (law == nullptr) throw UsageError("--law: expected one of " + lawNames() + ", got \"" + name + "\"");
    req.law = static_cast<core::NormalLaw>(law->id);
  }
  using K = NumberRule::Kind;
  auto& m = req.material;
  if (vm.count("youngs-modulus")) m.youngsModulus = checkNumber("youngs-modulus", vm["youngs-modulus"].as<double>(), {K::Positive});
  if (vm.count("poisson-ratio"))
    m.poissonRatio = checkNumber("poisson-ratio", vm["poisson-ratio"].as<double>(), {K::OpenInterval, -1.0, 0.5});
  if (vm.count("restitution"))
    m.restitution = checkNumber("restitution", vm["restitution"].as<double>(), {K::HalfOpenInterval, 0.0, 1.0});
  if (vm.count("kn")) m.kn = checkNumber("kn", vm["kn"].as<double>(), {K::Positive});
  if (vm.count("gamma-n")) m.gammaN = checkNumber("gamma-n", vm["gamma-n"].as<double>(), {K::NonNegative});
  if (vm.count("density")) m.density = checkNumber("density", vm["density"].as<double>(), {K::Positive});
  if (vm.count("diameter")) req.diameter = checkNumber("diameter", vm["diameter"].as<double>(), {K::Positive});
  if (vm.count("speed")) req.speeds = parseNumberList("speed", vm["speed"].as<std::vector<std::string>>());
  std::string jsonPath;
  if (vm.count("json")) {
    jsonPath = vm["json"].as<std::string>();
    checkOutputFile("json", jsonPath);
  }

  const assess::CollideResult res = assess::runCollide(req);

  std::printf("law %s, material %s, diameter %g m, time step %g s\n", std::string(core::lawName(req.law)).c_str(),
              req.material.name.c_str(), req.diameter, res.timeStep);
  std::printf("%-9s %12s %12s %15s %14s\n", "pair", "speed_m_s", "restitution", "contact_time_s", "max_overlap_m");
  printRows("particle", res.impacts);
  printRows("wall", res.wallImpacts);
  std::fflush(stdout);
  if (!jsonPath.empty()) writeJsonFile(jsonPath, res.toJson());
  return kExitOk;
}

}  // namespace bulkshift::cli
