// The report: summary (overall verdict, risk, recommendations, not checked), JSON with every
// finding machine-readable and round-tripping, self-contained HTML with escaped text.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "bulkshift/rules/engine.hpp"
#include "bulkshift/rules/report.hpp"
#include "bulkshift/rules/svg_plot.hpp"
#include "rules_test_util.hpp"

using namespace bulkshift::rules;
using namespace rules_test;

namespace {
// A partly filled hold of a non-cohesive cargo (AoR 33 deg) trimmed to 1.8 m on a 23 m ship:
// IMSBC 5.3.3 fails (limit 1.5 m); the rest passes or does not apply.
FactSheet condition() {
  FactSheet s;
  s.setNumber("ship.length_m", 180, "m");
  s.setNumber("ship.breadth_m", 23, "m");
  s.setNumber("ship.gm0_m", 1.2, "m", Provenance::Computed, "hydrostatics");
  s.setNumber("gz.area_0_30_m_rad", 0.12, "m.rad", Provenance::Computed);
  auto& h = s.hold("hold 3");
  h.facts["cargo.cohesive"] = FactValue{false, "", Provenance::Declared, ""};
  h.facts["cargo.group_a"] = FactValue{false, "", Provenance::Declared, ""};
  h.facts["cargo.group_b"] = FactValue{false, "", Provenance::Declared, ""};
  h.facts["cargo.is_grain"] = FactValue{false, "", Provenance::Declared, ""};
  h.facts["cargo.angle_of_repose_deg"] = FactValue{33.0, "deg", Provenance::Declared, ""};
  h.facts["hold.surface_unevenness_m"] = FactValue{1.8, "m", Provenance::Simulated, "pour"};
  return s;
}
Report report(const std::string& ship = "MV Example") {
  Report r;
  r.header.ship = ship;
  r.header.condition = "Departure, hold 3 partly filled";
  r.header.date = "2026-12-14";
  r.header.toolVersion = "0.1.0";
  r.header.inputFile = "examples/handysize.json";
  r.header.inputHash = "0123456789abcdef";
  r.header.seeds = {1, 2, 18446744073709551615ull};
  bulkshift::rules::svg::LinePlot p;
  p.title = "GZ curve";
  p.xLabel = "heel (deg)";
  p.yLabel = "GZ (m)";
  p.series.push_back({"GZ", {0, 10, 20, 30, 40}, {0, 0.2, 0.45, 0.7, 0.8}});
  p.markers.push_back({30, "30 deg"});
  ReportSection sec;
  sec.title = "Stability summary";
  sec.paragraphs = {"Displacement 30 000 t."};
  sec.tables.push_back({"Holds", {"hold", "fill"}, {{"hold 3", "62 %"}}});
  sec.figures.push_back({"GZ", "righting lever", p.render()});
  r.sections.push_back(sec);
  summarise(r, shipped(), evaluate(shipped(), condition()));
  return r;
}
const Finding* find(const Report& r, const std::string& id) {
  for (const auto& f : r.findings)
    if (f.ruleId == id) return &f;
  return nullptr;
}
}  // namespace

TEST(Report, SummaryVerdictRiskRecommendationsNotChecked) {
  const Report r = report();
  EXPECT_EQ(r.overall, OverallVerdict::Fail);
  EXPECT_EQ(r.risk, RiskLevel::High);
  ASSERT_FALSE(r.riskReasons.empty());
  EXPECT_NE(r.riskReasons.front().find("imsbc.5.3.3.trim_30_35"), std::string::npos);
  ASSERT_FALSE(r.recommendations.empty());
  EXPECT_NE(r.recommendations.front().find("min(B/10, 1.5 m)"), std::string::npos);
  bool manualClause = false, missingFact = false;
  for (const auto& n : r.notChecked) {
    manualClause = manualClause || (n.clause == "4.6" && n.status == "manual");
    missingFact = missingFact || n.status == "fact missing";
  }
  EXPECT_TRUE(manualClause);
  EXPECT_TRUE(missingFact);
  // Rulesets: the facts registry plus every edition, each with its hash and files.
  ASSERT_EQ(r.rulesets.size(), shipped().rulesets().size() + 1);
  EXPECT_EQ(r.rulesets[0].id, "facts");
  for (const auto& rs : r.rulesets) EXPECT_EQ(rs.hash.size(), 16u);
}

