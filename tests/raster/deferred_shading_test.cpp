// SPDX-License-Identifier: MIT
// Deferred shading (raster/tile_rasterizer.h, finishTileVisit): a program whose fragments are
// independent lanes (Program::shadesLanes) is shaded only where a pixel keeps its fragment, at
// the end of each tile visit. Every image, depth buffer and fragment count must be the one the
// same program gives when each fragment is shaded as it passes the depth test: the same
// program wrapped so that it does not declare shadesLanes is the reference. The scenes hold
// what could expose a wrong order or a lost write: triangles drawn twice (LessEqual keeps the
// second, Less the first), interpenetrating triangles in perspective, quads straddling the
// framebuffer's odd edges, several batches, a scissor with odd edges, back faces drawn as
// lines or points in the same tile visits as the filled front faces, a bottom-up wrapped
// framebuffer, every SIMD build and several thread counts.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "raster/pipeline.h"
#include "raster/tile_rasterizer.h"
#include "reference_raster.h"
#include "shader/builtin_programs.h"
#include "util/simd_target.h"

namespace sgl {
namespace {

// `inner`'s vertex and fragment stages, without shadesLanes (each fragment shaded as it
// passes), or with it when `lanes` is set (then fragmentLanesRgba8 is Program's default,
// through fragmentQuadsRgba8 / fragment()).
class Wrapped final : public Program {
  public:
    Wrapped(const Program& inner, bool lanes) : inner_(inner), lanes_(lanes) {}
    VaryingLayout layout() const override { return inner_.layout(); }
    void vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const override {
        inner_.vertex(in, index, out);
    }
    void fragment(FragmentQuad& quad) const override { inner_.fragment(quad); }
    bool fragmentQuadsRgba8(FragmentQuad* quads, int count, uint32_t (*rgba)[4]) const override {
        return inner_.fragmentQuadsRgba8(quads, count, rgba);
    }
    bool readsFragCoord() const override { return false; }
    bool shadesLanes() const override { return lanes_; }

