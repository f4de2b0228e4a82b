// Shared helpers of the rules tests: the shipped catalogue, temporary catalogues.
#pragma once
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "bulkshift/rules/catalogue.hpp"

namespace rules_test {
namespace fs = std::filesystem;

inline fs::path sourceCatalogue() {
  const char* src = std::getenv("BULKSHIFT_SOURCE_DIR");
  return src ? fs::path(src) / "rules/catalogue" : fs::path();
}

/// The shipped catalogue, loaded once.
inline const bulkshift::rules::Catalogue& shipped() {
  static const bulkshift::rules::Catalogue c = bulkshift::rules::Catalogue::load(sourceCatalogue());
  return c;
}

inline void writeText(const fs::path& p, const std::string& s) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << s;
}
inline std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// A fresh directory under the build's temp dir, removed first if it exists.
inline fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("bulkshift_rules_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
}  // namespace rules_test
