// SPDX-License-Identifier: MIT
// 2D textures for shaders: mip levels of RGBA8 texels, sampler state (filters, wrap modes,
// LOD), and sampling of one 2x2 fragment quad with GL's level-of-detail selection
// (GL 1.5 §3.8.8). No GL types: gl/ translates its enums into these.
//
// Texels are stored as unorm8 RGBA, already expanded from the GL base format (luminance L as
// (L, L, L, 1), alpha A as (0, 0, 0, A), intensity I as (I, I, I, I)), because that is what
// Mesa's llvmpipe stores for unsized and 8-bit internal formats, and sampling must give its
// values. Where the spec leaves freedom the sampler does what llvmpipe (Mesa 22.3) does:
//  - one level of detail per 2x2 quad, from the quad's upper row, lane 3 - lane 2 (d/dx),
//    and its left column, lane 0 - lane 2 (d/dy): llvmpipe differences its top-left lane
//    with its right and lower neighbours, and its rows run top-down (GL's upper row first);
//    rho^2 = max(dsdx^2 + dtdx^2, dsdy^2 + dtdy^2) in texels of the base level (the default
//    GALLIVM_PERF: no rho approximation, no brilinear);
//  - lambda = 0.5 * fastLog2(rho^2), fastLog2 being the piecewise-linear log2 (exact at powers
//    of two); NEAREST_MIPMAP_* picks round(log2 rho) exactly from the exponent of rho^2;
//  - the magnification/minification switch at c = 0 for every filter combination (GL 3.1+
//    allows this; GL 1.5's c = 0.5 case is not what llvmpipe does);
//  - REPEAT and CLAMP_TO_EDGE filter in 8-bit fixed point (llvmpipe's AoS path): coordinates
//    with 8 fractional bits, weights w in [0, 255], lerp a + ((w (b - a) + 128) >> 8) per
//    channel, x first, then y, then between mip levels with weight trunc(256 * frac(lambda));
//  - CLAMP, CLAMP_TO_BORDER and MIRRORED_REPEAT filter in float (llvmpipe's SoA path).
#pragma once

#include <cstdint>
#include <vector>

#include "math/vec.h"

namespace sgl {

enum class TexFilter : uint8_t {
    Nearest,
    Linear,
    NearestMipmapNearest,
    LinearMipmapNearest,
    NearestMipmapLinear,
    LinearMipmapLinear,
};
enum class TexWrap : uint8_t { Repeat, Clamp, ClampToEdge, ClampToBorder, MirroredRepeat };

/// True for the four *_MIPMAP_* filters.
constexpr bool isMipmapFilter(TexFilter f) {
    return f != TexFilter::Nearest && f != TexFilter::Linear;
}

/// GL's texture parameters (GL 1.5 table 6.16 defaults).
struct SamplerState {
    TexFilter minFilter = TexFilter::NearestMipmapLinear;
    TexFilter magFilter = TexFilter::Linear;
    TexWrap wrapS = TexWrap::Repeat, wrapT = TexWrap::Repeat;
    /// Border colour as a texel of the texture's base format (gl/ converts it), each
    /// component in [0, 1].
    vec4 borderColor{0, 0, 0, 0};
    float minLod = -1000.0f, maxLod = 1000.0f;
    int baseLevel = 0, maxLevel = 1000;
};

/// One mip level: width x height RGBA8 texels, row 0 first (t = 0 side).
struct TexLevel {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  ///< 4 * width * height bytes

    bool empty() const { return width <= 0 || height <= 0; }
    const uint8_t* texel(int x, int y) const {
        return rgba.data() + (size_t(y) * size_t(width) + size_t(x)) * 4;
    }
};

/// A mipmapped 2D texture.
class Texture2D {
  public:
    /// Most levels a texture has (level 0 up to 2^15 texels wide).
    static constexpr int MaxLevels = 16;

    /// Replaces level `level` (0..MaxLevels-1); `rgba` holds 4 * width * height bytes.
    void setLevel(int level, int width, int height, std::vector<uint8_t> rgba);
    /// Level `level`, or an empty level when it was never set.
    const TexLevel& level(int level) const;
    TexLevel* mutableLevel(int level);
    int levelCount() const { return int(levels_.size()); }

    /// Samples the four lanes of a fragment quad at texture coordinates (s, t) in [0, 1]
    /// texture space; lane layout as FragmentQuad (lane i at pixel (x + (i & 1), y + (i >> 1)),
    /// GL window coordinates); the level of detail comes from lanes 3 - 2 (d/dx) and
    /// 0 - 2 (d/dy), as llvmpipe's. The texture must be complete for `sampler` (gl/ checks);
    /// otherwise missing levels sample as transparent black.
    void sampleQuad(const SamplerState& sampler, const float s[4], const float t[4],
                    vec4 out[4]) const;

    /// Level selection of one quad, exposed for tests: which filter applies, the one or two
    /// levels and the mip weight in [0, 1) (0 unless two levels are blended).
    struct LodChoice {
        TexFilter filter = TexFilter::Nearest;  ///< Nearest or Linear image filter
        int level0 = 0, level1 = 0;
        float mipWeight = 0.0f;
    };
    LodChoice chooseLod(const SamplerState& sampler, const float s[4], const float t[4]) const;

  private:
    std::vector<TexLevel> levels_;
};

}  // namespace sgl
