// A short fingerprint of a text, FNV-1a 64 bit in hex: stable across builds and platforms (unlike
// std::hash), for recognising a sweep point's scene or a run learnt from.
#pragma once
#include <fmt/format.h>

#include <cstdint>
#include <string>
#include <string_view>

namespace granflux {

inline std::string fingerprint(std::string_view text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  return fmt::format("{:016x}", h);
}

}  // namespace granflux
