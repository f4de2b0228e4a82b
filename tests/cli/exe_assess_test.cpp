// `bulkshift assess` run as a subprocess: exit codes 0 / 3 / 2, the JSON findings (rule_id,
// clause, verdict, required, attained), a malformed condition's file and pointer, PDF refused
// with its reason, the HTML without any external resource, the default condition.
#include <gtest/gtest.h>

#include "exe_util.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <map>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

using exe::kExe;
using exe::kSource;
using exe::Outcome;
using exe::slurp;

/// A fresh folder per test (exe_util.hpp).
class Sandbox : public exe::Sandbox {
 public:
  Sandbox() : exe::Sandbox("assess") {}
};

}  // namespace

namespace {
const std::string kDefault = kSource + "/examples/conditions/default.json";
}

TEST(ExeAssess, DefaultConditionPassesOrIsIncompleteExitZero) {
  Sandbox s;
  // No condition: the shipped default (found next to the compiled-in catalogue).
  const Outcome r = s.run({"assess", "--out", "o"});
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("overall: INCOMPLETE"), std::string::npos) << r.out;  // M1-M3 not simulated
  EXPECT_NE(r.out.find("is2008.a2.2.1.area_0_30"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(slurp(s.dir() / "o" / "report.json"));
  ASSERT_TRUE(j.contains("findings"));
  ASSERT_TRUE(j["findings"].is_array());
  ASSERT_GT(j["findings"].size(), 20u);
  bool sawArea = false, sawManual = false;
  for (const auto& f : j["findings"]) {
    for (const char* k : {"rule_id", "clause", "verdict", "required", "attained"}) EXPECT_TRUE(f.contains(k)) << k;
    if (f["rule_id"] == "is2008.a2.2.1.area_0_30") {
      sawArea = true;
      EXPECT_EQ(f["verdict"], "PASS");
      EXPECT_EQ(f["required"]["value"].get<double>(), 0.055);
      EXPECT_GT(f["attained"]["value"].get<double>(), 0.055);
    }
    if (f["rule_id"] == "bulkshift.m1_residual") sawManual = f["verdict"] == "MANUAL";
  }
  EXPECT_TRUE(sawArea);
  EXPECT_TRUE(sawManual);  // not simulated: MANUAL, not silently N/A
  const std::string html = slurp(s.dir() / "o" / "report.html");
  ASSERT_FALSE(html.empty());
  for (const char* bad : {"http:", "https:", "src=", "url(", "@import", "<script", "href", "<link"})
    EXPECT_EQ(html.find(bad), std::string::npos) << bad;
  EXPECT_NE(html.find("<svg"), std::string::npos);  // the GZ plot is inline
  EXPECT_TRUE(fs::exists(s.dir() / "o" / "gz.svg"));
}

TEST(ExeAssess, FailExitsThree) {
  Sandbox s;
  // The other holds' cargo raised to KG 16.5 m: GM0 goes negative, IS Code 2.2.4 fails.
  const Outcome r = s.run({"assess", kDefault, "--out", "o", "--set", "/loading/masses/0/kg_m=16.5"});
  EXPECT_EQ(r.code, 3) << r.err << r.out;
  EXPECT_NE(r.out.find("overall: FAIL"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(s.dir() / "o" / "report.json"));
  bool gmFails = false;
  for (const auto& f : j["findings"])
    if (f["rule_id"] == "is2008.a2.2.4.gm0") gmFails = f["verdict"] == "FAIL";
  EXPECT_TRUE(gmFails);
}

TEST(ExeAssess, MalformedConditionNamesFileAndPointer) {
  Sandbox s;
  nlohmann::json j = nlohmann::json::parse(slurp(kDefault));
  j["ship"]["vessel"] = kSource + "/examples/vessels/handysize-bulk-carrier.json";
  j["holds"][0]["fill"] = {{"mass_t", -5}};
  j["holds"][0]["cargo"]["aor_method"] = "eyeball";
  s.write("bad.json", j.dump());
  const Outcome r = s.run({"assess", "bad.json", "--out", "o"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("bad.json: /holds/0/fill/mass_t: expected a number > 0, got -5"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.json: /holds/0/cargo/aor_method: expected \"tilting_box\", \"shipboard\" or \"simulated\", got \"eyeball\""),
            std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(s.dir() / "o" / "report.json"));
  // Overfilled: the fill's own pointer and the hold's capacity.
  j["holds"][0]["fill"] = {{"mass_t", 50000}};
  j["holds"][0]["cargo"]["aor_method"] = "tilting_box";
  s.write("full.json", j.dump());
  const Outcome f = s.run({"assess", "full.json", "--out", "o"});
  EXPECT_EQ(f.code, 2) << f.err;
  EXPECT_NE(f.err.find("full.json: /holds/0/fill/mass_t: expected at most the hold's volume"), std::string::npos) << f.err;
}

TEST(ExeAssess, UsageErrorsExitTwo) {
  Sandbox s;
#ifdef BULKSHIFT_HAVE_PDF
  // This build renders PDF (gui/pdf): report.pdf is written (exe_report_pdf_test checks it).
  Outcome r = s.run({"assess", kDefault, "--format", "pdf", "--out", "o"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(s.dir() / "o" / "report.pdf"));
#else
  Outcome r = s.run({"assess", kDefault, "--format", "pdf", "--out", "o"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("PDF is not available in this build"), std::string::npos) << r.err;
#endif
  r = s.run({"assess", kDefault, "--format", "docx"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--format: expected a comma-separated list of html, json, pdf, got \"docx\""), std::string::npos) << r.err;
  r = s.run({"assess", kDefault, "--simulate", "everything"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--simulate: expected none, tilt, roll or all"), std::string::npos) << r.err;
  r = s.run({"assess", "missing.json"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("missing.json"), std::string::npos) << r.err;
}

// --format json writes no HTML, and an earlier run's report.html in the same folder (which would
// disagree with this run's report.json) is removed, with a line saying so.
TEST(ExeAssess, JsonOnlyWritesNoHtml) {
  Sandbox s;
  const Outcome first = s.run({"assess", kSource + "/examples/conditions/paper-barge.json", "--out", "o"});
  EXPECT_EQ(first.code, 0) << first.err;
  ASSERT_TRUE(fs::exists(s.dir() / "o" / "report.html"));
  const Outcome r = s.run({"assess", kSource + "/examples/conditions/paper-barge.json", "--out", "o", "--format", "json"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(s.dir() / "o" / "report.json"));
  EXPECT_FALSE(fs::exists(s.dir() / "o" / "report.html"));
  EXPECT_NE(r.out.find("report.html (an earlier run's; not asked for this time)"), std::string::npos) << r.out;
  EXPECT_EQ(first.out.find("removed "), std::string::npos) << first.out;
  // Model scale: the IS Code does not apply (L = 2 m < 24 m).
  const nlohmann::json j = nlohmann::json::parse(slurp(s.dir() / "o" / "report.json"));
  for (const auto& f : j["findings"])
    if (f["rule_id"].get<std::string>().rfind("is2008.", 0) == 0) {
      EXPECT_EQ(f["verdict"], "N/A") << f["rule_id"];
    }
}

// A roll case that prescribes the roll (docs/roll.md, "Prescribed roll") has no hull response:
// the condition's margins cannot come from it. Refused before the roll runs, naming the field
// (after the progress line of the facts stage), with no report written.
TEST(ExeAssess, APrescribedRollCaseIsRefused) {
  Sandbox s;
  nlohmann::json roll = nlohmann::json::parse(slurp(kSource + "/examples/paper-barge/roll.json"));
  roll["vessel"] = kSource + "/examples/paper-barge/vessel.json";
  roll["material"] = kSource + "/examples/materials/default.json";
  roll["cargo"] = {{"mode", "granular"}};
  roll["roll"]["prescribed"] = {{"amplitude_deg", 20}};
  s.write("prescribed.json", roll.dump());
  nlohmann::json cond = nlohmann::json::parse(slurp(kSource + "/examples/conditions/paper-barge.json"));
  cond["ship"]["vessel"] = kSource + "/examples/paper-barge/vessel.json";
  cond["simulations"]["roll_case"] = "prescribed.json";
  s.write("condition.json", cond.dump());
  const Outcome r = s.run({"assess", "condition.json", "--out", "o", "--simulate", "roll"});
  EXPECT_EQ(r.code, 2) << r.err << r.out;
  EXPECT_NE(r.err.find("\nbulkshift: error: condition.json: /simulations/roll_case: expected a coupled roll case, got "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("prescribes the roll (roll.prescribed)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(s.dir() / "o" / "report.json"));
}

TEST(ExeAssess, SimulatedRollReplacesTheManualMargins) {
  Sandbox s;
  // The seed barge's roll case is a frozen block cargo: a fraction of a second.
  const Outcome r = s.run({"assess", kSource + "/examples/conditions/paper-barge.json", "--out", "o", "--simulate", "roll"});
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(s.dir() / "o" / "report.json"));
  std::map<std::string, std::string> v;
  for (const auto& f : j["findings"]) v[f["rule_id"].get<std::string>()] = f["verdict"].get<std::string>();
  EXPECT_EQ(v["bulkshift.m1_residual"], "PASS");
  EXPECT_EQ(v["bulkshift.m2_energy"], "PASS");
  EXPECT_EQ(v["bulkshift.m3_amplitude"], "MANUAL");  // the case does not enable the critical-amplitude search
  EXPECT_TRUE(fs::exists(s.dir() / "o" / "roll" / "result.json"));
}
