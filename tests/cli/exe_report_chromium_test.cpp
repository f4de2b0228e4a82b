// The HTML report renders in headless Chromium (Debian `chromium`) without errors (issue 5):
// `bulkshift assess --format html,json` writes report.html, Chromium loads it from file://
// and dumps the DOM: it exits 0, the DOM has the findings table with every finding of
// report.json, and the browser log (--enable-logging=stderr) has no console error or
// uncaught exception and no blocked or failed load (the report has no external resource).
// Skipped, saying why, when chromium is not installed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

const std::string kExe = BULKSHIFT_EXE;
const std::string kSource = BULKSHIFT_SOURCE_DIR;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string chromium() {
  for (const char* name : {"chromium", "chromium-browser"})
    if (std::system((std::string("command -v ") + name + " >/dev/null 2>&1").c_str()) == 0) return name;
  return {};
}

}  // namespace

TEST(ExeReportChromium, HtmlReportRendersWithoutErrors) {
  const std::string browser = chromium();
  if (browser.empty()) GTEST_SKIP() << "chromium not found (Debian package chromium; CI installs it): the HTML report's browser check is skipped";
  const fs::path dir = fs::temp_directory_path() / ("bulkshift_chromium_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "profile");
  const std::string gen = "'" + kExe + "' assess '" + kSource + "/examples/conditions/default.json' --format html,json --out '" +
                          dir.string() + "/o' > /dev/null 2> '" + dir.string() + "/assess.err'";
  ASSERT_EQ(std::system(gen.c_str()), 0) << slurp(dir / "assess.err");
  const fs::path html = dir / "o" / "report.html";
  ASSERT_TRUE(fs::exists(html));
  const std::string cmd = "timeout 180 " + browser +
                          " --headless --no-sandbox --disable-gpu --disable-background-networking --disable-component-update"
                          " --disable-sync --no-first-run --disable-dev-shm-usage --enable-logging=stderr --v=0"
                          " --user-data-dir='" + (dir / "profile").string() + "' --dump-dom 'file://" + html.string() +
                          "' > '" + (dir / "dom.html").string() + "' 2> '" + (dir / "chromium.log").string() + "'";
  const int rc = std::system(cmd.c_str());
  const std::string dom = slurp(dir / "dom.html"), log = slurp(dir / "chromium.log");
  ASSERT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << "chromium failed (" << rc << "):\n" << log;
  // The findings table, with every finding's rule id.
  EXPECT_NE(dom.find("<h2>Findings</h2>"), std::string::npos) << dom.substr(0, 2000);
  EXPECT_NE(dom.find("<th>Rule</th>"), std::string::npos);
  const auto j = nlohmann::json::parse(slurp(dir / "o" / "report.json"));
  ASSERT_FALSE(j.at("findings").empty());
  for (const auto& f : j["findings"])
    EXPECT_NE(dom.find(f.at("rule_id").get<std::string>()), std::string::npos) << f.at("rule_id");
  // No console error, uncaught exception or failed load in the browser's log.
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);) {
    EXPECT_EQ(line.find("Uncaught"), std::string::npos) << line;
    // any console message, e.g. [..:INFO:CONSOLE:1] "Uncaught ReferenceError: ..." (Debian's chromium 12x)
    EXPECT_EQ(line.find(":CONSOLE"), std::string::npos) << line;
    EXPECT_EQ(line.find("ERR_FILE_NOT_FOUND"), std::string::npos) << line;
    EXPECT_EQ(line.find("Not allowed to load local resource"), std::string::npos) << line;
  }
  fs::remove_all(dir);
}
