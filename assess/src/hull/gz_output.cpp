// The GZ plot of the hydrostatics command (both formulations, critical-angle markers).
#include <cmath>
#include <cstdio>
#include <string>

#include "bulkshift/assess/hull.hpp"
#include "bulkshift/rules/svg_plot.hpp"

namespace bulkshift::assess {

namespace {
std::string label(const char* what, double rad) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s %.1f", what, rad * core::kRadToDeg);
  return buf;
}
}  // namespace

double designDisplacement(const Vessel& v) { return uprightHydrostatics(v, v.draft).displacement; }

std::string gzCurveSvg(const Vessel& v, const GzCurve& c) {
  namespace svg = rules::svg;
  svg::LinePlot plot;
  char title[160];
  std::snprintf(title, sizeof title, "%s: GZ at %.6g kg, KG %.4g m (GM %.4g m)", v.name.c_str(), c.displacement, c.kg,
                c.gm);
  plot.title = title;
  plot.xLabel = "heel (deg)";
  plot.yLabel = "GZ (m)";
  svg::Series free, fixed;
  free.label = "free floating (constant displacement)";
  free.color = "#1f77b4";
  fixed.label = "fixed axis at O (seed), M_R / (Delta g)";
  fixed.color = "#d62728";
  fixed.dashed = true;
  for (const auto& p : c.points) {
    free.x.push_back(p.heel * core::kRadToDeg);
    free.y.push_back(p.gzFree);
    fixed.x.push_back(p.heel * core::kRadToDeg);
    fixed.y.push_back(p.gzFixed);
  }
  plot.series = {free, fixed};
  const CriticalAngles& a = c.freeFloating;
  auto mark = [&](const std::optional<double>& x, const char* what, const char* color) {
    if (x) plot.markers.push_back({*x * core::kRadToDeg, label(what, *x), color});
  };
  mark(a.bilgeEmergence, "bilge", "#2ca02c");
  // One marker when the deck edge is the downflooding point (an open hold at deck level).
  if (a.deckEdgeImmersion && a.downflooding && std::fabs(*a.deckEdgeImmersion - *a.downflooding) < 1e-9) {
    mark(a.downflooding, "deck edge = downflooding", "#ff7f0e");
  } else {
    mark(a.deckEdgeImmersion, "deck edge", "#9467bd");
    mark(a.downflooding, "downflooding", "#ff7f0e");
  }
  mark(std::optional<double>(a.maxGzAngle), "max GZ", "#555555");
  mark(a.vanishingStability, "vanishing", "#000000");
  mark(a.loll, "loll", "#8c564b");
  return plot.render();
}

}  // namespace bulkshift::assess
