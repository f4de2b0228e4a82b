// The facts registry and the fact sheet (facts.hpp).
#include "bulkshift/rules/facts.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "bulkshift/rules/problems.hpp"
#include "json_util.hpp"

namespace bulkshift::rules {

using detail::json;

const char* toString(Provenance p) {
  switch (p) {
    case Provenance::Declared: return "declared";
    case Provenance::Simulated: return "simulated";
    case Provenance::Computed: return "computed";
  }
  return "?";
}

namespace {
// Name suffix -> unit: a fact's name says its unit (docs/rules.md, "Facts"). Longest first.
struct SuffixUnit {
  const char* suffix;
  const char* unit;
};
constexpr SuffixUnit kSuffixes[] = {
    {"_t_per_m3", "t/m3"}, {"_m3_per_t", "m3/t"}, {"_m_rad", "m.rad"}, {"_months", "month"}, {"_years", "year"},
    {"_days", "day"},      {"_deg", "deg"},       {"_rad", "rad"},     {"_pct", "pct"},      {"_m2", "m2"},
    {"_m4", "m4"},         {"_m", "m"},           {"_t", "t"},         {"_s", "s"},
};
bool endsWith(const std::string& s, const char* suf) {
  const std::size_t n = std::char_traits<char>::length(suf);
  return s.size() >= n && s.compare(s.size() - n, n, suf) == 0;
}
bool validName(const std::string& n) {
  // lower-case identifiers joined by dots, at least two parts: "cargo.group_a"
  if (n.empty() || n.find('.') == std::string::npos) return false;
  bool start = true;
  for (char c : n) {
    if (c == '.') {
      if (start) return false;
      start = true;
      continue;
    }
    const bool letter = c >= 'a' && c <= 'z';
    const bool digit = c >= '0' && c <= '9';
    if (!(letter || digit || c == '_') || (start && !letter)) return false;
    start = false;
  }
  return !start;
}
}  // namespace

FactRegistry FactRegistry::parse(const std::string& text, const std::string& file) {
  Problems problems;
  detail::Reader r{file, problems};
  FactRegistry reg;
  const json doc = detail::parseJson(text, file, problems);
  if (doc.is_discarded()) throw CatalogueError(problems);
  if (!doc.is_object()) {
    r.error("", "is " + detail::typeName(doc) + "; expected an object with schema_version and facts");
    throw CatalogueError(problems);
  }
  r.schemaVersion(doc);
  r.onlyKeys(doc, "", {"schema_version", "description", "facts"});
  auto facts = doc.find("facts");
  if (facts == doc.end() || !facts->is_array()) {
    r.error("/facts", "missing or not an array; expected an array of fact objects");
    throw CatalogueError(problems);
  }
  for (std::size_t i = 0; i < facts->size(); ++i) {
    const json& f = (*facts)[i];
    const std::string base = "/facts/" + std::to_string(i);
    if (!f.is_object()) {
      r.error(base, "is " + detail::typeName(f) + "; expected an object");
      continue;
    }
    r.onlyKeys(f, base, {"name", "type", "unit", "scope", "values", "description"});
    FactDef d;
    d.name = r.str(f, base, "name");
    if (!d.name.empty() && !validName(d.name))
      r.error(base + "/name", "\"" + d.name + "\" is not a fact name; expected lower-case words joined by dots (cargo.group_a)");
    if (reg.m_index.count(d.name)) r.error(base + "/name", "\"" + d.name + "\" is declared twice");
    const std::string type = r.str(f, base, "type");
    if (type == "number") d.type = FactType::Number;
    else if (type == "bool") d.type = FactType::Bool;
    else if (type == "enum") d.type = FactType::Enum;
    else if (!type.empty()) r.error(base + "/type", "is \"" + type + "\"; expected number, bool or enum");
    const std::string scope = r.str(f, base, "scope");
    if (scope == "ship") d.scope = FactScope::Ship;
    else if (scope == "hold") d.scope = FactScope::Hold;
    else if (!scope.empty()) r.error(base + "/scope", "is \"" + scope + "\"; expected ship or hold");
    d.description = r.str(f, base, "description");
    if (d.type == FactType::Number) {
      d.unitText = r.str(f, base, "unit");
      if (!d.unitText.empty()) {
        auto u = parseUnit(d.unitText);
        if (!u) r.error(base + "/unit", "\"" + d.unitText + "\" is not a unit; expected base symbols m t s rad deg pct day month year joined by '.', one '/', or 1");
        else {
          d.unit = *u;
          const char* expected = nullptr;
          for (const auto& s : kSuffixes)
            if (endsWith(d.name, s.suffix)) {
              expected = s.unit;
              break;
            }
          if (expected && parseUnit(expected) != u)
            r.error(base + "/unit", "is \"" + d.unitText + "\" but the name " + d.name + " ends in a suffix for \"" + expected + "\"");
          if (!expected && !u->dimensionless())
            r.error(base + "/name", "a fact in \"" + d.unitText + "\" must end in its unit suffix (e.g. _m, _deg, _m_rad)");
        }
      }
    } else if (f.contains("unit")) {
      r.error(base + "/unit", "only number facts have a unit");
    }
    if (d.type == FactType::Enum) {
      d.values = r.strList(f, base, "values");
      if (d.values.empty()) r.error(base + "/values", "missing or empty; an enum needs its allowed values");
    } else if (f.contains("values")) {
      r.error(base + "/values", "only enum facts have values");
    }
    reg.m_index[d.name] = reg.m_defs.size();
    reg.m_defs.push_back(std::move(d));
  }
  if (!problems.empty()) throw CatalogueError(problems);
  return reg;
}

FactRegistry FactRegistry::load(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    Problems p;
    p.add(file.string(), "", "cannot open the facts registry");
    throw CatalogueError(p);
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), file.string());
}

