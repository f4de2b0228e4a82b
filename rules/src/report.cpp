// Report model: summary, JSON and HTML renderers (report.hpp).
#include "bulkshift/rules/report.hpp"

#include <algorithm>
#include <cstdio>
#include <regex>
#include <sstream>

#include "json_util.hpp"

namespace bulkshift::rules {

using detail::json;

const char* toString(OverallVerdict v) {
  switch (v) {
    case OverallVerdict::Pass: return "PASS";
    case OverallVerdict::PassWithWarnings: return "PASS WITH WARNINGS";
    case OverallVerdict::Incomplete: return "INCOMPLETE";
    case OverallVerdict::Fail: return "FAIL";
  }
  return "?";
}
const char* toString(RiskLevel r) {
  switch (r) {
    case RiskLevel::Low: return "LOW";
    case RiskLevel::Moderate: return "MODERATE";
    case RiskLevel::High: return "HIGH";
    case RiskLevel::Unknown: return "UNKNOWN";
  }
  return "?";
}

namespace {
bool hasTag(const Finding& f, const char* t) { return std::find(f.tags.begin(), f.tags.end(), t) != f.tags.end(); }
std::string fmt(double x, int digits) {
  char b[40];
  std::snprintf(b, sizeof b, "%.*g", digits, x);
  return b;
}
std::string qty(const std::optional<Quantity>& q, int digits = 4) {
  if (!q) return "";
  return fmt(q->value, digits) + (q->unit == "1" ? "" : " " + q->unit);
}
/// Significant digits for the required and attained values of a finding: 4, or as many more
/// (up to 17) as make two different values print differently. At 4 digits a fail just past
/// the limit read "0.055 >= 0.055" beside FAIL (an attained 0.0549999 m rad).
int findingDigits(const Finding& f) {
  int digits = 4;
  if (f.required && f.attained && f.required->value != f.attained->value)
    while (digits < 17 && fmt(f.required->value, digits) == fmt(f.attained->value, digits)) ++digits;
  return digits;
}
std::string findingLine(const Finding& f) {
  return std::string(toString(f.verdict)) + " " + f.ruleId + " (" + f.code + " " + f.clause + ", " + f.subject + "): " + f.message;
}
}  // namespace

OverallVerdict overallVerdictOf(const std::vector<Finding>& findings) {
  bool fail = false, warn = false, manual = false;
  for (const auto& f : findings) {
    fail = fail || f.verdict == Verdict::Fail;
    warn = warn || f.verdict == Verdict::Warn;
    manual = manual || f.verdict == Verdict::Manual;
  }
  // No findings at all: nothing was checked, which is not a pass.
  return fail ? OverallVerdict::Fail
       : manual || findings.empty() ? OverallVerdict::Incomplete
       : warn ? OverallVerdict::PassWithWarnings : OverallVerdict::Pass;
}

RiskLevel riskLevelOf(const std::vector<Finding>& findings) {
  bool fail = false, warn = false, manual = false, pass = false;
  for (const auto& f : findings) {
    if (!hasTag(f, "cargo_shift")) continue;
    fail = fail || f.verdict == Verdict::Fail;
    warn = warn || f.verdict == Verdict::Warn;
    manual = manual || f.verdict == Verdict::Manual;
    pass = pass || f.verdict == Verdict::Pass;
  }
  return fail ? RiskLevel::High : warn ? RiskLevel::Moderate : (manual || !pass) ? RiskLevel::Unknown : RiskLevel::Low;
}

void summarise(Report& report, const Catalogue& catalogue, std::vector<Finding> findings,
               const std::vector<std::string>& rulesetIds) {
  report.rulesets.clear();
  report.rulesets.push_back({"facts", "bulkshift", "1", "-", catalogue.factsHash(), {{"facts.json", catalogue.factsHash()}}});
  auto used = [&](const std::string& id) {
    return rulesetIds.empty() || std::find(rulesetIds.begin(), rulesetIds.end(), id) != rulesetIds.end();
  };
  for (const auto& rs : catalogue.rulesets())
    if (used(rs.id)) report.rulesets.push_back({rs.id, rs.code, rs.edition, rs.amendment, rs.hash, rs.files});
  report.findings = std::move(findings);

  report.overall = overallVerdictOf(report.findings);

  // Cargo-shift risk from the findings tagged cargo_shift.
  bool sManual = false;
  report.riskReasons.clear();
  for (const auto& f : report.findings) {
    if (!hasTag(f, "cargo_shift")) continue;
    sManual = sManual || f.verdict == Verdict::Manual;
    if (f.verdict == Verdict::Fail || f.verdict == Verdict::Warn || f.verdict == Verdict::Manual)
      report.riskReasons.push_back(findingLine(f));
  }
  report.risk = riskLevelOf(report.findings);
  if (report.risk == RiskLevel::Low) report.riskReasons.push_back("Every applicable cargo-shift check passed.");
  if (report.risk == RiskLevel::Unknown && !sManual)
    report.riskReasons.push_back("No cargo-shift check applied to this condition.");

  report.recommendations.clear();
  for (const auto& f : report.findings)
    if ((f.verdict == Verdict::Fail || f.verdict == Verdict::Warn || f.verdict == Verdict::Manual) && !f.recommendation.empty() &&
        std::find(report.recommendations.begin(), report.recommendations.end(), f.recommendation) == report.recommendations.end())
      report.recommendations.push_back(f.recommendation);

  report.notChecked.clear();
  for (const auto& rs : catalogue.rulesets()) {
    if (!used(rs.id)) continue;
    for (const auto& c : rs.controls)
      if (c.status != ControlStatus::Automated) report.notChecked.push_back({rs.id, c.clause, c.title, toString(c.status), c.notes});
  }
  for (const auto& f : report.findings)
    if (f.verdict == Verdict::Manual)
      report.notChecked.push_back({f.rulesetId, f.clause, f.title + " (" + f.subject + ")",
                                   f.missing.empty() ? "manual check" : "fact missing", f.message});
}

// ---- JSON -----------------------------------------------------------------------------
namespace {
json qjson(const std::optional<Quantity>& q) {
  if (!q) return nullptr;
  return json{{"value", q->value}, {"unit", q->unit}};
}
json tableJson(const ReportTable& t) { return json{{"title", t.title}, {"columns", t.columns}, {"rows", t.rows}}; }
json figureJson(const Figure& f) { return json{{"title", f.title}, {"caption", f.caption}, {"svg", f.svg}}; }
}  // namespace

std::string renderJson(const Report& r) {
  json j;
  j["schema_version"] = 1;
  j["header"] = {{"title", r.header.title},       {"ship", r.header.ship},          {"condition", r.header.condition},
                 {"date", r.header.date},         {"tool_version", r.header.toolVersion},
                 {"input_file", r.header.inputFile}, {"input_hash", r.header.inputHash}, {"seeds", r.header.seeds}};
  j["rulesets"] = json::array();
  for (const auto& rs : r.rulesets) {
    json files = json::array();
    for (const auto& f : rs.files) files.push_back({{"path", f.path}, {"hash", f.hash}});
    j["rulesets"].push_back({{"id", rs.id}, {"code", rs.code}, {"edition", rs.edition}, {"amendment", rs.amendment},
                             {"hash", rs.hash}, {"files", files}});
  }
  j["overall_verdict"] = toString(r.overall);
  j["risk"] = {{"level", toString(r.risk)}, {"reasons", r.riskReasons}};
  j["findings"] = json::array();
  for (const auto& f : r.findings)
    j["findings"].push_back({{"rule_id", f.ruleId},         {"ruleset_id", f.rulesetId}, {"title", f.title},
                             {"code", f.code},              {"edition", f.edition},      {"amendment", f.amendment},
                             {"clause", f.clause},          {"subject", f.subject},      {"kind", f.kind},
                             {"verdict", toString(f.verdict)}, {"severity", f.severity}, {"op", f.op},
                             {"required", qjson(f.required)}, {"attained", qjson(f.attained)}, {"margin", qjson(f.margin)},
                             {"message", f.message},        {"recommendation", f.recommendation},
                             {"confidence", f.confidence},  {"to_verify", f.toVerify},   {"confidence_note", f.confidenceNote},
                             {"missing", f.missing},        {"provenance", f.provenance}, {"tags", f.tags}});
  j["recommendations"] = r.recommendations;
  j["not_checked"] = json::array();
  for (const auto& n : r.notChecked)
    j["not_checked"].push_back({{"ruleset_id", n.rulesetId}, {"clause", n.clause}, {"title", n.title}, {"status", n.status},
                                {"notes", n.notes}});
  j["sections"] = json::array();
  for (const auto& s : r.sections) {
    json t = json::array(), fg = json::array();
    for (const auto& x : s.tables) t.push_back(tableJson(x));
    for (const auto& x : s.figures) fg.push_back(figureJson(x));
    j["sections"].push_back({{"title", s.title}, {"paragraphs", s.paragraphs}, {"tables", t}, {"figures", fg}});
  }
  return j.dump(2) + "\n";
}

namespace {
// Strict readers for reportFromJson: a wrong type names the pointer.
struct In {
  Problems& pr;
  std::string s(const json& o, const std::string& p, const char* k) {
    auto it = o.find(k);
    if (it == o.end() || !it->is_string()) {
      pr.add("", p + "/" + k, it == o.end() ? "missing; expected a string" : "is " + detail::typeName(*it) + "; expected a string");
      return {};
    }
    return it->get<std::string>();
  }
  std::vector<std::string> sl(const json& o, const std::string& p, const char* k) {
    std::vector<std::string> v;
    auto it = o.find(k);
    if (it == o.end() || !it->is_array()) {
      pr.add("", p + "/" + k, "missing or not an array of strings");
      return v;
    }
    for (std::size_t i = 0; i < it->size(); ++i) {
      if (!(*it)[i].is_string()) pr.add("", p + "/" + k + "/" + std::to_string(i), "expected a string");
      else v.push_back((*it)[i].get<std::string>());
    }
    return v;
  }
  const json& arr(const json& o, const std::string& p, const char* k) {
    static const json empty = json::array();
    auto it = o.find(k);
    if (it == o.end() || !it->is_array()) {
      pr.add("", p + "/" + k, "missing or not an array");
      return empty;
    }
    return *it;
  }
  std::optional<Quantity> q(const json& o, const std::string& p, const char* k) {
    auto it = o.find(k);
    if (it == o.end()) {
      pr.add("", p + "/" + k, "missing; expected {value, unit} or null");
      return std::nullopt;
    }
    if (it->is_null()) return std::nullopt;
    if (!it->is_object() || !it->contains("value") || !(*it)["value"].is_number()) {
      pr.add("", p + "/" + k, "expected {\"value\": number, \"unit\": string} or null");
      return std::nullopt;
    }
    return Quantity{(*it)["value"].get<double>(), s(*it, p + "/" + k, "unit")};
  }
};
}  // namespace

Report reportFromJson(const std::string& text) {
  Problems pr;
  const json j = detail::parseJson(text, "report.json", pr);
  if (j.is_discarded() || !j.is_object()) {
    if (pr.empty()) pr.add("report.json", "", "expected an object");
    throw CatalogueError(pr);
  }
  In in{pr};
  Report r;
  if (!j.contains("header") || !j["header"].is_object()) pr.add("", "/header", "missing or not an object");
  else {
    const json& h = j["header"];
    r.header.title = in.s(h, "/header", "title");
    r.header.ship = in.s(h, "/header", "ship");
    r.header.condition = in.s(h, "/header", "condition");
    r.header.date = in.s(h, "/header", "date");
    r.header.toolVersion = in.s(h, "/header", "tool_version");
    r.header.inputFile = in.s(h, "/header", "input_file");
    r.header.inputHash = in.s(h, "/header", "input_hash");
    if (h.contains("seeds") && h["seeds"].is_array()) {
      for (const auto& x : h["seeds"]) {
        if (x.is_number_unsigned()) r.header.seeds.push_back(x.get<std::uint64_t>());
        else pr.add("", "/header/seeds", "expected unsigned integers");
      }
    }
  }
  const auto& rsa = in.arr(j, "", "rulesets");
  for (std::size_t i = 0; i < rsa.size(); ++i) {
    const std::string p = "/rulesets/" + std::to_string(i);
    RulesetRef x{in.s(rsa[i], p, "id"), in.s(rsa[i], p, "code"), in.s(rsa[i], p, "edition"), in.s(rsa[i], p, "amendment"),
                 in.s(rsa[i], p, "hash"), {}};
    const auto& fa = in.arr(rsa[i], p, "files");
    for (std::size_t k = 0; k < fa.size(); ++k)
      x.files.push_back({in.s(fa[k], p + "/files/" + std::to_string(k), "path"), in.s(fa[k], p + "/files/" + std::to_string(k), "hash")});
    r.rulesets.push_back(std::move(x));
  }
  const std::string ov = in.s(j, "", "overall_verdict");
  bool okv = false;
  for (auto v : {OverallVerdict::Pass, OverallVerdict::PassWithWarnings, OverallVerdict::Incomplete, OverallVerdict::Fail})
    if (ov == toString(v)) r.overall = v, okv = true;
  if (!okv) pr.add("", "/overall_verdict", "is \"" + ov + "\"; expected PASS, PASS WITH WARNINGS, INCOMPLETE or FAIL");
  bool okr = false;
  if (!j.contains("risk") || !j["risk"].is_object()) pr.add("", "/risk", "missing or not an object");
  else {
    const std::string lv = in.s(j["risk"], "/risk", "level");
    for (auto v : {RiskLevel::Low, RiskLevel::Moderate, RiskLevel::High, RiskLevel::Unknown})
      if (lv == toString(v)) r.risk = v, okr = true;
    if (!okr) pr.add("", "/risk/level", "is \"" + lv + "\"; expected LOW, MODERATE, HIGH or UNKNOWN");
    r.riskReasons = in.sl(j["risk"], "/risk", "reasons");
  }
  const auto& fa = in.arr(j, "", "findings");
  for (std::size_t i = 0; i < fa.size(); ++i) {
    const json& o = fa[i];
    const std::string p = "/findings/" + std::to_string(i);
    Finding f;
    f.ruleId = in.s(o, p, "rule_id");
    f.rulesetId = in.s(o, p, "ruleset_id");
    f.title = in.s(o, p, "title");
    f.code = in.s(o, p, "code");
    f.edition = in.s(o, p, "edition");
    f.amendment = in.s(o, p, "amendment");
    f.clause = in.s(o, p, "clause");
    f.subject = in.s(o, p, "subject");
    f.kind = in.s(o, p, "kind");
    const std::string v = in.s(o, p, "verdict");
    if (auto vv = verdictFromString(v)) f.verdict = *vv;
    else pr.add("", p + "/verdict", "is \"" + v + "\"; expected PASS, FAIL, WARN, N/A or MANUAL");
    f.severity = in.s(o, p, "severity");
    f.op = in.s(o, p, "op");
    f.required = in.q(o, p, "required");
    f.attained = in.q(o, p, "attained");
    f.margin = in.q(o, p, "margin");
    f.message = in.s(o, p, "message");
    f.recommendation = in.s(o, p, "recommendation");
    f.confidence = in.s(o, p, "confidence");
    if (!o.contains("to_verify") || !o["to_verify"].is_boolean()) pr.add("", p + "/to_verify", "missing or not a boolean");
    else f.toVerify = o["to_verify"].get<bool>();
    f.confidenceNote = in.s(o, p, "confidence_note");
    f.missing = in.sl(o, p, "missing");
    f.provenance = in.sl(o, p, "provenance");
    f.tags = in.sl(o, p, "tags");
    r.findings.push_back(std::move(f));
  }
  // The verdict and the risk are the findings' (summarise()): a stored banner that disagrees
  // with its own rows (a hand-edited or stale file) is refused, not shown above them.
  if (okv && r.overall != overallVerdictOf(r.findings))
    pr.add("", "/overall_verdict",
           std::string("is \"") + toString(r.overall) + "\", but the findings give \"" + toString(overallVerdictOf(r.findings)) + "\"");
  if (okr && r.risk != riskLevelOf(r.findings))
    pr.add("", "/risk/level",
           std::string("is \"") + toString(r.risk) + "\", but the cargo-shift findings give \"" + toString(riskLevelOf(r.findings)) + "\"");
  r.recommendations = in.sl(j, "", "recommendations");
  const auto& na = in.arr(j, "", "not_checked");
  for (std::size_t i = 0; i < na.size(); ++i) {
    const std::string p = "/not_checked/" + std::to_string(i);
    r.notChecked.push_back({in.s(na[i], p, "ruleset_id"), in.s(na[i], p, "clause"), in.s(na[i], p, "title"),
                            in.s(na[i], p, "status"), in.s(na[i], p, "notes")});
  }
  const auto& sa = in.arr(j, "", "sections");
  for (std::size_t i = 0; i < sa.size(); ++i) {
    const std::string p = "/sections/" + std::to_string(i);
    ReportSection s;
    s.title = in.s(sa[i], p, "title");
    s.paragraphs = in.sl(sa[i], p, "paragraphs");
    const auto& ta = in.arr(sa[i], p, "tables");
    for (std::size_t k = 0; k < ta.size(); ++k) {
      const std::string tp = p + "/tables/" + std::to_string(k);
      ReportTable t;
      t.title = in.s(ta[k], tp, "title");
      t.columns = in.sl(ta[k], tp, "columns");
      const auto& rows = in.arr(ta[k], tp, "rows");
      for (std::size_t m = 0; m < rows.size(); ++m) {
        std::vector<std::string> row;
        if (!rows[m].is_array()) pr.add("", tp + "/rows/" + std::to_string(m), "expected an array of strings");
        else {
          for (const auto& c : rows[m]) {
            if (c.is_string()) row.push_back(c.get<std::string>());
            else pr.add("", tp + "/rows/" + std::to_string(m), "expected strings");
          }
        }
        t.rows.push_back(std::move(row));
      }
      s.tables.push_back(std::move(t));
    }
    const auto& fg = in.arr(sa[i], p, "figures");
    for (std::size_t k = 0; k < fg.size(); ++k) {
      const std::string fp = p + "/figures/" + std::to_string(k);
      s.figures.push_back({in.s(fg[k], fp, "title"), in.s(fg[k], fp, "caption"), in.s(fg[k], fp, "svg")});
    }
    r.sections.push_back(std::move(s));
  }
  if (!pr.empty()) {
    for (auto& p : pr.items)
      if (p.file.empty()) p.file = "report.json";
    throw CatalogueError(pr);
  }
  return r;
}

// ---- HTML -----------------------------------------------------------------------------
std::string htmlEscape(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&#39;"; break;
      default: o += c;
    }
  }
  return o;
}

