// Diagnostic codes of the ps.1.x lexer and parser (E1xxx). Each code names one kind of
// mistake so that tests and tools can match on it; the message text carries the details.
#pragma once

#include <cstdint>

namespace ps1x::parse_codes {

enum : uint16_t {
  kUnexpectedCharacter = 1001,           ///< a byte that starts no token (NUL, '@', non-ASCII...)
  kUnterminatedComment = 1002,           ///< `/*` without `*/`
  kPreprocessorDirective = 1003,         ///< a `#` the preprocessor did not take
  kMissingVersion = 1004,                ///< no `ps.1.x` line before the first statement
  kUnsupportedVersion = 1005,            ///< `ps.2.0`, `vs.1.1`, `ps.1.9`...
  kDuplicateVersion = 1006,              ///< a second version line
  kUnknownInstruction = 1007,            ///< a mnemonic that is not in the opcode table
  kUnknownInstructionModifier = 1008,    ///< `_pp`, `_x3`...
  kDuplicateInstructionModifier = 1009,  ///< two shifts, or `_sat` twice
  kOperandCount = 1010,                  ///< wrong number of operands for the opcode
  kExpectedOperand = 1011,               ///< something that is not a register where one belongs
  kUnknownRegister = 1012,               ///< `oC0`, `s0`, `x1`...
  kRegisterIndex = 1013,                 ///< `r`, `r999`
  kInvalidWriteMask = 1014,              ///< `.ar`, `.rr`, `.q`, mixed letter sets
  kInvalidSelector = 1015,               ///< `.q`, `.rgbar`, mixed letter sets
  kUnknownSourceModifier = 1016,         ///< `r0_abs`, `r0_foo`
  kInvalidModifierCombination = 1017,    ///< `-r0_dz`, `1 - r0_bx2`, `r0_bias_bx2`
  kModifierOnDestination = 1018,         ///< `-r0`, `r0_bx2`, `r0.a` selector-like use on a dst
  kInvalidNumber = 1019,                 ///< a malformed or out-of-range float literal
  kInvalidDef = 1020,                    ///< `def` operand syntax
  kMisplacedDef = 1021,                  ///< `def` after an instruction or `phase`
  kDuplicatePhase = 1022,                ///< a second `phase`
  kMisplacedCoissue = 1023,   ///< `+` on the first instruction, on `def`/`phase`, after `phase`
  kExpectedEndOfLine = 1024,  ///< a token that starts no statement after a complete one
  kSourceTooLarge = 1025,     ///< the text exceeds the size limit
  kInvalidComplement = 1026,  ///< `2 - r0`, `1 + r0`
  kDefWithoutComma = 1027,    ///< warning: `def c0 1, 0, 0, 1` (no ',' after the register)
  // The preprocessor (frontend/preprocess.h).
  kPreprocessorError = 1030,  ///< a malformed directive, expression or macro use
  kIncludeNotFound = 1031,    ///< an #include that names no readable file
  kIncludeLimit = 1032,       ///< #include nested or repeated past the limits
  kErrorDirective = 1033,     ///< `#error`
  kWarningDirective = 1034,   ///< warning: `#warning`
  kExpansionLimit = 1035,     ///< macro expansion, parenthesis nesting or output too large
};

}  // namespace ps1x::parse_codes
