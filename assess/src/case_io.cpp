// Case and material files: JSON -> core::WorldSpec / core::PackingSpec, with every
// problem reported as "<file>: <pointer>: expected <what>, got <value>" (all of them, then
// one core::InputError). The format is documented in docs/input-format.md.
#include "bulkshift/assess/case_io.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <utility>

#include "bulkshift/core/container.hpp"
#include "bulkshift/core/contact_laws.hpp"
#include "json_util.hpp"
#include "resume_io.hpp"
#include "num_text.hpp"

namespace bulkshift::assess {

// ==== helpers (json_util.hpp) ==========================================================
namespace detail {

std::string escapeToken(std::string_view token) {
  std::string s;
  s.reserve(token.size());
  for (char ch : token) {
    if (ch == '~') s += "~0";
    else if (ch == '/') s += "~1";
    else s += ch;
  }
  return s;
}

std::string childPointer(const std::string& pointer, std::string_view key) { return pointer + "/" + escapeToken(key); }
std::string childPointer(const std::string& pointer, std::size_t index) { return pointer + "/" + std::to_string(index); }

std::string describeValue(const json* v) {
  if (v == nullptr) return "nothing";
  std::string s = v->dump(-1, ' ', false, json::error_handler_t::replace);
  constexpr std::size_t kMax = 80;
  if (s.size() > kMax) s = s.substr(0, kMax - 3) + "...";
  return s;
}

std::string locate(const std::string& file, const std::string& pointer) {
  if (file.empty()) return pointer;
  if (pointer.empty()) return file;
  return file + ": " + pointer;
}

std::string formatNumber(double x) { return printNum(x); }

bool Range::contains(double x) const {
  if (lo == Bound::Open && !(x > loValue)) return false;
  if (lo == Bound::Closed && !(x >= loValue)) return false;
  if (hi == Bound::Open && !(x < hiValue)) return false;
  if (hi == Bound::Closed && !(x <= hiValue)) return false;
  return true;
}

std::string Range::describe(std::string_view noun) const {
  std::string s(noun);
  if (lo != Bound::None && hi != Bound::None) {
    s += " in ";
    s += lo == Bound::Open ? "(" : "[";
    s += formatNumber(loValue) + ", " + formatNumber(hiValue);
    s += hi == Bound::Open ? ")" : "]";
  } else if (lo != Bound::None) {
    s += (lo == Bound::Open ? " > " : " >= ") + formatNumber(loValue);
  } else if (hi != Bound::None) {
    s += (hi == Bound::Open ? " < " : " <= ") + formatNumber(hiValue);
  }
  return s;
}

std::string_view closestMatch(std::string_view word, const std::vector<std::string_view>& candidates) {
  auto lower = [](std::string_view s) {
    std::string r(s);
    for (auto& ch : r) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return r;
  };
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      cur[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j)
        cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      std::swap(prev, cur);
    }
    return prev[b.size()];
  };
  const std::string w = lower(word);
  std::string_view best;
  std::size_t bestD = 3;
  for (auto c : candidates) {
    const std::string lc = lower(c);
    std::size_t d = distance(w, lc);
    // A known key plus or minus a unit suffix ("density" for "density_kg_m3") also counts.
    if (d >= bestD && (lc.rfind(w + "_", 0) == 0 || w.rfind(lc + "_", 0) == 0)) d = 2;
    if (d < bestD) {
      bestD = d;
      best = c;
    }
  }
  return best;
}

ObjectReader::ObjectReader(const Reporter& rep, const json* node, std::string pointer,
                           std::vector<std::string_view> known, std::string_view what)
    : m_rep(rep), m_node(node), m_pointer(std::move(pointer)) {
  if (node == nullptr) return;  // absent: every field keeps its default
  if (!node->is_object()) {
    m_rep.expected(m_pointer, std::string(what), node);
    m_node = nullptr;
    return;
  }
  m_ok = true;
  for (const auto& [key, value] : node->items()) {
    if (std::find(known.begin(), known.end(), std::string_view(key)) != known.end()) continue;
    const std::string_view near = closestMatch(key, known);
    std::string msg = "unknown key";
    if (!near.empty()) {
      msg += " (did you mean \"" + std::string(near) + "\"?)";
    } else {
      msg += " (known keys:";
      for (std::size_t k = 0; k < known.size(); ++k) msg += (k ? ", " : " ") + std::string(known[k]);
      msg += ")";
    }
    m_rep.error(childPointer(m_pointer, key), msg);
  }
}

const json* ObjectReader::get(std::string_view key) const {
  if (!m_ok) return nullptr;
  auto it = m_node->find(key);
  return it == m_node->end() ? nullptr : &*it;
}

std::optional<double> readNumber(const Reporter& rep, const json* v, const std::string& pointer, const Range& range) {
  if (v == nullptr || !v->is_number() || !std::isfinite(v->get<double>()) || !range.contains(v->get<double>())) {
    rep.expected(pointer, range.describe(), v);
    return std::nullopt;
  }
  return v->get<double>();
}

std::optional<core::Vec2> readPoint(const Reporter& rep, const json* v, const std::string& pointer) {
  if (v == nullptr || !v->is_array() || v->size() != 2 || !(*v)[0].is_number() || !(*v)[1].is_number() ||
      !std::isfinite((*v)[0].get<double>()) || !std::isfinite((*v)[1].get<double>())) {
    rep.expected(pointer, "a point [x, y] of two numbers", v);
    return std::nullopt;
  }
  return core::Vec2((*v)[0].get<double>(), (*v)[1].get<double>());
}

bool ObjectReader::number(std::string_view key, double& out, const Range& range, bool required) {
  const json* v = get(key);
  if (v == nullptr) {
    if (required) m_rep.expected(pointer(key), range.describe(), nullptr);
    return false;
  }
  if (auto x = readNumber(m_rep, v, pointer(key), range)) {
    out = *x;
    return true;
  }
  return false;
}

bool ObjectReader::number(std::string_view key, std::optional<double>& out, const Range& range) {
  double x = 0.0;
  if (!number(key, x, range)) return false;
  out = x;
  return true;
}

namespace {
/// An integral JSON number (2 or 2.0) within [lo, hi].
std::optional<long long> integralValue(const json& v) {
  if (v.is_number_integer()) {
    if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<long long>::max()))
      return std::nullopt;
    return v.get<long long>();
  }
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (std::isfinite(d) && std::floor(d) == d && std::fabs(d) < 9.0e15) return static_cast<long long>(d);
  }
  return std::nullopt;
}
}  // namespace

