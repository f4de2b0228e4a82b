// bulkshift sweep: placeholder until its issue's work lands.
#include <cstdio>

#include "commands.hpp"

namespace bulkshift::cli {

void defineSweep(CommandOptions& opts) { (void)opts; }

int runSweep(const po::variables_map& vm) {
  (void)vm;
  std::fprintf(stderr, "bulkshift: 'sweep' is not available yet\n");
  return 1;
}

}  // namespace bulkshift::cli
