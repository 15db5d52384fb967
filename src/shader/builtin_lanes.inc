// SPDX-License-Identifier: MIT
// The built-in fragment stages that are worth widening, compiled once per instruction-set build
// (builtin_lanes_vector, _avx2 and _avx512.cpp define SGL_SIMD_NS and include this file;
// builtin_programs.cpp picks one per util/simd_target.h). A stage runs on N lanes at once: one
// quad (N = 4), two quads of a primitive (N = 8) where the build has 256-bit registers, four
// (N = 16) where it has 512-bit ones, in one pass that shares the long divide/square-root
// chains of the formula between them (issue #5, BM_Shade: 2.6x with AVX2 and 3.3x with
// AVX-512 the quads per second of one quad at a time at the baseline ISA).
//
// Every lane sees the IEEE operations of the one-fragment formula in the same order (no fused
// multiply-add: -ffp-contract=off; no approximate reciprocal), whatever N is, so every build
// and every batch size gives the same colours (src/shader/builtin_programs_test.cpp,
// tests/raster/simd_test.cpp).
#include <cmath>
#include <cstring>
#include <utility>

#include "shader/builtin_programs.h"
#include "shader/builtin_lanes.h"
#include "util/simd.h"

namespace sgl::SGL_SIMD_NS {

namespace {

template <int N>
struct Wide {
    typedef float F __attribute__((vector_size(4 * N)));
    typedef double D __attribute__((vector_size(8 * N)));
    typedef int32_t I __attribute__((vector_size(4 * N)));
};

template <int N>
using F = typename Wide<N>::F;
template <int N>
using D = typename Wide<N>::D;

// x in every lane: x - 0 is x exactly (-0 included), and GCC lowers it to one broadcast (a loop
// over the lanes becomes N masked broadcasts).
template <int N>
SGL_SIMD_INLINE F<N> splat(float x) {
    return x - F<N>{};
}

template <int N>
SGL_SIMD_INLINE F<N> sqrtLanes(F<N> x) {
#if defined(__AVX512F__)
    // The zero-masking form: GCC 12's _mm512_sqrt_ps warns on its own undefined passthrough.
    if constexpr (N == 16) return (F<N>)_mm512_maskz_sqrt_ps(__mmask16(0xffff), (__m512)x);
#endif
#if defined(__AVX__)
    if constexpr (N == 8) return (F<N>)_mm256_sqrt_ps((__m256)x);
#endif
#if defined(__SSE2__)
    if constexpr (N == 4) return (F<N>)_mm_sqrt_ps((__m128)x);
#endif
    F<N> r;
    for (int i = 0; i < N; ++i) r[i] = __builtin_sqrtf(x[i]);
    return r;
}

// std::max(a, b) per lane: a < b ? b : a.
template <int N>
SGL_SIMD_INLINE F<N> maxLanes(F<N> a, F<N> b) {
    return a < b ? b : a;
}

template <int N>
struct V3 {
    F<N> x, y, z;
};

template <int N>
SGL_SIMD_INLINE F<N> dot3(const V3<N>& a, const V3<N>& b) {
    return splat<N>(0.0f) + a.x * b.x + a.y * b.y + a.z * b.z;
}

// v / |v|, or (0, 0, 1) where |v| is 0 (safeNormalize of builtin_programs.cpp).
template <int N>
SGL_SIMD_INLINE V3<N> safeNormalize(const V3<N>& v) {
    const F<N> l = sqrtLanes<N>(dot3(v, v));
    const auto ok = l > splat<N>(0.0f);
    return {ok ? v.x / l : splat<N>(0.0f), ok ? v.y / l : splat<N>(0.0f),
            ok ? v.z / l : splat<N>(1.0f)};
}

// The widest vector this build holds in one register. GCC lowers a wider vector type through
// memory, statement by statement, so wider values are split into halves first.
#if defined(__AVX512F__)
constexpr size_t NativeBytes = 64;
#elif defined(__AVX__)
constexpr size_t NativeBytes = 32;
#else
constexpr size_t NativeBytes = 16;
#endif

template <size_t Offset, size_t... I>
constexpr std::index_sequence<(Offset + I)...> offsetSequence(std::index_sequence<I...>) {
    return {};
}
template <int N, size_t... I>
SGL_SIMD_INLINE F<N / 2> halfOf(F<N> x, std::index_sequence<I...>) {
    return __builtin_shufflevector(x, x, int(I)...);
}
template <int N, size_t... I>
SGL_SIMD_INLINE F<2 * N> concat(F<N> a, F<N> b, std::index_sequence<I...>) {
    return __builtin_shufflevector(a, b, int(I)...);
}
template <int N>
SGL_SIMD_INLINE F<N / 2> lowHalf(F<N> x) {
    return halfOf<N>(x, std::make_index_sequence<N / 2>());
}
template <int N>
SGL_SIMD_INLINE F<N / 2> highHalf(F<N> x) {
    return halfOf<N>(x, offsetSequence<N / 2>(std::make_index_sequence<N / 2>()));
}

// x^n by binary powering in double, rounded once to float (builtin_lanes.h).
template <int N>
SGL_SIMD_INLINE F<N> powWhole(F<N> x, uint32_t n) {
    if constexpr (sizeof(D<N>) > NativeBytes && N > 2) {
        return concat<N / 2>(powWhole<N / 2>(lowHalf<N>(x), n), powWhole<N / 2>(highHalf<N>(x), n),
                             std::make_index_sequence<N>());
    } else {
        D<N> base = __builtin_convertvector(x, D<N>), r = 1.0 - D<N>{};
        for (;;) {
            if (n & 1) r = r * base;
            n >>= 1;
            if (!n) break;
            base = base * base;
        }
        return __builtin_convertvector(r, F<N>);
    }
}

// Lanes 4j .. 4j + 3 from quad j's component `slot`, joined in registers (building the vector
// in memory from 16-byte pieces would stall each wide load on store forwarding).
template <int N>
SGL_SIMD_INLINE F<N> load(const FragmentQuad* quads, int slot) {
    if constexpr (N == 4) {
        F<4> r;
        std::memcpy(&r, quads[0].varyings[slot], sizeof r);
        return r;
    } else {
        return concat<N / 2>(load<N / 2>(quads, slot), load<N / 2>(quads + N / 8, slot),
                             std::make_index_sequence<N>());
    }
}

// Lanes 4j .. 4j + 3 of x.
template <int N>
SGL_SIMD_INLINE F<4> quadLanes(F<N> x, int j) {
    if constexpr (N == 4) {
        return x;
    } else {
        return j < N / 8 ? quadLanes<N / 2>(lowHalf<N>(x), j)
                         : quadLanes<N / 2>(highHalf<N>(x), j - N / 8);
    }
}

// floatToUnorm8 (raster/framebuffer.h) lane by lane, as integers: 0 for NaN and x <= 0, 255
// for x >= 1, else nearbyint(x * 255) (0 <= x * 255 < 2^23: adding 2^23 leaves no fraction
// bits, so the addition rounds to nearest even, and subtracting it back is exact).
template <int N>
SGL_SIMD_INLINE typename Wide<N>::I unorm8(F<N> x) {
    const F<N> zero = splat<N>(0.0f), one = splat<N>(1.0f), big = splat<N>(8388608.0f);
    const F<N> c = x > zero ? (x < one ? x : one) : zero;
    return __builtin_convertvector((c * splat<N>(255.0f) + big) - big, typename Wide<N>::I);
}

// BlinnPhongProgram::fragment's red, green and blue of N lanes, from the eye position
// (in[0..2]) and the eye normal (in[3..5]).
template <int N>
SGL_SIMD_INLINE void blinnPhongChannels(const BlinnPhongProgram& p, const F<N> (&in)[6],
                                        F<N> (&ch)[3]) {
    const F<N> zero = splat<N>(0.0f);
    const V3<N> pEye{in[0], in[1], in[2]};
    const V3<N> n = safeNormalize<N>({in[3], in[4], in[5]});
    // lambert(): I * max(0, N.L) / r^2 with r^2 clamped away from 0.
    const V3<N> d{splat<N>(p.light.positionEye.x) - pEye.x, splat<N>(p.light.positionEye.y) - pEye.y,
                  splat<N>(p.light.positionEye.z) - pEye.z};
    const F<N> r2 = maxLanes<N>(dot3(d, d), splat<N>(1e-12f));
    const F<N> r = sqrtLanes<N>(r2);
    const V3<N> l{d.x / r, d.y / r, d.z / r};
    const F<N> nl = dot3(n, l);
    const F<N> intensity = splat<N>(p.light.intensity);
    const F<N> diffuse = intensity * maxLanes<N>(zero, nl) / r2;
    const V3<N> v = safeNormalize<N>({zero - pEye.x, zero - pEye.y, zero - pEye.z});  // eye at 0
    const V3<N> h = safeNormalize<N>({l.x + v.x, l.y + v.y, l.z + v.z});
    const F<N> nh = maxLanes<N>(zero, dot3(n, h));
    F<N> lobe;
    if (p.shininess >= 0.0f && p.shininess <= float(MaxWholeExponent) &&
        p.shininess == std::floor(p.shininess)) {
        lobe = powWhole<N>(nh, uint32_t(p.shininess));
    } else {
        for (int i = 0; i < N; ++i) lobe[i] = std::pow(nh[i], p.shininess);
    }
    const F<N> sp = nl > zero ? intensity * lobe / r2 : zero;
    ch[0] = splat<N>(p.ka.x) + splat<N>(p.kd.x) * diffuse + splat<N>(p.ks.x) * sp;
    ch[1] = splat<N>(p.ka.y) + splat<N>(p.kd.y) * diffuse + splat<N>(p.ks.y) * sp;
    ch[2] = splat<N>(p.ka.z) + splat<N>(p.kd.z) * diffuse + splat<N>(p.ks.z) * sp;
}

// The RGBA8 bytes of the channels (alpha 1: byte 255).
template <int N>
SGL_SIMD_INLINE typename Wide<N>::I packRgba8(const F<N> (&ch)[3]) {
    using I = typename Wide<N>::I;
    return unorm8<N>(ch[0]) | (unorm8<N>(ch[1]) << 8) | (unorm8<N>(ch[2]) << 16) |
           (I{} + int32_t(0xff000000u));
}

// `bytesOut`: null, gl_FragColor of each quad; else its RGBA8 bytes, lane i at bytesOut[quad][i].
template <int N>
SGL_SIMD_INLINE void blinnPhong(const BlinnPhongProgram& p, FragmentQuad* quads,
                                uint32_t (*bytesOut)[4] = nullptr) {
    F<N> in[6], ch[3];
    for (int c = 0; c < 6; ++c) in[c] = load<N>(quads, c);
    blinnPhongChannels<N>(p, in, ch);
    if (bytesOut) {
        const typename Wide<N>::I packed = packRgba8<N>(ch);
        for (int j = 0; j < N / 4; ++j) {
            const F<4> lanes = quadLanes<N>((F<N>)packed, j);  // a bitcast: lanes moved whole
            std::memcpy(bytesOut[j], &lanes, sizeof lanes);
        }
        return;
    }
    // Each quad's colours as four whole RGBA vectors (a later wide load of a colour is then not
    // a stall on four narrow stores).
    for (int j = 0; j < N / 4; ++j) {
        F4 channels[4];
        for (int c = 0; c < 3; ++c) channels[c].v = quadLanes<N>(ch[c], j);
        channels[3] = F4::splat(1.0f);
        F4 rgba[4];
        transpose4(channels, rgba);
        static_assert(sizeof(vec4) == sizeof(F4::Raw));
        for (int i = 0; i < 4; ++i)
            std::memcpy(static_cast<void*>(&quads[j].gl_FragColor[i]), &rgba[i].v, sizeof(vec4));
    }
}

template <int N>
struct V4 {
    F<N> x, y, z, w;
};

// Lanes first .. first + N of each of `Width` components.
template <int N, int Width>
SGL_SIMD_INLINE void gather(const float (*components)[MaxVertexBatch], int first, F<N>* out) {
    for (int c = 0; c < Width; ++c) std::memcpy(&out[c], &components[c][first], sizeof(F<N>));
}

// m * v as math/mat.h computes it: r = 0, then r += m[c] * v[c] for each column c in order.
template <int N>
SGL_SIMD_INLINE V4<N> mul4(const float* m, const V4<N>& v) {
    const F<N> in[4] = {v.x, v.y, v.z, v.w};
    F<N> r[4];
    for (int row = 0; row < 4; ++row) {
        F<N> s = splat<N>(0.0f);
        for (int c = 0; c < 4; ++c) s = s + splat<N>(m[4 * c + row]) * in[c];
        r[row] = s;
    }
    return {r[0], r[1], r[2], r[3]};
}
template <int N>
SGL_SIMD_INLINE V3<N> mul3(const float* m, const V3<N>& v) {
    const F<N> in[3] = {v.x, v.y, v.z};
    F<N> r[3];
    for (int row = 0; row < 3; ++row) {
        F<N> s = splat<N>(0.0f);
        for (int c = 0; c < 3; ++c) s = s + splat<N>(m[3 * c + row]) * in[c];
        r[row] = s;
    }
    return {r[0], r[1], r[2]};
}

// Lane k of `clip` into o.gl_Position.
template <int N>
SGL_SIMD_INLINE void storePosition(VertexOut& o, const V4<N>& clip, int k) {
    const float position[4] = {clip.x[k], clip.y[k], clip.z[k], clip.w[k]};
    std::memcpy(static_cast<void*>(&o.gl_Position), position, sizeof position);
}

// std::min(std::max(x, 0), 1), as math/vec.h's clamp computes it.
SGL_SIMD_INLINE float clamp01(float x) {
    const float lo = x < 0.0f ? 0.0f : x;
    return 1.0f < lo ? 1.0f : lo;
}

// Vertex lanes per group: the widest lane count this build holds in a register.
#if defined(__AVX512F__)
constexpr int VertexGroupLanes = 16;
#elif defined(__AVX__)
constexpr int VertexGroupLanes = 8;
#else
constexpr int VertexGroupLanes = 4;
#endif
static_assert(MaxVertexBatch % VertexGroupLanes == 0);

// Vertices first .. first + N of the batch (builtin_programs.cpp has the one-vertex forms);
// only those below `count` are written.
template <int N>
SGL_SIMD_INLINE void vertexGroup(VertexStage stage, const VertexLaneInput& u,
                                 const VertexLaneBatch& b, int first, int count, VertexOut* out) {
    F<N> pc[4];
    gather<N, 4>(b.position, first, pc);
    const V4<N> p{pc[0], pc[1], pc[2], pc[3]};
    const V4<N> clip = mul4<N>(u.clipFromObject, p);
    F<N> v[6];
    int varyings = 0;
    if (stage != VertexStage::Position) {
        const V4<N> eye = mul4<N>(u.eyeFromObject, p);
        F<N> nc[3];
        gather<N, 3>(b.normal, first, nc);
        const V3<N> nEye = mul3<N>(u.eyeNormalFromObject, {nc[0], nc[1], nc[2]});
        if (stage == VertexStage::Phong) {
            v[0] = eye.x, v[1] = eye.y, v[2] = eye.z;
            v[3] = nEye.x, v[4] = nEye.y, v[5] = nEye.z;
            varyings = 6;
        } else {
            // ka + kd * lambert(): I * max(0, N.L) / r^2 with r^2 clamped away from 0.
            const V3<N> n = safeNormalize<N>(nEye);
            const V3<N> d{splat<N>(u.lightPosition[0]) - eye.x,
                          splat<N>(u.lightPosition[1]) - eye.y,
                          splat<N>(u.lightPosition[2]) - eye.z};
            const F<N> r2 = maxLanes<N>(dot3(d, d), splat<N>(1e-12f));
            const F<N> r = sqrtLanes<N>(r2);
            const V3<N> l{d.x / r, d.y / r, d.z / r};
            const F<N> diffuse =
                splat<N>(u.lightIntensity) * maxLanes<N>(splat<N>(0.0f), dot3(n, l)) / r2;
            for (int c = 0; c < 3; ++c) v[c] = splat<N>(u.ka[c]) + splat<N>(u.kd[c]) * diffuse;
            varyings = 3;
        }
    }
    for (int k = 0; k < N && first + k < count; ++k) {
        VertexOut& o = out[first + k];
        storePosition<N>(o, clip, k);
        for (int c = 0; c < varyings; ++c) o.varyings[c] = v[c][k];
    }
}

// Vertices first .. first + N of a fixed-function batch (gl/fixed_function.cpp's vertex() and
// gl/lighting.cpp's evaluateLighting for LitVertexInput's configuration, operation for
// operation); only those below `count` are written.
template <int N>
SGL_SIMD_INLINE void litGroup(const LitVertexInput& u, const VertexLaneBatch& b, int first,
                              int count, VertexOut* out) {
    const F<N> zero = splat<N>(0.0f), one = splat<N>(1.0f);
    F<N> pc[4], nc[3];
    gather<N, 4>(b.position, first, pc);
    const V4<N> p{pc[0], pc[1], pc[2], pc[3]};
    const V4<N> clip = mul4<N>(u.clipFromObject, p);
    if (!u.lighting) {
        for (int k = 0; k < N && first + k < count; ++k) {
            VertexOut& o = out[first + k];
            storePosition<N>(o, clip, k);
            for (int c = 0; c < 4; ++c) o.varyings[c] = clamp01(b.color[c][first + k]);
        }
        return;
    }
    gather<N, 3>(b.normal, first, nc);
    const V4<N> eye4 = mul4<N>(u.eyeFromObject, p);
    V3<N> n = mul3<N>(u.normalFromObject, {nc[0], nc[1], nc[2]});
    if (u.normalize) {
        const F<N> len = sqrtLanes<N>(dot3(n, n));
        const auto ok = len > zero;
        n = {ok ? n.x / len : n.x, ok ? n.y / len : n.y, ok ? n.z / len : n.z};
    } else {
        const F<N> s = splat<N>(u.rescale);
        n = {n.x * s, n.y * s, n.z * s};
    }
    const auto hasW = eye4.w != zero;
    const V3<N> e{hasW ? eye4.x / eye4.w : eye4.x, hasW ? eye4.y / eye4.w : eye4.y,
                  hasW ? eye4.z / eye4.w : eye4.z};
    F<N> color[3] = {splat<N>(u.base[0]), splat<N>(u.base[1]), splat<N>(u.base[2])};
    for (int li = 0; li < u.lights; ++li) {
        const LitVertexInput::Light& l = u.light[li];
        V3<N> vp;
        F<N> attenuation = one;
        if (l.positional) {
            const V3<N> d{splat<N>(l.position[0]) - e.x, splat<N>(l.position[1]) - e.y,
                          splat<N>(l.position[2]) - e.z};
            const F<N> dist = sqrtLanes<N>(dot3(d, d));
            const auto ok = dist > zero;
            vp = {ok ? d.x / dist : zero, ok ? d.y / dist : zero, ok ? d.z / dist : zero};
            attenuation = one / (splat<N>(l.attenuation[0]) + splat<N>(l.attenuation[1]) * dist +
                                 splat<N>(l.attenuation[2]) * dist * dist);
        } else {
            vp = {splat<N>(l.direction[0]), splat<N>(l.direction[1]), splat<N>(l.direction[2])};
        }
        const F<N> k = attenuation * one;  // times the spot factor, 1
        const F<N> dnl = dot3(n, vp);
        const F<N> diffuse = dnl < zero ? zero : dnl;
        const auto lit = k != zero;  // a light whose factor is 0 adds nothing
        for (int c = 0; c < 3; ++c) {
            const F<N> term = splat<N>(l.ambient[c]) + diffuse * splat<N>(l.diffuse[c]);
            color[c] = lit ? color[c] + k * term : color[c];
        }
    }
    for (int k = 0; k < N && first + k < count; ++k) {
        VertexOut& o = out[first + k];
        storePosition<N>(o, clip, k);
        for (int c = 0; c < 3; ++c) o.varyings[c] = clamp01(color[c][k]);
        o.varyings[3] = u.alpha;
    }
}

}  // namespace

// Groups of VertexGroupLanes; the last group's lanes past `count` compute on the batch's
// padding and are not written.
__attribute__((flatten)) void litVertexLanes(const LitVertexInput& u, const VertexLaneBatch& b,
                                            int count, VertexOut* out) {
    for (int first = 0; first < count; first += VertexGroupLanes)
        litGroup<VertexGroupLanes>(u, b, first, count, out);
}

__attribute__((flatten)) void vertexLanes(VertexStage stage, const VertexLaneInput& u,
                                         const VertexLaneBatch& b, int count, VertexOut* out) {
    for (int first = 0; first < count; first += VertexGroupLanes)
        vertexGroup<VertexGroupLanes>(stage, u, b, first, count, out);
}

__attribute__((flatten)) void blinnPhongQuads(const BlinnPhongProgram& p, FragmentQuad* quads,
                                             int count) {
#if defined(__AVX512F__)
    // Four quads in 16 lanes, two in 8, one in 4.
    for (; count >= 4; count -= 4, quads += 4) blinnPhong<16>(p, quads);
#endif
#if defined(__AVX__)
    for (; count >= 2; count -= 2, quads += 2) blinnPhong<8>(p, quads);
#endif
    for (; count > 0; --count, ++quads) blinnPhong<4>(p, quads);
}

// Lanes first .. first + N of the FragmentLanes.
template <int N>
SGL_SIMD_INLINE void blinnPhongLanes(const BlinnPhongProgram& p, const FragmentLanes& lanes,
                                     int first, uint32_t* rgba) {
    F<N> in[6], ch[3];
    for (int c = 0; c < 6; ++c) std::memcpy(&in[c], lanes.varyings[c] + first, sizeof(F<N>));
    blinnPhongChannels<N>(p, in, ch);
    const typename Wide<N>::I packed = packRgba8<N>(ch);
    std::memcpy(rgba + first, &packed, sizeof packed);
}

// All MaxLaneBatch lanes are computed (they are readable), in the widest vectors of the build;
// `rgba` has room for MaxLaneBatch words.
__attribute__((flatten)) void blinnPhongLanesRgba8(const BlinnPhongProgram& p,
                                                  const FragmentLanes& lanes, uint32_t* rgba) {
    static_assert(MaxLaneBatch == 16);
#if defined(__AVX512F__)
    blinnPhongLanes<16>(p, lanes, 0, rgba);
#elif defined(__AVX__)
    blinnPhongLanes<8>(p, lanes, 0, rgba);
    if (lanes.count > 8) blinnPhongLanes<8>(p, lanes, 8, rgba);
#else
    for (int first = 0; first < lanes.count; first += 4) blinnPhongLanes<4>(p, lanes, first, rgba);
#endif
}

__attribute__((flatten)) void blinnPhongQuadsRgba8(const BlinnPhongProgram& p,
                                                  FragmentQuad* quads, int count,
                                                  uint32_t (*rgba)[4]) {
#if defined(__AVX512F__)
    for (; count >= 4; count -= 4, quads += 4, rgba += 4) blinnPhong<16>(p, quads, rgba);
#endif
#if defined(__AVX__)
    for (; count >= 2; count -= 2, quads += 2, rgba += 2) blinnPhong<8>(p, quads, rgba);
#endif
    for (; count > 0; --count, ++quads, ++rgba) blinnPhong<4>(p, quads, rgba);
}

}  // namespace sgl::SGL_SIMD_NS
