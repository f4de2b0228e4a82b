// libFuzzer target: the loading condition reader, assess::loadCondition (with its vessel) (docs/robustness.md). Bad input must end in
// core::InputError; anything else escaping, a crash, a sanitizer report or a hang is a bug.
#include "bulkshift/assess/condition.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = bulkshift::fuzz::writeInput(data, size);
  try {
    (void)bulkshift::assess::loadCondition(path);
  } catch (const bulkshift::core::InputError&) {
  }
  return 0;
}
