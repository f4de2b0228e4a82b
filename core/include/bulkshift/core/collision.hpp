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
};

/// Two particles of material 0, diameter d, approaching at relative speed v (each v/2).
CollisionResult collideParticles(const Model& model, double diameter, double speed, double dt = 0.0);
/// One particle of material 0 on a wall of the container's wall material, at speed v.
CollisionResult collideWall(const Model& model, double diameter, double speed, double dt = 0.0);

}  // namespace bulkshift::core
