// ps1x compiler API: compile Direct3D 8 pixel shaders (ps.1.0 - ps.1.4) to GLSL 450 and
// SPIR-V with reflection, and build the vertex interface a compiled shader expects. This is
// the whole of the `compile` component (ps1x::compile); running is in <ps1x/ps1x_run.h>, and
// <ps1x/ps1x.h> includes both.
//
// Rules of the API:
//   - Nothing throws: every function is noexcept. User errors come back as values: compile
//     diagnostics as Message lists (and their formatted text), run failures as a RunStatus and
//     a one-sentence message. Running out of memory is such an error too ("out of memory
//     while compiling 'water.psh'": E5005, or kInvalidInput for a run).
//   - Only the C++ standard library is included here. Vulkan types appear only in
//     <ps1x/ps1x_vulkan.h>, which an application includes to hand over its own device.
//   - Compile() creates no Vulkan object: reflection and SPIR-V need no device and no driver.
//   - Every function is re-entrant; a Device may be used by one thread at a time.
//
// The resource interface of a generated shader is chosen by CompileOptions::layout
// (ResourceLayout) and reported by Reflection. The default layout: colour inputs v0/v1 at
// locations 0/1, texture coordinates t# at location 2 + #, the colour output at location 0
// (rounded to the RGBA8 UNORM grid), texture stage s as a combined image sampler at set 0
// binding s, and one std140 uniform block at set 0 binding 8 holding c0..c7 at offset 16 * i,
// the bump-environment matrices at 128 + 16 * s and the luminance parameters at 224 + 16 * s.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ps1x_export.h"
#include "texture_type.h"

