#pragma once
/// \file checkpoint.hpp
/// Checkpoint and restart: the whole State (with contact history, container pose, energy
/// ledger and RNG) in a versioned binary file with a checksum, written atomically
/// (temporary file + rename). A truncated or altered file is rejected with a clear error.
#include <string>

#include "bulkshift/core/state.hpp"

namespace bulkshift::core {

std::string serialize(const State& s);
/// Throws InputError naming the problem (bad magic, version, truncated, checksum).
State deserialize(const std::string& bytes, const std::string& source = "checkpoint");
void writeCheckpoint(const State& s, const std::string& path);
State readCheckpoint(const std::string& path);
/// Writes `data` to `path` atomically (temp file in the same folder, then rename).
void writeFileAtomic(const std::string& path, const std::string& data);

}  // namespace bulkshift::core