TEST(Report, OverallVerdictAndRiskLevels) {
  Report r;
  Finding pass, warn, manual;
  pass.verdict = Verdict::Pass;
  pass.tags = {"cargo_shift"};
  warn.verdict = Verdict::Warn;
  warn.tags = {"cargo_shift"};
  manual.verdict = Verdict::Manual;
  summarise(r, shipped(), {pass});
  EXPECT_EQ(r.overall, OverallVerdict::Pass);
  EXPECT_EQ(r.risk, RiskLevel::Low);
  summarise(r, shipped(), {pass, warn});
  EXPECT_EQ(r.overall, OverallVerdict::PassWithWarnings);
  EXPECT_EQ(r.risk, RiskLevel::Moderate);
  summarise(r, shipped(), {pass, warn, manual});
  EXPECT_EQ(r.overall, OverallVerdict::Incomplete);
  summarise(r, shipped(), {manual});
  EXPECT_EQ(r.risk, RiskLevel::Unknown);
  // No findings: nothing was checked (before 2026-12-24 that read PASS).
  summarise(r, shipped(), {});
  EXPECT_EQ(r.overall, OverallVerdict::Incomplete);
  EXPECT_EQ(r.risk, RiskLevel::Unknown);
}

// A stored report whose banner disagrees with its own rows (a hand-edited or stale project
// file) is refused naming the field, rather than shown as PASS above a FAIL row; the report
// as written reads back.
TEST(Report, AStoredVerdictThatDisagreesWithItsFindingsIsRefused) {
  const std::string text = renderJson(report());
  EXPECT_NO_THROW((void)reportFromJson(text));
  auto j = nlohmann::json::parse(text);
  ASSERT_EQ(j["overall_verdict"], "FAIL");
  j["overall_verdict"] = "PASS";
  j["risk"]["level"] = "LOW";
  try {
    (void)reportFromJson(j.dump());
    FAIL() << "accepted";
  } catch (const CatalogueError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("/overall_verdict: is \"PASS\", but the findings give \"FAIL\""), std::string::npos) << m;
    EXPECT_NE(m.find("/risk/level: is \"LOW\", but the cargo-shift findings give \"HIGH\""), std::string::npos) << m;
  }
}

TEST(Report, JsonHasMachineReadableFindingsAndRoundTrips) {
  const Report r = report();
  const std::string text = renderJson(r);
  const auto j = nlohmann::json::parse(text);
  ASSERT_TRUE(j["findings"].is_array());
  ASSERT_EQ(j["findings"].size(), r.findings.size());
  for (const auto& f : j["findings"])
    for (const char* k : {"rule_id", "clause", "verdict", "required", "attained", "margin", "confidence", "to_verify"})
      EXPECT_TRUE(f.contains(k)) << k;
  const Finding* trim = find(r, "imsbc.5.3.3.trim_30_35");
  ASSERT_NE(trim, nullptr);
  bool seen = false;
  for (const auto& f : j["findings"])
    if (f["rule_id"] == "imsbc.5.3.3.trim_30_35") {
      seen = true;
      EXPECT_EQ(f["verdict"], "FAIL");
      EXPECT_EQ(f["required"]["value"], 1.5);
      EXPECT_EQ(f["required"]["unit"], "m");
      EXPECT_EQ(f["attained"]["value"], 1.8);
      EXPECT_TRUE(f["to_verify"].get<bool>());
    }
  EXPECT_TRUE(seen);
  EXPECT_EQ(j["overall_verdict"], "FAIL");
  EXPECT_EQ(j["risk"]["level"], "HIGH");
  // Round trip: parse and render again, byte for byte.
  const Report back = reportFromJson(text);
  EXPECT_EQ(renderJson(back), text);
  EXPECT_EQ(back.header.seeds.back(), 18446744073709551615ull);
  ASSERT_EQ(back.findings.size(), r.findings.size());
  EXPECT_EQ(back.findings[0].margin.has_value(), r.findings[0].margin.has_value());
}

TEST(Report, MalformedJsonNamesThePointer) {
  auto j = nlohmann::json::parse(renderJson(report()));
  j["findings"][2]["verdict"] = "MAYBE";
  j["findings"][3]["required"] = 1.5;
  try {
    reportFromJson(j.dump());
    FAIL() << "accepted";
  } catch (const CatalogueError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("/findings/2/verdict: is \"MAYBE\""), std::string::npos) << m;
    EXPECT_NE(m.find("/findings/3/required: expected {\"value\": number"), std::string::npos) << m;
  }
}

TEST(Report, HtmlIsSelfContained) {
  const std::string html = renderHtml(report());
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  // No reference to anything outside the file (the SVG namespace declaration is dropped: it
  // is optional for inline SVG in HTML5 and is the only "http" an SVG of ours would carry).
  for (const char* bad : {"http", "src=", "url(", "href", "@import", "<script", "<link", "<img", "<iframe", "<object", "//"})
    EXPECT_EQ(html.find(bad), std::string::npos) << bad;
  EXPECT_NE(html.find("<svg"), std::string::npos);  // the figure is inline
  EXPECT_NE(html.find("<style>"), std::string::npos);
  EXPECT_NE(html.find("imsbc.5.3.3.trim_30_35"), std::string::npos);
  EXPECT_NE(html.find("to verify"), std::string::npos);
  EXPECT_NE(html.find("Cargo-shift risk: <b>HIGH</b>"), std::string::npos);
  EXPECT_NE(html.find("Not checked"), std::string::npos);
}