namespace ps1x {

inline constexpr int kVersionMajor = 0;
inline constexpr int kVersionMinor = 1;
inline constexpr int kVersionPatch = 0;

/// "0.1.0".
PS1X_API const char* VersionString() noexcept;

inline constexpr int kNumStages = 6;     ///< texture stages 0..5
inline constexpr int kNumConstants = 8;  ///< c0..c7
inline constexpr int kNumColors = 2;     ///< v0, v1
inline constexpr int kNumTexcoords = 6;  ///< texture-coordinate sets 0..5

using Float4 = std::array<float, 4>;

// ---------------------------------------------------------------------------------------------
// Diagnostics

/// One compiler diagnostic, located in the shader text. For a token stream (CompileBytecode)
/// the text is the stream's disassembly listing, one line per statement, and
/// `stream_offset` is the byte offset of the statement's first token.
struct Message {
  enum class Severity : uint8_t { kError, kWarning, kNote };
  Severity severity = Severity::kError;
  std::string code;     ///< "E2003", "W2301"; empty for a note
  std::string file;     ///< the file name given to Compile, or the #include file it is in
  uint32_t line = 1;    ///< 1-based
  uint32_t column = 1;  ///< 1-based, counting bytes
  uint32_t begin = 0;   ///< byte range [begin, end) of `file`'s text the message points at
  uint32_t end = 0;
  std::string text;            ///< lower-case, one sentence, no final period
  std::vector<Message> notes;  ///< further locations (severity kNote)
  int64_t stream_offset = -1;  ///< token-stream input: byte offset of the token; else -1
};

// ---------------------------------------------------------------------------------------------
// Numeric model

enum class RoundingMode : uint8_t {
  kNearestEven,  ///< ties to even (roundEven)
  kNearestUp,    ///< floor(v + 0.5)
  kTowardZero,   ///< trunc(v)
  kFloor,        ///< floor(v)
};

/// The ps.1.x number format both executors emulate: each register write is clamped to
/// [range_min, range_max] (when clamp_range) and then rounded to a multiple of 1 / scale
/// (when scale > 0). Named profiles: "float", "clamp", "fixed8", "fixed12"; "default" picks
/// fixed8 for ps.1.0-1.3 and fixed12 for ps.1.4; custom lists such as
/// "range=8,step=1/4096,round=even" are accepted too.
///
/// An explicit profile (CompileOptions::numeric) must have: `name` one of the four names or
/// "custom"; `scale` 0 or a whole number from 1 to 2^24 (step = 1/N, as in the custom
/// lists); `rounding` a RoundingMode; and with clamp_range, range_min < range_max, neither
/// NaN, at most one of them infinite (and only on its own side). Compile rejects any other
/// profile with E5004 naming the field. The range fields are unused without clamp_range. A
/// profile whose fields differ from those of its name's profile (for the shader's version)
/// is reported as "custom", with every field in Reflection::precision.
struct NumericProfile {
  std::string name = "float";  ///< profile name, or "custom"
  bool clamp_range = false;
  float range_min = -3.402823466e38f;
  float range_max = 3.402823466e38f;
  float scale = 0;  ///< 1 / step; 0 = no quantization
  RoundingMode rounding = RoundingMode::kNearestEven;
  bool quantize_register_writes = false;
  bool quantize_constants = false;
  bool quantize_color_inputs = false;
  bool quantize_texture_fetches = false;
  bool quantize_texcoords = false;
  bool quirk_coissued_cnd_selects_src1 = false;  ///< ps.1.0-1.3 co-issued cnd
  bool quirk_texbeml_clamp_luminance = false;    ///< texbeml luminance clamped to [0, 1]
};

/// Resolves a precision text for a shader version (10..14). On failure returns nullopt and
/// sets `error` (when not null) to a one-sentence message.
PS1X_API std::optional<NumericProfile> ResolvePrecision(std::string_view precision,
                                                        int version_code,
                                                        std::string* error = nullptr) noexcept;

// ---------------------------------------------------------------------------------------------
// Compiling

// TextureType (the dimension of the texture bound at a stage), TextureTypeName and
// ParseTextureType are defined in <ps1x/texture_type.h>, included above.

/// A macro for the preprocessor, as `-D NAME=VALUE` on the command line.
struct MacroDefine {
  std::string name;
  std::string value = "1";
};

/// Reads the file an `#include` names instead of the file system: `name` as written between
/// the quotes or brackets, `system` for the <...> form, `includer` the name of the including
/// file as diagnostics show it. On success sets `path` (the name diagnostics will show for the
/// file; equal paths are the same file) and `text`; otherwise returns false with a reason in
/// `error`. Called on the thread that runs Compile.
using IncludeCallback =
    std::function<bool(const std::string& name, bool system, const std::string& includer,
                       std::string* path, std::string* text, std::string* error)>;

/// A descriptor's set and binding.
struct DescriptorSlot {
  uint32_t set = 0;
  uint32_t binding = 0;
  bool operator==(const DescriptorSlot&) const = default;
};

/// What the shader writes to its colour output (r0 is the pixel colour).
enum class OutputConversion : uint8_t {
  /// Saturate(r0) rounded to the UNORM8 grid in the shader: the float nearest
  /// Round_even(Saturate(r0) * 255) / 255, which an RGBA8 UNORM target stores as exactly the
  /// reference's code whatever its own rounding of ties. The default.
  kUnorm8,
  /// Saturate(r0), not rounded: the target's conversion rounds (an sRGB target encodes the
  /// linear value; a UNORM8 target rounds to nearest, its ties its own).
  kSaturate,
  /// r0 as the numeric model leaves it, outside [0, 1] too: for a float target.
  kNone,
};

/// Where a generated shader finds its resources (docs/embedding.md, "Resource layout").
/// The default is the fixed layout at the top of this header. Compile checks the layout on its
/// own, whatever the shader uses, and rejects a bad one with E5007 naming the field.
struct ResourceLayout {
  /// The combined image sampler of each texture stage; no two may share a slot, nor share the
  /// uniform block's.
  std::array<DescriptorSlot, kNumStages> textures{DescriptorSlot{0, 0}, DescriptorSlot{0, 1},
                                                  DescriptorSlot{0, 2}, DescriptorSlot{0, 3},
                                                  DescriptorSlot{0, 4}, DescriptorSlot{0, 5}};
  /// The std140 uniform block (constants and bump data, or only the bump data with
  /// push_constants).
  DescriptorSlot uniforms{0, 8};
  /// c0..c7 in a fragment-stage push-constant block, c# at push_constant_offset + 16 * #
  /// (128 bytes). The bump data then stays in the uniform block, which holds only it:
  /// BUMPENVMAT of stage s at 16 * s, [LSCALE, LOFFSET] at 96 + 16 * s (192 bytes).
  bool push_constants = false;
  /// With push_constants: the bump data follows the constants in the push-constant block
  /// (matrices at push_constant_offset + 128 + 16 * s, luminance at + 224 + 16 * s; 320 bytes,
  /// more than Vulkan's guaranteed 128) and there is no uniform block.
  bool bump_in_push_constants = false;
  /// Byte offset of c0 in the push-constant range; a multiple of 16.
  uint32_t push_constant_offset = 0;
  /// The push-constant bytes the target device allows (its maxPushConstantsSize; Vulkan
  /// guarantees 128): push_constant_offset + the block's size must fit.
  uint32_t max_push_constant_size = 128;
  /// Location of v0; v1 is at + 1 and t# at + 2 + #. At most 8, so that t5 fits in the 16
  /// locations Vulkan guarantees.
  uint32_t input_location_base = 0;
  /// D3DSHADE_FLAT: v0 and v1 are declared `flat` (Vulkan's provoking vertex is the first, as
  /// in Direct3D). Texture coordinates are always interpolated.
  bool flat_colors = false;
  OutputConversion output = OutputConversion::kUnorm8;

