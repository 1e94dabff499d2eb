// Invariants the token reader keeps on any input, shared by the libFuzzer target and its
// replay test.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace ps1x::fuzz {

/// Reads `data` as a binary token stream (without and with validation) and in the form its
/// content suggests (text, tokens or a hex list), and checks: no crash, every diagnostic span
/// inside its file, a program exactly when there is no error, and for a program: Verify() is
/// clean, writing it and reading the tokens back gives an equal program and the same tokens,
/// a stream without comment tokens is written back unchanged, and its printed text parses
/// back to an equal program. Returns a description of the first broken invariant, or "".
std::string CheckBytecodeInvariants(const uint8_t* data, size_t size);

}  // namespace ps1x::fuzz
