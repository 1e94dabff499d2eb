// The program half of the generator: a random valid ps.1.x program as assembly text, built
// instruction by instruction among the choices the rules leave (generator.h).
#pragma once

#include <string>

#include "runtime/fuzz/generator.h"

namespace ps1x::fuzz::gen {

/// A random valid program of `version` (10..14), drawn from `rng`.
std::string BuildProgram(Rng& rng, int version);

}  // namespace ps1x::fuzz::gen
