// bulkshift roll: placeholder until its issue's work lands.
#include <cstdio>

#include "commands.hpp"

namespace bulkshift::cli {

void defineRoll(CommandOptions& opts) { (void)opts; }

int runRoll(const po::variables_map& vm) {
  (void)vm;
  std::fprintf(stderr, "bulkshift: 'roll' is not available yet\n");
  return 1;
}

}  // namespace bulkshift::cli