  bool operator==(const ResourceLayout&) const = default;
};

/// The alpha test after the shader (D3DRS_ALPHATESTENABLE and D3DRS_ALPHAFUNC), numbered as
/// D3DCMPFUNC. The pixel is discarded unless `A op ALPHAREF` holds, A being the UNORM8 code of
/// its alpha, Round_even(Saturate(r0.a) * 255) (docs/post-shader.md).
enum class AlphaFunc : uint8_t {
  kOff = 0,  ///< no alpha test (D3DRS_ALPHATESTENABLE false)
  kNever = 1,
  kLess = 2,
  kEqual = 3,
  kLessEqual = 4,
  kGreater = 5,
  kNotEqual = 6,
  kGreaterEqual = 7,
  kAlways = 8,
};

/// Pixel fog after the shader (docs/post-shader.md), numbered as D3DFOGMODE: a fog factor f
/// from the fog input d (DrawInputs::fog), quantized to the code F = Round_even(255 *
/// clamp(f, 0, 1)), blends each of R, G, B with the fog colour on the 8-bit grid:
/// (C F + G (255 - F) + 127) / 255 in integers. Alpha is unchanged.
enum class FogMode : uint8_t {
  kOff = 0,
  kExp = 1,     ///< f = exp(-FOGDENSITY d)
  kExp2 = 2,    ///< f = exp(-(FOGDENSITY d)^2)
  kLinear = 3,  ///< f = (FOGEND - d) / (FOGEND - FOGSTART)
  kFactor = 4,  ///< f = d: the input is the fog factor (vertex fog, oFog)
};

/// Texel formats; raw codes are listed lowest bits first, as in Vulkan.
enum class TexelFormat : uint8_t {
  kRgba8,     ///< [R, G, B, A] 0..255
  kV8u8,      ///< [U, V] -128..127
  kQ8w8v8u8,  ///< [U, V, W, Q] -128..127
  kX8l8v8u8,  ///< [U, V, L, X]: U, V -128..127; L, X 0..255
  kL6v5u5,    ///< [U, V, L]: U, V -16..15; L 0..63
  kV16u16,    ///< [U, V] -32768..32767
  kR16,       ///< [R] 0..65535
  kL16,       ///< [L] 0..65535, replicated
  kRgba32f,   ///< [R, G, B, A] float
};

enum class Filter : uint8_t { kPoint, kLinear };
enum class AddressMode : uint8_t { kWrap, kClamp, kMirror, kBorder };

/// What every draw of a shader keeps of one texture stage (CompileOptions::known_stages): the
/// bound texture's format, and the sampler's filter, address modes and border colour.
struct KnownStage {
  TexelFormat format = TexelFormat::kRgba8;
  Filter filter = Filter::kPoint;
  std::array<AddressMode, 3> address{AddressMode::kWrap, AddressMode::kWrap,
                                     AddressMode::kWrap};  ///< u, v, w
  Float4 border{0, 0, 0, 0};

