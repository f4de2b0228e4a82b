// The application services: collide, pour, bench (see services.hpp).
#include "bulkshift/assess/services.hpp"
#include "bulkshift/assess/output_dir.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "num_text.hpp"
#include "bulkshift/core/checkpoint.hpp"
#include "bulkshift/core/output.hpp"
#include "bulkshift/core/packing.hpp"

namespace bulkshift::assess {

namespace fs = std::filesystem;
using namespace bulkshift::core;

// ---- collide ---------------------------------------------------------------------------

nlohmann::json CollideResult::toJson() const {
  auto list = [](const std::vector<CollisionResult>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& c : v)
      a.push_back({{"speed_m_s", c.speed}, {"restitution", c.restitution}, {"contact_time_s", c.contactTime},
                   {"max_overlap_m", c.maxOverlap}});
    return a;
  };
  return {{"impacts", list(impacts)}, {"wall_impacts", list(wallImpacts)}, {"time_step_s", timeStep}};
}

CollideResult runCollide(const CollideRequest& req) {
  WorldSpec w = defaultWorldSpec();
  w.materials = {req.material, req.material};
  w.materials[1].name = req.material.name + " (wall)";
  w.container.wallMaterial = 1;
  w.contact.normal = req.law;
  w.contact.rolling = RollingLaw::None;
  w.particles.size.dMin = w.particles.size.dMax = req.diameter;
  CollideResult r;
  for (double v : req.speeds) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      Diagnostics d;
      d.error("--speed", "expected speeds > 0 m/s, got " + std::to_string(v));
      throw InputError(d);
    }
    WorldSpec wv = w;
    wv.solver.impactSpeed = v;
    auto m = compile(wv);
    r.timeStep = m->dt;
    r.impacts.push_back(collideParticles(*m, req.diameter, v));
    r.wallImpacts.push_back(collideWall(*m, req.diameter, v));
  }
  return r;
}

// ---- pour ------------------------------------------------------------------------------

nlohmann::json PourResult::toJson() const {
  const auto& p = packing;
  return {{"particles", p.particles},
          {"bed_height_m", p.bedHeight},
          {"packing_fraction", p.packingFraction},
          {"centre_of_mass_m", {p.centreOfMass.x(), p.centreOfMass.y()}},
          {"mass_kg_per_slice", p.mass},
          {"settle_time_s", p.settleTime},
          {"steps", p.steps},
          {"removed_by_strike_off", p.removedByStrikeOff},
          {"fell_out", p.fellOut},
          {"checkpoint", checkpoint}};
}

PourResult runPour(const CaseSpec& c, const std::string& outDir, ProgressSink& progress, const CancelToken& cancel) {
  Diagnostics warn;
  auto model = compile(c.world, &warn);
  for (const auto& d : warn.items) progress.warning((c.source.empty() ? "" : c.source + ": ") + d.path + ": " + d.message);
  prepareOutputDir(outDir, progress);
  fs::create_directories(fs::path(outDir) / "frames");
  State s;
  WorkspacePtr ws = makeWorkspace(*model);
  PvdSeries pvd((fs::path(outDir) / "pour.pvd").string());
  CsvSeries csv((fs::path(outDir) / "pour.csv").string(),
                {"time_s", "particles", "kinetic_energy_j", "com_x_m", "com_y_m", "contacts", "max_overlap_ratio",
                 "energy_residual_j"});
  writeWallsVtp((fs::path(outDir) / "frames" / "walls.vtp").string(), *model, s.container);
  int frame = 0;
  double nextFrame = 0.0, nextRow = 0.0;
  const double frameEvery = 0.05;
  auto writeFrame = [&] {
    const std::string name = "particles_" + std::to_string(frame++) + ".vtp";
    writeParticlesVtp((fs::path(outDir) / "frames" / name).string(), s, &coordination(*ws));
    pvd.add(s.time, "frames/" + name);
  };
  PackingResult res;
  double maxOverlap = 0.0;
  std::uint32_t maxEscaped = 0;
  try {
  res = pourAndSettle(*model, c.packing, s, *ws, {}, [&](double f, const char* stage) {
    progress.progress(f, stage);
    const StepEvents ev = lastStepEvents(*model, *ws);
    if (ev.maxOverlapRatio > maxOverlap) {
      if (ev.overlapWarning && maxOverlap <= c.world.solver.overlapWarning)
        progress.warning("overlap of " + std::to_string(100.0 * ev.maxOverlapRatio) +
                         " % of a diameter (above " + std::to_string(100.0 * c.world.solver.overlapWarning) +
                         " %): the contacts are too soft for this load, or the time step too large");
      maxOverlap = ev.maxOverlapRatio;
    }
    maxEscaped = std::max(maxEscaped, ev.escaped);
    if (s.time >= nextRow) {
      const Vec2 com = centreOfMass(s);
      const Energies e = energies(*model, s, *ws);
      csv.row({s.time, static_cast<double>(s.size()), e.kinetic, com.x(), com.y(), static_cast<double>(ev.contacts),
               ev.maxOverlapRatio, e.residual});
      nextRow = s.time + c.output.csvInterval;
    }
    if (c.output.frames > 0 && s.time >= nextFrame && frame < c.output.frames) {
      writeFrame();
      nextFrame = s.time + frameEvery;
    }
    return !cancel.cancelled();
  });
  } catch (const RunError&) {
    if (!cancel.cancelled()) throw;
    // Cancelled: the frames and CSV rows written so far stay; the partial state is kept
    // as checkpoint.partial.bin (not a settled packing, so not under the usual name).
    writeFrame();
    writeCheckpoint(s, (fs::path(outDir) / "checkpoint.partial.bin").string());
    throw Cancelled{};
  }
  writeFrame();
  PourResult out;
  out.packing = res;
  out.checkpoint = (fs::path(outDir) / "checkpoint.bin").string();
  writeCheckpoint(s, out.checkpoint);
  out.summary = (fs::path(outDir) / "summary.json").string();
  nlohmann::json j = out.toJson();
  j["time_step_s"] = model->dt;
  j["contact_time_s"] = model->timeStep.contactTime;
  j["case"] = c.source;
  j["max_overlap_ratio"] = maxOverlap;
  j["particles_escaped"] = maxEscaped;
  j["warnings"] = nlohmann::json::array();
  for (const auto& d : warn.items) j["warnings"].push_back(d.path + ": " + d.message);
  if (maxOverlap > c.world.solver.overlapWarning)
    j["warnings"].push_back("max overlap " + std::to_string(100.0 * maxOverlap) + " % of a diameter");
  if (maxEscaped > 0) j["warnings"].push_back(std::to_string(maxEscaped) + " particles left the container");
  writeFileAtomic(out.summary, j.dump(2) + "\n");
  return out;
}