namespace {
// Inline SVG is kept only if it can reach nothing outside the file and run nothing: the
// SVG namespace declaration (optional in HTML5) is removed, and then any URL, link, script,
// event handler, external image or entity rejects the figure.
std::optional<std::string> safeSvg(std::string svg) {
  const std::string ns = " xmlns=\"http://www.w3.org/2000/svg\"";
  for (std::size_t p; (p = svg.find(ns)) != std::string::npos;) svg.erase(p, ns.size());
  std::string low = svg;
  std::transform(low.begin(), low.end(), low.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const std::size_t first = low.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || low.compare(first, 4, "<svg") != 0) return std::nullopt;
  const std::size_t last = low.find_last_not_of(" \t\r\n");
  if (last < 5 || low.compare(last - 5, 6, "</svg>") != 0) return std::nullopt;
  for (const char* bad : {"<script", "javascript:", "href", "url(", "http", "//", "<foreignobject", "@import", "<!",
                          "<image", "<img", "<use", "src=", "<style", "<iframe", "<object", "<embed", "<?", "data:"})
    if (low.find(bad) != std::string::npos) return std::nullopt;
  // Inside each tag, an event handler or a source after any separator a browser accepts
  // before an attribute (space, '/', a closing quote: `<svg/onload=`, `x="1"onclick=`).
  static const std::regex attribute(R"((^|[^a-z0-9_:-])(on[a-z]+|src)\s*=)");
  for (std::size_t open = low.find('<'); open != std::string::npos; open = low.find('<', open + 1)) {
    const std::size_t close = low.find('>', open);
    const std::string tag = low.substr(open + 1, close == std::string::npos ? std::string::npos : close - open - 1);
    if (std::regex_search(tag, attribute)) return std::nullopt;
  }
  return svg;
}

const char* kCss = R"(body{font-family:sans-serif;font-size:14px;color:#222;margin:24px;max-width:1200px}
h1{font-size:22px;margin-bottom:4px}h2{font-size:18px;border-bottom:1px solid #ccc;padding-bottom:2px;margin-top:28px}
table{border-collapse:collapse;margin:8px 0}th,td{border:1px solid #ccc;padding:3px 7px;text-align:left;vertical-align:top}
th{background:#f0f0f0}td.num{text-align:right;white-space:nowrap}
.v{font-weight:bold;white-space:nowrap}.v-PASS{color:#17692c}.v-FAIL{color:#b00020}.v-WARN{color:#a05a00}
.v-MANUAL{color:#3949ab}.v-NA{color:#777}.verify{color:#a05a00;font-weight:bold}
.banner{font-size:18px;padding:8px 12px;border:2px solid #888;display:inline-block;margin:4px 0}
.b-FAIL,.r-HIGH{border-color:#b00020}.b-PASS,.r-LOW{border-color:#17692c}.r-MODERATE,.b-WARN{border-color:#a05a00}
.small{font-size:12px;color:#555}figure{margin:12px 0}figcaption{font-size:12px;color:#555}
@media print{body{margin:0}h2{page-break-after:avoid}table{page-break-inside:auto}})";

void table(std::ostringstream& o, const ReportTable& t) {
  if (!t.title.empty()) o << "<h3>" << htmlEscape(t.title) << "</h3>\n";
  o << "<table><tr>";
  for (const auto& c : t.columns) o << "<th>" << htmlEscape(c) << "</th>";
  o << "</tr>\n";
  for (const auto& row : t.rows) {
    o << "<tr>";
    for (const auto& c : row) o << "<td>" << htmlEscape(c) << "</td>";
    o << "</tr>\n";
  }
  o << "</table>\n";
}
void figure(std::ostringstream& o, const Figure& f) {
  o << "<figure>";
  if (!f.title.empty()) o << "<h3>" << htmlEscape(f.title) << "</h3>";
  if (auto svg = safeSvg(f.svg)) o << "\n" << *svg << "\n";
  else o << "<p class=\"small\">[figure omitted: its SVG refers to something outside this file or carries a script]</p>";
  if (!f.caption.empty()) o << "<figcaption>" << htmlEscape(f.caption) << "</figcaption>";
  o << "</figure>\n";
}
std::string vclass(Verdict v) { return v == Verdict::NotApplicable ? "NA" : toString(v); }
}  // namespace

std::string renderHtml(const Report& r) {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << htmlEscape(r.header.title)
    << (r.header.ship.empty() ? "" : " - " + htmlEscape(r.header.ship)) << "</title>\n";
  o << "<meta name=\"generator\" content=\"bulkshift " << htmlEscape(r.header.toolVersion) << "\">\n";
  std::string rs;
  for (const auto& x : r.rulesets) rs += (rs.empty() ? "" : "; ") + x.id + " " + x.hash;
  o << "<meta name=\"bulkshift-rulesets\" content=\"" << htmlEscape(rs) << "\">\n";
  o << "<meta name=\"bulkshift-input\" content=\"" << htmlEscape(r.header.inputFile + " " + r.header.inputHash) << "\">\n";
  o << "<style>\n" << kCss << "\n</style>\n</head>\n<body>\n";
  o << "<h1>" << htmlEscape(r.header.title) << "</h1>\n<table>\n";
  auto hrow = [&](const char* k, const std::string& v) {
    if (!v.empty()) o << "<tr><th>" << k << "</th><td>" << htmlEscape(v) << "</td></tr>\n";
  };
  hrow("Ship", r.header.ship);
  hrow("Condition", r.header.condition);
  hrow("Date", r.header.date);
  hrow("Tool version", r.header.toolVersion);
  hrow("Input", r.header.inputFile + (r.header.inputHash.empty() ? "" : " (hash " + r.header.inputHash + ")"));
  std::string seeds;
  for (auto s : r.header.seeds) seeds += (seeds.empty() ? "" : ", ") + std::to_string(s);
  hrow("Seeds", seeds);
  std::string eds;
  for (const auto& x : r.rulesets)
    if (x.id != "facts") eds += (eds.empty() ? "" : "; ") + x.code + " " + x.edition + " (" + x.amendment + ")";
  hrow("Rule sets", eds);
  o << "</table>\n";

  o << "<h2>Verdict</h2>\n<div class=\"banner b-" << (r.overall == OverallVerdict::Fail ? "FAIL" : r.overall == OverallVerdict::Pass ? "PASS" : "WARN")
    << "\">Overall: <b>" << toString(r.overall) << "</b></div>\n";
  o << "<div class=\"banner r-" << toString(r.risk) << "\">Cargo-shift risk: <b>" << toString(r.risk) << "</b></div>\n<ul>\n";
  for (const auto& x : r.riskReasons) o << "<li>" << htmlEscape(x) << "</li>\n";
  o << "</ul>\n";
  std::size_t nVerify = 0;
  for (const auto& f : r.findings) nVerify += f.toVerify && f.verdict != Verdict::NotApplicable;
  if (nVerify)
    o << "<p><span class=\"verify\">To verify:</span> " << nVerify
      << " finding(s) rest on a clause or limit that was recalled or is doubtful in this tool's reference; check them against the official text.</p>\n";

  if (!r.recommendations.empty()) {
    o << "<h2>Recommendations</h2>\n<ul>\n";
    for (const auto& x : r.recommendations) o << "<li>" << htmlEscape(x) << "</li>\n";
    o << "</ul>\n";
  }

  for (const auto& s : r.sections) {
    o << "<h2>" << htmlEscape(s.title) << "</h2>\n";
    for (const auto& p : s.paragraphs) o << "<p>" << htmlEscape(p) << "</p>\n";
    for (const auto& t : s.tables) table(o, t);
    for (const auto& f : s.figures) figure(o, f);
  }

  o << "<h2>Findings</h2>\n<table>\n<tr><th>Rule</th><th>Code, clause</th><th>Subject</th><th>Required</th><th>Attained</th>"
       "<th>Margin</th><th>Verdict</th><th>Confidence</th><th>Message</th></tr>\n";
  for (const auto& f : r.findings) {
    o << "<tr><td>" << htmlEscape(f.ruleId) << "<br><span class=\"small\">" << htmlEscape(f.title)
      << (f.kind == "tool" ? " (bulkshift criterion)" : "") << "</span></td><td>" << htmlEscape(f.code + " " + f.edition)
      << "<br>" << htmlEscape(f.clause) << "</td><td>" << htmlEscape(f.subject) << "</td><td class=\"num\">"
      << htmlEscape((f.required ? f.op + " " : "") + qty(f.required, findingDigits(f))) << "</td><td class=\"num\">"
      << htmlEscape(qty(f.attained, findingDigits(f)))
      << "</td><td class=\"num\">" << htmlEscape(qty(f.margin)) << "</td><td class=\"v v-" << vclass(f.verdict) << "\">"
      << htmlEscape(toString(f.verdict)) << "</td><td>" << htmlEscape(f.confidence)
      << (f.toVerify ? "<br><span class=\"verify\">to verify</span>" : "") << "</td><td>" << htmlEscape(f.message);
    if (f.toVerify && !f.confidenceNote.empty()) o << "<br><span class=\"small\">To verify: " << htmlEscape(f.confidenceNote) << "</span>";
    o << "</td></tr>\n";
  }
  o << "</table>\n";

  o << "<h2>Not checked</h2>\n";
  if (r.notChecked.empty()) o << "<p>Every clause of the rule sets used is automated.</p>\n";
  else {
    o << "<table>\n<tr><th>Rule set</th><th>Clause</th><th>Title</th><th>Status</th><th>Notes</th></tr>\n";
    for (const auto& n : r.notChecked)
      o << "<tr><td>" << htmlEscape(n.rulesetId) << "</td><td>" << htmlEscape(n.clause) << "</td><td>" << htmlEscape(n.title)
        << "</td><td>" << htmlEscape(n.status) << "</td><td>" << htmlEscape(n.notes) << "</td></tr>\n";
    o << "</table>\n";
  }

  o << "<h2>Rule sets and content hashes</h2>\n<table>\n<tr><th>Rule set</th><th>Code</th><th>Edition</th><th>Amendment</th>"
       "<th>Hash (FNV-1a 64)</th><th>Files</th></tr>\n";
  for (const auto& x : r.rulesets)
    o << "<tr><td>" << htmlEscape(x.id) << "</td><td>" << htmlEscape(x.code) << "</td><td>" << htmlEscape(x.edition) << "</td><td>"
      << htmlEscape(x.amendment) << "</td><td>" << htmlEscape(x.hash) << "</td><td class=\"num\">" << x.files.size() << "</td></tr>\n";
  o << "</table>\n<p class=\"small\">This report is an aid to the master's and the surveyor's judgement, not an approval. "
       "Criteria marked as bulkshift criteria are this tool's own and are not regulations.</p>\n</body>\n</html>\n";
  return o.str();
}

}  // namespace bulkshift::rules
