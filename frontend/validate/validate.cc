#include "frontend/validate/validate.h"

#include "frontend/validate/context.h"

namespace ps1x {

void Validate(const ir::Program& program, const ValidateOptions& options, Diagnostics& diags) {
  const int v = program.version.code();
  if (program.version.major != 1 || v < 10 || v > 14) {
    // The parser and the bytecode reader accept only 1.0-1.4; an IR built elsewhere may not.
    diags.AddError(program.version_span, validate_codes::kUnsupportedVersion,
                   "ps." + std::to_string(program.version.major) + "." +
                       std::to_string(program.version.minor) +
                       " is not a ps.1.x version; use ps.1.0 to ps.1.4");
    return;
  }
  validate::Context ctx(program, options, diags);
  // Per-instruction operand rules first; the whole-program rules after them skip instructions
  // whose opcode does not exist in the version.
  validate::CheckRegisters(ctx);
  validate::CheckModifiers(ctx);
  validate::CheckStructure(ctx);
  validate::CheckCoissue(ctx);
  validate::CheckTextureBlock(ctx);
  validate::CheckDataFlow(ctx);
}

}  // namespace ps1x
