// State, checkpoint format and the neighbour list: contacts found through the Verlet list
// and the spatial sort are exactly those a brute-force search finds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "bulkshift/core/checkpoint.hpp"
#include "bulkshift/core/packing.hpp"
#include "bulkshift/core/step.hpp"

using namespace bulkshift::core;

namespace {
WorldSpec smallWorld() {
  WorldSpec w = defaultWorldSpec();
  w.container = makeBox(0.06, 0.08, true);
  w.container.wallMaterial = 1;
  w.particles.size.dMin = 2.5e-3;
  w.particles.size.dMax = 3.5e-3;
  w.materials[0].rollingFriction = 0.2;
  w.materials[1].rollingFriction = 0.2;
  w.solver.sortInterval = 37;
  return w;
}

// Touching particle pairs, by testing every pair.
std::uint32_t bruteForceContacts(const State& s) {
  std::uint32_t n = 0;
  for (std::size_t a = 0; a < s.size(); ++a)
    for (std::size_t b = a + 1; b < s.size(); ++b) {
      const double dx = s.x[a] - s.x[b], dy = s.y[a] - s.y[b], rs = s.radius[a] + s.radius[b];
      n += dx * dx + dy * dy < rs * rs;
    }
  return n;
}

State pouredState(const Model& m, Workspace& ws) {
  State s;
  PackingSpec p;
  p.fillHeight = 0.03;
  p.seed = 5;
  p.maxTime = 5.0;
  pourAndSettle(m, p, s, ws);
  return s;
}
// One poured bed of smallWorld(), poured once for the tests that only need a bed to start from.
const State& smallBed() {
  static const State bed = [] {
    auto m = compile(smallWorld());
    auto ws = makeWorkspace(*m);
    return pouredState(*m, *ws);
  }();
  return bed;
}
}  // namespace

TEST(Checkpoint, RoundTripIsBitExact) {
  auto m = compile(smallWorld());
  auto ws = makeWorkspace(*m);
  State s = pouredState(*m, *ws);
  const State back = deserialize(serialize(s));
  EXPECT_EQ(back.hash(), s.hash());
  EXPECT_EQ(back.size(), s.size());
}

TEST(Checkpoint, TruncatedOrAlteredFilesAreRejected) {
  auto m = compile(smallWorld());
  auto ws = makeWorkspace(*m);
  State s = pouredState(*m, *ws);
  const std::string bytes = serialize(s);
  for (std::size_t cut : {std::size_t{0}, std::size_t{10}, bytes.size() / 2, bytes.size() - 1})
    EXPECT_THROW(deserialize(bytes.substr(0, cut)), InputError) << cut;
  std::string flipped = bytes;
  flipped[bytes.size() / 3] ^= 0x40;
  EXPECT_THROW(deserialize(flipped), InputError);
  try {
    deserialize(bytes.substr(0, bytes.size() / 2), "run/checkpoint.bin");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run/checkpoint.bin"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos);
  }
}

TEST(Checkpoint, WriteIsAtomic) {
  const auto dir = std::filesystem::temp_directory_path() / "bulkshift_ckpt_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "c.bin").string();
  State s;
  s.addParticle(1e-3, 1e-5, 1e-12, 0, 0.0, 0.0);
  writeCheckpoint(s, path);
  EXPECT_EQ(readCheckpoint(path).hash(), s.hash());
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "temporary file left behind";
  std::filesystem::remove_all(dir);
}

TEST(Neighbours, VerletListFindsEveryContact) {
  auto m = compile(smallWorld());
  auto ws = makeWorkspace(*m);
  State s = pouredState(*m, *ws);
  // Shake it: random velocities so contacts open and close across rebuilds and sorts.
  Rng r(11);
  for (std::size_t k = 0; k < s.size(); ++k) {
    s.vx[k] = 0.05 * (r.uniform() - 0.5);
    s.vy[k] = 0.05 * (r.uniform() - 0.5);
  }
  StepInputs in;
  StepEvents ev;
  for (int k = 0; k < 400; ++k) {
    step(*m, s, *ws, in, nullptr, &ev);
    ASSERT_EQ(ev.contacts, bruteForceContacts(s)) << "step " << k;
  }
}

// A wide size ratio: one disc of 40 mm touched by a ring of 612 discs of 0.2 mm (spaced 2.05
// radii apart, each overlapping the large one by a tenth of its radius). The large disc has
// more than 512 neighbours, which a fixed buffer of the list build once dropped without a
// word (512 contacts found of 612); every one must be found.
TEST(Neighbours, ALargeDiscWithMoreThan512NeighboursKeepsThemAll) {
  WorldSpec w = defaultWorldSpec();
  w.container = makeBox(0.2, 0.2, true);
  w.container.wallMaterial = 1;
  w.particles.size.dMin = 2e-4;
  w.particles.size.dMax = 0.04;
  auto m = compile(w);
  auto ws = makeWorkspace(*m);
  State s;
  const double R = 0.02, r = 1e-4, cx = 0.1, cy = 0.1;
  const MassProps big = m->massOf(R, 0), small = m->massOf(r, 0);
  s.addParticle(R, big.mass, big.inertia, 0, cx, cy);
  const int ring = static_cast<int>(2.0 * kPi * (R + 0.9 * r) / (2.05 * r));
  ASSERT_GT(ring, 600);
  for (int k = 0; k < ring; ++k) {
    const double a = 2.0 * kPi * k / ring;
    s.addParticle(r, small.mass, small.inertia, 0, cx + (R + 0.9 * r) * std::cos(a), cy + (R + 0.9 * r) * std::sin(a));
  }
  StepInputs in;
  in.gravity = {0.0, 0.0};
  StepEvents ev;
  step(*m, s, *ws, in, nullptr, &ev);
  EXPECT_EQ(ev.contacts, static_cast<std::uint32_t>(ring));
  EXPECT_EQ(ev.contacts, bruteForceContacts(s));
}

