// Reflection: what a translated ps.1.x shader reads and writes, and where each resource is
// bound. The Vulkan runtime creates exactly the resources listed here.
//
// Fixed binding convention (the same for every shader, so a host can bind without
// reflection and reflection only says which of the slots are used):
//
//   interpolated inputs   v0 -> location 0, v1 -> location 1, t# -> location 2 + #, all vec4
//   colour output         r0 -> location 0, vec4 (an RGBA8 UNORM target)
//   texture stage s       combined image sampler, set 0, binding s (s = 0..5)
//   uniform block         set 0, binding 8, std140, raw API values (the shader clamps and
//                         quantizes them):
//       offset   0 + 16*i   vec4 c[i]            i = 0..7   (c0..c7)
//       offset 128 + 16*s   vec4 bumpenv[s]      (M00, M01, M10, M11) of stage s
//       offset 224 + 16*s   vec4 bumplum[s]      (LSCALE, LOFFSET, 0, 0) of stage s
//
// Offsets never move; a shader that reads no bump data declares only `c` and its block is
// 128 bytes long, one that reads bump data declares all three members (320 bytes).
// `def` constants are folded into the shader and are not part of the block (D3D9 rule: a
// local definition overrides the API value while the shader is bound).
//
// Texture dimensions are not part of ps.1.x (there is no `dcl`): the bound texture decides.
// They are a variant key (SamplerVariant) chosen by the caller, one compiled shader per key,
// as Wine keys on `tex_types`. Specialization constants (DXVK's way) would need every sampler
// type declared at once and a switch per fetch; a key keeps the generated code straight-line
// and lets reflection state the one descriptor type each binding needs.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "backend/post_shader.h"
#include "frontend/support/result.h"
#include "runtime/include/ps1x/texture_type.h"

namespace ps1x {
struct NumericModel;
namespace ir {
struct Program;
}
}  // namespace ps1x

namespace ps1x::backend {

inline constexpr int kMaxStages = 6;
inline constexpr int kMaxConstants = 8;

inline constexpr uint32_t kDescriptorSet = 0;
inline constexpr uint32_t kUniformBinding = 8;
inline constexpr uint32_t kConstantsOffset = 0;
inline constexpr uint32_t kBumpEnvOffset = 128;
inline constexpr uint32_t kBumpLumOffset = 224;
inline constexpr uint32_t kUniformSizeConstantsOnly = 128;
inline constexpr uint32_t kUniformSizeWithBump = 320;

/// The trace buffer of a traced variant (glsl::Options::trace): set 0, binding 9, std430
/// `vec4 regs[]`, written only by the fragment at the traced pixel. With N instructions:
///
///   regs[0]                      header (1.0 once the traced fragment ran, N, 0, 0)
///   regs[1 + 16*k + slot]        record k: k = 0 after loading the inputs, k = i + 1 after
///                                instruction i (both halves of a co-issued pair show the
///                                state after the pair, as interp::TracePixel does)
///       slot 0..5    r0..r5
///       slot 6..11   t0..t5 (ps.1.0-1.3 texture registers; in ps.1.4 the coordinates TC#)
///       slot 12, 13  v0, v1 after loading
///       slot 14      (texkill flag 0/1, depth, depth written 0/1, 0)
///       slot 15      unused
///   regs[1 + 16*(N+1)]           end state (texkill flag, depth, depth written, 1.0)
///   regs[2 + 16*(N+1)]           the RGBA8 output codes (0..255), when the pixel survives
///
/// A register the shader never touches is not written and keeps the buffer's zero.
inline constexpr uint32_t kTraceBinding = 9;
inline constexpr uint32_t kTraceRecordSlots = 16;
inline constexpr uint32_t kTraceSlotR = 0;
inline constexpr uint32_t kTraceSlotT = 6;
inline constexpr uint32_t kTraceSlotV = 12;
inline constexpr uint32_t kTraceSlotState = 14;
/// vec4 index of record k's first slot.
constexpr uint32_t TraceRecordBase(uint32_t k) {
  return 1 + kTraceRecordSlots * k;
}
/// vec4 count of the trace buffer of a program with `instructions` instructions.
constexpr uint32_t TraceVec4Count(uint32_t instructions) {
  return 3 + kTraceRecordSlots * (instructions + 1);
}

inline constexpr uint32_t kColorInputLocation = 0;     ///< v0; v1 is 1
inline constexpr uint32_t kTexcoordInputLocation = 2;  ///< t0; t# is 2 + #

/// The uniform block when the constants are push constants and the bump data is not: only the
/// bump data, bumpenv[s] at 16*s and bumplum[s] at 96 + 16*s.
inline constexpr uint32_t kBumpOnlyEnvOffset = 0;
inline constexpr uint32_t kBumpOnlyLumOffset = 96;
inline constexpr uint32_t kUniformSizeBumpOnly = 192;

/// A descriptor's set and binding.
struct Slot {
  uint32_t set = kDescriptorSet;
  uint32_t binding = 0;
  bool operator==(const Slot&) const = default;
};

/// What the shader writes to its colour output (backend/glsl/declarations.cc PrintEpilogue).
enum class OutputConversion : uint8_t {
  kUnorm8,    ///< the float nearest Round_even(Saturate(r0) * 255) / 255 (an RGBA8 UNORM target)
  kSaturate,  ///< Saturate(r0), not rounded: the target's own conversion rounds (sRGB, UNORM16)
  kNone,      ///< r0 as the register holds it (a float target)
};

/// Where the generated shader finds its resources. The default is the fixed convention above;
/// every other layout is checked by CheckLayout before it reaches Reflect.
struct Layout {
  std::array<Slot, kMaxStages> textures{Slot{0, 0}, Slot{0, 1}, Slot{0, 2},
                                        Slot{0, 3}, Slot{0, 4}, Slot{0, 5}};
  Slot uniforms{kDescriptorSet, kUniformBinding};
  /// c0..c7 in a push-constant block at push_offset + 16*i instead of the uniform block.
  bool push_constants = false;
  /// With push_constants: the bump data follows the constants in the push-constant block
  /// (bumpenv[s] at push_offset + 128 + 16*s, bumplum[s] at push_offset + 224 + 16*s).
  bool bump_in_push_constants = false;
  uint32_t push_offset = 0;
  uint32_t input_base = 0;   ///< v0 at input_base, v1 at + 1, t# at + 2 + #
  bool flat_colors = false;  ///< v0, v1 declared `flat` (D3DSHADE_FLAT)
  OutputConversion output = OutputConversion::kUnorm8;

