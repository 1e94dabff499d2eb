// The token reader: a Direct3D 8 pixel shader token stream (ps.1.0 - ps.1.4, §7) to
// the same ir::Program the text parser produces, then the same validator.
//
// Diagnostics point into a disassembly listing of the stream, one line per statement (the
// version token, each comment, def, instruction and phase token, the end token), and print as
//
//   shader.pso:+0x001c: error: register type 4 (RASTOUT) is no ps.1.x register [E6009]
//    +0x001c | add r0, r0, 0xc0e40001
//            |             ^~~~~~~~~~
//
// where +0x001c is the byte offset of the statement's first token and a parameter that does
// not decode is shown as its hex token. Every span of the returned program (instructions,
// operands, defs, the version and phase) points into that listing, so validator messages
// look the same. The stream's well-formedness rules have codes E6xxx (bytecode/codes.h).
// After an error that leaves the stream's structure unknown (an unknown opcode, operands or a
// comment past the end) reading stops; other errors are reported and reading goes on.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/diagnostics.h"
#include "frontend/frontend.h"
#include "frontend/ir/program.h"
#include "frontend/source.h"

namespace ps1x::bytecode {

/// One comment token's payload (the D3DX tools keep constant tables there).
struct Comment {
  uint32_t offset = 0;            ///< byte offset of the comment token in the stream
  std::vector<uint32_t> payload;  ///< the DWORDs after the comment token
};

struct ReadResult {
  std::optional<ir::Program> program;  ///< set when there were no errors
  Diagnostics diagnostics;
  /// The disassembly listing the diagnostics and the program's spans point into; its name is
  /// the name given to the reader.
  std::shared_ptr<SourceFile> listing;
  std::vector<Comment> comments;  ///< in stream order
};

/// Reads and (unless options.skip_validation) validates a token stream.
ReadResult Read(std::string name, std::span<const uint32_t> tokens,
                const FrontendOptions& options = {});
/// The same for the stream's little-endian bytes; also reports a length that is not a
/// multiple of 4.
ReadResult ReadBytes(std::string name, std::string_view bytes, const FrontendOptions& options = {});

}  // namespace ps1x::bytecode
