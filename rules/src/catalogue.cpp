// Loading the rule catalogue (catalogue.hpp).
#include "bulkshift/rules/catalogue.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "bulkshift/rules/hash.hpp"
#include "json_util.hpp"

#ifndef BULKSHIFT_RULES_CATALOGUE_DIR
#define BULKSHIFT_RULES_CATALOGUE_DIR ""
#endif

namespace bulkshift::rules {

namespace fs = std::filesystem;
using detail::json;

const char* toString(Confidence c) {
  switch (c) {
    case Confidence::Primary: return "primary";
    case Confidence::Secondary: return "secondary";
    case Confidence::Recalled: return "recalled";
    case Confidence::Uncertain: return "uncertain";
  }
  return "?";
}
const char* toString(RuleKind k) { return k == RuleKind::Tool ? "tool" : "regulation"; }
const char* toString(Severity s) { return s == Severity::Warn ? "warn" : "fail"; }
const char* toString(ControlStatus s) {
  switch (s) {
    case ControlStatus::Automated: return "automated";
    case ControlStatus::Partial: return "partial";
    case ControlStatus::Manual: return "manual";
  }
  return "?";
}

double Table::interpolate(double at) const {
  if (!std::isfinite(at)) return std::numeric_limits<double>::quiet_NaN();  // not an end of the table
  if (x.empty()) return 0.0;
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const auto it = std::upper_bound(x.begin(), x.end(), at);
  const std::size_t i = static_cast<std::size_t>(it - x.begin());
  const double t = (at - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + t * (y[i] - y[i - 1]);
}

namespace {

bool readFile(const fs::path& p, std::string& out) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return true;
}

bool validId(const std::string& id) {
  if (id.empty()) return false;
  for (char c : id)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-')) return false;
  return true;
}

std::unique_ptr<Expression> expr(detail::Reader& r, const json& obj, const std::string& base, const char* name,
                                 const FactRegistry& reg, FactScope scope, std::optional<ValueType> want) {
  const std::string text = r.str(obj, base, name);
  if (text.empty()) return nullptr;
  std::string err;
  auto e = Expression::parse(text, reg, scope, err);
  if (!e) {
    r.error(base + "/" + name, err);
    return nullptr;
  }
  if (want && e->type().type != *want)
    r.error(base + "/" + name, "is a " + e->type().str() + " expression; expected a " +
                                   (*want == ValueType::Bool ? "boolean" : "number") + " (in \"" + text + "\")");
  return e;
}

}  // namespace

std::optional<Rule> parseRule(const std::string& text, const std::string& file, const FactRegistry& reg,
                              const std::string& code, const std::string& edition, const std::string& amendment,
                              Problems& problems) {
  const std::size_t before = problems.items.size();
  detail::Reader r{file, problems};
  const json doc = detail::parseJson(text, file, problems);
  if (doc.is_discarded()) return std::nullopt;
  if (!doc.is_object()) {
    r.error("", "is " + detail::typeName(doc) + "; expected a rule object");
    return std::nullopt;
  }
  r.schemaVersion(doc);
  r.onlyKeys(doc, "", {"schema_version", "id", "title", "clause", "code", "edition", "amendment", "kind", "scope",
                       "applicability", "check", "severity", "message", "recommendation", "confidence",
                       "confidence_note", "rationale", "references", "tags"});
  Rule rule;
  rule.file = file;
  rule.id = r.str(doc, "", "id");
  if (!rule.id.empty() && !validId(rule.id))
    r.error("/id", "\"" + rule.id + "\" is not a rule id; expected lower-case letters, digits, '.', '_', '-'");
  rule.title = r.str(doc, "", "title");
  rule.clause = r.str(doc, "", "clause");
  rule.code = r.str(doc, "", "code");
  rule.edition = r.str(doc, "", "edition");
  rule.amendment = r.str(doc, "", "amendment");
  if (!rule.code.empty() && rule.code != code) r.error("/code", "is \"" + rule.code + "\"; the edition's manifest says \"" + code + "\"");
  if (!rule.edition.empty() && rule.edition != edition)
    r.error("/edition", "is \"" + rule.edition + "\"; the edition's manifest says \"" + edition + "\"");
  if (!rule.amendment.empty() && rule.amendment != amendment)
    r.error("/amendment", "is \"" + rule.amendment + "\"; the edition's manifest says \"" + amendment + "\"");
  const std::string kind = r.str(doc, "", "kind");
  if (kind == "tool") rule.kind = RuleKind::Tool;
  else if (kind != "regulation" && !kind.empty()) r.error("/kind", "is \"" + kind + "\"; expected regulation or tool");
  const std::string scope = r.str(doc, "", "scope");
  if (scope == "hold") rule.scope = FactScope::Hold;
  else if (scope != "ship" && !scope.empty()) r.error("/scope", "is \"" + scope + "\"; expected ship or hold");
  rule.applicability = expr(r, doc, "", "applicability", reg, rule.scope, ValueType::Bool);
  const std::string sev = r.str(doc, "", "severity");
  if (sev == "warn") rule.severity = Severity::Warn;
  else if (sev != "fail" && !sev.empty()) r.error("/severity", "is \"" + sev + "\"; expected fail or warn");
  rule.message = r.str(doc, "", "message");
  rule.recommendation = r.str(doc, "", "recommendation", false);
  const std::string conf = r.str(doc, "", "confidence");
  if (conf == "primary") rule.confidence = Confidence::Primary;
  else if (conf == "secondary") rule.confidence = Confidence::Secondary;
  else if (conf == "recalled") rule.confidence = Confidence::Recalled;
  else if (conf == "uncertain") rule.confidence = Confidence::Uncertain;
  else if (!conf.empty()) r.error("/confidence", "is \"" + conf + "\"; expected primary, secondary, recalled or uncertain");
  rule.confidenceNote = r.str(doc, "", "confidence_note", false);
  if (toVerify(rule.confidence) && rule.confidenceNote.empty())
    r.error("/confidence_note", "missing; a " + conf + " rule must say what is to verify");
  rule.rationale = r.str(doc, "", "rationale", false);
  if (rule.kind == RuleKind::Tool && rule.rationale.empty())
    r.error("/rationale", "missing; this tool's own rules must give their rationale");
  rule.references = r.strList(doc, "", "references");
  rule.tags = r.strList(doc, "", "tags");
  // Tags steer the report (cargo_shift puts a finding into the cargo-shift risk), so a tag the
  // report does not know is refused: "cargo-shift" used to leave the risk LOW over a FAIL.
  for (std::size_t i = 0; i < rule.tags.size(); ++i)
    if (rule.tags[i] != "cargo_shift")
      r.error("/tags/" + std::to_string(i), "is \"" + rule.tags[i] + "\"; expected a known tag: cargo_shift");

  auto chk = doc.find("check");
  if (chk == doc.end()) {
    r.error("/check", "missing field; expected an object with type compare, condition or manual");
  } else if (!chk->is_object()) {
    r.error("/check", "is " + detail::typeName(*chk) + "; expected an object");
  } else {
    const std::string type = r.str(*chk, "/check", "type");
    if (type == "compare") {
      rule.checkType = CheckType::Compare;
      r.onlyKeys(*chk, "/check", {"type", "attained", "op", "required"});
      rule.attained = expr(r, *chk, "/check", "attained", reg, rule.scope, ValueType::Number);
      rule.required = expr(r, *chk, "/check", "required", reg, rule.scope, ValueType::Number);
      rule.op = r.str(*chk, "/check", "op");
      if (!rule.op.empty() && rule.op != "<" && rule.op != "<=" && rule.op != ">" && rule.op != ">=")
        r.error("/check/op", "unknown operator \"" + rule.op + "\"; expected <, <=, > or >=");
      if (rule.attained && rule.required && rule.attained->type().type == ValueType::Number &&
          rule.required->type().type == ValueType::Number && !(rule.attained->type().unit == rule.required->type().unit))
        r.error("/check/required", "unit mismatch: attained is [" + rule.attained->type().unit.str() + "], required is [" +
                                       rule.required->type().unit.str() + "]");
    } else if (type == "condition") {
      rule.checkType = CheckType::Condition;
      r.onlyKeys(*chk, "/check", {"type", "expr"});
      rule.condition = expr(r, *chk, "/check", "expr", reg, rule.scope, ValueType::Bool);
    } else if (type == "manual") {
      rule.checkType = CheckType::Manual;
      r.onlyKeys(*chk, "/check", {"type", "instruction"});
      rule.instruction = r.str(*chk, "/check", "instruction");
    } else if (!type.empty()) {
      r.error("/check/type", "is \"" + type + "\"; expected compare, condition or manual");
    }
  }
  rule.hash = hex64(fnv1a64(text));
  if (problems.items.size() != before) return std::nullopt;
  return rule;
}

namespace {

void loadTables(const std::string& text, const std::string& file, Ruleset& rs, Problems& problems) {
  detail::Reader r{file, problems};
  const json doc = detail::parseJson(text, file, problems);
  if (doc.is_discarded()) return;
  if (!doc.is_object()) return r.error("", "expected an object with schema_version and tables");
  r.schemaVersion(doc);
  r.onlyKeys(doc, "", {"schema_version", "description", "tables"});
  auto ts = doc.find("tables");
  if (ts == doc.end() || !ts->is_array()) return r.error("/tables", "missing or not an array");
  for (std::size_t i = 0; i < ts->size(); ++i) {
    const json& t = (*ts)[i];
    const std::string base = "/tables/" + std::to_string(i);
    if (!t.is_object()) {
      r.error(base, "expected an object");
      continue;
    }
    r.onlyKeys(t, base, {"name", "x", "y", "points", "clause", "confidence", "confidence_note", "note"});
    Table tab;
    tab.file = file;
    tab.name = r.str(t, base, "name");
    tab.xName = r.str(t, base, "x");
    tab.yName = r.str(t, base, "y");
    r.str(t, base, "clause");
    const std::string conf = r.str(t, base, "confidence");
    if (conf != "primary" && conf != "secondary" && conf != "recalled" && conf != "uncertain" && !conf.empty())
      r.error(base + "/confidence", "is \"" + conf + "\"; expected primary, secondary, recalled or uncertain");
    auto pts = t.find("points");
    if (pts == t.end() || !pts->is_array() || pts->size() < 2) {
      r.error(base + "/points", "missing or fewer than two [x, y] points");
      continue;
    }
    for (std::size_t k = 0; k < pts->size(); ++k) {
      const json& p = (*pts)[k];
      if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
        r.error(base + "/points/" + std::to_string(k), "is " + p.dump() + "; expected [x, y] numbers");
        continue;
      }
      const double x = p[0].get<double>();
      if (!tab.x.empty() && !(x > tab.x.back()))
        r.error(base + "/points/" + std::to_string(k) + "/0", "x = " + p[0].dump() + " is not above the previous x; expected ascending x");
      tab.x.push_back(x);
      tab.y.push_back(p[1].get<double>());
    }
    if (rs.tables.count(tab.name)) r.error(base + "/name", "table \"" + tab.name + "\" is defined twice");
    rs.tables[tab.name] = tab;
  }
}

void loadControls(const std::string& text, const std::string& file, Ruleset& rs, Problems& problems) {
  detail::Reader r{file, problems};
  const json doc = detail::parseJson(text, file, problems);
  if (doc.is_discarded()) return;
  if (!doc.is_object()) return r.error("", "expected an object with schema_version, code, edition and controls");
  r.schemaVersion(doc);
  r.onlyKeys(doc, "", {"schema_version", "code", "edition", "controls"});
  const std::string code = r.str(doc, "", "code"), ed = r.str(doc, "", "edition");
  if (!code.empty() && code != rs.code) r.error("/code", "is \"" + code + "\"; the manifest says \"" + rs.code + "\"");
  if (!ed.empty() && ed != rs.edition) r.error("/edition", "is \"" + ed + "\"; the manifest says \"" + rs.edition + "\"");
  auto cs = doc.find("controls");
  if (cs == doc.end() || !cs->is_array()) return r.error("/controls", "missing or not an array");
  std::set<std::string> ruleIds, cited;
  for (const auto& ru : rs.rules) ruleIds.insert(ru.id);
  for (std::size_t i = 0; i < cs->size(); ++i) {
    const json& c = (*cs)[i];
    const std::string base = "/controls/" + std::to_string(i);
    if (!c.is_object()) {
      r.error(base, "expected an object");
      continue;
    }
    r.onlyKeys(c, base, {"clause", "title", "status", "rules", "notes"});
    Control ctl;
    ctl.clause = r.str(c, base, "clause");
    ctl.title = r.str(c, base, "title");
    ctl.notes = r.str(c, base, "notes", false);
    const std::string st = r.str(c, base, "status");
    if (st == "automated") ctl.status = ControlStatus::Automated;
    else if (st == "partial") ctl.status = ControlStatus::Partial;
    else if (st == "manual") ctl.status = ControlStatus::Manual;
    else if (!st.empty()) r.error(base + "/status", "is \"" + st + "\"; expected automated, partial or manual");
    ctl.rules = r.strList(c, base, "rules");
    for (std::size_t k = 0; k < ctl.rules.size(); ++k) {
      if (!ruleIds.count(ctl.rules[k]))
        r.error(base + "/rules/" + std::to_string(k), "rule \"" + ctl.rules[k] + "\" is not a rule of " + rs.id);
      cited.insert(ctl.rules[k]);
    }
    if (ctl.status != ControlStatus::Manual && ctl.rules.empty() && !st.empty())
      r.error(base + "/rules", "an " + st + " control needs at least one rule");
    if (ctl.status != ControlStatus::Automated && ctl.notes.empty() && !st.empty())
      r.error(base + "/notes", "a " + st + " control must say in notes what is not checked");
    rs.controls.push_back(std::move(ctl));
  }
  for (const auto& id : ruleIds)
    if (!cited.count(id)) r.error("/controls", "rule \"" + id + "\" is cited by no control");
}

void loadRuleset(const fs::path& root, const fs::path& dir, const FactRegistry& reg, Ruleset& rs, Problems& problems) {
  const std::string rel = fs::relative(dir, root).generic_string();
  rs.id = rel;
  // Every file of the edition, sorted: the hash covers exactly these bytes.
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::map<std::string, std::string> text;
  for (const auto& f : files) {
    const std::string fr = fs::relative(f, root).generic_string();
    const std::string inner = fs::relative(f, dir).generic_string();
    const bool ok = inner == "manifest.json" || inner == "controls.json" ||
                    ((inner.rfind("rules/", 0) == 0 || inner.rfind("tables/", 0) == 0) && f.extension() == ".json" &&
                     inner.find('/', inner.find('/') + 1) == std::string::npos);
    if (!ok) {
      problems.add(fr, "", "unexpected file in an edition; expected manifest.json, controls.json, rules/*.json or tables/*.json");
      continue;
    }
    std::string t;
    if (!readFile(f, t)) {
      problems.add(fr, "", "cannot read");
      continue;
    }
    text[inner] = t;
    rs.files.push_back({fr, hex64(fnv1a64(t))});
  }
  std::uint64_t h = kFnvOffset;
  for (const auto& fh : rs.files) h = fnv1a64(fh.path + '\0' + fh.hash + '\n', h);
  rs.hash = hex64(h);

  const std::string mfile = rel + "/manifest.json";
  if (!text.count("manifest.json")) return problems.add(mfile, "", "missing");
  {
    detail::Reader r{mfile, problems};
    const json m = detail::parseJson(text["manifest.json"], mfile, problems);
    if (m.is_discarded()) return;
    if (!m.is_object()) return r.error("", "expected an object");
    r.schemaVersion(m);
    r.onlyKeys(m, "", {"schema_version", "code", "edition", "amendment", "title", "effective_date", "notes"});
    rs.code = r.str(m, "", "code");
    rs.edition = r.str(m, "", "edition");
    rs.amendment = r.str(m, "", "amendment");
    rs.title = r.str(m, "", "title");
    rs.effectiveDate = r.str(m, "", "effective_date", false);
    rs.notes = r.str(m, "", "notes", false);
    if (rs.code.empty() || rs.edition.empty() || rs.amendment.empty()) return;
  }
  for (const auto& [inner, t] : text) {
    if (inner.rfind("rules/", 0) == 0) {
      auto rule = parseRule(t, rel + "/" + inner, reg, rs.code, rs.edition, rs.amendment, problems);
      if (rule) rs.rules.push_back(std::move(*rule));
    } else if (inner.rfind("tables/", 0) == 0) {
      loadTables(t, rel + "/" + inner, rs, problems);
    }
  }
  std::sort(rs.rules.begin(), rs.rules.end(), [](const Rule& a, const Rule& b) { return a.id < b.id; });
  if (!text.count("controls.json")) return problems.add(rel + "/controls.json", "", "missing; every edition needs its controls list");
  loadControls(text["controls.json"], rel + "/controls.json", rs, problems);
}

}  // namespace