// A value just past its limit prints with the digits that tell it from the limit: at 4
// significant digits an attained 0.0549999 m rad against >= 0.055 read "0.055" beside FAIL.
// Values that differ only past 4 digits get as many as it takes; others keep 4.
TEST(Report, AFailJustPastTheLimitShowsTheDigitsThatSeparateThem) {
  Report r = report();
  Finding* f = nullptr;
  for (auto& g : r.findings)
    if (g.required && g.attained && !f) f = &g;
  ASSERT_NE(f, nullptr);
  f->required = Quantity{0.055, "m rad"};
  f->attained = Quantity{0.0549999, "m rad"};
  f->op = ">=";
  std::string html = renderHtml(r);
  EXPECT_NE(html.find("&gt;= 0.055 m rad</td><td class=\"num\">0.0549999 m rad</td>"), std::string::npos);
  f->attained = Quantity{0.0712345, "m rad"};
  html = renderHtml(r);
  EXPECT_NE(html.find("&gt;= 0.055 m rad</td><td class=\"num\">0.07123 m rad</td>"), std::string::npos);
}

// Evaluating a named rule set evaluates it alone; a name the catalogue lacks is refused with
// the names it has (it used to select nothing: a report with no findings from that code).
TEST(Report, EvaluatingAnUnknownRuleSetIsRefused) {
  const auto only = evaluate(shipped(), condition(), {"is-code/2008"});
  ASSERT_FALSE(only.empty());
  for (const auto& f : only) EXPECT_EQ(f.code, "IS Code") << f.ruleId;
  try {
    (void)evaluate(shipped(), condition(), {"is-code/2008", "imsbc/2009"});
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no rule set 'imsbc/2009' in the catalogue (it has: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("imsbc/2008-amdt-07-23"), std::string::npos) << e.what();
  }
}

TEST(Report, HtmlEscapesHostileText) {
  Report r = report("<script>alert('x')</script> & \"Ship\"");
  r.sections[0].paragraphs.push_back("<img src=x onerror=alert(1)>");
  r.sections[0].tables[0].rows.push_back({"<b>bold</b>", "a&b"});
  r.findings[0].message = "</td><script>";
  const std::string html = renderHtml(r);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_EQ(html.find("<b>bold"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt; &amp; &quot;Ship&quot;"), std::string::npos);
  EXPECT_NE(html.find("&lt;img src=x onerror=alert(1)&gt;"), std::string::npos);
  EXPECT_NE(html.find("a&amp;b"), std::string::npos);
}

TEST(Report, HostileSvgIsReplacedByANote) {
  for (const char* svg : {"<svg><script>alert(1)</script></svg>", "<svg><image href=\"http://x/y.png\"/></svg>",
                          "<svg><rect onload=\"alert(1)\"/></svg>", "<svg><rect style=\"fill:url(#a)\"/></svg>",
                          "<svg><foreignObject></foreignObject></svg>", "not svg at all", "<svg><use xlink:href=\"a.svg#b\"/></svg>",
                          // A handler or a source after a '/' or a closing quote, not a space (a
                          // browser runs both; the filter let them through before 2026-12-24).
                          "<svg/onload=alert(1)></svg>", "<svg><rect x=\"1\"onclick=\"alert(1)\"/></svg>",
                          "<svg><img src = \"a.png\"/></svg>", "<svg><rect/src\t=\"a.png\"/></svg>"}) {
    Report r = report();
    r.sections[0].figures[0].svg = svg;
    const std::string html = renderHtml(r);
    EXPECT_NE(html.find("[figure omitted"), std::string::npos) << svg;
    for (const char* bad : {"http", "<script", "onload", "onclick", "url(", "href", "foreignObject", "a.png"})
      EXPECT_EQ(html.find(bad), std::string::npos) << svg << " leaks " << bad;
  }
  // Text that only looks like a handler, outside any tag, is kept: our plots write labels
  // such as "onset = 36.5 deg" and "src" in prose.
  Report r = report();
  r.sections[0].figures[0].svg = "<svg><text x=\"1\" y=\"2\">flow onset = 36.5 deg; src = the run</text></svg>";
  const std::string html = renderHtml(r);
  EXPECT_EQ(html.find("[figure omitted"), std::string::npos);
  EXPECT_NE(html.find("flow onset = 36.5 deg"), std::string::npos);
}
