// Diagnostic codes of the GLSL writer (E30xx). The SPIR-V step uses E31xx
// (backend/spirv/compiler.h).
#pragma once

#include <cstdint>

namespace ps1x::glsl {

enum Code : uint16_t {
  kUnsupportedProgram = 3001,  ///< the program is outside what ps.1.x allows (not validated)
  kInvalidVariant = 3002,      ///< a sampler variant value that no texture can have
};

}  // namespace ps1x::glsl