const FactDef* FactRegistry::find(const std::string& name) const {
  auto it = m_index.find(name);
  return it == m_index.end() ? nullptr : &m_defs[it->second];
}

void FactSheet::setNumber(const std::string& name, double v, const std::string& unit, Provenance p, std::string source) {
  ship[name] = FactValue{v, unit, p, std::move(source)};
}
void FactSheet::setBool(const std::string& name, bool v, Provenance p, std::string source) {
  ship[name] = FactValue{v, "", p, std::move(source)};
}
void FactSheet::setEnum(const std::string& name, std::string v, Provenance p, std::string source) {
  ship[name] = FactValue{std::move(v), "", p, std::move(source)};
}
HoldFacts& FactSheet::hold(const std::string& name) {
  for (auto& h : holds)
    if (h.name == name) return h;
  holds.push_back(HoldFacts{name, {}});
  return holds.back();
}

namespace {
void checkOne(const std::string& ptr, const std::string& name, const FactValue& v, FactScope where,
              const FactRegistry& reg, Problems& pr) {
  const FactDef* d = reg.find(name);
  if (!d) {
    pr.add("", ptr, "unknown fact \"" + name + "\"; expected a fact of rules/catalogue/facts.json");
    return;
  }
  if (d->scope != where)
    pr.add("", ptr, std::string("is a ") + (d->scope == FactScope::Hold ? "hold" : "ship") + "-scope fact given " +
                        (where == FactScope::Hold ? "for a hold" : "for the ship"));
  switch (d->type) {
    case FactType::Number: {
      const double* x = std::get_if<double>(&v.value);
      if (!x) {
        pr.add("", ptr, "is not a number; expected a number in " + d->unitText);
        break;
      }
      if (!std::isfinite(*x)) pr.add("", ptr, "is not finite (" + std::to_string(*x) + ")");
      const auto u = parseUnit(v.unit);
      if (!u || !(*u == d->unit))
        pr.add("", ptr, "is in \"" + v.unit + "\"; expected \"" + d->unitText + "\"");
      break;
    }
    case FactType::Bool:
      if (!std::holds_alternative<bool>(v.value)) pr.add("", ptr, "is not a boolean; expected true or false");
      break;
    case FactType::Enum: {
      const std::string* s = std::get_if<std::string>(&v.value);
      if (!s) {
        pr.add("", ptr, "is not a string; expected one of the enum values");
        break;
      }
      bool ok = false;
      std::string list;
      for (const auto& a : d->values) {
        ok = ok || a == *s;
        list += (list.empty() ? "" : ", ") + a;
      }
      if (!ok) pr.add("", ptr, "is \"" + *s + "\"; expected one of: " + list);
      break;
    }
  }
}
}  // namespace

void validate(const FactSheet& sheet, const FactRegistry& registry) {
  Problems pr;
  for (const auto& [name, v] : sheet.ship) checkOne("/ship/" + detail::key(name), name, v, FactScope::Ship, registry, pr);
  for (std::size_t i = 0; i < sheet.holds.size(); ++i) {
    if (sheet.holds[i].name.empty()) pr.add("", "/holds/" + std::to_string(i), "a hold needs a name");
    for (std::size_t j = 0; j < i; ++j)
      if (sheet.holds[j].name == sheet.holds[i].name)
        pr.add("", "/holds/" + std::to_string(i), "hold name \"" + sheet.holds[i].name + "\" is used twice");
    for (const auto& [name, v] : sheet.holds[i].facts)
      checkOne("/holds/" + std::to_string(i) + "/" + detail::key(name), name, v, FactScope::Hold, registry, pr);
  }
  if (!pr.empty()) throw FactError(pr);
}

}  // namespace bulkshift::rules
