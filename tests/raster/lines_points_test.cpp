// SPDX-License-Identifier: MIT
// Lines and points, the basics with exact pixel counts: line length and width (GL 4.6 §14.5,
// half-open along the major axis), points of size 1 to 4 (§14.4, aliased squares), line
// strips and loops, and triangles drawn in line and point polygon modes.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "direct_color_check.h"
#include "raster/pipeline.h"
#include "reference_raster.h"
#include "shader/builtin_programs.h"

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

    DrawStats draw(Topology t, const std::vector<dvec2>& window,
                   const std::vector<uint8_t>* edgeFlags = nullptr) {
        fb_.clearColor(vec4(0, 0, 0, 0));
        fb_.clearDepth(1.0);
        std::vector<vec4> pos;
        for (const dvec2& p : window) pos.push_back(harness::ndcFromWindow(View, p.x, p.y, 0.5));
        DrawCall dc;
        dc.topology = t;
        dc.count = uint32_t(pos.size());
        VertexAttribs attribs = harness::makeAttribs(pos);
        if (edgeFlags) {
            attribs.edgeFlag.data = edgeFlags->data();
            attribs.edgeFlag.type = AttribType::UInt8;
            attribs.edgeFlag.size = 1;
        }
        Result<DrawStats> r = renderer_.draw(fb_, state_, program_, attribs, dc);
        EXPECT_TRUE(r.ok());
        return r.ok() ? *r : DrawStats{};
    }
    /// Hit count per pixel.
    std::vector<int> counts() const {
        std::vector<int> c;
        for (int y = 0; y < S; ++y)
            for (int x = 0; x < S; ++x) c.push_back(fb_.color(x, y)[0]);
        return c;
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

// The rasterizer's path for width-1 lines of a constant colour on replace-only fragment
// operations (a wireframe: tile_rasterizer.cpp) against its general path, fragment() per pixel
// through a program that declines directColor: the same colours, depth keys and fragment
// counts for each depth
// format and function, with and without depth writes, for lines and for triangles drawn as
// lines with polygon offset. Each scene draws its segments twice in two colours, so that ties
// (LEQUAL) and the first draw's depths both decide. Endpoints lie on pixel centres,
// near them and anywhere on the sub-pixel grid, some past the framebuffer; lines of width 2
// (the general path in both) are drawn too.
TEST(Lines, ThinConstantColourLinesGiveTheGeneralPathsPixels) {
    constexpr int W = 150, H = 110;
    const Viewport vp{0, 0, W, H};
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> ux(-4.0, W + 4.0), uy(-4.0, H + 4.0), near(-0.5, 0.5),
        step(-14.0, 14.0), z(0.05, 0.95);
    std::vector<vec4> pos;
    for (int i = 0; i < 2400; ++i) {
        double x = std::floor(ux(rng)) + 0.5, y = std::floor(uy(rng)) + 0.5;
        if (i % 2 == 1) {  // the end, from the start before it
            const vec4& a = pos.back();
            x = (double(a.x) + 1.0) * 0.5 * W + step(rng);
            y = (double(a.y) + 1.0) * 0.5 * H + step(rng);
        } else if (i % 6 == 2) {
            x += near(rng) * 0.9, y += near(rng) * 0.9;  // in or near the centre's diamond
        } else if (i % 6 == 4) {
            x += near(rng) * 2.0, y += near(rng) * 2.0;
        }
        x = std::round(x * 256.0) / 256.0, y = std::round(y * 256.0) / 256.0;
        pos.push_back(harness::ndcFromWindow(vp, x, y, z(rng)));
    }
    const VertexAttribs attribs = harness::makeAttribs(pos);
    ConstantColorProgram first, second;
    first.color = vec4(0.9f, 0.4f, 0.1f, 1.0f);
    second.color = vec4(0.2f, 0.8f, 0.6f, 0.5f);
    struct Image {
        std::vector<uint8_t> color;
        std::vector<uint32_t> depth;
        uint64_t fragments = 0;  ///< written, as DrawStats counts them
    };
    auto render = [&](const Program& a, const Program& b, const PipelineState& st, DepthFormat fmt,
                      Topology t) {
        Framebuffer fb = std::move(Framebuffer::create(W, H, fmt).value());
        fb.clearColor(vec4(0.1f, 0.2f, 0.3f, 1.0f));
        fb.clearDepth(0.55);
        Renderer r;
        DrawCall dc;
        dc.topology = t;
        dc.count = uint32_t(pos.size());
        Image im;
        for (const Program* prog : {&a, &b}) {
            const Result<DrawStats> stats = r.draw(fb, st, *prog, attribs, dc);
            EXPECT_TRUE(stats.ok());
            if (stats.ok()) im.fragments += stats->fragments;
        }
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                im.color.insert(im.color.end(), fb.color(x, y), fb.color(x, y) + 4);
                im.depth.push_back(fb.depthKey(x, y));
            }
        return im;
    };
    int scenes = 0;
    for (DepthFormat fmt : {DepthFormat::D24S8, DepthFormat::D16, DepthFormat::D32F})
        for (CompareFunc func :
             {CompareFunc::Less, CompareFunc::LessEqual, CompareFunc::Greater, CompareFunc::Always})
            for (int variant = 0; variant < 4; ++variant) {
                // 0: lines; 1: without depth writes; 2: triangles as lines, offset; 3: width 2.
                if (fmt != DepthFormat::D24S8 && variant == 3) continue;
                SCOPED_TRACE(::testing::Message() << "format " << int(fmt) << ", function "
                                                  << int(func) << ", variant " << variant);
                Framebuffer probe = std::move(Framebuffer::create(W, H, fmt).value());
                PipelineState st = harness::fullViewport(probe);
                st.depthTest = true;
                st.depthFunc = func;
                st.depthWrite = variant != 1;
                Topology t = Topology::Lines;
                if (variant == 2) {
                    t = Topology::Triangles;
                    st.polygonModeFront = st.polygonModeBack = PolygonMode::Line;
                    st.polygonOffset = {.factor = 1.5f, .units = 4.0f, .line = true};
                }
                if (variant == 3) st.lineWidth = 2.0f;
                const Image direct = render(first, second, st, fmt, t);
                const Image general = render(direct_check::Undirected(first),
                                             direct_check::Undirected(second), st, fmt, t);
                size_t drawn = 0;
                for (size_t p = 0; p < direct.color.size(); p += 4)
                    drawn += direct.color[p] != 26 ? 1 : 0;
                EXPECT_GT(drawn, 1500u) << "lines are drawn";
                EXPECT_TRUE(direct.color == general.color);
                EXPECT_TRUE(direct.depth == general.depth);
                EXPECT_EQ(direct.fragments, general.fragments);
                ++scenes;
            }
    EXPECT_EQ(scenes, 3 * 4 * 3 + 4);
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

// Polygon offset in line mode applies to a triangle that covers no pixel centre: its edges are
// drawn all the same. The sliver lies between two rows of centres, on a plane of the same depth
// that depth test LESS lets the edges through only when the offset pulls them nearer.
TEST(PolygonMode, LineModeOffsetOfATriangleThatCoversNoCentre) {
    Framebuffer fb = std::move(Framebuffer::create(S, S, DepthFormat::D24S8).value());
    Renderer r;
    ClipSpaceProgram prog;
    auto draw = [&](const std::vector<dvec2>& window, const PipelineState& st, vec4 color) {
        std::vector<vec4> pos;
        for (const dvec2& p : window) pos.push_back(harness::ndcFromWindow(View, p.x, p.y, 0.5));
        prog.color = color;
        DrawCall dc;
        dc.count = uint32_t(pos.size());
        EXPECT_TRUE(r.draw(fb, st, prog, harness::makeAttribs(pos), dc).ok());
    };
    const std::vector<dvec2> plane = {{0, 0}, {S, 0}, {S, S}, {0, 0}, {S, S}, {0, S}};
    const std::vector<dvec2> sliver = {{3.6, 20.6}, {40.4, 20.9}, {3.6, 21.2}};
    PipelineState st = harness::fullViewport(fb);
    st.depthTest = true;
    st.depthFunc = CompareFunc::Less;
    PipelineState lines = st;
    lines.polygonModeFront = lines.polygonModeBack = PolygonMode::Line;
    auto whitePixels = [&](const PipelineState& edges) {
        fb.clearColor(vec4(0, 0, 0, 1));
        fb.clearDepth(1.0);
        draw(plane, st, vec4(0, 0, 1, 1));
        draw(sliver, edges, vec4(1, 1, 1, 1));
        int n = 0;
        for (int y = 0; y < S; ++y)
            for (int x = 0; x < S; ++x) n += fb.color(x, y)[0] == 255 ? 1 : 0;
        return n;
    };
    EXPECT_EQ(whitePixels(lines), 0) << "at the plane's depth, LESS fails";
    lines.polygonOffset = {.factor = 0.0f, .units = -8.0f, .line = true};
    EXPECT_GT(whitePixels(lines), 30) << "pulled nearer by the offset, the edges are drawn";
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

// GL_QUADS, GL_QUAD_STRIP and GL_POLYGON (GL 1.5 §2.6.1): filled, each pixel of the polygon
// once; in line mode exactly the outline, as GL_LINES of the polygon's edges in its order; in
// point mode each vertex once (GL 1.5 §3.5.4: only vertices that start boundary edges).
struct ClassicCase {
    Topology topology;
    std::vector<dvec2> v;
    std::vector<dvec2> outline;  ///< the boundary edges as GL_LINES pairs
    size_t vertices;             ///< distinct vertices
};

std::vector<ClassicCase> classicCases() {
    const std::vector<dvec2> quad1 = {{4.3, 3.7}, {30.2, 6.1}, {28.9, 29.4}, {6.6, 27.2}};
    const std::vector<dvec2> quad2 = {{36.4, 33.1}, {60.7, 35.5}, {58.2, 60.3}, {38.8, 57.9}};
    ClassicCase quads{Topology::Quads, quad1, {}, 8};
    quads.v.insert(quads.v.end(), quad2.begin(), quad2.end());
    for (const auto* q : {&quad1, &quad2})
        for (int i = 0; i < 4; ++i) {
            quads.outline.push_back((*q)[size_t(i)]);
            quads.outline.push_back((*q)[size_t((i + 1) % 4)]);
        }
    // Quad strip: quad k is v(2k) v(2k+1) v(2k+3) v(2k+2).
    ClassicCase strip{Topology::QuadStrip,
                      {{5.2, 10.1}, {6.3, 50.4}, {25.7, 12.6}, {24.1, 52.3}, {45.5, 9.2}, {47.8, 49.9}},
                      {},
                      6};
    for (size_t k = 0; k + 3 < strip.v.size(); k += 2) {
        const dvec2 q[4] = {strip.v[k], strip.v[k + 1], strip.v[k + 3], strip.v[k + 2]};
        for (int i = 0; i < 4; ++i) {
            strip.outline.push_back(q[i]);
            strip.outline.push_back(q[(i + 1) % 4]);
        }
    }
    ClassicCase poly{Topology::Polygon, {}, {}, 7};
    for (int i = 0; i < 7; ++i) {
        const double a = 0.3 + 6.283185307179586 * i / 7;
        poly.v.push_back({32.1 + 25.3 * std::cos(a), 31.7 + 24.9 * std::sin(a)});
    }
    for (size_t i = 0; i < poly.v.size(); ++i) {
        poly.outline.push_back(poly.v[i]);
        poly.outline.push_back(poly.v[(i + 1) % poly.v.size()]);
    }
    return {quads, strip, poly};
}

TEST(ClassicPolygons, FillLineAndPointModes) {
    for (const ClassicCase& c : classicCases()) {
        SCOPED_TRACE(int(c.topology));
        LineHarness h;
        bool twice = true;
        const DrawStats filled = h.draw(c.topology, c.v);
        const auto area = h.lit(&twice);
        EXPECT_FALSE(twice) << "a pixel was drawn twice: shared diagonals must be watertight";
        EXPECT_GT(area.size(), 400u);
        EXPECT_EQ(filled.primitives, primitiveCount(c.topology, c.v.size()));
        h.state().polygonModeFront = h.state().polygonModeBack = PolygonMode::Line;
        h.draw(c.topology, c.v);
        const std::vector<int> lineMode = h.counts();
        h.state().polygonModeFront = h.state().polygonModeBack = PolygonMode::Fill;
        h.draw(Topology::Lines, c.outline);
        EXPECT_EQ(lineMode, h.counts()) << "line mode must draw exactly the outline";
        h.state().polygonModeFront = h.state().polygonModeBack = PolygonMode::Point;
        h.draw(c.topology, c.v);
        // A quad strip draws each quad's corners, so inner vertices are shared by two quads.
        const auto pts = h.lit(&twice);
        EXPECT_EQ(pts.size(), c.vertices);
        if (c.topology != Topology::QuadStrip) {
            EXPECT_FALSE(twice);
        }
    }
}

TEST(ClassicPolygons, PrimitiveCounts) {
    EXPECT_EQ(primitiveCount(Topology::Quads, 7), 2u);  // one quad, two triangles
    EXPECT_EQ(primitiveCount(Topology::Quads, 8), 4u);
    EXPECT_EQ(primitiveCount(Topology::QuadStrip, 3), 0u);
    EXPECT_EQ(primitiveCount(Topology::QuadStrip, 5), 2u);  // trailing odd vertex ignored
    EXPECT_EQ(primitiveCount(Topology::QuadStrip, 6), 4u);
    EXPECT_EQ(primitiveCount(Topology::Polygon, 2), 0u);
    EXPECT_EQ(primitiveCount(Topology::Polygon, 9), 7u);
}

// glEdgeFlag: a clear flag on a vertex removes the edge that starts there, in line mode, and
// the vertex itself in point mode; fill is unaffected. Strips ignore edge flags.
TEST(ClassicPolygons, EdgeFlags) {
    LineHarness h;
    const std::vector<dvec2> tri = {{5.5, 5.5}, {50.5, 5.5}, {5.5, 50.5}};
    const std::vector<uint8_t> flags = {1, 0, 1};  // no edge v1 -> v2 (the diagonal)
    h.draw(Topology::Triangles, tri);
    const auto filled = h.lit();
    EXPECT_EQ(h.draw(Topology::Triangles, tri, &flags).fragments, filled.size());
    h.state().polygonModeFront = h.state().polygonModeBack = PolygonMode::Line;
    h.draw(Topology::Triangles, tri, &flags);
    const std::vector<int> flagged = h.counts();
    h.state().polygonModeFront = h.state().polygonModeBack = PolygonMode::Fill;
    h.draw(Topology::Lines, {tri[0], tri[1], tri[2], tri[0]});
    EXPECT_EQ(flagged, h.counts());
    h.state().polygonModeFront = h.state().polygonModeBack = PolygonMode::Point;
    h.draw(Topology::Triangles, tri, &flags);
    EXPECT_EQ(h.lit(), (std::set<std::pair<int, int>>{{5, 5}, {5, 50}}));
    // A strip with the same flags draws all three edges.
    h.state().polygonModeFront = h.state().polygonModeBack = PolygonMode::Line;
    h.draw(Topology::TriangleStrip, tri, &flags);
    const std::vector<int> strip = h.counts();
    h.draw(Topology::Triangles, tri);
    EXPECT_EQ(strip, h.counts());
}

}  // namespace
}  // namespace sgl
