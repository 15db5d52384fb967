// SPDX-License-Identifier: MIT
// 2D textures for shaders: mip levels of RGBA texels, sampler state (filters, wrap modes,
// LOD), and sampling of one 2x2 fragment quad with GL's level-of-detail selection
// (GL 1.5 §3.8.8). No GL types: gl/ translates its enums into these.
// SKELETON (issue #4): interface fixed, implementation being written.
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

/// GL's texture parameters (GL 1.5 table 6.16 defaults).
struct SamplerState {
    TexFilter minFilter = TexFilter::NearestMipmapLinear;
    TexFilter magFilter = TexFilter::Linear;
    TexWrap wrapS = TexWrap::Repeat, wrapT = TexWrap::Repeat;
    vec4 borderColor{0, 0, 0, 0};
    float minLod = -1000.0f, maxLod = 1000.0f;
    int baseLevel = 0, maxLevel = 1000;
};

/// A mipmapped 2D texture.
class Texture2D {
  public:
    /// Samples the four lanes of a fragment quad at texture coordinates (s, t) in [0, 1]
    /// texture space; lane layout as FragmentQuad (lane 1 - lane 0 is d/dx, lane 2 - lane 0 is
    /// d/dy), from which the level of detail is computed.
    void sampleQuad(const SamplerState& sampler, const float s[4], const float t[4],
                    vec4 out[4]) const;
};

}  // namespace sgl
