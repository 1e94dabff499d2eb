// `ps1x run --backend vulkan`: the scene drawn by the GPU scene runner (vulkan::DrawScene) on
// the process's headless Vulkan device (created on first use).
#include "runtime/cli/run_vulkan.h"

#include "runtime/cli/commands.h"
#include "runtime/compare/vulkan_runner.h"
#include "runtime/vulkan/context.h"
#include "runtime/vulkan/scene_draw.h"

namespace ps1x::cli {

std::string VulkanDeviceDescription() {
  const vulkan::Context* context = vulkan::ProcessContextIfCreated();
  if (context == nullptr) return "";
  return vulkan::DescribeDevice(vulkan::ListingOf(context->info()));
}

Status RunSceneOnVulkan(const scene::LoadedScene& ls, const NumericModel& model, int repeat,
                        interp::Output* out, std::vector<double>* times_ms,
                        std::vector<uint8_t>* covered) {
  auto ctx = vulkan::ProcessContext();
  if (!ctx) return ctx.error();
  vulkan::SceneDrawOptions options;
  options.repeat = uint32_t(repeat < 1 ? 1 : repeat);
  auto drawn = vulkan::DrawScene(**ctx, ls, model, options);
  if (!drawn) return drawn.error();
  *out = compare::InterpreterFrame(std::move(drawn->frame));
  if (times_ms != nullptr && drawn->timing) *times_ms = drawn->timing->samples_ms;
  if (covered != nullptr) *covered = std::move(drawn->covered);
  return {};
}

}  // namespace ps1x::cli
