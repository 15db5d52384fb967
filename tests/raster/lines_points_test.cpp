// SPDX-License-Identifier: MIT
// Lines and points, the basics with exact pixel counts: line length and width (GL 4.6 §14.5,
// half-open along the major axis), points of size 1 to 4 (§14.4, aliased squares), line
// strips and loops, and triangles drawn in line and point polygon modes.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "raster/pipeline.h"
#include "reference_raster.h"

namespace sgl {
namespace {

using harness::ClipSpaceProgram;

constexpr int S = 64;
const Viewport View{0, 0, S, S};

/// Draws window-space vertices with `topology` and additive counting (red = hits).
class LineHarness {
public:
    LineHarness() : fb_(std::move(Framebuffer::create(S, S, DepthFormat::D24S8).value())) {
        state_ = harness::fullViewport(fb_);
        state_.blend.enabled = true;
        state_.blend.dstRgb = state_.blend.dstAlpha = BlendFactor::One;
        program_.color = vec4(1.0f / 255.0f, 0, 0, 0);
    }
    PipelineState& state() { return state_; }
    Framebuffer& fb() { return fb_; }

    DrawStats draw(Topology t, const std::vector<dvec2>& window) {
        fb_.clearColor(vec4(0, 0, 0, 0));
        fb_.clearDepth(1.0);
        std::vector<vec4> pos;
        for (const dvec2& p : window) pos.push_back(harness::ndcFromWindow(View, p.x, p.y, 0.5));
        DrawCall dc;
        dc.topology = t;
        dc.count = uint32_t(pos.size());
        Result<DrawStats> r = renderer_.draw(fb_, state_, program_, harness::makeAttribs(pos), dc);
        EXPECT_TRUE(r.ok());
        return r.ok() ? *r : DrawStats{};
    }
    /// Pixels hit (any count), and whether any was hit more than once.
    std::set<std::pair<int, int>> lit(bool* twice = nullptr) const {
        std::set<std::pair<int, int>> s;
        if (twice) *twice = false;
        for (int y = 0; y < S; ++y)
            for (int x = 0; x < S; ++x) {
                const int n = fb_.color(x, y)[0];
                if (n) s.insert({x, y});
                if (n > 1 && twice) *twice = true;
            }
        return s;
    }

private:
    Framebuffer fb_;
    PipelineState state_;
    ClipSpaceProgram program_;
    Renderer renderer_;
};

std::set<std::pair<int, int>> rect(int x0, int y0, int x1, int y1) {
    std::set<std::pair<int, int>> s;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) s.insert({x, y});
    return s;
}

TEST(Lines, HorizontalLineFromCentreToCentreLightsTenPixels) {
    // From the centre of pixel 0 to the centre of pixel 10: the start is included, the end
    // excluded (half-open), so exactly pixels 0..9.
    LineHarness h;
    for (double y : {5.5, 5.2, 5.9, 6.0}) {
        const DrawStats s = h.draw(Topology::Lines, {{0.5, y}, {10.5, y}});
        EXPECT_EQ(s.fragments, 10u) << "y " << y;
        // The row whose centre lies in [y - 0.5, y + 0.5): row 5 for all four, including
        // y = 6.0 on the pixel edge (centre 5.5 is in [5.5, 6.5), 6.5 is not).
        EXPECT_EQ(h.lit(), rect(0, 5, 9, 5)) << "y " << y;
    }
    // Reversed direction: pixels 1..10 (the start at 10.5 is included, the end 0.5 excluded).
    h.draw(Topology::Lines, {{10.5, 5.5}, {0.5, 5.5}});
    EXPECT_EQ(h.lit(), rect(1, 5, 10, 5));
}

TEST(Lines, VerticalAndDiagonalLinesLightOnePixelPerMajorStep) {
    LineHarness h;
    h.draw(Topology::Lines, {{7.5, 2.5}, {7.5, 30.5}});
    EXPECT_EQ(h.lit(), rect(7, 2, 7, 29));
    // A 45-degree line: one pixel per column, on the diagonal.
    h.draw(Topology::Lines, {{2.5, 3.5}, {22.5, 23.5}});
    std::set<std::pair<int, int>> diag;
    for (int i = 0; i < 20; ++i) diag.insert({2 + i, 3 + i});
    EXPECT_EQ(h.lit(), diag);
    // Random lines: one pixel per major-axis centre crossed, never a pixel twice.
    std::mt19937 rng(8);
    auto uni = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    for (int i = 0; i < 200; ++i) {
        const dvec2 a(uni(1, 63), uni(1, 63)), b(uni(1, 63), uni(1, 63));
        const DrawStats s = h.draw(Topology::Lines, {a, b});
        const bool xMajor = std::abs(b.x - a.x) >= std::abs(b.y - a.y);
        const double m0 = xMajor ? a.x : a.y, m1 = xMajor ? b.x : b.y;
        // Centres c = k + 0.5 in [min, max) of the travelled major interval (half-open in the
        // direction of travel).
        int expected = 0;
        for (int k = 0; k < S; ++k) {
            const double c = k + 0.5;
            expected += (m1 > m0) ? (c >= m0 && c < m1) : (c <= m0 && c > m1);
        }
        bool twice;
        const auto lit = h.lit(&twice);
        EXPECT_FALSE(twice) << "line " << i;
        // Snapping to 1/256 can move an end across a centre; allow that one pixel.
        EXPECT_NEAR(double(s.fragments), double(expected), 1.0) << "line " << i;
        EXPECT_EQ(lit.size(), s.fragments);
    }
}

TEST(Lines, WidthLightsThatManyRowsOrColumns) {
    LineHarness h;
    for (int w : {1, 2, 3, 4, 5}) {
        h.state().lineWidth = float(w);
        h.draw(Topology::Lines, {{0.5, 20.5}, {10.5, 20.5}});
        // Rows whose centre is within [y - w/2, y + w/2): for y = 20.5, rows 20 - (w-1)/2 ..
        // upwards, w of them.
        const auto lit = h.lit();
        EXPECT_EQ(lit.size(), size_t(10 * w)) << "width " << w;
        std::set<int> rows;
        for (const auto& p : lit) rows.insert(p.second);
        EXPECT_EQ(rows.size(), size_t(w)) << "width " << w;
        // A y-major line widens in x instead.
        h.draw(Topology::Lines, {{30.5, 5.5}, {30.5, 15.5}});
        std::set<int> cols;
        for (const auto& p : h.lit()) cols.insert(p.first);
        EXPECT_EQ(cols.size(), size_t(w)) << "width " << w;
        EXPECT_EQ(h.lit().size(), size_t(10 * w)) << "width " << w;
    }
    h.state().lineWidth = 3;
    h.draw(Topology::Lines, {{0.5, 20.5}, {10.5, 20.5}});
    EXPECT_EQ(h.lit(), rect(0, 19, 9, 21));
}

TEST(Lines, StripSharesVerticesWithoutDoubleHitsAndLoopCloses) {
    LineHarness h;
    // A strip of two collinear segments meeting at a centre: the shared pixel once.
    const DrawStats s = h.draw(Topology::LineStrip, {{0.5, 4.5}, {5.5, 4.5}, {10.5, 4.5}});
    bool twice;
    EXPECT_EQ(h.lit(&twice), rect(0, 4, 9, 4));
    EXPECT_FALSE(twice);
    EXPECT_EQ(s.primitives, 2u);
    // A square as a strip misses its closing edge; as a loop it has it.
    const std::vector<dvec2> square = {{10.5, 10.5}, {30.5, 10.5}, {30.5, 30.5}, {10.5, 30.5}};
    h.draw(Topology::LineStrip, square);
    const auto strip = h.lit();
    const DrawStats loopStats = h.draw(Topology::LineLoop, square);
    const auto loop = h.lit(&twice);
    EXPECT_EQ(loopStats.primitives, 4u);
    EXPECT_FALSE(twice) << "the corners of a loop are lit once (half-open segments)";
    // The closing edge x = 10.5 from y = 30.5 down to 10.5 lights column 10, rows 11..30.
    for (int y = 11; y <= 30; ++y) {
        EXPECT_TRUE(loop.count({10, y})) << y;
        EXPECT_FALSE(strip.count({10, y}) && y > 10) << y;
    }
    EXPECT_EQ(loop.size(), strip.size() + 20);
    EXPECT_EQ(loop.size(), 80u);
}

TEST(Points, SizesOneToFourLightSquares) {
    LineHarness h;
    std::mt19937 rng(21);
    auto uni = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    for (int size = 1; size <= 4; ++size) {
        h.state().pointSize = float(size);
        for (int i = 0; i < 50; ++i) {
            const dvec2 p(uni(8, 56), uni(8, 56));
            const DrawStats s = h.draw(Topology::Points, {p});
            EXPECT_EQ(s.fragments, uint64_t(size * size)) << "size " << size << " at " << p;
            const auto lit = h.lit();
            ASSERT_EQ(lit.size(), size_t(size * size));
            // A square: odd sizes centred on the pixel holding the point, even sizes on the
            // nearest pixel corner.
            const int x0 = lit.begin()->first, y0 = lit.begin()->second;
            int cx = size % 2 ? int(std::floor(p.x)) - size / 2 : int(std::lround(p.x)) - size / 2;
            int cy = size % 2 ? int(std::floor(p.y)) - size / 2 : int(std::lround(p.y)) - size / 2;
            EXPECT_EQ(lit, rect(x0, y0, x0 + size - 1, y0 + size - 1));
            EXPECT_EQ(x0, cx) << "size " << size << " at " << p;
            EXPECT_EQ(y0, cy) << "size " << size << " at " << p;
        }
    }
    // The exact sizes of the brief: 1, 4, 9, 16 pixels.
    for (int size = 1; size <= 4; ++size) {
        h.state().pointSize = float(size);
        EXPECT_EQ(h.draw(Topology::Points, {{20.3, 20.7}}).fragments, uint64_t(size * size));
    }
}

TEST(PolygonMode, LineModeDrawsTheTriangleEdges) {
    LineHarness h;
    const std::vector<dvec2> tri = {{5.5, 5.5}, {50.5, 5.5}, {5.5, 50.5}};
    h.draw(Topology::Triangles, tri);
    const auto filled = h.lit();
    h.state().polygonModeFront = h.state().polygonModeBack = PolygonMode::Line;
    const DrawStats s = h.draw(Topology::Triangles, tri);
    const auto edges = h.lit();
    EXPECT_EQ(s.primitives, 1u);
    // The horizontal edge: row 5, x 5..49; the vertical one: column 5, y 6..50 (from 50.5 down
    // to 5.5, start included); the diagonal: one pixel per column.
    for (int x = 5; x <= 49; ++x) EXPECT_TRUE(edges.count({x, 5})) << x;
    for (int y = 6; y <= 50; ++y) EXPECT_TRUE(edges.count({5, y})) << y;
    // Nothing inside: every lit pixel is within a pixel of an edge.
    for (const auto& [x, y] : edges) {
        const double px = x + 0.5, py = y + 0.5;
        const bool nearEdge = std::abs(py - 5.5) <= 0.5 || std::abs(px - 5.5) <= 0.5 ||
                              std::abs(px + py - 56.0) / std::sqrt(2.0) <= 0.75;
        EXPECT_TRUE(nearEdge) << x << ", " << y;
    }
    EXPECT_LT(edges.size(), filled.size() / 4);
    EXPECT_GT(edges.size(), 130u);
    // Point mode: the three vertices.
    h.state().polygonModeFront = h.state().polygonModeBack = PolygonMode::Point;
    h.draw(Topology::Triangles, tri);
    EXPECT_EQ(h.lit(), (std::set<std::pair<int, int>>{{5, 5}, {50, 5}, {5, 50}}));
}

TEST(PolygonMode, FrontAndBackModesFollowFacing) {
    LineHarness h;
    const std::vector<dvec2> ccw = {{5.5, 5.5}, {30.5, 5.5}, {5.5, 30.5}};
    const std::vector<dvec2> cw = {{5.5, 5.5}, {5.5, 30.5}, {30.5, 5.5}};
    h.state().polygonModeFront = PolygonMode::Fill;
    h.state().polygonModeBack = PolygonMode::Point;
    h.draw(Topology::Triangles, ccw);
    const size_t filled = h.lit().size();
    h.draw(Topology::Triangles, cw);
    EXPECT_EQ(h.lit().size(), 3u);
    EXPECT_GT(filled, 250u);
    h.state().frontFace = FrontFace::CW;
    h.draw(Topology::Triangles, cw);
    EXPECT_EQ(h.lit().size(), filled);
}

}  // namespace
}  // namespace sgl
