#pragma once
/// \file container.hpp
/// Containers: polylines of wall segments in the container's own frame, moving as one
/// rigid body. A box, the IMSBC tilting box with its bottom grating, a ship's hold with
/// hopper and topside tanks: all are lists of polylines (closed or open). Contact with a
/// segment is two-sided; a vertex shared by two segments of a polyline is a contact
/// feature only where it is convex as seen from the particle (its Voronoi region), and it
/// is attributed to one segment only, so no contact is counted twice.
#include <string>
#include <vector>

#include "bulkshift/core/vec.hpp"

namespace bulkshift::core {

struct Polyline {
  std::vector<Vec2> points;  ///< container frame, m
  bool closed = false;       ///< a segment joins the last point to the first
  std::string name;          ///< e.g. "floor", "grating bar 3" (reports per-segment forces)
};

struct ContainerSpec {
  std::vector<Polyline> walls;
  Vec2 pivot{0.0, 0.0};      ///< container frame, m: the point the container rotates about
  int wallMaterial = 0;      ///< index into WorldSpec::materials
  /// Optional fill region (container frame): the polygon that holds the cargo (the inside
  /// of the hold). Used by the packing generator and the "left the container" monitor.
  /// Empty: the walls' bounding box.
  std::vector<Vec2> interior;
};

/// Container pose at an instant: x_world = pivotWorld + R(angle) (q - pivot).
struct ContainerPose {
  double angle = 0.0;         ///< rad, counter-clockwise
  double angularVelocity = 0.0;  ///< rad/s
  Vec2 pivotWorld{0.0, 0.0};  ///< m: where the pivot is in the world
  Vec2 velocity{0.0, 0.0};    ///< m/s: velocity of the pivot
  Vec2 toWorld(const Vec2& q, const Vec2& pivot) const { return pivotWorld + rotate(q - pivot, angle); }
  Vec2 toLocal(const Vec2& x, const Vec2& pivot) const { return pivot + rotate(x - pivotWorld, -angle); }
  /// Exact velocity of the container point now at world position x.
  Vec2 pointVelocity(const Vec2& x) const { return velocity + crossZ(angularVelocity, x - pivotWorld); }
};

/// Convenience builders (container frame: origin at the bottom-left inner corner, y up).
ContainerSpec makeBox(double width, double height, bool openTop = true);
/// IMSBC tilting box section: length x height, grating bars of the given pitch and bar
/// height standing on the floor (bar width = pitch - opening), pivot at the bottom of the
/// given end (x = 0: left).
ContainerSpec makeTiltingBox(double length, double height, double gratingPitch, double barHeight,
                             double barWidth);

/// Polygon area (signed, counter-clockwise positive), m^2, and centroid.
double polygonArea(const std::vector<Vec2>& poly);
bool pointInPolygon(const std::vector<Vec2>& poly, const Vec2& p);
/// Whether a closed polygon's edges cross each other (a simple polygon has none).
bool polygonSelfIntersects(const std::vector<Vec2>& poly);

}  // namespace bulkshift::core
