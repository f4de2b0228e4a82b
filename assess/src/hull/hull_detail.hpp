#pragma once
/// \file hull_detail.hpp
/// Private helpers of the hull sources: the half-plane clip in hull axes.
#include <vector>

#include "bulkshift/assess/hull.hpp"

namespace bulkshift::assess::detail {

/// The part of `poly` (simple, counter-clockwise, hull axes) in the half-plane n . p <= c,
/// with n = (sin phi, cos phi): the water below a line at earth height c - T cos(phi) above
/// O = (0, T). Area, centroid and waterline chords exact for any simple polygon (see
/// geometry.cpp for why the Sutherland-Hodgman chain is enough for non-convex ones).
ImmersedSection clipBelow(const std::vector<Vec2>& poly, double phi, double c, double draft);

/// The range of n . p over the polygon's vertices.
void offsetRange(const std::vector<Vec2>& poly, double phi, double& lo, double& hi);

/// Total signed area (shoelace), m^2.
double signedArea(const std::vector<Vec2>& poly);

}  // namespace bulkshift::assess::detail