bool ObjectReader::integer(std::string_view key, int& out, long long lo, long long hi, bool required) {
  const json* v = get(key);
  std::string what = "an integer";
  if (lo > std::numeric_limits<int>::min() && hi < std::numeric_limits<int>::max())
    what += " in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  else if (lo > std::numeric_limits<int>::min())
    what += " >= " + std::to_string(lo);
  else if (hi < std::numeric_limits<int>::max())
    what += " <= " + std::to_string(hi);
  if (v == nullptr) {
    if (required) m_rep.expected(pointer(key), what, nullptr);
    return false;
  }
  const auto x = integralValue(*v);
  if (!x || *x < lo || *x > hi) {
    m_rep.expected(pointer(key), what, v);
    return false;
  }
  out = static_cast<int>(*x);
  return true;
}

bool ObjectReader::unsignedInteger(std::string_view key, std::uint64_t& out, bool required) {
  const json* v = get(key);
  const std::string what = "an integer >= 0";
  if (v == nullptr) {
    if (required) m_rep.expected(pointer(key), what, nullptr);
    return false;
  }
  if (v->is_number_unsigned()) {
    out = v->get<std::uint64_t>();
    return true;
  }
  const auto x = integralValue(*v);
  if (!x || *x < 0) {
    m_rep.expected(pointer(key), what, v);
    return false;
  }
  out = static_cast<std::uint64_t>(*x);
  return true;
}

bool ObjectReader::boolean(std::string_view key, bool& out, bool required) {
  const json* v = get(key);
  if (v == nullptr) {
    if (required) m_rep.expected(pointer(key), "true or false", nullptr);
    return false;
  }
  if (!v->is_boolean()) {
    m_rep.expected(pointer(key), "true or false", v);
    return false;
  }
  out = v->get<bool>();
  return true;
}

bool ObjectReader::string(std::string_view key, std::string& out, bool required, bool nonEmpty) {
  const json* v = get(key);
  const std::string what = nonEmpty ? "a non-empty string" : "a string";
  if (v == nullptr) {
    if (required) m_rep.expected(pointer(key), what, nullptr);
    return false;
  }
  if (!v->is_string() || (nonEmpty && v->get_ref<const std::string&>().empty())) {
    m_rep.expected(pointer(key), what, v);
    return false;
  }
  out = v->get<std::string>();
  return true;
}

bool ObjectReader::point(std::string_view key, core::Vec2& out, bool required) {
  const json* v = get(key);
  if (v == nullptr) {
    if (required) m_rep.expected(pointer(key), "a point [x, y] of two numbers", nullptr);
    return false;
  }
  if (auto p = readPoint(m_rep, v, pointer(key))) {
    out = *p;
    return true;
  }
  return false;
}

bool ObjectReader::points(std::string_view key, std::vector<core::Vec2>& out, std::size_t minCount, bool required) {
  const json* v = get(key);
  const std::string what = "an array of at least " + std::to_string(minCount) + " points [x, y]";
  if (v == nullptr) {
    if (required) m_rep.expected(pointer(key), what, nullptr);
    return false;
  }
  if (!v->is_array() || v->size() < minCount) {
    m_rep.expected(pointer(key), what, v);
    return false;
  }
  std::vector<core::Vec2> pts;
  bool good = true;
  for (std::size_t k = 0; k < v->size(); ++k) {
    if (auto p = readPoint(m_rep, &(*v)[k], childPointer(pointer(key), k))) pts.push_back(*p);
    else good = false;
  }
  if (!good) return false;
  out = std::move(pts);
  return true;
}

void ObjectReader::reject(std::string_view key, const std::string& why) {
  if (const json* v = get(key)) m_rep.expected(pointer(key), "nothing (" + why + ")", v);
}

namespace {
/// SAX handler that records the pointer of every key that occurs twice in one object.
class DuplicateFinder final : public nlohmann::json_sax<json> {
 public:
  std::vector<std::string> found;
  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    value();
    m_stack.push_back({false, 0, {}, {}});
    return true;
  }
  bool key(string_t& k) override {
    Frame& f = m_stack.back();
    f.token = escapeToken(k);
    if (!f.keys.insert(k).second) found.push_back(here());
    return true;
  }
  bool end_object() override {
    m_stack.pop_back();
    return true;
  }
  bool start_array(std::size_t) override {
    value();
    m_stack.push_back({true, 0, {}, {}});
    return true;
  }
  bool end_array() override {
    m_stack.pop_back();
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

 private:
  struct Frame {
    bool array;
    std::size_t index;
    std::set<std::string> keys;
    std::string token;
  };
  std::vector<Frame> m_stack;
  bool value() {
    if (!m_stack.empty() && m_stack.back().array) m_stack.back().token = std::to_string(m_stack.back().index++);
    return true;
  }
  std::string here() const {
    std::string p;
    for (const auto& f : m_stack) p += "/" + f.token;
    return p;
  }
};
}  // namespace

std::vector<std::string> duplicateKeys(const std::string& text) {
  DuplicateFinder finder;
  json::sax_parse(text, &finder, nlohmann::detail::input_format_t::json, false);
  return finder.found;
}

}  // namespace detail

// ==== reading files ====================================================================
namespace {

using detail::childPointer;
using detail::json;
using detail::ObjectReader;
using detail::Range;
using detail::Reporter;

// ---- nesting depth, checked before parsing --------------------------------------------
// nlohmann's parser is iterative, but copying, comparing, dumping and (for some versions)
// destroying a json value recurse once per level: 100000 '[' overflow the stack. No
// bulkshift file nests deeper than a handful of levels, so a document nested deeper than
// kMaxJsonDepth is refused before it is parsed.
constexpr std::size_t kMaxJsonDepth = 256;

/// The byte offset of the first '[' or '{' nested deeper than kMaxJsonDepth (strings
/// skipped), or npos.
std::size_t tooDeepAt(std::string_view text) {
  std::size_t depth = 0;
  bool inString = false;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char ch = text[k];
    if (inString) {
      if (ch == '\\') ++k;
      else if (ch == '"') inString = false;
    } else if (ch == '"') {
      inString = true;
    } else if (ch == '[' || ch == '{') {
      if (++depth > kMaxJsonDepth) return k;
    } else if ((ch == ']' || ch == '}') && depth > 0) {
      --depth;
    }
  }
  return std::string_view::npos;
}

std::string tooDeepMessage() {
  return "nested deeper than " + std::to_string(kMaxJsonDepth) + " arrays or objects";
}

