// Head-on collisions through the real force pass and integrator (not a separate ODE).
#include "bulkshift/core/collision.hpp"

#include <cmath>

#include "bulkshift/core/step.hpp"

namespace bulkshift::core {

namespace {
// Runs the collision in a world with no gravity. `wall`: one particle against a floor.
CollisionResult run(const Model& model, double diameter, double speed, double dt, bool wall) {
  WorldSpec spec = model.spec;
  spec.gravity = {0.0, 0.0};
  spec.solver.threads = 1;
  spec.solver.sortInterval = 0;
  spec.particles.size.distribution = SizeDistribution::Uniform;
  spec.particles.size.dMin = spec.particles.size.dMax = diameter;
  spec.solver.impactSpeed = speed;
  spec.solver.timeStep = dt;
  const double r = 0.5 * diameter;
  // A long floor well away from the pair (or the floor to hit).
  spec.container.walls = {Polyline{{{-1.0, -1.0}, {1.0, -1.0}}, false, "floor"}};
  spec.container.interior.clear();
  auto m = compile(spec);
  State s;
  const MassProps mp = m->massOf(r, spec.particles.material);
  WorkspacePtr ws = makeWorkspace(*m);
  const double gap = 0.25 * r;
  if (wall) {
    s.addParticle(r, mp.mass, mp.inertia, spec.particles.material, 0.0, -1.0 + r + gap);
    s.vy[0] = -speed;
  } else {
    s.addParticle(r, mp.mass, mp.inertia, spec.particles.material, -r - 0.5 * gap, 0.0);
    s.addParticle(r, mp.mass, mp.inertia, spec.particles.material, r + 0.5 * gap, 0.0);
    s.vx[0] = 0.5 * speed;
    s.vx[1] = -0.5 * speed;
  }
  StepInputs in;
  in.gravity = {0.0, 0.0};
  CollisionResult res{speed, 0.0, 0.0, 0.0};
  bool touched = false;
  double tStart = 0.0;
  const double tMax = 100.0 * m->timeStep.contactTime + 10.0 * gap / speed;
  for (;;) {
    step(*m, s, *ws, in);
    res.maxApproachSpeed = std::max(res.maxApproachSpeed, lastStepEvents(*m, *ws).maxApproachSpeed);
    const double xi = wall ? r - (s.y[0] + 1.0) : 2 * r - (s.x[1] - s.x[0]);
    if (xi > 0.0) {
      if (!touched) {
        touched = true;
        // Interpolated first-touch time: the overlap grew at the approach speed.
        tStart = s.time - xi / speed;
      }
      res.maxOverlap = std::max(res.maxOverlap, xi);
    } else if (touched) {
      // Exit time interpolated the same way.
      const double vrel = wall ? s.vy[0] : (s.vx[1] - s.vx[0]);
      res.contactTime = (s.time - (-xi) / std::max(vrel, 1e-300)) - tStart;
      res.restitution = vrel / speed;
      break;
    }
    if (s.time > tMax) break;
  }
  return res;
}
}  // namespace

CollisionResult collideParticles(const Model& model, double diameter, double speed, double dt) {
  return run(model, diameter, speed, dt, false);
}
CollisionResult collideWall(const Model& model, double diameter, double speed, double dt) {
  return run(model, diameter, speed, dt, true);
}

}  // namespace bulkshift::core
