#pragma once
// Checksums of what a run writes: a checkpoint's datasets and structure, and the files a run
// appends to (docs/geometry-and-output.md, "The checkpoint's header").
#include <cstddef>
#include <cstdint>
#include <string>

namespace crackle {

// 64-bit FNV-1a (Fowler, Noll, Vo; offset basis 14695981039346656037, prime 1099511628211) of
// `n` bytes, continuing from `h`.
inline constexpr std::uint64_t kFnv1aBasis = 14695981039346656037ULL;
std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t h = kFnv1aBasis);

// The first `length` bytes of the file at `path`: their FNV-1a and how many line ends they hold.
// False when the file cannot be opened or holds fewer bytes.
bool filePrefix(const std::string& path, long length, std::uint64_t& hash, long& lines);

}  // namespace crackle
