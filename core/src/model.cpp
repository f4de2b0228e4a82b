// compile(): all validation of a WorldSpec, the pair tables and the time-step analysis.
#include "bulkshift/core/model.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace bulkshift::core {

WorldSpec defaultWorldSpec() {
  WorldSpec w;
  MaterialSpec wall = defaultMaterial();
  wall.name = "wall";
  w.materials.push_back(wall);
  w.container = makeBox(0.34, 0.30, true);
  w.container.wallMaterial = 1;
  return w;
}

MassProps Model::massOf(double radius, int material) const {
  return massProps(spec.particles.inertia, radius, densityOf(material), discThickness);
}

double hertzContactTime(double mStar, double rStar, double eStar, double speed) {
  return 2.87 * std::pow(mStar * mStar / (rStar * eStar * eStar * speed), 0.2);
}

double rayleighTime(double radius, double density, double youngs, double poisson) {
  const double g = youngs / (2.0 * (1.0 + poisson));
  return kPi * radius * std::sqrt(density / g) / (0.1631 * poisson + 0.8766);
}

namespace {
std::string num(double v) {
  std::ostringstream o;
  o.precision(6);
  o << v;
  return o.str();
}

void checkMaterial(const MaterialSpec& m, const std::string& at, Diagnostics& d) {
  auto bad = [&](const char* field, const std::string& what, double v) {
    d.error(at + "/" + field, "expected " + what + ", got " + num(v));
  };
  if (!(m.density > 0.0) || !std::isfinite(m.density)) bad("density_kg_m3", "a number > 0", m.density);
  if (!(m.youngsModulus >= 0.0) || !std::isfinite(m.youngsModulus)) bad("youngs_modulus_pa", "a number >= 0", m.youngsModulus);
  if (!(m.poissonRatio > -1.0 && m.poissonRatio < 0.5)) bad("poisson_ratio", "a number in (-1, 0.5)", m.poissonRatio);
  if (!(m.restitution > 0.0 && m.restitution <= 1.0)) bad("restitution", "a number in (0, 1]", m.restitution);
  if (!(m.frictionStatic >= 0.0) || !std::isfinite(m.frictionStatic)) bad("friction_static", "a number >= 0", m.frictionStatic);
  if (!(m.frictionDynamic >= 0.0 && m.frictionDynamic <= m.frictionStatic))
    bad("friction_dynamic", "a number in [0, friction_static]", m.frictionDynamic);
  if (!(m.rollingFriction >= 0.0) || !std::isfinite(m.rollingFriction)) bad("rolling_friction", "a number >= 0", m.rollingFriction);
  if (!(m.rollingDamping >= 0.0) || !std::isfinite(m.rollingDamping)) bad("rolling_damping", "a number >= 0", m.rollingDamping);
  if (!(m.tangentialDamping >= 0.0) || !std::isfinite(m.tangentialDamping))
    bad("tangential_damping", "a number >= 0", m.tangentialDamping);
  if (!(m.restitutionSpeed > 0.0) || !std::isfinite(m.restitutionSpeed))
    bad("restitution_speed_m_s", "a number > 0", m.restitutionSpeed);
  for (auto [name, v] : {std::pair{"kn", m.kn}, {"gamma_n", m.gammaN}, {"gamma_s", m.gammaS}, {"kt", m.kt}})
    if (v && (!(*v >= 0.0) || !std::isfinite(*v))) bad(name, "a number >= 0", *v);
}
}  // namespace

