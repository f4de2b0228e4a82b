// Containers, polygons, particle sizes, the RNG.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "bulkshift/core/container.hpp"
#include "bulkshift/core/particles.hpp"
#include "bulkshift/core/rng.hpp"

using namespace bulkshift::core;

TEST(Polygon, AreaAndInside) {
  const std::vector<Vec2> sq{{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  EXPECT_DOUBLE_EQ(polygonArea(sq), 2.0);
  EXPECT_TRUE(pointInPolygon(sq, {1.0, 0.5}));
  EXPECT_FALSE(pointInPolygon(sq, {2.5, 0.5}));
  EXPECT_FALSE(polygonSelfIntersects(sq));
  const std::vector<Vec2> bow{{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  EXPECT_TRUE(polygonSelfIntersects(bow));
}

TEST(Container, TiltingBoxHasItsGrating) {
  // 600 mm box, 30 mm pitch, 25 mm bars (5 mm openings would be odd; bars of 5 mm width
  // leave 25 mm openings): 21 bars, each an open polyline of 3 segments.
  const ContainerSpec c = makeTiltingBox(0.6, 0.2, 0.03, 0.025, 0.005);
  EXPECT_EQ(c.walls.size(), 1u + 21u);
  for (std::size_t k = 1; k < c.walls.size(); ++k) {
    EXPECT_EQ(c.walls[k].points.size(), 4u);
    EXPECT_DOUBLE_EQ(c.walls[k].points[1].y(), 0.025);
  }
}

TEST(Pose, PointVelocityIsTheRigidBodyField) {
  ContainerPose p;
  p.angle = 0.3;
  p.angularVelocity = 2.0;
  p.pivotWorld = {1.0, 0.5};
  p.velocity = {0.1, 0.0};
  const Vec2 q{0.4, 0.2}, pivot{0.0, 0.0};
  const Vec2 x = p.toWorld(q, pivot);
  EXPECT_NEAR((p.toLocal(x, pivot) - q).norm(), 0.0, 1e-15);
  // Finite difference of the world position of a fixed container point.
  const double h = 1e-7;
  ContainerPose p2 = p;
  p2.angle += h * p.angularVelocity;
  p2.pivotWorld += h * p.velocity;
  const Vec2 v = (p2.toWorld(q, pivot) - x) / h;
  EXPECT_NEAR((v - p.pointVelocity(x)).norm(), 0.0, 1e-6);
}

TEST(Sizes, UniformMomentsAndDraws) {
  SizeSpec s;
  s.dMin = 2.7e-3;
  s.dMax = 3.3e-3;
  EXPECT_NEAR(s.meanPower(1), 3.0e-3, 1e-15);
  Rng r(7);
  double sum = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const double d = s.draw(r);
    ASSERT_GE(d, s.dMin);
    ASSERT_LE(d, s.dMax);
    sum += d;
  }
  // Standard error of the mean: 0.6 mm / sqrt(12 * 20000) = 1.2e-6 m; 5 sigma.
  EXPECT_NEAR(sum / 20000, 3.0e-3, 6e-6);
}

TEST(Sizes, DiscreteMixtureFractions) {
  SizeSpec s;
  s.distribution = SizeDistribution::Discrete;
  s.diameters = {6.9e-3, 8.9e-3};
  s.fractions = {0.7, 0.3};
  Rng r(3);
  int small = 0;
  for (int k = 0; k < 10000; ++k) small += s.draw(r) == 6.9e-3;
  // Binomial sd sqrt(10000 * 0.21) = 46; 5 sigma = 230.
  EXPECT_NEAR(small, 7000, 230);
}

TEST(Mass, DiscAndSphere) {
  const MassProps s = massProps(Inertia::Sphere, 1e-3, 1000.0, 0.0);
  EXPECT_NEAR(s.mass, 4.0 / 3.0 * kPi * 1e-9 * 1000.0, 1e-18);
  EXPECT_NEAR(s.inertia, 0.4 * s.mass * 1e-6, 1e-24);
  const MassProps d = massProps(Inertia::Disc, 1e-3, 1000.0, 2e-3);
  EXPECT_NEAR(d.mass, 1000.0 * 2e-3 * kPi * 1e-6, 1e-18);
  EXPECT_NEAR(d.inertia, 0.5 * d.mass * 1e-6, 1e-24);
}

TEST(Rng, SameSeedSameStreamDifferentSeedDifferentStream) {
  Rng a(42), b(42), c(43);
  std::set<std::uint64_t> seen;
  for (int k = 0; k < 1000; ++k) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    seen.insert(x);
    (void)c.next();
  }
  EXPECT_EQ(seen.size(), 1000u);
  Rng d(42);
  EXPECT_NE(Rng(43).next(), d.next());
}
