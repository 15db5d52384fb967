// SPDX-License-Identifier: MIT
// Vectors with GLSL names and semantics: vec2/3/4 (float), ivec2/3/4 (int), dvec2/3/4 (double).
// Operators are component-wise; free functions follow GLSL (dot, cross, length, normalize,
// mix, clamp, reflect, ...) and GLSL argument order.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <ostream>

namespace sgl {

template <int N, typename T>
struct Vec;

template <typename T>
struct Vec<2, T> {
    T x{}, y{};
    constexpr Vec() = default;
    constexpr explicit Vec(T s) : x(s), y(s) {}
    constexpr Vec(T x_, T y_) : x(x_), y(y_) {}
    template <typename U>
    constexpr explicit Vec(const Vec<2, U>& v) : x(T(v.x)), y(T(v.y)) {}
    constexpr T& operator[](int i) { return i == 0 ? x : y; }
    constexpr const T& operator[](int i) const { return i == 0 ? x : y; }
};

template <typename T>
struct Vec<3, T> {
    T x{}, y{}, z{};
    constexpr Vec() = default;
    constexpr explicit Vec(T s) : x(s), y(s), z(s) {}
    constexpr Vec(T x_, T y_, T z_) : x(x_), y(y_), z(z_) {}
    constexpr Vec(const Vec<2, T>& xy, T z_) : x(xy.x), y(xy.y), z(z_) {}
    template <typename U>
    constexpr explicit Vec(const Vec<3, U>& v) : x(T(v.x)), y(T(v.y)), z(T(v.z)) {}
    /// Drops w, as GLSL's vec3(v4) does.
    constexpr explicit Vec(const Vec<4, T>& v);
    constexpr T& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
    constexpr const T& operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
    constexpr Vec<2, T> xy() const { return {x, y}; }
};

template <typename T>
struct Vec<4, T> {
    T x{}, y{}, z{}, w{};
    constexpr Vec() = default;
    constexpr explicit Vec(T s) : x(s), y(s), z(s), w(s) {}
    constexpr Vec(T x_, T y_, T z_, T w_) : x(x_), y(y_), z(z_), w(w_) {}
    constexpr Vec(const Vec<3, T>& v, T w_) : x(v.x), y(v.y), z(v.z), w(w_) {}
    constexpr Vec(const Vec<2, T>& v, T z_, T w_) : x(v.x), y(v.y), z(z_), w(w_) {}
    template <typename U>
    constexpr explicit Vec(const Vec<4, U>& v) : x(T(v.x)), y(T(v.y)), z(T(v.z)), w(T(v.w)) {}
    constexpr T& operator[](int i) { return i == 0 ? x : (i == 1 ? y : (i == 2 ? z : w)); }
    constexpr const T& operator[](int i) const {
        return i == 0 ? x : (i == 1 ? y : (i == 2 ? z : w));
    }
    constexpr Vec<2, T> xy() const { return {x, y}; }
    constexpr Vec<3, T> xyz() const { return {x, y, z}; }
};

template <typename T>
constexpr Vec<3, T>::Vec(const Vec<4, T>& v) : x(v.x), y(v.y), z(v.z) {}

using vec2 = Vec<2, float>;
using vec3 = Vec<3, float>;
using vec4 = Vec<4, float>;
using ivec2 = Vec<2, int>;
using ivec3 = Vec<3, int>;
using ivec4 = Vec<4, int>;
using dvec2 = Vec<2, double>;
using dvec3 = Vec<3, double>;
using dvec4 = Vec<4, double>;

// Component-wise application of a binary/unary operation.
namespace detail {
template <int N, typename T, typename F>
constexpr Vec<N, T> map2(const Vec<N, T>& a, const Vec<N, T>& b, F f) {
    Vec<N, T> r;
    for (int i = 0; i < N; ++i) r[i] = f(a[i], b[i]);
    return r;
}
template <int N, typename T, typename F>
constexpr Vec<N, T> map1(const Vec<N, T>& a, F f) {
    Vec<N, T> r;
    for (int i = 0; i < N; ++i) r[i] = f(a[i]);
    return r;
}
}  // namespace detail

#define SGL_VEC_BINARY_OP(op)                                                              \
    template <int N, typename T>                                                           \
    constexpr Vec<N, T> operator op(const Vec<N, T>& a, const Vec<N, T>& b) {              \
        return detail::map2(a, b, [](T p, T q) { return p op q; });                        \
    }                                                                                      \
    template <int N, typename T>                                                           \
    constexpr Vec<N, T> operator op(const Vec<N, T>& a, T s) {                             \
        return detail::map1(a, [s](T p) { return p op s; });                               \
    }                                                                                      \
    template <int N, typename T>                                                           \
    constexpr Vec<N, T> operator op(T s, const Vec<N, T>& a) {                             \
        return detail::map1(a, [s](T p) { return s op p; });                               \
    }                                                                                      \
    template <int N, typename T>                                                           \
    constexpr Vec<N, T>& operator op##=(Vec<N, T>& a, const Vec<N, T>& b) {                \
        return a = a op b;                                                                 \
    }                                                                                      \
    template <int N, typename T>                                                           \
    constexpr Vec<N, T>& operator op##=(Vec<N, T>& a, T s) {                               \
        return a = a op s;                                                                 \
    }
