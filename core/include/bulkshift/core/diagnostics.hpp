#pragma once
/// \file diagnostics.hpp
/// The single error currency of the library layers: a list of messages, each with a
/// severity and the JSON pointer (or logical path) of the input it concerns. core knows
/// nothing of JSON; the pointer is just a string that the I/O layer fills in.
#include <stdexcept>
#include <string>
#include <vector>

namespace bulkshift::core {

enum class Severity { Info, Warning, Error };

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string path;     ///< JSON pointer of the field, e.g. "/material/friction" ("" if none)
  std::string message;  ///< what is wrong and what was expected
};

struct Diagnostics {
  std::vector<Diagnostic> items;
  void error(std::string path, std::string msg) { items.push_back({Severity::Error, std::move(path), std::move(msg)}); }
  void warning(std::string path, std::string msg) { items.push_back({Severity::Warning, std::move(path), std::move(msg)}); }
  void info(std::string path, std::string msg) { items.push_back({Severity::Info, std::move(path), std::move(msg)}); }
  bool hasErrors() const {
    for (const auto& d : items)
      if (d.severity == Severity::Error) return true;
    return false;
  }
  void append(const Diagnostics& o) { items.insert(items.end(), o.items.begin(), o.items.end()); }
  /// "path: message" lines, errors and warnings.
  std::string str() const {
    std::string s;
    for (const auto& d : items) {
      if (!s.empty()) s += '\n';
      s += (d.severity == Severity::Error ? "error: " : d.severity == Severity::Warning ? "warning: " : "note: ");
      if (!d.path.empty()) s += d.path + ": ";
      s += d.message;
    }
    return s;
  }
};

/// Thrown when a spec does not compile or an input cannot be used; carries the diagnostics.
class InputError : public std::runtime_error {
 public:
  explicit InputError(Diagnostics d) : std::runtime_error(d.str()), m_diag(std::move(d)) {}
  const Diagnostics& diagnostics() const { return m_diag; }

 private:
  Diagnostics m_diag;
};

/// Thrown when a run fails (blow-up, non-finite value): names the step and the particle.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace bulkshift::core
