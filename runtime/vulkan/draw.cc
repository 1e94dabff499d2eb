// Draw(): the phases of draw_internal.h in order. The phase structs are locals in creation
// order, so every object outlives the submissions that use it and is destroyed in reverse.
#include "runtime/vulkan/draw.h"

#include <utility>

#include "runtime/vulkan/draw_internal.h"

namespace ps1x::vulkan {

Varying Varying::Constant(std::string name, uint32_t location, const Float4& value) {
  Varying v;
  v.name = std::move(name);
  v.location = location;
  v.top_left = v.top_right = v.bottom_left = value;
  return v;
}

Result<DrawResult> Draw(Context& ctx, const DrawRequest& req) {
  using namespace draw_internal;
  if (Status s = CheckRequest(ctx, req); !s) return s.error();
  DrawResult result;
  result.width = req.width;
  result.height = req.height;
  auto formats = PickFormats(ctx, req);
  if (!formats) return formats.error();
  auto main_pass = CreateMainPass(ctx, req, *formats);
  if (!main_pass) return main_pass.error();
  auto resources = CreateResources(ctx, req, *main_pass, result.notes);
  if (!resources) return resources.error();
  auto extra = CreateExtraPasses(ctx, req, *formats, *main_pass);
  if (!extra) return extra.error();
  auto submission = CreateSubmission(ctx);
  if (!submission) return submission.error();
  if (Status s = SubmitFrame(ctx, req, *main_pass, *resources, *extra, *submission); !s)
    return s.error();
  ReadBack(req, *resources, *extra, result);
  // The frame above was the warm-up (lavapipe compiles the shader at its first draw).
  if (req.repeat > 0) {
    auto timing = MeasureTiming(ctx, req, *main_pass, *resources, *submission);
    if (!timing) return timing.error();
    result.timing = std::move(*timing);
  }
  return result;
}

}  // namespace ps1x::vulkan
