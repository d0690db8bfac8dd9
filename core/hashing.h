#pragma once
// The one hash of the project: FNV-1a 64 of bytes (file contents, names in seeds), and the
// 16-hex-digit form records, manifests and distribution files write it in.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace rrtbench {

inline std::uint64_t fnv1a64(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

/// "%016llx" of a hash.
inline std::string hash_hex(std::uint64_t hash) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash));
  return buf;
}

}  // namespace rrtbench
