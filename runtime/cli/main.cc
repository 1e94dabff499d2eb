#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "ps1x/ps1x_files.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/output.h"

int main(int argc, char** argv) {
  using namespace ps1x::cli;
  CLI::App app{
      "ps1x: cross-compiler, reference interpreter and GPU cross-checker for "
      "Direct3D 8 pixel shaders (ps.1.0 - ps.1.4)",
      "ps1x"};
  // A file size limit (ulimit -f) makes a write fail with EFBIG instead of ending the process,
  // so the failure is reported like a full disk.
  std::signal(SIGXFSZ, SIG_IGN);
  // CLI11's own messages follow the format of every other error (set before the subcommands
  // are added: they copy it).
  app.failure_message([](const CLI::App* a, const CLI::Error& e) {
    std::string text = "ps1x: error: " + std::string(e.what()) + "\n";
    const std::string name = a->get_name() == "ps1x" ? "ps1x" : "ps1x " + a->get_name();
    text += "Run '" + name + " --help' for more information.\n";
    return text;
  });
  app.require_subcommand(1);
  app.set_version_flag("--version", "ps1x 0.1.0");

  std::vector<std::pair<CLI::App*, Action>> commands;
  auto add = [&](Action (*adder)(CLI::App&)) {
    size_t before = app.get_subcommands({}).size();
    Action a = adder(app);
    commands.emplace_back(app.get_subcommands({})[before], std::move(a));
  };
  add(&AddCompileCommand);
  add(&AddRunCommand);
  add(&AddCheckCommand);
  add(&AddPowCommand);
  add(&AddDevicesCommand);
  add(&AddFuzzCommand);
  add(&AddTradeCommand);

  // Whatever was printed must have reached standard output: a full disk or a closed pipe
  // there is a failed write (exit code 2) like any other output.
  auto finish = [](int rc) {
    std::string flushed = ps1x::files::WriteOutput("-", "");
    if (!flushed.empty() && rc != kExitUsage) return Fail(kExitUsage, flushed);
    return rc;
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    // --help and --version are successes; every other parse failure is a usage error.
    return finish(rc == 0 ? kExitOk : kExitUsage);
  }
  for (auto& [sub, action] : commands)
    if (sub->parsed()) return finish(action());
  return kExitUsage;
}
