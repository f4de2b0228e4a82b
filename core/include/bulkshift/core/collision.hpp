#pragma once
/// \file collision.hpp
/// Head-on collisions of two equal particles, and of one particle with a wall, run
/// through the real contact kernel and integrator: the calibration aid (damping from
/// restitution and back).
#include <vector>

#include "bulkshift/core/model.hpp"

namespace bulkshift::core {

struct CollisionResult {
  double speed;          ///< m/s, impact (approach) speed
  double restitution;    ///< rebound / impact speed
  double contactTime;    ///< s, first touch to separation
  double maxOverlap;     ///< m
  /// m/s: the largest StepEvents::maxApproachSpeed the steps of the collision reported;
  /// the impact speed itself (the first step in contact carries no force yet).
  double maxApproachSpeed = 0.0;
};

/// Two particles of material 0, diameter d, approaching at relative speed v (each v/2).
/// dt = 0: the model's automatic step for an impact at v (t_c(v) / the fraction, or the
/// Rayleigh limit); otherwise the step given (e.g. the model's own m.dt, set at its
/// solver.impactSpeed).
CollisionResult collideParticles(const Model& model, double diameter, double speed, double dt = 0.0);
/// One particle of material 0 on a wall of the container's wall material, at speed v.
CollisionResult collideWall(const Model& model, double diameter, double speed, double dt = 0.0);

}  // namespace bulkshift::core
