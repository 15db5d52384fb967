// SPDX-License-Identifier: MIT
// A thin 4-lane type for the hot loops: one lane per fragment of a 2x2 quad (and I8, eight
// integer lanes, for work on two quads at once that is exact in any width). Each operation is
// the IEEE operation of its scalar counterpart applied lane by lane, so every build of the
// same source (plain C++ loops, SSE2, AVX2) gives bit-identical results (issue #5); there is
// no fused multiply-add and no approximate reciprocal here.
//
// The including translation unit picks the build:
//   SGL_SIMD_NS      the namespace the types live in (one per build, so that builds with
//                    different instruction sets never share an inline function: see
//                    raster/CMakeLists.txt); default simd_native.
//   SGL_SIMD_SCALAR  1: lanes are plain arrays and loops (the scalar reference path);
//                    otherwise GCC/Clang vector extensions, lowered to whatever the target
//                    flags allow (-msse2 by default on x86-64, -mavx2 for the AVX2 build).
#pragma once

#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#ifndef SGL_SIMD_NS
#define SGL_SIMD_NS simd_native
#endif
#ifndef SGL_SIMD_SCALAR
#define SGL_SIMD_SCALAR 0
#endif

#define SGL_SIMD_INLINE inline __attribute__((always_inline))
#define SGL_SIMD_INLINE_LAMBDA __attribute__((always_inline))

namespace sgl::SGL_SIMD_NS {

template <class T>
struct LaneInt;
template <>
struct LaneInt<float> {
    using type = int32_t;
};
template <>
struct LaneInt<double> {
    using type = int64_t;
};
template <>
struct LaneInt<int32_t> {
    using type = int32_t;
};
template <>
struct LaneInt<uint32_t> {
    using type = int32_t;
};
template <>
struct LaneInt<int64_t> {
    using type = int64_t;
};
template <>
struct LaneInt<uint64_t> {
    using type = int64_t;
};

/// Four lanes of T. Comparisons give a Lanes of same-width signed integers, -1 (all bits) where
/// true and 0 where false, as the vector extensions do.
template <class T>
struct Lanes {
#if SGL_SIMD_SCALAR
    T v[4];
    SGL_SIMD_INLINE T operator[](int i) const { return v[i]; }
#else
    typedef T Raw __attribute__((vector_size(4 * sizeof(T))));
    Raw v;
    SGL_SIMD_INLINE T operator[](int i) const { return v[i]; }
#endif
    using Mask = Lanes<typename LaneInt<T>::type>;

