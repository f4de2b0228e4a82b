// bulkshift assess: placeholder until its issue's work lands.
#include <cstdio>

#include "commands.hpp"

namespace bulkshift::cli {

void defineAssess(CommandOptions& opts) { (void)opts; }

int runAssess(const po::variables_map& vm) {
  (void)vm;
  std::fprintf(stderr, "bulkshift: 'assess' is not available yet\n");
  return 1;
}

}  // namespace bulkshift::cli
