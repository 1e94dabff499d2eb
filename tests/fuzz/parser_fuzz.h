// Invariants the front end keeps on any input, shared by the libFuzzer target and its replay
// test.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace ps1x::fuzz {

/// Compiles `data` as shader text (parse only, then parse + validate) and checks: no crash,
/// diagnostics spans inside the text, and for a program without errors: Verify() is clean,
/// the printed text parses back to an equal program and prints identically. Returns a
/// description of the first broken invariant, or an empty string.
std::string CheckParserInvariants(const uint8_t* data, size_t size);

}  // namespace ps1x::fuzz