    static SGL_SIMD_INLINE Lanes of(T a, T b, T c, T d) {
        Lanes r;
#if SGL_SIMD_SCALAR
        r.v[0] = a;
        r.v[1] = b;
        r.v[2] = c;
        r.v[3] = d;
#else
        r.v = Raw{a, b, c, d};
#endif
        return r;
    }
    static SGL_SIMD_INLINE Lanes splat(T x) { return of(x, x, x, x); }
    static SGL_SIMD_INLINE Lanes load(const T* p) {
        Lanes r;
        std::memcpy(&r.v, p, sizeof r.v);
        return r;
    }
    SGL_SIMD_INLINE void store(T* p) const { std::memcpy(p, &v, sizeof v); }
};

using F4 = Lanes<float>;
using D4 = Lanes<double>;
using I4 = Lanes<int32_t>;
using U4 = Lanes<uint32_t>;
using L4 = Lanes<int64_t>;
using UL4 = Lanes<uint64_t>;

#if SGL_SIMD_SCALAR
#define SGL_SIMD_BINOP(op)                                         \
    template <class T>                                             \
    SGL_SIMD_INLINE Lanes<T> operator op(Lanes<T> a, Lanes<T> b) { \
        Lanes<T> r;                                                \
        for (int i = 0; i < 4; ++i) r.v[i] = T(a.v[i] op b.v[i]);  \
        return r;                                                  \
    }
#define SGL_SIMD_CMPOP(op)                                                        \
    template <class T>                                                            \
    SGL_SIMD_INLINE typename Lanes<T>::Mask operator op(Lanes<T> a, Lanes<T> b) { \
        typename Lanes<T>::Mask r;                                                \
        for (int i = 0; i < 4; ++i) r.v[i] = (a.v[i] op b.v[i]) ? -1 : 0;         \
        return r;                                                                 \
    }
#else
#define SGL_SIMD_BINOP(op)                                         \
    template <class T>                                             \
    SGL_SIMD_INLINE Lanes<T> operator op(Lanes<T> a, Lanes<T> b) { \
        return {a.v op b.v};                                       \
    }
#define SGL_SIMD_CMPOP(op)                                                        \
    template <class T>                                                            \
    SGL_SIMD_INLINE typename Lanes<T>::Mask operator op(Lanes<T> a, Lanes<T> b) { \
        return {(typename Lanes<T>::Mask::Raw)(a.v op b.v)};                      \
    }
#endif
SGL_SIMD_BINOP(+)
SGL_SIMD_BINOP(-)
SGL_SIMD_BINOP(*)
SGL_SIMD_BINOP(/)
SGL_SIMD_BINOP(&)
SGL_SIMD_BINOP(|)
SGL_SIMD_BINOP(^)
SGL_SIMD_CMPOP(<)
SGL_SIMD_CMPOP(<=)
SGL_SIMD_CMPOP(>)
SGL_SIMD_CMPOP(>=)
SGL_SIMD_CMPOP(==)
SGL_SIMD_CMPOP(!=)
#undef SGL_SIMD_BINOP
#undef SGL_SIMD_CMPOP

/// Shift of integer lanes by the same count.
template <class T>
SGL_SIMD_INLINE Lanes<T> operator<<(Lanes<T> a, int n) {
#if SGL_SIMD_SCALAR
    Lanes<T> r;
    for (int i = 0; i < 4; ++i) r.v[i] = T(a.v[i] << n);
    return r;
#else
    return {a.v << n};
#endif
}

/// Shift right of integer lanes by the same count: arithmetic for signed lanes (floor
/// division by 2^n, as C++20 defines >> of a negative value).
template <class T>
SGL_SIMD_INLINE Lanes<T> operator>>(Lanes<T> a, int n) {
#if SGL_SIMD_SCALAR
    Lanes<T> r;
    for (int i = 0; i < 4; ++i) r.v[i] = T(a.v[i] >> n);
    return r;
#else
    return {a.v >> n};
#endif
}

template <class T>
SGL_SIMD_INLINE Lanes<T> operator-(Lanes<T> a) {
    return Lanes<T>::splat(T(0)) - a;
}

/// The lanes of `a` reinterpreted as U (same total size).
template <class U, class T>
SGL_SIMD_INLINE Lanes<U> bitcast(Lanes<T> a) {
    static_assert(sizeof(U) == sizeof(T));
    Lanes<U> r;
    std::memcpy(&r.v, &a.v, sizeof r.v);
    return r;
}

/// Lane-wise value conversion, as the scalar cast U(x) (IEEE round to nearest for
/// double -> float; truncation for float -> int, so callers round first).
template <class U, class T>
SGL_SIMD_INLINE Lanes<U> convert(Lanes<T> a) {
#if SGL_SIMD_SCALAR
    Lanes<U> r;
    for (int i = 0; i < 4; ++i) r.v[i] = U(a.v[i]);
    return r;
#else
    return {__builtin_convertvector(a.v, typename Lanes<U>::Raw)};
#endif
}

/// convert<double> of four 32-bit integer lanes (exact): one VCVTDQ2PD where the build has AVX,
/// which GCC does not emit for the generic conversion.
SGL_SIMD_INLINE D4 toDouble(I4 a) {
#if !SGL_SIMD_SCALAR && defined(__AVX__)
    return {(D4::Raw)_mm256_cvtepi32_pd((__m128i)a.v)};
#else
    return convert<double>(a);
#endif
}

/// The low 32 bits of each 64-bit lane: convert<uint32_t>(a) (truncation), as one shuffle of
/// the 32-bit halves where the lanes are a vector (little-endian: lane i's low half is half 2i).
SGL_SIMD_INLINE U4 lowHalves(UL4 a) {
#if !SGL_SIMD_SCALAR && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    typedef uint32_t Halves __attribute__((vector_size(32)));
    Halves h;
    std::memcpy(&h, &a.v, sizeof h);
    return {__builtin_shufflevector(h, h, 0, 2, 4, 6)};
#else
    return convert<uint32_t>(a);
#endif
}

/// m ? a : b per lane; m lanes are all ones or all zeros.
template <class T>
SGL_SIMD_INLINE Lanes<T> select(typename Lanes<T>::Mask m, Lanes<T> a, Lanes<T> b) {
    using M = typename Lanes<T>::Mask;
    const M ai = bitcast<typename LaneInt<T>::type>(a), bi = bitcast<typename LaneInt<T>::type>(b);
    return bitcast<T>(M((m & ai) | ((m ^ M::splat(-1)) & bi)));
}

/// Bit i set when lane i of m is true (its sign bit is set).
template <class I>
SGL_SIMD_INLINE uint32_t movemask(Lanes<I> m) {
#if !SGL_SIMD_SCALAR && defined(__AVX__)
    if constexpr (sizeof(I) == 8)
        return uint32_t(_mm256_movemask_pd((__m256d)m.v));
    else
        return uint32_t(_mm_movemask_ps((__m128)m.v));
#elif !SGL_SIMD_SCALAR && defined(__SSE2__)
    if constexpr (sizeof(I) == 8) {
        __m128d h[2];
        std::memcpy(h, &m.v, sizeof h);
        return uint32_t(_mm_movemask_pd(h[0]) | (_mm_movemask_pd(h[1]) << 2));
    } else {
        return uint32_t(_mm_movemask_ps((__m128)m.v));
    }
#else
    uint32_t r = 0;
    for (int i = 0; i < 4; ++i) r |= (m[i] < 0 ? 1u : 0u) << i;
    return r;
#endif
}

/// Lanes set in `bits` (bit i for lane i) as a mask of width like T's.
template <class T>
SGL_SIMD_INLINE typename Lanes<T>::Mask maskFromBits(uint32_t bits) {
    using M = typename Lanes<T>::Mask;
    using I = typename LaneInt<T>::type;
    return M::of(bits & 1 ? I(-1) : I(0), bits & 2 ? I(-1) : I(0), bits & 4 ? I(-1) : I(0),
                 bits & 8 ? I(-1) : I(0));
}

/// Square root per lane (IEEE, correctly rounded, as std::sqrt).
SGL_SIMD_INLINE F4 sqrt(F4 a) {
#if !SGL_SIMD_SCALAR && defined(__SSE2__)
    return {(F4::Raw)_mm_sqrt_ps((__m128)a.v)};
#else
    F4 r;
    for (int i = 0; i < 4; ++i) r.v[i] = __builtin_sqrtf(a[i]);
    return r;
#endif
}

/// std::min / std::max semantics per lane: min(a, b) = b < a ? b : a.
template <class T>
SGL_SIMD_INLINE Lanes<T> min(Lanes<T> a, Lanes<T> b) {
    return select<T>(b < a, b, a);
}
template <class T>
SGL_SIMD_INLINE Lanes<T> max(Lanes<T> a, Lanes<T> b) {
    return select<T>(a < b, b, a);
}

/// x clamped to [0, 1] with NaN going to 0: x > 0 ? (x < 1 ? x : 1) : 0. On x86 that is
/// exactly MAXPS(x, 0) then MINPS(., 1): MAX(a, b) is a > b ? a : b and MIN(a, b) is
/// a < b ? a : b, each returning b when either is NaN (and +0 for max(-0, +0)).
template <class T>
SGL_SIMD_INLINE Lanes<T> clamp01(Lanes<T> x) {
    const Lanes<T> zero = Lanes<T>::splat(T(0)), one = Lanes<T>::splat(T(1));
    return select<T>(x > zero, select<T>(x < one, x, one), zero);
}
#if !SGL_SIMD_SCALAR && defined(__SSE2__)
SGL_SIMD_INLINE F4 clamp01(F4 x) {
    const __m128 t = _mm_max_ps((__m128)x.v, _mm_setzero_ps());
    return {(F4::Raw)_mm_min_ps(t, _mm_set1_ps(1.0f))};
}
SGL_SIMD_INLINE D4 clamp01(D4 x) {
#if defined(__AVX__)
    const __m256d t = _mm256_max_pd((__m256d)x.v, _mm256_setzero_pd());
    return {(D4::Raw)_mm256_min_pd(t, _mm256_set1_pd(1.0))};
#else
    __m128d h[2];
    std::memcpy(h, &x.v, sizeof h);
    for (__m128d& v : h) v = _mm_min_pd(_mm_max_pd(v, _mm_setzero_pd()), _mm_set1_pd(1.0));
    D4 r;
    std::memcpy(&r.v, h, sizeof h);
    return r;
#endif
}
#endif

/// std::nearbyint in the default rounding mode (to nearest, ties to even) for 0 <= x < 2^52:
/// adding 2^52 leaves no fraction bits, so the addition itself rounds; subtracting it back is
/// exact.
SGL_SIMD_INLINE D4 roundNonNegative(D4 x) {
    const D4 big = D4::splat(4503599627370496.0);
    return (x + big) - big;
}
/// The same for floats, 0 <= x < 2^23.
SGL_SIMD_INLINE F4 roundNonNegative(F4 x) {
    const F4 big = F4::splat(8388608.0f);
    return (x + big) - big;
}

/// 4x4 transpose: out[i] holds lane i of in[0..3] (SoA channels to AoS lanes, e.g. a quad's
/// r, g, b, a vectors to its four RGBA colours, written as whole vectors so that a later wide
/// load of a colour is not a stall on four narrow stores). For 32-bit lanes of any type: a
/// shuffle moves bits, so integer lanes come through exactly.
template <class T>
SGL_SIMD_INLINE void transpose4(const Lanes<T> (&in)[4], Lanes<T> (&out)[4]) {
    static_assert(sizeof(T) == 4);
#if SGL_SIMD_SCALAR
    for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 4; ++k) out[i].v[k] = in[k].v[i];
#else
    using Raw = typename Lanes<T>::Raw;
    const Raw t0 = __builtin_shufflevector(in[0].v, in[1].v, 0, 4, 1, 5);
    const Raw t1 = __builtin_shufflevector(in[0].v, in[1].v, 2, 6, 3, 7);
    const Raw t2 = __builtin_shufflevector(in[2].v, in[3].v, 0, 4, 1, 5);
    const Raw t3 = __builtin_shufflevector(in[2].v, in[3].v, 2, 6, 3, 7);
    out[0].v = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
    out[1].v = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
    out[2].v = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
    out[3].v = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
#endif
}

