#pragma once
/// @file inline.hpp
/// UMIROPE_INLINE marks the few small functions on a quiet frame's path that the compiler would
/// otherwise call out of line (a quiet move's check, its cone test, a segment's length), and
/// UMIROPE_NOINLINE the rare slow halves split off them (the exact sign's expansion, a move the
/// certificate does not answer), so that the fast halves stay small (what it saved: docs/wrapping.md,
/// "Quiet moves", the quiet path). Other compilers get plain `inline`.

#if defined(__GNUC__) || defined(__clang__)
#define UMIROPE_INLINE [[gnu::always_inline]] inline
#define UMIROPE_NOINLINE [[gnu::noinline]]
#else
#define UMIROPE_INLINE inline
#define UMIROPE_NOINLINE
#endif
