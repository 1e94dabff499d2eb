// `ps1x run --backend vulkan`: the scene's shader is translated to GLSL for the run's
// numeric model and sampler variant, compiled to SPIR-V in process, and drawn on a headless
// Vulkan device (one per process, created on first use).
#include "runtime/cli/run_vulkan.h"

#include <optional>

#include "runtime/cli/commands.h"
#include "runtime/compare/scene_draw.h"
#include "runtime/vulkan/context.h"
#include "runtime/vulkan/draw.h"

namespace ps1x::cli {

std::string VulkanDeviceDescription() {
  const vulkan::Context* context = compare::ProcessContextIfCreated();
  if (context == nullptr) return "";
  return vulkan::DescribeDevice(vulkan::ListingOf(context->info()));
}

int RunSceneOnVulkan(const scene::LoadedScene& ls, const NumericModel& model, int repeat,
                     interp::Output* out, std::vector<double>* times_ms, std::string* error,
                     std::vector<uint8_t>* covered) {
  std::optional<compare::SceneDrawRequest> request =
      compare::MakeSceneDrawRequest(ls, model, ls.stages, std::nullopt, error);
  if (!request) return kExitInvalidInput;
  request->request.repeat = uint32_t(repeat < 1 ? 1 : repeat);

  auto ctx = compare::ProcessContext();
  if (!ctx) {
    *error = ctx.error().message;
    return ctx.error().kind == vulkan::ErrorKind::kNoDevice ? kExitNoDevice : kExitInvalidInput;
  }
  auto drawn = vulkan::Draw(**ctx, request->request);
  if (!drawn) {
    *error = "vulkan: " + drawn.error().message;
    return drawn.error().kind == vulkan::ErrorKind::kNoDevice ? kExitNoDevice : kExitInvalidInput;
  }
  vulkan::DrawResult& r = *drawn;
  compare::CopyDrawnFrame(r, request->writes_depth, out);
  if (times_ms != nullptr && r.timing) *times_ms = r.timing->samples_ms;
  if (covered != nullptr) *covered = r.covered;
  return kExitOk;
}

}  // namespace ps1x::cli