/// Eight 32-bit integer lanes, for integer work that any lane width does exactly (the
/// small-triangle coverage test of raster/tile_rasterizer_simd.inc): 256-bit vectors where the
/// build has them, two 128-bit halves in the SSE2 build, plain loops in the scalar one. The
/// callers keep every lane's value in range (no overflow).
struct I8 {
#if SGL_SIMD_SCALAR
    int32_t v[8];
#else
    typedef int32_t Raw __attribute__((vector_size(32)));
    Raw v;
#endif
    static SGL_SIMD_INLINE I8 of(int32_t a, int32_t b, int32_t c, int32_t d, int32_t e, int32_t f,
                                 int32_t g, int32_t h) {
        I8 r;
#if SGL_SIMD_SCALAR
        const int32_t x[8] = {a, b, c, d, e, f, g, h};
        std::memcpy(r.v, x, sizeof x);
#else
        r.v = Raw{a, b, c, d, e, f, g, h};
#endif
        return r;
    }
    static SGL_SIMD_INLINE I8 splat(int32_t x) { return of(x, x, x, x, x, x, x, x); }
    SGL_SIMD_INLINE void store(int32_t* p) const { std::memcpy(p, &v, sizeof v); }
};
#if SGL_SIMD_SCALAR
#define SGL_SIMD_I8OP(op, expr)                      \
    SGL_SIMD_INLINE I8 operator op(I8 a, I8 b) {     \
        I8 r;                                        \
        for (int i = 0; i < 8; ++i) r.v[i] = (expr); \
        return r;                                    \
    }