/// Reads and parses a JSON file; on failure records "<file>: cannot open: ..." or
/// "<file>: invalid JSON at line L, column C: ..." and returns nullopt. Duplicate keys are
/// errors too (the parsed document is still returned so that further problems show).
std::optional<json> readJsonFile(const std::string& display, const std::string& path, core::Diagnostics& diag) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    diag.error(display, std::string("cannot open: ") + std::strerror(EISDIR));
    return std::nullopt;
  }
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    diag.error(display, std::string("cannot open: ") + std::strerror(errno));
    return std::nullopt;
  }
  std::string text;
  char buf[65536];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
  const bool readError = std::ferror(f) != 0;
  const int err = errno;
  std::fclose(f);
  if (readError) {
    diag.error(display, std::string("cannot open: ") + std::strerror(err));
    return std::nullopt;
  }
  if (const std::size_t at = tooDeepAt(text); at != std::string_view::npos) {
    const long line = 1 + static_cast<long>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    const auto lineStart = text.rfind('\n', at);
    const long column = static_cast<long>(lineStart == std::string::npos ? at + 1 : at - lineStart);
    diag.error(display, "invalid JSON at line " + std::to_string(line) + ", column " + std::to_string(column) + ": " +
                            tooDeepMessage());
    return std::nullopt;
  }
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    // nlohmann: "[json.exception.parse_error.101] parse error at line 3, column 5: <reason>"
    std::string what = e.what();
    std::string reason = what;
    long line = 0, column = 0;
    const auto at = what.find("at line ");
    if (at != std::string::npos && std::sscanf(what.c_str() + at, "at line %ld, column %ld", &line, &column) == 2) {
      const auto colon = what.find(": ", at);
      reason = colon == std::string::npos ? what : what.substr(colon + 2);
    } else {
      // Count lines up to the byte offset ourselves.
      line = 1;
      column = 0;
      const std::size_t end = std::min(text.size(), e.byte);
      for (std::size_t k = 0; k < end; ++k) {
        if (text[k] == '\n') {
          ++line;
          column = 0;
        } else {
          ++column;
        }
      }
      const auto colon = what.find("] ");
      if (colon != std::string::npos) reason = what.substr(colon + 2);
    }
    diag.error(display, "invalid JSON at line " + std::to_string(line) + ", column " + std::to_string(column) + ": " +
                            reason);
    return std::nullopt;
  } catch (const json::exception& e) {
    // e.g. out_of_range.406 "number overflow parsing '1e999'": no position; find the token.
    std::string what = e.what();
    if (const auto b = what.find("] "); b != std::string::npos) what = what.substr(b + 2);
    std::string where;
    const auto q = what.find('\'');
    const auto q2 = q == std::string::npos ? q : what.find('\'', q + 1);
    if (q2 != std::string::npos) {
      const auto pos = text.find(what.substr(q + 1, q2 - q - 1));
      if (pos != std::string::npos) {
        const auto lineStart = text.rfind('\n', pos);
        const long line = 1 + static_cast<long>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
        const long column = static_cast<long>(lineStart == std::string::npos ? pos + 1 : pos - lineStart);
        where = " at line " + std::to_string(line) + ", column " + std::to_string(column);
      }
    }
    diag.error(display, "invalid JSON" + where + ": " + what);
    return std::nullopt;
  }
  for (const auto& p : detail::duplicateKeys(text))
    diag.error(detail::locate(display, p), "duplicate key (each key may appear only once in an object)");
  return doc;
}

json loadJsonOrThrow(const std::string& path) {
  core::Diagnostics diag;
  auto doc = readJsonFile(path, path, diag);
  if (!doc || diag.hasErrors()) throw core::InputError(std::move(diag));
  return std::move(*doc);
}

// ==== material =========================================================================
constexpr std::string_view kCaseSchema = "bulkshift.case/1";
constexpr std::string_view kMaterialSchema = "bulkshift.material/1";

void checkSchema(ObjectReader& r, std::string_view expectedSchema) {
  if (const json* v = r.get("schema")) {
    if (!v->is_string() || v->get_ref<const std::string&>() != expectedSchema)
      r.reporter().expected(r.pointer("schema"), json(std::string(expectedSchema)).dump(), v);
  }
  std::string ignored;
  r.string("description", ignored, false, false);
}

core::MaterialSpec readMaterial(const Reporter& rep, const json* node, const std::string& pointer) {
  core::MaterialSpec m = core::defaultMaterial();
  ObjectReader r(rep, node, pointer,
                 {"schema", "description", "name", "density_kg_m3", "youngs_modulus_pa", "poisson_ratio", "restitution",
                  "restitution_speed_m_s", "friction", "friction_static", "friction_dynamic", "rolling_friction",
                  "rolling_damping", "tangential_damping", "kn", "gamma_n", "gamma_s", "kt"},
                 "a material object");
  if (!r.ok()) {
    if (node == nullptr) rep.expected(pointer, "a material object", nullptr);
    return m;
  }
  checkSchema(r, kMaterialSchema);
  r.string("name", m.name);
  r.number("density_kg_m3", m.density, Range::gt(0));
  // null: no Young's modulus (the laws then need the raw coefficients kn, kt).
  if (const json* e = r.get("youngs_modulus_pa"); e != nullptr && e->is_null()) m.youngsModulus = 0.0;
  else r.number("youngs_modulus_pa", m.youngsModulus, Range::gt(0));
  r.number("poisson_ratio", m.poissonRatio, Range::between(-1, false, 0.5, false));
  r.number("restitution", m.restitution, Range::between(0, false, 1, true));
  r.number("restitution_speed_m_s", m.restitutionSpeed, Range::gt(0));
  r.number("rolling_friction", m.rollingFriction, Range::ge(0));
  r.number("rolling_damping", m.rollingDamping, Range::ge(0));
  r.number("tangential_damping", m.tangentialDamping, Range::ge(0));
  r.number("kn", m.kn, Range::gt(0));
  r.number("gamma_n", m.gammaN, Range::ge(0));
  r.number("gamma_s", m.gammaS, Range::ge(0));
  r.number("kt", m.kt, Range::gt(0));

  // Friction: "friction" sets both; otherwise one of static/dynamic given sets the other.
  if (r.has("friction")) {
    double mu = m.frictionStatic;
    if (r.number("friction", mu, Range::ge(0))) m.frictionStatic = m.frictionDynamic = mu;
    r.reject("friction_static", "friction is given, which sets both");
    r.reject("friction_dynamic", "friction is given, which sets both");
  } else {
    double muS = m.frictionStatic, muD = m.frictionDynamic;
    const bool hasS = r.has("friction_static"), hasD = r.has("friction_dynamic");
    const bool goodS = r.number("friction_static", muS, Range::ge(0));
    const bool goodD = r.number("friction_dynamic", muD, Range::ge(0));
    if (hasS && !hasD) muD = muS;
    if (hasD && !hasS) muS = muD;
    if (goodS && goodD && muD > muS)
      rep.expected(r.pointer("friction_dynamic"), "a number <= friction_static (" + detail::formatNumber(muS) + ")",
                   r.get("friction_dynamic"));
    if ((!hasS || goodS) && (!hasD || goodD)) {
      m.frictionStatic = muS;
      m.frictionDynamic = muD;
    }
  }
  return m;
}

