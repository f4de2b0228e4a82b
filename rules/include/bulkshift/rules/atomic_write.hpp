#pragma once
/// \file atomic_write.hpp
/// Writes a file atomically: a temporary file in the same directory, flushed and fsync'ed,
/// then renamed over the target. A reader sees the old file or the new one, never half of one.
#include <filesystem>
#include <string_view>

namespace bulkshift::rules {

/// Throws std::runtime_error naming the path and the system error when it cannot write.
void writeFileAtomic(const std::filesystem::path& path, std::string_view content);

}  // namespace bulkshift::rules
