#pragma once
/// \file problems.hpp
/// The error currency of rules/: a list of problems, each naming the file, the JSON pointer
/// of the field and the reason (what was found, what was expected). Same shape as core's
/// Diagnostics, but rules/ depends on nothing of core.
#include <stdexcept>
#include <string>
#include <vector>

namespace bulkshift::rules {

struct Problem {
  std::string file;     ///< file the problem is in ("" for in-memory input such as a FactSheet)
  std::string pointer;  ///< JSON pointer of the field, e.g. "/check/attained" ("" for the whole file)
  std::string reason;   ///< what is wrong: the value found and what was expected
  /// "file: /pointer: reason"
  std::string str() const;
};

struct Problems {
  std::vector<Problem> items;
  void add(std::string file, std::string pointer, std::string reason) {
    items.push_back({std::move(file), std::move(pointer), std::move(reason)});
  }
  bool empty() const { return items.empty(); }
  void append(const Problems& o) { items.insert(items.end(), o.items.begin(), o.items.end()); }
  /// one "file: /pointer: reason" line per problem
  std::string str() const;
};

/// Thrown when a catalogue (rule, controls, manifest, facts or table file) cannot be loaded;
/// carries every problem found, not just the first.
class CatalogueError : public std::runtime_error {
 public:
  explicit CatalogueError(Problems p) : std::runtime_error(p.str()), m_problems(std::move(p)) {}
  const Problems& problems() const { return m_problems; }

 private:
  Problems m_problems;
};

/// Thrown when a FactSheet does not match the facts registry (unknown fact, wrong unit, wrong
/// type, value outside an enum, non-finite number, fact in the wrong scope).
class FactError : public std::runtime_error {
 public:
  explicit FactError(Problems p) : std::runtime_error(p.str()), m_problems(std::move(p)) {}
  const Problems& problems() const { return m_problems; }

 private:
  Problems m_problems;
};

}  // namespace bulkshift::rules
