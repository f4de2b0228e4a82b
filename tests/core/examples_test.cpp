// Every shipped example and material file loads and compiles, so examples cannot rot.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "bulkshift/assess/case_io.hpp"
#include "bulkshift/assess/tilt.hpp"

namespace fs = std::filesystem;
using namespace bulkshift;

namespace {
fs::path examplesDir() {
  const char* src = std::getenv("BULKSHIFT_SOURCE_DIR");
  return fs::path(src ? src : ".") / "examples";
}
}  // namespace

TEST(Examples, EveryCaseLoadsAndCompiles) {
  int cases = 0;
  for (const auto& e : fs::directory_iterator(examplesDir())) {
    if (e.path().extension() != ".json") continue;
    std::ifstream f(e.path());
    const nlohmann::json doc = nlohmann::json::parse(f);
    SCOPED_TRACE(e.path().string());
    if (doc.contains("tilt")) {
      const assess::TiltRequest r = assess::loadTiltCase(e.path().string());
      EXPECT_NO_THROW(core::compile(r.base.world));
      EXPECT_FALSE(r.seeds.empty());
    } else {
      const assess::CaseSpec c = assess::loadCase(e.path().string());
      EXPECT_NO_THROW(core::compile(c.world));
    }
    ++cases;
  }
  EXPECT_GE(cases, 3);
}

TEST(Examples, EveryMaterialLoads) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(examplesDir() / "materials")) {
    if (e.path().extension() != ".json") continue;
    SCOPED_TRACE(e.path().string());
    const core::MaterialSpec m = assess::loadMaterialFile(e.path().string());
    EXPECT_GT(m.density, 0.0);
    ++n;
  }
  EXPECT_GE(n, 2);
}
