// A small headless Vulkan renderer that draws ps1x's shaders itself: its own instance and
// device, and for each draw a pipeline, descriptor set, uniform buffer and textures built from
// nothing but a CompileResult's SPIR-V and reflection. It shows what a renderer must do with
// the output of ps1x::Compile; it is not part of the library.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

#include "ps1x/ps1x.h"

namespace example {

/// The Vulkan objects that live as long as the program.
struct Gpu {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  uint32_t queue_family = 0;
  VkQueue queue = VK_NULL_HANDLE;
  VkCommandPool command_pool = VK_NULL_HANDLE;
  std::string name;  ///< the device's name, "llvmpipe (LLVM 15.0.6, 256 bits)"
};

/// Creates an instance and a device with one graphics queue on the first device that has
/// one. Returns false with a reason when there is no Vulkan driver or device.
bool CreateGpu(Gpu* gpu, std::string* why);
void DestroyGpu(Gpu* gpu);

/// Draws `shader` over a full-screen quad of inputs.width x inputs.height pixels with the
/// inputs, constants and 2D textures of `inputs`, and returns the RGBA8 pixels, row 0 at the
/// top. `shader` must have been compiled with SPIR-V. Exits with a message on a Vulkan error.
std::vector<uint8_t> DrawQuad(const Gpu& gpu, const ps1x::CompileResult& shader,
                              const ps1x::DrawInputs& inputs);

}  // namespace example
