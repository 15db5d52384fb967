// SPDX-License-Identifier: MIT
// Watertightness: a region tessellated into triangles that share edges (a jittered grid, a
// fan, the same grid clipped by the near plane) is drawn with additive blending, one count per
// fragment, and every pixel of the region must be hit exactly once: no double hits on shared
// edges or vertices, no gaps between triangles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "math/transform.h"
#include "raster/pipeline.h"
#include "reference_raster.h"

namespace sgl {
namespace {

using harness::ClipSpaceProgram;
using ref::WinVertex;

/// State and program that add 1 to the red channel per fragment.
struct Counting {
    PipelineState state;
    ClipSpaceProgram program;

    explicit Counting(const Framebuffer& fb) : state(harness::fullViewport(fb)) {
        state.blend.enabled = true;
        state.blend.srcRgb = state.blend.srcAlpha = BlendFactor::One;
        state.blend.dstRgb = state.blend.dstAlpha = BlendFactor::One;
        program.color = vec4(1.0f / 255.0f, 0, 0, 0);
    }
};

/// Hit counts of the reference for a list of triangles (three window vertices each).
std::vector<int> referenceCounts(const std::vector<WinVertex>& tris, const Framebuffer& fb) {
    std::vector<int> n(size_t(fb.width()) * size_t(fb.height()), 0);
    for (size_t i = 0; i + 2 < tris.size(); i += 3) {
        const WinVertex t[3] = {tris[i], tris[i + 1], tris[i + 2]};
        for (const ref::Fragment& f : ref::rasterTriangle(t, harness::boundsOf(fb)))
            ++n[size_t(f.y) * size_t(fb.width()) + size_t(f.x)];
    }
    return n;
}

/// Compares the framebuffer's red counts with `expected`; reports the first few differences.
void expectCounts(const Framebuffer& fb, const std::vector<int>& expected, const std::string& what) {
    int wrong = 0;
    for (int y = 0; y < fb.height(); ++y)
        for (int x = 0; x < fb.width(); ++x) {
            const int got = fb.color(x, y)[0];
            const int want = expected[size_t(y) * size_t(fb.width()) + size_t(x)];
            if (got != want && ++wrong <= 5)
                ADD_FAILURE() << what << ": pixel (" << x << ", " << y << ") hit " << got
                              << " times, expected " << want;
        }
    EXPECT_EQ(wrong, 0) << what;
}

/// Even-odd point-in-polygon test (window coordinates).
bool insidePolygon(const std::vector<WinVertex>& p, double x, double y) {
    bool in = false;
    for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
        if ((p[i].y > y) != (p[j].y > y) &&
            x < (p[j].x - p[i].x) * (y - p[i].y) / (p[j].y - p[i].y) + p[i].x)
            in = !in;
    return in;
}

/// Margin (pixels) from the region's outline inside which the independent "no gaps" check
/// does not look: snapping moves vertices by at most 1/512 pixel per axis, so a centre more
/// than 0.01 px inside the outline is inside the snapped outline too.
constexpr double OutlineMargin = 0.01;

struct GridCase {
    int cellsX, cellsY;
    double cellSize;  ///< pixels
    double jitter;    ///< fraction of a cell, interior vertices only
};

TEST(Watertight, JitteredGridHitsEveryPixelOnce) {
    Framebuffer fb = std::move(Framebuffer::create(200, 136, DepthFormat::None).value());
    const Viewport vp{0, 0, 200, 136};
    Renderer renderer;
    std::mt19937 rng(2024);
    auto uni = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    // Cells from sub-pixel to larger than a tile; all grids cross tile borders (64 px).
    // Jitter up to 0.3 of a cell keeps every cell convex, so the grid never folds over itself.
    const GridCase cases[] = {{60, 40, 2.9, 0.3}, {120, 80, 1.3, 0.3}, {300, 200, 0.43, 0.3},
                              {7, 5, 26.0, 0.3}, {3, 2, 61.0, 0.3}, {30, 20, 6.0, 0.0}};
    for (int rep = 0; rep < 2; ++rep) {
        for (const GridCase& g : cases) {
            const double x0 = uni(2, 8), y0 = uni(2, 8);
            const int nx = g.cellsX + 1, ny = g.cellsY + 1;
            std::vector<vec4> pos(size_t(nx) * size_t(ny));
            std::vector<WinVertex> win(pos.size());
            for (int j = 0; j < ny; ++j)
                for (int i = 0; i < nx; ++i) {
                    double x = x0 + i * g.cellSize, y = y0 + j * g.cellSize;
                    // Interior vertices move freely; boundary vertices move along the boundary.
                    if (i > 0 && i < nx - 1) x += uni(-g.jitter, g.jitter) * g.cellSize;
                    if (j > 0 && j < ny - 1) y += uni(-g.jitter, g.jitter) * g.cellSize;
                    // One pass with coarse grids on exact pixel centres (rounding moves a
                    // vertex by 0.5 px at most, which cells of 6 px and more absorb).
                    if (rep == 1 && g.cellSize >= 6.0) x = std::round(x) + 0.5, y = std::round(y) + 0.5;
                    const size_t k = size_t(j) * size_t(nx) + size_t(i);
                    pos[k] = harness::ndcFromWindow(vp, x, y, 0.5);
                    win[k] = harness::windowOfNdc(vp, pos[k]);
                }
            // Two triangles per cell along a random diagonal, each with a random winding.
            std::vector<uint32_t> idx;
            std::vector<WinVertex> tris;
            auto tri = [&](uint32_t a, uint32_t b, uint32_t c) {
                if (rng() % 2) std::swap(b, c);
                for (uint32_t v : {a, b, c}) {
                    idx.push_back(v);
                    tris.push_back(win[v]);
                }
            };
            for (int j = 0; j < g.cellsY; ++j)
                for (int i = 0; i < g.cellsX; ++i) {
                    const uint32_t a = uint32_t(j * nx + i), b = a + 1, c = a + uint32_t(nx) + 1,
                                   d = a + uint32_t(nx);
                    if (rng() % 2) {
                        tri(a, b, c);
                        tri(a, c, d);
                    } else {
                        tri(a, b, d);
                        tri(b, c, d);
                    }
                }
            fb.clearColor(vec4(0, 0, 0, 0));
            Counting counting(fb);
            DrawCall dc;
            dc.count = uint32_t(idx.size());
            dc.indexType = IndexType::UInt32;
            dc.indices = idx.data();
            ASSERT_TRUE(renderer.draw(fb, counting.state, counting.program,
                                      harness::makeAttribs(pos), dc).ok());
            const std::string what = "grid " + std::to_string(g.cellsX) + "x" +
                                     std::to_string(g.cellsY) + " rep " + std::to_string(rep);
            if (rep == 0 && g.cellsX == 7) harness::dumpCounts("watertight_grid", fb);

            // 1. Against the reference, which itself must give each centre to one triangle.
            const std::vector<int> expected = referenceCounts(tris, fb);
            ASSERT_LE(*std::max_element(expected.begin(), expected.end()), 1) << what;
            expectCounts(fb, expected, what);
            // 2. Independently of the reference: no pixel twice, and every centre inside the
            //    grid's outline by more than the margin once. Boundary vertices only slide
            //    along the boundary, so the outline is the rectangle of the four corners.
            const std::vector<WinVertex> outline = {win[0], win[size_t(nx - 1)], win.back(),
                                                    win[size_t((ny - 1) * nx)]};
            int gaps = 0, doubles = 0, inside = 0;
            for (int y = 0; y < fb.height(); ++y)
                for (int x = 0; x < fb.width(); ++x) {
                    const int n = fb.color(x, y)[0];
                    doubles += n > 1 ? 1 : 0;
                    const double cx = x + 0.5, cy = y + 0.5;
                    if (insidePolygon(outline, cx, cy) &&
                        ref::distanceToOutline(outline, cx, cy) > OutlineMargin) {
                        ++inside;
                        gaps += n == 0 ? 1 : 0;
                    }
                }
            EXPECT_EQ(doubles, 0) << what;
            EXPECT_EQ(gaps, 0) << what;
            EXPECT_GT(inside, 1000) << what;
        }
    }
}

TEST(Watertight, FanAroundACentreHitsEveryPixelOnce) {
    Framebuffer fb = std::move(Framebuffer::create(160, 160, DepthFormat::None).value());
    const Viewport vp{0, 0, 160, 160};
    Renderer renderer;
    std::mt19937 rng(99);
    auto uni = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    for (int rep = 0; rep < 60; ++rep) {
        // The hub: random, or exactly on a pixel centre (the one vertex every triangle shares,
        // whose pixel exactly one triangle may take), or on a pixel corner.
        double cx = uni(60, 100), cy = uni(60, 100);
        if (rep % 3 == 1) cx = std::floor(cx) + 0.5, cy = std::floor(cy) + 0.5;
        if (rep % 3 == 2) cx = std::floor(cx), cy = std::floor(cy);
        const int spokes = 3 + int(rng() % 62);
        std::vector<double> angles(static_cast<size_t>(spokes));
        for (double& a : angles) a = uni(0, 2 * PiD);
        std::sort(angles.begin(), angles.end());
        if (rep % 2) std::reverse(angles.begin(), angles.end());  // clockwise half the time
        std::vector<vec4> pos;
        std::vector<WinVertex> ring;
        auto add = [&](double x, double y) {
            pos.push_back(harness::ndcFromWindow(vp, x, y, 0.5));
            return harness::windowOfNdc(vp, pos.back());
        };
        const WinVertex hub = add(cx, cy);
        for (double a : angles) {
            const double r = uni(rep % 4 == 0 ? 0.3 : 5.0, 75.0);
            ring.push_back(add(cx + r * std::cos(a), cy + r * std::sin(a)));
        }
        pos.push_back(pos[1]);  // close the fan
        // Star-shaped only when consecutive spokes are less than pi apart; otherwise the fan
        // is not a tessellation of its outline, so skip that outline check.
        bool star = true;
        for (size_t i = 0; i < angles.size(); ++i) {
            const double d = std::abs(angles[(i + 1) % angles.size()] - angles[i]);
            const double gap = i + 1 == angles.size() ? 2 * PiD - d : d;
            star = star && gap < PiD * 0.99;
        }

        fb.clearColor(vec4(0, 0, 0, 0));
        Counting counting(fb);
        DrawCall dc;
        dc.topology = Topology::TriangleFan;
        dc.count = uint32_t(pos.size());
        ASSERT_TRUE(renderer.draw(fb, counting.state, counting.program, harness::makeAttribs(pos), dc).ok());
        if (rep == 3) harness::dumpCounts("watertight_fan", fb);

        std::vector<WinVertex> tris;
        for (size_t i = 0; i < ring.size(); ++i) {
            tris.push_back(hub);
            tris.push_back(ring[i]);
            tris.push_back(ring[(i + 1) % ring.size()]);
        }
        const std::string what = "fan " + std::to_string(rep) + " with " + std::to_string(spokes) + " spokes";
        const std::vector<int> expected = referenceCounts(tris, fb);
        expectCounts(fb, expected, what);
        int doubles = 0, gaps = 0;
        for (int y = 0; y < fb.height(); ++y)
            for (int x = 0; x < fb.width(); ++x) {
                const int n = fb.color(x, y)[0];
                doubles += n > 1 ? 1 : 0;
                if (star && insidePolygon(ring, x + 0.5, y + 0.5) &&
                    ref::distanceToOutline(ring, x + 0.5, y + 0.5) > OutlineMargin)
                    gaps += n == 0 ? 1 : 0;
            }
        if (star) {
            EXPECT_EQ(doubles, 0) << what;
            // The hub's own pixel when it sits on a centre: taken exactly once.
            if (rep % 3 == 1) {
                EXPECT_EQ(fb.color(int(std::floor(cx)), int(std::floor(cy)))[0], 1) << what;
            }
        }
        EXPECT_EQ(gaps, 0) << what;
    }
}

TEST(Watertight, GridClippedByTheNearPlaneStaysWatertight) {
    // A jittered ground grid (y = 0) seen from 1 unit above, running from behind the eye to
    // 60 units ahead and 60 to each side: the near plane cuts many cells, and the cut
    // polygons are fan-triangulated. Shared clipped edges must stay bit-identical.
    Framebuffer fb = std::move(Framebuffer::create(160, 120, DepthFormat::None).value());
    Renderer renderer;
    std::mt19937 rng(7);
    auto uni = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    const mat4 clipFromEye = perspectiveDegrees(60.0f, 160.0f / 120.0f, 0.1f, 100.0f);
    const int n = 48;
    const double x0 = -60, z0 = 6, step = 66.0 / n;  // z from +6 (behind) to -60
    std::vector<vec4> pos;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const double jx = (i > 0 && i < n) ? uni(-0.4, 0.4) * step : 0.0;
            const double jz = (j > 0 && j < n) ? uni(-0.4, 0.4) * step : 0.0;
            const vec4 eye(float(x0 + i * step * (120.0 / 66.0) + jx), -1.0f, float(z0 - j * step + jz), 1.0f);
            pos.push_back(clipFromEye * eye);
        }
    std::vector<uint32_t> idx;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const uint32_t a = uint32_t(j * (n + 1) + i), b = a + 1, c = a + uint32_t(n) + 2, d = a + uint32_t(n) + 1;
            for (uint32_t v : {a, b, c, a, c, d}) idx.push_back(v);
        }
    fb.clearColor(vec4(0, 0, 0, 0));
    Counting counting(fb);
    DrawCall dc;
    dc.count = uint32_t(idx.size());
    dc.indexType = IndexType::UInt32;
    dc.indices = idx.data();
    Result<DrawStats> r = renderer.draw(fb, counting.state, counting.program, harness::makeAttribs(pos), dc);
    ASSERT_TRUE(r.ok());
    harness::dumpCounts("watertight_clipped_grid", fb);
    // The far edge (eye z = -60, y = -1) projects to NDC y = -1 / (60 tan 30deg) = -0.0289,
    // window row 58.3; its side edges leave the screen. Everything below row 57 is ground.
    int doubles = 0, gaps = 0;
    for (int y = 0; y < fb.height(); ++y)
        for (int x = 0; x < fb.width(); ++x) {
            const int c = fb.color(x, y)[0];
            doubles += c > 1 ? 1 : 0;
            if (y < 57) gaps += c == 0 ? 1 : 0;
        }
    EXPECT_EQ(doubles, 0);
    EXPECT_EQ(gaps, 0);
    EXPECT_GT(r->clippedAway + r->primitives, 0u);
}

}  // namespace
}  // namespace sgl

