// One draw of a fragment shader over a full-screen quad, on a headless Context, with readback
// of everything a cross-check needs:
//
//   colour     R8G8B8A8_UNORM, W x H, row 0 at the top (D3D's and Vulkan's convention).
//   depth      D32_SFLOAT when the shader writes depth; cleared to 1.0, depth test ALWAYS
//              with writes on, so every surviving fragment stores exactly its gl_FragDepth
//              (a discarded pixel keeps 1.0).
//   discarded  when the shader may discard: a stencil aspect is cleared to 0 and every
//              fragment that survives the shader writes 1 (stencil test ALWAYS, op REPLACE).
//              Discarded fragments update nothing (the shader has no early fragment tests),
//              so stencil 0 marks exactly the discarded pixels, which also keep the clear
//              colour. One draw, no second pass.
//   inputs     the interpolated inputs the shader saw: a second "capture" pipeline with the
//              SAME vertex shader and vertex data and a fragment shader that writes each
//              input (same location, same interpolation) to its own RGBA32F attachment, at
//              most maxColorAttachments per pass (more passes when needed).
//
// Meshes (DrawRequest::mesh) replace the quad by an indexed triangle list with per-vertex
// varying values, depth-tested; a coverage pass then reads back which pixels the mesh covers.
//
// Vertex data: four vertices (TL, TR, BL, BR) of a triangle strip covering the viewport;
// each input is one vec4 attribute whose value at the corners is the scene's TL, TR, BL and
// BR = TR + BL - TL (float32), so the interpolated value at a pixel centre is the affine
// gradient TL + u (TR - TL) + v (BL - TL), u = (x + 0.5) / W, v = (y + 0.5) / H, up to the
// rasterizer's rounding (which the capture records).
//
// Textures are uploaded as VK_FORMAT_R32G32B32A32_SFLOAT holding the texels ALREADY DECODED
// to float (tex::Texture::texels), so the GPU and the reference interpreter sample
// identical texel values whatever the scene's texel format. One mip level.
//
// Only the resources the request lists are created: no descriptor for an unused stage, no
// uniform buffer for a shader without constants, no depth/stencil attachment for a shader
// that neither writes depth nor discards.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/texture/texture.h"
#include "runtime/vulkan/context.h"
#include "runtime/vulkan/result.h"

namespace ps1x::vulkan {

using Float4 = std::array<float, 4>;

enum class Interpolation : uint8_t {
  kSmooth,         ///< perspective-correct (GLSL default); equal to noperspective as w = 1
  kNoPerspective,  ///< `noperspective`
  kFlat,           ///< `flat` (provoking vertex = TL for the first triangle)
};

/// One interpolated input (a vec4 at `location`) as an affine gradient over the quad.
struct Varying {
  std::string name;  ///< "v0", "t3": for messages and reports
  uint32_t location = 0;
  Interpolation interpolation = Interpolation::kSmooth;
  Float4 top_left{0, 0, 0, 0};
  Float4 top_right{0, 0, 0, 0};
  Float4 bottom_left{0, 0, 0, 0};

