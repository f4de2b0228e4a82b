#include "cli_util.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "bulkshift/assess/roll.hpp"
#include "bulkshift/core/checkpoint.hpp"

namespace bulkshift::cli {

namespace {
std::string fmt(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}
}  // namespace

void printDiagnostics(const core::Diagnostics& diag) {
  std::istringstream lines(diag.str());
  std::string line;
  while (std::getline(lines, line)) std::fprintf(stderr, "bulkshift: %s\n", line.c_str());
  std::fflush(stderr);
}

void printError(std::string_view message) {
  std::fprintf(stderr, "bulkshift: error: %.*s\n", static_cast<int>(message.size()), message.data());
  std::fflush(stderr);
}

double checkNumber(std::string_view option, double value, const NumberRule& rule) {
  std::string what;
  bool ok = std::isfinite(value);
  switch (rule.kind) {
    case NumberRule::Kind::Positive:
      what = "a number > 0";
      ok = ok && value > 0.0;
      break;
    case NumberRule::Kind::NonNegative:
      what = "a number >= 0";
      ok = ok && value >= 0.0;
      break;
    case NumberRule::Kind::OpenInterval:
      what = "a number in (" + fmt(rule.lo) + ", " + fmt(rule.hi) + ")";
      ok = ok && value > rule.lo && value < rule.hi;
      break;
    case NumberRule::Kind::HalfOpenInterval:
      what = "a number in (" + fmt(rule.lo) + ", " + fmt(rule.hi) + "]";
      ok = ok && value > rule.lo && value <= rule.hi;
      break;
  }
  if (!ok) throw UsageError("--" + std::string(option) + ": expected " + what + ", got " + fmt(value));
  return value;
}

int checkInteger(std::string_view option, int value, int lo) {
  if (value < lo)
    throw UsageError("--" + std::string(option) + ": expected an integer >= " + std::to_string(lo) + ", got " +
                     std::to_string(value));
  return value;
}

int checkInteger(std::string_view option, int value, int lo, int hi) {
  if (value < lo || value > hi)
    throw UsageError("--" + std::string(option) + ": expected an integer from " + std::to_string(lo) + " to " +
                     std::to_string(hi) + ", got " + std::to_string(value));
  return value;
}

void addCheckpointIntervalOption(boost::program_options::options_description& visible) {
  visible.add_options()("checkpoint-interval",
                        boost::program_options::value<double>()->value_name("S")->default_value(
                            assess::kDefaultCheckpointIntervalS, "300"),
                        "also write the checkpoint resume.bin every S seconds of wall time while the run goes on, so "
                        "that a run killed outright (kill -9, a power cut) resumes from there (0: only on Ctrl-C/SIGTERM)");
}

double checkpointInterval(const boost::program_options::variables_map& vm) {
  return checkNumber("checkpoint-interval", vm["checkpoint-interval"].as<double>(), {NumberRule::Kind::NonNegative});
}

std::vector<double> parseNumberList(std::string_view option, const std::vector<std::string>& items) {
  std::vector<double> out;
  for (const auto& item : items) {
    std::string_view rest = item;
    for (;;) {
      const auto comma = rest.find(',');
      const std::string_view token = rest.substr(0, comma);
      double v = 0.0;
      const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
      if (token.empty() || ec != std::errc() || end != token.data() + token.size() || !std::isfinite(v) || !(v > 0.0))
        throw UsageError("--" + std::string(option) + ": expected numbers > 0 separated by commas, got \"" + item + "\"");
      out.push_back(v);
      if (comma == std::string_view::npos) break;
      rest = rest.substr(comma + 1);
    }
  }
  return out;
}

void checkOutputFile(std::string_view option, const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) throw UsageError("--" + std::string(option) + ": expected a file name, got \"\"");
  std::error_code ec;
  const fs::path p(path);
  if (fs::is_directory(p, ec))
    throw UsageError("--" + std::string(option) + ": expected a file name, got the folder \"" + path + "\"");
  const fs::path dir = p.parent_path();
  if (!dir.empty() && !fs::is_directory(dir, ec))
    throw UsageError("--" + std::string(option) + ": cannot write \"" + path + "\": the folder \"" + dir.string() +
                     "\" does not exist");
}

