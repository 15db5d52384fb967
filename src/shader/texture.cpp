// SPDX-License-Identifier: MIT
// The 2D texture sampler: GL 1.5 §3.8.8 level of detail, §3.8.7 wrap modes, §3.8.8-9
// filters, with llvmpipe's choices where the spec leaves freedom (see texture.h).
#include "shader/texture.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace sgl {

namespace {

/// unorm8 to float as llvmpipe converts it: v * (1/255) in float.
inline float unorm8ToFloat(uint8_t v) { return float(v) * (1.0f / 255.0f); }

/// floor of a float as an int, saturating far outside the int range (huge or NaN
/// coordinates stay defined; any texel is then as good as another).
inline int ifloorSat(float x) {
    if (!(x > -1073741824.0f)) return -1073741824;  // also NaN
    if (x > 1073741824.0f) return 1073741824;
    return int(std::floor(x));
}
/// Round to nearest, ties to even (cvtps2dq), saturating like ifloorSat.
inline int iroundSat(float x) {
    if (!(x > -1073741824.0f)) return -1073741824;
    if (x > 1073741824.0f) return 1073741824;
    return int(std::nearbyint(x));
}

inline bool isPow2(int v) { return v > 0 && (v & (v - 1)) == 0; }

/// x - floor(x); may be 1.0 for tiny negative x (llvmpipe's lp_build_fract).
inline float fract(float x) { return x - std::floor(x); }
/// fract clamped below 1 (lp_build_fract_safe).
inline float fractSafe(float x) { return std::min(fract(x), 0.99999994f); }

/// GL's mirror of a coordinate into [0, 1]: |2 (x/2 - round(x/2))|.
inline float mirror01(float x) {
    const float h = x * 0.5f;
    const float f = h - std::nearbyint(h);
    const float m = std::fabs(f + f);
    return m > 0.0f ? m : 0.0f;  // NaN -> 0
}

/// The piecewise-linear log2 llvmpipe uses for the level of detail: with x = m 2^e,
/// m in [1, 2), it is (e - 1) + m, exact at powers of two. Bit-exact for 0 and denormals
/// too (biased exponent 0 reads as e = -127).
inline float fastLog2(float x) {
    const uint32_t bits = std::bit_cast<uint32_t>(x);
    const int e = int((bits >> 23) & 0xffu) - 127;
    const float m = std::bit_cast<float>((bits & 0x7fffffu) | 0x3f800000u);
    return float(e - 1) + m;
}
/// round(log2(sqrt(x))) from the exponent of x alone: floor((e + 1) / 2).
inline int ilog2Sqrt(float x) {
    const uint32_t bits = std::bit_cast<uint32_t>(x);
    const int e = int((bits >> 23) & 0xffu) - 127 + 1;
    return e >> 1;  // arithmetic shift: floor
}

inline int floorLog2(int v) {
    int r = 0;
    while (v > 1) v >>= 1, ++r;
    return r;
}

/// 8-bit fixed-point lerp of llvmpipe's AoS path: a + round(w (b - a) / 256) with ties up
/// (pmulhrsw of w and (b - a) << 7 is ((w (b - a) >> 7) + 1) >> 1).
inline int lerp8(int a, int b, int w) { return a + ((w * (b - a) + 128) >> 8); }

/// Texel index for nearest filtering along one axis of `size` texels.
int wrapNearest(float s, int size, TexWrap wrap) {
    switch (wrap) {
        case TexWrap::Repeat:
            if (isPow2(size)) return ifloorSat(s * float(size)) & (size - 1);
            return std::min(int(fractSafe(s) * float(size)), size - 1);
        case TexWrap::Clamp:
        case TexWrap::ClampToEdge:
            return std::clamp(ifloorSat(s * float(size)), 0, size - 1);
        case TexWrap::ClampToBorder:
            return std::clamp(ifloorSat(s * float(size)), -1, size);  // outside: border
        case TexWrap::MirroredRepeat:
            return std::min(int(mirror01(s) * float(size)), size - 1);
    }
    return 0;
}

/// The two texels and 8-bit weight of fixed-point linear filtering (REPEAT, CLAMP_TO_EDGE).
struct Linear8 {
    int i0, i1, w;
};
Linear8 wrapLinear8(float s, int size, TexWrap wrap) {
    if (wrap == TexWrap::Repeat && !isPow2(size)) {
        // Non-power-of-two repeat: wrap first, then scale (no 0.5 / size division).
        int u = iroundSat(fract(s) * float(size) * 256.0f) - 128;
        const int w = u & 255;
        int i = u >> 8;
        if (i < 0) i = size - 1;
        i = std::min(i, size - 1);
        return {i, i == size - 1 ? 0 : i + 1, w};
    }
    const int u = iroundSat(s * float(size * 256)) - 128;
    const int w = u & 255;
    const int i = u >> 8;
    if (wrap == TexWrap::Repeat) return {i & (size - 1), (i + 1) & (size - 1), w};
    return {std::clamp(i, 0, size - 1), std::clamp(i + 1, 0, size - 1), w};  // ClampToEdge
}

/// The two texel indices (outside [0, size) means border) and weight of float filtering.
struct LinearF {
    int i0, i1;
    float w;
};
LinearF wrapLinearF(float s, int size, TexWrap wrap) {
    const float fsize = float(size);
    float u = 0.0f;
    switch (wrap) {
        case TexWrap::Repeat: {
            if (isPow2(size)) {
                u = s * fsize - 0.5f;
                const int i = ifloorSat(u);
                return {i & (size - 1), (i + 1) & (size - 1), u - std::floor(u)};
            }
            u = fract(s) * fsize - 0.5f;
            int i = ifloorSat(u);
            const float w = u - std::floor(u);
            if (u < 0.0f) i = size - 1;
            i = std::min(i, size - 1);
            return {i, i == size - 1 ? 0 : i + 1, w};
        }
        case TexWrap::Clamp:  // GL 1.x CLAMP: u in [0, size], the border blends in
            u = std::clamp(s * fsize, 0.0f, fsize) - 0.5f;
            break;
        case TexWrap::ClampToEdge: {
            u = std::clamp(s * fsize - 0.5f, 0.0f, fsize - 1.0f);
            const int i = ifloorSat(u);
            return {i, std::min(i + 1, size - 1), u - std::floor(u)};
        }
        case TexWrap::ClampToBorder:
            u = std::clamp(s * fsize, -0.5f, fsize + 0.5f) - 0.5f;
            break;
        case TexWrap::MirroredRepeat: {
            u = mirror01(s) * fsize - 0.5f;
            const int i = ifloorSat(u);
            return {std::max(i, 0), std::min(i + 1, size - 1), u - std::floor(u)};
        }
    }
    if (!(u == u)) u = 0.0f;  // NaN
    const int i = ifloorSat(u);
    return {i, i + 1, u - std::floor(u)};
}

inline bool fixedPointPath(const SamplerState& sm) {
    auto simple = [](TexWrap w) { return w == TexWrap::Repeat || w == TexWrap::ClampToEdge; };
    return simple(sm.wrapS) && simple(sm.wrapT);
}

/// One texel of `lv` in 8-bit fixed point, nearest or bilinear.
void sample8(const TexLevel& lv, bool linear, const SamplerState& sm, float s, float t,
             int out[4]) {
    if (!linear) {
        const uint8_t* p =
            lv.texel(wrapNearest(s, lv.width, sm.wrapS), wrapNearest(t, lv.height, sm.wrapT));
        for (int c = 0; c < 4; ++c) out[c] = p[c];
        return;
    }
    const Linear8 x = wrapLinear8(s, lv.width, sm.wrapS);
    const Linear8 y = wrapLinear8(t, lv.height, sm.wrapT);
    const uint8_t* p00 = lv.texel(x.i0, y.i0);
    const uint8_t* p01 = lv.texel(x.i1, y.i0);
    const uint8_t* p10 = lv.texel(x.i0, y.i1);
    const uint8_t* p11 = lv.texel(x.i1, y.i1);
    for (int c = 0; c < 4; ++c) {
        const int bottom = lerp8(p00[c], p01[c], x.w);
        const int top = lerp8(p10[c], p11[c], x.w);
        out[c] = lerp8(bottom, top, y.w);
    }
}

/// A texel as float, or the border colour outside the level.
inline vec4 fetchF(const TexLevel& lv, int x, int y, const vec4& border) {
    if (x < 0 || y < 0 || x >= lv.width || y >= lv.height) return border;
    const uint8_t* p = lv.texel(x, y);
    return {unorm8ToFloat(p[0]), unorm8ToFloat(p[1]), unorm8ToFloat(p[2]), unorm8ToFloat(p[3])};
}

inline vec4 lerpF(const vec4& a, const vec4& b, float w) {
    return {std::fma(w, b.x - a.x, a.x), std::fma(w, b.y - a.y, a.y), std::fma(w, b.z - a.z, a.z),
            std::fma(w, b.w - a.w, a.w)};
}

/// One texel of `lv` in float (CLAMP, CLAMP_TO_BORDER, MIRRORED_REPEAT), nearest or bilinear.
vec4 sampleF(const TexLevel& lv, bool linear, const SamplerState& sm, float s, float t) {
    if (!linear)
        return fetchF(lv, wrapNearest(s, lv.width, sm.wrapS), wrapNearest(t, lv.height, sm.wrapT),
                      sm.borderColor);
    const LinearF x = wrapLinearF(s, lv.width, sm.wrapS);
    const LinearF y = wrapLinearF(t, lv.height, sm.wrapT);
    const vec4 bottom =
        lerpF(fetchF(lv, x.i0, y.i0, sm.borderColor), fetchF(lv, x.i1, y.i0, sm.borderColor), x.w);
    const vec4 top =
        lerpF(fetchF(lv, x.i0, y.i1, sm.borderColor), fetchF(lv, x.i1, y.i1, sm.borderColor), x.w);
    return lerpF(bottom, top, y.w);
}

const TexLevel kEmptyLevel{};

}  // namespace

