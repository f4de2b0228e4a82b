// Contact-law registry, material mixing and the restitution <-> damping calibration.
#include "bulkshift/core/contact_laws.hpp"

#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <sstream>

#include "bulkshift/core/diagnostics.hpp"
#include "contact_kernel.hpp"

namespace bulkshift::core {

namespace {
// The one table of laws (LAMMPS-style registry): kind, name, equation, inputs, enum id.
constexpr std::array<LawInfo, 7> kLaws{{
    {"normal", "hertz", "F_n = 4/3 E* sqrt(R*) xi^1.5 + c(e) sqrt(m* k_sec) xi_dot, k_sec = 4/3 E* sqrt(R* xi)",
     "youngs_modulus, poisson_ratio, restitution", static_cast<int>(NormalLaw::Hertz)},
    {"normal", "seed", "F_n = k_n xi^1.5 + gamma_n xi^0.5 xi_dot (Kuwabara-Kono; e falls with impact speed)",
     "kn, gamma_n (raw) or youngs_modulus, poisson_ratio, restitution at restitution_speed",
     static_cast<int>(NormalLaw::Seed)},
    {"normal", "linear", "F_n = k xi + gamma xi_dot, gamma = c(e) sqrt(m* k)",
     "kn (raw) or youngs_modulus (Hertz-equivalent k at 1 m/s), restitution or gamma_n",
     static_cast<int>(NormalLaw::Linear)},
    {"tangential", "mindlin", "F_t = -k_t xi_t - eta_t u_s, |F_t| <= mu_s F_n (slip at mu_d F_n), k_t = 8 G* a",
     "friction_static, friction_dynamic, tangential_damping, kt", static_cast<int>(TangentialLaw::Mindlin)},
    {"tangential", "viscous", "F_t = -min(|gamma_s u_s|, mu F_n) sign(u_s) (the seed's law; creeps under load)",
     "friction_dynamic, gamma_s", static_cast<int>(TangentialLaw::ViscousCoulomb)},
    {"rolling", "epsd", "M_r = -k_r theta_r - C_r w_r, |M_r| <= mu_r R* F_n, k_r = 2.25 S_n mu_r^2 R*^2",
     "rolling_friction, rolling_damping", static_cast<int>(RollingLaw::Epsd)},
    {"rolling", "none", "no rolling resistance", "", static_cast<int>(RollingLaw::None)},
}};

// Dimensionless single collision: X'' = -max(0, X^1.5 + c X^p X') (Hertz p = 1/4, Seed
// p = 1/2) or -max(0, X + c X') (Linear), X(0) = 0, X'(0) = 1; returns -X' at X = 0.
// Classical RK4 with a step far below the contact time (about 3 units), plus linear
// interpolation of the exit; the tests check it against an adaptive integrator.
double dimensionlessRestitution(NormalLaw law, double c) {
  auto acc = [law, c](double x, double v) {
    if (x < 0.0 || (x == 0.0 && v <= 0.0)) return 0.0;  // the linear law's jump at first touch counts
    double f;
    if (law == NormalLaw::Hertz) f = x * std::sqrt(x) + c * std::sqrt(std::sqrt(x)) * v;
    else if (law == NormalLaw::Seed) f = x * std::sqrt(x) + c * std::sqrt(x) * v;
    else f = x + c * v;
    return f > 0.0 ? -f : 0.0;
  };
  const double h = 2.0e-4;
  double x = 0.0, v = 1.0;
  for (int n = 0; n < 10000000; ++n) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (xn <= 0.0 && n > 0) return -vn;
    if (vn >= 0.0 && xn <= 0.0) return 0.0;
    x = xn;
    v = vn;
    if (v > 0.0 && x <= 0.0) return 0.0;
  }
  return 0.0;
}
}  // namespace

std::span<const LawInfo> lawRegistry() { return kLaws; }

const LawInfo* findLaw(std::string_view kind, std::string_view name) {
  for (const auto& l : kLaws)
    if (l.kind == kind && l.name == name) return &l;
  return nullptr;
}

namespace {
template <class E>
std::string_view nameOf(std::string_view kind, E e) {
  for (const auto& l : kLaws)
    if (l.kind == kind && l.id == static_cast<int>(e)) return l.name;
  return "?";
}
}  // namespace
std::string_view lawName(NormalLaw e) { return nameOf("normal", e); }
std::string_view lawName(TangentialLaw e) { return nameOf("tangential", e); }
std::string_view lawName(RollingLaw e) { return nameOf("rolling", e); }

double restitutionForDamping(NormalLaw law, double c) { return dimensionlessRestitution(law, c); }

double dampingForRestitution(NormalLaw law, double e) {
  if (!(e > 0.0 && e <= 1.0)) throw InputError([&] {
      Diagnostics d;
      d.error("", "restitution must be in (0, 1], got " + std::to_string(e));
      return d;
    }());
  if (e == 1.0) return 0.0;
  static std::mutex mutex;
  static std::map<std::pair<int, double>, double> cache;
  {
    std::lock_guard lock(mutex);
    auto it = cache.find({static_cast<int>(law), e});
    if (it != cache.end()) return it->second;
  }
  // e(c) falls monotonically with c; bracket, then bisect to 1e-12 relative.
  double lo = 0.0, hi = 1.0;
  while (dimensionlessRestitution(law, hi) > e && hi < 1e6) hi *= 2.0;
  for (int it = 0; it < 60 && (hi - lo) > 1e-12 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (dimensionlessRestitution(law, mid) > e) lo = mid;
    else hi = mid;
  }
  const double c = 0.5 * (lo + hi);
  std::lock_guard lock(mutex);
  cache[{static_cast<int>(law), e}] = c;
  return c;
}

