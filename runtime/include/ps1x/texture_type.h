// ps1x::TextureType, the dimension of the texture bound at a stage: the one definition used by
// the public API, the GLSL writer's reflection, the texture model, the interpreter and the
// Vulkan runtime.
//
// It lives in the public include set (installed as <ps1x/texture_type.h>, included by
// <ps1x/ps1x.h>) because the public header must stay usable alone: it depends on nothing but
// the C++ standard library, so the libraries below the API (backend/, runtime/texture/) include
// it as "runtime/include/ps1x/texture_type.h" and no mapping between enums is needed.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace ps1x {

/// Dimension of the texture bound at a stage. ps.1.x declares none, so the application
/// states it, and one compiled shader serves one choice per stage.
enum class TextureType : uint8_t { k1d, k2d, k3d, kCube };

/// "1d", "2d", "3d", "cube".
constexpr std::string_view TextureTypeName(TextureType type) noexcept {
  switch (type) {
    case TextureType::k1d:
      return "1d";
    case TextureType::k2d:
      return "2d";
    case TextureType::k3d:
      return "3d";
    case TextureType::kCube:
      return "cube";
  }
  return "2d";
}

/// Parses "1d", "2d", "3d" (also "volume"), "cube"; nullopt for anything else.
constexpr std::optional<TextureType> ParseTextureType(std::string_view name) noexcept {
  if (name == "1d") return TextureType::k1d;
  if (name == "2d") return TextureType::k2d;
  if (name == "3d" || name == "volume") return TextureType::k3d;
  if (name == "cube") return TextureType::kCube;
  return std::nullopt;
}

}  // namespace ps1x
