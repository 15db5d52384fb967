// SPDX-License-Identifier: MIT
// softgl's sampler (shader/texture.h) against Mesa's llvmpipe: a screen-aligned quad with a
// texture in GL_REPLACE mode is drawn by OSMesa, and each pixel is compared with
// Texture2D::sampleQuad at that pixel's texture coordinates. Only Mesa's GL is linked here
// (softgl_shader has no GL symbols). Quads span the whole power-of-two framebuffer and the
// texture coordinates are dyadic, so llvmpipe's interpolated coordinates are exact and the
// comparison is exact for the fixed-point (REPEAT / CLAMP_TO_EDGE) path; the float path
// (CLAMP, CLAMP_TO_BORDER, MIRRORED_REPEAT) may differ by 1 in the final unorm8 rounding of
// non-representable float results (tolerance 1, stated per case).
// Perspective cases (qTop != 1) pass projective coordinates (s, t, 0, q): s numerators linear
// in x, t numerators linear in y, q from 1 at y = 0 to qTop at y = H, all dyadic at pixel
// centres, so the texture coordinates s/q, t/q change from row to row as on a receding floor
// (the two rows of a quad have different d/dx) while llvmpipe's interpolation stays exact.
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "shader/texture.h"

namespace {

constexpr int W = 64, H = 64;

struct MesaCase {
    std::string name;
    int texW, texH;
    int levels;  ///< levels uploaded (full chain when > 1)
    GLenum minFilter, magFilter, wrapS, wrapT;
    float s0, t0, s1, t1;  ///< texture coordinates at the quad's corners (0,0) and (W,H)
    int tolerance;
    float qTop = 1.0f;  ///< q at y = H (q = 1 at y = 0); 1 for affine cases
    float border[4] = {0.2f, 0.4f, 0.6f, 0.8f};
};

void PrintTo(const MesaCase& c, std::ostream* os) { *os << c.name; }

sgl::TexFilter toFilter(GLenum f) {
    switch (f) {
        case GL_NEAREST:
            return sgl::TexFilter::Nearest;
        case GL_LINEAR:
            return sgl::TexFilter::Linear;
        case GL_NEAREST_MIPMAP_NEAREST:
            return sgl::TexFilter::NearestMipmapNearest;
        case GL_LINEAR_MIPMAP_NEAREST:
            return sgl::TexFilter::LinearMipmapNearest;
        case GL_NEAREST_MIPMAP_LINEAR:
            return sgl::TexFilter::NearestMipmapLinear;
        default:
            return sgl::TexFilter::LinearMipmapLinear;
    }
}
sgl::TexWrap toWrap(GLenum w) {
    switch (w) {
        case GL_REPEAT:
            return sgl::TexWrap::Repeat;
        case GL_CLAMP:
            return sgl::TexWrap::Clamp;
        case GL_CLAMP_TO_EDGE:
            return sgl::TexWrap::ClampToEdge;
        case GL_CLAMP_TO_BORDER:
            return sgl::TexWrap::ClampToBorder;
        default:
            return sgl::TexWrap::MirroredRepeat;
    }
}

/// A deterministic, busy texel pattern (different per level so level choice shows).
std::vector<uint8_t> pattern(int w, int h, int level) {
    std::vector<uint8_t> p(size_t(w) * size_t(h) * 4);
    uint32_t x = 12345u + uint32_t(level) * 777u;
    for (auto& b : p) {
        x = x * 1664525u + 1013904223u;
        b = uint8_t(x >> 24);
    }
    return p;
}

class SamplerVsMesa : public ::testing::TestWithParam<MesaCase> {};

TEST_P(SamplerVsMesa, PixelsMatch) {
    const MesaCase& k = GetParam();
    std::vector<uint8_t> fb(size_t(W) * H * 4, 0);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    ASSERT_NE(ctx, nullptr);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx, fb.data(), GL_UNSIGNED_BYTE, W, H));

    sgl::Texture2D tex;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    int w = k.texW, h = k.texH;
    for (int l = 0; l < k.levels; ++l) {
        auto p = pattern(w, h, l);
        glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, p.data());
        tex.setLevel(l, w, h, p);
        w = std::max(1, w / 2), h = std::max(1, h / 2);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(k.minFilter));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(k.magFilter));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(k.wrapS));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(k.wrapT));
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, k.border);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_QUADS);
    glTexCoord4f(k.s0, k.t0, 0, 1), glVertex2f(0, 0);
    glTexCoord4f(k.s1, k.t0, 0, 1), glVertex2f(W, 0);
    glTexCoord4f(k.s1, k.t1, 0, k.qTop), glVertex2f(W, H);
    glTexCoord4f(k.s0, k.t1, 0, k.qTop), glVertex2f(0, H);
    glEnd();
    glFinish();
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));

    sgl::SamplerState sm;
    sm.minFilter = toFilter(k.minFilter);
    sm.magFilter = toFilter(k.magFilter);
    sm.wrapS = toWrap(k.wrapS);
    sm.wrapT = toWrap(k.wrapT);
    sm.borderColor = sgl::vec4(k.border[0], k.border[1], k.border[2], k.border[3]);

    int bad = 0, maxDiff = 0;
    for (int y = 0; y < H; y += 2) {
        for (int x = 0; x < W; x += 2) {
            float s[4], t[4];
            for (int i = 0; i < 4; ++i) {
                const float px = float(x + (i & 1)) + 0.5f, py = float(y + (i >> 1)) + 0.5f;
                // Exact dyadic numerators and q, then times 1/q as the fixed-function stage
                // does (llvmpipe's projective lookup gives the same, measured: tolerance 0).
                const float q = 1.0f + (k.qTop - 1.0f) * (py / H);
                const float inv = 1.0f / q;
                s[i] = (k.s0 + (k.s1 - k.s0) * (px / W)) * inv;
                t[i] = (k.t0 + (k.t1 - k.t0) * (py / H)) * inv;
            }
            sgl::vec4 out[4];
            tex.sampleQuad(sm, s, t, out);
            for (int i = 0; i < 4; ++i) {
                const int px = x + (i & 1), py = y + (i >> 1);
                const uint8_t* m = &fb[(size_t(py) * W + size_t(px)) * 4];
                for (int c = 0; c < 4; ++c) {
                    const int mine = int(std::nearbyint(std::clamp(out[i][c], 0.0f, 1.0f) * 255));
                    const int d = std::abs(mine - int(m[c]));
                    maxDiff = std::max(maxDiff, d);
                    if (d > k.tolerance && bad++ < 5)
                        ADD_FAILURE() << "pixel " << px << "," << py << " channel " << c
                                      << ": softgl " << mine << " mesa " << int(m[c]);
                }
            }
        }
    }
    EXPECT_EQ(bad, 0) << "max difference " << maxDiff;
    glDeleteTextures(1, &name);
    OSMesaDestroyContext(ctx);
}

