// The draw's submissions: the read-back frame, and the timed re-draws of the main pass.
#include <algorithm>
#include <chrono>
#include <utility>
#include <vector>

#include "runtime/vulkan/draw_internal.h"

namespace ps1x::vulkan::draw_internal {
namespace {

/// A primary command buffer of a pool, freed on destruction.
class CommandBuffer {
 public:
  CommandBuffer(VkDevice device, VkCommandPool pool) : device_(device), pool_(pool) {}
  CommandBuffer(const CommandBuffer&) = delete;
  CommandBuffer& operator=(const CommandBuffer&) = delete;
  ~CommandBuffer() {
    if (cmd_ != VK_NULL_HANDLE) vkFreeCommandBuffers(device_, pool_, 1, &cmd_);
  }
  VkResult Allocate() {
    auto ai = Info<VkCommandBufferAllocateInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO);
    ai.commandPool = pool_;
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    return vkAllocateCommandBuffers(device_, &ai, &cmd_);
  }
  VkCommandBuffer get() const { return cmd_; }

 private:
  VkDevice device_;
  VkCommandPool pool_;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
};

Timing Summarize(std::vector<double> ms, std::string source) {
  Timing t;
  t.runs = uint32_t(ms.size());
  t.source = std::move(source);
  t.samples_ms = ms;
  if (ms.empty()) return t;
  std::sort(ms.begin(), ms.end());
  t.min_ms = ms.front();
  t.max_ms = ms.back();
  const size_t n = ms.size();
  t.median_ms = n % 2 == 1 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
  return t;
}

/// The timestamp counter's valid bits, as a mask, on the context's queue family.
uint64_t TimestampMask(const Context& ctx) {
  uint32_t valid_bits = 64;
  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(ctx.physical_device(), &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(ctx.physical_device(), &n, families.data());
  if (ctx.queue_family() < n) valid_bits = families[ctx.queue_family()].timestampValidBits;
  return valid_bits >= 64 ? ~uint64_t{0} : (uint64_t{1} << valid_bits) - 1;
}

}  // namespace

Result<Submission> CreateSubmission(const Context& ctx) {
  const VkDevice dev = ctx.device();
  Submission sub;
  auto cpci = Info<VkCommandPoolCreateInfo>(VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO);
  cpci.queueFamilyIndex = ctx.queue_family();
  VkCommandPool raw_cmd_pool = VK_NULL_HANDLE;
  VkResult r = vkCreateCommandPool(dev, &cpci, nullptr, &raw_cmd_pool);
  if (r != VK_SUCCESS) return VulkanError("vkCreateCommandPool", r);
  sub.pool = CommandPool(dev, raw_cmd_pool);
  auto fci = Info<VkFenceCreateInfo>(VK_STRUCTURE_TYPE_FENCE_CREATE_INFO);
  VkFence raw_fence = VK_NULL_HANDLE;
  r = vkCreateFence(dev, &fci, nullptr, &raw_fence);
  if (r != VK_SUCCESS) return VulkanError("vkCreateFence", r);
  sub.fence = Fence(dev, raw_fence);
  return sub;
}

Status SubmitAndWait(const Context& ctx, VkCommandBuffer cmd, VkFence fence) {
  auto si = Info<VkSubmitInfo>(VK_STRUCTURE_TYPE_SUBMIT_INFO);
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd;
  VkResult r = vkQueueSubmit(ctx.queue(), 1, &si, fence);
  if (r != VK_SUCCESS) return VulkanError("vkQueueSubmit", r);
  r = vkWaitForFences(ctx.device(), 1, &fence, VK_TRUE, UINT64_MAX);
  if (r != VK_SUCCESS) return VulkanError("vkWaitForFences", r);
  r = vkResetFences(ctx.device(), 1, &fence);
  if (r != VK_SUCCESS) return VulkanError("vkResetFences", r);
  return {};
}

Status SubmitFrame(const Context& ctx, const DrawRequest& req, const MainPass& main_pass,
                   const DrawResources& res, const ExtraPasses& extra, const Submission& sub) {
  CommandBuffer cmd(ctx.device(), sub.pool.get());
  if (VkResult r = cmd.Allocate(); r != VK_SUCCESS)
    return VulkanError("vkAllocateCommandBuffers", r);
  if (Status s = RecordFrame(cmd.get(), req, main_pass, res, extra); !s) return s;
  return SubmitAndWait(ctx, cmd.get(), sub.fence.get());
}

Result<Timing> MeasureTiming(const Context& ctx, const DrawRequest& req, const MainPass& main_pass,
                             const DrawResources& res, const Submission& sub) {
  const VkDevice dev = ctx.device();
  const bool gpu = ctx.info().timestamps && !req.wall_clock_timing;
  QueryPool queries;
  if (gpu) {
    auto qci = Info<VkQueryPoolCreateInfo>(VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO);
    qci.queryType = VK_QUERY_TYPE_TIMESTAMP;
    qci.queryCount = 2;
    VkQueryPool raw = VK_NULL_HANDLE;
    VkResult r = vkCreateQueryPool(dev, &qci, nullptr, &raw);
    if (r != VK_SUCCESS) return VulkanError("vkCreateQueryPool", r);
    queries = QueryPool(dev, raw);
  }
  CommandBuffer timed(dev, sub.pool.get());
  VkResult r = timed.Allocate();
  if (r != VK_SUCCESS) return VulkanError("vkAllocateCommandBuffers", r);
  VkCommandBuffer tcmd = timed.get();
  auto begin = Info<VkCommandBufferBeginInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO);
  if ((r = vkBeginCommandBuffer(tcmd, &begin)) != VK_SUCCESS)
    return VulkanError("vkBeginCommandBuffer", r);
  if (gpu) {
    vkCmdResetQueryPool(tcmd, queries.get(), 0, 2);
    vkCmdWriteTimestamp(tcmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, queries.get(), 0);
  }
  RecordMainPass(tcmd, req, main_pass, res);
  if (gpu) vkCmdWriteTimestamp(tcmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, queries.get(), 1);
  if ((r = vkEndCommandBuffer(tcmd)) != VK_SUCCESS) return VulkanError("vkEndCommandBuffer", r);

  const uint64_t mask = TimestampMask(ctx);
  std::vector<double> ms;
  for (uint32_t i = 0; i < req.repeat; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    if (Status s = SubmitAndWait(ctx, tcmd, sub.fence.get()); !s) return s.error();
    const auto t1 = std::chrono::steady_clock::now();
    if (gpu) {
      uint64_t stamps[2] = {0, 0};
      r = vkGetQueryPoolResults(dev, queries.get(), 0, 2, sizeof(stamps), stamps, sizeof(uint64_t),
                                VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT);
      if (r != VK_SUCCESS) return VulkanError("vkGetQueryPoolResults", r);
      const uint64_t ticks = ((stamps[1] & mask) - (stamps[0] & mask)) & mask;
      ms.push_back(double(ticks) * ctx.info().limits.timestampPeriod * 1e-6);
    } else {
      ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
  }
  return Summarize(std::move(ms), gpu ? "gpu_timestamps" : "wall_clock");
}

}  // namespace ps1x::vulkan::draw_internal
