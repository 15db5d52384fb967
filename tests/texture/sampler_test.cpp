// SPDX-License-Identifier: MIT
// Hand-computed cases of the sampler (shader/texture.h): the 8-bit fixed-point lerp, wrap
// modes, level-of-detail selection with llvmpipe's fast log2, the c = 0 switch, and border
// blending of GL 1.x CLAMP.
#include <gtest/gtest.h>

#include "shader/texture.h"

namespace {

using sgl::SamplerState;
using sgl::TexFilter;
using sgl::Texture2D;
using sgl::TexWrap;
using sgl::vec4;

std::vector<uint8_t> gray(std::initializer_list<int> values) {
    std::vector<uint8_t> p;
    for (int v : values) p.insert(p.end(), {uint8_t(v), uint8_t(v), uint8_t(v), 255});
    return p;
}

vec4 sampleAt(const Texture2D& t, const SamplerState& sm, float s, float tt) {
    const float ss[4] = {s, s, s, s}, ts[4] = {tt, tt, tt, tt};
    vec4 out[4];
    t.sampleQuad(sm, ss, ts, out);
    return out[0];
}

TEST(Sampler, FixedPointLerpRoundsHalfUp) {
    Texture2D t;
    t.setLevel(0, 2, 1, gray({0, 255}));
    SamplerState sm;
    sm.minFilter = sm.magFilter = TexFilter::Linear;
    sm.wrapS = sm.wrapT = TexWrap::ClampToEdge;
    // s = 0.5: u = 0.5 * 512 - 128 = 128 -> texel 0, w = 128: 0 + (128 * 255 + 128) >> 8 = 128.
    EXPECT_EQ(sampleAt(t, sm, 0.5f, 0.5f).x, 128 * (1.0f / 255.0f));
    // s = 0.3: round(153.6) - 128 = 26: 0 + (26 * 255 + 128) >> 8 = 26.
    EXPECT_EQ(sampleAt(t, sm, 0.3f, 0.5f).x, 26 * (1.0f / 255.0f));
}

TEST(Sampler, WrapModesNearest) {
    Texture2D t;
    t.setLevel(0, 4, 1, gray({10, 20, 30, 40}));
    SamplerState sm;
    sm.minFilter = sm.magFilter = TexFilter::Nearest;
    sm.wrapS = TexWrap::Repeat;
    EXPECT_FLOAT_EQ(sampleAt(t, sm, -0.1f, 0.5f).x, 40 / 255.0f);  // floor(-0.4) = -1 -> texel 3
    sm.wrapS = TexWrap::ClampToEdge;
    EXPECT_FLOAT_EQ(sampleAt(t, sm, -0.1f, 0.5f).x, 10 / 255.0f);
    sm.wrapS = TexWrap::MirroredRepeat;
    EXPECT_FLOAT_EQ(sampleAt(t, sm, 1.3f, 0.5f).x, 30 / 255.0f);  // mirror 1.3 -> 0.7 -> texel 2
    sm.wrapS = TexWrap::ClampToBorder;
    sm.borderColor = vec4(1, 0, 0, 1);
    EXPECT_EQ(sampleAt(t, sm, 1.1f, 0.5f).x, 1.0f);
}

TEST(Sampler, Gl1ClampBlendsTheBorder) {
    Texture2D t;
    t.setLevel(0, 2, 2, gray({100, 100, 100, 100}));
    SamplerState sm;
    sm.minFilter = sm.magFilter = TexFilter::Linear;
    sm.wrapS = sm.wrapT = TexWrap::Clamp;
    sm.borderColor = vec4(0, 0, 0, 0);
    // At s = t = 0 the sample point is the texel corner: a quarter texel, three quarters
    // border (u = v = -0.5 -> weights 0.5 each way).
    const vec4 c = sampleAt(t, sm, 0.0f, 0.0f);
    EXPECT_NEAR(c.x, 25 / 255.0f, 1e-6f);
    EXPECT_NEAR(c.w, 0.25f, 1e-6f);
}

TEST(Sampler, LevelOfDetail) {
    Texture2D t;
    int w = 64;
    for (int l = 0; l < 7; ++l, w /= 2)
        t.setLevel(l, w, w, std::vector<uint8_t>(size_t(w) * size_t(w) * 4, uint8_t(l * 10)));
    SamplerState sm;
    auto quad = [](float d, float s[4], float tt[4]) {
        for (int i = 0; i < 4; ++i) s[i] = float(i & 1) * d, tt[i] = float(i >> 1) * d;
    };
    float s[4], tt[4];
    // rho = 4 texels per pixel: NEAREST_MIPMAP_NEAREST picks level 2.
    sm.minFilter = TexFilter::NearestMipmapNearest;
    quad(4.0f / 64, s, tt);
    auto lod = t.chooseLod(sm, s, tt);
    EXPECT_EQ(lod.level0, 2);
    EXPECT_EQ(lod.filter, TexFilter::Nearest);
    // rho = 3: lambda = 0.5 * fastLog2(9) = 0.5 * (3 - 1 + 9/8) = 1.5625 (log2 3 = 1.585).
    sm.minFilter = TexFilter::LinearMipmapLinear;
    quad(3.0f / 64, s, tt);
    lod = t.chooseLod(sm, s, tt);
    EXPECT_EQ(lod.level0, 1);
    EXPECT_EQ(lod.level1, 2);
    EXPECT_FLOAT_EQ(lod.mipWeight, 0.5625f);
    // rho = 1 exactly is magnification (c = 0): the mag filter on the base level.
    sm.magFilter = TexFilter::Nearest;
    quad(1.0f / 64, s, tt);
    lod = t.chooseLod(sm, s, tt);
    EXPECT_EQ(lod.filter, TexFilter::Nearest);
    EXPECT_EQ(lod.level0, 0);
    // MAX_LEVEL and MIN_LOD clamp.
    sm.maxLevel = 1;
    quad(32.0f / 64, s, tt);
    EXPECT_EQ(t.chooseLod(sm, s, tt).level0, 1);
    sm.maxLevel = 1000;
    sm.minLod = 2.0f;
    quad(1.0f / 64, s, tt);
    lod = t.chooseLod(sm, s, tt);
    EXPECT_EQ(lod.level0, 2);
    EXPECT_EQ(lod.filter, TexFilter::Linear);
}

TEST(Sampler, LevelOfDetailTakesDdxFromTheUpperRow) {
    // A quad whose rows differ (perspective): the lower row (lanes 0, 1) steps 2 texels in x,
    // the upper row (lanes 2, 3) 8 texels; t steps 1 texel upwards. llvmpipe takes d/dx from
    // its top row, which is GL's upper one: rho^2 = max(8^2, 1^2) = 64, lambda = 3 (the lower
    // row would give max(2^2, 1^2) = 4, lambda = 1).
    Texture2D t;
    for (int l = 0, w = 64; l < 7; ++l, w /= 2)
        t.setLevel(l, w, w, std::vector<uint8_t>(size_t(w) * size_t(w) * 4, 0));
    SamplerState sm;
    sm.minFilter = TexFilter::LinearMipmapLinear;
    const float s[4] = {0.0f, 2.0f / 64, 0.0f, 8.0f / 64};
    const float tt[4] = {0.0f, 0.0f, 1.0f / 64, 1.0f / 64};
    const auto lod = t.chooseLod(sm, s, tt);
    EXPECT_EQ(lod.level0, 3);
    EXPECT_EQ(lod.level1, 4);
    EXPECT_EQ(lod.mipWeight, 0.0f);
    // d/dy is the left column (lanes 0, 2): s stepping 16 texels there dominates.
    const float s2[4] = {0.0f, 1.0f / 64, 16.0f / 64, 17.0f / 64};
    const auto lod2 = t.chooseLod(sm, s2, tt);  // rho^2 = 16^2 + 1 = 257: lambda 4.0019
    EXPECT_EQ(lod2.level0, 4);
    EXPECT_EQ(lod2.level1, 5);
    EXPECT_NEAR(lod2.mipWeight, 0.5f * (1.0f / 256.0f), 1e-6f);
}

TEST(Sampler, BadInputStaysDefined) {
    Texture2D t;
    SamplerState sm;
    float s[4] = {0, 1, 0, 1}, tt[4] = {0, 0, 1, 1};
    vec4 out[4];
    t.sampleQuad(sm, s, tt, out);  // no levels: transparent black
    EXPECT_TRUE(out[3] == vec4(0, 0, 0, 0));
    t.setLevel(0, 3, 3, gray({1, 2, 3, 4, 5, 6, 7, 8, 9}));
    sm.minFilter = TexFilter::Linear;
    const float huge[4] = {1e30f, -1e30f, 3e38f, 0.0f / 0.0f};
    for (TexWrap w : {TexWrap::Repeat, TexWrap::Clamp, TexWrap::ClampToEdge, TexWrap::ClampToBorder,
                      TexWrap::MirroredRepeat}) {
        sm.wrapS = sm.wrapT = w;
        t.sampleQuad(sm, huge, huge, out);
        for (int i = 0; i < 4; ++i) EXPECT_TRUE(out[i].x >= 0.0f && out[i].x <= 1.0f);
    }
}

}  // namespace
