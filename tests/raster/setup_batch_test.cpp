// SPDX-License-Identifier: MIT
// The batch set-up (raster/setup_simd.inc): four unclipped triangles at once, per SIMD build.
// Its oracle is the one-triangle path it replaces (Renderer::emitUnclippedFill: the facing
// from the window-coordinate area, culling, then setupTriangleInline), compared record for
// record, field by field, on random triangles that reach every branch: both windings, zero
// area before and after snapping, vertices on pixel centres and on the guard band's edge,
// triangles covering no centre, one or two (covered or not), clip rectangles that cut them, and
// every cull mode and front face. Then whole draws with batches on and off must give the same
// pixels and statistics, with clipped and invalid triangles among the batchable ones.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "raster/limits.h"
#include "raster/pipeline.h"
#include "raster/setup.h"
#include "reference_raster.h"
#include "shader/builtin_programs.h"
#include "util/simd_target.h"

namespace sgl {
namespace {

// Renderer::emitUnclippedFill's work for one triangle (pipeline.cpp's signedArea2 and
// facingKept, then setupTriangleInline): true with `t` set when the triangle is kept.
bool setUpAlone(const WindowVertex* const (&w)[3], const float* const (&vertex)[3],
                const float* provoking, const PixelRect& clip, CullMode cull, FrontFace ff,
                TriangleSetup& t, uint64_t& culled) {
    double area = 0.0;
    area += w[0]->x * w[1]->y - w[1]->x * w[0]->y;
    area += w[1]->x * w[2]->y - w[2]->x * w[1]->y;
    area += w[2]->x * w[0]->y - w[0]->x * w[2]->y;
    if (area == 0.0) {
        ++culled;
        return false;
    }
    const bool front = (ff == FrontFace::CCW) == (area > 0.0);
    if (cull == CullMode::FrontAndBack || (cull == CullMode::Front && front) ||
        (cull == CullMode::Back && !front)) {
        ++culled;
        return false;
    }
    bool ccw;
    if (!setupTriangleInline(w, vertex, provoking, clip, t, ccw, SetupFor::Raster,
                             /*inGuardBand=*/true))
        return false;
    t.frontFacing = front;
    return true;
}

// Every field of a record (not its padding), with the field named on failure.
void expectSameRecord(const TriangleSetup& a, const TriangleSetup& b, const std::string& where) {
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(a.a[k], b.a[k]) << where << " a[" << k << "]";
        EXPECT_EQ(a.b[k], b.b[k]) << where << " b[" << k << "]";
        EXPECT_EQ(a.c[k], b.c[k]) << where << " c[" << k << "]";
        EXPECT_EQ(a.bias[k], b.bias[k]) << where << " bias[" << k << "]";
        EXPECT_EQ(std::memcmp(&a.z[k], &b.z[k], sizeof a.z[k]), 0) << where << " z[" << k << "]";
        EXPECT_EQ(std::memcmp(&a.invW[k], &b.invW[k], sizeof a.invW[k]), 0)
            << where << " invW[" << k << "]";
        EXPECT_EQ(a.vertex[k], b.vertex[k]) << where << " vertex[" << k << "]";
    }
    EXPECT_EQ(std::memcmp(&a.invArea2, &b.invArea2, sizeof a.invArea2), 0) << where << " invArea2";
    EXPECT_EQ(a.bounds.x0, b.bounds.x0) << where << " bounds.x0";
    EXPECT_EQ(a.bounds.y0, b.bounds.y0) << where << " bounds.y0";
    EXPECT_EQ(a.bounds.x1, b.bounds.x1) << where << " bounds.x1";
    EXPECT_EQ(a.bounds.y1, b.bounds.y1) << where << " bounds.y1";
    EXPECT_EQ(std::memcmp(&a.depthOffset, &b.depthOffset, sizeof a.depthOffset), 0)
        << where << " depthOffset";
    EXPECT_EQ(a.frontFacing, b.frontFacing) << where << " frontFacing";
    EXPECT_EQ(a.provoking, b.provoking) << where << " provoking";
}

// A random window vertex of one of several kinds, most of them near (cx, cy).
WindowVertex randomVertex(std::mt19937& rng, double cx, double cy) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::uniform_int_distribution<int> kind(0, 9);
    WindowVertex v;
    switch (kind(rng)) {
        case 0:  // exactly on a pixel centre
            v.x = std::floor(cx) + 0.5 + double(int(u(rng) * 3));
            v.y = std::floor(cy) + 0.5 + double(int(u(rng) * 3));
            break;
        case 1:  // on the sub-pixel grid
            v.x = std::floor(cx) + std::floor(u(rng) * 512) / 256.0;
            v.y = std::floor(cy) + std::floor(u(rng) * 512) / 256.0;
            break;
        case 2:  // far out, up to the guard band
            v.x = (u(rng) * 2.0 - 1.0) * GuardBandPixels;
            v.y = (u(rng) * 2.0 - 1.0) * GuardBandPixels;
            break;
        case 3:  // a large triangle over the clip rectangle
            v.x = cx + (u(rng) - 0.5) * 400.0;
            v.y = cy + (u(rng) - 0.5) * 400.0;
            break;
        default:  // within a few pixels: small triangles, many covering one or two centres
            v.x = cx + (u(rng) - 0.5) * 3.0;
            v.y = cy + (u(rng) - 0.5) * 3.0;
            break;
    }
    v.z = u(rng);
    v.invW = float(0.5 + u(rng));
    return v;
}

