#pragma once
// What C++20 parts the WebAssembly build needs and Debian's emscripten 3.1.6 lacks: it ships
// libc++ 13, which has no std::bit_cast (include/umirope/hash.hpp uses it) and std::from_chars
// for integers alone (src/path.cpp and render/src/scenes.cpp read decimal numbers with it).
// Force-included into every file of the web build (web/CMakeLists.txt); a newer libc++ has
// both, and then this header adds nothing.
//
// std::bit_cast is the compiler's __builtin_bit_cast, which is what libc++ 14 calls.
//
// std::from_chars for float and double
// This parses with strtof/strtod (musl's, correctly rounded, as libstdc++'s from_chars is, so a
// file reads to the same floats in the browser as natively) and keeps from_chars' contract for
// chars_format::general: no leading space or '+', no hex, errc::invalid_argument when nothing
// parses, errc::result_out_of_range (the value left alone) when out of range.
#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <string>
#include <system_error>

#if defined(_LIBCPP_VERSION) && _LIBCPP_VERSION < 14000

namespace umirope_web_compat {

template <class F>
std::from_chars_result fromCharsFloat(const char* first, const char* last, F& value) {
    const char* p = first;
    if (p != last && *p == '-') ++p;
    const auto starts = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '.'; };
    if (p == last || !starts(*p)) return {first, std::errc::invalid_argument};
    // The characters a decimal number, "inf" or "nan(...)" can have; strtod needs them
    // terminated. "0x" stops after the 0, as from_chars reads no hex in chars_format::general.
    std::string text;
    for (const char* q = first; q != last; ++q) {
        const char c = *q;
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '+' || c == '-' || c == '(' || c == ')' ||
              c == '_'))
            break;
        text.push_back(c);
    }
    const std::size_t sign = !text.empty() && text[0] == '-' ? 1 : 0;
    if (text.size() > sign + 1 && text[sign] == '0' && (text[sign + 1] == 'x' || text[sign + 1] == 'X'))
        text.resize(sign + 1);
    char* end = nullptr;
    errno = 0;
    F v{};
    if constexpr (sizeof(F) == sizeof(float))
        v = std::strtof(text.c_str(), &end);
    else
        v = static_cast<F>(std::strtod(text.c_str(), &end));
    const std::size_t used = static_cast<std::size_t>(end - text.c_str());
    if (used == 0) return {first, std::errc::invalid_argument};
    if (errno == ERANGE) return {first + used, std::errc::result_out_of_range};
    value = v;
    return {first + used, std::errc{}};
}

} // namespace umirope_web_compat

namespace std {
#if !defined(__cpp_lib_bit_cast)
template <class To, class From>
constexpr To bit_cast(const From& from) noexcept {
    static_assert(sizeof(To) == sizeof(From), "bit_cast needs types of one size");
    return __builtin_bit_cast(To, from);
}
#endif
inline from_chars_result from_chars(const char* first, const char* last, float& value,
                                    chars_format = chars_format::general) {
    return umirope_web_compat::fromCharsFloat(first, last, value);
}
inline from_chars_result from_chars(const char* first, const char* last, double& value,
                                    chars_format = chars_format::general) {
    return umirope_web_compat::fromCharsFloat(first, last, value);
}
} // namespace std

#endif
