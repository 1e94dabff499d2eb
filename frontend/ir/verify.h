// The validity check of an ir::Program, at two levels:
//   - structure: what every producer (parser, bytecode reader, the passes that rewrite a
//     program) guarantees and every consumer may assume, whatever the version rules say;
//   - executable: what the executors (the interpreter and the GLSL writer) assume of a program
//     the validator (frontend/validate) accepted: every instruction exists in its version,
//     registers exist and are writable where written, co-issued pairs and texm sequences are
//     complete. The validator's rules are stricter; this level is what execution needs.
// The front end checks its result (structure; executable once validated), every
// transformation checks its output, and the executors check their input here.
#pragma once

#include <string>
#include <vector>

#include "frontend/ir/program.h"
#include "frontend/source.h"

namespace ps1x::ir {

enum class VerifyLevel {
  kStructure,
  kExecutable,
};

/// One broken invariant: where (the instruction, operand or `def`; empty when the program as
/// a whole is at fault) and what, as one lower-case sentence.
struct Problem {
  Span span;
  std::string message;
};

/// Every broken invariant (empty when the program is well formed).
///
/// kStructure:
///   - the version is 1.0 ... 1.4;
///   - every opcode is in the table, `has_dst` and `num_src` match its row;
///   - register files are r/v/c/t, write masks are non-empty 4-bit masks, source modifiers
///     are D3D codes 0..10, result shifts are in [-3, 3];
///   - `phase_index` is -1 or in [0, instructions.size()];
///   - no co-issue flag on the first instruction or on the first one after the phase marker.
/// kExecutable, in addition:
///   - `def` registers are c0-c7;
///   - every instruction exists in the program's version;
///   - register indices exist in the largest file of any version (r0-r5, v0-v1, c0-c7,
///     t0-t5);
///   - no write to v# or c#, nor to t# in ps.1.4; texkill tests an r# or a t#;
///   - ps.1.4 arithmetic does not read t#;
///   - a co-issued instruction is arithmetic and follows one arithmetic instruction that is
///     not co-issued itself (nop is neither);
///   - ps.1.0-1.3: each texm3x2/texm3x3 terminator follows its pads (with nothing but nop
///     between them), on the registers right below its own.
std::vector<Problem> VerifyProgram(const Program& program,
                                   VerifyLevel level = VerifyLevel::kStructure);

/// The messages of VerifyProgram(), each prefixed by the instruction it concerns.
std::vector<std::string> Verify(const Program& program,
                                VerifyLevel level = VerifyLevel::kStructure);

/// For programs ps1x itself vouches for (the front end's result, a transformation's output):
/// stops with an internal error (PS1X_UNREACHABLE) naming `producer` and the first problem
/// when the program breaks an invariant of `level`.
void CheckValid(const Program& program, VerifyLevel level, const char* producer);

}  // namespace ps1x::ir
