// bulkshift assess: assess a loading condition (assess::runAssessment) against the rule
// catalogue and write the report. With no condition it assesses the shipped default
// example. Exit 0 when the assessment has no FAIL (PASS, PASS WITH WARNINGS or INCOMPLETE),
// 3 when it finished with a FAIL, 2 bad input or usage (also --format pdf in a build without
// Qt), 1 a failed run, 130 cancelled. --format pdf writes report.pdf through gui/pdf
// (bulkshift_pdf) when the build has it (BULKSHIFT_PDF).
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "bulkshift/assess/assessment.hpp"
#include "bulkshift/assess/condition.hpp"
#include "bulkshift/rules/catalogue.hpp"
#ifdef BULKSHIFT_HAVE_PDF
#include "bulkshift/pdf/report_pdf.hpp"
#endif
#include "cli_util.hpp"
#include "commands.hpp"
#include "signals.hpp"
#include "terminal_progress.hpp"

namespace bulkshift::cli {

namespace fs = std::filesystem;

void defineAssess(CommandOptions& opts) {
  opts.visible.add_options()
      ("out", po::value<std::string>()->value_name("DIR")->default_value("out/assess"), "output folder (created if missing)")
      ("format", po::value<std::string>()->value_name("LIST")->default_value("html,json"),
       "report formats, comma separated: html, json, pdf (pdf needs the Qt build)")
      ("simulate", po::value<std::string>()->value_name("MODE"),
       "none|tilt|roll|all (default: the condition's /simulations/mode, else none)")
      ("threads", po::value<int>()->value_name("N"), "threads for the simulations' DEM")
      ("set", po::value<std::vector<std::string>>()->value_name("POINTER=VALUE")->composing(),
       "edit the condition before it is read, e.g. --set /loading/masses/0/kg_m=9.5 (repeatable)");
  opts.hidden.add_options()("condition", po::value<std::string>(), "loading condition file");
  opts.positional.add("condition", 1);
}

namespace {

/// The shipped default condition: $BULKSHIFT_SOURCE_DIR/examples/conditions/default.json,
/// else next to the rule catalogue compiled into the build (<source>/rules/catalogue).
std::string defaultCondition() {
  if (const char* s = std::getenv("BULKSHIFT_SOURCE_DIR"); s != nullptr && *s != '\0') {
    const fs::path p = fs::path(s) / "examples" / "conditions" / "default.json";
    if (fs::exists(p)) return p.string();
  }
  const fs::path cat = rules::Catalogue::defaultRoot();
  if (!cat.empty()) {
    const fs::path p = cat.parent_path().parent_path() / "examples" / "conditions" / "default.json";
    if (fs::exists(p)) return p.lexically_normal().string();
  }
  throw UsageError("no CONDITION.json given and the shipped default (examples/conditions/default.json) was not found; "
                   "set BULKSHIFT_SOURCE_DIR to the source tree");
}

std::string q(const std::optional<rules::Quantity>& x) {
  if (!x) return "-";
  char b[64];
  std::snprintf(b, sizeof b, "%.4g %s", x->value + 0.0, x->unit == "1" ? "" : x->unit.c_str());
  return b;
}

}  // namespace

int runAssess(const po::variables_map& vm) {
  assess::AssessmentRequest req;
  const std::string path = vm.count("condition") ? vm["condition"].as<std::string>() : defaultCondition();
  std::vector<std::string> sets;
  if (vm.count("set")) sets = vm["set"].as<std::vector<std::string>>();
  req.outDir = vm["out"].as<std::string>();
  if (req.outDir.empty()) throw UsageError("--out: expected a folder name, got \"\"");
  std::error_code ec;
  if (fs::exists(req.outDir, ec) && !fs::is_directory(req.outDir, ec))
    throw UsageError("--out: expected a folder, got the file \"" + req.outDir + "\"");
  req.formats.clear();
  {
    std::stringstream ss(vm["format"].as<std::string>());
    std::string item;
    while (std::getline(ss, item, ',')) {
      if (item == "html") req.formats.push_back(assess::ReportFormat::Html);
      else if (item == "json") req.formats.push_back(assess::ReportFormat::Json);
      else if (item == "pdf") req.formats.push_back(assess::ReportFormat::Pdf);
      else throw UsageError("--format: expected a comma-separated list of html, json, pdf, got \"" + item + "\"");
    }
    if (req.formats.empty()) throw UsageError("--format: expected at least one of html, json, pdf");
  }
  // PDF is rendered here, through Qt (gui/pdf), from the report the service returns; the
  // service itself writes HTML and JSON only.
  bool wantPdf = false;
  for (const auto f : req.formats) wantPdf = wantPdf || f == assess::ReportFormat::Pdf;
#ifdef BULKSHIFT_HAVE_PDF
  std::erase(req.formats, assess::ReportFormat::Pdf);
  req.callerWritesPdf = wantPdf;
#else
  if (wantPdf)
    throw UsageError("--format pdf: PDF is not available in this build (it is rendered through Qt: configure with "
                     "-DBULKSHIFT_PDF=ON or -DBULKSHIFT_GUI=ON); use --format html,json");
#endif
  if (vm.count("threads")) req.threads = checkInteger("threads", vm["threads"].as<int>(), 1);
  req.toolVersion = BULKSHIFT_VERSION;
  req.condition = assess::loadCondition(path, sets);
  req.simulate = req.condition.simulate.mode;
  if (vm.count("simulate")) {
    const auto m = assess::simulateModeFromString(vm["simulate"].as<std::string>());
    if (!m) throw UsageError("--simulate: expected none, tilt, roll or all, got \"" + vm["simulate"].as<std::string>() + "\"");
    req.simulate = *m;
  }

  assess::CancelToken cancel;
  assess::AssessmentResult r;
  {
    const SignalCancel signals(cancel);
    TerminalProgress progress;
    try {
      r = assess::runAssessment(req, progress, cancel);
    } catch (const assess::Cancelled&) {
      progress.finish();
      std::fprintf(stderr, "bulkshift: cancelled; no report is written\n");
      return kExitCancelled;
    }
    progress.finish();
  }
#ifdef BULKSHIFT_HAVE_PDF
  if (wantPdf) {
    const std::string pdf = (fs::path(req.outDir) / "report.pdf").string();
    fs::create_directories(req.outDir);
    const std::string err = pdf::writeReportPdf(r.report, pdf, std::string("bulkshift ") + BULKSHIFT_VERSION);
    if (!err.empty()) {
      std::fprintf(stderr, "bulkshift: %s\n", err.c_str());
      return kExitRunFailed;
    }
    r.written.push_back(pdf);
  }
#endif
  const auto& rep = r.report;
  const auto& d = r.details;
  std::printf("assess: %s (%s), simulate %s\n", rep.header.condition.c_str(), path.c_str(), assess::toString(req.simulate));
  std::printf("ship: %s, displacement %.1f t, draught %.3f m, KG %.3f m (fluid %.3f), GM0 %.3f m\n", rep.header.ship.c_str(),
              d.displacement / 1000.0, d.draft, d.kgSolid, d.kgFluid, d.gmFluid);
  std::printf("\n%-42s %-10s %-16s %-7s %-16s %-16s %s\n", "rule", "subject", "clause", "verdict", "required", "attained",
              "margin");
  for (const auto& f : rep.findings)
    std::printf("%-42s %-10s %-16s %-7s %-16s %-16s %s%s\n", f.ruleId.c_str(), f.subject.c_str(), f.clause.c_str(),
                rules::toString(f.verdict), q(f.required).c_str(), q(f.attained).c_str(), q(f.margin).c_str(),
                f.toVerify ? "  (to verify)" : "");
  std::printf("\noverall: %s\ncargo-shift risk: %s\n", rules::toString(rep.overall), rules::toString(rep.risk));
  for (const auto& reason : rep.riskReasons) std::printf("  - %s\n", reason.c_str());
  std::printf("not checked: %zu items (see the report)\n", rep.notChecked.size());
  for (const auto& w : r.written) std::printf("wrote %s\n", w.c_str());
  for (const auto& w : r.removed) std::printf("removed %s (an earlier run's; not asked for this time)\n", w.c_str());
  std::fflush(stdout);
  for (const auto& w : d.warnings) std::fprintf(stderr, "bulkshift: warning: %s\n", w.c_str());
  return rep.overall == rules::OverallVerdict::Fail ? 3 : kExitOk;
}

}  // namespace bulkshift::cli
