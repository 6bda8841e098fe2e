#pragma once
// UMIROPE_ASSERT(cond, "message"): a check, in debug builds only, of an invariant the library
// relies on but cannot report as an error (a bend's side, the wrap's event bound, an end outside
// the solid). Input is validated at the API edge in every build; this guards the code itself.
//
// On when UMIROPE_ASSERTS is defined (`make sanitize` defines it) or NDEBUG is not; off
// otherwise, where the condition is not evaluated and compiles to nothing (Release, benchmarks).
// A failed assert prints the condition, file, line and message to stderr, then aborts.

#include <cstdio>
#include <cstdlib>

namespace umirope::detail {

/// Reports a failed UMIROPE_ASSERT and aborts; defined in every build so that translation units
/// compiled with and without asserts share one definition.
[[noreturn]] inline void assertFailed(const char* condition, const char* file, int line, const char* message) {
    std::fprintf(stderr, "%s:%d: UMIROPE_ASSERT(%s) failed: %s\n", file, line, condition, message);
    std::fflush(stderr);
    std::abort();
}

} // namespace umirope::detail

#if defined(UMIROPE_ASSERTS) || !defined(NDEBUG)
/// 1 when UMIROPE_ASSERT checks its condition, 0 when it compiles to nothing.
#define UMIROPE_ASSERTS_ON 1
#define UMIROPE_ASSERT(cond, message)                                                                                  \
    ((cond) ? static_cast<void>(0) : ::umirope::detail::assertFailed(#cond, __FILE__, __LINE__, message))
#else
#define UMIROPE_ASSERTS_ON 0
// sizeof keeps the condition's names used (no unused-variable warning) without evaluating it.
#define UMIROPE_ASSERT(cond, message) static_cast<void>(sizeof(!(cond)))
#endif
