// umirope: the headless command. Each subcommand is its own file (see command.hpp).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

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

std::string versionString() { return umirope::kVersionString; }

std::size_t editDistance(std::string_view a, std::string_view b) {
    // Optimal string alignment: insertions, deletions, substitutions and swaps of two
    // neighbours each cost 1 ("comapre" is one swap from "compare").
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
        for (std::size_t j = 1; j <= b.size(); ++j) {
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[a.size()][b.size()];
}

std::string closest(std::string_view word, const std::vector<std::string>& candidates) {
    std::string best;
    std::size_t bestDistance = 0;
    for (const auto& c : candidates) {
        const std::size_t dist = editDistance(word, c);
        // Close enough to be a typo: at most 2 edits, and fewer than half the letters.
        if (dist > 2 || 2 * dist >= std::max(c.size(), word.size())) continue;
        if (best.empty() || dist < bestDistance) {
            best = c;
            bestDistance = dist;
        }
    }
    if (best.empty())
        for (const auto& c : candidates)
            if (word.size() >= 2 && c.rfind(word, 0) == 0) return c; // a prefix: "comp" for "compare"
    return best;
}

} // namespace umirope::cli

namespace {

using namespace umirope::cli;

std::string oneLine(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    return s;
}

std::string commandList() {
    std::string s;
    for (const auto& c : commandRegistry()) s += (s.empty() ? "" : ", ") + c.name;
    return s;
}

// The names an option of sub answers to ("--frames", "-h", ...).
std::vector<std::string> optionNames(const CLI::App& sub) {
    std::vector<std::string> out;
    for (const CLI::Option* o : sub.get_options()) {
        for (const auto& n : o->get_lnames()) out.push_back("--" + n);
        for (const auto& n : o->get_snames()) out.push_back("-" + n);
    }
    return out;
}

// Refusals found before CLI11 parses: an unknown command, an unknown top-level option. Returns
// the exit code, or -1 to go on.
int checkCommandWord(int argc, char** argv) {
    if (argc < 2) return fail("a command is required: " + commandList() + " (see 'umirope --help')");
    const std::string word = argv[1];
    std::vector<std::string> names;
    for (const auto& c : commandRegistry()) names.push_back(c.name);
    if (std::find(names.begin(), names.end(), word) != names.end()) return -1;
    if (word == "--help" || word == "-h" || word == "--version") return -1;
    if (!word.empty() && word[0] == '-') {
        const std::string near = closest(word, {"--help", "--version"});
        return fail("unknown option '" + word + "'" + (near.empty() ? "" : "; did you mean '" + near + "'?") +
                    " (give a command first: " + commandList() + ")");
    }
    std::string near = closest(word, names);
    if (near.empty() && (word == "version" || word == "help")) near = "--" + word;
    return fail("unknown command '" + word + "'" + (near.empty() ? "" : "; did you mean '" + near + "'?") +
                " (commands: " + commandList() + ")");
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"umirope: the Umihara Kawase rope, headless (compare, trace, stress, ...)"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "umirope " + versionString(), "print the version and exit");
    auto& registry = commandRegistry();
    std::sort(registry.begin(), registry.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
    std::vector<std::pair<CLI::App*, Runner>> runners;
    for (auto& c : registry) {
        CLI::App* sub = app.add_subcommand(c.name, c.help);
        runners.emplace_back(sub, c.setup(*sub));
    }
    if (const int code = checkCommandWord(argc, argv); code >= 0) return code;
    CLI::App* chosen = nullptr;
    for (auto& [sub, run] : runners)
        if (sub->get_name() == argv[1]) chosen = sub;
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ValidationError& e) {
        // A value out of range or malformed: "umirope: stress --seed: must be ..., got '-1'".
        return fail((chosen ? chosen->get_name() + " " : std::string()) + oneLine(e.what()));
    } catch (const CLI::ConversionError& e) {
        return fail((chosen ? chosen->get_name() + " " : std::string()) + oneLine(e.what()));
    } catch (const CLI::ParseError& e) {
        // One line, exit code 2: a missing file, a missing option, an unknown option.
        const std::string name = chosen ? chosen->get_name() : std::string("<command>");
        std::string what = oneLine(e.what());
        if (chosen && dynamic_cast<const CLI::ExtrasError*>(&e)) {
            // An unknown option: name the nearest one.
            const std::vector<std::string> known = optionNames(*chosen);
            for (int i = 2; i < argc; ++i) {
                std::string arg = argv[i];
                if (arg.size() < 2 || arg[0] != '-') continue;
                if (const auto eq = arg.find('='); eq != std::string::npos) arg.resize(eq);
                if (std::find(known.begin(), known.end(), arg) != known.end()) continue;
                const std::string near = closest(arg, known);
                what = "unknown option '" + arg + "'" + (near.empty() ? "" : "; did you mean '" + near + "'?");
                break;
            }
        }
        std::fprintf(stderr, "umirope: %s: %s (see 'umirope %s --help')\n", name.c_str(), what.c_str(), name.c_str());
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
