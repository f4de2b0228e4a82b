#pragma once
/// \file commands.hpp
/// The command table of the `bulkshift` executable. Each command declares its options
/// (Boost.Program_options) and runs on the parsed values; main() does the two-pass parse
/// (command name first, then the command's own options) and maps exceptions to exit codes.
#include <span>
#include <string_view>

#include <boost/program_options.hpp>

namespace bulkshift::cli {

namespace po = boost::program_options;

struct CommandOptions {
  po::options_description visible{"Options", 100};  ///< shown in the help
  po::options_description hidden;              ///< positional arguments
  po::positional_options_description positional;
};

struct Command {
  std::string_view name;
  std::string_view summary;  ///< one line for the command list
  std::string_view usage;    ///< after "bulkshift ", e.g. "pour CASE.json --out DIR [options]"
  std::string_view details;  ///< a paragraph for the command's help
  void (*define)(CommandOptions& opts);
  int (*run)(const po::variables_map& vm);
};

/// Every command, in the order the help lists them.
std::span<const Command> commands();
const Command* findCommand(std::string_view name);

// The commands (cmd_*.cpp).
void defineCollide(CommandOptions& opts);
int runCollide(const po::variables_map& vm);
void definePour(CommandOptions& opts);
int runPour(const po::variables_map& vm);
void defineBench(CommandOptions& opts);
int runBench(const po::variables_map& vm);
void defineTilt(CommandOptions& opts);
int runTilt(const po::variables_map& vm);
void defineCalibrate(CommandOptions& opts);
int runCalibrate(const po::variables_map& vm);
void defineHydrostatics(CommandOptions& opts);
int runHydrostatics(const po::variables_map& vm);
void defineRoll(CommandOptions& opts);
int runRoll(const po::variables_map& vm);
void defineSweep(CommandOptions& opts);
int runSweep(const po::variables_map& vm);
void defineAssess(CommandOptions& opts);
int runAssess(const po::variables_map& vm);
void defineRules(CommandOptions& opts);
int runRules(const po::variables_map& vm);

}  // namespace bulkshift::cli
