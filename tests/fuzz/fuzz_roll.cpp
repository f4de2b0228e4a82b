// libFuzzer target: the roll case reader, assess::loadRollCase (with its vessel) (docs/robustness.md). Bad input must end in
// core::InputError; anything else escaping, a crash, a sanitizer report or a hang is a bug.
#include "bulkshift/assess/roll.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = bulkshift::fuzz::writeInput(data, size);
  try {
    (void)bulkshift::assess::loadRollCase(path);
  } catch (const bulkshift::core::InputError&) {
  }
  return 0;
}