/// A material given inline (an object) or as a file name relative to baseDir.
core::MaterialSpec readMaterialRef(const Reporter& rep, const json* node, const std::string& pointer,
                                   const std::string& baseDir) {
  if (node == nullptr) return core::defaultMaterial();
  if (!node->is_string()) {
    if (!node->is_object()) {
      rep.expected(pointer, "a material object or a material file name", node);
      return core::defaultMaterial();
    }
    return readMaterial(rep, node, pointer);
  }
  const std::string& ref = node->get_ref<const std::string&>();
  if (ref.empty()) {
    rep.expected(pointer, "a material object or a material file name", node);
    return core::defaultMaterial();
  }
  std::filesystem::path p(ref);
  if (p.is_relative() && !baseDir.empty()) p = std::filesystem::path(baseDir) / p;
  const std::string display = p.lexically_normal().generic_string();
  core::Diagnostics sub;
  core::MaterialSpec m = core::defaultMaterial();
  if (auto doc = readJsonFile(display, p.string(), sub)) m = readMaterial(Reporter{display, &sub}, &*doc, "");
  if (sub.hasErrors()) {
    rep.diag->append(sub);
    rep.note(pointer, "the material file " + display + " is referenced here");
  }
  return m;
}

// ==== case sections ====================================================================
template <class Enum>
bool readLaw(ObjectReader& r, std::string_view key, std::string_view kind, Enum& out) {
  const json* v = r.get(key);
  if (v == nullptr) return false;
  const core::LawInfo* law = v->is_string() ? core::findLaw(kind, v->get_ref<const std::string&>()) : nullptr;
  if (law == nullptr) {
    std::string names;
    for (const auto& l : core::lawRegistry())
      if (l.kind == kind) {
        if (!names.empty()) names += ", ";
        names += '"';
        names += l.name;
        names += '"';
      }
    r.reporter().expected(r.pointer(key), "one of " + names, v);
    return false;
  }
  out = static_cast<Enum>(law->id);
  return true;
}

void readContact(const Reporter& rep, const json* node, core::ContactModel& c) {
  ObjectReader r(rep, node, "/contact", {"normal", "tangential", "rolling"});
  readLaw(r, "normal", "normal", c.normal);
  readLaw(r, "tangential", "tangential", c.tangential);
  readLaw(r, "rolling", "rolling", c.rolling);
}

void readSize(const Reporter& rep, const json* node, const std::string& pointer, core::SizeSpec& s) {
  ObjectReader r(rep, node, pointer, {"distribution", "d_min_m", "d_max_m", "mean_m", "sd_m", "diameters_m", "fractions"});
  if (!r.ok()) return;
  std::string dist = "uniform";
  if (const json* v = r.get("distribution")) {
    if (v->is_string() && (*v == "uniform" || *v == "truncated_normal" || *v == "discrete")) {
      dist = v->get<std::string>();
    } else {
      rep.expected(r.pointer("distribution"), "one of \"uniform\", \"truncated_normal\", \"discrete\"", v);
      return;
    }
  }
  const std::string with = "not used with distribution \"" + dist + "\"";
  if (dist == "uniform" || dist == "truncated_normal") {
    s.distribution = dist == "uniform" ? core::SizeDistribution::Uniform : core::SizeDistribution::TruncatedNormal;
    r.reject("diameters_m", with);
    r.reject("fractions", with);
    const bool goodMin = r.number("d_min_m", s.dMin, Range::gt(0));
    const bool minOk = goodMin || !r.has("d_min_m");
    if (r.has("d_max_m")) {
      double dMax = s.dMax;
      if (r.number("d_max_m", dMax, Range::gt(0))) {
        if (minOk && dMax < s.dMin)
          rep.expected(r.pointer("d_max_m"), "a number >= d_min_m (" + detail::formatNumber(s.dMin) + ")",
                       r.get("d_max_m"));
        else s.dMax = dMax;
      }
    } else if (minOk && s.dMax < s.dMin) {
      rep.expected(r.pointer("d_min_m"), "a number <= d_max_m (default " + detail::formatNumber(s.dMax) + ")",
                   r.get("d_min_m"));
    }
    if (dist == "uniform") {
      r.reject("mean_m", with);
      r.reject("sd_m", with);
    } else {
      s.mean = 0.5 * (s.dMin + s.dMax);
      if (r.has("mean_m")) {
        double mean = s.mean;
        if (r.number("mean_m", mean, Range::gt(0))) {
          if (mean < s.dMin || mean > s.dMax)
            rep.expected(r.pointer("mean_m"), "a number in [d_min_m, d_max_m] = [" + detail::formatNumber(s.dMin) +
                                                  ", " + detail::formatNumber(s.dMax) + "]",
                         r.get("mean_m"));
          else s.mean = mean;
        }
      }
      r.number("sd_m", s.sd, Range::gt(0));
    }
    return;
  }
  // discrete
  s.distribution = core::SizeDistribution::Discrete;
  for (auto key : {"d_min_m", "d_max_m", "mean_m", "sd_m"}) r.reject(key, with);
  const json* dv = r.get("diameters_m");
  const std::string what = "a non-empty array of diameters > 0";
  if (dv == nullptr || !dv->is_array() || dv->empty()) {
    rep.expected(r.pointer("diameters_m"), what, dv);
    return;
  }
  std::vector<double> d;
  bool good = true;
  for (std::size_t k = 0; k < dv->size(); ++k) {
    if (auto x = detail::readNumber(rep, &(*dv)[k], childPointer(r.pointer("diameters_m"), k), Range::gt(0)))
      d.push_back(*x);
    else good = false;
  }
  std::vector<double> f(dv->size(), 1.0 / static_cast<double>(dv->size()));
  if (const json* fv = r.get("fractions")) {
    const std::string fw = "an array of " + std::to_string(dv->size()) + " fractions (one per diameter)";
    if (!fv->is_array() || fv->size() != dv->size()) {
      rep.expected(r.pointer("fractions"), fw, fv);
      return;
    }
    double sum = 0.0;
    bool fgood = true;
    for (std::size_t k = 0; k < fv->size(); ++k) {
      if (auto x = detail::readNumber(rep, &(*fv)[k], childPointer(r.pointer("fractions"), k), Range::ge(0))) {
        f[k] = *x;
        sum += *x;
      } else {
        fgood = false;
      }
    }
    if (!fgood) return;
    if (!(std::fabs(sum - 1.0) <= 1e-9)) {
      rep.expected(r.pointer("fractions"), "fractions that sum to 1 (within 1e-9; the sum is " +
                                               detail::formatNumber(sum) + ")",
                   fv);
      return;
    }
  }
  if (!good) return;
  s.diameters = d;
  s.fractions = f;
  s.dMin = *std::min_element(d.begin(), d.end());
  s.dMax = *std::max_element(d.begin(), d.end());
  s.mean = s.meanPower(1);
}