TEST(SetupBatch, EveryBuildGivesTheRecordsOfTheOneTrianglePath) {
    const SimdTarget saved = simdTarget();
    std::mt19937 rng(2026);
    std::uniform_real_distribution<double> centre(-20.0, 280.0);
    constexpr int Groups = 20000;
    std::vector<WindowVertex> verts(size_t(Groups) * 12);
    for (int g = 0; g < Groups; ++g) {
        const double cx = centre(rng), cy = centre(rng);
        for (int i = 0; i < 12; ++i) verts[size_t(g) * 12 + size_t(i)] = randomVertex(rng, cx, cy);
        // Degenerate cases: a repeated vertex (zero area), collinear vertices, and vertices
        // closer than a sub-pixel (zero area only once snapped).
        WindowVertex* v = &verts[size_t(g) * 12];
        if (g % 7 == 1) v[1] = v[0];
        if (g % 7 == 2) {
            v[5].x = 2.0 * v[4].x - v[3].x;
            v[5].y = 2.0 * v[4].y - v[3].y;
        }
        if (g % 7 == 3) {
            v[7].x = v[6].x + 0.001;
            v[7].y = v[6].y - 0.0007;
        }
    }
    float records[16][4];  // stand-ins for vertex records: only their addresses are copied
    const PixelRect clips[] = {{0, 0, 255, 255}, {3, 5, 200, 130}, {64, 64, 64, 64}};
    std::vector<SimdTarget> targets;
    for (SimdTarget t :
         {SimdTarget::Scalar, SimdTarget::Vector, SimdTarget::Avx2, SimdTarget::Avx512})
        if (simdTargetSupported(t)) targets.push_back(t);
    uint64_t keptTotal = 0, culledTotal = 0, fewTotal = 0;
    for (SimdTarget target : targets) {
        ASSERT_TRUE(setSimdTarget(target));
        const TriangleBatchSetup batch = selectTriangleBatchSetup();
        ASSERT_NE(batch, nullptr);
        for (int g = 0; g < Groups; ++g) {
            const CullMode cull = CullMode(g % 4);
            const FrontFace ff = (g / 4) % 2 ? FrontFace::CW : FrontFace::CCW;
            const PixelRect& clip = clips[g % 3];
            TriangleBatch in;
            TriangleSetup expected[4];
            int expectedCount = 0;
            uint64_t expectedCulled = 0;
            for (int l = 0; l < 4; ++l) {
                const WindowVertex* w[3];
                const float* vertex[3];
                for (int k = 0; k < 3; ++k) {
                    w[k] = in.w[l][k] = &verts[size_t(g) * 12 + size_t(3 * l + k)];
                    vertex[k] = in.vertex[l][k] = records[(3 * l + k) % 16];
                }
                in.provoking[l] = records[(g + l) % 16];
                if (setUpAlone(w, vertex, in.provoking[l], clip, cull, ff, expected[expectedCount],
                               expectedCulled))
                    ++expectedCount;
            }
            TriangleSetup got[4];
            uint64_t culled = 0;
            const int n = batch(in, clip, cull, ff, got, culled);
            const std::string where =
                std::string(simdTargetName(target)) + ", group " + std::to_string(g);
            ASSERT_EQ(n, expectedCount) << where;
            EXPECT_EQ(culled, expectedCulled) << where;
            for (int i = 0; i < n; ++i) {
                expectSameRecord(got[i], expected[i], where + ", record " + std::to_string(i));
                const PixelRect& r = got[i].bounds;
                fewTotal += (r.x1 - r.x0 + 1) * (r.y1 - r.y0 + 1) <= 2;
            }
            if (::testing::Test::HasFailure()) break;
            keptTotal += uint64_t(n);
            culledTotal += culled;
        }
    }
    setSimdTarget(saved);
    // The cases were reached: kept triangles, culled ones and kept ones of one or two centres.
    EXPECT_GT(keptTotal, 10000u);
    EXPECT_GT(culledTotal, 10000u);
    EXPECT_GT(fewTotal, 1000u);
}