  bool operator==(const KnownStage&) const = default;
};

struct CompileOptions {
  /// Macros for the C preprocessor, which runs first when the source has a `#` directive
  /// line or when macros are given (docs/assembler-syntax.md).
  std::vector<MacroDefine> defines;
  /// Folders searched by `#include` ("x" is first looked up beside the including file).
  std::vector<std::string> include_dirs;
  /// When set, reads every `#include` instead of the file system (include_dirs is unused).
  IncludeCallback include;
  /// A profile name, "default" or a custom list (see NumericProfile). Ignored when `numeric`
  /// is set.
  std::string precision = "default";
  /// An explicit numeric model; takes precedence over `precision`.
  std::optional<NumericProfile> numeric;
  /// The texture type bound at each stage (the sampler dimension of the generated code).
  std::array<TextureType, kNumStages> texture_types{TextureType::k2d, TextureType::k2d,
                                                    TextureType::k2d, TextureType::k2d,
                                                    TextureType::k2d, TextureType::k2d};
  /// D3DTTFF_PROJECTED of each stage: 0 = off, else the coordinate count 2, 3 or 4 whose last
  /// component ps.1.0-1.3 `tex` (and texbem's base coordinate) divides by.
  std::array<uint8_t, kNumStages> projected{};
  /// Report the rules the DX8.1 runtime does not enforce as errors instead of warnings.
  bool strict = false;
  /// Produce GLSL (and reflection). Off: only the front end runs (enough for RunReference).
  bool emit_glsl = true;
  /// Produce SPIR-V (needs emit_glsl).
  bool emit_spirv = true;
  /// Validate the SPIR-V with SPIRV-Tools (Vulkan 1.0 rules).
  bool validate_spirv = true;
  /// Descriptor sets and bindings, push constants, input locations, flat colours and the
  /// output conversion of the generated shader.
  ResourceLayout layout;
  /// Read the program without checking the per-version rules (as Microsoft's assembler's
  /// skip-validation flag): only `ir` and `bytecode` are produced, and emit_glsl must be off
  /// (an unvalidated program never reaches the GLSL writer; asking for it is an error).
  bool skip_validation = false;

