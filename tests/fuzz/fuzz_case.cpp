// libFuzzer target: the pour case reader, assess::loadCase (with the material files it names) (docs/robustness.md). Bad input must end in
// core::InputError; anything else escaping, a crash, a sanitizer report or a hang is a bug.
#include "bulkshift/assess/case_io.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = bulkshift::fuzz::writeInput(data, size);
  try {
    (void)bulkshift::assess::loadCase(path);
  } catch (const bulkshift::core::InputError&) {
  }
  return 0;
}
