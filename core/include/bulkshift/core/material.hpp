#pragma once
/// \file material.hpp
/// Material and contact-law choices as the user states them (SI units). The contact
/// module (contact_laws.hpp) turns a pair of materials into precomputed pair parameters.
#include <optional>
#include <string>

namespace bulkshift::core {

/// Normal force law. See docs/contact-laws.md for the equations.
enum class NormalLaw {
  Hertz,   ///< F = 4/3 E* sqrt(R*) xi^1.5 + eta(e) sqrt(m* k_secant) xi_dot: constant restitution
  Seed,    ///< F = k_n xi^1.5 + gamma_n xi^0.5 xi_dot (Kuwabara-Kono; the seed paper's law)
  Linear,  ///< F = k xi + gamma xi_dot, gamma from e (constant restitution)
};
/// Tangential force law.
enum class TangentialLaw {
  Mindlin,         ///< Cundall-Strack / Mindlin spring with history, Coulomb cap (default)
  ViscousCoulomb,  ///< F_t = -min(|gamma_s u_s|, mu|F_n|) sign(u_s): the seed's law, creeps
};
/// Rolling resistance law.
enum class RollingLaw {
  None,
  Epsd,  ///< elastic-plastic spring-dashpot (type C), cap mu_r R* F_n
};

/// The laws in force for a whole world (one choice per kind).
struct ContactModel {
  NormalLaw normal = NormalLaw::Hertz;
  TangentialLaw tangential = TangentialLaw::Mindlin;
  RollingLaw rolling = RollingLaw::Epsd;
};

/// A material, particle or wall. Every field is SI; dimensionless ones say so.
struct MaterialSpec {
  std::string name = "default";
  double density = 1310.0;          ///< solid density, kg/m^3
  double youngsModulus = 1.0e7;     ///< E, Pa
  double poissonRatio = 0.3;        ///< nu, dimensionless, in (-1, 0.5)
  double restitution = 0.8;         ///< e in (0, 1]: target normal restitution (Hertz, Linear);
                                    ///< for Seed, e at restitutionSpeed when gammaN is not given
  double restitutionSpeed = 1.0;    ///< m/s: impact speed at which e is meant (Seed law only)
  double frictionStatic = 0.5;      ///< mu_s, dimensionless: stick limit |F_t| <= mu_s F_n
  double frictionDynamic = 0.5;     ///< mu_d, dimensionless: sliding force mu_d F_n (<= mu_s)
  double rollingFriction = 0.0;     ///< mu_r, dimensionless: rolling torque cap mu_r R* F_n
  double rollingDamping = 0.3;      ///< eta_r: rolling dashpot as a fraction of critical
  double tangentialDamping = 1.0;   ///< eta_t / eta_n, dimensionless (LAMMPS 'tangential ... 1.0')
  /// Raw coefficients (override the material-derived ones when set):
  std::optional<double> kn;       ///< Seed: k_n, N/m^1.5; Linear: k, N/m
  std::optional<double> gammaN;   ///< Seed: gamma_n, N s/m^1.5; Linear: gamma, N s/m
  std::optional<double> gammaS;   ///< ViscousCoulomb: gamma_s, N s/m
  std::optional<double> kt;       ///< tangential spring, N/m (replaces 8 G* a or 2/7 k)
};

inline MaterialSpec defaultMaterial() { return {}; }

/// Characteristic impact speed used by the Linear law's Hertz-equivalent stiffness, m/s.
constexpr double kLinearCharacteristicSpeed = 1.0;

}  // namespace bulkshift::core
