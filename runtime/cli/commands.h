// The `ps1x` command line: each subcommand registers itself on the root CLI11 app and
// returns the action to run when it is selected. Exit codes (architecture.md):
// 0 success, 1 invalid input, 2 bad usage, 3 expectations or cross-check failed,
// 4 no usable Vulkan device.
#pragma once

#include <functional>

namespace CLI {
class App;
}

namespace ps1x::cli {

enum ExitCode : int {
  kExitOk = 0,
  kExitInvalidInput = 1,
  kExitUsage = 2,
  kExitCheckFailed = 3,
  kExitNoDevice = 4,
};

using Action = std::function<int()>;

// Each returns the action of its subcommand; the action reads the options bound at parse time.
Action AddCompileCommand(CLI::App& root);
Action AddRunCommand(CLI::App& root);
Action AddCheckCommand(CLI::App& root);
Action AddPowCommand(CLI::App& root);
Action AddDevicesCommand(CLI::App& root);
Action AddFuzzCommand(CLI::App& root);
Action AddTradeCommand(CLI::App& root);

}  // namespace ps1x::cli
