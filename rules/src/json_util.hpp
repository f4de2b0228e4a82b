// Internal: JSON reading helpers that record problems with pointers instead of throwing.
#pragma once
#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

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
/// A key given twice in one object is a problem too, at its pointer: nlohmann keeps the last
/// one silently, so a rule file with two "limit" fields used to check whichever came second.
inline json parseJson(const std::string& text, const std::string& file, Problems& problems) {
  // The parser's callback sees every key and every container's start and end; one frame per
  // open container holds its keys (objects) or its next index (arrays) and its own token.
  struct Frame {
    bool array = false;
    std::size_t next = 0;
    std::vector<std::string> keys;
    std::string token;  // this container's token in its parent
  };
  std::vector<Frame> open;
  std::string pendingKey;  // the key just read: the token of the value that follows
  auto tokenForValue = [&]() -> std::string {
    if (open.empty()) return "";
    Frame& f = open.back();
    return f.array ? std::to_string(f.next++) : pendingKey;
  };
  auto pointer = [&]() {
    std::string p;
    for (std::size_t i = 1; i < open.size(); ++i) p += "/" + open[i].token;
    return p;
  };
  const json::parser_callback_t cb = [&](int, json::parse_event_t ev, json& parsed) {
    switch (ev) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start: {
        Frame f;
        f.token = tokenForValue();
        f.array = ev == json::parse_event_t::array_start;
        open.push_back(std::move(f));
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!open.empty()) open.pop_back();
        break;
      case json::parse_event_t::key: {
        pendingKey = key(parsed.get<std::string>());
        auto& keys = open.back().keys;
        if (std::find(keys.begin(), keys.end(), pendingKey) != keys.end())
          problems.add(file, pointer() + "/" + pendingKey, "duplicate key (each key may appear only once in an object)");
        else
          keys.push_back(pendingKey);
        break;
      }
      case json::parse_event_t::value:
        (void)tokenForValue();
        break;
    }
    return true;
  };
  try {
    return json::parse(text, cb);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number such as 1e999
    problems.add(file, "", std::string("not valid JSON: ") + e.what());
    return json::value_t::discarded;
  }
}

}  // namespace bulkshift::rules::detail