  // Code generation
  /// Leave out a register write's range clamp and quantization where the value analysis
  /// proves that they cannot change the value (docs/value-analysis.md). Off (`ps1x compile
  /// --no-optimize`): every write keeps them; the pixels are the same either way.
  bool optimize = true;
  /// The alpha-test function and the fog mode change the generated code; their values
  /// (DrawInputs::alpha_ref, fog_color, fog_start, fog_end, fog_density) are uniforms. Fog
  /// needs the kUnorm8 output and input_location_base at most 7 (its input is at + 8); Compile
  /// rejects other values with E5009.
  AlphaFunc alpha_func = AlphaFunc::kOff;
  FogMode fog = FogMode::kOff;
  /// c# values known when compiling (SetPixelShaderConstant values that never change): each
  /// set one that the program does not `def` is compiled in, loaded as the reference loads it,
  /// instead of being read from the uniform block, and the value analysis knows it exactly
  /// (docs/value-analysis.md). A draw must then set the same values: RunVulkan and
  /// RunReference refuse a DrawInputs::constants entry whose loaded value differs. Part of
  /// the ShaderKey and of a saved shader.
  std::array<std::optional<Float4>, kNumConstants> constants{};
  /// Inputs that hold one value in every draw (DrawInputs::colors / texcoords given as
  /// Varying::Constant of it, or left out for Direct3D's default of that value): each set one
  /// that the shader reads is compiled in (a colour loaded as the reference loads it) and is no
  /// input of the shader, so Reflection::inputs leaves it out and the draw binds no varying;
  /// the value analysis knows it exactly. Each component must be finite (else E5010).
  /// RunVulkan and RunReference refuse a draw whose input is not that value. Part of the
  /// ShaderKey and of a saved shader.
  std::array<std::optional<Float4>, kNumColors> known_colors{};
  std::array<std::optional<Float4>, kNumTexcoords> known_texcoords{};
  /// Stages whose texture format, filter, address modes and border colour every draw keeps:
  /// the value analysis bounds what their fetches return (docs/value-analysis.md, "Facts of a
  /// draw") and leaves out the clamps that cannot act. RunVulkan and RunReference refuse a draw
  /// whose stage binds no texture or differs. Part of the ShaderKey and of a saved shader.
  std::array<std::optional<KnownStage>, kNumStages> known_stages{};
};

/// One texture stage the shader uses: sampled, or only reading bump-environment data.
struct StageInfo {
  int stage = 0;
  bool sampled = false;  ///< a combined image sampler is declared at (set, binding)
  uint32_t set = 0;
  uint32_t binding = 0;
  TextureType type = TextureType::k2d;
  uint8_t projected = 0;
  bool bump_matrix = false;     ///< reads the stage's BUMPENVMAT (texbem, texbeml, bem)
  bool bump_luminance = false;  ///< reads BUMPENVLSCALE / LOFFSET (texbeml)
  /// Byte offsets in the uniform block, or in the push-constant range when
  /// Reflection::bump_in_push_constants.
  uint32_t bump_matrix_offset = 0;
  uint32_t bump_luminance_offset = 0;
};

/// One API constant c# the shader reads (one set by `def` is folded into the code).
struct ConstantInfo {
  int index = 0;
  /// Byte offset in the uniform block, or in the push-constant range when
  /// Reflection::constants_in_push_constants.
  uint32_t offset = 0;
};

/// One interpolated input.
struct InputInfo {
  enum class Kind : uint8_t { kColor, kTexcoord };
  Kind kind = Kind::kColor;
  int index = 0;     ///< v0/v1: 0/1; t#: #
  std::string name;  ///< "v0", "t3"
  uint32_t location = 0;
  uint8_t components = 4;   ///< declared width (a vec4)
  uint8_t read_mask = 0xF;  ///< components actually read (bit 0 = x)
  bool flat = false;        ///< declared `flat` (v0, v1 with ResourceLayout::flat_colors)
};

/// What the generated shader reads and writes, and where each resource is bound.
struct PS1X_API Reflection {
  int version_code = 11;                ///< 10..14
  std::string precision;                ///< the profile's canonical text
  std::vector<StageInfo> stages;        ///< ascending stage number
  std::vector<ConstantInfo> constants;  ///< ascending index
  std::vector<InputInfo> inputs;        ///< ascending location
  bool has_uniform_block = false;
  uint32_t uniform_set = 0;
  uint32_t uniform_binding = 8;
  /// 0, 128 (constants only), 320 (with bump data), or 192 (bump data only, when the
  /// constants are push constants).
  uint32_t uniform_size = 0;
  /// The fragment-stage push-constant range the shader declares: bytes
  /// [push_constant_offset, push_constant_offset + push_constant_size), present when it reads a
  /// constant (or bump data kept there). A VkPushConstantRange of the pipeline layout must
  /// cover it.
  bool has_push_constants = false;
  bool constants_in_push_constants = false;  ///< ConstantInfo::offset is a push-constant offset
  bool bump_in_push_constants = false;       ///< so are the StageInfo bump offsets
  uint32_t push_constant_offset = 0;
  uint32_t push_constant_size = 0;  ///< 128, or 320 with the bump data
  uint32_t output_location = 0;
  OutputConversion output = OutputConversion::kUnorm8;
  bool writes_depth = false;  ///< gl_FragDepth (texdepth, texm3x2depth)
  bool discards = false;      ///< texkill, or an alpha test that can fail
  /// The post-shader steps and where their values go, in the uniform block after its other
  /// members (uniform_size includes them): vec4 (ALPHAREF, 0, 0, 0) at alpha_ref_offset for
  /// the functions that compare; vec4 (R, G, B codes of FOGCOLOR, 0) at fog_color_offset
  /// with fog; vec4 (FOGSTART, FOGEND, FOGDENSITY, 0) at fog_params_offset for linear, exp and
  /// exp2. The fog input is a vec4 (read: x) at fog_location, input_location_base + 8.
  AlphaFunc alpha_func = AlphaFunc::kOff;
  FogMode fog = FogMode::kOff;
  uint32_t alpha_ref_offset = 0;
  uint32_t fog_color_offset = 0;
  uint32_t fog_params_offset = 0;
  uint32_t fog_location = 0;

