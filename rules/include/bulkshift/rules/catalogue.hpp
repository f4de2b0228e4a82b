#pragma once
/// \file catalogue.hpp
/// The rule catalogue as versioned data: rules/catalogue/<code>/<edition>/ holds a
/// manifest.json, a controls.json (every relevant clause -> rules, status automated /
/// partial / manual) and rules/*.json (one rule per file), optionally tables/*.json. The
/// loader rejects an unknown fact or operator, a unit mismatch or a malformed field with
/// "file: /json/pointer: reason", all problems at once (CatalogueError). Format: docs/rules.md.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bulkshift/rules/expression.hpp"
#include "bulkshift/rules/facts.hpp"
#include "bulkshift/rules/problems.hpp"

namespace bulkshift::rules {

/// Mirrors the tags of shared/reference/rules.md: P primary text, S secondary source only,
/// R recalled (not verified), ? conflicting or doubtful. R and ? show as "to verify".
enum class Confidence { Primary, Secondary, Recalled, Uncertain };
const char* toString(Confidence c);  ///< "primary", "secondary", "recalled", "uncertain"
inline bool toVerify(Confidence c) { return c == Confidence::Recalled || c == Confidence::Uncertain; }

/// A regulation of a code, or one of this tool's own criteria (which carry a rationale).
enum class RuleKind { Regulation, Tool };
enum class Severity { Fail, Warn };  ///< the verdict when the check does not hold
enum class CheckType { Compare, Condition, Manual };
enum class ControlStatus { Automated, Partial, Manual };
const char* toString(RuleKind k);
const char* toString(Severity s);
const char* toString(ControlStatus s);

struct Rule {
  std::string id, title, clause, code, edition, amendment;
  RuleKind kind = RuleKind::Regulation;
  FactScope scope = FactScope::Ship;
  std::unique_ptr<Expression> applicability;  ///< boolean
  CheckType checkType = CheckType::Compare;
  std::unique_ptr<Expression> attained, required;  ///< Compare: numbers of one unit
  std::string op;                                  ///< Compare: "<", "<=", ">", ">="
  std::unique_ptr<Expression> condition;           ///< Condition: boolean
  std::string instruction;                         ///< Manual: what the user must check
  Severity severity = Severity::Fail;
  std::string message;         ///< shown when the check does not hold
  std::string recommendation;  ///< optional: what to do about a FAIL/WARN
  Confidence confidence = Confidence::Primary;
  std::string confidenceNote;  ///< required when recalled or uncertain: what to verify
  std::string rationale;       ///< required for RuleKind::Tool
  std::vector<std::string> references;
  std::vector<std::string> tags;  ///< e.g. "cargo_shift" (drives the risk level)
  std::string file;               ///< path relative to the catalogue root
  std::string hash;               ///< FNV-1a 64 of the file's bytes
};

struct Control {
  std::string clause, title;
  ControlStatus status = ControlStatus::Manual;
  std::vector<std::string> rules;
  std::string notes;
};

struct FileHash {
  std::string path;  ///< relative to the catalogue root
  std::string hash;  ///< FNV-1a 64, hex
};

/// Numeric tables shipped with an edition (e.g. the IS Code weather-criterion tables):
/// name -> (x, y) pairs, x ascending.
struct Table {
  std::string name, xName, yName, file;
  std::vector<double> x, y;
  /// Linear interpolation, clamped to the end values outside the range.
  double interpolate(double at) const;
};

struct Ruleset {
  std::string id;  ///< e.g. "imsbc/amdt-07-23" (the folder)
  std::string code, edition, amendment, title, effectiveDate, notes;
  std::string hash;  ///< FNV-1a over (path, file hash) of every file of the edition, sorted
  std::vector<FileHash> files;
  std::vector<Rule> rules;  ///< sorted by id
  std::vector<Control> controls;
  std::map<std::string, Table> tables;
};

class Catalogue {
 public:
  /// Loads facts.json and every <code>/<edition>/manifest.json under `root`
  /// (rules/catalogue). Throws CatalogueError listing every problem in every file.
  static Catalogue load(const std::filesystem::path& root);
  /// The shipped catalogue: $BULKSHIFT_CATALOGUE, else $BULKSHIFT_SOURCE_DIR/rules/catalogue,
  /// else the source-tree path compiled in. Empty path if none exists.
  static std::filesystem::path defaultRoot();

  const FactRegistry& facts() const { return m_facts; }
  const std::vector<Ruleset>& rulesets() const { return m_rulesets; }  ///< sorted by id
  const Rule* findRule(const std::string& id, const Ruleset** in = nullptr) const;
  const Ruleset* findRuleset(const std::string& id) const;
  const std::string& factsHash() const { return m_factsHash; }

 private:
  FactRegistry m_facts;
  std::string m_factsHash;
  std::vector<Ruleset> m_rulesets;
};

/// Parses one rule file's JSON text against the registry and the edition's manifest values
/// (code, edition, amendment); problems go to `problems` with `file` as their file.
/// Exposed for tests and tools; Catalogue::load uses it.
std::optional<Rule> parseRule(const std::string& text, const std::string& file, const FactRegistry& registry,
                              const std::string& code, const std::string& edition, const std::string& amendment,
                              Problems& problems);

}  // namespace bulkshift::rules
