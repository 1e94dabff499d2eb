// ReadBack: the mapped read-back buffers of a finished frame copied into a DrawResult.
#include <cstring>
#include <utility>

#include "runtime/vulkan/draw_internal.h"

namespace ps1x::vulkan::draw_internal {

void ReadBack(const DrawRequest& req, const DrawResources& res, const ExtraPasses& extra,
              DrawResult& result) {
  const size_t pixels = size_t(req.width) * req.height;
  result.rgba8.resize(pixels * 4);
  std::memcpy(result.rgba8.data(), res.color_readback.mapped, pixels * 4);
  if (res.storage) {
    const auto* bytes = static_cast<const uint8_t*>(res.storage->mapped);
    result.storage.assign(bytes, bytes + req.storage->size);
  }
  if (res.depth_readback) {
    result.depth.resize(pixels);
    std::memcpy(result.depth.data(), res.depth_readback->mapped, pixels * 4);
  }
  if (extra.coverage) {
    result.covered.resize(pixels);
    const auto* c = static_cast<const uint8_t*>(extra.coverage->readback[0].mapped);
    for (size_t i = 0; i < pixels; ++i) result.covered[i] = c[i * 4] != 0 ? 1 : 0;
  }
  if (res.stencil_readback) {
    result.discarded.resize(pixels);
    const auto* stencil = static_cast<const uint8_t*>(res.stencil_readback->mapped);
    // Stencil 0: no surviving fragment; for a mesh only covered pixels can be discarded.
    for (size_t i = 0; i < pixels; ++i)
      result.discarded[i] = stencil[i] == 0 && (!extra.coverage || result.covered[i]) ? 1 : 0;
  }
  for (const CapturePass& cp : extra.captures) {
    for (size_t k = 0; k < cp.count; ++k) {
      const Varying& v = req.varyings[cp.first + k];
      CapturedInput in;
      in.name = v.name;
      in.location = v.location;
      in.values.resize(pixels);
      std::memcpy(in.values.data(), cp.readback[k].mapped, pixels * sizeof(Float4));
      result.inputs.push_back(std::move(in));
    }
  }
}

}  // namespace ps1x::vulkan::draw_internal