  const StageInfo* FindStage(int stage) const noexcept;
  const InputInfo* FindInput(std::string_view name) const noexcept;
  bool ReadsConstant(int index) const noexcept;
};

/// A compiled shader, shared by the run functions. Opaque.
class Shader;

struct CompileResult {
  /// Set when there was no error (warnings allowed).
  std::shared_ptr<const Shader> shader;
  std::vector<Message> messages;  ///< errors, warnings and their notes, in source order
  std::string diagnostics;        ///< the formatted text: FILE:LINE:COL: error: ... [E1234]
  size_t errors = 0;
  size_t warnings = 0;

  /// 10..14 (major * 10 + minor) once the version line or token was read, also when the
  /// compile failed after it; 0 when there is none.
  int version_code = 0;
  NumericProfile numeric;       ///< the resolved model
  std::string ir;               ///< canonical ps.1.x text of the program
  std::string glsl;             ///< GLSL 450 for Vulkan (when emit_glsl)
  std::vector<uint32_t> spirv;  ///< SPIR-V 1.0 words (when emit_spirv)
  Reflection reflection;        ///< when emit_glsl
  std::string reflection_json;  ///< the `ps1x compile --reflect` format
  /// The program's Direct3D 8 token stream, as Microsoft's assembler writes it (version token
  /// first, end token last; `ps1x compile --emit bytecode`).
  std::vector<uint32_t> bytecode;
  /// Token-stream input: the payload of each comment token, in stream order (the D3DX tools
  /// keep a constant table there); empty for text.
  std::vector<std::vector<uint32_t>> comments;
  /// Why `bytecode` is empty although the program was read: a program read with
  /// skip_validation that breaks the version rules may have no token stream (tex and texld
  /// share an opcode, as do texcoord and texcrd, and the version decides which it is).
  /// Empty when there is a token stream or no program.
  std::string bytecode_error;

  bool ok() const { return errors == 0 && shader != nullptr; }
};

/// Compiles ps.1.x assembly. `file_name` names the text in diagnostics. A source larger
/// than 64 MiB is rejected (E1025) before any of it is copied or read.
PS1X_API CompileResult Compile(std::string_view source, std::string_view file_name,
                               const CompileOptions& options = {}) noexcept;

/// Compiles a Direct3D 8 pixel shader token stream (what an application hands
/// CreatePixelShader: version token, instructions, end token), with the same result,
/// diagnostics and reflection as text. Malformed streams get E6xxx diagnostics located by
/// byte offset (Message::stream_offset).
PS1X_API CompileResult CompileBytecode(std::span<const uint32_t> tokens, std::string_view file_name,
                                       const CompileOptions& options = {}) noexcept;
/// The same for the stream's little-endian bytes (a length that is not a multiple of 4 is an
/// error).
PS1X_API CompileResult CompileBytecode(std::span<const std::byte> bytes, std::string_view file_name,
                                       const CompileOptions& options = {}) noexcept;

/// The forms of shader input CompileInput reads (docs/bytecode.md).
enum class InputFormat : uint8_t {
  kAuto,      ///< recognised by content, as below
  kText,      ///< ps.1.x assembly (Compile)
  kBytecode,  ///< a binary token stream, little-endian (CompileBytecode)
  kHex,       ///< a C-style list of 32-bit hex tokens ("0xffff0101, ..."; a whole declaration
              ///< `static const DWORD ps[] = { ... };` reads too), E6030 for a bad entry
};

/// Compiles a shader file's contents in any of its forms, with the diagnostics of the form read
/// (text: the text; tokens: the stream's disassembly listing, or the hex text for a bad hex
/// list). kAuto reads a binary token stream when the first little-endian token is a version
/// token (0xFFFF01xx, and vertex shader or later versions, so that they are named as such), a
/// hex list when the first thing after white space and comments is `0x` or `{` or a `{` is
/// followed by `0x`, and text otherwise.
PS1X_API CompileResult CompileInput(std::string_view contents, std::string_view file_name,
                                    InputFormat format = InputFormat::kAuto,
                                    const CompileOptions& options = {}) noexcept;

/// A token stream as the body of a C array (`ps1x compile --emit bytecode-hex`): `0x`-prefixed
/// lower-case 8-digit numbers separated by ", ", one line per statement (the version token,
/// each instruction with its parameters, the end token), every line but the last ending in a
/// comma. Empty for no tokens (or when out of memory).
PS1X_API std::string BytecodeHex(std::span<const uint32_t> tokens) noexcept;

/// A token stream as its little-endian bytes (`ps1x compile --emit bytecode`).
PS1X_API std::string BytecodeBytes(std::span<const uint32_t> tokens) noexcept;

/// SPIR-V assembly text of `words`, or nullopt with `error` set.
PS1X_API std::optional<std::string> DisassembleSpirv(const std::vector<uint32_t>& words,
                                                     std::string* error = nullptr) noexcept;

// ---------------------------------------------------------------------------------------------
// The vertex side: what the fragment shader expects, and a pass-through vertex shader

/// What the application's vertex stage produces, in Direct3D 8 terms (an FVF's D3DFVF_DIFFUSE,
/// D3DFVF_SPECULAR and D3DFVF_TEXCOORDSIZEn, or a vertex shader's oD0, oD1, oT#), and the
/// shade mode.
struct VertexOutputs {
  bool diffuse = true;    ///< oD0, the source of v0
  bool specular = false;  ///< oD1, the source of v1
  /// Per texture-coordinate set: 0 = not produced, else its component count 1..4.
  std::array<uint8_t, kNumTexcoords> texcoord_components{};
  /// D3DSHADE_FLAT: the colours of a triangle are its first vertex's. The fragment shader
  /// must have been compiled with ResourceLayout::flat_colors to match.
  bool flat_shading = false;

