#pragma once
// Running the `umirope` command from a test: its exit code, stdout and stderr, with stderr in a
// file or on a pseudo-terminal. Shared by the CLI tests (test_cli_errors.cpp, test_game_cli.cpp,
// test_game_pictures.cpp).
#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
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
    const std::string cmd =
        cd + "'" + UMIROPE_BIN_DIR + "/umirope' " + args + " >'" + out + "' 2>'" + err + "' </dev/null";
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

namespace umirope::testing {

/// Runs `umirope <args>` as runUmirope does, but with its stderr on a pseudo-terminal (so that
/// isatty(2) is true, as in a shell) and its stdout in a file. err is what the terminal showed.
/// When stdoutSoFar is not null it gets the stdout file's contents as they were after
/// peekAfter of the run (to see what was written, and flushed, before the end).
inline CliRun runUmiropeOnTerminal(const std::string& args, std::string* stdoutSoFar = nullptr,
                                   std::chrono::milliseconds peekAfter = std::chrono::milliseconds(500)) {
    CliRun r;
    const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) return r;
    const char* slaveName = ::ptsname(master);
    if (!slaveName) return r;
    const std::string slave = slaveName;
    const std::string out = tempFilePath("umirope_tty_", ".out");
    const std::string cmd =
        "exec '" + std::string(UMIROPE_BIN_DIR) + "/umirope' " + args + " >'" + out + "' </dev/null";
    const pid_t pid = ::fork();
    if (pid < 0) return r;
    if (pid == 0) {
        ::setsid();
        const int fd = ::open(slave.c_str(), O_RDWR);
        if (fd < 0) ::_exit(127);
        ::dup2(fd, 2);
        ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    const auto start = std::chrono::steady_clock::now();
    bool peeked = stdoutSoFar == nullptr;
    for (;;) {
        if (!peeked && std::chrono::steady_clock::now() - start >= peekAfter) {
            *stdoutSoFar = slurpFile(out);
            peeked = true;
        }
        pollfd p{master, POLLIN, 0};
        if (::poll(&p, 1, 50) > 0) {
            char buf[512];
            const ssize_t n = ::read(master, buf, sizeof buf);
            if (n <= 0) break; // EIO: the child and its terminal are gone
            r.err.append(buf, static_cast<std::size_t>(n));
        } else {
            int status = 0;
            if (::waitpid(pid, &status, WNOHANG) == pid) {
                r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
                break;
            }
        }
    }
    if (r.code < 0) {
        int status = 0;
        ::waitpid(pid, &status, 0);
        r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    }
    // Whatever the terminal still holds.
    for (;;) {
        pollfd p{master, POLLIN, 0};
        if (::poll(&p, 1, 0) <= 0) break;
        char buf[512];
        const ssize_t n = ::read(master, buf, sizeof buf);
        if (n <= 0) break;
        r.err.append(buf, static_cast<std::size_t>(n));
    }
    if (!peeked) *stdoutSoFar = slurpFile(out);
    ::close(master);
    r.out = slurpFile(out);
    std::remove(out.c_str());
    return r;
}

} // namespace umirope::testing
