#pragma once
// Shared by the libFuzzer targets (tests/fuzz/fuzz_<reader>.cpp). The assess readers take
// file paths (the file reading itself, its depth check, duplicate-key scan and error
// positions are part of what is fuzzed), so each input is written to a file in a private
// folder laid out like examples/, so that the relative references of the seed inputs
// (materials/default.json, ../vessels/..., vessel.json) resolve:
//   <tmp>/cases/input.json          the fuzzed file
//   <tmp>/cases/materials  -> examples/materials
//   <tmp>/cases/vessel.json -> examples/paper-barge/vessel.json
//   <tmp>/materials, <tmp>/vessels -> examples/materials, examples/vessels
// A target lets every exception other than the reader's documented bad-input error escape:
// libFuzzer reports it as a crash (the CLI would print it as "the run failed", exit 1).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

namespace bulkshift::fuzz {

inline const std::filesystem::path& workDir() {
  static const std::filesystem::path dir = [] {
    namespace fs = std::filesystem;
    const fs::path src = BULKSHIFT_SOURCE_DIR;
    const fs::path d = fs::temp_directory_path() / ("bulkshift_fuzz_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d / "cases");
    fs::create_directory_symlink(src / "examples" / "materials", d / "cases" / "materials");
    fs::create_symlink(src / "examples" / "paper-barge" / "vessel.json", d / "cases" / "vessel.json");
    fs::create_directory_symlink(src / "examples" / "materials", d / "materials");
    fs::create_directory_symlink(src / "examples" / "vessels", d / "vessels");
    std::atexit([] { std::error_code ec; std::filesystem::remove_all(workDir(), ec); });
    return d;
  }();
  return dir;
}

/// Writes the input to <tmp>/cases/input.json and returns its path.
inline std::string writeInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = (workDir() / "cases" / "input.json").string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

}  // namespace bulkshift::fuzz
