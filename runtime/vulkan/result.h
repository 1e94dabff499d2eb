// Errors of the Vulkan runtime are values: the shared ps1x::Error (kind + one-sentence message),
// ps1x::Result<T> and ps1x::Status of frontend/support/result.h, named here as vulkan::*.
#pragma once

#include "frontend/support/result.h"

namespace ps1x::vulkan {

using ::ps1x::Error;
using ::ps1x::ErrorKind;
using ::ps1x::Result;
using ::ps1x::Status;

}  // namespace ps1x::vulkan