// Whole draws: a perspective view of a grid of small triangles of both windings, some crossing
// the near plane (clipped: the one-triangle path), some outside the view (clipped away) and
// some with an index past the arrays (dropped), drawn with batches off and on, in every build, for
// each cull mode and front face.
struct Drawn {
    std::vector<uint8_t> color;
    std::vector<uint32_t> depth;
    DrawStats stats;
};

Drawn draw(CullMode cull, FrontFace ff) {
    constexpr int W = 160, H = 120;
    Framebuffer fb = std::move(Framebuffer::create(W, H, DepthFormat::D24S8).value());
    fb.clearColor(vec4(0, 0, 0, 1));
    fb.clearDepth(1.0);
    PipelineState st = harness::fullViewport(fb);
    st.depthTest = true;
    st.cull = cull;
    st.frontFace = ff;
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), d(-0.04f, 0.04f), c(0.0f, 1.0f);
    std::vector<vec4> pos, col;
    std::vector<uint32_t> indices;
    for (int i = 0; i < 6000; ++i) {
        const float x = u(rng), y = u(rng);
        // Clip w from 0.5 to 1.5; one triangle in 50 has a vertex behind the eye (w < 0).
        const float w = 1.0f + 0.5f * u(rng);
        for (int k = 0; k < 3; ++k) {
            const float wk = (i % 50 == 7 && k == 1) ? -0.5f : w;
            // One triangle in 50 lies wholly beyond the far plane (clipped away).
            const float z = i % 50 == 9 ? 2.0f : 0.5f * u(rng);
            pos.push_back(vec4((x + d(rng)) * wk, (y + d(rng)) * wk, z * wk, wk));
            col.push_back(vec4(c(rng), c(rng), c(rng), 1.0f));
            indices.push_back(uint32_t(3 * i + k));
        }
        if (i % 211 == 3) indices.back() = 1u << 30;  // past the arrays: dropped
    }
    VertexColorProgram prog;
    prog.xf = Transforms::from(mat4(1.0f), mat4(1.0f));
    VertexAttribs attribs = harness::makeAttribs(pos);
    attribs.attrib[attrib::Color] = {col.data(), AttribType::Float, 4};
    DrawCall dc;
    dc.count = uint32_t(indices.size());
    dc.indexType = IndexType::UInt32;
    dc.indices = indices.data();
    Renderer r;
    Drawn out;
    const auto s = r.draw(fb, st, prog, attribs, dc);
    EXPECT_TRUE(s.ok());
    if (s.ok()) out.stats = *s;
    harness::readPixels(fb, out.color, out.depth);
    return out;
}

TEST(SetupBatch, DrawsGiveTheOneTrianglePixelsAndStatistics) {
    const SimdTarget saved = simdTarget();
    for (SimdTarget t : {SimdTarget::Scalar, SimdTarget::Vector, SimdTarget::Avx2}) {
        if (!simdTargetSupported(t)) continue;
        ASSERT_TRUE(setSimdTarget(t));
        for (int m = 0; m < 4; ++m)
            for (FrontFace ff : {FrontFace::CCW, FrontFace::CW}) {
                const std::string where = std::string(simdTargetName(t)) + ", cull " +
                                          std::to_string(m) + ", front " + std::to_string(int(ff));
                setTriangleSetupBatches(false);
                const Drawn alone = draw(CullMode(m), ff);
                setTriangleSetupBatches(true);
                const Drawn batched = draw(CullMode(m), ff);
                if (CullMode(m) != CullMode::FrontAndBack) {
                    EXPECT_GT(alone.stats.fragments, 1000u) << where;
                }
                EXPECT_GT(alone.stats.invalid, 0u) << where;
                EXPECT_GT(alone.stats.clippedAway, 0u) << where;
                EXPECT_EQ(batched.stats.primitives, alone.stats.primitives) << where;
                EXPECT_EQ(batched.stats.invalid, alone.stats.invalid) << where;
                EXPECT_EQ(batched.stats.culled, alone.stats.culled) << where;
                EXPECT_EQ(batched.stats.clippedAway, alone.stats.clippedAway) << where;
                EXPECT_EQ(batched.stats.fragments, alone.stats.fragments) << where;
                EXPECT_TRUE(batched.color == alone.color) << where;
                EXPECT_TRUE(batched.depth == alone.depth) << where;
            }
    }
    setTriangleSetupBatches(true);
    setSimdTarget(saved);
}

}  // namespace
}  // namespace sgl