// ---- bench -----------------------------------------------------------------------------

nlohmann::json BenchResult::toJson() const {
  return {{"particles", particles},
          {"steps", steps},
          {"threads", threads},
          {"wall_seconds", wallSeconds},
          {"particle_steps_per_s", particleStepsPerSecond},
          {"contacts_per_particle", contactsPerParticle},
          {"setup_seconds", setupSeconds},
          {"rebuilds", rebuilds},
          {"bytes_per_particle", bytesPerParticle},
          {"stage_seconds",
           {{"kick_drift", profile.kickDrift},
            {"kinematics", profile.kinematics},
            {"neighbours", profile.neighbours},
            {"forces", profile.forces},
            {"kick", profile.kick},
            {"observe", profile.observe}}}};
}

namespace {
WorldSpec benchWorld(double width, int threads) {
  WorldSpec w = defaultWorldSpec();
  MaterialSpec m;
  m.name = "anchor";
  m.density = 1310.0;
  m.youngsModulus = 1.0e7;
  m.poissonRatio = 0.3;
  m.restitution = 0.8;
  m.frictionStatic = m.frictionDynamic = 0.5;
  m.rollingFriction = 0.0;
  m.tangentialDamping = 1.0;
  w.materials = {m, m};
  w.contact = {NormalLaw::Hertz, TangentialLaw::Mindlin, RollingLaw::None};
  w.particles.size.distribution = SizeDistribution::Uniform;
  w.particles.size.dMin = 2.7e-3;
  w.particles.size.dMax = 3.3e-3;
  w.particles.inertia = Inertia::Sphere;
  w.container = makeBox(width, width, true);
  w.container.wallMaterial = 1;
  w.solver.timeStep = 1.0e-5;
  w.solver.skin = 0.3e-3;
  w.solver.threads = threads;
  return w;
}
}  // namespace

