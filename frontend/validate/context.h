// Shared state and small queries of the validator's checks (one file per concern).
#pragma once

#include <string>
#include <vector>

#include "frontend/diagnostics.h"
#include "frontend/ir/program.h"
#include "frontend/validate/codes.h"
#include "frontend/validate/validate.h"

namespace ps1x::validate {

namespace codes = ::ps1x::validate_codes;

/// Number of r#/t# slots the data-flow tables keep; any valid index is below it.
inline constexpr int kMaxRegisters = 8;

struct Context {
  Context(const ir::Program& p, const ValidateOptions& o, Diagnostics& d);

  const ir::Program& program;
  const ValidateOptions& options;
  Diagnostics& diags;
  int version;  ///< 10..14
  /// usable[i]: instruction i exists in this version. Later checks skip the others so that a
  /// misplaced opcode yields one diagnostic, not a cascade.
  std::vector<bool> usable;

  bool Is14() const { return version == 14; }
  const ir::Instruction& At(size_t i) const { return program.instructions[i]; }
  size_t size() const { return program.instructions.size(); }

  Diagnostic& Error(Span span, uint16_t code, std::string message);
  /// A rule the D9 documentation states but the DX8.1 runtime does not enforce (§10): a
  /// warning, or an error under ValidateOptions::strict_d9.
  Diagnostic& D9Rule(Span span, uint16_t code, std::string message);
  /// "ps.1.3"
  std::string VersionName() const;
};

/// "r0", "t3", "c7", "v1".
std::string RegName(ir::Register reg);
/// ".rgb", ".a" (empty for the full mask).
std::string MaskName(ir::WriteMask mask);
/// "r", "g", "b", "a" joined: "rg", "a".
std::string ComponentNames(ir::WriteMask mask);

/// Maximum register index + 1 of `file` in a version (§2.1).
int RegisterCount(ir::RegFile file, int version);

/// Components of its destination register an instruction writes (texkill and texdepth none).
ir::WriteMask WrittenMask(const ir::Instruction& ins);
/// Components of register `ins.src[j]` that the instruction reads (§10 read masks): the output
/// channels it computes, mapped through the swizzle.
ir::WriteMask ReadMask(const ir::Instruction& ins, int j);
/// Maps output channels `channels` through swizzle `s` to the source components they read.
ir::WriteMask ThroughSwizzle(ir::Swizzle s, ir::WriteMask channels);

bool IsTexmPad(ir::Opcode op);
/// texm3x2tex, texm3x2depth.
bool IsTexm3x2End(ir::Opcode op);
/// texm3x3tex, texm3x3, texm3x3spec, texm3x3vspec.
bool IsTexm3x3End(ir::Opcode op);
bool IsTexbem(ir::Opcode op);
bool IsNegating(ir::SrcMod mod);
std::string_view Mnemonic(const ir::Instruction& ins);

void CheckRegisters(Context& ctx);
void CheckModifiers(Context& ctx);
void CheckStructure(Context& ctx);
void CheckCoissue(Context& ctx);
void CheckTextureBlock(Context& ctx);
void CheckDataFlow(Context& ctx);

}  // namespace ps1x::validate