std::shared_ptr<const Model> compile(const WorldSpec& spec, Diagnostics* warnings) {
  Diagnostics d;
  auto m = std::make_shared<Model>();
  m->spec = spec;
  m->contact = spec.contact;
  m->nMaterials = static_cast<int>(spec.materials.size());
  if (spec.materials.empty()) d.error("/materials", "expected at least one material");
  for (std::size_t k = 0; k < spec.materials.size(); ++k) checkMaterial(spec.materials[k], "/materials/" + std::to_string(k), d);
  const auto& ps = spec.particles;
  if (ps.material < 0 || ps.material >= m->nMaterials) d.error("/particles/material", "expected a material index");
  if (spec.container.wallMaterial < 0 || spec.container.wallMaterial >= m->nMaterials)
    d.error("/container/wall_material", "expected a material index");
  const SizeSpec& sz = ps.size;
  if (sz.distribution == SizeDistribution::Discrete) {
    if (sz.diameters.empty() || sz.diameters.size() != sz.fractions.size())
      d.error("/particles/size", "expected as many fractions as diameters, at least one");
    double s = 0.0;
    for (double f : sz.fractions) s += f;
    for (double dd : sz.diameters)
      if (!(dd > 0.0) || !std::isfinite(dd)) d.error("/particles/size/diameters", "expected diameters > 0, got " + num(dd));
    if (std::abs(s - 1.0) > 1e-9) d.error("/particles/size/fractions", "expected fractions summing to 1, got " + num(s));
  } else {
    if (!(sz.dMin > 0.0) || !std::isfinite(sz.dMin)) d.error("/particles/size/d_min", "expected a number > 0, got " + num(sz.dMin));
    if (!(sz.dMax >= sz.dMin) || !std::isfinite(sz.dMax))
      d.error("/particles/size/d_max", "expected a number >= d_min, got " + num(sz.dMax));
    if (sz.distribution == SizeDistribution::TruncatedNormal && !(sz.sd > 0.0))
      d.error("/particles/size/sd", "expected a number > 0, got " + num(sz.sd));
  }
  if (ps.inertia == Inertia::Disc && !(ps.discThickness >= 0.0))
    d.error("/particles/disc_thickness_m", "expected a number >= 0, got " + num(ps.discThickness));
  // Walls
  for (std::size_t pl = 0; pl < spec.container.walls.size(); ++pl) {
    const auto& line = spec.container.walls[pl];
    const std::string at = "/container/walls/" + std::to_string(pl);
    if (line.points.size() < 2) {
      d.error(at, "expected a polyline of at least 2 points");
      continue;
    }
    for (const auto& p : line.points)
      if (!std::isfinite(p.x()) || !std::isfinite(p.y())) d.error(at, "expected finite coordinates");
    if (line.closed && line.points.size() >= 3 && polygonSelfIntersects(line.points))
      d.error(at, "expected a simple polygon, but its edges cross");
    const int n = static_cast<int>(line.points.size());
    const int nseg = line.closed ? n : n - 1;
    const int first = static_cast<int>(m->segments.size());
    for (int k = 0; k < nseg; ++k) {
      Segment s;
      s.a = line.points[k];
      s.b = line.points[(k + 1) % n];
      s.polyline = static_cast<int>(pl);
      s.prev = (k > 0) ? first + k - 1 : (line.closed ? first + nseg - 1 : -1);
      s.next = (k < nseg - 1) ? first + k + 1 : (line.closed ? first : -1);
      if ((s.b - s.a).norm() <= 0.0) d.error(at, "expected distinct consecutive points");
      m->segments.push_back(s);
      m->segmentNames.push_back(line.name.empty() ? at : line.name + " #" + std::to_string(k));
    }
  }
  if (m->segments.empty()) d.error("/container/walls", "expected at least one wall segment");
  if (!spec.gravity.allFinite()) d.error("/gravity", "expected finite numbers");
  const auto& sv = spec.solver;
  if (!(sv.timeStep >= 0.0) || !std::isfinite(sv.timeStep)) d.error("/solver/time_step_s", "expected a number >= 0, got " + num(sv.timeStep));
  if (!(sv.contactTimeFraction >= 0.0)) d.error("/solver/contact_time_fraction", "expected a number >= 0");
  if (!(sv.impactSpeed > 0.0)) d.error("/solver/impact_speed_m_s", "expected a number > 0, got " + num(sv.impactSpeed));
  if (!(sv.skin >= 0.0)) d.error("/solver/skin_m", "expected a number >= 0, got " + num(sv.skin));
  if (sv.threads < 1 || sv.threads > 256) d.error("/solver/threads", "expected a whole number in [1, 256], got " + num(sv.threads));
  if (sv.sortInterval < 0) d.error("/solver/sort_interval", "expected a whole number >= 0");
  if (d.hasErrors()) throw InputError(d);

  m->dMax = sz.largest();
  m->dMin = sz.smallest();
  m->dMean = sz.meanPower(1);
  m->discThickness = ps.discThickness > 0.0 ? ps.discThickness : m->dMean;
  m->skin = sv.skin > 0.0 ? sv.skin : 0.1 * m->dMean;
  for (const auto& s : m->segments)
    m->wallRadius = std::max({m->wallRadius, (s.a - spec.container.pivot).norm(), (s.b - spec.container.pivot).norm()});

  // Pair tables, with the mean particle as the reference pair for speed-dependent laws.
  const int nm = m->nMaterials;
  const double rMean = 0.5 * m->dMean;
  try {
    m->pairTable.resize(nm * nm);
    m->wallTable.resize(nm);
    for (int a = 0; a < nm; ++a) {
      const MassProps ma = massProps(ps.inertia, rMean, spec.materials[a].density, m->discThickness);
      for (int b = 0; b < nm; ++b) {
        const MassProps mb = massProps(ps.inertia, rMean, spec.materials[b].density, m->discThickness);
        m->pairTable[a * nm + b] = mixPair(spec.contact, spec.materials[a], spec.materials[b], 0.5 * rMean,
                                           ma.mass * mb.mass / (ma.mass + mb.mass));
      }
      m->wallTable[a] = mixPair(spec.contact, spec.materials[a], spec.materials[spec.container.wallMaterial], rMean, ma.mass);
    }
  } catch (const InputError& e) {
    Diagnostics dd;
    for (auto item : e.diagnostics().items) {
      item.path = "/contact";
      dd.items.push_back(item);
    }
    throw InputError(dd);
  }

  // Time step: the shortest contact at the expected impact speed (smallest particle,
  // particle-particle and particle-wall) and the Rayleigh time.
  const int pm = ps.material;
  const double rMin = 0.5 * m->dMin;
  const MassProps mp = massProps(ps.inertia, rMin, spec.materials[pm].density, m->discThickness);
  const double v = sv.impactSpeed;
  auto contactTime = [&](const PairParams& p, double mStar, double rStar) {
    if (spec.contact.normal == NormalLaw::Linear) {
      const double k = normalElasticForce(NormalLaw::Linear, p, 1e-9, rStar, mStar) / 1e-9;
      const double gamma = p.rawGammaN > 0.0 ? p.rawGammaN : p.dampC * std::sqrt(mStar * k);
      const double w2 = k / mStar - (gamma / (2 * mStar)) * (gamma / (2 * mStar));
      return w2 > 0 ? kPi / std::sqrt(w2) : kPi * std::sqrt(mStar / k);
    }
    double esr;  // E* sqrt(R*)
    if (spec.contact.normal == NormalLaw::Seed && p.rawKn > 0.0) esr = 0.75 * p.rawKn;
    else esr = p.eStar * std::sqrt(rStar);
    return 2.87 * std::pow(mStar * mStar / (esr * esr * v), 0.2);
  };
  const double tcPP = contactTime(m->pair(pm, pm), 0.5 * mp.mass, 0.5 * rMin);
  const double tcPW = contactTime(m->wallTable[pm], mp.mass, rMin);
  TimeStepInfo& ts = m->timeStep;
  ts.contactTime = std::min(tcPP, tcPW);
  const double fraction = sv.contactTimeFraction > 0.0 ? sv.contactTimeFraction
                                                       : (spec.contact.normal == NormalLaw::Linear ? 200.0 : 50.0);
  double dtAuto = ts.contactTime / fraction;
  if (spec.materials[pm].youngsModulus > 0.0) {
    ts.rayleighTime = rayleighTime(rMin, spec.materials[pm].density, spec.materials[pm].youngsModulus,
                                   spec.materials[pm].poissonRatio);
    dtAuto = std::min(dtAuto, sv.rayleighFraction * ts.rayleighTime);
  }
  ts.userSet = sv.timeStep > 0.0;
  ts.chosen = ts.userSet ? sv.timeStep : dtAuto;
  // The safe limit: t_c/20 at the reference impact speed (docs/validation.md, "Time step and
  // stiffness"), or 0.4 of the Rayleigh time. The same for a step given outright and for one
  // given as a fraction of t_c (or of the Rayleigh time).
  const double tcLimit = ts.contactTime / kSafeContactTimeFraction;
  const bool aboveTc = ts.chosen > tcLimit;
  ts.unsafe = aboveTc || (ts.rayleighTime > 0 && ts.chosen > 0.4 * ts.rayleighTime);
  if (ts.unsafe && warnings) {
    const char* path = ts.userSet ? "/solver/time_step_s"
                       : aboveTc  ? "/solver/contact_time_fraction"
                                  : "/solver/rayleigh_fraction";
    warnings->warning(path, "time step " + num(ts.chosen) + " s is above the safe limit (t_c/" + num(kSafeContactTimeFraction) +
                                " = " + num(tcLimit) + " s, 0.4 Rayleigh time = " +
                                num(0.4 * ts.rayleighTime) + " s); the run may be inaccurate or blow up");
  }
  m->dt = ts.chosen;
  // The explicit viscous tangential dashpot: gamma_s dt / m_t, m_t with the rotation of
  // both bodies (a pair of the smallest particles) or of the particle (on a wall). Above 2
  // the case reader refuses it (assess), above 1 it is warned about here.
  if (spec.contact.tangential == TangentialLaw::ViscousCoulomb) {
    const double inv1 = 1.0 / mp.mass + rMin * rMin / mp.inertia;  // one body's 1/m + r^2/I
    const double ratioPP = m->pair(pm, pm).rawGammaS * m->dt * 2.0 * inv1;
    const double ratioPW = m->wallTable[pm].rawGammaS * m->dt * inv1;
    ts.viscousTangentialRatio = std::max(ratioPP, ratioPW);
    if (ts.viscousTangentialRatio > 1.0 && warnings)
      warnings->warning("/material/gamma_s", "gamma_s dt / m_t = " + num(ts.viscousTangentialRatio) +
                                                 " > 1: the explicit tangential dashpot overshoots; lower gamma_s or dt");
  }
  return m;
}

double contactTimeAt(const Model& m, double speed) {
  if (m.contact.normal == NormalLaw::Linear) return m.timeStep.contactTime;
  return m.timeStep.contactTime * std::pow(speed / m.spec.solver.impactSpeed, -0.2);
}

}  // namespace bulkshift::core
