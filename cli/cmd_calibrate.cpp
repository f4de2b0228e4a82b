// bulkshift calibrate: placeholder until its issue's work lands.
#include <cstdio>

#include "commands.hpp"

namespace bulkshift::cli {

void defineCalibrate(CommandOptions& opts) { (void)opts; }

int runCalibrate(const po::variables_map& vm) {
  (void)vm;
  std::fprintf(stderr, "bulkshift: 'calibrate' is not available yet\n");
  return 1;
}

}  // namespace bulkshift::cli