// The rebuild test is made in the container's frame (docs/architecture.md, stage 3). A hold
// carried at constant velocity with its grains moving with it is, in its own frame, the
// same bed at rest: no grain moves against its neighbours or the walls, so the list must
// not be rebuilt, however far the hold goes, and every contact must still be found.
TEST(Neighbours, AHoldCarriedWithItsGrainsKeepsItsList) {
  WorldSpec w = smallWorld();
  w.solver.sortInterval = 0;  // no periodic sort: every rebuild is the displacement test's
  auto m = compile(w);
  auto ws = makeWorkspace(*m);
  State s = smallBed();
  const Vec2 v{0.9, 0.4};  // m/s
  for (std::size_t k = 0; k < s.size(); ++k) {
    s.vx[k] += v.x();
    s.vy[k] += v.y();
  }
  StepInputs in;
  in.pose = s.container;
  in.pose.velocity = v;
  const int steps = 1000;
  // Discriminating: the world-frame test (half the skin of displacement) would rebuild at
  // least this many times over the run.
  const double worldRebuilds = v.norm() * m->dt * steps / (0.5 * m->skin);
  ASSERT_GT(worldRebuilds, 20.0);
  const std::uint64_t before = rebuildCount(*ws);
  StepEvents ev;
  for (int k = 0; k < steps; ++k) {
    in.pose.pivotWorld = s.container.pivotWorld + m->dt * v;
    step(*m, s, *ws, in, nullptr, &ev);
    // Every 10th step (a missed contact would stay missed for many steps).
    if (k % 10 == 0) {
      ASSERT_EQ(ev.contacts, bruteForceContacts(s)) << "step " << k;
    }
  }
  // The settled bed still creeps a little against itself: allow a few rebuilds, not the
  // world frame's twenty-odd.
  EXPECT_LE(rebuildCount(*ws) - before, 3u);
}

// Which pairs are listed never changes a result: a hold rolling 0.4 rad at 40 rad/s from
// upright under gravity (its bed is thrown about), with the list rebuilt only when the test
// asks, ends bit-identical to the same run with the list rebuilt before every step (a
// contact the test let slip would differ). The roll's clock starts with the run: before
// 2026-12-24 it ran from the pour's end (t = 0.375 s), so the walls jumped to 0.4 rad in the
// first step, through the grains, which the wall blow-up check now refuses.
TEST(Neighbours, ARollingHoldGivesTheBitsOfRebuildingEveryStep) {
  auto m = compile(smallWorld());
  const State& start = smallBed();
  auto run = [&](bool everyStep) {
    State s = start;
    auto w2 = makeWorkspace(*m);
    StepInputs in;
    in.pose = s.container;
    const double amp = 0.4, om = 40.0;
    for (int k = 0; k < 8000; ++k) {
      const double t = s.time - start.time + m->dt;
      in.pose.angle = amp * std::sin(om * t);
      in.pose.angularVelocity = amp * om * std::cos(om * t);
      if (everyStep) invalidate(*w2);
      step(*m, s, *w2, in);
    }
    return std::make_pair(s.hash(), rebuildCount(*w2));
  };
  const auto lazy = run(false), every = run(true);
  EXPECT_EQ(lazy.first, every.first);
  EXPECT_GE(every.second, 8000u);
  // Not vacuous: the lazy run skipped rebuilds, and still rebuilt (the bed moves).
  EXPECT_LT(lazy.second, every.second * 3 / 4) << lazy.second << " of " << every.second;
  EXPECT_GT(lazy.second, 10u) << "the bed must move against itself for the test to mean anything";
}

TEST(State, RemoveParticlesKeepsHistoryOfTheRest) {
  auto m = compile(smallWorld());
  auto ws = makeWorkspace(*m);
  State s = pouredState(*m, *ws);
  const std::size_t n = s.size();
  std::vector<char> rm(n, 0);
  rm[0] = rm[n / 2] = 1;
  const std::uint32_t keptId = s.id[1];
  s.removeParticles(rm);
  EXPECT_EQ(s.size(), n - 2);
  EXPECT_EQ(s.id[0], keptId);
  for (std::size_t p = 0; p < s.pairs.size(); ++p) {
    ASSERT_LT(s.pairs.i[p], s.pairs.j[p]);
    ASSERT_LT(s.pairs.j[p], s.size());
  }
}

