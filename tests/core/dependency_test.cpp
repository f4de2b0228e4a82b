// The layer rules of docs/architecture.md: core includes no Qt, Boost or JSON; rules no
// Qt; neither includes the other or anything above it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

namespace fs = std::filesystem;

namespace {
std::vector<std::string> offending(const std::string& dir, const std::regex& bad) {
  std::vector<std::string> out;
  const char* src = std::getenv("BULKSHIFT_SOURCE_DIR");
  if (!src) return {"BULKSHIFT_SOURCE_DIR not set"};
  const fs::path root = fs::path(src) / dir;
  if (!fs::exists(root)) return out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    const auto ext = e.path().extension();
    if (ext != ".cpp" && ext != ".hpp" && ext != ".h") continue;
    std::ifstream f(e.path());
    std::string line;
    int n = 0;
    while (std::getline(f, line)) {
      ++n;
      if (std::regex_search(line, bad)) out.push_back(e.path().string() + ":" + std::to_string(n) + ": " + line);
    }
  }
  return out;
}
}  // namespace

TEST(Layers, CoreHasNoQtBoostJsonOrUpperLayers) {
  const std::regex bad(R"(#\s*include\s*[<"](Q[A-Za-z]|qt|boost/|nlohmann/|bulkshift/(assess|rules|cli|gui)/))");
  const auto hits = offending("core", bad);
  EXPECT_TRUE(hits.empty()) << hits.front();
}

TEST(Layers, RulesHasNoQtNorCoreNorAssess) {
  const std::regex bad(R"(#\s*include\s*[<"](Q[A-Za-z]|qt|bulkshift/(core|assess|cli|gui)/))");
  const auto hits = offending("rules", bad);
  EXPECT_TRUE(hits.empty()) << hits.front();
}

TEST(Layers, AssessHasNoQtNorFrontEnds) {
  const std::regex bad(R"(#\s*include\s*[<"](Q[A-Za-z]|qt|boost/program_options|bulkshift/(cli|gui)/))");
  const auto hits = offending("assess", bad);
  EXPECT_TRUE(hits.empty()) << hits.front();
}