  private:
    const Program& inner_;
    bool lanes_;
};

// Four smooth varyings (the vertex colour) mapped through a formula that is not linear in
// them, with fragment() only: the default fragmentLanesRgba8 converts its gl_FragColor.
class CurveProgram final : public Program {
  public:
    VaryingLayout layout() const override {
        VaryingLayout l;
        l.count = 4;
        return l;
    }
    void vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const override {
        out.gl_Position = in.attrib[attrib::Position].fetch(index);
        const vec4 c = in.attrib[attrib::Normal].fetch(index);
        for (int k = 0; k < 4; ++k) out.varyings[k] = c[k];
    }
    void fragment(FragmentQuad& q) const override {
        for (int i = 0; i < 4; ++i) {
            const float a = q.varying(0, i), b = q.varying(1, i), c = q.varying(2, i);
            q.gl_FragColor[i] = vec4(a * b, std::sqrt(std::fabs(c)), a * a - c, q.varying(3, i));
        }
    }
    bool readsFragCoord() const override { return false; }
};

struct Scene {
    CompareFunc func = CompareFunc::Less;
    bool twice = false;        ///< every triangle drawn again with other normals
    bool manyBatches = false;  ///< more triangles than a batch holds
    bool scissor = false;      ///< a scissor with odd edges
    PolygonMode back = PolygonMode::Fill;
    bool yUp = false;    ///< a wrapped framebuffer, rows bottom-up
    bool curve = false;  ///< CurveProgram instead of Blinn-Phong
};

using harness::Rendered;

Rendered render(const Scene& sc, const Program& program, int threads) {
    constexpr int W = 203, H = 141;  // odd: quads straddle the right and top edges
    std::vector<uint8_t> pixels(size_t(W) * H * 4);
    Framebuffer fb =
        std::move((sc.yUp ? Framebuffer::wrap(pixels.data(), W, H, 4 * W, true, DepthFormat::D24S8)
                          : Framebuffer::create(W, H, DepthFormat::D24S8))
                      .value());
    fb.clearColor(vec4(0.1f, 0.2f, 0.3f, 0.4f));
    fb.clearDepth(1.0);
    ThreadPool pool(threads);
    Renderer r;
    r.setThreadPool(&pool);
    PipelineState st;
    st.viewport = {0, 0, W, H};
    st.depthTest = true;
    st.depthFunc = sc.func;
    st.polygonModeBack = sc.back;
    st.lineWidth = 2.0f;
    st.pointSize = 3.0f;
    if (sc.scissor) {
        st.scissorTest = true;
        st.scissor = {17, 9, 151, 97};
    }
    std::mt19937 rng(2027);
    std::uniform_real_distribution<float> u(-1.3f, 1.3f), n(-1.0f, 1.0f), w(0.4f, 3.0f),
        unit(-1.0f, 1.0f);
    std::vector<vec4> pos, nrm;
    // Large and medium triangles in perspective (clip w differs per vertex), then small ones,
    // the vertices of every other on the half-pixel grid (edges through pixel centres).
    const int large = sc.manyBatches ? 60 : 400, small = sc.manyBatches ? 36000 : 1500;
    for (int i = 0; i < 3 * large; ++i) {
        const float ww = w(rng);
        pos.push_back(vec4(u(rng) * ww, u(rng) * ww, u(rng) * 0.9f * ww, ww));
        nrm.push_back(vec4(n(rng), n(rng), n(rng), 0.5f + 0.5f * n(rng)));
    }
    for (int i = 0; i < small; ++i) {
        const float cx = (unit(rng) * 0.5f + 0.5f) * W, cy = (unit(rng) * 0.5f + 0.5f) * H;
        const float cz = unit(rng) * 0.9f, size = 1.0f + 11.0f * (unit(rng) * 0.5f + 0.5f);
        for (int k = 0; k < 3; ++k) {
            float x = cx + unit(rng) * size, y = cy + unit(rng) * size;
            if (i % 2) {
                x = std::round(x * 2.0f) * 0.5f;
                y = std::round(y * 2.0f) * 0.5f;
            }
            pos.push_back(
                vec4(x * 2.0f / W - 1.0f, y * 2.0f / H - 1.0f, cz + unit(rng) * 0.1f, 1.0f));
            nrm.push_back(vec4(n(rng), n(rng), n(rng), 0.5f + 0.5f * n(rng)));
        }
    }
    if (sc.twice) {  // the same positions again: equal depths, other colours
        const size_t count = pos.size();
        for (size_t i = 0; i < count; ++i) {
            pos.push_back(pos[i]);
            nrm.push_back(vec4(nrm[i].y, nrm[i].z, nrm[i].x, 1.0f - nrm[i].w));
        }
    }
    VertexAttribs attribs;
    attribs.vertexCount = uint32_t(pos.size());
    attribs.attrib[attrib::Position] = {&pos[0].x, AttribType::Float, 4};
    attribs.attrib[attrib::Normal] = {&nrm[0].x, AttribType::Float, 4};
    DrawCall dc;
    dc.count = uint32_t(pos.size());
    Rendered out = harness::drawAndRead(r, fb, st, program, attribs, dc);
    EXPECT_TRUE(out.ok);
    return out;
}

std::vector<Scene> scenes() {
    std::vector<Scene> v;
    for (CompareFunc f : {CompareFunc::Less, CompareFunc::LessEqual}) {
        v.push_back({.func = f});
        v.push_back({.func = f, .twice = true});
        v.push_back({.func = f, .twice = true, .curve = true});
    }
    v.push_back({.manyBatches = true});
    v.push_back({.scissor = true});
    v.push_back({.back = PolygonMode::Line});
    v.push_back({.back = PolygonMode::Point});
    v.push_back({.twice = true, .yUp = true});
    return v;
}

class DeferredShading : public ::testing::Test {
  protected:
    void TearDown() override { setSimdTarget(saved_); }
    SimdTarget saved_ = simdTarget();
};

TEST_F(DeferredShading, GivesThePixelsOfShadingEachFragment) {
    BlinnPhongProgram phong;
    phong.light = {vec3(1.5f, 2.0f, 0.5f), 11.0f};
    phong.shininess = 32.0f;
    CurveProgram curve;
    const std::vector<Scene> all = scenes();
    for (SimdTarget t :
         {SimdTarget::Scalar, SimdTarget::Vector, SimdTarget::Avx2, SimdTarget::Avx512}) {
        if (!simdTargetSupported(t)) continue;
        ASSERT_TRUE(setSimdTarget(t));
        for (size_t i = 0; i < all.size(); ++i) {
            const Program& inner = all[i].curve ? static_cast<const Program&>(curve) : phong;
            const Wrapped each(inner, /*lanes=*/false);
            const Wrapped lanes(inner, /*lanes=*/true);  // Program's fragmentLanesRgba8
            const Program& deferred = all[i].curve ? static_cast<const Program&>(lanes) : phong;
            const Rendered ref = render(all[i], each, 2);
            EXPECT_GT(ref.fragments, 10000u) << "scene " << i;
            for (int threads : {1, 2, 8}) {
                const Rendered r = render(all[i], deferred, threads);
                const std::string what = "scene " + std::to_string(i) + ", " + simdTargetName(t) +
                                         ", " + std::to_string(threads) + " threads";
                EXPECT_EQ(r.fragments, ref.fragments) << what;
                EXPECT_TRUE(r.color == ref.color) << what;
                EXPECT_TRUE(r.depth == ref.depth) << what;
            }
        }
    }
}

// The drawn images differ between the scenes' programs, and the deferred draws take another
// kernel than the reference (so the comparison above compares two paths).
TEST_F(DeferredShading, TakesItsOwnKernelCase) {
    auto fb = Framebuffer::create(64, 64, DepthFormat::D24S8);
    ASSERT_TRUE(fb.ok());
    PipelineState st;
    st.viewport = {0, 0, 64, 64};
    st.depthTest = true;
    BlinnPhongProgram phong;
    const Wrapped each(phong, false), lanes(phong, true);
    const FragmentContext deferred = FragmentContext::make(st, phong, *fb);
    EXPECT_TRUE(deferred.shadesLanes);
    EXPECT_TRUE(FragmentContext::make(st, lanes, *fb).shadesLanes);
    const FragmentContext immediate = FragmentContext::make(st, each, *fb);
    EXPECT_FALSE(immediate.shadesLanes);
    EXPECT_NE(deferred.triangleKernel, immediate.triangleKernel);
    // Blending reads the colour a fragment lands on: not deferred.
    st.blend.enabled = true;
    EXPECT_EQ(FragmentContext::make(st, phong, *fb).triangleKernel,
              FragmentContext::make(st, each, *fb).triangleKernel);
}

}  // namespace
}  // namespace sgl
