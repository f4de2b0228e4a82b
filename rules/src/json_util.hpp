// Internal: JSON reading helpers that record problems with pointers instead of throwing.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "bulkshift/rules/problems.hpp"

namespace bulkshift::rules::detail {

using nlohmann::json;

inline std::string typeName(const json& j) {
  if (j.is_null()) return "null";
  if (j.is_boolean()) return "a boolean";
  if (j.is_number()) return "a number";
  if (j.is_string()) return "a string";
  if (j.is_array()) return "an array";
  return "an object";
}

/// JSON pointer escaping of one key (~ -> ~0, / -> ~1).
inline std::string key(const std::string& k) {
  std::string o;
  for (char c : k) {
    if (c == '~') o += "~0";
    else if (c == '/') o += "~1";
    else o += c;
  }
  return o;
}

struct Reader {
  std::string file;
  Problems& problems;
  void error(const std::string& ptr, const std::string& reason) { problems.add(file, ptr, reason); }

  /// A required string field; "" and a problem if absent or not a non-empty string.
  std::string str(const json& obj, const std::string& base, const char* name, bool required = true) {
    const std::string ptr = base + "/" + name;
    auto it = obj.find(name);
    if (it == obj.end()) {
      if (required) error(ptr, "missing field; expected a string");
      return {};
    }
    if (!it->is_string()) {
      error(ptr, "is " + typeName(*it) + " (" + it->dump() + "); expected a string");
      return {};
    }
    const std::string v = it->get<std::string>();
    if (required && v.empty()) error(ptr, "is empty; expected a non-empty string");
    return v;
  }
  std::vector<std::string> strList(const json& obj, const std::string& base, const char* name) {
    std::vector<std::string> out;
    auto it = obj.find(name);
    if (it == obj.end()) return out;
    if (!it->is_array()) {
      error(base + "/" + name, "is " + typeName(*it) + "; expected an array of strings");
      return out;
    }
    for (std::size_t i = 0; i < it->size(); ++i) {
      const auto& e = (*it)[i];
      if (!e.is_string()) error(base + "/" + name + "/" + std::to_string(i), "is " + typeName(e) + "; expected a string");
      else out.push_back(e.get<std::string>());
    }
    return out;
  }
  /// Unknown keys are errors: a misspelt optional field must not pass silently.
  void onlyKeys(const json& obj, const std::string& base, std::initializer_list<const char*> allowed) {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      bool ok = false;
      for (const char* a : allowed) ok = ok || it.key() == a;
      if (!ok) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        error(base + "/" + key(it.key()), "unknown field; expected one of: " + list);
      }
    }
  }
  bool schemaVersion(const json& obj) {
    auto it = obj.find("schema_version");
    if (it == obj.end()) {
      error("/schema_version", "missing field; expected 1");
      return false;
    }
    if (!it->is_number_integer() || it->get<long long>() != 1) {
      error("/schema_version", "is " + it->dump() + "; expected 1");
      return false;
    }
    return true;
  }
};

/// Parses JSON text; a problem (with the byte offset) and nullopt-like null on a syntax error.
inline json parseJson(const std::string& text, const std::string& file, Problems& problems) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number such as 1e999
    problems.add(file, "", std::string("not valid JSON: ") + e.what());
    return json::value_t::discarded;
  }
}

}  // namespace bulkshift::rules::detail
