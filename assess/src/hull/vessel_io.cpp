// Vessel files: JSON -> Vessel, every problem reported as
// "<file>: <pointer>: expected <what>, got <value>" (all of them, then one core::InputError).
// The format is documented field by field in docs/hydrostatics.md.
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>

#include "../json_util.hpp"
#include "bulkshift/assess/case_io.hpp"
#include "bulkshift/assess/hull.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "hull_detail.hpp"

namespace bulkshift::assess {

namespace {

using detail::ObjectReader;
using detail::Range;
using detail::Reporter;
using json = nlohmann::json;

/// A polygon field, checked (simple, >= 3 vertices) and made counter-clockwise.
bool readPolygon(ObjectReader& r, std::string_view key, std::vector<Vec2>& out, bool required) {
  std::vector<Vec2> pts;
  if (!r.points(key, pts, 3, required)) return false;
  const std::vector<std::string> problems = checkPolygon(pts);
  if (!problems.empty()) {
    std::string got = problems.front();
    if (problems.size() > 1) got += " (and " + std::to_string(problems.size() - 1) + " more)";
    r.reporter().error(r.pointer(key), "expected a simple polygon (at least 3 distinct vertices, no edges crossing or "
                                       "touching, non-zero area), got " + got);
    return false;
  }
  out = std::move(pts);
  return true;
}

/// The hull object: builds the section and reads the calm draft.
bool readHull(const Reporter& rep, const json& doc, HullSection& hull, double& draft) {
  const json* node = doc.contains("hull") ? &doc["hull"] : nullptr;
  if (node == nullptr) {
    rep.expected("/hull", "a hull object with \"kind\" box, midship or polygon", nullptr);
    return false;
  }
  if (!node->is_object()) {
    rep.expected("/hull", "a hull object with \"kind\" box, midship or polygon", node);
    return false;
  }
  std::string kind;
  if (node->contains("kind") && (*node)["kind"].is_string()) kind = (*node)["kind"].get<std::string>();
  if (kind != "box" && kind != "midship" && kind != "polygon") {
    rep.expected("/hull/kind", "\"box\", \"midship\" or \"polygon\"",
                 node->contains("kind") ? &(*node)["kind"] : nullptr);
    return false;
  }
  std::vector<std::string_view> known{"kind", "draft_m", "_source"};
  if (kind == "box") known.insert(known.end(), {"beam_m", "depth_m"});
  else if (kind == "midship") known.insert(known.end(), {"beam_m", "depth_m", "bilge_radius_m", "arc_segments"});
  else if (kind == "polygon") known.insert(known.end(), {"points_m", "deck_edge_points_m", "bilge_points_m"});
  ObjectReader r(rep, node, "/hull", known, "a hull object with \"kind\" box, midship or polygon");
  if (!r.ok()) return false;
  bool good = r.number("draft_m", draft, Range::gt(0.0), true);
  std::string ignored;
  r.string("_source", ignored, false, false);
  if (kind == "box" || kind == "midship") {
    double beam = 0.0, depth = 0.0, radius = 0.0;
    int segments = 256;
    good = r.number("beam_m", beam, Range::gt(0.0), true) && good;
    good = r.number("depth_m", depth, Range::gt(0.0), true) && good;
    if (kind == "midship") {
      good = r.number("bilge_radius_m", radius, Range::ge(0.0), true) && good;
      if (r.has("arc_segments") && !r.integer("arc_segments", segments, 1, 100000)) good = false;
    }
    if (!good) return false;
    if (kind == "midship" && !(radius < 0.5 * beam && radius < depth)) {
      rep.expected("/hull/bilge_radius_m",
                   "a number in [0, " + detail::formatNumber(std::min(0.5 * beam, depth)) + ") (below B/2 and D)",
                   r.get("bilge_radius_m"));
      return false;
    }
    hull = kind == "box" ? boxSection(beam, depth) : midshipSection(beam, depth, radius, segments);
  } else {
    std::vector<Vec2> pts;
    if (!readPolygon(r, "points_m", pts, true) || !good) return false;
    hull = polygonSection(std::move(pts));
    std::vector<Vec2> deck, bilge;
    if (r.points("deck_edge_points_m", deck, 1)) hull.deckEdgePoints = deck;
    else if (r.has("deck_edge_points_m")) good = false;
    if (r.points("bilge_points_m", bilge, 1)) hull.bilgePoints = bilge;
    else if (r.has("bilge_points_m")) good = false;
    if (!good) return false;
  }
  double ymin = hull.polygon.front().y(), ymax = ymin;
  for (const auto& p : hull.polygon) {
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  if (!(draft > ymin && draft < ymax)) {
    rep.expected("/hull/draft_m",
                 "a number in (" + detail::formatNumber(ymin) + ", " + detail::formatNumber(ymax) +
                     ") (between the keel and the deck)",
                 r.get("draft_m"));
    return false;
  }
  return true;
}

/// An array of objects at doc[key]; calls `each(reader, index)`.
template <class F>
void readArray(const Reporter& rep, const json& doc, const char* key, std::vector<std::string_view> known,
               const char* what, F each) {
  if (!doc.contains(key)) return;
  const json& a = doc[key];
  std::string ptr = "/";
  ptr += key;
  std::string arrayWhat = "an array of ", itemWhat = "an object (";
  arrayWhat += what;
  itemWhat += what;
  itemWhat += ")";
  if (!a.is_array()) {
    rep.expected(ptr, arrayWhat, &a);
    return;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    ObjectReader r(rep, &a[i], detail::childPointer(ptr, i), known, itemWhat);
    if (r.ok()) each(r, i);
  }
}

}  // namespace

Vessel parseVessel(const json& doc, const std::string& file) {
  core::Diagnostics diag;
  const Reporter rep{file, &diag};
  Vessel v;
  v.source = file;
  v.document = doc;
  ObjectReader top(rep, &doc, "",
                   {"_source", "_notes", "name", "length_m", "water_density_kg_per_m3", "gravity_m_per_s2", "hull",
                    "hull_mass_kg", "hull_kg_m", "hull_tcg_m", "hull_radius_of_gyration_m", "kg_m", "holds",
                    "downflooding_points", "roll"},
                   "a vessel object");
  if (!top.ok()) throw core::InputError(std::move(diag));
  std::string ignored;
  top.string("_source", ignored, false, false);
  top.string("_notes", ignored, false, false);
  if (!top.string("name", v.name)) v.name = std::filesystem::path(file).stem().string();
  top.number("length_m", v.length, Range::gt(0.0), true);
  top.number("water_density_kg_per_m3", v.waterDensity, Range::gt(0.0), true);
  top.number("gravity_m_per_s2", v.gravity, Range::gt(0.0));
  const bool hullOk = readHull(rep, doc, v.hull, v.draft);
  const bool massOk = top.number("hull_mass_kg", v.hullMass, Range::gt(0.0), true);
  double kgHull = 0.0, tcg = 0.0;
  top.number("hull_kg_m", kgHull, Range::any(), true);
  top.number("hull_tcg_m", tcg, Range::any());
  v.hullCentreOfGravity = Vec2(tcg, kgHull);
  top.number("hull_radius_of_gyration_m", v.hullRadiusOfGyration, Range::ge(0.0), true);
  top.number("kg_m", v.kg, Range::any());

  if (hullOk && massOk && !diag.hasErrors()) {
    const double displacement = immersedSection(v.hull, v.draft, 0.0, 0.0).area * v.massPerArea();
    if (v.hullMass > displacement)
      rep.expected("/hull_mass_kg",
                   "a mass <= the displacement at /hull/draft_m (" + detail::formatNumber(displacement) +
                       " kg): the hull alone would float deeper than its draft",
                   top.get("hull_mass_kg"));
  }

  std::set<std::string> holdNames;
  readArray(rep, doc, "holds", {"name", "points_m", "length_m", "_source"}, "holds: name, points_m, length_m",
            [&](ObjectReader& r, std::size_t) {
              Hold h;
              bool good = r.string("name", h.name, true);
              good = readPolygon(r, "points_m", h.polygon, true) && good;
              good = r.number("length_m", h.length, Range::gt(0.0), true) && good;
              r.string("_source", ignored, false, false);
              // The hold must lie within the hull's breadth and above its keel (it may rise
              // above the deck: hatch coamings); one outside the hull would carry its cargo
              // outside the ship.
              if (good && hullOk && !v.hull.polygon.empty()) {
                double x0 = 1e300, x1 = -1e300, y0 = 1e300;
                for (const auto& p : v.hull.polygon) x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y());
                const double tol = 1e-9 * (x1 - x0);
                for (std::size_t k = 0; good && k < h.polygon.size(); ++k) {
                  const Vec2& p = h.polygon[k];
                  if (p.x() < x0 - tol || p.x() > x1 + tol || p.y() < y0 - tol) {
                    rep.expected(r.pointer("points_m") + "/" + std::to_string(k),
                                 "a hold inside the hull's breadth [" + detail::formatNumber(x0) + ", " +
                                     detail::formatNumber(x1) + "] m and above its keel (y >= " + detail::formatNumber(y0) +
                                     " m)",
                                 &r.get("points_m")->at(k));
                    good = false;
                  }
                }
              }
              if (good && !holdNames.insert(h.name).second) {
                rep.expected(r.pointer("name"), "a hold name not used before", r.get("name"));
                good = false;
              }
              if (good) v.holds.push_back(std::move(h));
            });
  readArray(rep, doc, "downflooding_points", {"name", "point_m", "_source"}, "downflooding points: name, point_m",
            [&](ObjectReader& r, std::size_t) {
              DownfloodingPoint d;
              bool good = r.string("name", d.name, true);
              good = r.point("point_m", d.point, true) && good;
              r.string("_source", ignored, false, false);
              if (good) v.downflooding.push_back(std::move(d));
            });
  {
    ObjectReader r(rep, doc.contains("roll") ? &doc["roll"] : nullptr, "/roll",
                   {"added_inertia_kg_m2", "linear_damping_n_m_s_per_rad", "quadratic_damping_n_m_s2_per_rad2",
                    "damping_ratio", "wave_slope_coefficient", "_source"},
                   "a roll-coefficients object");
    if (r.ok()) {
      r.number("added_inertia_kg_m2", v.roll.addedInertia, Range::ge(0.0));
      r.number("linear_damping_n_m_s_per_rad", v.roll.linearDamping, Range::ge(0.0));
      r.number("quadratic_damping_n_m_s2_per_rad2", v.roll.quadraticDamping, Range::ge(0.0));
      r.number("damping_ratio", v.roll.dampingRatio, Range::between(0.0, true, 1.0, false));
      r.number("wave_slope_coefficient", v.roll.waveSlopeCoefficient, Range::ge(0.0));
      r.string("_source", ignored, false, false);
      if (r.has("linear_damping_n_m_s_per_rad") && r.has("damping_ratio"))
        rep.expected(r.pointer("damping_ratio"),
                     "nothing when /roll/linear_damping_n_m_s_per_rad is given (one linear damping, not two)",
                     r.get("damping_ratio"));
    }
  }
  if (diag.hasErrors()) throw core::InputError(std::move(diag));
  return v;
}

Vessel loadVessel(const std::string& path, const std::vector<std::string>& sets) {
  json doc = loadJsonDocument(path);
  applySets(doc, sets, path);
  return parseVessel(doc, path);
}

}  // namespace bulkshift::assess