void readParticles(const Reporter& rep, const json* node, core::ParticleSpec& p) {
  ObjectReader r(rep, node, "/particles", {"inertia", "disc_thickness_m", "size"});
  if (!r.ok()) return;
  bool inertiaOk = true;
  if (const json* v = r.get("inertia")) {
    if (*v == "sphere") p.inertia = core::Inertia::Sphere;
    else if (*v == "disc") p.inertia = core::Inertia::Disc;
    else {
      rep.expected(r.pointer("inertia"), "one of \"sphere\", \"disc\"", v);
      inertiaOk = false;
    }
  }
  if (p.inertia == core::Inertia::Disc || !inertiaOk) r.number("disc_thickness_m", p.discThickness, Range::ge(0));
  else r.reject("disc_thickness_m", "used only with inertia \"disc\"");
  readSize(rep, r.get("size"), r.pointer("size"), p.size);
}

/// Height of the fill region (the interior, or the walls' bounding box), m.
double regionHeight(const core::ContainerSpec& c) {
  double yMin = std::numeric_limits<double>::infinity(), yMax = -yMin;
  auto add = [&](const std::vector<core::Vec2>& pts) {
    for (const auto& p : pts) {
      yMin = std::min(yMin, p.y());
      yMax = std::max(yMax, p.y());
    }
  };
  if (!c.interior.empty()) add(c.interior);
  else
    for (const auto& pl : c.walls) add(pl.points);
  return yMax > yMin ? yMax - yMin : -1.0;
}

/// Reads the container (absent: keeps the default hold in `c`); returns the fill-height
/// limit (m above the lowest interior point), or a negative number when it is unusable.
double readContainer(const Reporter& rep, const json* node, core::ContainerSpec& c) {
  static const std::vector<std::string_view> kBox{"type", "width_m", "height_m", "open_top"};
  static const std::vector<std::string_view> kPolygon{"type", "walls", "pivot_m", "interior_m"};
  static const std::vector<std::string_view> kTilting{"type", "length_m", "height_m", "grating_pitch_m",
                                                      "bar_height_m", "bar_width_m"};
  if (node == nullptr) return regionHeight(c);
  if (!node->is_object()) {
    rep.expected("/container", "a container object", node);
    return -1.0;
  }
  std::string type = "box";
  if (auto it = node->find("type"); it != node->end()) {
    if (it->is_string() && (*it == "box" || *it == "polygon" || *it == "tilting_box")) {
      type = it->get<std::string>();
    } else {
      rep.expected("/container/type", "one of \"box\", \"polygon\", \"tilting_box\"", &*it);
      return -1.0;
    }
  }
  // Keys of the other types get a specific message rather than "unknown key".
  std::vector<std::string_view> all;
  for (const auto* list : {&kBox, &kPolygon, &kTilting})
    for (auto k : *list)
      if (std::find(all.begin(), all.end(), k) == all.end()) all.push_back(k);
  ObjectReader r(rep, node, "/container", all);
  const auto& mine = type == "box" ? kBox : type == "polygon" ? kPolygon : kTilting;
  for (auto k : all)
    if (std::find(mine.begin(), mine.end(), k) == mine.end())
      r.reject(k, "not used with container type \"" + type + "\"");

  if (type == "box") {
    double w = 0, h = 0;
    bool open = true;
    const bool gw = r.number("width_m", w, Range::gt(0), true);
    const bool gh = r.number("height_m", h, Range::gt(0), true);
    r.boolean("open_top", open);
    if (!gw || !gh) return -1.0;
    c = core::makeBox(w, h, open);
    return regionHeight(c);
  }
  if (type == "tilting_box") {
    double len = 0, h = 0, pitch = 0, barH = 0, barW = 0;
    const bool gl = r.number("length_m", len, Range::gt(0), true);
    const bool gh = r.number("height_m", h, Range::gt(0), true);
    const bool gp = r.number("grating_pitch_m", pitch, Range::ge(0)) || !r.has("grating_pitch_m");
    const bool gbh = r.number("bar_height_m", barH, Range::ge(0)) || !r.has("bar_height_m");
    const bool gbw = r.number("bar_width_m", barW, Range::ge(0)) || !r.has("bar_width_m");
    if (!gl || !gh || !gp || !gbh || !gbw) return -1.0;
    bool good = true;
    if (barH > 0.0) {
      if (!(pitch > 0.0)) {
        rep.expected(r.pointer("grating_pitch_m"), "a number > 0 (bar_height_m > 0 makes a grating)", r.get("grating_pitch_m"));
        good = false;
      } else if (!(barW > 0.0 && barW < pitch)) {
        rep.expected(r.pointer("bar_width_m"), "a number in (0, grating_pitch_m) = (0, " + detail::formatNumber(pitch) + ")",
                     r.get("bar_width_m"));
        good = false;
      }
      if (pitch > len) {
        rep.expected(r.pointer("grating_pitch_m"), "a number <= length_m (" + detail::formatNumber(len) + ")",
                     r.get("grating_pitch_m"));
        good = false;
      }
      if (!(barH < h)) {
        rep.expected(r.pointer("bar_height_m"), "a number < height_m (" + detail::formatNumber(h) + ")",
                     r.get("bar_height_m"));
        good = false;
      }
    }
    if (!good) return -1.0;
    c = core::makeTiltingBox(len, h, pitch, barH, barW);
    return regionHeight(c);
  }
  // polygon
  core::ContainerSpec out;
  bool good = true;
  const json* walls = r.get("walls");
  if (walls == nullptr || !walls->is_array() || walls->empty()) {
    rep.expected(r.pointer("walls"), "a non-empty array of walls {\"points_m\": [[x, y], ...]}", walls);
    return -1.0;
  }
  for (std::size_t k = 0; k < walls->size(); ++k) {
    const std::string wp = childPointer(r.pointer("walls"), k);
    const json* wv = &(*walls)[k];
    ObjectReader w(rep, wv, wp, {"name", "points_m", "closed"}, "a wall object {\"points_m\": [[x, y], ...]}");
    if (!w.ok()) {
      good = false;
      continue;
    }
    core::Polyline pl;
    pl.name = "wall " + std::to_string(k);
    w.string("name", pl.name);
    w.boolean("closed", pl.closed);
    if (!w.points("points_m", pl.points, pl.closed ? 3 : 2, true)) {
      good = false;
      continue;
    }
    if (pl.closed && core::polygonSelfIntersects(pl.points)) {
      rep.expected(w.pointer("points_m"), "a closed polygon whose edges do not cross", w.get("points_m"));
      good = false;
      continue;
    }
    out.walls.push_back(std::move(pl));
  }
  r.point("pivot_m", out.pivot);
  if (r.has("interior_m")) {
    if (r.points("interior_m", out.interior, 3)) {
      if (core::polygonSelfIntersects(out.interior) || !(std::fabs(core::polygonArea(out.interior)) > 0.0)) {
        rep.expected(r.pointer("interior_m"), "a simple polygon with a non-zero area", r.get("interior_m"));
        good = false;
      }
    } else {
      good = false;
    }
  }
  if (!good) return -1.0;
  const double h = regionHeight(out);
  if (!(h > 0.0)) {
    rep.expected(r.pointer(out.interior.empty() ? "walls" : "interior_m"), "a region of non-zero height", r.get(out.interior.empty() ? "walls" : "interior_m"));
    return -1.0;
  }
  out.wallMaterial = c.wallMaterial;
  c = std::move(out);
  return h;
}

