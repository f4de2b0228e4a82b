#pragma once
/// \file json_util.hpp
/// Private helpers of case_io.cpp: reading typed, range-checked fields out of a JSON
/// object and reporting every problem as "<file>: <pointer>: expected <what>, got <value>".
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "bulkshift/core/diagnostics.hpp"
#include "bulkshift/core/vec.hpp"

namespace bulkshift::assess::detail {

using nlohmann::json;

/// Escapes one JSON pointer reference token (RFC 6901: "~" -> "~0", "/" -> "~1").
std::string escapeToken(std::string_view token);
/// `pointer` + "/" + escaped `key`.
std::string childPointer(const std::string& pointer, std::string_view key);
std::string childPointer(const std::string& pointer, std::size_t index);
/// The value as the user wrote it, compactly ("nothing" for a missing value); long values
/// are shortened with "...".
std::string describeValue(const json* v);
/// "file: pointer", "file" (empty pointer) or "pointer" (empty file).
std::string locate(const std::string& file, const std::string& pointer);
/// A number formatted for messages (%g).
std::string formatNumber(double x);

/// Where messages go: the file name prefix and the diagnostics list.
struct Reporter {
  std::string file;
  core::Diagnostics* diag;
  void error(const std::string& pointer, std::string message) const {
    diag->error(locate(file, pointer), std::move(message));
  }
  void note(const std::string& pointer, std::string message) const {
    diag->info(locate(file, pointer), std::move(message));
  }
  /// "expected <what>, got <value>".
  void expected(const std::string& pointer, const std::string& what, const json* got) const {
    error(pointer, "expected " + what + ", got " + describeValue(got));
  }
};

/// An allowed interval of a number, and its description ("a number > 0").
struct Range {
  enum class Bound { None, Open, Closed };
  Bound lo = Bound::None, hi = Bound::None;
  double loValue = 0.0, hiValue = 0.0;
  static Range any() { return {}; }
  static Range gt(double x) { return {Bound::Open, Bound::None, x, 0.0}; }
  static Range ge(double x) { return {Bound::Closed, Bound::None, x, 0.0}; }
  static Range le(double x) { return {Bound::None, Bound::Closed, 0.0, x}; }
  static Range between(double a, bool aClosed, double b, bool bClosed) {
    return {aClosed ? Bound::Closed : Bound::Open, bClosed ? Bound::Closed : Bound::Open, a, b};
  }
  bool contains(double x) const;
  /// "a number", "a number > 0", "a number in (-1, 0.5)"; `noun` replaces "a number".
  std::string describe(std::string_view noun = "a number") const;
};

/// Reads the fields of one JSON object. The constructor reports a value that is not an
/// object and every key not in `known` (with a "did you mean" when one is close).
class ObjectReader {
 public:
  ObjectReader(const Reporter& rep, const json* node, std::string pointer, std::vector<std::string_view> known,
               std::string_view what = "an object");
  bool ok() const { return m_ok; }
  bool has(std::string_view key) const { return get(key) != nullptr; }
  const json* get(std::string_view key) const;
  std::string pointer(std::string_view key) const { return childPointer(m_pointer, key); }
  const std::string& pointer() const { return m_pointer; }
  const json* node() const { return m_node; }
  const Reporter& reporter() const { return m_rep; }

  /// Typed readers: leave `out` untouched when the key is absent (an error if `required`)
  /// or the value is bad (an error). Return true when a good value was stored.
  bool number(std::string_view key, double& out, const Range& range, bool required = false);
  bool number(std::string_view key, std::optional<double>& out, const Range& range);
  bool integer(std::string_view key, int& out, long long lo, long long hi, bool required = false);
  bool unsignedInteger(std::string_view key, std::uint64_t& out, bool required = false);
  bool boolean(std::string_view key, bool& out, bool required = false);
  bool string(std::string_view key, std::string& out, bool required = false, bool nonEmpty = true);
  bool point(std::string_view key, core::Vec2& out, bool required = false);
  bool points(std::string_view key, std::vector<core::Vec2>& out, std::size_t minCount, bool required = false);
  /// Reports `key` if it is present: "expected nothing (<why>), got <value>".
  void reject(std::string_view key, const std::string& why);

 private:
  Reporter m_rep;
  const json* m_node;
  std::string m_pointer;
  bool m_ok = false;
};

/// A number at `pointer` (value `v`, possibly null = missing), range-checked.
std::optional<double> readNumber(const Reporter& rep, const json* v, const std::string& pointer, const Range& range);
/// A point [x, y] of finite numbers.
std::optional<core::Vec2> readPoint(const Reporter& rep, const json* v, const std::string& pointer);

/// Keys that occur twice in one object of `text` (which must be valid JSON), as pointers.
std::vector<std::string> duplicateKeys(const std::string& text);

/// The closest of `candidates` to `word` (Levenshtein distance <= 2, or a case-insensitive
/// match), or "" if none is close.
std::string_view closestMatch(std::string_view word, const std::vector<std::string_view>& candidates);

}  // namespace bulkshift::assess::detail