  bool operator==(const Layout&) const = default;
  /// The bytes of the push-constant block: 0, 128 (c0..c7) or 320 (with the bump data).
  uint32_t PushBlockSize() const {
    return !push_constants          ? 0
           : bump_in_push_constants ? kUniformSizeWithBump
                                    : kUniformSizeConstantsOnly;
  }
};

/// The variant key: everything about the bound textures that changes the generated code.
struct SamplerVariant {
  std::array<TextureType, kMaxStages> type{TextureType::k2d, TextureType::k2d, TextureType::k2d,
                                           TextureType::k2d, TextureType::k2d, TextureType::k2d};
  /// D3DTTFF_PROJECTED of each stage: 0 = off, or the coordinate count 2, 3 or 4 whose last
  /// component ps.1.0-1.3 `tex` (and texbem's base coordinate) divides by. Ignored in ps.1.4.
  std::array<uint8_t, kMaxStages> projected{};

  bool operator==(const SamplerVariant&) const = default;
};

/// One texture stage the shader uses: sampled, or only reading bump-environment data (bem).
struct StageUse {
  int stage = 0;
  bool sampled = false;  ///< a combined image sampler is declared at `binding`
  uint32_t set = kDescriptorSet;
  uint32_t binding = 0;
  TextureType type = TextureType::k2d;
  uint8_t projected = 0;               ///< the variant's projection count where it applies, else 0
  bool bump_matrix = false;            ///< reads bumpenv[stage] (texbem, texbeml, bem)
  bool bump_luminance = false;         ///< reads bumplum[stage] (texbeml)
  uint32_t bump_matrix_offset = 0;     ///< byte offset in the uniform block, when bump_matrix
  uint32_t bump_luminance_offset = 0;  ///< byte offset in the uniform block, when bump_luminance

