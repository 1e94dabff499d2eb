// The byte formats of <ps1x/ps1x_cache.h>: a saved compile result (SaveCompiled) and an entry
// of a cache folder, both little-endian, length-prefixed and ending in an XXH3-64 checksum of
// what precedes it, so that a damaged or truncated file is recognized rather than read.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "frontend/support/result.h"

namespace ps1x::api {

/// A 128-bit content digest (XXH3-128).
using Digest = std::array<uint64_t, 2>;

/// Builds a checksummed byte blob: magic, fields, and the checksum on Finish().
class ByteWriter {
 public:
  explicit ByteWriter(std::string_view magic);
  void U8(uint8_t v) { bytes_.push_back(std::byte(v)); }
  void U32(uint32_t v);
  void U64(uint64_t v);
  void Str(std::string_view s);
  void Words(std::span<const uint32_t> words);
  std::vector<std::byte> Finish();

 private:
  std::vector<std::byte> bytes_;
};

/// Reads what ByteWriter wrote; every read past the end, or a bad checksum or magic, turns the
/// reader to failed() and returns zeros, so callers check once at the end.
class ByteReader {
 public:
  /// Checks the magic and the trailing checksum first.
  ByteReader(std::span<const std::byte> data, std::string_view magic);
  uint8_t U8();
  uint32_t U32();
  uint64_t U64();
  std::string Str();
  std::vector<uint32_t> Words();
  /// A count of items that each take at least `min_bytes`: failed when more could not fit.
  uint64_t Count(size_t min_bytes);
  bool failed() const { return failed_; }
  /// The first problem seen: "too short", "not a ... (bad magic)", "damaged (checksum)".
  const std::string& problem() const { return problem_; }
  bool at_end() const { return pos_ == end_; }
  /// Marks the data as damaged (a value out of its range).
  void Reject(std::string why) { Fail(std::move(why)); }

 private:
  bool Take(size_t n);
  void Fail(std::string why);
  std::span<const std::byte> data_;
  size_t pos_ = 0;
  size_t end_ = 0;  ///< where the checksum starts
  bool failed_ = false;
  std::string problem_;
};

Digest DigestOf(std::span<const std::byte> bytes);
Digest DigestOf(std::string_view text);
/// XXH3-64 of `text`.
uint64_t Hash64(std::string_view text);
/// 32 hex digits.
std::string DigestHex(const Digest& d);

}  // namespace ps1x::api
