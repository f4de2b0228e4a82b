// The checkpoint part of the bad-input catalogue (issue 7; the rest is
// tests/cli/exe_bad_input_test.cpp): truncated, altered and foreign checkpoint files are
// refused by readCheckpoint with an InputError naming the file and the problem, never read
// as a valid State. The files are in tests/bad_inputs/checkpoint/, cut from a real pour's
// checkpoint.bin by tests/bad_inputs/generate.py.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "bulkshift/core/checkpoint.hpp"
#include "bulkshift/core/diagnostics.hpp"

namespace {

std::string dir() {
  const char* s = std::getenv("BULKSHIFT_SOURCE_DIR");
  return std::string(s ? s : ".") + "/tests/bad_inputs/checkpoint/";
}

struct BadCheckpoint {
  const char* file;
  const char* message;  ///< a substring of the error
};

const BadCheckpoint kBad[] = {
    {"truncated_half.bin", "checkpoint checksum mismatch: the file is truncated or altered"},
    {"truncated_header.bin", "not a bulkshift checkpoint (bad magic)"},
    {"empty.bin", "not a bulkshift checkpoint (bad magic)"},
    {"bad_magic.bin", "not a bulkshift checkpoint (bad magic)"},
    {"bit_flip.bin", "checkpoint checksum mismatch: the file is truncated or altered"},
    {"trailing_garbage.bin", "checkpoint checksum mismatch: the file is truncated or altered"},
    {"no-such-file.bin", "cannot open the checkpoint"},
};

}  // namespace

TEST(CheckpointBadInput, TheValidOneReads) {
  const bulkshift::core::State s = bulkshift::core::readCheckpoint(dir() + "valid.bin");
  EXPECT_GT(s.size(), 0u);
}

TEST(CheckpointBadInput, EachBadOneIsRefusedNamingTheFile) {
  for (const auto& b : kBad) {
    const std::string path = dir() + b.file;
    try {
      (void)bulkshift::core::readCheckpoint(path);
      ADD_FAILURE() << path << " was read as a valid checkpoint";
    } catch (const bulkshift::core::InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path + ": " + b.message), std::string::npos) << what;
    }
  }
}
