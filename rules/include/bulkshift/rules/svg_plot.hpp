#pragma once
/// \file svg_plot.hpp
/// A small pure-C++ SVG writer: line plots (axes with "nice" ticks, several series, a
/// legend, vertical markers) and particle pictures. No external dependencies.
#include <string>
#include <vector>

namespace bulkshift::rules::svg {

struct Series {
  std::string label;
  std::vector<double> x, y;   ///< NaN values break the line
  std::string color = "#1f77b4";
  bool dashed = false;
  bool points = false;        ///< also a dot at each point (data at discrete x, e.g. a sweep's cases)
};

struct Marker {
  double x = 0.0;             ///< a vertical line at this x
  std::string label;
  std::string color = "#555555";
};

struct LinePlot {
  std::string title, xLabel, yLabel;
  std::vector<Series> series;
  std::vector<Marker> markers;
  double width = 760, height = 460;
  std::string render() const;
};

/// "Nice" tick positions covering [lo, hi] (about `target` ticks; steps of 1, 2, 5 x 10^k).
std::vector<double> niceTicks(double lo, double hi, int target = 6);

/// XML-escapes text (& < > ").
std::string escape(const std::string& s);

/// A colour between red (t = 0) and blue (t = 1), through purple, as "#rrggbb".
std::string redToBlue(double t);

}  // namespace bulkshift::rules::svg
