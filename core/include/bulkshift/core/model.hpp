#pragma once
/// \file model.hpp
/// Spec -> compile -> Model (MuJoCo's split). WorldSpec is what the user edits: plain
/// fields, SI units, defaults from defaultWorldSpec(). compile() validates it (all user
/// messages come from here, as Diagnostics) and builds the immutable Model: the pair
/// parameter table, the wall segments, the checked time step. One Model drives many
/// States (seeds, threads).
#include <memory>
#include <string>
#include <vector>

#include "bulkshift/core/contact_laws.hpp"
#include "bulkshift/core/container.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "bulkshift/core/material.hpp"
#include "bulkshift/core/particles.hpp"

namespace bulkshift::core {

struct SolverSpec {
  double timeStep = 0.0;            ///< s; 0 = automatic (see autoTimeStep)
  double impactSpeed = 1.0;         ///< m/s: expected impact speed for the contact time
  /// automatic dt <= t_c / this; 0 = the law's default: 50 for hertz and seed, 200 for
  /// linear (its force jumps at first touch, so e converges only as dt; see
  /// docs/contact-laws.md)
  double contactTimeFraction = 0;
  double rayleighFraction = 0.2;    ///< automatic dt <= this * Rayleigh time
  double skin = 0.0;                ///< m, Verlet skin; 0 = 0.1 * mean diameter
  int sortInterval = 1000;          ///< steps between spatial sorts (0 = never)
  int threads = 1;                  ///< OpenMP threads (results identical for any count)
  double overlapWarning = 0.01;     ///< warn when max overlap / diameter exceeds this
};

struct WorldSpec {
  std::vector<MaterialSpec> materials{defaultMaterial()};  ///< [0] particles, others walls
  ContactModel contact;
  ParticleSpec particles;
  ContainerSpec container;
  Vec2 gravity{0.0, -9.81};  ///< m/s^2, world frame
  SolverSpec solver;
  /// Global viscous drag time constant for a settling phase, s (0 = off). Never on during
  /// a measurement; packing turns it on and off explicitly.
  double settlingDragTime = 0.0;
};

WorldSpec defaultWorldSpec();

/// A segment of a wall in the container frame, with its neighbours for the vertex rule.
struct Segment {
  Vec2 a, b;           ///< container frame, m
  int prev = -1;       ///< segment sharing point a (-1: a is a free end)
  int next = -1;       ///< segment sharing point b (-1: b is a free end)
  int polyline = 0;    ///< index of the polyline it belongs to
};

/// The safe limit of the step, as a fraction of the Hertz contact time at the reference
/// impact speed: t_c/20. A step above t_c / this, given outright or as a fraction, is warned
/// about as unsafe (docs/validation.md, "Time step and stiffness": at t_c/15 the restitution
/// of a 1 m/s Hertz impact is 1.06 % off, past the 1 % bound).
constexpr double kSafeContactTimeFraction = 20.0;

/// Time-step analysis, s.
struct TimeStepInfo {
  double contactTime = 0.0;     ///< shortest t_c at impactSpeed over particle and wall pairs
  double rayleighTime = 0.0;    ///< 0 when no Young's modulus is given (raw coefficients)
  double chosen = 0.0;
  bool userSet = false;
  bool unsafe = false;          ///< dt above t_c/kSafeContactTimeFraction or 0.4 Rayleigh time
  /// The seed's viscous tangential law with a raw gamma_s: gamma_s dt / m_t for the smallest
  /// particle, the worse of a particle pair and a particle on a wall (m_t: the effective mass
  /// of the tangential motion, rotation included: 1/m_t = sum of 1/m + r^2/I over the bodies).
  /// The explicit dashpot update v <- v (1 - ratio) overshoots above 1 and does not decay
  /// above 2 (the Coulomb cap then only bounds a chatter that never settles). 0: none.
  double viscousTangentialRatio = 0.0;
};

class Model {
 public:
  WorldSpec spec;                  ///< the spec it was compiled from (for reports)
  ContactModel contact;
  std::vector<PairParams> pairTable;  ///< particle-particle, nMat x nMat, row-major
  std::vector<PairParams> wallTable;  ///< particle material k against the wall material
  int nMaterials = 0;
  std::vector<Segment> segments;
  std::vector<std::string> segmentNames;
  double dt = 0.0;                 ///< s
  TimeStepInfo timeStep;
  double skin = 0.0;               ///< m
  double dMax = 0.0, dMin = 0.0, dMean = 0.0;  ///< m
  double densityOf(int material) const { return spec.materials[material].density; }
  const PairParams& pair(int a, int b) const { return pairTable[a * nMaterials + b]; }
  double wallRadius = 0.0;         ///< m: largest distance of a wall point from the pivot
  /// Mass and inertia of a particle of this radius and material.
  MassProps massOf(double radius, int material) const;
  /// Disc thickness in use (m): the spec's, or the mean diameter (Disc inertia only).
  double discThickness = 0.0;
};

/// The shortest contact time (s) over the model's pairs at impact speed v (> 0): t_c at
/// solver.impactSpeed scaled by (v / impactSpeed)^(-1/5) for the Hertz and seed laws (the
/// Hertz impact's t_c ~ v^-1/5), unchanged for the linear law. So contactTimeAt(m, v) / m.dt
/// is the number of steps the fastest contact of a run lasts when v is its fastest approach
/// (StepEvents::maxApproachSpeed).
double contactTimeAt(const Model& m, double speed);

/// Compiles and validates; throws InputError with every problem found. Warnings (an
/// unsafe user time step) come back in `warnings`.
std::shared_ptr<const Model> compile(const WorldSpec& spec, Diagnostics* warnings = nullptr);

/// Hertz contact time 2.87 (m*^2/(R* E*^2 v))^(1/5), s.
double hertzContactTime(double mStar, double rStar, double eStar, double speed);
/// Rayleigh time pi r sqrt(rho/G) / (0.1631 nu + 0.8766), s.
double rayleighTime(double radius, double density, double youngs, double poisson);

}  // namespace bulkshift::core
