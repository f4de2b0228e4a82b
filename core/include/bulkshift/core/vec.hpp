#pragma once
/// \file vec.hpp
/// Small 2D vector helpers. Geometry in the public API uses Eigen::Vector2d; the hot
/// particle arrays are plain structure-of-arrays doubles (see state.hpp).
#include <Eigen/Core>
#include <cmath>

namespace bulkshift::core {

using Vec2 = Eigen::Vector2d;

/// z-component of the 2D cross product a x b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
/// omega (about +z) x r, in the plane.
inline Vec2 crossZ(double omega, const Vec2& r) { return {-omega * r.y(), omega * r.x()}; }
/// Rotation of v by angle theta (rad, counter-clockwise).
inline Vec2 rotate(const Vec2& v, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;

}  // namespace bulkshift::core