void Texture2D::setLevel(int level, int width, int height, std::vector<uint8_t> rgba) {
    if (level < 0 || level >= MaxLevels) return;
    if (int(levels_.size()) <= level) levels_.resize(size_t(level) + 1);
    TexLevel& lv = levels_[size_t(level)];
    const bool ok = width > 0 && height > 0 && rgba.size() == size_t(width) * size_t(height) * 4;
    lv.width = ok ? width : 0;
    lv.height = ok ? height : 0;
    lv.rgba = ok ? std::move(rgba) : std::vector<uint8_t>{};
}

const TexLevel& Texture2D::level(int level) const {
    if (level < 0 || level >= int(levels_.size())) return kEmptyLevel;
    return levels_[size_t(level)];
}

TexLevel* Texture2D::mutableLevel(int level) {
    if (level < 0 || level >= int(levels_.size())) return nullptr;
    return &levels_[size_t(level)];
}

Texture2D::LodChoice Texture2D::chooseLod(const SamplerState& sm, const float s[4],
                                          const float t[4]) const {
    LodChoice r;
    const int base = std::clamp(sm.baseLevel, 0, MaxLevels - 1);
    const TexLevel& b = level(base);
    r.level0 = r.level1 = base;
    if (b.empty()) return r;

    const TexFilter minImg =
        (sm.minFilter == TexFilter::Nearest || sm.minFilter == TexFilter::NearestMipmapNearest ||
         sm.minFilter == TexFilter::NearestMipmapLinear)
            ? TexFilter::Nearest
            : TexFilter::Linear;
    const TexFilter mag =
        sm.magFilter == TexFilter::Nearest ? TexFilter::Nearest : TexFilter::Linear;
    const bool mip = isMipmapFilter(sm.minFilter);
    if (!mip && minImg == mag) {  // no level of detail needed at all
        r.filter = minImg;
        return r;
    }

    // rho^2 of the quad in base-level texels (llvmpipe: no sqrt, per quad, inf/NaN -> 0).
    // llvmpipe's d/dx is its top-right minus top-left lane, and its rows run top-down, so in
    // GL window coordinates d/dx is taken along the quad's upper row (lanes 3 - 2) and d/dy
    // down its left column (lanes 0 - 2, the sign squares away). Under perspective the two
    // rows differ: using the lower row gave level blends up to 23/255 off (tex_mipmap_filters).
    const float fw = float(b.width), fh = float(b.height);
    const float sx = (s[3] - s[2]) * fw, tx = (t[3] - t[2]) * fh;
    const float sy = (s[0] - s[2]) * fw, ty = (t[0] - t[2]) * fh;
    float rho2 = std::max(sx * sx + tx * tx, sy * sy + ty * ty);
    if (!std::isfinite(rho2)) rho2 = 0.0f;

    if (!mip) {
        r.filter = rho2 > 1.0f ? minImg : mag;
        return r;
    }

    const int last =
        std::clamp(std::min(sm.maxLevel, base + floorLog2(std::max(b.width, b.height))), base,
                   std::max(base, levelCount() - 1));
    const bool mipLinear = sm.minFilter == TexFilter::NearestMipmapLinear ||
                           sm.minFilter == TexFilter::LinearMipmapLinear;

    // Mesa's state tracker: min_lod = max(MinLod, 0), swapped with max_lod if larger.
    float lodMin = std::max(sm.minLod, 0.0f), lodMax = sm.maxLod;
    if (lodMax < lodMin) std::swap(lodMin, lodMax);

    bool minified = false;
    int ipart = 0;
    float fpart = 0.0f;
    if (lodMin == lodMax) {  // a fixed level of detail
        const float lod = lodMin;
        minified = lod > 0.0f;
        if (mipLinear) {
            ipart = int(std::floor(lod)), fpart = lod - std::floor(lod);
        } else {
            ipart = iroundSat(lod);
        }
    } else {
        const bool applyMin = lodMin > 0.0f;
        const bool applyMax = lodMax < float(last);
        if (!applyMin && !applyMax && !mipLinear) {
            ipart = ilog2Sqrt(rho2);  // exact round(log2 rho)
            minified = rho2 > 1.0f;
        } else {
            float lod = 0.5f * fastLog2(rho2);
            if (applyMax) lod = std::min(lod, lodMax);
            if (applyMin) lod = std::max(lod, lodMin);
            minified = lod > 0.0f;
            if (mipLinear) {
                ipart = ifloorSat(lod), fpart = lod - std::floor(lod);
            } else {
                ipart = iroundSat(lod);
            }
        }
    }

    if (!minified) {
        r.filter = mag;
        return r;  // magnification samples the base level
    }
    r.filter = minImg;
    if (!mipLinear) {
        r.level0 = r.level1 = std::clamp(base + ipart, base, last);
        return r;
    }
    int l0 = base + ipart;
    if (l0 < base) {
        r.level0 = r.level1 = base;
    } else if (l0 >= last) {
        r.level0 = r.level1 = last;
    } else {
        r.level0 = l0, r.level1 = l0 + 1, r.mipWeight = fpart;
    }
    return r;
}

