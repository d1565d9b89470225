// Subcommands of the `specula` program register themselves here, so each lives in its own file
// (apps/cosn_command.cpp, apps/render_command.cpp, ...) and main.cpp stays the same.
#pragma once

#include <CLI/CLI.hpp>

#include <stdexcept>
#include <string>

namespace specula::cli {

// Thrown for every user-facing failure (bad option value, unreadable or malformed file,
// unwritable output): main prints "specula: <what>" to stderr and exits with kExitUsage.
struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr int kExitUsage = 2;

// Adds one subcommand (its options and its callback) to the top-level app. `order` sorts the
// --help listing.
using CommandSetup = void (*)(CLI::App& app);
struct CommandRegistration {
  CommandRegistration(int order, CommandSetup setup);
};

}  // namespace specula::cli
