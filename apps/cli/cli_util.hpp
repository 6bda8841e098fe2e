#pragma once
// Small helpers shared by the CLI's commands.
//
// Sections: pairs and numbers · option values (one message shape for every option) · progress.
//
// Every complaint about an option's value has one shape, whether CLI11 finds it while parsing or
// a command finds it later (a point outside the map):
//   umirope: stress --seed: must be a whole number from 0 to 18446744073709551615, got '-1'
//   umirope: trace --speed: must be a number above 0 and at most 100000 px/frame, got 'inf'
// The options' validators write "must be ..., got '...'"; CLI11 puts "--seed: " in front and
// main.cpp "umirope: stress ". A command's own checks call optionError() for the same text.
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cmath>
#include <concepts>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "umirope/vec2.hpp"

namespace umirope::cli {

// ---------------------------------------------------------------------------------------------
// Pairs and numbers

/// Parses "x,y" (px) into a finite vector; empty on any error.
inline std::optional<Vec2<float>> parsePair(std::string_view s) {
    const auto comma = s.find(',');
    if (comma == std::string_view::npos) return std::nullopt;
    auto one = [](std::string_view t, float& out) {
        if (!t.empty() && t.front() == '+') t.remove_prefix(1);
        const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
        return ec == std::errc() && p == t.data() + t.size() && std::isfinite(out);
    };
    Vec2<float> v{};
    if (!one(s.substr(0, comma), v.x) || !one(s.substr(comma + 1), v.y)) return std::nullopt;
    return v;
}

/// The shortest text that reads back as the same float.
inline std::string num(float v) {
    char buf[32];
    const auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
    if (ec != std::errc()) return "0";
    return std::string(buf, p);
}

/// A limit as people read it: %g (1e+06, 0.001, 40), never hundreds of digits.
inline std::string limitText(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

// ---------------------------------------------------------------------------------------------
// Option values

/// "must be WHAT, got 'GOT'": the tail of every complaint about an option's value.
inline std::string mustBe(std::string_view what, std::string_view got) {
    return "must be " + std::string(what) + ", got '" + std::string(got) + "'";
}

/// "COMMAND OPTION: must be WHAT, got 'GOT'", for a command's own checks (pass it to fail()).
inline std::string optionError(std::string_view command, std::string_view option, std::string_view what,
                               std::string_view got) {
    return std::string(command) + " " + std::string(option) + ": " + mustBe(what, got);
}

namespace detail {

inline std::string_view withoutPlus(std::string_view s) {
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    return s;
}

template <std::integral T>
std::optional<T> parseWhole(std::string_view s) {
    s = withoutPlus(s);
    T v{};
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
    return v;
}

inline std::optional<double> parseNumber(std::string_view s) {
    s = withoutPlus(s);
    double v = 0.0;
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

inline std::string helpLine(std::string help, std::string_view range, std::string_view defaultText) {
    if (!range.empty()) help += "; " + std::string(range);
    if (!defaultText.empty()) help += " (default: " + std::string(defaultText) + ")";
    return help;
}

template <class T>
std::string valueText(const T& v) {
    if constexpr (std::is_same_v<T, std::string>) return v;
    else if constexpr (std::is_integral_v<T>) return std::to_string(v);
    else return limitText(static_cast<double>(v));
}

} // namespace detail

/// The text of a whole-number range: "a whole number from LO to HI".
template <std::integral T>
std::string wholeRange(T lo, T hi) {
    return "a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
}

/// Adds an integer option that takes LO..HI only, with the range and the default in its help
/// ("frames to run; a whole number from 0 to 10000000 (default: 600)"). defaultText replaces the
/// printed default when the default is not a number (play's "the replay's length, or 600").
template <std::integral T>
CLI::Option* addWhole(CLI::App& sub, const std::string& name, T& value, const std::string& help, T lo, T hi,
                      std::string defaultText = {}) {
    const std::string range = wholeRange(lo, hi);
    if (defaultText.empty()) defaultText = std::to_string(value);
    return sub.add_option(name, value, detail::helpLine(help, range, defaultText))
        ->check(CLI::Validator(
            [lo, hi, range](std::string& in) -> std::string {
                const auto v = detail::parseWhole<T>(in);
                if (!v || *v < lo || *v > hi) return mustBe(range, in);
                return {};
            },
            ""));
}

/// The bounds of a real-valued option: [lo, hi], or (lo, hi] when loOpen.
struct NumberRange {
    double lo = 0.0;
    double hi = 1.0;
    bool loOpen = false;
    std::string unit; ///< "px/frame", shown in the range text; may be empty
    std::string text() const {
        std::string s = loOpen ? "a number above " + limitText(lo) + " and at most " + limitText(hi)
                               : "a number from " + limitText(lo) + " to " + limitText(hi);
        if (!unit.empty()) s += " " + unit;
        return s;
    }
    bool holds(double v) const { return (loOpen ? v > lo : v >= lo) && v <= hi; }
};

/// Adds a float or double option that takes finite values in range only, with the range and the
/// default in its help.
template <std::floating_point T>
CLI::Option* addNumber(CLI::App& sub, const std::string& name, T& value, const std::string& help, NumberRange range,
                       std::string defaultText = {}) {
    if (defaultText.empty()) defaultText = limitText(static_cast<double>(value));
    const std::string text = range.text();
    return sub.add_option(name, value, detail::helpLine(help, text, defaultText))
        ->check(CLI::Validator(
            [range, text](std::string& in) -> std::string {
                const auto v = detail::parseNumber(in);
                if (!v || !range.holds(*v)) return mustBe(text, in);
                // A double in range may still be out of range for a float (or round to 0).
                if (!std::isfinite(static_cast<T>(*v)) || !range.holds(static_cast<double>(static_cast<T>(*v))))
                    return mustBe(text, in);
                return {};
            },
            ""));
}

/// "one of a, b or c".
inline std::string choiceText(const std::vector<std::string>& choices) {
    std::string s = "one of ";
    for (std::size_t i = 0; i < choices.size(); ++i) {
        if (i) s += i + 1 == choices.size() ? " or " : ", ";
        s += choices[i];
    }
    return s;
}

/// Adds a string option that takes one of choices only.
inline CLI::Option* addChoice(CLI::App& sub, const std::string& name, std::string& value, const std::string& help,
                              std::vector<std::string> choices) {
    const std::string text = choiceText(choices);
    return sub.add_option(name, value, detail::helpLine(help, text, value))
        ->check(CLI::Validator(
            [choices, text](std::string& in) -> std::string {
                for (const auto& c : choices)
                    if (in == c) return {};
                return mustBe(text, in);
            },
            ""));
}

/// Adds a string option (a file, a pair) whose default is shown, or "none" when it is empty.
inline CLI::Option* addText(CLI::App& sub, const std::string& name, std::string& value, const std::string& help,
                            std::string defaultText = {}) {
    if (defaultText.empty()) defaultText = value.empty() ? "none" : value;
    return sub.add_option(name, value, detail::helpLine(help, "", defaultText));
}

// ---------------------------------------------------------------------------------------------
// Progress

/// Progress of a long run on stderr, only when stderr is a terminal and only once the run has
/// taken more than about a second: "play: 41% (4100 of 10000 frames), 2 s" redrawn in place at
/// most 10 times a second, the line cleared at the end. With total 0 it counts seconds instead.
class Progress {
public:
    /// How long a run goes before the first report.
    static constexpr std::chrono::milliseconds kDelay{1000};

    Progress(std::string label, std::uint64_t total, std::string unit)
        : label_(std::move(label)), unit_(std::move(unit)), total_(total), shown_(::isatty(2) == 1),
          start_(std::chrono::steady_clock::now()), next_(start_ + kDelay) {}
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;
    ~Progress() { finish(); }

    /// done of total units finished; cheap when nothing is printed.
    void update(std::uint64_t done) {
        if (!shown_) return;
        const auto now = std::chrono::steady_clock::now();
        if (now < next_) return;
        next_ = now + std::chrono::milliseconds(100);
        const auto secs = std::chrono::duration_cast<std::chrono::seconds>(now - start_).count();
        char buf[160];
        if (total_ > 0)
            std::snprintf(buf, sizeof buf, "\r%s: %3llu%% (%llu of %llu %s), %lld s ", label_.c_str(),
                          static_cast<unsigned long long>(done * 100 / total_), static_cast<unsigned long long>(done),
                          static_cast<unsigned long long>(total_), unit_.c_str(), static_cast<long long>(secs));
        else
            std::snprintf(buf, sizeof buf, "\r%s: running, %lld s (%s) ", label_.c_str(), static_cast<long long>(secs),
                          unit_.c_str());
        std::fputs(buf, stderr);
        std::fflush(stderr);
        drawn_ = true;
    }

    /// Clears the line if anything was drawn.
    void finish() {
        if (!drawn_) return;
        std::fputs("\r\033[K", stderr);
        std::fflush(stderr);
        drawn_ = false;
    }

private:
    std::string label_;
    std::string unit_;
    std::uint64_t total_ = 0;
    bool shown_ = false;
    bool drawn_ = false;
    std::chrono::steady_clock::time_point start_;
    std::chrono::steady_clock::time_point next_;
};

/// Runs work() (a library call with no progress hook of its own) while a second thread shows
/// elapsed seconds as Progress does with total 0. Returns what work() returns.
template <class F>
auto withTicker(const std::string& label, const std::string& what, F work) {
    Progress progress(label, 0, what);
    std::mutex m;
    std::condition_variable cv;
    bool done = false;
    std::thread ticker([&] {
        std::unique_lock lock(m);
        while (!cv.wait_for(lock, std::chrono::milliseconds(100), [&] { return done; })) progress.update(0);
    });
    struct Stop {
        std::mutex& m;
        std::condition_variable& cv;
        bool& done;
        std::thread& t;
        ~Stop() {
            {
                std::lock_guard lock(m);
                done = true;
            }
            cv.notify_all();
            t.join();
        }
    } stop{m, cv, done, ticker};
    return work();
}

} // namespace umirope::cli
