// FNV-1a of bytes and of a file's first bytes (see crackle/checksum.hpp).
#include "crackle/checksum.hpp"

#include <algorithm>
#include <fstream>
#include <vector>

namespace crackle {

std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ULL;
  }
  return h;
}

bool filePrefix(const std::string& path, long length, std::uint64_t& hash, long& lines) {
  std::ifstream in(path, std::ios::binary);
  if (!in || length < 0) return false;
  hash = kFnv1aBasis;
  lines = 0;
  std::vector<char> buffer(1 << 16);
  for (long left = length; left > 0;) {
    const long n = std::min<long>(left, static_cast<long>(buffer.size()));
    if (!in.read(buffer.data(), n)) return false;
    hash = fnv1a64(buffer.data(), static_cast<std::size_t>(n), hash);
    lines += std::count(buffer.begin(), buffer.begin() + n, '\n');
    left -= n;
  }
  return true;
}

}  // namespace crackle
