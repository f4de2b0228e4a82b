#pragma once
/// \file facts.hpp
/// Facts: the named, unit-carrying values the rule files check. The registry
/// (rules/catalogue/facts.json) declares every fact a rule may name, with its type, unit and
/// scope; a FactSheet holds the values for one loading condition, each with its provenance.
/// C++ (assess/) computes facts; rule files decide.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "bulkshift/rules/units.hpp"

namespace bulkshift::rules {

enum class FactType { Number, Bool, Enum };
/// Ship: one value per loading condition (ship, condition, voyage, stability, simulation of
/// the whole ship). Hold: one value per hold (the hold and the cargo in it).
enum class FactScope { Ship, Hold };

struct FactDef {
  std::string name;                 ///< e.g. "cargo.angle_of_repose_deg"
  FactType type = FactType::Number;
  Unit unit;                        ///< numbers only
  std::string unitText;             ///< as declared ("deg", "m.rad", "1")
  FactScope scope = FactScope::Ship;
  std::vector<std::string> values;  ///< enums only: the allowed values
  std::string description;          ///< what it is, how it is defined / computed
};

class FactRegistry {
 public:
  /// Loads rules/catalogue/facts.json; throws CatalogueError with every problem.
  static FactRegistry load(const std::filesystem::path& file);
  /// From JSON text (`file` names it in problems).
  static FactRegistry parse(const std::string& text, const std::string& file);
  const FactDef* find(const std::string& name) const;
  const std::vector<FactDef>& all() const { return m_defs; }  ///< in file order

 private:
  std::vector<FactDef> m_defs;
  std::map<std::string, std::size_t> m_index;
};

/// Where a value comes from: declared by the user (loading condition, certificates),
/// simulated (DEM tilting test, coupled roll) or computed (hydrostatics, GZ, formulas).
enum class Provenance { Declared, Simulated, Computed };
const char* toString(Provenance p);

struct FactValue {
  std::variant<double, bool, std::string> value;  ///< number / boolean / enum value
  std::string unit;                               ///< numbers: must equal the registry unit
  Provenance provenance = Provenance::Declared;
  std::string source;                             ///< free text: file, pointer, method
};

/// One hold's facts (hold.* and cargo.* facts, and any other hold-scope fact).
struct HoldFacts {
  std::string name;  ///< e.g. "hold 3"; appears as the finding's subject
  std::map<std::string, FactValue> facts;
};

/// The facts of one loading condition. Ship-scope facts in `ship`, hold-scope facts per hold
/// (in the condition's hold order; findings follow that order).
struct FactSheet {
  std::map<std::string, FactValue> ship;
  std::vector<HoldFacts> holds;

  void setNumber(const std::string& name, double v, const std::string& unit, Provenance p = Provenance::Declared,
                 std::string source = {});
  void setBool(const std::string& name, bool v, Provenance p = Provenance::Declared, std::string source = {});
  void setEnum(const std::string& name, std::string v, Provenance p = Provenance::Declared, std::string source = {});
  /// The hold of that name (added at the end if new).
  HoldFacts& hold(const std::string& name);
};

/// Checks every fact of the sheet against the registry: known name, right scope, right type,
/// the declared unit, a finite number, an allowed enum value. Throws FactError with all
/// problems ("/ship/cargo.x" or "/holds/2/cargo.x" as the pointer).
void validate(const FactSheet& sheet, const FactRegistry& registry);

}  // namespace bulkshift::rules
