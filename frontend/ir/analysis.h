// What a program reads and writes, per texture stage (and the texture coordinate set of the
// same number) and per register, derived from the opcode table (opcodes.def). The reflection,
// the GLSL writer's lowering, the interpreter, the validator, the scene loader and the
// divergence tracer ask these questions here instead of switching over opcodes.
//
// The functions take programs that ir::Verify accepts (verify.h).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "frontend/ir/program.h"

namespace ps1x::ir {

/// Texture stages and texture coordinate sets of ps.1.x (t0-t5 in ps.1.4).
inline constexpr int kNumStages = 6;
/// Constant registers c0-c7.
inline constexpr int kNumConstantRegisters = 8;
/// Colour inputs v0-v1.
inline constexpr int kNumColorRegisters = 2;

/// Maps output channels `channels` (bit i = channel i) through swizzle `s` to the source
/// components they read.
WriteMask ThroughSwizzle(Swizzle s, WriteMask channels);

/// Components of its destination register the instruction writes: the write mask for kMasked
/// rows, all four for kWhole and kReserved rows (a reserved register counts as written for
/// the read-after-write rules), none otherwise.
WriteMask WrittenMask(const Instruction& inst);

/// Whether the instruction leaves a new value in its destination register (kMasked, kWhole).
bool WritesRegister(const Instruction& inst);

/// Whether the destination operand names a register the instruction reads or writes: false
/// for nop, the pads and texm3x2depth (kReserved), and ps.1.0-1.3 texkill, whose operand
/// selects a coordinate set.
bool UsesDstRegister(const Instruction& inst, int version_code);

/// Output channels whose values the sources feed (column src_read): the write mask, or the
/// fixed components dp3 (rgb), dp4 (all), bem (rg), texld/texcrd (rgb) and the ps.1.0-1.3
/// texture instructions (all) read.
WriteMask SourceChannels(const Instruction& inst);

/// Components of the register of source `j` that the instruction reads.
WriteMask SourceReadMask(const Instruction& inst, int j);

/// What a program does with one texture stage and the coordinate set of the same number.
struct StageAccess {
  bool sampled = false;  ///< some instruction fetches from the stage
  /// A ps.1.0-1.3 fetch (tex, texbem, texbeml) that D3DTTFF_PROJECTED divides.
  bool projectable_fetch = false;
  /// A ps.1.0-1.3 `tex` reads the coordinate components its stage's texture type addresses
  /// (u; u, v; or u, v, w), on top of `coord_mask`.
  bool coords_by_texture_type = false;
  uint8_t coord_mask = 0;       ///< coordinate components read (bit 0 = x ... bit 3 = w)
  bool bump_matrix = false;     ///< texbem, texbeml or bem read its bump-environment matrix
  bool bump_luminance = false;  ///< texbeml reads its luminance scale and offset
};

/// What a whole program reads and writes.
struct Access {
  std::array<StageAccess, kNumStages> stages{};
  /// Components of each colour input its sources read (texture instructions read all four).
  std::array<WriteMask, kNumColorRegisters> color_read{};
  /// Constant registers read as a source (`def`ined or not).
  std::array<bool, kNumConstantRegisters> const_read{};
  /// Per register file (indexed by RegFile), bit i: register i is an operand the program
  /// reads or writes (sources, and the destination where UsesDstRegister()).
  std::array<uint8_t, 4> registers{};
  bool reads_colors = false;     ///< some source is a v#
  bool reads_texcoords = false;  ///< a texture instruction, or a t# source
  bool writes_depth = false;     ///< texdepth or texm3x2depth
  bool discards = false;         ///< texkill
};

/// Computes the Access of a program.
Access Analyze(const Program& program);

/// Whether one of instructions [0, end) writes the fragment depth.
bool WritesDepthBefore(const Program& program, size_t end);
/// Whether the program writes the fragment depth.
bool WritesDepth(const Program& program);

}  // namespace ps1x::ir