void readSolver(const Reporter& rep, const json* node, core::SolverSpec& s) {
  ObjectReader r(rep, node, "/solver",
                 {"time_step_s", "impact_speed_m_s", "contact_time_fraction", "rayleigh_fraction", "skin_m", "threads",
                  "sort_interval", "overlap_warning"});
  r.number("time_step_s", s.timeStep, Range::ge(0));
  r.number("impact_speed_m_s", s.impactSpeed, Range::gt(0));
  r.number("contact_time_fraction", s.contactTimeFraction, Range::gt(0));
  r.number("rayleigh_fraction", s.rayleighFraction, Range::gt(0));
  r.number("skin_m", s.skin, Range::ge(0));
  r.integer("threads", s.threads, 1, 256);  // core::compile's limit
  r.integer("sort_interval", s.sortInterval, 0, std::numeric_limits<int>::max());
  r.number("overlap_warning", s.overlapWarning, Range::gt(0));
}

void readFill(const Reporter& rep, const json* node, core::PackingSpec& p, double heightLimit) {
  ObjectReader r(rep, node, "/fill",
                 {"height_m", "mass_kg", "seed", "pour_gap", "drop_height_m", "strike_off", "ke_threshold",
                  "drag_time_s", "max_time_s", "free_time_s"});
  if (node == nullptr) {
    rep.expected("/fill", "a fill object with height_m or mass_kg", nullptr);
    return;
  }
  if (!r.ok()) return;
  const bool hasH = r.has("height_m"), hasM = r.has("mass_kg");
  if (hasH && hasM) {
    r.reject("mass_kg", "height_m is given; give one of height_m and mass_kg");
  } else if (!hasH && !hasM) {
    rep.expected("/fill", "one of height_m and mass_kg", node);
  } else if (hasH) {
    double h = 0;
    if (r.number("height_m", h, Range::gt(0))) {
      if (heightLimit > 0.0 && h > heightLimit)
        rep.expected(r.pointer("height_m"), "a number <= the container height " + detail::formatNumber(heightLimit),
                     r.get("height_m"));
      else p.fillHeight = h;
    }
    p.fillMass = 0.0;
  } else {
    r.number("mass_kg", p.fillMass, Range::gt(0));
    p.fillHeight = 0.0;
  }
  r.unsignedInteger("seed", p.seed);
  r.number("pour_gap", p.pourGap, Range::ge(0));
  r.number("drop_height_m", p.dropHeight, Range::ge(0));
  r.boolean("strike_off", p.strikeOff);
  r.number("ke_threshold", p.keThreshold, Range::gt(0));
  r.number("drag_time_s", p.dragTime, Range::ge(0));
  r.number("max_time_s", p.maxTime, Range::gt(0));
  r.number("free_time_s", p.freeTime, Range::ge(0));
}

void readOutput(const Reporter& rep, const json* node, OutputSpec& o) {
  ObjectReader r(rep, node, "/output", {"frames", "csv_interval_s"});
  r.integer("frames", o.frames, 0, 1000000);
  r.number("csv_interval_s", o.csvInterval, Range::gt(0));
}

}  // namespace

// ==== public API =======================================================================
core::MaterialSpec parseMaterial(const nlohmann::json& doc, const std::string& pointer, core::Diagnostics& diag) {
  const Reporter rep{"", &diag};
  const json* node = &doc;
  if (!pointer.empty()) {
    try {
      const json::json_pointer ptr(pointer);
      node = doc.contains(ptr) ? &doc.at(ptr) : nullptr;
    } catch (const json::exception&) {
      diag.error(pointer, "invalid JSON pointer");
      return core::defaultMaterial();
    }
  }
  return readMaterial(rep, node, pointer);
}

nlohmann::json materialToJson(const core::MaterialSpec& m) {
  json j{{"schema", "bulkshift.material/1"},
         {"name", m.name},
         {"density_kg_m3", m.density},
         {"youngs_modulus_pa", m.youngsModulus > 0 ? json(m.youngsModulus) : json(nullptr)},
         {"poisson_ratio", m.poissonRatio},
         {"restitution", m.restitution},
         {"restitution_speed_m_s", m.restitutionSpeed},
         {"friction_static", m.frictionStatic},
         {"friction_dynamic", m.frictionDynamic},
         {"rolling_friction", m.rollingFriction},
         {"rolling_damping", m.rollingDamping},
         {"tangential_damping", m.tangentialDamping}};
  if (m.kn) j["kn"] = *m.kn;
  if (m.gammaN) j["gamma_n"] = *m.gammaN;
  if (m.gammaS) j["gamma_s"] = *m.gammaS;
  if (m.kt) j["kt"] = *m.kt;
  return j;
}