  /// A constant input (the same value at every corner).
  static Varying Constant(std::string name, uint32_t location, const Float4& value);
};

/// One combined image sampler.
struct TextureBinding {
  uint32_t set = 0;
  uint32_t binding = 0;
  std::shared_ptr<const tex::Texture> texture;
  tex::SamplerState sampler;
};

struct UniformBuffer {
  uint32_t set = 0;
  uint32_t binding = 0;
  std::vector<uint8_t> data;  ///< the std140 block's bytes
};

/// Fragment-stage push constants: `data` at bytes [offset, offset + data.size()) of the range,
/// pushed before the draw.
struct PushConstants {
  uint32_t offset = 0;        ///< a multiple of 4
  std::vector<uint8_t> data;  ///< a multiple of 4 bytes, at least 4
};

/// A storage buffer the fragment shader writes (the trace buffer of a traced variant):
/// created host-visible, zeroed before the draw and read back into DrawResult::storage.
/// Needs the device feature fragmentStoresAndAtomics (DeviceInfo::fragment_stores).
struct StorageBuffer {
  uint32_t set = 0;
  uint32_t binding = 0;
  uint64_t size = 0;  ///< bytes, at least 1
};

/// Geometry other than the full-screen quad: an indexed triangle list in clip space, drawn
/// with back faces culled (front faces are counter-clockwise on screen) and a D32_SFLOAT depth
/// test LESS, cleared to 1.0. Not combined with shaders that write depth.
struct Mesh {
  std::vector<Float4> positions;  ///< clip-space position per vertex (w > 0)
  std::vector<uint32_t> indices;  ///< three per triangle
  /// Per varying of the request (same order), one value per vertex; an empty (or missing)
  /// entry makes that varying the constant Varying::top_left.
  std::vector<std::vector<Float4>> varyings;
};

struct DrawRequest {
  uint32_t width = 1;
  uint32_t height = 1;
  std::vector<uint32_t> fragment_spirv;  ///< entry point "main", colour output at location 0
  std::vector<Varying> varyings;         ///< the inputs the fragment shader declares
  std::vector<TextureBinding> textures;
  std::optional<UniformBuffer> uniforms;
  std::optional<PushConstants> push_constants;
  std::optional<StorageBuffer> storage;
  bool writes_depth = false;  ///< the shader writes gl_FragDepth
  bool discards = false;      ///< the shader may discard
  Float4 clear_color{0, 0, 0, 0};
  bool capture_inputs = false;  ///< also read back every varying as the shader saw it
  /// Capture attachments per pass; 0 = the device's maxColorAttachments.
  uint32_t capture_attachments_per_pass = 0;
  /// Timed draws after the first (warm-up) draw; 0 = no timing.
  uint32_t repeat = 0;
  /// Time with the wall clock even where GPU timestamps exist.
  bool wall_clock_timing = false;
  /// Draw this mesh instead of the full-screen quad (the corner values of the varyings are
  /// then unused, except top_left for a varying the mesh gives no values).
  std::optional<Mesh> mesh;
};

struct CapturedInput {
  std::string name;
  uint32_t location = 0;
  std::vector<Float4> values;  ///< W x H, row-major, row 0 at the top
};

struct Timing {
  double median_ms = 0;
  double min_ms = 0;
  double max_ms = 0;
  uint32_t runs = 0;
  std::vector<double> samples_ms;  ///< each timed draw, in order
  /// "gpu_timestamps": vkCmdWriteTimestamp before and after the render pass; or
  /// "wall_clock": steady_clock around vkQueueSubmit + vkWaitForFences.
  std::string source;
};

struct DrawResult {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> rgba8;      ///< W x H x 4, row 0 at the top
  std::vector<float> depth;        ///< W x H when the shader writes depth, else empty
  std::vector<uint8_t> discarded;  ///< W x H of 0/1 when the shader may discard, else empty
  /// Mesh draws only: W x H of 0/1, 1 where a front face covers the pixel centre (a coverage
  /// pass with the same vertex shader, mesh and depth test and a constant fragment shader).
  /// Uncovered pixels keep the clear colour and are never "discarded".
  std::vector<uint8_t> covered;
  std::vector<CapturedInput> inputs;  ///< one per varying when capture_inputs
  std::vector<uint8_t> storage;       ///< the storage buffer's bytes after the draw, if any
  std::optional<Timing> timing;       ///< when repeat > 0
  /// Samplers whose border colour had to be replaced by the nearest Vulkan standard colour
  /// (no VK_EXT_custom_border_color); each entry names the binding.
  std::vector<std::string> notes;

  bool IsDiscarded(uint32_t x, uint32_t y) const {
    return !discarded.empty() && discarded[size_t(y) * width + x] != 0;
  }
};

/// Runs one draw. Errors: kInvalidRequest (inconsistent request), kUnsupported (a format or
/// limit of the device), kVulkan (a failed call).
Result<DrawResult> Draw(Context& context, const DrawRequest& request);

}  // namespace ps1x::vulkan