void writeJsonFile(const std::string& path, const nlohmann::json& doc) {
  core::writeFileAtomic(path, doc.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

CaseArgs caseArgs(const boost::program_options::variables_map& vm) {
  CaseArgs a;
  if (!vm.count("case")) throw UsageError("missing the case file (CASE.json)");
  a.casePath = vm["case"].as<std::string>();
  a.outDir = vm["out"].as<std::string>();
  if (a.outDir.empty()) throw UsageError("--out: expected a folder name, got \"\"");
  {
    std::error_code ec;
    if (std::filesystem::exists(a.outDir, ec) && !std::filesystem::is_directory(a.outDir, ec))
      throw UsageError("--out: expected a folder, got the file \"" + a.outDir + "\"");
  }
  if (vm.count("set")) a.sets = vm["set"].as<std::vector<std::string>>();
  if (vm.count("json")) {
    a.jsonPath = vm["json"].as<std::string>();
    checkOutputFile("json", a.jsonPath);
  }
  return a;
}

void addTiltOverrideOptions(boost::program_options::options_description& d) {
  namespace po = boost::program_options;
  d.add_options()
      ("rate", po::value<double>()->value_name("DEG_PER_S"),
       "tilt rate, deg/s (overrides /tilt/rate_deg_per_s; without --protocol it selects the continuous protocol)")
      ("protocol", po::value<std::string>()->value_name("continuous|step"), "tilting protocol (overrides /tilt/protocol)")
      ("seeds", po::value<int>()->value_name("N"), "number of repeats with seeds fill.seed, fill.seed+1, ... (overrides /tilt/seeds)")
      ("threads", po::value<int>()->value_name("N"), "threads (overrides /solver/threads)");
}

assess::TiltOverrides tiltOverrides(const boost::program_options::variables_map& vm) {
  assess::TiltOverrides o;
  if (vm.count("protocol")) {
    const auto protocol = vm["protocol"].as<std::string>();
    if (protocol == "step") o.protocol = assess::TiltProtocolKind::StepRelax;
    else if (protocol == "continuous") o.protocol = assess::TiltProtocolKind::Continuous;
    else throw UsageError("--protocol: expected one of continuous|step, got \"" + protocol + "\"");
  }
  if (vm.count("rate")) o.rate = checkNumber("rate", vm["rate"].as<double>(), {NumberRule::Kind::Positive}) * core::kDegToRad;
  if (vm.count("seeds")) o.seeds = checkInteger("seeds", vm["seeds"].as<int>(), 1);
  if (vm.count("threads")) o.threads = checkInteger("threads", vm["threads"].as<int>(), 1);
  return o;
}

std::string deg(double rad, const char* f) {
  if (!std::isfinite(rad)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, f, rad * core::kRadToDeg);
  return b;
}

std::string resumeCheckpointPath(const std::string& outDir) {
  return (std::filesystem::path(outDir) / "resume.bin").string();
}

void warnIfCheckpointLeft(const std::string& checkpoint) {
  std::error_code ec;
  if (std::filesystem::exists(checkpoint, ec))
    std::fprintf(stderr,
                 "bulkshift: note: %s is the checkpoint of an interrupted run; this run starts afresh (add --resume to "
                 "continue that one instead)\n",
                 checkpoint.c_str());
}

void printResumeHint(const std::string& checkpoint) {
  std::error_code ec;
  if (std::filesystem::exists(checkpoint, ec))
    std::fprintf(stderr, "bulkshift: checkpoint %s: run the same command with --resume to continue\n", checkpoint.c_str());
}

}  // namespace bulkshift::cli
