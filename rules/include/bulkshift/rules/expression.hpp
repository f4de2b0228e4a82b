#pragma once
/// \file expression.hpp
/// The expression language of rule files: a string such as
///   "hold.surface_unevenness_m <= min(ship.breadth_m / 10, 1.5[m])"
/// parsed by a hand-written recursive-descent parser into a typed tree. Every fact is looked
/// up in the registry and every unit checked when the rule file is loaded; evaluation never
/// meets an unknown name or a unit mismatch. Grammar and semantics: docs/rules.md.
#include <memory>
#include <string>
#include <vector>

#include "bulkshift/rules/facts.hpp"
#include "bulkshift/rules/units.hpp"

namespace bulkshift::rules {

enum class ValueType { Number, Bool, String };

/// The static type of an expression: Bool, String, or Number with a unit.
struct ExprType {
  ValueType type = ValueType::Bool;
  Unit unit;
  std::string str() const;  ///< "boolean", "string", "number [m.rad]"
};

/// The result of evaluating an expression: a value, or "unknown" with the facts that were
/// missing (or the reason, e.g. division by zero). Logic is three-valued (Kleene):
/// false and unknown = false, true or unknown = true.
struct EvalValue {
  bool known = false;
  ValueType type = ValueType::Bool;
  double number = 0.0;
  bool boolean = false;
  std::string string;
  std::vector<std::string> missing;  ///< sorted, unique: facts absent, or "<reason>"
  std::vector<std::string> used;     ///< sorted, unique: facts read (for provenance)
};

/// What an evaluation reads: the ship facts and, for a hold-scope rule, the current hold.
struct EvalContext {
  const FactSheet* sheet = nullptr;
  const HoldFacts* hold = nullptr;  ///< null for a ship-scope rule
  const FactRegistry* registry = nullptr;
};

struct ExprNode;

class Expression {
 public:
  /// Parses and type-checks `text`. `scope` is the rule's scope: a ship-scope expression may
  /// name hold facts only inside any_hold()/all_hold(). On error returns nullptr and sets
  /// `error` to "column N: reason".
  static std::unique_ptr<Expression> parse(const std::string& text, const FactRegistry& registry, FactScope scope,
                                           std::string& error);
  ~Expression();
  Expression(Expression&&) noexcept;
  Expression& operator=(Expression&&) noexcept;
  const ExprType& type() const { return m_type; }
  const std::string& text() const { return m_text; }
  EvalValue evaluate(const EvalContext& ctx) const;

 private:
  Expression();
  std::string m_text;
  ExprType m_type;
  std::unique_ptr<ExprNode> m_root;
};

}  // namespace bulkshift::rules