void Texture2D::sampleQuad(const SamplerState& sm, const float s[4], const float t[4],
                           vec4 out[4]) const {
    const LodChoice lod = chooseLod(sm, s, t);
    const TexLevel& l0 = level(lod.level0);
    const TexLevel& l1 = level(lod.level1);
    if (l0.empty() || l1.empty()) {
        for (int i = 0; i < 4; ++i) out[i] = vec4(0, 0, 0, 0);
        return;
    }
    const bool linear = lod.filter == TexFilter::Linear;
    if (fixedPointPath(sm)) {
        const int w8 = int(lod.mipWeight * 256.0f);  // truncation, as llvmpipe's fptosi
        for (int i = 0; i < 4; ++i) {
            int c0[4];
            sample8(l0, linear, sm, s[i], t[i], c0);
            if (w8 > 0) {
                int c1[4];
                sample8(l1, linear, sm, s[i], t[i], c1);
                for (int c = 0; c < 4; ++c) c0[c] = lerp8(c0[c], c1[c], w8);
            }
            out[i] = vec4(unorm8ToFloat(uint8_t(c0[0])), unorm8ToFloat(uint8_t(c0[1])),
                          unorm8ToFloat(uint8_t(c0[2])), unorm8ToFloat(uint8_t(c0[3])));
        }
        return;
    }
    for (int i = 0; i < 4; ++i) {
        vec4 c = sampleF(l0, linear, sm, s[i], t[i]);
        if (lod.mipWeight > 0.0f) c = lerpF(c, sampleF(l1, linear, sm, s[i], t[i]), lod.mipWeight);
        out[i] = c;
    }
}

}  // namespace sgl
