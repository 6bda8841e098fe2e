// Is this test binary built under AddressSanitizer or UndefinedBehaviorSanitizer (`make sanitize`,
// -DUMIROPE_SANITIZE=ON)? There every call runs several times slower, and the heaviest property
// sweeps would take most of CI's time. The sanitizers look for memory errors and undefined
// behaviour, which a fraction of a sweep's cases reach as well as all of them do (the same code
// paths, the same allocations); the invariants themselves are checked at full size by the normal
// build (`make test`), where sanitizerScaled(n) is n.
#pragma once

#include <algorithm>

namespace umirope::testing {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_UNDEFINED__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

/// How many times fewer cases a scaled sweep runs under the sanitizers (1 without them).
inline constexpr int kSanitizerScale = kSanitized ? 4 : 1;

/// n cases without the sanitizers, n / kSanitizerScale (at least 1) under them.
constexpr int sanitizerScaled(int n) { return std::max(1, n / kSanitizerScale); }

} // namespace umirope::testing
