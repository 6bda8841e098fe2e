#pragma once
// The `umirope` command's subcommands register themselves here: a file defines
//   static const Registrar reg{"name", "one-line help", [](CLI::App& sub) -> Runner {...}};
// where the lambda adds the subcommand's options to `sub` and returns the function that runs it
// (returning the exit code: 0 success, 1 a failed check, 2 bad input).

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace umirope::cli {

using Runner = std::function<int()>;
using Setup = std::function<Runner(CLI::App&)>;

struct CommandInfo {
    std::string name;
    std::string help;
    Setup setup;
};

std::vector<CommandInfo>& commandRegistry();

struct Registrar {
    Registrar(std::string name, std::string help, Setup setup) {
        commandRegistry().push_back({std::move(name), std::move(help), std::move(setup)});
    }
};

/// Prints "umirope: <message>" to stderr and returns 2, the exit code for bad input.
int fail(const std::string& message);

/// The version `umirope --version` prints: the CMake project's version (umirope/version.hpp).
std::string versionString();

/// Edits between a and b (insert, delete, replace, swap two neighbours), for "did you mean".
std::size_t editDistance(std::string_view a, std::string_view b);
/// The candidate word is most likely a typo of, or empty when none is close.
std::string closest(std::string_view word, const std::vector<std::string>& candidates);

} // namespace umirope::cli