core::MaterialSpec loadMaterialFile(const std::string& path) {
  const json doc = loadJsonOrThrow(path);
  core::Diagnostics diag;
  const core::MaterialSpec m = readMaterial(Reporter{path, &diag}, &doc, "");
  if (diag.hasErrors()) throw core::InputError(std::move(diag));
  return m;
}

void applySets(nlohmann::json& doc, const std::vector<std::string>& sets, const std::string& file) {
  core::Diagnostics diag;
  const Reporter rep{file, &diag};
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos) {
      rep.error("--set", "expected POINTER=VALUE (e.g. /material/friction=0.3), got " + json(s).dump());
      continue;
    }
    std::string ptrText = s.substr(0, eq);
    const std::string valueText = s.substr(eq + 1);
    // "+/a/b=V": the objects on the way that are missing are made (empty) first.
    const bool makeParents = ptrText.size() > 1 && ptrText[0] == '+' && ptrText[1] == '/';
    if (makeParents) ptrText.erase(0, 1);
    json::json_pointer ptr;
    try {
      if (ptrText.empty() || ptrText[0] != '/') throw std::invalid_argument("no leading /");
      ptr = json::json_pointer(ptrText);
    } catch (const std::exception&) {
      rep.error("--set", "expected a JSON pointer such as /material/friction before the =, got " + json(ptrText).dump());
      continue;
    }
    if (tooDeepAt(valueText) != std::string_view::npos) {
      rep.error(ptrText, "cannot --set: the value is " + tooDeepMessage());
      continue;
    }
    json value = json::parse(valueText, nullptr, false);
    if (value.is_discarded()) value = valueText;

    const json::json_pointer parentPtr = ptr.parent_pointer();
    const std::string parentText = parentPtr.to_string().empty() ? "the document" : parentPtr.to_string();
    if (makeParents && !doc.contains(parentPtr)) {
      // Each missing level on the way becomes an empty object (inside an object only: an
      // array or a plain value on the way is reported below, as without the +).
      std::vector<std::string> tokens;
      for (json::json_pointer p = parentPtr; !p.empty(); p = p.parent_pointer()) tokens.insert(tokens.begin(), p.back());
      json* at = &doc;
      for (const std::string& token : tokens) {
        if (!at->is_object()) break;
        json& next = (*at)[token];
        if (next.is_null()) next = json::object();
        at = &next;
      }
    }
    if (!doc.contains(parentPtr)) {
      rep.error(ptrText, "cannot --set: " + parentText + " does not exist");
      continue;
    }
    json& parent = doc.at(parentPtr);
    const std::string last = ptr.back();
    if (parent.is_object()) {
      parent[last] = std::move(value);
    } else if (parent.is_array()) {
      if (last == "-") {
        parent.push_back(std::move(value));
        continue;
      }
      std::size_t index = 0;
      bool digits = !last.empty() && (last == "0" || last[0] != '0');
      for (char ch : last) digits = digits && ch >= '0' && ch <= '9';
      if (digits && last.size() < 10) index = std::stoul(last);
      if (!digits || last.size() >= 10 || index > parent.size()) {
        rep.error(ptrText, "cannot --set: " + parentText + " is an array of " + std::to_string(parent.size()) +
                               " elements; expected an index in [0, " + std::to_string(parent.size()) +
                               "] or -, got " + json(last).dump());
        continue;
      }
      if (index == parent.size()) parent.push_back(std::move(value));
      else parent[index] = std::move(value);
    } else {
      rep.error(ptrText, "cannot --set: " + parentText + " is " + std::string(parent.type_name()) +
                             " " + detail::describeValue(&parent) + ", not an object or array");
    }
  }
  if (diag.hasErrors()) throw core::InputError(std::move(diag));
}

