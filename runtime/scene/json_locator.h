// Byte offsets of the values of a JSON text, by key path ("textures.1.format"), so scene
// diagnostics can point at a line and column. nlohmann_json's DOM keeps no positions; this
// runs its SAX parser over an iterator that records how far the lexer has read.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>

namespace ps1x::scene {

class JsonLocator {
 public:
  /// Indexes `text` (which must outlive nothing: offsets are copied). Invalid JSON indexes the
  /// prefix before the error.
  explicit JsonLocator(std::string_view text);

  /// Offset of the first byte of the value at `path` ("" is the root); for an object member
  /// that is absent, the offset of the closest enclosing value that exists.
  uint32_t Find(const std::string& path) const;
  /// Whether a value exists at `path`.
  bool Has(const std::string& path) const { return offsets_.count(path) > 0; }

 private:
  std::unordered_map<std::string, uint32_t> offsets_;
};

}  // namespace ps1x::scene