namespace sgl {
namespace {

TEST(Watertight, FanPastTheGuardBandHitsEveryPixelOnce) {
    // A fan around a point on screen whose rim lies far outside the guard band (1e4 to 1e38
    // in NDC), so every spoke is cut by the guard band, in (x, y, w) space. The fan covers
    // the whole screen and must hit every pixel exactly once.
    for (float radius : {1e4f, 1e7f, 1e30f, 1.5e38f}) {  // times w <= 2: still finite
        Framebuffer fb = std::move(Framebuffer::create(160, 120, DepthFormat::None).value());
        Renderer renderer;
        std::mt19937 rng(uint32_t(std::log10(radius)));
        auto uni = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
        std::vector<vec4> pos = {vec4(0.0123f, -0.0456f, 0.1f, 1.0f)};
        const int spokes = 37;
        for (int i = 0; i < spokes; ++i) {
            const double a = (i + uni(-0.3, 0.3)) * 2.0 * PiD / spokes;
            const float w = float(uni(0.5, 2.0));
            pos.push_back(vec4(float(radius * std::cos(a)) * w, float(radius * std::sin(a)) * w,
                               float(uni(-0.5, 0.5)) * w, w));
        }
        std::vector<uint32_t> idx;
        for (int i = 0; i < spokes; ++i)
            for (uint32_t v : {0u, uint32_t(1 + i), uint32_t(1 + (i + 1) % spokes)}) idx.push_back(v);
        fb.clearColor(vec4(0, 0, 0, 0));
        Counting counting(fb);
        DrawCall dc;
        dc.count = uint32_t(idx.size());
        dc.indexType = IndexType::UInt32;
        dc.indices = idx.data();
        Result<DrawStats> r =
            renderer.draw(fb, counting.state, counting.program, harness::makeAttribs(pos), dc);
        ASSERT_TRUE(r.ok());
        int doubles = 0, gaps = 0;
        for (int y = 0; y < fb.height(); ++y)
            for (int x = 0; x < fb.width(); ++x) {
                const int c = fb.color(x, y)[0];
                doubles += c > 1 ? 1 : 0;
                gaps += c == 0 ? 1 : 0;
            }
        EXPECT_EQ(doubles, 0) << "radius " << radius;
        EXPECT_EQ(gaps, 0) << "radius " << radius;
    }
}

}  // namespace
}  // namespace sgl
