#pragma once
/// \file particles.hpp
/// Particle sizes and inertia. 2D particles are either discs or spheres confined to the
/// plane; the choice fixes mass and moment of inertia (docs/2d-3d-mapping.md).
#include <cstdint>
#include <vector>

#include "bulkshift/core/rng.hpp"

namespace bulkshift::core {

enum class Inertia {
  Disc,    ///< m = rho_A pi r^2 with rho_A = rho * discThickness, I = m r^2 / 2
  Sphere,  ///< m = 4/3 pi r^3 rho, I = 2/5 m r^2 (the seed paper, LAMMPS 2D default)
};

enum class SizeDistribution {
  Uniform,          ///< diameters uniform in [dMin, dMax]
  TruncatedNormal,  ///< normal(mean, sd) truncated to [dMin, dMax] (rejection)
  Discrete,         ///< a mixture of diameters with number fractions
};

struct SizeSpec {
  SizeDistribution distribution = SizeDistribution::Uniform;
  double dMin = 2.7e-3;  ///< m
  double dMax = 3.3e-3;  ///< m
  double mean = 3.0e-3;  ///< m (TruncatedNormal)
  double sd = 0.15e-3;   ///< m (TruncatedNormal)
  std::vector<double> diameters;  ///< m (Discrete)
  std::vector<double> fractions;  ///< number fractions (Discrete), summing to 1
  /// Draws one diameter, m.
  double draw(Rng& rng) const;
  /// Mean of d and of d^2, d^3 (for mass estimates).
  double meanPower(int k) const;
  double largest() const;
  double smallest() const;
};

struct ParticleSpec {
  SizeSpec size;
  Inertia inertia = Inertia::Sphere;
  double discThickness = 0.0;  ///< m, Disc only: 0 = the mean diameter
  int material = 0;            ///< index into WorldSpec::materials
};

/// Mass (kg) and moment of inertia (kg m^2) of one particle of radius r, density rho.
struct MassProps {
  double mass, inertia;
};
MassProps massProps(Inertia kind, double radius, double density, double discThickness);

}  // namespace bulkshift::core
