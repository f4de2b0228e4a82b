#pragma once
// The small hold of the coupled-roll tests (roll_coupled_test.cpp, roll_prescribed_test.cpp):
// 0.12 m x 0.08 m in the seed's barge section, its floor 0.01 m above the keel, the roll axis O
// at the calm draft 0.11 m; about 150 soft 5 mm grains (E = 1 MPa, so dt ~ 2e-5 s) filled 0.03
// m deep; one thread.
#include "bulkshift/core/model.hpp"
#include "bulkshift/core/packing.hpp"

namespace bulkshift::validation {

constexpr double kSmallHoldG = 9.81;
constexpr double kSmallHoldAxis = 0.11;  ///< O above the keel, m

inline core::WorldSpec smallHoldWorld(double friction, double rolling) {
  core::WorldSpec w = core::defaultWorldSpec();
  core::MaterialSpec m;
  m.youngsModulus = 1e6;
  m.restitution = 0.5;
  m.frictionStatic = m.frictionDynamic = friction;
  m.rollingFriction = rolling;
  w.materials = {m, m};
  w.particles.size.dMin = 4.5e-3;
  w.particles.size.dMax = 5.5e-3;
  core::Polyline hold;
  hold.points = {{-0.06, 0.01}, {0.06, 0.01}, {0.06, 0.09}, {-0.06, 0.09}};
  hold.closed = true;
  hold.name = "hold";
  w.container.walls = {hold};
  w.container.interior = hold.points;
  w.container.pivot = {0.0, kSmallHoldAxis};  // O
  w.container.wallMaterial = 1;
  w.gravity = {0.0, -kSmallHoldG};
  w.solver.threads = 1;
  return w;
}

inline core::PackingSpec smallHoldFill() {
  core::PackingSpec p;
  p.fillHeight = 0.03;
  p.seed = 7;
  return p;
}

}  // namespace bulkshift::validation
