#pragma once
/// @file inline.hpp
/// UMIROPE_INLINE marks the few small functions on a quiet frame's path that the compiler would
/// otherwise call out of line (a quiet move's cone test, a segment's length): inlined, a rope-step
/// takes about a tenth less time (docs/benchmarks.md). Other compilers get plain `inline`.

#if defined(__GNUC__) || defined(__clang__)
#define UMIROPE_INLINE [[gnu::always_inline]] inline
#else
#define UMIROPE_INLINE inline
#endif
