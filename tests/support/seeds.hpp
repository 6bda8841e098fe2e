// Seed sweeps: the one environment override and the one loop that every property and
// adversarial suite runs its seeds through.
//
// 1. UMIROPE_SEED=n reruns seed n alone in every sweep whose range holds it (a failure names
//    its seed); the sweeps that do not hold n run nothing. UMIROPE_CERT_SEED and
//    UMIROPE_EXACT_SEED, the names it replaces, still work (deprecated).
// 2. Without it, a sweep runs all its seeds, a quarter of them under ASan/UBSan (sanitizer.hpp).
// 3. Each seed's run makes its own Random(seed), so the seeds draw the same cases whatever ran
//    before them, and a rerun of one seed draws what it drew in the sweep.
// 4. perScalar: in a typed test over float and Fixed, the seeds or counts each scalar sweeps.
#pragma once

#include <gtest/gtest.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <type_traits>

#include "support/sanitizer.hpp"
#include "umirope/fixed.hpp"

namespace umirope::testing {

/// The seed UMIROPE_SEED names (or, deprecated, UMIROPE_CERT_SEED or UMIROPE_EXACT_SEED), if
/// any. A value that is not a decimal number fails the test that reads it, naming the variable.
inline std::optional<std::uint64_t> seedOverride() {
    for (const char* name : {"UMIROPE_SEED", "UMIROPE_CERT_SEED", "UMIROPE_EXACT_SEED"}) {
        const char* text = std::getenv(name);
        if (!text) continue;
        char* end = nullptr;
        errno = 0;
        const std::uint64_t seed = std::strtoull(text, &end, 10);
        if (end == text || *end != '\0' || errno != 0 || *text == '-') {
            ADD_FAILURE() << name << "=" << text << " is not a seed: expected a decimal number, as a failure names it";
            return std::nullopt;
        }
        return seed;
    }
    return std::nullopt;
}

/// UMIROPE_VERBOSE=1 (or, deprecated, UMIROPE_CERT_VERBOSE / UMIROPE_EXACT_VERBOSE): the
/// harnesses print every operation to stderr; for one seed rerun with UMIROPE_SEED.
inline bool verboseRun() {
    static const bool on = std::getenv("UMIROPE_VERBOSE") != nullptr ||
                           std::getenv("UMIROPE_CERT_VERBOSE") != nullptr ||
                           std::getenv("UMIROPE_EXACT_VERBOSE") != nullptr;
    return on;
}

/// The seeds a sweep runs: [first, first + count).
struct SeedRange {
    std::uint64_t first = 0; ///< the first seed
    int count = 0;           ///< how many, >= 0
};

/// The seeds a sweep of [first, first + count) runs now: all of them (scaled under sanitizers),
/// or the one UMIROPE_SEED names, or none when it names a seed outside the range.
inline SeedRange seedsToRun(std::uint64_t first, int count) {
    const std::optional<std::uint64_t> one = seedOverride();
    if (!one) return {first, sanitizerScaled(count)};
    if (*one < first || *one >= first + static_cast<std::uint64_t>(count)) return {first, 0};
    return {*one, 1};
}

/// What a sweep found.
struct SweepTally {
    SeedRange ran;     ///< the seeds it ran
    int broken = 0;    ///< seeds whose run returned a problem
    std::string shown; ///< the first three problems, a blank line after each
};

/// Runs run(seed) -> std::string ("" when the seed holds, else its problem, naming the seed) for
/// the seeds seedsToRun(first, count) gives, in order, and expects none to fail; the failure
/// says "<broken> of <count> <what>; the first:" and the first three problems.
template <class Run>
SweepTally sweepSeeds(std::uint64_t first, int count, const std::string& what, Run run) {
    SweepTally t;
    t.ran = seedsToRun(first, count);
    for (int i = 0; i < t.ran.count; ++i) {
        const std::string p = run(t.ran.first + static_cast<std::uint64_t>(i));
        if (p.empty()) continue;
        if (++t.broken <= 3) t.shown += p + "\n\n";
    }
    EXPECT_EQ(t.broken, 0) << t.broken << " of " << t.ran.count << " " << what << "; the first:\n" << t.shown;
    return t;
}

/// forFloat in a test over float, forFixed in one over Q16.16 (any other T does not compile): a
/// typed test's sweep keeps the seeds and counts each scalar drew as a test of its own.
template <class T, class V>
constexpr V perScalar(V forFloat, V forFixed) {
    static_assert(std::is_same_v<T, float> || std::is_same_v<T, Fixed>, "perScalar: T is float or Fixed");
    return std::is_same_v<T, float> ? forFloat : forFixed;
}

} // namespace umirope::testing