Catalogue Catalogue::load(const fs::path& root) {
  Problems problems;
  Catalogue cat;
  if (!fs::is_directory(root)) {
    problems.add(root.string(), "", "is not a directory; expected the rule catalogue (rules/catalogue)");
    throw CatalogueError(problems);
  }
  std::string ftext;
  if (!readFile(root / "facts.json", ftext)) {
    problems.add("facts.json", "", "missing or unreadable; the catalogue needs its facts registry");
    throw CatalogueError(problems);
  }
  cat.m_facts = FactRegistry::parse(ftext, "facts.json");  // throws with its own problems
  cat.m_factsHash = hex64(fnv1a64(ftext));
  std::vector<fs::path> editions;
  for (const auto& code : fs::directory_iterator(root))
    if (code.is_directory())
      for (const auto& ed : fs::directory_iterator(code.path()))
        if (ed.is_directory()) editions.push_back(ed.path());
  std::sort(editions.begin(), editions.end());
  std::map<std::string, std::string> seen;  // rule id -> file
  for (const auto& ed : editions) {
    Ruleset rs;
    loadRuleset(root, ed, cat.m_facts, rs, problems);
    for (const auto& ru : rs.rules) {
      auto [it, fresh] = seen.emplace(ru.id, ru.file);
      if (!fresh) problems.add(ru.file, "/id", "rule id \"" + ru.id + "\" is already used by " + it->second);
    }
    cat.m_rulesets.push_back(std::move(rs));
  }
  if (cat.m_rulesets.empty()) problems.add(root.string(), "", "no edition found; expected <code>/<edition>/manifest.json");
  if (!problems.empty()) throw CatalogueError(problems);
  return cat;
}

fs::path Catalogue::defaultRoot() {
  if (const char* e = std::getenv("BULKSHIFT_CATALOGUE"); e && *e && fs::is_directory(e)) return e;
  if (const char* s = std::getenv("BULKSHIFT_SOURCE_DIR"); s && *s && fs::is_directory(fs::path(s) / "rules/catalogue"))
    return fs::path(s) / "rules/catalogue";
  const fs::path built = BULKSHIFT_RULES_CATALOGUE_DIR;
  if (!built.empty() && fs::is_directory(built)) return built;
  return {};
}

const Rule* Catalogue::findRule(const std::string& id, const Ruleset** in) const {
  for (const auto& rs : m_rulesets)
    for (const auto& r : rs.rules)
      if (r.id == id) {
        if (in) *in = &rs;
        return &r;
      }
  return nullptr;
}

const Ruleset* Catalogue::findRuleset(const std::string& id) const {
  for (const auto& rs : m_rulesets)
    if (rs.id == id) return &rs;
  return nullptr;
}

}  // namespace bulkshift::rules
