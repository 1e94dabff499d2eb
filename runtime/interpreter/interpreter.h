// The reference interpreter: runs one ir::Program under a NumericModel over a W x H image on
// the CPU, with the exact float32 semantics of semantics.h. Pixels are executed in tiles
// (structure of arrays: one instruction over a tile of pixels at a time, by kernels chosen
// once per program) and the tiles are spread over a pool of threads; the result does not
// depend on the tile size, the vector width or the thread count (docs/interpreter.md).
//
// Inputs are explicit per-pixel arrays, so a cross-check can feed the interpolated values the
// GPU captured, or a gradient the interpreter evaluates itself (the scene files' form); an
// absent array reads a constant value everywhere.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "backend/post_shader.h"
#include "frontend/ir/program.h"
#include "frontend/semantics/numeric_model.h"
#include "frontend/semantics/value_analysis.h"
#include "runtime/texture/texture.h"

namespace ps1x::interp {

// The texture model's types that appear in the interpreter's interface.
using tex::Float4;
using tex::kMaxStages;
using tex::StageArray;
using tex::StageState;

/// A bilinear gradient over a W x H image, the scene files' form: at pixel (x, y),
/// u = (x + 0.5f) / W, v = (y + 0.5f) / H and, per channel, dx = TR - TL, dy = BL - TL,
/// a = u * dx, b = v * dy, s = TL + a, value = s + b, every operation a float32 operation in
/// exactly this order (no fused multiply-add). These are exactly scene::Input::At's values.
struct Gradient {
  Float4 top_left{};
  Float4 top_right{};
  Float4 bottom_left{};

  /// The value at pixel (x, y) of a width x height image.
  Float4 At(int x, int y, int width, int height) const;
};

/// One interpolated input: W*H values in row-major order (pixel (x, y) at y * W + x); when
/// `pixels` is empty, `gradient` evaluated at every pixel where it is set; else `value` at
/// every pixel. A gradient gives the same bits as the array of its values, without the
/// array's memory traffic.
struct PixelInput {
  std::span<const Float4> pixels;
  Float4 value{0, 0, 0, 1};
  std::optional<Gradient> gradient;
};

inline constexpr int kNumColors = 2;     ///< v0, v1
inline constexpr int kNumTexcoords = 6;  ///< TC(0) .. TC(5)
inline constexpr int kNumConstants = 8;  ///< c0 .. c7

struct Inputs {
  int width = 1;
  int height = 1;
  /// v0 and v1. Defaults are Direct3D's for a vertex without colours: diffuse (1, 1, 1, 1),
  /// specular (0, 0, 0, 0). Saturated (and quantized) on load, see semantics.h.
  std::array<PixelInput, kNumColors> colors{PixelInput{{}, {1, 1, 1, 1}, {}},
                                            PixelInput{{}, {0, 0, 0, 0}, {}}};
  /// Texture-coordinate sets TC(0)..TC(5). Default (0, 0, 0, 1): missing components take the
  /// D3D defaults z = 0, w = 1 (callers fill partial coordinates the same way).
  std::array<PixelInput, kNumTexcoords> texcoords{};
  /// API constants c0..c7 (SetPixelShaderConstant); the program's `def`s override them.
  std::array<Float4, kNumConstants> constants{};
  StageArray stages{};
  /// The colour a discarded (texkill, alpha test) pixel keeps.
  Float4 clear{0, 0, 0, 0};
  /// The steps after the shader (post_shader.h): fog, then the alpha test; off by default.
  backend::PostShader post{};
  backend::PostValues post_values{};
  /// The fog input d (x), when fog is on.
  PixelInput fog{{}, {0, 0, 0, 0}, {}};
};

/// Which executor runs the program; both give the same bits (docs/interpreter.md).
enum class Engine : uint8_t {
  /// The program planned once into kernels, run over tiles of pixels with SIMD loops.
  kTiled,
  /// One instruction at a time over a batch of 64 pixels with a loop per lane (what
  /// TracePixel runs; the reference the tiled executor is tested against).
  kSimple,
};

struct Options {
  /// Threads to split the image over; 0 = std::thread::hardware_concurrency(). The result
  /// does not depend on it.
  int threads = 0;
  Engine engine = Engine::kTiled;
  /// kTiled: use the kernels of the baseline instruction set (SSE2 on x86-64) even where the
  /// CPU has wider vectors (AVX2), e.g. to test both against each other.
  bool baseline_simd = false;
  /// Whether Output::color (r0 as floats) is written. A caller that reads only rgba8,
  /// `discarded` and `depth` may turn it off: `color` is then left empty, and every other
  /// member is as it would be.
  bool write_color = true;
  /// kTiled: leave out each range clamp (or side of one) and quantization that the value
  /// analysis (frontend/semantics/value_analysis.h) proves cannot change the value, with the
  /// draw's constants known, as the scene runner's GLSL does. The pixels are the same either
  /// way; false runs every step the model enables, as kSimple always does.
  bool optimize = true;
};

struct Output {
  int width = 0;
  int height = 0;
  /// r0 after the last instruction, unclamped, before fog (the clear colour for a discarded
  /// pixel); empty when Options::write_color is off.
  std::vector<Float4> color;
  /// The UNORM8 render-target value: semantics.h OUTPUT, fogged when fog is on (the clear
  /// colour, converted the same way, for a discarded pixel).
  std::vector<std::array<uint8_t, 4>> rgba8;
  /// 1 where texkill or the alpha test discarded the pixel.
  std::vector<uint8_t> discarded;
  /// Whether the program writes depth (texdepth, texm3x2depth); `depth` is empty otherwise.
  bool depth_written = false;
  std::vector<float> depth;
};

/// The inputs that hold one value at every pixel (sem::DrawFacts::colors, texcoords): those
/// with neither a pixel array nor a gradient, all four components finite. The scene runner
/// compiles them into the GLSL; the tiled executor's plan assumes them.
sem::DrawFacts KnownInputs(const Inputs& inputs);

/// Runs `program` over the image. Returns an empty string on success, else a one-sentence
/// message (an input array of the wrong size, a program the interpreter cannot run such as an
/// out-of-range register); `out` is then left empty.
std::string Run(const ir::Program& program, const NumericModel& model, const Inputs& inputs,
                Output* out, const Options& options = {});

/// The register file of one pixel.
struct RegisterFile {
  std::array<Float4, 6> r{};  ///< r0..r5
  std::array<Float4, 6> t{};  ///< t0..t5 (ps.1.0-1.3 texture registers; TC(n) in ps.1.4)
  std::array<Float4, 2> v{};  ///< v0, v1 after the load rules
  std::array<Float4, 8> c{};  ///< c0..c7 after def, clamp and quantization

