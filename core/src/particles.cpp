#include "bulkshift/core/particles.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "bulkshift/core/vec.hpp"

namespace bulkshift::core {

double SizeSpec::draw(Rng& rng) const {
  switch (distribution) {
    case SizeDistribution::Uniform: return rng.uniform(dMin, dMax);
    case SizeDistribution::TruncatedNormal:
      for (int k = 0; k < 1000000; ++k) {
        const double d = mean + sd * rng.normal();
        if (d >= dMin && d <= dMax) return d;
      }
      return std::clamp(mean, dMin, dMax);
    case SizeDistribution::Discrete: {
      const double u = rng.uniform();
      double acc = 0.0;
      for (std::size_t k = 0; k < diameters.size(); ++k) {
        acc += fractions[k];
        if (u < acc) return diameters[k];
      }
      return diameters.back();
    }
  }
  return dMin;
}

double SizeSpec::meanPower(int k) const {
  switch (distribution) {
    case SizeDistribution::Uniform:
      if (dMax - dMin < 1e-15) return std::pow(dMin, k);
      return (std::pow(dMax, k + 1) - std::pow(dMin, k + 1)) / ((k + 1) * (dMax - dMin));
    case SizeDistribution::TruncatedNormal: {
      // Numerical quadrature of the truncated normal (no closed form needed here).
      const int n = 2000;
      double num = 0.0, den = 0.0;
      for (int i = 0; i < n; ++i) {
        const double d = dMin + (dMax - dMin) * (i + 0.5) / n;
        const double w = std::exp(-0.5 * ((d - mean) / sd) * ((d - mean) / sd));
        num += w * std::pow(d, k);
        den += w;
      }
      return den > 0 ? num / den : std::pow(mean, k);
    }
    case SizeDistribution::Discrete: {
      double s = 0.0;
      for (std::size_t i = 0; i < diameters.size(); ++i) s += fractions[i] * std::pow(diameters[i], k);
      return s;
    }
  }
  return 0.0;
}

double SizeSpec::largest() const {
  if (distribution == SizeDistribution::Discrete) return *std::max_element(diameters.begin(), diameters.end());
  return dMax;
}
double SizeSpec::smallest() const {
  if (distribution == SizeDistribution::Discrete) return *std::min_element(diameters.begin(), diameters.end());
  return dMin;
}

MassProps massProps(Inertia kind, double r, double rho, double discThickness) {
  if (kind == Inertia::Sphere) {
    const double m = 4.0 / 3.0 * kPi * r * r * r * rho;
    return {m, 0.4 * m * r * r};
  }
  const double m = rho * discThickness * kPi * r * r;
  return {m, 0.5 * m * r * r};
}

}  // namespace bulkshift::core