std::string namedFilesDigest(const nlohmann::json& doc, const std::string& baseDir, const std::vector<std::string>& keys) {
  if (!doc.is_object()) return "";
  std::uint64_t h = resume::fnv(nullptr, 0);  // FNV-1a 64, the checkpoints' hash
  auto fold = [&h](const std::string& bytes) { h = resume::fnv(bytes.data(), bytes.size(), h); };
  bool any = false;
  for (const auto& k : keys) {
    const auto it = doc.find(k);
    if (it == doc.end() || !it->is_string() || it->get_ref<const std::string&>().empty()) continue;
    std::filesystem::path p(it->get_ref<const std::string&>());
    if (p.is_relative() && !baseDir.empty()) p = std::filesystem::path(baseDir) / p;
    std::ifstream in(p, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    fold(k);
    fold(std::string(1, '\0'));
    fold(in ? bytes.str() : std::string("(unreadable)"));
    fold(std::string(1, '\0'));
    any = true;
  }
  if (!any) return "";
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

CaseSpec parseCase(const nlohmann::json& doc, const std::string& file, const std::string& baseDir) {
  core::Diagnostics diag;
  const Reporter rep{file, &diag};
  CaseSpec c;
  c.source = file;
  c.document = doc;
  c.namedFiles = namedFilesDigest(doc, baseDir, {"material", "wall_material"});
  c.world = core::defaultWorldSpec();

  ObjectReader top(rep, &doc, "",
                   {"schema", "description", "material", "wall_material", "contact", "particles", "container",
                    "gravity_m_s2", "solver", "fill", "output"},
                   "a case object");
  if (!top.ok()) throw core::InputError(std::move(diag));
  checkSchema(top, kCaseSchema);

  const core::MaterialSpec particle = readMaterialRef(rep, top.get("material"), "/material", baseDir);
  const core::MaterialSpec wall =
      top.has("wall_material") ? readMaterialRef(rep, top.get("wall_material"), "/wall_material", baseDir) : particle;
  c.world.materials = {particle, wall};

  readContact(rep, top.get("contact"), c.world.contact);
  readParticles(rep, top.get("particles"), c.world.particles);
  c.world.particles.material = 0;
  const double heightLimit = readContainer(rep, top.get("container"), c.world.container);
  c.world.container.wallMaterial = 1;
  if (const json* g = top.get("gravity_m_s2")) {
    if (auto v = detail::readPoint(rep, g, "/gravity_m_s2")) {
      if (v->norm() > 0.0) c.world.gravity = *v;
      else rep.expected("/gravity_m_s2", "a non-zero vector [gx, gy]", g);
    }
  }
  readSolver(rep, top.get("solver"), c.world.solver);
  readFill(rep, top.get("fill"), c.packing, heightLimit);
  readOutput(rep, top.get("output"), c.output);

  // ---- checks across sections, so that a case that cannot run is refused up front ----
  // Particles that do not fit the container (the pour would only time out).
  if (top.has("container") && !diag.hasErrors()) {
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    auto add = [&](const std::vector<core::Vec2>& pts) {
      for (const auto& p : pts) {
        x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
        y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
      }
    };
    if (!c.world.container.interior.empty()) add(c.world.container.interior);
    else
      for (const auto& pl : c.world.container.walls) add(pl.points);
    const double dMax = c.world.particles.size.largest();
    if (x1 > x0 && y1 > y0 && !(dMax < std::min(x1 - x0, y1 - y0)))
      rep.error("/particles/size", "expected particles smaller than the container (" + detail::formatNumber(x1 - x0) +
                                       " m x " + detail::formatNumber(y1 - y0) + " m), got a largest diameter of " +
                                       detail::formatNumber(dMax) + " m");
  }
  // With the model compiled: a user time step above half the contact time cannot resolve
  // a contact (the explicit integration is unstable; above t_c/20 it is only warned about,
  // at compile time), and the pour's particle count (the estimate of core::pourAndSettle,
  // repeated here so that an impossible fill is refused before anything is written).
  if (!diag.hasErrors()) {
    std::shared_ptr<const core::Model> model;
    try {
      model = core::compile(c.world);
    } catch (const core::InputError&) {
      // Reported again, with its context, where the run compiles the model.
    }
    if (model && c.world.solver.timeStep > 0.0) {
      const double limit = 0.5 * model->timeStep.contactTime;
      if (c.world.solver.timeStep > limit)
        rep.expected("/solver/time_step_s",
                     "a time step <= the stability limit t_c/2 = " + detail::formatNumber(limit) +
                         " s (t_c: the contact time; 0 chooses the step automatically)",
                     &doc.at("solver").at("time_step_s"));
    } else if (model && model->dt > 0.5 * model->timeStep.contactTime) {
      // The same limit for a step given as a fraction of t_c (the Rayleigh cap did not
      // bring it below t_c/2): only a fraction below 2 gets here.
      rep.expected("/solver/contact_time_fraction",
                   "a fraction >= 2, the stability limit t_c/2 (the step is t_c / this; t_c = " +
                       detail::formatNumber(model->timeStep.contactTime) + " s)",
                   doc.contains("solver") && doc["solver"].is_object() && doc["solver"].contains("contact_time_fraction")
                       ? &doc["solver"]["contact_time_fraction"]
                       : nullptr);
    }
    if (model && model->timeStep.viscousTangentialRatio > 2.0) {
      // The seed's viscous tangential law: the explicit dashpot cannot damp at this step.
      const double ratio = model->timeStep.viscousTangentialRatio;
      const bool own = doc.contains("material") && doc["material"].is_object() && doc["material"].contains("gamma_s");
      const bool wallGiven = doc.contains("wall_material") && doc["wall_material"].is_object() &&
                        doc["wall_material"].contains("gamma_s");
      const std::string where = own || !wallGiven ? "/material/gamma_s" : "/wall_material/gamma_s";
      rep.error(where, "expected a tangential damping the time step can integrate (gamma_s dt / m_t <= 2; here " +
                           detail::formatNumber(ratio) + " at dt = " + detail::formatNumber(model->dt) +
                           " s): lower gamma_s below " + detail::formatNumber(2.0 / ratio) +
                           " of its value, or the time step (/solver/contact_time_fraction)");
    }
    if (model) {
      const auto& ps = c.world.particles;
      const double rho = model->densityOf(ps.material);
      const double meanArea = core::kPi / 4.0 * ps.size.meanPower(2);
      const double massMean = ps.inertia == core::Inertia::Sphere ? core::kPi / 6.0 * ps.size.meanPower(3) * rho
                                                                  : rho * model->discThickness * meanArea;
      double target = 0.0;
      std::string key;
      if (c.packing.fillHeight > 0.0) {
        std::vector<core::Vec2> poly = c.world.container.interior;
        if (poly.size() < 3) {
          double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
          for (const auto& sg : model->segments)
            for (const core::Vec2& p : {sg.a, sg.b}) {
              x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
              y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
            }
          poly = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
        }
        double yMin = 1e300;
        for (const auto& p : poly) yMin = std::min(yMin, p.y());
        const double level = yMin + c.packing.fillHeight;
        std::vector<core::Vec2> below;  // Sutherland-Hodgman against y <= level
        for (std::size_t k = 0; k < poly.size(); ++k) {
          const core::Vec2& a = poly[k];
          const core::Vec2& b = poly[(k + 1) % poly.size()];
          if (a.y() <= level) below.push_back(a);
          if ((a.y() <= level) != (b.y() <= level)) below.push_back(a + (level - a.y()) / (b.y() - a.y()) * (b - a));
        }
        const double area = below.size() >= 3 ? std::abs(core::polygonArea(below)) : 0.0;
        target = std::ceil(area * 0.82 * 1.12 / meanArea);
        key = "height_m";
      } else if (c.packing.fillMass > 0.0) {
        target = std::round(c.packing.fillMass / massMean);
        key = "mass_kg";
      }
      const std::string ptr = "/fill/" + key;
      const json* given = key.empty() ? nullptr : &doc.at("fill").at(key);
      if (!key.empty() && !(target >= 1.0))
        rep.expected(ptr, "a fill of at least one particle (the mean particle is " + detail::formatNumber(massMean) +
                              " kg, " + detail::formatNumber(ps.size.meanPower(1)) + " m)", given);
      else if (!key.empty() && target > 5e7)
        rep.error(ptr, "the fill needs " + detail::formatNumber(target) +
                           " particles, more than the 5e7 this build allows (got " + detail::describeValue(given) + ")");
    }
  }

  if (diag.hasErrors()) throw core::InputError(std::move(diag));
  return c;
}

nlohmann::json loadJsonDocument(const std::string& path) { return loadJsonOrThrow(path); }

CaseSpec loadCase(const std::string& path, const std::vector<std::string>& sets) {
  json doc = loadJsonOrThrow(path);
  applySets(doc, sets, path);
  const std::string baseDir = std::filesystem::path(path).parent_path().string();
  return parseCase(doc, path, baseDir);
}

}  // namespace bulkshift::assess