TEST(Compile, BadSpecsAreInputErrorsNamingTheField) {
  WorldSpec w = smallWorld();
  w.materials[0].density = -1.0;
  w.solver.threads = 0;
  try {
    compile(w);
    FAIL();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("/materials/0/density_kg_m3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("/solver/threads"), std::string::npos) << msg;
  }
}

TEST(Compile, UnsafeUserTimeStepIsWarned) {
  WorldSpec w = smallWorld();
  w.solver.timeStep = 1e-3;
  Diagnostics warn;
  auto m = compile(w, &warn);
  EXPECT_TRUE(m->timeStep.unsafe);
  ASSERT_FALSE(warn.items.empty());
  EXPECT_EQ(warn.items[0].path, "/solver/time_step_s");
}

// The same safe limit for a step given as a fraction of t_c: t_c/20, so 20 is quiet and 19
// is warned, at the fraction's path.
TEST(Compile, UnsafeContactTimeFractionIsWarned) {
  for (double fraction : {20.0, 19.0}) {
    WorldSpec w = smallWorld();
    w.solver.contactTimeFraction = fraction;
    w.solver.rayleighFraction = 1.0;  // so that t_c, not the Rayleigh time, sets the step
    Diagnostics warn;
    auto m = compile(w, &warn);
    EXPECT_NEAR(m->dt, m->timeStep.contactTime / fraction, 1e-15 * m->dt) << fraction;
    const bool warned = std::any_of(warn.items.begin(), warn.items.end(),
                                    [](const auto& d) { return d.path == "/solver/contact_time_fraction"; });
    EXPECT_EQ(m->timeStep.unsafe, fraction < 20.0) << fraction;
    EXPECT_EQ(warned, fraction < 20.0) << fraction;
  }
}

TEST(Step, BlowUpNamesTheStepAndParticle) {
  WorldSpec w = smallWorld();
  w.solver.timeStep = 2e-3;  // far above t_c/20 for E = 1e7 Pa
  auto m = compile(w);
  auto ws = makeWorkspace(*m);
  State s;
  const MassProps mp = m->massOf(1.5e-3, 0);
  s.addParticle(1.5e-3, mp.mass, mp.inertia, 0, 0.01, 0.0015);
  s.addParticle(1.5e-3, mp.mass, mp.inertia, 0, 0.0125, 0.0015);
  s.vx[0] = 2.0;
  StepInputs in;
  try {
    for (int k = 0; k < 1000; ++k) step(*m, s, *ws, in);
    FAIL() << "no blow-up detected";
  } catch (const RunError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("step"), std::string::npos);
    EXPECT_NE(msg.find("particle id"), std::string::npos) << msg;
  }
}

// A disc driven into the floor far faster than its contacts can stop it, below the speed
// guard (a quarter of the smallest diameter per step): the wall contact must not let it
// through silently. Its overlap relative to a diameter can never reach the pairs' 0.5 (the
// centre is then on the wall and the contact is lost), so the wall limit is 0.25, half the
// radius; before 2026-12-24 the check never fired for walls and the disc ended below the
// floor with no error. The speed is 60 % of the guard's.
TEST(Step, ADiscDrivenThroughAWallIsABlowUpNotAPassage) {
  WorldSpec w = smallWorld();
  auto m = compile(w);
  auto ws = makeWorkspace(*m);
  State s;
  const double r = 1.5e-3;
  const MassProps mp = m->massOf(r, 0);
  s.addParticle(r, mp.mass, mp.inertia, 0, 0.03, 0.01);
  const double guard = 0.25 * m->dMin / m->dt;
  s.vy[0] = -0.6 * guard;
  StepInputs in;
  in.gravity = {0.0, 0.0};
  bool threw = false;
  try {
    for (int k = 0; k < 20000 && s.y[0] > -0.01; ++k) step(*m, s, *ws, in);
  } catch (const RunError& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find("against a wall"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(threw) << "the disc went through the floor without an error: y = " << s.y[0] << " m, vy = " << s.vy[0]
                     << " m/s (guard " << guard << " m/s)";
  EXPECT_GT(s.y[0], 0.0);
}

TEST(Packing, PourToTheRimOfAnOpenBoxSettles) {
  // The surplus poured above the rim spills over the edges and falls outside: those
  // particles are removed (and counted) so that the bed can settle.
  WorldSpec w = smallWorld();
  w.container = makeBox(0.04, 0.02, true);
  w.container.wallMaterial = 1;
  auto m = compile(w);
  auto ws = makeWorkspace(*m);
  State s;
  PackingSpec p;
  p.fillHeight = 0.02;
  p.seed = 2;
  p.maxTime = 5.0;
  const PackingResult r = pourAndSettle(*m, p, s, *ws);
  EXPECT_GT(r.particles, 50u);
  EXPECT_LE(r.bedHeight, 0.02 + m->dMax);
  for (std::size_t k = 0; k < s.size(); ++k) {
    EXPECT_GE(s.x[k], -m->dMax);
    EXPECT_LE(s.x[k], 0.04 + m->dMax);
  }
}