  bool operator==(const StageUse&) const = default;
};

/// One API constant c# the shader reads (not overridden by `def`).
struct ConstantUse {
  int index = 0;
  uint32_t offset = 0;  ///< byte offset in the uniform block (16 * index)
  bool operator==(const ConstantUse&) const = default;
};

/// One interpolated input.
struct InputUse {
  enum class Kind : uint8_t { kColor, kTexcoord };
  Kind kind = Kind::kColor;
  int index = 0;  ///< v0/v1: 0/1; t#: #
  uint32_t location = 0;
  uint8_t components = 4;   ///< declared width (always a vec4)
  uint8_t read_mask = 0xF;  ///< components the shader actually reads (bit 0 = x)
  bool flat = false;        ///< declared `flat` (colours under Layout::flat_colors)

  bool operator==(const InputUse&) const = default;
  /// "v0", "v1", "t0" ... "t5".
  std::string Name() const;
};

/// The post-shader steps of the variant (backend/post_shader.h) and where their values are.
/// Their uniforms follow whatever else the uniform block holds (its size without them is
/// BaseUniformSize()), in this order, each present only when the mode reads it:
///   vec4 alpharef    (ALPHAREF 0..255, 0, 0, 0)                      alpha test but never/always
///   vec4 fogcolor    (R, G, B codes 0..255, 0)                       fog
///   vec4 fogparams   (FOGSTART, FOGEND, FOGDENSITY, 0)               linear, exp, exp2
/// The fog input is a vec4 at input location Layout::input_base + 8 (read: x).
struct PostShaderUse {
  PostShader modes;
  uint32_t alpha_ref_offset = 0;   ///< uniform-block offset, when modes.ReadsAlphaRef()
  uint32_t fog_color_offset = 0;   ///< when fog is on
  uint32_t fog_params_offset = 0;  ///< when modes.ReadsFogParams()
  uint32_t fog_location = 0;       ///< when fog is on
  /// Bytes the post-shader uniforms add to the uniform block: 0, 16, 32 or 48.
  uint32_t UniformBytes() const {
    return (modes.ReadsAlphaRef() ? 16u : 0u) + (modes.fog != FogMode::kOff ? 16u : 0u) +
           (modes.ReadsFogParams() ? 16u : 0u);
  }
  bool operator==(const PostShaderUse&) const = default;
};

/// Location of the fog input relative to Layout::input_base (after t5).
inline constexpr uint32_t kFogInputLocation = 8;

/// The trace buffer of a traced variant.
struct TraceUse {
  bool present = false;
  uint32_t set = kDescriptorSet;
  uint32_t binding = kTraceBinding;
  uint32_t size = 0;          ///< bytes: 16 * TraceVec4Count(instructions)
  uint32_t instructions = 0;  ///< N, the records after the initial one
  uint32_t x = 0;             ///< the traced pixel (gl_FragCoord.xy == (x + 0.5, y + 0.5))
  uint32_t y = 0;

  bool operator==(const TraceUse&) const = default;
};

struct Reflection {
  int version_code = 11;  ///< 10..14
  std::string precision;  ///< Describe(NumericModel)
  SamplerVariant variant;

  std::vector<StageUse> stages;        ///< ascending stage number
  std::vector<ConstantUse> constants;  ///< ascending index
  std::vector<InputUse> inputs;        ///< ascending location

  bool has_uniform_block = false;  ///< any constant or bump data is read
  uint32_t uniform_set = kDescriptorSet;
  uint32_t uniform_binding = kUniformBinding;
  /// 0, kUniformSizeConstantsOnly or kUniformSizeWithBump; kUniformSizeBumpOnly when the
  /// constants are push constants and the bump data is not.
  uint32_t uniform_size = 0;

  /// The push-constant block (Layout::push_constants), fragment stage only: bytes
  /// [push_offset, push_offset + push_size). Present when the shader reads a constant or, with
  /// bump_in_push_constants, bump data.
  bool has_push_constants = false;
  bool constants_in_push = false;  ///< ConstantUse::offset is in the push-constant block
  bool bump_in_push = false;       ///< the bump offsets are in the push-constant block
  uint32_t push_offset = 0;
  uint32_t push_size = 0;

  uint32_t output_location = 0;
  OutputConversion output = OutputConversion::kUnorm8;
  bool writes_depth = false;  ///< gl_FragDepth (texdepth, texm3x2depth)
  bool discards = false;      ///< texkill (MayDiscard() also counts the alpha test)
  PostShaderUse post;         ///< alpha test and fog (both off by default)
  TraceUse trace;             ///< present only in a traced variant

