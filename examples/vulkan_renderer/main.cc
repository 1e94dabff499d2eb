// ps1x in a Vulkan renderer of its own: compiles a ps.1.1 and a ps.1.4 shader with
// ps1x::Compile into the renderer's own resource layout (textures in set 1 from binding 3,
// c0-c7 in push constants, v0 at location 4, flat colours, the colour unrounded for the
// target's conversion), makes the matching vertex shader with ps1x::MakePassThroughVertexShader,
// draws each on a device this program creates (renderer.cc builds the pipeline, descriptor
// sets, push constants, vertex buffer and textures from the reflection and the vertex
// interface), reads the pixels back and compares them with ps1x::RunReference, the
// bit-defined CPU reference, in the fixed8, fixed12 and clamp profiles. Every pixel must agree.
//
// Exit status: 0 when every pixel agrees, 1 when one does not (or on an error), 77 when there
// is no Vulkan device (a skipped test).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "ps1x/ps1x.h"
#include "renderer.h"

namespace {

constexpr int kSize = 16;  // the target, and the texture, are 16 x 16

// Two shaders that read a texture, constants and the diffuse colour. The ps.1.4 one leaves
// [0, 1] between instructions (mul_x4, then a subtraction), so the profiles' register ranges
// show in its pixels.
struct Example {
  const char* name;
  const char* source;
};
const Example kShaders[] = {
    {"diffuse_1_1.psh",
     "ps.1.1\n"
     "tex t0\n"
     "mul r0, t0, c0\n"
     "mad_x2 r0.rgb, v0, c1, r0\n"},
    {"overdrive_1_4.psh",
     "ps.1.4\n"
     "texld r0, t0\n"
     "mul_x4 r2, r0, c0\n"
     "sub r2, r2, c1\n"
     "mad r0, v0, c1, r2\n"},
};
const char* const kPrecisions[] = {"fixed8", "fixed12", "clamp"};

// A 16 x 16 RGBA8 texture of varied codes.
std::shared_ptr<const ps1x::TextureImage> MakeTexture() {
  auto t = std::make_shared<ps1x::TextureImage>();
  t->type = ps1x::TextureType::k2d;
  t->width = t->height = kSize;
  t->format = ps1x::TexelFormat::kRgba8;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      t->codes.insert(t->codes.end(), {double((x * 16 + y * 7) % 256), double((x * y * 3) % 256),
                                       double(255 - x * 16), double(128 + y * 8)});
  return t;
}

// The renderer's resource layout: where its pipeline layout wants each resource.
ps1x::ResourceLayout RendererLayout(const example::Gpu& gpu) {
  ps1x::ResourceLayout layout;
  for (uint32_t s = 0; s < ps1x::kNumStages; ++s) layout.textures[s] = {1, 3 + s};
  layout.uniforms = {2, 0};      // the bump data alone, which these shaders do not read
  layout.push_constants = true;  // c0..c7: 128 bytes at offset 0
  layout.max_push_constant_size = gpu.max_push_constants_size;
  layout.input_location_base = 4;
  layout.flat_colors = true;                          // D3DSHADE_FLAT
  layout.output = ps1x::OutputConversion::kSaturate;  // the target's conversion rounds
  return layout;
}

// The vertex the renderer draws: a position, a diffuse colour and one 2D coordinate set,
// flat shaded (D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX1 | D3DFVF_TEXCOORDSIZE2(0)).
ps1x::VertexOutputs RendererVertex() {
  ps1x::VertexOutputs out;
  out.diffuse = true;
  out.texcoord_components[0] = 2;
  out.flat_shading = true;
  return out;
}

// The draw's inputs, described once for both backends. Texture coordinates run across the
// texture so that each pixel centre falls in the middle of one texel (point sampling then has
// no ties), and the colours and constants are no halfway point of a profile's step. The
// colour is constant: flat shading takes the first vertex's, the reference its gradient.
ps1x::DrawInputs MakeInputs() {
  ps1x::DrawInputs in;
  in.width = in.height = kSize;
  in.texcoords[0] = ps1x::Varying::Gradient({0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1});
  in.colors[0] = ps1x::Varying::Constant({0.35f, 0.6f, 0.8f, 1.0f});
  in.constants[0] = {0.8f, 0.4f, 0.6f, 1.0f};
  in.constants[1] = {0.25f, 0.7f, 0.11f, 0.35f};
  in.stages[0].texture = MakeTexture();
  in.stages[0].filter = ps1x::Filter::kPoint;
  in.stages[0].address = {ps1x::AddressMode::kClamp, ps1x::AddressMode::kClamp,
                          ps1x::AddressMode::kClamp};
  return in;
}

// The shader's interface, as a renderer would log it.
void PrintInterface(const ps1x::Reflection& r, const ps1x::VertexInterface& v) {
  for (const ps1x::InputInfo& i : r.inputs)
    std::printf("    input %s at location %u%s\n", i.name.c_str(), i.location,
                i.flat ? " (flat)" : "");
  for (const ps1x::StageInfo& s : r.stages)
    if (s.sampled)
      std::printf("    stage %d: %s sampler at set %u, binding %u\n", s.stage,
                  std::string(ps1x::TextureTypeName(s.type)).c_str(), s.set, s.binding);
  if (r.has_push_constants)
    std::printf("    push constants: bytes %u to %u of the fragment stage\n",
                r.push_constant_offset, r.push_constant_offset + r.push_constant_size);
  for (const ps1x::ConstantInfo& c : r.constants)
    std::printf("    c%d at %s offset %u\n", c.index,
                r.constants_in_push_constants ? "push-constant" : "uniform-block", c.offset);
  for (const ps1x::VertexAttribute& a : v.attributes)
    std::printf("    vertex attribute %s at location %u, %u floats\n", a.name.c_str(), a.location,
                unsigned(a.components));
}

// How close the reference's colours come to a halfway point of the UNORM8 grid, in codes
// (0.5 is as far as can be). The GPU's conversion of the unrounded colour rounds a tie its
// own way, so the comparison needs every colour clear of one.
constexpr double kTieMargin = 0.001;  // some 60 float steps of Saturate(r0) * 255 near 255
double ClosestToTie(const ps1x::Frame& frame) {
  double closest = 0.5;
  for (const ps1x::Float4& c : frame.color)
    for (float v : c) {
      double x = std::fmin(std::fmax(double(v), 0.0), 1.0) * 255.0;
      closest = std::fmin(closest, std::fabs(x - std::floor(x) - 0.5));
    }
  return closest;
}

}  // namespace

