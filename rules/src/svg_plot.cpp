// A small SVG line-plot writer (svg_plot.hpp).
#include "bulkshift/rules/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace bulkshift::rules::svg {

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

std::vector<double> niceTicks(double lo, double hi, int target) {
  std::vector<double> t;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return t;
  const double raw = (hi - lo) / std::max(1, target);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  double step = p;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) {
      step = m * p;
      break;
    }
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
    t.push_back(std::fabs(v) < 1e-12 * step ? 0.0 : v);
  return t;
}

std::string redToBlue(double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  const int r = static_cast<int>(std::lround(215 * (1 - t) + 30 * t));
  const int g = static_cast<int>(std::lround(40 * (1 - t) + 90 * t));
  const int b = static_cast<int>(std::lround(40 * (1 - t) + 220 * t));
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", r, g, b);
  return buf;
}

namespace {
std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", x);
  return b;
}
std::string tickLabel(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", x);
  return b;
}
}  // namespace

std::string LinePlot::render() const {
  double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
  for (const auto& s : series)
    for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
      xlo = std::min(xlo, s.x[k]);
      xhi = std::max(xhi, s.x[k]);
      ylo = std::min(ylo, s.y[k]);
      yhi = std::max(yhi, s.y[k]);
    }
  if (!(xhi >= xlo)) xlo = 0, xhi = 1;
  if (!(yhi >= ylo)) ylo = 0, yhi = 1;
  if (xhi - xlo < 1e-12) { xlo -= 0.5; xhi += 0.5; }  // one x: centred, as y
  if (yhi - ylo < 1e-12) { ylo -= 0.5; yhi += 0.5; }
  const double pad = 0.05 * (yhi - ylo);
  ylo -= pad;
  yhi += pad;
  const auto xt = niceTicks(xlo, xhi), yt = niceTicks(ylo, yhi);
  if (!xt.empty()) { xlo = std::min(xlo, xt.front()); xhi = std::max(xhi, xt.back()); }
  const double L = 80, R = width - 30, T = 40, B = height - 60;
  auto X = [&](double x) { return L + (x - xlo) / (xhi - xlo) * (R - L); };
  auto Y = [&](double y) { return B - (y - ylo) / (yhi - ylo) * (B - T); };
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\"" << num(height)
    << "\" viewBox=\"0 0 " << num(width) << ' ' << num(height) << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << num(width / 2) << "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">" << escape(title) << "</text>\n";
  for (double v : xt) {
    o << "<line x1=\"" << num(X(v)) << "\" y1=\"" << num(T) << "\" x2=\"" << num(X(v)) << "\" y2=\"" << num(B)
      << "\" stroke=\"#e5e5e5\"/>\n";
    o << "<text x=\"" << num(X(v)) << "\" y=\"" << num(B + 16) << "\" text-anchor=\"middle\">" << tickLabel(v) << "</text>\n";
  }
  for (double v : yt) {
    o << "<line x1=\"" << num(L) << "\" y1=\"" << num(Y(v)) << "\" x2=\"" << num(R) << "\" y2=\"" << num(Y(v))
      << "\" stroke=\"#e5e5e5\"/>\n";
    o << "<text x=\"" << num(L - 6) << "\" y=\"" << num(Y(v) + 4) << "\" text-anchor=\"end\">" << tickLabel(v) << "</text>\n";
  }
  o << "<rect x=\"" << num(L) << "\" y=\"" << num(T) << "\" width=\"" << num(R - L) << "\" height=\"" << num(B - T)
    << "\" fill=\"none\" stroke=\"black\"/>\n";
  o << "<text x=\"" << num((L + R) / 2) << "\" y=\"" << num(height - 20) << "\" text-anchor=\"middle\">" << escape(xLabel)
    << "</text>\n";
  o << "<text transform=\"translate(18 " << num((T + B) / 2) << ") rotate(-90)\" text-anchor=\"middle\">" << escape(yLabel)
    << "</text>\n";
  int mk = 0;
  for (const auto& m : markers) {
    if (!std::isfinite(m.x) || m.x < xlo || m.x > xhi) continue;
    o << "<line x1=\"" << num(X(m.x)) << "\" y1=\"" << num(T) << "\" x2=\"" << num(X(m.x)) << "\" y2=\"" << num(B)
      << "\" stroke=\"" << m.color << "\" stroke-dasharray=\"6 4\"/>\n";
    // Labels one below the other; on the left of the line near the right edge.
    const bool left = X(m.x) > R - 160;
    o << "<text x=\"" << num(X(m.x) + (left ? -4 : 4)) << "\" y=\"" << num(T + 14 + 14 * mk++) << "\" fill=\"" << m.color
      << "\"" << (left ? " text-anchor=\"end\"" : "") << ">" << escape(m.label) << "</text>\n";
  }
  for (const auto& s : series) {
    std::string d;
    bool pen = false;
    for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) {
        pen = false;
        continue;
      }
      d += (pen ? " L" : " M") + num(X(s.x[k])) + " " + num(Y(s.y[k]));
      pen = true;
    }
    if (d.empty()) continue;
    o << "<path d=\"" << d << "\" fill=\"none\" stroke=\"" << s.color << "\" stroke-width=\"1.6\""
      << (s.dashed ? " stroke-dasharray=\"5 3\"" : "") << "/>\n";
    if (s.points)
      for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k)
        if (std::isfinite(s.x[k]) && std::isfinite(s.y[k]))
          o << "<circle cx=\"" << num(X(s.x[k])) << "\" cy=\"" << num(Y(s.y[k])) << "\" r=\"2.5\" fill=\"" << s.color
            << "\"/>\n";
  }
  double ly = T + 14;
  for (const auto& s : series) {
    if (s.label.empty()) continue;
    o << "<line x1=\"" << num(L + 12) << "\" y1=\"" << num(ly + 16) << "\" x2=\"" << num(L + 36) << "\" y2=\"" << num(ly + 16)
      << "\" stroke=\"" << s.color << "\" stroke-width=\"2\"" << (s.dashed ? " stroke-dasharray=\"5 3\"" : "") << "/>\n";
    o << "<text x=\"" << num(L + 42) << "\" y=\"" << num(ly + 20) << "\">" << escape(s.label) << "</text>\n";
    ly += 16;
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace bulkshift::rules::svg
