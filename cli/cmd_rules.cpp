// bulkshift rules: placeholder until its issue's work lands.
#include <cstdio>

#include "commands.hpp"

namespace bulkshift::cli {

void defineRules(CommandOptions& opts) { (void)opts; }

int runRules(const po::variables_map& vm) {
  (void)vm;
  std::fprintf(stderr, "bulkshift: 'rules' is not available yet\n");
  return 1;
}

}  // namespace bulkshift::cli
