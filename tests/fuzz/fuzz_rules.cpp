// libFuzzer target: the rule file reader, rules::parseRule (the single-file entry point of
// Catalogue::load) against the shipped facts registry, and the same bytes as a facts file
// (FactRegistry::parse). Bad input must end as problems or rules::CatalogueError; anything
// else escaping, a crash, a sanitizer report or a hang is a bug (docs/robustness.md).
#include <filesystem>
#include <string>

#include "bulkshift/rules/catalogue.hpp"
#include "bulkshift/rules/facts.hpp"
#include "bulkshift/rules/problems.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bulkshift::rules::FactRegistry registry =
      bulkshift::rules::FactRegistry::load(std::filesystem::path(BULKSHIFT_SOURCE_DIR) / "rules" / "catalogue" / "facts.json");
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    bulkshift::rules::Problems problems;
    (void)bulkshift::rules::parseRule(text, "fuzz.rule.json", registry, "bulkshift", "1", "1", problems);
  } catch (const bulkshift::rules::CatalogueError&) {
  }
  try {
    (void)bulkshift::rules::FactRegistry::parse(text, "facts.json");
  } catch (const bulkshift::rules::CatalogueError&) {
  }
  return 0;
}