SGL_SIMD_I8OP(+, a.v[i] + b.v[i])
SGL_SIMD_I8OP(*, a.v[i] * b.v[i])
SGL_SIMD_I8OP(&, a.v[i] & b.v[i])
SGL_SIMD_I8OP(>, a.v[i] > b.v[i] ? -1 : 0)
#undef SGL_SIMD_I8OP
#else
SGL_SIMD_INLINE I8 operator+(I8 a, I8 b) { return {a.v + b.v}; }
SGL_SIMD_INLINE I8 operator*(I8 a, I8 b) { return {a.v * b.v}; }
SGL_SIMD_INLINE I8 operator&(I8 a, I8 b) { return {a.v & b.v}; }
SGL_SIMD_INLINE I8 operator>(I8 a, I8 b) { return {a.v > b.v}; }
#endif

/// Bit i set when lane i of m is negative (a comparison's true).
SGL_SIMD_INLINE uint32_t movemask(I8 m) {
#if !SGL_SIMD_SCALAR && defined(__AVX__)
    return uint32_t(_mm256_movemask_ps((__m256)m.v));
#elif !SGL_SIMD_SCALAR && defined(__SSE2__)
    __m128 h[2];
    std::memcpy(h, &m.v, sizeof h);
    return uint32_t(_mm_movemask_ps(h[0]) | (_mm_movemask_ps(h[1]) << 4));
#else
    uint32_t r = 0;
    for (int i = 0; i < 8; ++i) r |= (m.v[i] < 0 ? 1u : 0u) << i;
    return r;
#endif
}

/// Sum of the lanes of a mask's set bits.
SGL_SIMD_INLINE int popcount4(uint32_t bits) { return __builtin_popcount(bits & 0xfu); }

}  // namespace sgl::SGL_SIMD_NS
