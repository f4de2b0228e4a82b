// libFuzzer target: the checkpoint reader, core::deserialize (readCheckpoint without the
// file). The checksum (FNV-1a 64 over all bytes but the last 8) is recomputed over each
// input before it is read, so that the fuzzer explores the body behind it rather than only
// the checksum test (which tests/core/checkpoint_bad_input_test.cpp covers with truncated and
// altered files). Bad input must end in core::InputError.
#include <cstring>
#include <string>

#include "bulkshift/core/checkpoint.hpp"
#include "bulkshift/core/diagnostics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  // The last 8 bytes become the true checksum of the rest.
  if (size >= 8) {
    std::uint64_t h = 1469598103934665603ULL;
    for (std::size_t k = 0; k + 8 < size; ++k) {
      h ^= static_cast<unsigned char>(bytes[k]);
      h *= 1099511628211ULL;
    }
    std::memcpy(bytes.data() + size - 8, &h, 8);
  }
  try {
    const bulkshift::core::State s = bulkshift::core::deserialize(bytes, "fuzz.bin");
    // A State read back is written again: serialize must not trip over anything read.
    (void)bulkshift::core::serialize(s);
  } catch (const bulkshift::core::InputError&) {
  }
  return 0;
}