PairParams mixPair(const ContactModel& model, const MaterialSpec& a, const MaterialSpec& b, double refRStar,
                   double refMStar) {
  PairParams p;
  const bool haveE = a.youngsModulus > 0.0 && b.youngsModulus > 0.0;
  if (haveE) {
    p.eStar = 1.0 / ((1.0 - a.poissonRatio * a.poissonRatio) / a.youngsModulus +
                     (1.0 - b.poissonRatio * b.poissonRatio) / b.youngsModulus);
    p.gStar = 1.0 / (2.0 * (2.0 - a.poissonRatio) * (1.0 + a.poissonRatio) / a.youngsModulus +
                     2.0 * (2.0 - b.poissonRatio) * (1.0 + b.poissonRatio) / b.youngsModulus);
    p.hertzK = 4.0 / 3.0 * p.eStar;
  }
  // Mixing of the dimensionless coefficients: the restitution and damping ratios by the
  // geometric mean, friction coefficients by the smaller of the two surfaces' values
  // would under-state a rough wall; we use the geometric mean throughout (LAMMPS default).
  auto gm = [](double x, double y) { return std::sqrt(x * y); };
  p.restitution = gm(a.restitution, b.restitution);
  p.muS = gm(a.frictionStatic, b.frictionStatic);
  p.muD = gm(a.frictionDynamic, b.frictionDynamic);
  p.muR = gm(a.rollingFriction, b.rollingFriction);
  p.etaR = gm(a.rollingDamping, b.rollingDamping);
  p.tangentialDamping = gm(a.tangentialDamping, b.tangentialDamping);
  auto rawOf = [](const std::optional<double>& x, const std::optional<double>& y) {
    if (x && y) return std::sqrt(*x * *y);
    if (x) return *x;
    if (y) return *y;
    return 0.0;
  };
  p.rawKn = rawOf(a.kn, b.kn);
  p.rawGammaN = rawOf(a.gammaN, b.gammaN);
  p.rawGammaS = rawOf(a.gammaS, b.gammaS);
  p.rawKt = rawOf(a.kt, b.kt);

  Diagnostics d;
  switch (model.normal) {
    case NormalLaw::Hertz:
      if (!haveE) d.error("", "the hertz law needs a Young's modulus > 0 for both materials");
      else p.dampC = dampingForRestitution(NormalLaw::Hertz, p.restitution);
      break;
    case NormalLaw::Linear:
      if (p.rawKn <= 0.0 && !haveE) d.error("", "the linear law needs kn or a Young's modulus");
      if (p.rawGammaN <= 0.0) p.dampC = dampingForRestitution(NormalLaw::Linear, p.restitution);
      break;
    case NormalLaw::Seed: {
      if (p.rawKn <= 0.0 && !haveE) d.error("", "the seed law needs kn or a Young's modulus");
      if (p.rawGammaN <= 0.0 && d.items.empty()) {
        // gamma_n from e at the reference speed for the reference pair: with
        // L = (m* v^2 / k)^(2/5) the dimensionless damping is c = gamma L^1.5 / (v m*).
        const double kn = p.rawKn > 0.0 ? p.rawKn : p.hertzK * std::sqrt(refRStar);
        const double v = std::max(a.restitutionSpeed, 1e-9);
        const double c = dampingForRestitution(NormalLaw::Seed, p.restitution);
        const double len = std::pow(refMStar * v * v / kn, 0.4);
        p.rawGammaN = c * v * refMStar / std::pow(len, 1.5);
      }
      break;
    }
  }
  if (model.tangential == TangentialLaw::Mindlin && p.rawKt <= 0.0 && !haveE && model.normal != NormalLaw::Linear)
    d.error("", "the mindlin law needs kt or a Young's modulus");
  if (d.hasErrors()) throw InputError(d);
  return p;
}

double normalElasticForce(NormalLaw law, const PairParams& p, double xi, double rStar, double mStar) {
  ContactInput in{xi, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, rStar, mStar, 1.0};
  switch (law) {
    case NormalLaw::Hertz: return detail::normalPart<NormalLaw::Hertz>(p, in).fEl;
    case NormalLaw::Seed: return detail::normalPart<NormalLaw::Seed>(p, in).fEl;
    case NormalLaw::Linear: return detail::normalPart<NormalLaw::Linear>(p, in).fEl;
  }
  return 0.0;
}

ContactOutput evaluateContact(const ContactModel& m, const PairParams& p, const ContactInput& in, ContactHistory& h,
                              double dt) {
  ContactOutput out;
  detail::dispatchLaws(m, [&]<NormalLaw n, TangentialLaw t, RollingLaw r>() { detail::contactKernel<n, t, r>(p, in, h, dt, out); });
  return out;
}

}  // namespace bulkshift::core