SGL_VEC_BINARY_OP(+)
SGL_VEC_BINARY_OP(-)
SGL_VEC_BINARY_OP(*)
SGL_VEC_BINARY_OP(/)
#undef SGL_VEC_BINARY_OP

template <int N, typename T>
constexpr Vec<N, T> operator-(const Vec<N, T>& a) {
    return detail::map1(a, [](T p) { return -p; });
}
template <int N, typename T>
constexpr bool operator==(const Vec<N, T>& a, const Vec<N, T>& b) {
    for (int i = 0; i < N; ++i)
        if (!(a[i] == b[i])) return false;
    return true;
}
template <int N, typename T>
std::ostream& operator<<(std::ostream& os, const Vec<N, T>& v) {
    os << "(";
    for (int i = 0; i < N; ++i) os << (i ? ", " : "") << v[i];
    return os << ")";
}

template <int N, typename T>
constexpr T dot(const Vec<N, T>& a, const Vec<N, T>& b) {
    T s{};
    for (int i = 0; i < N; ++i) s += a[i] * b[i];
    return s;
}
template <typename T>
constexpr Vec<3, T> cross(const Vec<3, T>& a, const Vec<3, T>& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <int N, typename T>
T length(const Vec<N, T>& a) {
    return std::sqrt(dot(a, a));
}
template <int N, typename T>
T distance(const Vec<N, T>& a, const Vec<N, T>& b) {
    return length(a - b);
}
/// GLSL normalize; the zero vector gives NaNs exactly as GLSL leaves it undefined.
template <int N, typename T>
Vec<N, T> normalize(const Vec<N, T>& a) {
    return a / length(a);
}
template <int N, typename T>
constexpr Vec<N, T> min(const Vec<N, T>& a, const Vec<N, T>& b) {
    return detail::map2(a, b, [](T p, T q) { return q < p ? q : p; });
}
template <int N, typename T>
constexpr Vec<N, T> max(const Vec<N, T>& a, const Vec<N, T>& b) {
    return detail::map2(a, b, [](T p, T q) { return p < q ? q : p; });
}
template <int N, typename T>
constexpr Vec<N, T> clamp(const Vec<N, T>& v, T lo, T hi) {
    return detail::map1(v, [lo, hi](T p) { return std::min(std::max(p, lo), hi); });
}
template <int N, typename T>
Vec<N, T> abs(const Vec<N, T>& v) {
    return detail::map1(v, [](T p) { return std::abs(p); });
}
/// GLSL mix(x, y, a) = x * (1 - a) + y * a.
template <int N, typename T>
constexpr Vec<N, T> mix(const Vec<N, T>& x, const Vec<N, T>& y, T a) {
    return x * (T(1) - a) + y * a;
}
template <typename T>
constexpr T mix(T x, T y, T a) {
    return x * (T(1) - a) + y * a;
}
/// GLSL reflect(I, N) = I - 2 dot(N, I) N; N must be normalized.
template <int N, typename T>
constexpr Vec<N, T> reflect(const Vec<N, T>& i, const Vec<N, T>& n) {
    return i - n * (T(2) * dot(n, i));
}
template <typename T>
constexpr T clamp(T v, T lo, T hi) {
    return std::min(std::max(v, lo), hi);
}

/// Degrees/radians conversions (GLSL radians()/degrees()).
constexpr float Pi = 3.14159265358979323846f;
constexpr double PiD = 3.14159265358979323846;
constexpr float radians(float deg) { return deg * (Pi / 180.0f); }
constexpr float degrees(float rad) { return rad * (180.0f / Pi); }

/// float colour in [0, 1] to unorm8, rounding to nearest (GL 4.6 §2.3.5.1: round(c * 255)),
/// ties to even in float as Mesa does (so 0.5/255 -> 0 and 2.5/255 -> 2).
inline uint8_t floatToUnorm8(float c) {
    if (!(c > 0.0f)) return 0;  // also NaN
    if (c >= 1.0f) return 255;
    // std::nearbyint of 0 < c * 255 < 2^23 (depth_format.h's nearbyintNonNegative in float).
    return uint8_t((c * 255.0f + 0x1p23f) - 0x1p23f);
}

/// floatToUnorm8 of each channel as one little-endian RGBA8 word (red in the low byte).
inline uint32_t floatToRgba8(const vec4& c) {
    return uint32_t(floatToUnorm8(c.x)) | uint32_t(floatToUnorm8(c.y)) << 8 |
           uint32_t(floatToUnorm8(c.z)) << 16 | uint32_t(floatToUnorm8(c.w)) << 24;
}

}  // namespace sgl