  /// The register `reg` names, or null when its index is outside the file.
  const Float4* Find(ir::Register reg) const {
    switch (reg.file) {
      case ir::RegFile::kTemp:
        return reg.index < r.size() ? &r[reg.index] : nullptr;
      case ir::RegFile::kTexture:
        return reg.index < t.size() ? &t[reg.index] : nullptr;
      case ir::RegFile::kInput:
        return reg.index < v.size() ? &v[reg.index] : nullptr;
      case ir::RegFile::kConst:
        return reg.index < c.size() ? &c[reg.index] : nullptr;
    }
    return nullptr;
  }
};

/// One step of a trace: the state after instruction `index` of the program. For the first
/// half of a co-issued pair the registers are shown after the whole pair has been written
/// (both halves read the state before the pair).
struct TraceStep {
  size_t index = 0;
  RegisterFile registers;
  bool discarded = false;
  bool depth_written = false;
  float depth = 0;
};

struct Trace {
  RegisterFile initial;          ///< after loading the inputs, before the first instruction
  std::vector<TraceStep> steps;  ///< one per instruction, in program order
  Float4 color{};                ///< final r0
  std::array<uint8_t, 4> rgba8{};
  bool discarded = false;
  bool depth_written = false;
  float depth = 0;
};

/// Runs the program for the single pixel (x, y) of `inputs` and records the register file
/// after every instruction. The values are bit-identical to those of Run for that pixel.
std::string TracePixel(const ir::Program& program, const NumericModel& model, const Inputs& inputs,
                       int x, int y, Trace* trace);

/// Whether the program writes depth (contains texdepth or texm3x2depth).
bool WritesDepth(const ir::Program& program);

}  // namespace ps1x::interp
