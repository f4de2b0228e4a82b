#pragma once
/// \file hash.hpp
/// FNV-1a (64 bit) content hashes of rule files, as 16 lower-case hex digits. Not a
/// cryptographic hash: it identifies the exact bytes a report was produced with.
#include <cstdint>
#include <string>
#include <string_view>

namespace bulkshift::rules {

inline constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
/// FNV-1a 64 over the bytes, continuing from `h` (pass kFnvOffset to start).
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = kFnvOffset);
/// 16 hex digits, lower case.
std::string hex64(std::uint64_t h);

}  // namespace bulkshift::rules