  bool operator==(const VertexOutputs&) const = default;
};

/// One vertex attribute the pass-through vertex shader reads. Fixed locations, whatever the
/// fragment shader: position 0, diffuse 1, specular 2, texture-coordinate set k at 3 + k; only
/// those the fragment shader needs are declared.
struct VertexAttribute {
  std::string name;  ///< "position", "diffuse", "specular", "texcoord0" .. "texcoord5"
  uint32_t location = 0;
  uint8_t components = 4;  ///< float, vec2, vec3 or vec4 (any format of that many components)
};

/// One fragment-shader input as the vertex shader writes it.
struct VertexVarying {
  std::string name;  ///< "v0", "t3" (Reflection::inputs)
  uint32_t location = 0;
  uint8_t components = 4;  ///< always a vec4, as the fragment shader declares it
  bool flat = false;
  /// Index into VertexInterface::attributes, or -1 when the vertex outputs lack it and the
  /// shader writes Direct3D's default `value` instead.
  int attribute = -1;
  Float4 value{0, 0, 0, 1};
};

/// The interface between the vertex stage and a compiled fragment shader, and a vertex shader
/// that implements it (docs/embedding.md, "The vertex side").
struct VertexInterface {
  std::vector<VertexAttribute> attributes;  ///< ascending location, position first
  std::vector<VertexVarying> varyings;      ///< ascending location, one per fragment input
  std::string glsl;                         ///< GLSL 450 vertex shader, entry point main
  std::vector<uint32_t> spirv;              ///< its SPIR-V 1.0 words (when emit_spirv)
  std::string code;                         ///< "E5008" when the outputs do not fit
  std::string error;                        ///< one sentence, empty on success

  bool ok() const { return error.empty(); }
};

struct VertexShaderOptions {
  bool emit_spirv = true;
  bool validate_spirv = true;  ///< SPIRV-Tools, Vulkan 1.0 rules
};

/// The vertex interface of the shader `fragment` describes (CompileResult::reflection) for the
/// vertex outputs `outputs`, with a pass-through vertex shader: gl_Position is the position
/// attribute (already in Vulkan clip space), each colour is saturated per vertex (Direct3D
/// clamps oD0/oD1 before iterating them), each coordinate set is widened to a vec4 with
/// (y, z, w) defaults (0, 0, 1), and an input the vertex outputs lack gets Direct3D's default:
/// v0 (1, 1, 1, 1), v1 (0, 0, 0, 0), t# (0, 0, 0, 1). Errors (E5008): a component count above
/// 4, or a shade mode the fragment shader was not compiled for.
PS1X_API VertexInterface
MakePassThroughVertexShader(const Reflection& fragment, const VertexOutputs& outputs,
                            const VertexShaderOptions& options = {}) noexcept;

}  // namespace ps1x
