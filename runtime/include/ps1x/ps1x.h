// ps1x embedding API, all of it: the compiler (<ps1x/ps1x_compile.h>: Compile,
// CompileBytecode, reflection, the vertex interface) and the runtime (<ps1x/ps1x_run.h>:
// the reference interpreter, Vulkan devices, scene files). A consumer of the compile
// component alone may include <ps1x/ps1x_compile.h>.
#pragma once

#include "ps1x_compile.h"
#include "ps1x_run.h"
