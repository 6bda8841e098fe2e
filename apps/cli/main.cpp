// umirope: the headless command. Each subcommand is its own file (see command.hpp).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

#include <umirope/version.hpp>

#include "command.hpp"

namespace umirope::cli {

std::vector<CommandInfo>& commandRegistry() {
    static std::vector<CommandInfo> registry;
    return registry;
}

int fail(const std::string& message) {
    std::string line = message; // one line, whatever the message holds
    for (char& c : line)
        if (c == '\n' || c == '\r') c = ' ';
    std::fprintf(stderr, "umirope: %s\n", line.c_str());
    return 2;
}

} // namespace umirope::cli

int main(int argc, char** argv) {
    using namespace umirope::cli;
    CLI::App app{"umirope: the Umihara Kawase rope, headless (compare, trace, stress, ...)"};
    app.set_version_flag("--version", std::string("umirope ") + umirope::kVersionString);
    app.require_subcommand(1);
    auto& registry = commandRegistry();
    std::sort(registry.begin(), registry.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
    std::vector<std::pair<CLI::App*, Runner>> runners;
    for (auto& c : registry) {
        CLI::App* sub = app.add_subcommand(c.name, c.help);
        runners.emplace_back(sub, c.setup(*sub));
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e); // "umirope 0.2.0" on stdout, exit 0
    } catch (const CLI::ParseError& e) {
        // One line, exit code 2: a missing file, a malformed number, an unknown option.
        // CLI11's messages are one line; keep it so if one ever is not.
        std::string what = e.what();
        for (char& c : what)
            if (c == '\n' || c == '\r') c = ' ';
        std::fprintf(stderr, "umirope: %s (see 'umirope <command> --help')\n", what.c_str());
        return 2;
    }
    for (auto& [sub, run] : runners)
        if (sub->parsed()) {
            try {
                return run();
            } catch (const std::exception& e) {
                return fail(std::string("internal error: ") + e.what());
            }
        }
    return 2;
}
