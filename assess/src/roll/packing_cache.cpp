// The packings one sweep's runs share (roll.hpp: PackingCache, packingKey).
#include "bulkshift/assess/roll.hpp"

namespace bulkshift::assess {

void PackingCache::expect(const std::string& key) {
  std::lock_guard<std::mutex> l(m_mutex);
  ++m_uses[key];
}

std::shared_ptr<const PackingCache::Entry> PackingCache::find(const std::string& key) const {
  std::lock_guard<std::mutex> l(m_mutex);
  const auto it = m_entries.find(key);
  return it == m_entries.end() ? nullptr : it->second;
}

void PackingCache::poured(const std::string& key, Entry entry) {
  std::lock_guard<std::mutex> l(m_mutex);
  ++m_pours;
  const auto u = m_uses.find(key);
  // Kept only for another run (this one still counts), once, and within the bound.
  if (u == m_uses.end() || u->second <= 1 || m_entries.count(key) || m_entries.size() >= kMaxEntries) return;
  m_entries.emplace(key, std::make_shared<const Entry>(std::move(entry)));
}

void PackingCache::release(const std::string& key) {
  std::lock_guard<std::mutex> l(m_mutex);
  const auto u = m_uses.find(key);
  if (u == m_uses.end()) return;
  if (--u->second <= 0) {
    m_uses.erase(u);
    m_entries.erase(key);
  }
}

std::size_t PackingCache::size() const {
  std::lock_guard<std::mutex> l(m_mutex);
  return m_entries.size();
}

int PackingCache::pours() const {
  std::lock_guard<std::mutex> l(m_mutex);
  return m_pours;
}

std::string packingKey(const nlohmann::json& caseDocument) {
  nlohmann::json d = caseDocument;
  if (d.is_object()) {
    d.erase("wave");
    d.erase("margins");
    if (d.contains("cargo") && d["cargo"].is_object()) {
      d["cargo"].erase("mode");
      d["cargo"].erase("frozen_model");
    }
  }
  return d.dump();
}

}  // namespace bulkshift::assess