  bool operator==(const Reflection&) const = default;

  /// The use of stage `s`, or null.
  const StageUse* FindStage(int s) const;
  /// The use of input v#/t#, or null.
  const InputUse* FindInput(InputUse::Kind kind, int index) const;
  /// Whether API constant c# is read.
  bool ReadsConstant(int index) const;
  /// Whether a fragment may be discarded: texkill, or an alpha test that can fail.
  bool MayDiscard() const { return discards || post.modes.AlphaDiscards(); }
  /// The uniform block's size without the post-shader uniforms (0, 128, 192 or 320).
  uint32_t BaseUniformSize() const {
    return has_uniform_block ? uniform_size - post.UniformBytes() : 0;
  }
};

/// What `program` (valid) reads and writes when translated for `variant` with `layout`
/// (one CheckLayout accepts).
/// `post` (one whose Valid() holds) adds the post-shader uniforms and the fog input.
Reflection Reflect(const ir::Program& program, const NumericModel& model,
                   const SamplerVariant& variant, const Layout& layout = {},
                   const PostShader& post = {});

/// Whether `layout` can be used, given `max_push_size`, the push-constant bytes the caller's
/// device allows (Vulkan guarantees 128). Checks every slot whatever a shader uses: no two
/// stages or a stage and the uniform block share a set and binding, the push-constant block
/// (push_offset a multiple of 16, push_offset + PushBlockSize() within max_push_size), the
/// input locations (input_base + 8 within the 16 locations Vulkan guarantees) and the enums.
/// An error is one sentence naming the field (ErrorKind::kInvalidInput).
Status CheckLayout(const Layout& layout, uint32_t max_push_size);

/// Whether the post-shader modes `post` can be used with `layout`: both enumerations in range,
/// fog only with the kUnorm8 output and with its input location (input_base + 8) within the
/// 16 Vulkan guarantees, and the uniform block's slot free of the stages when the block holds
/// only the post-shader values. An error is one sentence (ErrorKind::kInvalidInput).
Status CheckPostShader(const Layout& layout, const PostShader& post);

/// JSON text of a reflection (the `--reflect FILE` format), pretty-printed, ending in '\n':
///
///   {"version": "ps.1.1", "precision": "fixed8",
///    "inputs": [{"name": "t1", "location": 3, "components": 4, "read": "xy"}],
///    "textures": [{"stage": 1, "sampled": true, "set": 0, "binding": 1, "type": "2d",
///                  "projected": 0, "bumpenv": false, "luminance": false}],
///    "uniforms": {"present": true, "set": 0, "binding": 8, "size": 128,
///                 "constants": [{"name": "c3", "offset": 48}],
///                 "bumpenv": [{"stage": 2, "offset": 160}], "luminance": []},
///    "output": {"location": 0, "format": "rgba8"}, "writes_depth": false, "discards": false,
///    "variant": [{"type": "2d", "projected": 0}, ... six stages]}
///
/// Only a layout other than the default adds anything: "flat": true on a flat input,
/// "format": "saturate" or "float" for the other output conversions, and
/// "push_constants": {"offset": O, "size": S, "constants": B, "bump": B} (the offsets of
/// "uniforms.constants" or of "bumpenv"/"luminance" are then in the push-constant block when
/// the respective flag is true).
///
/// "discards" is texkill's; an alpha test that can fail is told by "alpha_test".
/// Only post-shader modes add "alpha_test": {"func": "greater", "ref_offset": O} (ref_offset
/// only for a function that compares) and "fog": {"mode": "linear", "location": L,
/// "color_offset": O, "params_offset": O} (params_offset only for linear, exp and exp2); the
/// offsets are in the uniform block.
///
/// A traced variant adds "trace": {"set": 0, "binding": 9, "size": ..., "instructions": N,
/// "x": X, "y": Y}.
std::string ReflectionToJson(const Reflection& r);

/// Parses the text ReflectionToJson writes. On failure an ErrorKind::kInvalidInput error.
Result<Reflection> ReflectionFromJson(std::string_view text);

}  // namespace ps1x::backend
