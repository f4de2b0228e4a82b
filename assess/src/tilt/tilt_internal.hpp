#pragma once
/// \file tilt_internal.hpp
/// Private helpers shared by the tilting-test sources (assess/src/tilt/).
#include <array>
#include <string>
#include <vector>

#include "bulkshift/assess/tilt.hpp"
#include "bulkshift/core/model.hpp"

namespace bulkshift::assess {

/// Bounding box of the container's interior (or of its walls), box frame: x0, x1, y0, y1.
std::array<double, 4> interiorBounds(const core::Model& m);

/// Least-squares slope of the free surface in the box frame, atan(dh/dx), rad. Uses the bins
/// (centres `x`, heights `top`) at least 2 d from the end walls whose height above the
/// floor is at least 0.15 H (bare floor and grating left out); NaN when fewer than 3 bins
/// spanning a quarter of the length remain.
double fitSurfaceSlope(const std::vector<double>& x, const std::vector<double>& top, double x0, double x1, double y0,
                       double bedHeight, double dMean);

/// Fills the statistics of r (heapFormation, repose, surfaceAfterFailure) from r.seeds.
void summarizeTilt(TiltResult& r);

std::string protocolName(TiltProtocolKind k);

}  // namespace bulkshift::assess
