#include "runtime/api/cache_format.h"

// xxHash (libxxhash-dev) as inline functions: nothing to link, for consumers of the static
// library too.
#define XXH_INLINE_ALL
#include <xxhash.h>

#include <cstdio>
#include <cstring>

namespace ps1x::api {
namespace {

uint64_t Checksum(std::span<const std::byte> bytes) {
  return XXH3_64bits(bytes.data(), bytes.size());
}

}  // namespace

ByteWriter::ByteWriter(std::string_view magic) {
  for (char c : magic) bytes_.push_back(std::byte(c));
}

void ByteWriter::U32(uint32_t v) {
  for (int i = 0; i < 4; ++i) bytes_.push_back(std::byte((v >> (8 * i)) & 0xFF));
}

void ByteWriter::U64(uint64_t v) {
  for (int i = 0; i < 8; ++i) bytes_.push_back(std::byte((v >> (8 * i)) & 0xFF));
}

void ByteWriter::Str(std::string_view s) {
  U64(s.size());
  for (char c : s) bytes_.push_back(std::byte(c));
}

void ByteWriter::Words(std::span<const uint32_t> words) {
  U64(words.size());
  for (uint32_t w : words) U32(w);
}

std::vector<std::byte> ByteWriter::Finish() {
  const uint64_t sum = Checksum(bytes_);
  U64(sum);
  return std::move(bytes_);
}

ByteReader::ByteReader(std::span<const std::byte> data, std::string_view magic) : data_(data) {
  if (data.size() < magic.size() + 8) {
    Fail("too short");
    return;
  }
  if (std::memcmp(data.data(), magic.data(), magic.size()) != 0) {
    Fail("bad magic");
    return;
  }
  end_ = data.size() - 8;
  uint64_t stored = 0;
  for (int i = 0; i < 8; ++i) stored |= uint64_t(data[end_ + size_t(i)]) << (8 * i);
  if (stored != Checksum(data.first(end_))) {
    Fail("checksum mismatch");
    return;
  }
  pos_ = magic.size();
}

void ByteReader::Fail(std::string why) {
  if (!failed_) problem_ = std::move(why);
  failed_ = true;
  pos_ = end_;
}

bool ByteReader::Take(size_t n) {
  if (failed_) return false;
  if (end_ - pos_ < n) {
    Fail("truncated");
    return false;
  }
  return true;
}

uint8_t ByteReader::U8() {
  if (!Take(1)) return 0;
  return uint8_t(data_[pos_++]);
}

uint32_t ByteReader::U32() {
  if (!Take(4)) return 0;
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= uint32_t(data_[pos_++]) << (8 * i);
  return v;
}

uint64_t ByteReader::U64() {
  if (!Take(8)) return 0;
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= uint64_t(data_[pos_++]) << (8 * i);
  return v;
}

uint64_t ByteReader::Count(size_t min_bytes) {
  uint64_t n = U64();
  if (failed_) return 0;
  if (min_bytes > 0 && n > (end_ - pos_) / min_bytes) {
    Fail("truncated");
    return 0;
  }
  return n;
}

std::string ByteReader::Str() {
  uint64_t n = Count(1);
  if (!Take(size_t(n))) return {};
  std::string s(reinterpret_cast<const char*>(data_.data() + pos_), size_t(n));
  pos_ += size_t(n);
  return s;
}

std::vector<uint32_t> ByteReader::Words() {
  uint64_t n = Count(4);
  std::vector<uint32_t> words;
  words.reserve(size_t(n));
  for (uint64_t i = 0; i < n && !failed_; ++i) words.push_back(U32());
  return words;
}

Digest DigestOf(std::span<const std::byte> bytes) {
  XXH128_hash_t h = XXH3_128bits(bytes.data(), bytes.size());
  return {h.low64, h.high64};
}

Digest DigestOf(std::string_view text) {
  return DigestOf(std::as_bytes(std::span(text.data(), text.size())));
}

uint64_t Hash64(std::string_view text) {
  return XXH3_64bits(text.data(), text.size());
}

std::string DigestHex(const Digest& d) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(d[1]),
                static_cast<unsigned long long>(d[0]));
  return buf;
}

}  // namespace ps1x::api
