// SPDX-License-Identifier: MIT
// Painter's algorithm against the Z-buffer: on a scene of non-intersecting triangles each at
// one depth, sorting far to near (PipelineState::painterSort, depth test off) and the depth
// test give the same image; on intersecting triangles they differ, and the Z-buffer image is
// the reference's, pixel for pixel, colour and depth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "raster/pipeline.h"
#include "reference_raster.h"

namespace sgl {
namespace {

using harness::ClipSpaceProgram;
using ref::WinVertex;

constexpr int S = 128;  ///< framebuffer side; a power of two, so window coordinates are exact
const Viewport View{0, 0, S, S};

/// A triangle in window coordinates with its own colour index.
struct Tri {
    WinVertex v[3];
    uint32_t id;
};

/// Colour index i as an exactly representable RGBA8 colour: red 4 (i + 1) identifies it (ids
/// up to 62), green only makes neighbours look different in dumped images.
vec4 colorOf(uint32_t id) {
    return vec4(float(4 * (id + 1)) / 255.0f, float((id * 97 + 60) % 256) / 255.0f, 0.5f, 1.0f);
}
uint32_t idAt(const Framebuffer& fb, int x, int y) {
    const uint8_t* c = fb.color(x, y);
    return c[2] == 0 ? 0 : uint32_t(c[0]) / 4;  // 0: background, else id + 1
}

/// A program reading colour index per vertex from attribute 1 (flat, so the whole triangle
/// has one colour).
ClipSpaceProgram idProgram() {
    ClipSpaceProgram p;
    p.varyingCount = 4;
    p.interpolation = Interpolation::Flat;
    p.shade = [](const FragmentQuad& q, int lane) { return q.varying4(0, lane); };
    return p;
}

/// Draws `tris` in order with `state`; returns the draw result.
Result<DrawStats> drawTris(Renderer& r, Framebuffer& fb, const PipelineState& state,
                           const std::vector<Tri>& tris) {
    std::vector<vec4> pos, col;
    for (const Tri& t : tris)
        for (const WinVertex& v : t.v) {
            pos.push_back(harness::ndcFromWindow(View, v.x, v.y, v.z));
            col.push_back(colorOf(t.id));
        }
    const ClipSpaceProgram prog = idProgram();
    DrawCall dc;
    dc.count = uint32_t(pos.size());
    return r.draw(fb, state, prog, harness::makeAttribs(pos, &col), dc);
}

/// The reference Z-buffer image: ids (id + 1, 0 background) and depth keys.
ref::Target referenceZBuffer(const std::vector<Tri>& tris, DepthFormat format) {
    ref::Target t(S, S, format);
    t.clear(0, 1.0);
    for (const Tri& tri : tris) {
        WinVertex w[3];
        for (int i = 0; i < 3; ++i)
            w[i] = harness::windowOfNdc(View, harness::ndcFromWindow(View, tri.v[i].x, tri.v[i].y, tri.v[i].z));
        t.draw(ref::rasterTriangle(w, {0, 0, S, S}), tri.id + 1, true, CompareFunc::Less, true);
    }
    return t;
}

struct Images {
    Framebuffer painter, zbuffer, unsorted;
};

Images drawThreeWays(const std::vector<Tri>& tris, DepthFormat format) {
    Images im{std::move(Framebuffer::create(S, S, format).value()),
              std::move(Framebuffer::create(S, S, format).value()),
              std::move(Framebuffer::create(S, S, format).value())};
    Renderer r;
    PipelineState painter = harness::fullViewport(im.painter);
    painter.painterSort = true;  // depth test stays off
    PipelineState zbuffer = harness::fullViewport(im.zbuffer);
    zbuffer.depthTest = true;
    const PipelineState plain = harness::fullViewport(im.unsorted);
    for (Framebuffer* fb : {&im.painter, &im.zbuffer, &im.unsorted}) {
        fb->clearColor(vec4(0, 0, 0, 0));
        fb->clearDepth(1.0);
    }
    EXPECT_TRUE(drawTris(r, im.painter, painter, tris).ok());
    EXPECT_TRUE(drawTris(r, im.zbuffer, zbuffer, tris).ok());
    EXPECT_TRUE(drawTris(r, im.unsorted, plain, tris).ok());
    return im;
}

void expectMatchesReference(const Framebuffer& fb, const ref::Target& t, DepthFormat format) {
    int wrong = 0;
    for (int y = 0; y < S; ++y)
        for (int x = 0; x < S; ++x) {
            const bool ok = idAt(fb, x, y) == t.value(x, y) &&
                            ref::depthKeyMatches(format, fb.depthKey(x, y), t.depth(x, y));
            if (!ok && ++wrong <= 5)
                ADD_FAILURE() << "pixel (" << x << ", " << y << "): id " << idAt(fb, x, y) << " depth key "
                              << fb.depthKey(x, y) << ", reference id " << t.value(x, y) << " key "
                              << t.depthKey(x, y);
        }
    EXPECT_EQ(wrong, 0) << "depth bits " << depthBits(format);
}

TEST(Painter, NonIntersectingSceneGivesTheZBufferImage) {
    std::mt19937 rng(3);
    auto uni = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    for (int scene = 0; scene < 10; ++scene) {
        // 60 overlapping triangles, each parallel to the screen at its own depth, submitted
        // in random depth order.
        std::vector<Tri> tris;
        std::vector<double> depths;
        for (int i = 0; i < 60; ++i) depths.push_back((i + 0.5) / 60.0);
        std::shuffle(depths.begin(), depths.end(), rng);
        for (int i = 0; i < 60; ++i) {
            Tri t;
            const double cx = uni(0, S), cy = uni(0, S), r = uni(5, 60);
            for (WinVertex& v : t.v) v = {cx + uni(-r, r), cy + uni(-r, r), depths[size_t(i)]};
            t.id = uint32_t(i);
            tris.push_back(t);
        }
        const Images im = drawThreeWays(tris, DepthFormat::D24S8);
        if (scene == 0) {
            harness::dumpImage("painter_nonintersecting_painter", im.painter);
            harness::dumpImage("painter_nonintersecting_zbuffer", im.zbuffer);
        }
        EXPECT_TRUE(im.painter.readColor() == im.zbuffer.readColor()) << "scene " << scene;
        // The sort is doing the work: submission order without it looks different.
        EXPECT_FALSE(im.unsorted.readColor() == im.zbuffer.readColor()) << "scene " << scene;
        expectMatchesReference(im.zbuffer, referenceZBuffer(tris, DepthFormat::D24S8), DepthFormat::D24S8);
    }
}

TEST(Painter, IntersectingTrianglesDifferAndZBufferMatchesReference) {
    // Two triangles that pass through each other (each is in front over half of the other),
    // and three in a cycle (each overlaps the next in front): no drawing order is right.
    const std::vector<Tri> crossing = {
        {{{10, 20, 0.2}, {118, 30, 0.8}, {60, 110, 0.5}}, 0},
        {{{15, 90, 0.8}, {120, 100, 0.2}, {50, 5, 0.5}}, 1},
    };
    // Bars A (along y = 30), B (along x = 100) and C (diagonal), each near (z 0.2) at one end
    // and far (0.8) at the other, so that B is in front of A, C in front of B and A in front
    // of C where they cross. Each bar is a planar quad (two triangles, one id).
    auto bar = [](double x0, double y0, double x1, double y1, uint32_t id) {
        const double len = std::hypot(x1 - x0, y1 - y0), hx = -(y1 - y0) / len * 6, hy = (x1 - x0) / len * 6;
        const WinVertex a{x0 - hx, y0 - hy, 0.2}, b{x0 + hx, y0 + hy, 0.2};
        const WinVertex c{x1 + hx, y1 + hy, 0.8}, d{x1 - hx, y1 - hy, 0.8};
        return std::vector<Tri>{{{a, d, c}, id}, {{a, c, b}, id}};
    };
    std::vector<Tri> cycleBars;
    for (const auto& b : {bar(10, 30, 118, 30, 0), bar(100, 10, 100, 118, 1), bar(110, 100, 20, 15, 2)})
        cycleBars.insert(cycleBars.end(), b.begin(), b.end());
    const std::vector<Tri>& cycle = cycleBars;
    for (const auto* scene : {&crossing, &cycle}) {
        for (DepthFormat f : {DepthFormat::D16, DepthFormat::D24S8, DepthFormat::D32F}) {
            const Images im = drawThreeWays(*scene, f);
            if (scene == &cycle && f == DepthFormat::D24S8) {
                harness::dumpImage("painter_cycle_painter", im.painter);
                harness::dumpImage("painter_cycle_zbuffer", im.zbuffer);
            }
            EXPECT_FALSE(im.painter.readColor() == im.zbuffer.readColor())
                << (scene == &cycle ? "cycle" : "crossing") << ", bits " << depthBits(f);
            expectMatchesReference(im.zbuffer, referenceZBuffer(*scene, f), f);
        }
    }
}

TEST(Painter, SortsByMeanDepthStably) {
    // Painter's order is by mean window depth, farthest first; equal means keep submission
    // order. Three stacked squares-as-triangles at depths 0.5, 0.25 (two, the second on top)
    // and 0.75.
    const std::vector<Tri> tris = {
        {{{0, 0, 0.5}, {100, 0, 0.5}, {0, 100, 0.5}}, 0},
        {{{0, 0, 0.125}, {90, 0, 0.375}, {0, 90, 0.25}}, 1},  // mean 0.25 (exact in float)
        {{{0, 0, 0.25}, {80, 0, 0.25}, {0, 80, 0.25}}, 2},  // mean 0.25, later: drawn later
        {{{0, 0, 0.75}, {127, 0, 0.75}, {0, 127, 0.75}}, 3},
    };
    const Images im = drawThreeWays(tris, DepthFormat::D24S8);
    EXPECT_EQ(idAt(im.painter, 5, 5), 3u);      // triangle 2 on top
    EXPECT_EQ(idAt(im.painter, 84, 2), 2u);     // triangle 1 where 2 does not reach
    EXPECT_EQ(idAt(im.painter, 94, 2), 1u);     // triangle 0 beyond 1
    EXPECT_EQ(idAt(im.painter, 110, 2), 4u);    // triangle 3 beyond all
}

}  // namespace
}  // namespace sgl
