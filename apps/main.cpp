// The `specula` command line: render, cosn, profile. Each subcommand registers itself (command.h).
// Everything in apps/ is compiled once per lane set; `main` here is that set's
// (specula_main_<set>, apps/CMakeLists.txt), called by dispatch/dispatch_main.cpp.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <utility>
#include <vector>

#include "apps/command.h"
#include "apps/interruption.h"
#include "specula/lane_path.h"

namespace specula::cli {
namespace {
std::vector<std::pair<int, CommandSetup>>& registry() {
  static std::vector<std::pair<int, CommandSetup>> commands;
  return commands;
}
}  // namespace

CommandRegistration::CommandRegistration(int order, CommandSetup setup) {
  registry().emplace_back(order, setup);
}

}  // namespace specula::cli

int main(int argc, char** argv) {
  using namespace specula::cli;
  // Compiled once per lane set; the baseline main (dispatch/dispatch_main.cpp) chose this one.
  CLI::App app{"specula: a CPU rasterizer with eight-wide Phong/Blinn shading and a library of "
               "fast cos^n approximations measured against exact pow"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("specula 0.1.0 (") + std::string(specula::lane_path().value()) + ")");
  auto commands = registry();
  std::stable_sort(commands.begin(), commands.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [order, setup] : commands) setup(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and a pointer to --help
    return kExitUsage;
  } catch (const Failure& e) {
    // Interrupted (e.g. the chart script died of Ctrl-C, which system() kept from specula), or a
    // step that the same Ctrl-C made fail with its own message: the cause is the signal.
    if (dynamic_cast<const Interrupted*>(&e) != nullptr || InterruptionScope::interrupted()) {
      std::fprintf(stderr, "specula: %s\n", Interrupted().what());
      return kExitInterrupted;
    }
    std::fprintf(stderr, "specula: %s\n", e.what());
    return kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "specula: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}
