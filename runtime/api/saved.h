// The work behind SaveCompiled() and LoadCompiled(), for the cache folder too (which loads
// its own entries without validating their SPIR-V again: they are checksummed and were
// validated when compiled).
#pragma once

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "ps1x/ps1x.h"

namespace ps1x::api {

std::vector<std::byte> SaveResult(const CompileResult& result);
CompileResult LoadResult(std::span<const std::byte> data, std::string_view name,
                         bool validate_spirv);

}  // namespace ps1x::api
