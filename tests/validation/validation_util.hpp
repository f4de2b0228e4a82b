#pragma once
// Shared helpers for the validation tests (tests/validation/*_test.cpp). Nothing here calls
// into core's own reference solutions: the ODE integrator below is written independently of
// core/src/contact_laws.cpp so that it can serve as the reference.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "bulkshift/core/model.hpp"
#include "bulkshift/core/state.hpp"
#include "bulkshift/core/step.hpp"

namespace bulkshift::validation {

using core::Vec2;

/// Result of one integrated head-on collision.
struct OdeCollision {
  double restitution = 0.0;  ///< rebound / impact speed
  double contactTime = 0.0;  ///< first touch to overlap back at zero, s (or units)
  double maxOverlap = 0.0;
  int steps = 0;
};

/// Adaptive Dormand-Prince 5(4) integration of a single normal contact
///   m xi'' = -max(0, F(xi, xi')),   xi(0) = 0, xi'(0) = v0 > 0,
/// with F = xi^p * g(xi, xi') where g is the "clip function": the total force is zero
/// (clipped) once g <= 0 on the way out. After the clip the motion is free (xi'' = 0,
/// the force stays clipped because g keeps falling), so the rebound speed is |xi'| at the
/// clip event, which is located to round-off by bisection on the last step size. For an
/// undamped law g = k xi and the event is xi = 0.
///   acc(x, v): the acceleration while in contact (x > 0, or x = 0 moving in: a law whose
///   force jumps at first touch, like the linear dashpot, gets its jump); g(x, v): the clip
///   function. xs, vs: scales for the error norm. rtol: relative tolerance. clip = false:
///   the force may turn attractive and the contact ends at x = 0 (the textbook collision).
inline OdeCollision integrateCollision(const std::function<double(double, double)>& acc,
                                       const std::function<double(double, double)>& g, double v0, double xs,
                                       double vs, double rtol, bool clip = true) {
  // Dormand-Prince coefficients.
  static constexpr double a21 = 1.0 / 5;
  static constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
  static constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  static constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
  static constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                          a65 = -5103.0 / 18656;
  static constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
  static constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                          e6 = 22.0 / 525, e7 = -1.0 / 40;
  auto f = [&](double x, double v) {
    if (x < 0.0 || (x == 0.0 && v <= 0.0)) return 0.0;  // out of contact
    const double a = acc(x, v);
    return (a < 0.0 || !clip) ? a : 0.0;  // clipped: the force is never attractive
  };
  auto ended = [&](double x, double v) { return x <= 0.0 || (clip && g(x, v) <= 0.0); };
  // One DP step of size h from (x, v); returns the 5th-order result and the error estimate.
  auto dpStep = [&](double x, double v, double h, double& xn, double& vn, double& err) {
    const double k1x = v, k1v = f(x, v);
    double xx = x + h * a21 * k1x, vv = v + h * a21 * k1v;
    const double k2x = vv, k2v = f(xx, vv);
    xx = x + h * (a31 * k1x + a32 * k2x);
    vv = v + h * (a31 * k1v + a32 * k2v);
    const double k3x = vv, k3v = f(xx, vv);
    xx = x + h * (a41 * k1x + a42 * k2x + a43 * k3x);
    vv = v + h * (a41 * k1v + a42 * k2v + a43 * k3v);
    const double k4x = vv, k4v = f(xx, vv);
    xx = x + h * (a51 * k1x + a52 * k2x + a53 * k3x + a54 * k4x);
    vv = v + h * (a51 * k1v + a52 * k2v + a53 * k3v + a54 * k4v);
    const double k5x = vv, k5v = f(xx, vv);
    xx = x + h * (a61 * k1x + a62 * k2x + a63 * k3x + a64 * k4x + a65 * k5x);
    vv = v + h * (a61 * k1v + a62 * k2v + a63 * k3v + a64 * k4v + a65 * k5v);
    const double k6x = vv, k6v = f(xx, vv);
    xn = x + h * (b1 * k1x + b3 * k3x + b4 * k4x + b5 * k5x + b6 * k6x);
    vn = v + h * (b1 * k1v + b3 * k3v + b4 * k4v + b5 * k5v + b6 * k6v);
    const double k7x = vn, k7v = f(xn, vn);
    const double ex = h * (e1 * k1x + e3 * k3x + e4 * k4x + e5 * k5x + e6 * k6x + e7 * k7x);
    const double ev = h * (e1 * k1v + e3 * k3v + e4 * k4v + e5 * k5v + e6 * k6v + e7 * k7v);
    err = std::max(std::abs(ex) / (rtol * xs), std::abs(ev) / (rtol * vs));
  };
  OdeCollision r;
  double t = 0.0, x = 0.0, v = v0;
  double h = 1e-6 * xs / vs;
  for (int it = 0; it < 10000000; ++it) {
    double xn, vn, err;
    dpStep(x, v, h, xn, vn, err);
    if (err > 1.0) {
      h *= std::max(0.1, 0.9 * std::pow(err, -0.2));
      continue;
    }
    ++r.steps;
    const bool event = xn < x && ended(xn, vn);  // on the way out
    if (!event) {
      t += h;
      x = xn;
      v = vn;
      r.maxOverlap = std::max(r.maxOverlap, x);
      h *= std::min(5.0, 0.9 * std::pow(std::max(err, 1e-10), -0.2));
      continue;
    }
    // Bisect the step size for the clip event g = 0 (or x = 0 for an undamped law).
    double lo = 0.0, hi = h;
    for (int b = 0; b < 200 && hi - lo > 1e-16 * hi; ++b) {
      const double mid = 0.5 * (lo + hi);
      double xm, vm, em;
      dpStep(x, v, mid, xm, vm, em);
      if (ended(xm, vm)) hi = mid;
      else lo = mid;
    }
    double xe, ve, ee;
    dpStep(x, v, hi, xe, ve, ee);
    t += hi;
    // Free flight from the clip point to zero overlap.
    r.restitution = -ve / v0;
    r.contactTime = t + std::max(xe, 0.0) / std::max(-ve, 1e-300);
    return r;
  }
  return r;
}

/// Exact restitution of the clipped linear collision X'' = -(X + c X'), X(0) = 0, X'(0) = 1
/// (c < 2): X = e^(-c t/2) sin(w t)/w, w = sqrt(1 - c^2/4), clipped when X + c X' = 0.
inline double linearClippedRestitutionExact(double c) {
  const double z = 0.5 * c, w = std::sqrt(1.0 - 0.25 * c * c);
  // X + c X' = e^(-z t) [sin(wt) (1 - c z)/w + c cos(wt)] = 0, first root with wt in (0, pi).
  double th = std::atan2(-c, (1.0 - c * z) / w);
  while (th <= 0.0) th += 3.14159265358979323846;
  const double t = th / w;
  return -std::exp(-z * t) * (std::cos(w * t) - (z / w) * std::sin(w * t));
}

/// The dimensionless collision used by core's calibration, X'' = -max(0, X^1.5 + c X^p X')
/// (Hertz p = 1/4, Seed p = 1/2) or -max(0, X + c X') (Linear), X'(0) = 1, integrated by
/// integrateCollision. `clip = false` removes the clipping (the force may pull, and the
/// contact ends when X returns to 0): the textbook collision without the correction.
inline double dimensionlessRestitutionRef(core::NormalLaw law, double c, bool clip = true, double rtol = 1e-11) {
  using core::NormalLaw;
  const double p = law == NormalLaw::Hertz ? 0.25 : 0.5;
  std::function<double(double, double)> acc, g;
  if (law == NormalLaw::Linear) {
    acc = [c](double x, double v) { return -(x + c * v); };
    g = [c](double x, double v) { return x + c * v; };
  } else {
    acc = [c, p](double x, double v) { return -(x * std::sqrt(x) + c * std::pow(x, p) * v); };
    // F = X^p (X^(1.5-p) + c X'): the clip function is the bracket.
    g = [c, p](double x, double v) { return std::copysign(std::pow(std::abs(x), 1.5 - p), x) + c * v; };
  }
  return integrateCollision(acc, g, 1.0, 1.0, 1.0, rtol, clip).restitution;
}

/// A single floor segment (open polyline) from x0 to x1 at height 0.
inline core::ContainerSpec floorContainer(double x0, double x1) {
  core::ContainerSpec c;
  c.walls = {core::Polyline{{{x0, 0.0}, {x1, 0.0}}, false, "floor"}};
  c.pivot = {0.0, 0.0};
  c.interior = {{x0, 0.0}, {x1, 0.0}, {x1, 1.0}, {x0, 1.0}};
  return c;
}

/// Static Hertz overlap of a particle of radius r pressed on a wall by normal load w:
/// 4/3 E* sqrt(r) xi^1.5 = w.
inline double hertzStaticOverlap(double eStar, double r, double w) {
  return std::pow(w / (4.0 / 3.0 * eStar * std::sqrt(r)), 2.0 / 3.0);
}

/// E* of two materials.
inline double effectiveModulus(double e1, double nu1, double e2, double nu2) {
  return 1.0 / ((1 - nu1 * nu1) / e1 + (1 - nu2 * nu2) / e2);
}

/// Least-squares straight line y = a + b x; returns b.
inline double fitSlope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sx += x[k];
    sy += y[k];
    sxx += x[k] * x[k];
    sxy += x[k] * y[k];
  }
  const double d = n * sxx - sx * sx;
  return (n * sxy - sx * sy) / d;
}

