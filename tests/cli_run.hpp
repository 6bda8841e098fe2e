#pragma once
// Running the `umirope` command from a test: its exit code, stdout and stderr. Shared by the
// CLI tests (test_cli_errors.cpp, test_game_cli.cpp).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#ifndef UMIROPE_BIN_DIR
#error "UMIROPE_BIN_DIR must name the directory holding the umirope binary"
#endif

namespace umirope::testing {

struct CliRun {
    int code = -1; ///< exit code; 128 + signal when killed
    std::string out;
    std::string err;
};

inline std::string slurpFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// A fresh path in $TMPDIR (or /tmp) for this process: prefix, pid, a counter, suffix.
inline std::string tempFilePath(const std::string& prefix, const std::string& suffix = "") {
    static int counter = 0;
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/" + prefix + std::to_string(::getpid()) + "_" +
           std::to_string(counter++) + suffix;
}

/// Runs `umirope <args>` (args are shell words, already quoted where needed) with stdin from
/// /dev/null, in directory cwd when it is not empty.
inline CliRun runUmirope(const std::string& args, const std::string& cwd = "") {
    const std::string out = tempFilePath("umirope_cli_", ".out"), err = tempFilePath("umirope_cli_", ".err");
    const std::string cd = cwd.empty() ? std::string() : "cd '" + cwd + "' && ";
    const std::string cmd = cd + "'" + UMIROPE_BIN_DIR + "/umirope' " + args + " >'" + out + "' 2>'" + err + "' </dev/null";
    const int status = std::system(cmd.c_str());
    CliRun r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    r.out = slurpFile(out);
    r.err = slurpFile(err);
    std::remove(out.c_str());
    std::remove(err.c_str());
    return r;
}

} // namespace umirope::testing
