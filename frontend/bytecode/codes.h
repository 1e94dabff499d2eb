// Diagnostic codes of the token-stream front end (E6xxx): one code per rule a Direct3D 8
// pixel shader token stream can break (§7), and the syntax of hex token lists.
#pragma once

#include <cstdint>

namespace ps1x::bytecode_codes {

enum : uint16_t {
  kShortStream = 6001,          ///< fewer than 4 bytes: not even a version token
  kPartialToken = 6002,         ///< the length is not a multiple of 4
  kMissingEnd = 6003,           ///< the stream ends without the end token 0x0000ffff
  kDataAfterEnd = 6004,         ///< tokens after the end token
  kCommentPastEnd = 6005,       ///< a comment's length runs past the end of the stream
  kUnknownOpcode = 6006,        ///< an opcode that is no ps.1.x instruction
  kMissingParameterBit = 6007,  ///< a parameter token without bit 31
  kReservedBits = 6008,         ///< reserved or ps.2.0+ bits set in a token
  kRegisterType = 6009,         ///< a register type that ps.1.x pixel shaders do not have
  kRegisterNumber = 6010,       ///< a register number beyond every ps.1.x register file
  kOperandsPastEnd = 6011,      ///< an instruction's operands run past the end of the stream
  kNotPixelShader1x = 6012,     ///< the version token is not ps.1.0 ... ps.1.4
  kResultShift = 6013,          ///< a result shift that is not x2/x4/x8/d2/d4/d8
  kSourceModifier = 6014,       ///< a source modifier code that is not a ps.1.x one
  kEmptyWriteMask = 6015,       ///< a destination that writes no component
  kInvalidDef = 6016,           ///< def of a register other than c#, a partial mask or a NaN/inf
  kMisplacedDef = 6017,         ///< def after an instruction or the phase token
  kDuplicatePhase = 6018,       ///< a second phase token
  kMisplacedCoissue = 6019,     ///< co-issue bit on an instruction that has no partner
  kInstructionExpected = 6020,  ///< a parameter token (bit 31) where an instruction belongs
  kStreamTooLarge = 6021,       ///< more than 64 MiB of tokens
  kHexSyntax = 6030,            ///< a hex token list with something other than 32-bit numbers
};

}  // namespace ps1x::bytecode_codes