// A world for one particle on a floor from x0 to x1: soft-ish Hertz contacts (E = 1e7 Pa,
// static overlap about 0.15 % of a 10 mm disc), e = 0.5 to damp start-up transients,
// friction mu (static = dynamic) and rolling friction muR, walls of the same material.
inline core::WorldSpec singleDiscWorld(double mu, double muR, double x0, double x1) {
  core::WorldSpec w = core::defaultWorldSpec();
  core::MaterialSpec mat = core::defaultMaterial();
  mat.youngsModulus = 1e7;
  mat.restitution = 0.5;
  mat.frictionStatic = mat.frictionDynamic = mu;
  mat.rollingFriction = muR;
  w.materials = {mat, mat};
  w.container = floorContainer(x0, x1);
  w.container.wallMaterial = 1;
  return w;
}

// One compiled model with its state and workspace, stepped with fixed inputs: the
// single-particle tests (incline, rolling) share it.
struct SingleRun {
  std::shared_ptr<const core::Model> model;
  core::State state;
  core::WorkspacePtr ws;
  core::StepInputs in;
  void run(double seconds) {
    const double t1 = state.time + seconds;
    while (state.time < t1 - 0.5 * model->dt) core::step(*model, state, *ws, in);
  }
};

}  // namespace bulkshift::validation
