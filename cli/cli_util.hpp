#pragma once
/// \file cli_util.hpp
/// Small helpers shared by the commands of the `bulkshift` executable: usage errors,
/// printing diagnostics, range checks of option values, writing --json files.
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <boost/program_options/variables_map.hpp>
#include <nlohmann/json.hpp>

#include <boost/program_options/options_description.hpp>

#include "bulkshift/assess/tilt.hpp"
#include "bulkshift/core/diagnostics.hpp"

namespace bulkshift::cli {

/// Exit codes (docs/input-format.md).
constexpr int kExitOk = 0;         ///< done
constexpr int kExitRunFailed = 1;  ///< the run failed (core::RunError or another failure)
constexpr int kExitUsage = 2;      ///< bad input or usage (core::InputError, option errors)
constexpr int kExitCancelled = 130;///< cancelled by SIGINT/SIGTERM (128 + SIGINT)

/// A bad command line; main prints "bulkshift: error: <what>" and exits with kExitUsage.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Prints every diagnostic on stderr, one per line, as "bulkshift: error: <path>: <message>".
void printDiagnostics(const core::Diagnostics& diag);
/// Prints "bulkshift: error: <message>" on stderr.
void printError(std::string_view message);

/// An option value that must lie in a range; throws UsageError
/// "--name: expected a number > 0, got -1".
struct NumberRule {
  enum class Kind { Positive, NonNegative, OpenInterval, HalfOpenInterval };  // (lo, hi), (lo, hi]
  Kind kind = Kind::Positive;
  double lo = 0.0, hi = 0.0;
};
double checkNumber(std::string_view option, double value, const NumberRule& rule);
int checkInteger(std::string_view option, int value, int lo);
/// As above, and <= hi: "--seeds: expected an integer from 1 to 1000, got 0".
int checkInteger(std::string_view option, int value, int lo, int hi);
/// Parses "V[,V...]" lists (repeatable option) of numbers > 0.
std::vector<double> parseNumberList(std::string_view option, const std::vector<std::string>& items);

/// --checkpoint-interval S (roll, sweep): the periodic checkpoint's interval, s of wall time.
void addCheckpointIntervalOption(boost::program_options::options_description& visible);
double checkpointInterval(const boost::program_options::variables_map& vm);

/// Fails early (UsageError) if `path` cannot be written: its folder must exist.
void checkOutputFile(std::string_view option, const std::string& path);
/// Writes the document, pretty-printed, atomically (core::writeFileAtomic).
void writeJsonFile(const std::string& path, const nlohmann::json& doc);

/// The arguments every case-taking command shares: CASE.json, --out DIR, --set, --json.
struct CaseArgs {
  std::string casePath, outDir, jsonPath;
  std::vector<std::string> sets;
};
/// Reads and checks them (UsageError naming the option).
CaseArgs caseArgs(const boost::program_options::variables_map& vm);

/// The tilt-case overrides shared by `tilt` and `calibrate`: --protocol, --rate, --seeds,
/// --threads (defined here, read by tiltOverrides; UsageError names a bad option).
void addTiltOverrideOptions(boost::program_options::options_description& d);
assess::TiltOverrides tiltOverrides(const boost::program_options::variables_map& vm);

/// Interruption and resume (tilt, roll; docs/robustness.md): the checkpoint file of a run
/// into `outDir` (outDir/resume.bin).
std::string resumeCheckpointPath(const std::string& outDir);
/// A note on stderr when a fresh run (no --resume) starts over a folder holding a
/// checkpoint: it will be replaced.
void warnIfCheckpointLeft(const std::string& checkpoint);
/// After a cancel: how to continue, if the checkpoint was written.
void printResumeHint(const std::string& checkpoint);

/// An angle in radians printed in degrees with `f` ("-" when not finite), for the tables.
std::string deg(double rad, const char* f = "%.2f");

}  // namespace bulkshift::cli
