#pragma once
/// @file vec2.hpp
/// The 2-D value type every position, velocity and direction in umirope is made of.
/// Coordinates are in px, x to the right, y down, origin at the map's top-left corner.

namespace umirope {

/// A 2-D vector of scalar T (float, or a fixed-point type). Trivially copyable; pass by value.
template <class T>
struct Vec2 {
    T x{}; ///< px (or px/frame for velocities)
    T y{}; ///< px (or px/frame for velocities)

    constexpr Vec2& operator+=(Vec2 o) {
        x = x + o.x;
        y = y + o.y;
        return *this;
    }
    constexpr Vec2& operator-=(Vec2 o) {
        x = x - o.x;
        y = y - o.y;
        return *this;
    }
    constexpr Vec2& operator*=(T s) {
        x = x * s;
        y = y * s;
        return *this;
    }
    friend constexpr bool operator==(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }
};

template <class T>
constexpr Vec2<T> operator+(Vec2<T> a, Vec2<T> b) {
    return {a.x + b.x, a.y + b.y};
}
template <class T>
constexpr Vec2<T> operator-(Vec2<T> a, Vec2<T> b) {
    return {a.x - b.x, a.y - b.y};
}
template <class T>
constexpr Vec2<T> operator-(Vec2<T> a) {
    return {-a.x, -a.y};
}
template <class T>
constexpr Vec2<T> operator*(Vec2<T> a, T s) {
    return {a.x * s, a.y * s};
}
template <class T>
constexpr Vec2<T> operator*(T s, Vec2<T> a) {
    return {a.x * s, a.y * s};
}

/// Dot product, px².
template <class T>
constexpr T dot(Vec2<T> a, Vec2<T> b) {
    return a.x * b.x + a.y * b.y;
}

/// z of the 3-D cross product, px². Positive when b is clockwise of a on screen (y down).
template <class T>
constexpr T cross(Vec2<T> a, Vec2<T> b) {
    return a.x * b.y - a.y * b.x;
}

} // namespace umirope