int main() {
  example::Gpu gpu;
  std::string why;
  if (!example::CreateGpu(&gpu, &why)) {
    std::printf("skipped: %s\n", why.c_str());
    return 77;
  }
  std::printf("device: %s\n", gpu.name.c_str());

  const ps1x::DrawInputs inputs = MakeInputs();
  int failures = 0;
  for (const Example& shader : kShaders) {
    for (const char* precision : kPrecisions) {
      ps1x::CompileOptions options;
      options.precision = precision;
      options.layout = RendererLayout(gpu);
      ps1x::CompileResult compiled = ps1x::Compile(shader.source, shader.name, options);
      if (!compiled.ok()) {
        std::fputs(compiled.diagnostics.c_str(), stderr);
        return 1;
      }
      ps1x::VertexInterface vertex =
          ps1x::MakePassThroughVertexShader(compiled.reflection, RendererVertex());
      if (!vertex.ok()) {
        std::fprintf(stderr, "%s: %s [%s]\n", shader.name, vertex.error.c_str(),
                     vertex.code.c_str());
        return 1;
      }
      std::printf("%s in %s (%s): %zu + %zu SPIR-V words\n", shader.name, precision,
                  compiled.reflection.precision.c_str(), compiled.spirv.size(),
                  vertex.spirv.size());
      if (precision == kPrecisions[0]) PrintInterface(compiled.reflection, vertex);

      std::vector<uint8_t> gpu_pixels = example::DrawQuad(gpu, compiled, vertex, inputs);
      ps1x::RunResult reference = ps1x::RunReference(*compiled.shader, inputs);
      if (!reference.ok()) {
        std::fprintf(stderr, "reference: %s\n", reference.error.c_str());
        return 1;
      }

      int differing = 0, max_diff = 0;
      for (size_t p = 0; p < gpu_pixels.size() / 4; ++p) {
        bool differs = false;
        for (size_t c = 0; c < 4; ++c) {
          int d = std::abs(int(gpu_pixels[p * 4 + c]) - int(reference.frame.rgba8[p * 4 + c]));
          if (d > max_diff) max_diff = d;
          differs |= d != 0;
        }
        differing += differs;
      }
      // A uniform image would hide a draw that reads no input at all.
      bool uniform = true;
      for (size_t i = 4; i < gpu_pixels.size(); ++i) uniform &= gpu_pixels[i] == gpu_pixels[i % 4];
      const double tie = ClosestToTie(reference.frame);
      std::printf(
          "  %d of %d pixels differ from the reference (largest difference %d); colours at least "
          "%.4f codes from a tie%s\n",
          differing, kSize * kSize, max_diff, tie, uniform ? ", but the image is uniform" : "");
      if (differing != 0 || uniform || tie < kTieMargin) ++failures;
    }
  }
  example::DestroyGpu(&gpu);
  if (failures == 0)
    std::printf("every draw matches the reference\n");
  else
    std::printf("%d draws do not match the reference\n", failures);
  return failures == 0 ? 0 : 1;
}