// clang-format off
const MesaCase kCases[] = {
    // name, tex size, levels, min, mag, wrap s/t, s0 t0 s1 t1, tolerance (reason: see top)
    {"MagNearestRepeat", 16, 16, 1, GL_NEAREST, GL_NEAREST, GL_REPEAT, GL_REPEAT, -0.5f, -0.25f, 1.5f, 1.75f, 0},
    {"MagLinearRepeat", 16, 16, 1, GL_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT, -0.5f, -0.25f, 1.5f, 1.75f, 0},
    {"MagLinearRepeatNpot", 12, 10, 1, GL_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT, -0.5f, -0.25f, 1.5f, 1.75f, 0},
    {"MagNearestRepeatNpot", 12, 10, 1, GL_NEAREST, GL_NEAREST, GL_REPEAT, GL_REPEAT, -0.5f, -0.25f, 1.5f, 1.75f, 0},
    {"MagLinearEdge", 16, 8, 1, GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE, -0.5f, -0.25f, 1.5f, 1.75f, 0},
    {"MagLinearClamp", 16, 8, 1, GL_LINEAR, GL_LINEAR, GL_CLAMP, GL_CLAMP, -0.5f, -0.25f, 1.5f, 1.75f, 1},
    {"MagLinearBorder", 16, 8, 1, GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_BORDER, GL_CLAMP_TO_BORDER, -0.5f, -0.25f, 1.5f, 1.75f, 1},
    {"MagNearestBorder", 16, 8, 1, GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_BORDER, GL_CLAMP_TO_BORDER, -0.5f, -0.25f, 1.5f, 1.75f, 1},
    {"MagLinearMirror", 16, 8, 1, GL_LINEAR, GL_LINEAR, GL_MIRRORED_REPEAT, GL_MIRRORED_REPEAT, -1.5f, -1.25f, 1.5f, 1.75f, 1},
    {"MagLinearMixedWrap", 16, 8, 1, GL_LINEAR, GL_LINEAR, GL_REPEAT, GL_CLAMP, -0.5f, -0.25f, 1.5f, 1.75f, 1},
    {"MinNearestNoMip", 64, 64, 1, GL_NEAREST, GL_LINEAR, GL_REPEAT, GL_REPEAT, 0.0f, 0.0f, 3.0f, 2.0f, 0},
    {"MinLinearNoMip", 64, 64, 1, GL_LINEAR, GL_NEAREST, GL_REPEAT, GL_REPEAT, 0.0f, 0.0f, 3.0f, 2.0f, 0},
    {"MagOfMixedFilters", 16, 16, 1, GL_NEAREST, GL_LINEAR, GL_REPEAT, GL_REPEAT, 0.0f, 0.0f, 1.0f, 0.5f, 0},
    {"MipNearestNearest", 64, 64, 7, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR, GL_REPEAT, GL_REPEAT, 0.0f, 0.0f, 3.0f, 2.0f, 0},
    {"MipLinearNearest", 64, 64, 7, GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR, GL_REPEAT, GL_REPEAT, 0.0f, 0.0f, 3.0f, 1.5f, 0},
    {"MipNearestLinear", 64, 64, 7, GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT, 0.0f, 0.0f, 3.0f, 2.0f, 0},
    {"MipLinearLinear", 64, 64, 7, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT, 0.0f, 0.0f, 3.0f, 2.0f, 0},
    {"MipLinearLinearSmall", 64, 64, 7, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE, GL_REPEAT, 0.0f, 0.0f, 1.5f, 1.25f, 0},
    {"MipLinearLinearRect", 64, 16, 7, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST, GL_REPEAT, GL_REPEAT, 0.0f, 0.0f, 6.0f, 5.0f, 0},
    {"MipLinearLinearMag", 16, 16, 5, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST, GL_REPEAT, GL_REPEAT, 0.0f, 0.0f, 0.5f, 0.75f, 0},
    {"MipLinearLinearFloat", 64, 64, 7, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_MIRRORED_REPEAT, GL_CLAMP, 0.0f, 0.0f, 3.0f, 2.0f, 1},
    // Perspective (tex_mipmap_filters' receding floor): lambda from 3 (bottom, d/dy wins) to 0
    // (top, d/dx wins); where d/dx wins the blend weight depends on which row gives d/dx.
    {"PerspMipLinearLinear", 64, 64, 7, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST, GL_REPEAT, GL_REPEAT, 0.0f, 0.0f, 4.0f, 8.0f, 0, 4.0f},
    {"PerspMipNearestLinear", 64, 64, 7, GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST, GL_REPEAT, GL_REPEAT, 0.0f, 0.0f, 4.0f, 8.0f, 0, 4.0f},
    {"PerspMipLinearNearest", 64, 64, 7, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST, GL_REPEAT, GL_REPEAT, 0.0f, 0.0f, 4.0f, 8.0f, 0, 4.0f},
    {"PerspMipLinearLinearEdge", 32, 64, 7, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE, GL_REPEAT, 0.0f, 0.0f, 2.0f, 6.0f, 0, 3.0f},
    {"PerspMipLinearLinearFloat", 64, 64, 7, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST, GL_MIRRORED_REPEAT, GL_CLAMP, 0.0f, 0.0f, 4.0f, 8.0f, 1, 4.0f},
    // Large derivatives: lambda beyond the last level (6) at the bottom, clamped to it.
    {"PerspMipLinearLinearFar", 64, 64, 7, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST, GL_REPEAT, GL_REPEAT, 0.0f, 0.0f, 160.0f, 64.0f, 0, 8.0f},
    // No mipmaps, min != mag filter: the min/mag switch per quad from the same rho.
    {"PerspLinearNoMip", 64, 64, 1, GL_LINEAR, GL_NEAREST, GL_REPEAT, GL_REPEAT, 0.0f, 0.0f, 2.0f, 4.0f, 0, 4.0f},
    {"PerspNearestNoMip", 64, 64, 1, GL_NEAREST, GL_LINEAR, GL_REPEAT, GL_REPEAT, 0.0f, 0.0f, 2.0f, 4.0f, 0, 4.0f},
};
// clang-format on

INSTANTIATE_TEST_SUITE_P(Cases, SamplerVsMesa, ::testing::ValuesIn(kCases),
                         [](const auto& p) { return p.param.name; });

}  // namespace
