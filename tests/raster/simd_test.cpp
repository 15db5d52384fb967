// SPDX-License-Identifier: MIT
// Determinism across SIMD builds (issue #5): the triangle kernel's scalar, vector and AVX2
// builds (raster/tile_rasterizer_simd.inc), and the fragment-stage lane builds up to AVX-512
// (shader/builtin_lanes.inc, quads shaded in batches), give bit-identical colour, depth and
// statistics.
// Each scene varies what the kernel branches on: depth format and function, depth writes,
// polygon offset, blending and colour masks (the processQuad path), each interpolation mode,
// gl_FragCoord, discard, a scissor rectangle with odd edges, and perspective (w != 1).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "raster/pipeline.h"
#include "raster/tile_rasterizer.h"
#include "reference_raster.h"
#include "shader/builtin_programs.h"

namespace sgl {
namespace {

// Colours from every input the kernel computes: varyings, gl_FragCoord (x, y, z, w) and the
// facing; discards lanes whose first varying is above 0.8 when `discard` is set.
class ProbeProgram final : public Program {
  public:
    Interpolation interpolation = Interpolation::Smooth;
    bool discard = false;

    VaryingLayout layout() const override {
        VaryingLayout l;
        l.count = 4;
        l.set(0, 4, interpolation);
        return l;
    }
    void vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const override {
        out.gl_Position = in.attrib[0].fetch(index);
        const vec4 v = in.attrib[1].fetch(index);
        for (int k = 0; k < 4; ++k) out.varyings[k] = v[k];
    }
    void fragment(FragmentQuad& q) const override {
        for (int i = 0; i < 4; ++i) {
            const vec4& f = q.gl_FragCoord[i];
            q.gl_FragColor[i] =
                vec4(q.varying(0, i) * 0.5f + f.z * 0.5f, q.varying(1, i) + f.w * 0.25f,
                     q.varying(2, i) * (q.gl_FrontFacing ? 1.0f : 0.5f),
                     q.varying(3, i) + float(int(f.x + f.y) % 7) / 64.0f);
            if (discard && q.varying(0, i) > 0.8f) q.discard(i);
        }
    }
    bool mayDiscard() const override { return discard; }
};

struct Scene {
    DepthFormat format = DepthFormat::D24S8;
    CompareFunc func = CompareFunc::Less;
    bool depthTest = true, depthWrite = true, blend = false, colorMask = false;
    bool offset = false, scissor = false, discard = false;
    bool phong = false;  ///< BlinnPhongProgram (batched fragmentQuads) instead of the probe
    bool lambert = false;  ///< GouraudLambertProgram (a DirectColor: no fragment())
    bool constant = false;  ///< ConstantColorProgram (a DirectColor of constants only)
    /// VertexColorProgram (a DirectColor of four varyings: smooth, or flat when `flatColor`)
    bool vertexColor = false, flatColor = false;
    /// Small triangles instead: 1-40 pixels across, many crossing tile edges (the kernel's
    /// 8x8-block path, and the general one past its limits).
    bool small = false;
    Interpolation interpolation = Interpolation::Smooth;
};

using harness::Rendered;

Rendered render(const Scene& sc) {
    constexpr int W = 203, H = 141;  // odd: quads straddle the right and top edges
    Framebuffer fb = std::move(Framebuffer::create(W, H, sc.format).value());
    fb.clearColor(vec4(0.1f, 0.2f, 0.3f, 0.4f));
    if (sc.format != DepthFormat::None) fb.clearDepth(sc.func == CompareFunc::Greater ? 0.0 : 1.0);
    ThreadPool pool(2);
    Renderer r;
    r.setThreadPool(&pool);
    PipelineState st = harness::fullViewport(fb);
    st.depthTest = sc.depthTest;
    st.depthFunc = sc.func;
    st.depthWrite = sc.depthWrite;
    st.blend.enabled = sc.blend;
    st.blend.srcRgb = st.blend.srcAlpha = BlendFactor::SrcAlpha;
    st.blend.dstRgb = st.blend.dstAlpha = BlendFactor::OneMinusSrcAlpha;
    if (sc.colorMask) st.colorWrite[1] = false;
    if (sc.offset) st.polygonOffset = {.factor = 1.5f, .units = 2.0f, .fill = true};
    if (sc.scissor) {
        st.scissorTest = true;
        st.scissor = {17, 9, 151, 97};
    }
    ProbeProgram prog;
    prog.interpolation = sc.interpolation;
    prog.discard = sc.discard;
    std::mt19937 rng(2026);
    std::uniform_real_distribution<float> u(-1.3f, 1.3f), c(0.0f, 1.0f), w(0.4f, 3.0f);
    std::vector<vec4> pos, col;
    if (sc.small) {
        // Centres anywhere, the three vertices within `size` pixels of them, so that bounding
        // boxes from one pixel to a few quads and past the 8x8 block all occur, on and off
        // tile edges (tiles are 64 pixels). Every other triangle has its vertices on the
        // half-pixel grid (snapping takes the float NDC back to it exactly), so that edges
        // through pixel centres, where the fill rule decides, are common.
        std::uniform_real_distribution<float> unit(-1.0f, 1.0f), centreX(0.0f, float(W)),
            centreY(0.0f, float(H));
        std::uniform_int_distribution<int> size(1, 40);
        for (int i = 0; i < 3000; ++i) {
            const float cx = centreX(rng), cy = centreY(rng), cz = unit(rng) * 0.9f;
            const float sx = float(size(rng)), sy = float(size(rng));
            for (int k = 0; k < 3; ++k) {
                float x = cx + unit(rng) * sx, y = cy + unit(rng) * sy;
                if (i % 2) {
                    x = std::round(x * 2.0f) * 0.5f;
                    y = std::round(y * 2.0f) * 0.5f;
                }
                pos.push_back(vec4(x * 2.0f / float(W) - 1.0f, y * 2.0f / float(H) - 1.0f,
                                   cz + unit(rng) * 0.1f, 1.0f));
                col.push_back(vec4(c(rng), c(rng), c(rng), c(rng)));
            }
        }
    }
    for (int i = 0; i < (sc.small ? 0 : 3 * 400); ++i) {
        const float ww = w(rng);  // perspective: clip w differs per vertex
        pos.push_back(vec4(u(rng) * ww, u(rng) * ww, u(rng) * 0.9f * ww, ww));
        col.push_back(vec4(c(rng), c(rng), c(rng), c(rng)));
    }
    // Large triangles too, covering whole tiles and quads.
    for (int i = 0; i < (sc.small ? 0 : 3 * 6); ++i) {
        pos.push_back(vec4(u(rng) * 3.0f, u(rng) * 3.0f, u(rng) * 0.5f, 1.0f));
        col.push_back(vec4(c(rng), c(rng), c(rng), c(rng)));
    }
    DrawCall dc;
    dc.count = uint32_t(pos.size());
    // Blinn-Phong: clip positions as eye positions (identity transforms), colours as normals.
    BlinnPhongProgram phong;
    phong.light = {vec3(1.5f, 2.0f, 0.5f), 11.0f};
    phong.shininess = 32.0f;
    GouraudLambertProgram lambert;
    lambert.light = phong.light;
    ConstantColorProgram constant;
    constant.color = vec4(0.9f, 0.3f, 0.6f, 1.0f);
    VertexColorProgram vertexColor;
    vertexColor.flat = sc.flatColor;
    const Program& used = sc.phong         ? static_cast<const Program&>(phong)
                          : sc.lambert     ? static_cast<const Program&>(lambert)
                          : sc.constant    ? static_cast<const Program&>(constant)
                          : sc.vertexColor ? static_cast<const Program&>(vertexColor)
                                           : prog;
    VertexAttribs attribs = harness::makeAttribs(pos, &col);
    attribs.attrib[attrib::Color] = attribs.attrib[1];  // VertexColorProgram's colours
    Rendered out = harness::drawAndRead(r, fb, st, used, attribs, dc);
    EXPECT_TRUE(out.ok);
    return out;
}

std::vector<Scene> scenes() {
    std::vector<Scene> v;
    for (DepthFormat f : {DepthFormat::D16, DepthFormat::D24S8, DepthFormat::D32F})
        for (CompareFunc c : {CompareFunc::Less, CompareFunc::LessEqual, CompareFunc::Greater,
                              CompareFunc::NotEqual, CompareFunc::Always}) {
            Scene s;
            s.format = f;
            s.func = c;
            v.push_back(s);
        }
    Scene s;
    s.format = DepthFormat::None;
    s.depthTest = false;
    v.push_back(s);
    s = {};
    s.depthWrite = false;
    v.push_back(s);
    s = {};
    s.offset = true;
    v.push_back(s);
    s = {};
    s.blend = true;
    v.push_back(s);
    s = {};
    s.colorMask = true;
    v.push_back(s);
    s = {};
    s.scissor = true;
    v.push_back(s);
    s = {};
    s.discard = true;
    v.push_back(s);
    for (Interpolation i : {Interpolation::Flat, Interpolation::NoPerspective}) {
        s = {};
        s.interpolation = i;
        v.push_back(s);
    }
    s = {};
    s.phong = true;
    v.push_back(s);
    s = {};
    s.lambert = true;
    v.push_back(s);
    s = {};
    s.vertexColor = true;
    v.push_back(s);
    for (int program = 0; program < 5; ++program) {
        s = {};
        s.small = true;
        s.phong = program == 1;
        s.lambert = program == 2;
        s.constant = program == 3;
        s.vertexColor = program == 4;
        v.push_back(s);
    }
    return v;
}

class SimdBuilds : public ::testing::Test {
  protected:
    void TearDown() override { setSimdTarget(saved_); }
    SimdTarget saved_ = simdTarget();
};

TEST_F(SimdBuilds, EveryBuildGivesTheScalarPixels) {
    std::vector<SimdTarget> targets;
    for (SimdTarget t : {SimdTarget::Vector, SimdTarget::Avx2, SimdTarget::Avx512})
        if (simdTargetSupported(t)) targets.push_back(t);
    ASSERT_FALSE(targets.empty()) << "the vector build is always there";
    for (SimdTarget t : {SimdTarget::Avx2, SimdTarget::Avx512})
        if (!simdTargetSupported(t))
            std::printf("note: this CPU or build has no %s build; not compared\n",
                        simdTargetName(t));
    const std::vector<Scene> all = scenes();
    for (size_t i = 0; i < all.size(); ++i) {
        ASSERT_TRUE(setSimdTarget(SimdTarget::Scalar));
        const Rendered ref = render(all[i]);
        EXPECT_GT(ref.fragments, 1000u) << "scene " << i;
        for (SimdTarget t : targets) {
            ASSERT_TRUE(setSimdTarget(t));
            const Rendered r = render(all[i]);
            EXPECT_EQ(r.fragments, ref.fragments) << "scene " << i << ", " << simdTargetName(t);
            EXPECT_TRUE(r.color == ref.color) << "scene " << i << ", " << simdTargetName(t);
            EXPECT_TRUE(r.depth == ref.depth) << "scene " << i << ", " << simdTargetName(t);
        }
    }
}

// The probe, Blinn-Phong, Gouraud (three smooth colour varyings), constant, smooth vertex
// colour (four) and flat vertex colour programs, each with Less and LessEqual: the kernel's
// common cases.
std::vector<Scene> everyProgram(bool small) {
    std::vector<Scene> v;
    for (CompareFunc c : {CompareFunc::Less, CompareFunc::LessEqual})
        for (int program = 0; program < 6; ++program) {
            Scene s;
            s.small = small;
            s.func = c;
            s.phong = program == 1;
            s.lambert = program == 2;
            s.constant = program == 3;
            s.vertexColor = program >= 4;
            s.flatColor = program == 5;
            v.push_back(s);
        }
    return v;
}

// Renders each scene in each kernel build with a fast path turned off by `enable(false)`
// (the reference) and on, and expects the same fragment count, colour and depth.
void expectFastPathKeepsPixels(const std::vector<Scene>& scenes, void (*enable)(bool)) {
    for (SimdTarget t : {SimdTarget::Scalar, SimdTarget::Vector, SimdTarget::Avx2}) {
        if (!simdTargetSupported(t)) continue;
        ASSERT_TRUE(setSimdTarget(t));
        for (size_t i = 0; i < scenes.size(); ++i) {
            enable(false);
            const Rendered general = render(scenes[i]);
            enable(true);
            const Rendered r = render(scenes[i]);
            EXPECT_GT(general.fragments, 1000u) << "scene " << i;
            EXPECT_EQ(r.fragments, general.fragments) << "scene " << i << ", " << simdTargetName(t);
            EXPECT_TRUE(r.color == general.color) << "scene " << i << ", " << simdTargetName(t);
            EXPECT_TRUE(r.depth == general.depth) << "scene " << i << ", " << simdTargetName(t);
        }
    }
    enable(true);
}

// The kernel's cases compiled for common states (depth test and writes on, D24S8, Less or
// LessEqual, the fast path, with and without a DirectColor program) against the general case,
// which reads the same choices from the context, in every build.
TEST_F(SimdBuilds, KernelCasesGiveTheGeneralPixels) {
    std::vector<Scene> cased = everyProgram(/*small=*/false);
    Scene s;
    s.offset = true;
    cased.push_back(s);
    s = {};
    s.scissor = true;
    s.lambert = true;
    cased.push_back(s);
    expectFastPathKeepsPixels(cased, setTriangleKernelCases);
}

// The kernel's path for small triangles (coverage of an 8x8-pixel block in 32-bit lanes)
// against its general path, in every build and case: small triangles with each kind of
// program, both common depth functions, a depth format without a case, polygon offset, a
// scissor with odd edges (whose tiles take the general path) and the discarding probe. The
// framebuffer's odd width and height give the right and top tiles odd edges too.
TEST_F(SimdBuilds, SmallTriangleBlocksGiveTheGeneralPixels) {
    std::vector<Scene> small = everyProgram(/*small=*/true);
    Scene s;
    s.small = true;
    s.format = DepthFormat::D32F;
    s.func = CompareFunc::Greater;
    small.push_back(s);
    s.format = DepthFormat::D24S8;
    s.func = CompareFunc::Less;
    s.offset = true;
    small.push_back(s);
    s.offset = false;
    s.scissor = true;
    s.lambert = true;
    small.push_back(s);
    s = {};
    s.small = true;
    s.discard = true;
    small.push_back(s);
    expectFastPathKeepsPixels(small, setSmallTriangleBlocks);
}

// A program that reads inputs the kernel does not fill (varyings past its layout's count,
// gl_FragCoord when it says it does not read it) sees zeros, whatever ran before in the
// tile (the kernel's quads live for a tile visit: fragment_ops.h KernelScratch).
class PastTheLayoutProgram final : public Program {
  public:
    VaryingLayout layout() const override {
        VaryingLayout l;
        l.count = 1;
        return l;
    }
    void vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const override {
        out.gl_Position = in.attrib[0].fetch(index);
        out.varyings[0] = 0.5f;
    }
    void fragment(FragmentQuad& q) const override {
        for (int i = 0; i < 4; ++i)
            q.gl_FragColor[i] = vec4(q.varying(0, i), q.varying(1, i) + q.varying(7, i),
                                     q.gl_FragCoord[i].x + q.gl_FragCoord[i].w, 1.0f);
    }
    bool readsFragCoord() const override { return false; }
};

TEST_F(SimdBuilds, InputsPastTheLayoutReadAsZero) {
    Framebuffer fb = std::move(Framebuffer::create(64, 64, DepthFormat::D24S8).value());
    fb.clearDepth(1.0);
    Renderer r;
    PipelineState st = harness::fullViewport(fb);
    st.depthTest = true;
    // A probe draw first (four varyings, gl_FragCoord read), then the program above over it.
    std::vector<vec4> pos = {{-1, -1, 0.5f, 1}, {1, -1, 0.5f, 1}, {-1, 1, 0.5f, 1},
                             {1, -1, 0.5f, 1},  {1, 1, 0.5f, 1},  {-1, 1, 0.5f, 1}};
    std::vector<vec4> col(pos.size(), vec4(0.9f, 0.8f, 0.7f, 0.6f));
    DrawCall dc;
    dc.count = uint32_t(pos.size());
    ProbeProgram probe;
    ASSERT_TRUE(r.draw(fb, st, probe, harness::makeAttribs(pos, &col), dc).ok());
    for (vec4& p : pos) p.z = 0.0f;  // in front
    PastTheLayoutProgram past;
    ASSERT_TRUE(r.draw(fb, st, past, harness::makeAttribs(pos, &col), dc).ok());
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const uint8_t* p = fb.color(x, y);
            ASSERT_EQ(p[0], 128) << x << ", " << y;  // 0.5
            ASSERT_EQ(p[1], 0) << x << ", " << y;
            ASSERT_EQ(p[2], 0) << x << ", " << y;
        }
}

TEST_F(SimdBuilds, SelectionFollowsSupport) {
    EXPECT_TRUE(simdTargetSupported(SimdTarget::Scalar));
    EXPECT_TRUE(setSimdTarget(SimdTarget::Scalar));
    EXPECT_EQ(simdTarget(), SimdTarget::Scalar);
    EXPECT_STREQ(simdTargetName(SimdTarget::Avx2), "avx2");
    EXPECT_STREQ(simdTargetName(SimdTarget::Avx512), "avx512");
    if (simdTargetSupported(SimdTarget::Avx512)) {
        EXPECT_TRUE(simdTargetSupported(SimdTarget::Avx2)) << "avx512 runs the AVX2 kernel";
    }
    if (!simdTargetSupported(SimdTarget::Avx2)) {
        EXPECT_FALSE(setSimdTarget(SimdTarget::Avx2));
        EXPECT_EQ(simdTarget(), SimdTarget::Scalar) << "an unsupported build leaves the choice";
    }
}

}  // namespace
}  // namespace sgl
