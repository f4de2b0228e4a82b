// Problems, units, FNV-1a hashes and the atomic file writer (problems.hpp, units.hpp,
// hash.hpp, atomic_write.hpp).
#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "bulkshift/rules/atomic_write.hpp"
#include "bulkshift/rules/hash.hpp"
#include "bulkshift/rules/problems.hpp"
#include "bulkshift/rules/units.hpp"

namespace bulkshift::rules {

std::string Problem::str() const {
  std::string s = file.empty() ? std::string("<input>") : file;
  s += ": ";
  s += pointer.empty() ? std::string("/") : pointer;
  s += ": " + reason;
  return s;
}

std::string Problems::str() const {
  std::string s;
  for (const auto& p : items) {
    if (!s.empty()) s += '\n';
    s += p.str();
  }
  return s;
}

// ---- units ----------------------------------------------------------------------------
bool Unit::dimensionless() const {
  for (int e : exp)
    if (e != 0) return false;
  return true;
}
Unit Unit::operator*(const Unit& o) const {
  Unit u;
  for (std::size_t i = 0; i < exp.size(); ++i) u.exp[i] = exp[i] + o.exp[i];
  return u;
}
Unit Unit::operator/(const Unit& o) const {
  Unit u;
  for (std::size_t i = 0; i < exp.size(); ++i) u.exp[i] = exp[i] - o.exp[i];
  return u;
}
std::string Unit::str() const {
  std::string num, den;
  for (std::size_t i = 0; i < exp.size(); ++i) {
    if (exp[i] == 0) continue;
    std::string& part = exp[i] > 0 ? num : den;
    if (!part.empty()) part += '.';
    part += kBaseUnits[i];
    const int a = exp[i] > 0 ? exp[i] : -exp[i];
    if (a != 1) part += std::to_string(a);
  }
  if (num.empty() && den.empty()) return std::string(1, '1');
  std::string out = num.empty() ? std::string(1, '1') : num;
  if (!den.empty()) {
    out.push_back('/');
    out.append(den);
  }
  return out;
}

namespace {
bool parseProduct(std::string_view t, int sign, Unit& u) {
  if (t.empty()) return false;
  if (t == "1") return true;
  std::size_t i = 0;
  while (i <= t.size()) {
    const std::size_t j = t.find('.', i);
    const std::string_view tok = t.substr(i, j == std::string_view::npos ? std::string_view::npos : j - i);
    if (tok.empty()) return false;
    std::size_t k = tok.size();
    while (k > 0 && tok[k - 1] >= '0' && tok[k - 1] <= '9') --k;
    const std::string_view sym = tok.substr(0, k), ex = tok.substr(k);
    int e = 1;
    if (!ex.empty()) {
      if (ex.size() > 1) return false;
      e = ex[0] - '0';
      if (e < 2) return false;
    }
    bool found = false;
    for (std::size_t b = 0; b < kBaseUnits.size(); ++b)
      if (kBaseUnits[b] == sym) {
        u.exp[b] += sign * e;
        found = true;
      }
    if (!found) return false;
    if (j == std::string_view::npos) break;
    i = j + 1;
  }
  return true;
}
}  // namespace

std::optional<Unit> parseUnit(std::string_view text) {
  Unit u;
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos) {
    if (!parseProduct(text, +1, u)) return std::nullopt;
    return u;
  }
  if (text.find('/', slash + 1) != std::string_view::npos) return std::nullopt;
  if (!parseProduct(text.substr(0, slash), +1, u) || !parseProduct(text.substr(slash + 1), -1, u)) return std::nullopt;
  if (text.substr(slash + 1) == "1") return std::nullopt;
  return u;
}

// ---- hashes ---------------------------------------------------------------------------
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}
std::string hex64(std::uint64_t h) {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

// ---- atomic write ---------------------------------------------------------------------
void writeFileAtomic(const std::filesystem::path& path, std::string_view content) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path tmp =
      path.string() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1));
  auto fail = [&](const char* what) {
    const std::string err = std::strerror(errno);
    std::filesystem::remove(tmp);
    throw std::runtime_error(path.string() + ": cannot write (" + what + "): " + err);
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("open");
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      fail("write");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    ::close(fd);
    fail("fsync");
  }
  if (::close(fd) != 0) fail("close");
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("rename");
}

}  // namespace bulkshift::rules
