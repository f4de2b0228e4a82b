// bulkshift hydrostatics: placeholder until its issue's work lands.
#include <cstdio>

#include "commands.hpp"

namespace bulkshift::cli {

void defineHydrostatics(CommandOptions& opts) { (void)opts; }

int runHydrostatics(const po::variables_map& vm) {
  (void)vm;
  std::fprintf(stderr, "bulkshift: 'hydrostatics' is not available yet\n");
  return 1;
}

}  // namespace bulkshift::cli