BenchResult runBench(const BenchRequest& req, ProgressSink& progress) {
  if (req.particles < 10 || req.particles > 20'000'000 || req.threads < 1 || req.steps < 0) {
    Diagnostics d;
    d.error("--particles", "expected 10 to 2e7 particles, threads >= 1 and steps >= 0");
    throw InputError(d);
  }
  const auto t0 = std::chrono::steady_clock::now();
  State s;
  std::shared_ptr<const Model> model;
  WorkspacePtr ws;
  if (!req.bedFile.empty()) {
    std::ifstream f(req.bedFile);
    if (!f) {
      Diagnostics d;
      d.error(req.bedFile, "cannot open the bed file");
      throw InputError(d);
    }
    // First line: "[box] xlo xhi ylo yhi" (m); then "id x y radius" per particle (m).
    std::string header;
    std::getline(f, header);
    std::istringstream hs(header);
    if (header.rfind("box", 0) == 0) hs.ignore(3);
    double xlo, xhi, ylo, yhi;
    hs >> xlo >> xhi >> ylo >> yhi;
    if (!hs || !(xhi > xlo) || !(yhi > ylo)) {
      Diagnostics d;
      d.error(req.bedFile, "expected a first line '[box] xlo xhi ylo yhi' (m)");
      throw InputError(d);
    }
    model = compile(benchWorld(xhi - xlo, req.threads));
    ws = makeWorkspace(*model);
    // Every line checked (a malformed one used to end the reading silently, with the
    // particles before it): blank lines and "#" comments skipped; the first 20 problems told.
    Diagnostics bad;
    int problems = 0;
    auto problem = [&](int lineNo, const std::string& what) {
      if (++problems <= 20) bad.error(req.bedFile + ": line " + std::to_string(lineNo), what);
    };
    std::map<std::pair<double, double>, int> at;  // exact centres -> line (coincident discs have no normal)
    std::string line;
    int lineNo = 1;
    while (std::getline(f, line)) {
      ++lineNo;
      const auto first = line.find_first_not_of(" \t\r");
      if (first == std::string::npos || line[first] == '#') continue;
      std::istringstream ls(line);
      long long id;
      double x, y, r;
      std::string rest;
      if (!(ls >> id >> x >> y >> r) || (ls >> rest)) {
        problem(lineNo, "expected 'id x y radius' (m), got \"" + line.substr(0, 80) + "\"");
        continue;
      }
      if (!(r > 0.0) || !std::isfinite(r)) {
        problem(lineNo, "expected a radius > 0 (m), got " + detail::printNum(r));
        continue;
      }
      if (!(x > xlo && x < xhi && y > ylo) || !std::isfinite(y)) {
        problem(lineNo, "expected a centre inside the box (xlo < x < xhi, y > ylo), got (" + detail::printNum(x) + ", " +
                            detail::printNum(y) + ")");
        continue;
      }
      const auto [it, fresh] = at.emplace(std::make_pair(x, y), lineNo);
      if (!fresh) {
        problem(lineNo, "expected a centre of its own, got line " + std::to_string(it->second) + "'s (" +
                            detail::printNum(x) + ", " + detail::printNum(y) + ")");
        continue;
      }
      const MassProps mp = model->massOf(r, 0);
      s.addParticle(r, mp.mass, mp.inertia, 0, x - xlo, y - ylo);
    }
    if (problems == 0 && s.size() == 0) bad.error(req.bedFile, "expected at least one particle line 'id x y radius' (m)");
    if (problems > 20) bad.error(req.bedFile, "and " + std::to_string(problems - 20) + " more problems");
    if (bad.hasErrors()) throw InputError(bad);
  } else {
    // W from N so that the settled bed has height/width 0.36 at packing fraction 0.82.
    const double d2 = (3.3e-3 * 3.3e-3 * 3.3e-3 - 2.7e-3 * 2.7e-3 * 2.7e-3) / (3 * 0.6e-3);
    const double width = std::sqrt(req.particles * kPi / 4.0 * d2 / 0.82 / 0.36);
    model = compile(benchWorld(width, req.threads));
    ws = makeWorkspace(*model);
    PackingSpec ps;
    ps.fillMass = 0.0;
    ps.fillHeight = 0.0;
    const double mMean = 1310.0 * kPi / 6.0 * (std::pow(3.3e-3, 4) - std::pow(2.7e-3, 4)) / (4 * 0.6e-3);
    ps.fillMass = req.particles * mMean;
    ps.seed = req.seed;
    ps.strikeOff = false;
    ps.keThreshold = 1e-5;
    ps.dragTime = 0.05;
    pourAndSettle(*model, ps, s, *ws, {}, [&](double f, const char* stage) {
      progress.progress(0.5 * f, stage);
      return true;
    });
  }
  const int n = static_cast<int>(s.size());
  const int steps = req.steps > 0 ? req.steps : std::max(1, static_cast<int>(1e8 / n));
  StepInputs in;
  in.gravity = {0.0, -9.81};
  s.gravity = in.gravity;
  prepare(*model, s, *ws, in);
  std::size_t contacts = 0;
  for (auto z : coordination(*ws)) contacts += z;
  BenchResult r;
  r.contactsPerParticle = n ? static_cast<double>(contacts) / n : 0.0;
  const std::uint64_t rebuild0 = rebuildCount(*ws);
  const auto t1 = std::chrono::steady_clock::now();
  r.setupSeconds = std::chrono::duration<double>(t1 - t0).count();
  const double rate = 0.3 * kDegToRad;
  const int every = std::max(1, steps / 100);
  for (int k = 0; k < steps; ++k) {
    const double th = rate * (s.time + model->dt);
    in.gravity = {9.81 * std::sin(th), -9.81 * std::cos(th)};
    step(*model, s, *ws, in, &r.profile);
    if (k % every == 0) progress.progress(0.5 + 0.5 * k / steps, "bench");
  }
  const auto t2 = std::chrono::steady_clock::now();
  r.particles = n;
  r.steps = steps;
  r.threads = req.threads;
  r.wallSeconds = std::chrono::duration<double>(t2 - t1).count();
  r.particleStepsPerSecond = static_cast<double>(n) * steps / r.wallSeconds;
  r.rebuilds = rebuildCount(*ws) - rebuild0;
  r.bytesPerParticle = static_cast<double>(memoryBytes(s, *ws)) / n;
  return r;
}

}  // namespace bulkshift::assess
