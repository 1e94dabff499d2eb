#include <CLI/CLI.hpp>

#include <cstdio>
#include <utility>
#include <vector>

#include "runtime/cli/commands.h"

int main(int argc, char** argv) {
  using namespace ps1x::cli;
  CLI::App app{
      "ps1x: cross-compiler, reference interpreter and GPU cross-checker for "
      "Direct3D 8 pixel shaders (ps.1.0 - ps.1.4)",
      "ps1x"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "ps1x 0.1.0");

  std::vector<std::pair<CLI::App*, Action>> commands;
  auto add = [&](Action (*adder)(CLI::App&)) {
    size_t before = app.get_subcommands({}).size();
    Action a = adder(app);
    commands.emplace_back(app.get_subcommands({})[before], std::move(a));
  };
  add(&AddCompileCommand);
#ifdef PS1X_HAVE_RUN_COMMAND
  add(&AddRunCommand);
#endif
#ifdef PS1X_HAVE_CHECK_COMMAND
  add(&AddCheckCommand);
#endif
#ifdef PS1X_HAVE_POW_COMMAND
  add(&AddPowCommand);
#endif
  add(&AddDevicesCommand);
#ifdef PS1X_HAVE_FUZZ_COMMAND
  add(&AddFuzzCommand);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    // --help and --version are successes; every other parse failure is a usage error.
    return rc == 0 ? kExitOk : kExitUsage;
  }
  for (auto& [sub, action] : commands)
    if (sub->parsed()) return action();
  return kExitUsage;
}
