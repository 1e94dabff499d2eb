// The ps.1.x parser: tokens to an ir::Program, grammar only.
//
// The parser checks what the IR cannot represent or what is plainly not ps.1.x syntax: the
// version line first, `def` before every instruction, one `phase`, operand counts from the
// opcode table, operand, modifier, mask and selector syntax. Everything that depends on the
// version (which registers, modifiers, masks and instructions are legal where) is the
// validator's job (frontend/validate).
//
// Line breaks are blanks, as in Microsoft's assembler: a statement ends where its operand list
// does (an operand not followed by ','), so `ps.1.1 tex t0 mov r0, t0` is three statements and
// a co-issue '+' may end the line before its instruction. After an error the parser skips to
// the next token that starts a statement (a '+', a mnemonic, or a word first on its line that
// is not a register) and goes on, so one run reports many errors (codes in parser_codes.h).
#pragma once

#include "frontend/diagnostics.h"
#include "frontend/ir/program.h"
#include "frontend/source.h"

namespace ps1x {

/// Parses `file`. The returned program is meaningful only if no error was added to `diags`.
ir::Program Parse(const SourceFile& file, Diagnostics& diags);

}  // namespace ps1x
