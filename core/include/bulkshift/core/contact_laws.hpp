#pragma once
/// \file contact_laws.hpp
/// The contact-law module: one registry table (name -> parameters -> kernel), the pair
/// parameters precomputed once per material pair in compile(), and the force kernels.
///
/// Sign conventions (2D): n is the unit normal from j to i, t = (-n_y, n_x). The overlap
/// is xi = R_i + R_j - |x_i - x_j| and the normal relative velocity v_n = v_rel . n, so
/// xi_dot = -v_n. The force on i is F = F_n n + F_t t with F_n >= 0 (never attractive).
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bulkshift/core/material.hpp"

namespace bulkshift::core {

/// Precomputed parameters of one material pair (particle-particle or particle-wall).
/// The size-dependent parts (R*, m*, a) enter in the kernel.
struct PairParams {
  double hertzK = 0.0;    ///< Hertz/Seed: F_el = hertzK * sqrt(R*) xi^1.5 (= 4/3 E*), Pa;
                          ///< Seed with raw k_n: rawKn used instead
  double rawKn = 0.0;     ///< Seed raw k_n (N/m^1.5) or Linear raw k (N/m); 0 = derive
  double eStar = 0.0;     ///< effective modulus E*, Pa
  double gStar = 0.0;     ///< effective shear modulus G*, Pa
  double dampC = 0.0;     ///< Hertz: eta = dampC sqrt(m* k_secant); Linear: gamma = dampC sqrt(m* k)
  double rawGammaN = 0.0; ///< Seed: gamma_n, N s/m^1.5 (raw, or found at compile time from e at
                          ///< restitutionSpeed for the reference pair); Linear raw gamma, N s/m
  double tangentialDamping = 1.0;  ///< eta_t / eta_n
  double rawKt = 0.0;     ///< N/m, 0 = derive
  double rawGammaS = 0.0; ///< N s/m, 0 = use eta_n
  double muS = 0.5, muD = 0.5;     ///< static and dynamic friction
  double muR = 0.0;                ///< rolling friction (arm R*)
  double etaR = 0.3;               ///< rolling damping ratio
  double restitution = 0.8;        ///< the target e (for reports)
};

/// Per-contact history that survives between steps (keyed by persistent ids in State).
struct ContactHistory {
  double xiT = 0.0;  ///< tangential spring displacement along t, m
  double mR = 0.0;   ///< rolling spring torque on i, N m
};

/// Geometry and kinematics of one contact, filled by the narrowphase.
/// Velocities come twice: the mid-step ones (t + dt/2) move the springs, whose increment
/// over the step is then exact, and the end-of-step predictions (t + dt, from the last
/// accelerations) drive the dashpots, so that damping is evaluated at the same instant as
/// the elastic force. (The restitution error then falls about as dt^1.25 for Hertz, whose
/// dashpot ~ xi^(1/4) is singular at first touch, and as dt for the linear law, whose force
/// jumps there: tests/validation/collision_test.cpp.)
struct ContactInput {
  double xi;        ///< overlap, m (> 0)
  double vn;        ///< normal relative velocity v_rel . n at t + dt (predicted), m/s
  double vt;        ///< tangential relative velocity at the contact point, t + dt, m/s
  double wRel;      ///< omega_i - omega_j (or - omega_wall) at t + dt, rad/s
  double vnMid;     ///< normal relative velocity at t + dt/2, m/s (overlap change: -vnMid dt)
  double vtMid;     ///< tangential relative velocity at t + dt/2, m/s (spring increment)
  double wRelMid;   ///< relative rotation rate at t + dt/2, rad/s (rolling spring increment)
  double rStar;     ///< effective radius, m
  double mStar;     ///< effective mass, kg
  double iStar;     ///< effective rolling inertia 1/(1/I_i + 1/I_j), kg m^2
};

/// Result of one contact evaluation (force on i, and energy bookkeeping).
struct ContactOutput {
  double fn = 0.0;        ///< normal force on i along n, N (>= 0)
  double ft = 0.0;        ///< tangential force on i along t, N
  double mr = 0.0;        ///< rolling torque on i, N m (j gets -mr)
  double dissipated = 0.0;///< energy dissipated this step, J
  double elastic = 0.0;   ///< elastic energy stored in the contact after the step, J
};

/// One row of the registry.
struct LawInfo {
  std::string_view kind;         ///< "normal", "tangential" or "rolling"
  std::string_view name;         ///< the name used in input files
  std::string_view equation;     ///< plain-text equation
  std::string_view parameters;   ///< the inputs it uses
  int id;                        ///< the enum value
};

/// The registry table: every law the core knows, one row each.
std::span<const LawInfo> lawRegistry();
/// Looks a law up by kind and name; nullptr if unknown.
const LawInfo* findLaw(std::string_view kind, std::string_view name);
std::string_view lawName(NormalLaw);
std::string_view lawName(TangentialLaw);
std::string_view lawName(RollingLaw);

/// Mixes two materials (particle-particle or particle-wall) into pair parameters.
/// Throws InputError if the materials cannot give the requested law. For constant-e laws
/// the damping constant is found so that a collision with the force clipped at zero gives
/// the requested e (see dampingForRestitution).
PairParams mixPair(const ContactModel& model, const MaterialSpec& a, const MaterialSpec& b,
                   double refRStar, double refMStar);

/// The damping constant c that gives restitution e for the scale-free laws, with the total
/// normal force clipped at zero and the contact ending when the overlap returns to zero.
/// Hertz: eta = c sqrt(m* k_secant); Linear: gamma = c sqrt(m* k). Found by bisection on a
/// high-accuracy integration of the dimensionless collision.
double dampingForRestitution(NormalLaw law, double e);
/// The inverse: restitution of a single dimensionless collision with damping constant c.
double restitutionForDamping(NormalLaw law, double c);

/// Effective stiffness helpers.
double normalElasticForce(NormalLaw law, const PairParams& p, double xi, double rStar, double mStar);
/// Evaluates one contact and updates its history. dt is the time step, s.
ContactOutput evaluateContact(const ContactModel& model, const PairParams& p, const ContactInput& in,
                              ContactHistory& h, double dt);

}  // namespace bulkshift::core
