// SPDX-License-Identifier: MIT
// Bad input has defined behaviour and never crashes: NaN and infinite positions, indices out
// of range, zero, negative and huge viewports and scissors, NaN state values, a program that
// never writes gl_Position or declares too many varyings, an indexed draw without indices.
#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <limits>
#include <random>

#include "raster/pipeline.h"
#include "reference_raster.h"

namespace sgl {
namespace {

using harness::ClipSpaceProgram;

constexpr float Nan = std::numeric_limits<float>::quiet_NaN();
constexpr float Inf = std::numeric_limits<float>::infinity();

class BadInput : public ::testing::Test {
protected:
    BadInput() : fb_(std::move(Framebuffer::create(32, 32, DepthFormat::D32F).value())) {
        state_ = harness::fullViewport(fb_);
        state_.depthTest = true;
        program_.color = vec4(1, 1, 1, 1);
        clear();
    }
    void clear() {
        fb_.clearColor(vec4(0, 0, 0, 0));
        fb_.clearDepth(1.0);
    }
    Result<DrawStats> draw(const std::vector<vec4>& pos, Topology t = Topology::Triangles,
                           const std::vector<uint32_t>* indices = nullptr, uint32_t count = 0) {
        DrawCall dc;
        dc.topology = t;
        dc.count = count ? count : uint32_t(indices ? indices->size() : pos.size());
        if (indices) {
            dc.indexType = IndexType::UInt32;
            dc.indices = indices->data();
        }
        return renderer_.draw(fb_, state_, program_, harness::makeAttribs(pos), dc);
    }
    int lit() const { return harness::countRed(fb_, 255); }
    /// Every stored depth is a float in [0, 1].
    bool depthSane() const {
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 32; ++x) {
                const float d = std::bit_cast<float>(fb_.depthKey(x, y));
                if (!(d >= 0.0f && d <= 1.0f)) return false;
            }
        return true;
    }

    Framebuffer fb_;
    PipelineState state_;
    ClipSpaceProgram program_;
    Renderer renderer_;
};

// A triangle covering the left half of the framebuffer, another the right half (NDC).
const std::vector<vec4> LeftHalf = {vec4(-1, -1, 0, 1), vec4(0, -1, 0, 1), vec4(0, 1, 0, 1),
                                    vec4(-1, -1, 0, 1), vec4(0, 1, 0, 1), vec4(-1, 1, 0, 1)};

TEST_F(BadInput, NonFinitePositionsDropTheirPrimitivesOnly) {
    for (float bad : {Nan, Inf, -Inf}) {
        for (int component = 0; component < 4; ++component) {
            std::vector<vec4> pos = LeftHalf;
            // A third triangle, on the right, with one bad vertex.
            vec4 v(0.5f, 0.5f, 0, 1);
            v[component] = bad;
            for (const vec4& p : {vec4(0.2f, -1, 0, 1), vec4(1, -1, 0, 1), v}) pos.push_back(p);
            clear();
            Result<DrawStats> r = draw(pos);
            // The two good triangles are drawn either way; the bad one is not.
            EXPECT_EQ(lit(), 16 * 32) << "bad " << bad << " in component " << component;
            EXPECT_TRUE(depthSane());
            // pipeline.h: "primitives ... without a finite gl_Position are dropped and
            // counted" (DrawStats::invalid); an Error is for a program that never writes it.
            ASSERT_TRUE(r.ok()) << "bad " << bad << " in component " << component << ": "
                                << r.error().toString();
            EXPECT_EQ(r->invalid, 1u);
            EXPECT_EQ(r->primitives, 3u);
        }
    }
}

TEST_F(BadInput, NonFinitePositionsInLinesAndPoints) {
    const std::vector<vec4> pos = {vec4(-0.5f, 0, 0, 1), vec4(Nan, 0, 0, 1), vec4(0.5f, 0.5f, 0, 1),
                                   vec4(0, Inf, 0, 1), vec4(0.25f, -0.5f, 0, 1)};
    for (Topology t : {Topology::Points, Topology::Lines, Topology::LineStrip, Topology::LineLoop,
                       Topology::TriangleStrip, Topology::TriangleFan}) {
        clear();
        Result<DrawStats> r = draw(pos, t);
        EXPECT_TRUE(depthSane());
        ASSERT_TRUE(r.ok()) << int(t) << ": " << r.error().toString();
        EXPECT_GT(r->invalid, 0u) << int(t);
    }
}

TEST_F(BadInput, OutOfRangeIndicesAreDroppedAndCounted) {
    std::vector<vec4> pos = LeftHalf;
    const std::vector<uint32_t> idx = {0, 1, 2, 3, 4, 5, 0, 1, 6, 1000000, 2, 3, 0xffffffffu, 4, 5};
    Result<DrawStats> r = draw(pos, Topology::Triangles, &idx);
    ASSERT_TRUE(r.ok()) << r.error().toString();
    EXPECT_EQ(r->primitives, 5u);
    EXPECT_EQ(r->invalid, 3u);
    EXPECT_EQ(lit(), 16 * 32);
    // Non-indexed: elements past vertexCount are out of range too.
    clear();
    r = draw(pos, Topology::Triangles, nullptr, 12);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->primitives, 4u);
    EXPECT_EQ(r->invalid, 2u);
    EXPECT_EQ(lit(), 16 * 32);
    // 8- and 16-bit indices.
    const uint8_t i8[] = {0, 1, 2, 200, 4, 5};
    const uint16_t i16[] = {3, 4, 5, 60000, 1, 2};
    for (int k = 0; k < 2; ++k) {
        clear();
        DrawCall dc;
        dc.count = 6;
        dc.indexType = k == 0 ? IndexType::UInt8 : IndexType::UInt16;
        dc.indices = k == 0 ? static_cast<const void*>(i8) : static_cast<const void*>(i16);
        r = renderer_.draw(fb_, state_, program_, harness::makeAttribs(pos), dc);
        ASSERT_TRUE(r.ok());
        EXPECT_EQ(r->invalid, 1u);
        EXPECT_EQ(lit(), 16 * 32 / 2);
    }
}

// A non-indexed count far past the arrays costs no memory per missing element: the missing
// primitives are counted, not materialised, and a loop cut short is not closed.
TEST_F(BadInput, HugeNonIndexedCountsAreCountedNotAllocated) {
    const std::vector<vec4> pos = LeftHalf;
    Result<DrawStats> r = draw(pos, Topology::Triangles, nullptr, 0xffffffffu);
    ASSERT_TRUE(r.ok()) << r.error().toString();
    EXPECT_EQ(r->primitives, 0xffffffffull / 3);
    EXPECT_EQ(r->invalid, 0xffffffffull / 3 - 2);
    EXPECT_EQ(lit(), 16 * 32);
    clear();
    r = draw(pos, Topology::TriangleStrip, nullptr, 0xffffffffu);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->primitives, 0xffffffffull - 2);
    EXPECT_EQ(r->invalid, 0xffffffffull - 2 - 4);
    // A loop of 4 vertices of which 3 exist: the 2 lines between them are drawn, the lines
    // to and from the missing vertex (including the closing one) are dropped.
    clear();
    const std::vector<vec4> three(pos.begin(), pos.begin() + 3);
    r = draw(three, Topology::LineLoop, nullptr, 4);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->primitives, 4u);
    EXPECT_EQ(r->invalid, 2u);
    EXPECT_GT(lit(), 0);
}

TEST_F(BadInput, IndexedDrawWithoutIndicesIsAnError) {
    DrawCall dc;
    dc.count = 3;
    dc.indexType = IndexType::UInt16;
    dc.indices = nullptr;
    Result<DrawStats> r = renderer_.draw(fb_, state_, program_, harness::makeAttribs(LeftHalf), dc);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(lit(), 0);
    // With count 0 there is nothing to read: not an error.
    dc.count = 0;
    EXPECT_TRUE(renderer_.draw(fb_, state_, program_, harness::makeAttribs(LeftHalf), dc).ok());
}

TEST_F(BadInput, ZeroNegativeAndHugeViewports) {
    for (const Viewport vp : {Viewport{0, 0, 0, 32}, Viewport{0, 0, 32, 0}, Viewport{0, 0, -5, 32},
                              Viewport{0, 0, INT_MIN, INT_MIN}}) {
        state_.viewport = vp;
        clear();
        Result<DrawStats> r = draw(LeftHalf);
        ASSERT_TRUE(r.ok());
        EXPECT_EQ(r->fragments, 0u);
        EXPECT_EQ(lit(), 0);
    }
    // Huge: clamped to MaxViewportDim (16384), so NDC x in [-1, 0] is window [0, 8192]: the
    // whole framebuffer lies inside the left half.
    state_.viewport = Viewport{0, 0, 1 << 30, 1 << 30};
    clear();
    Result<DrawStats> r = draw(LeftHalf);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(lit(), 32 * 32);
    // Far off-screen in either direction, including where x + width overflows int.
    for (const Viewport vp : {Viewport{-100000, 0, 32, 32}, Viewport{100000, 0, 32, 32},
                              Viewport{INT_MAX - 8, INT_MAX - 8, 32, 32},
                              Viewport{INT_MIN, INT_MIN, 1 << 30, 1 << 30},
                              Viewport{INT_MAX, 0, INT_MAX, 32}}) {
        state_.viewport = vp;
        clear();
        r = draw(LeftHalf);
        ASSERT_TRUE(r.ok());
        EXPECT_TRUE(depthSane());
    }
}

TEST_F(BadInput, EmptyOrOverflowingScissor) {
    state_.scissorTest = true;
    for (const Rect s : {Rect{0, 0, 0, 0}, Rect{10, 10, -5, 5}, Rect{40, 40, 10, 10},
                         Rect{INT_MAX - 2, 0, 100, 100}, Rect{0, INT_MAX, 10, INT_MAX}}) {
        state_.scissor = s;
        clear();
        Result<DrawStats> r = draw(LeftHalf);
        ASSERT_TRUE(r.ok());
        EXPECT_EQ(lit(), 0) << s.x << " " << s.y << " " << s.width << " " << s.height;
    }
    state_.scissor = Rect{INT_MIN, INT_MIN, INT_MAX, INT_MAX};  // x + width - 1 = -2: empty
    clear();
    ASSERT_TRUE(draw(LeftHalf).ok());
    EXPECT_EQ(lit(), 0);
}

TEST_F(BadInput, NonFiniteStateValues) {
    // NaN depth range, line width, point size: defined results, sane depth, no crash.
    state_.viewport.depthNear = Nan;
    state_.viewport.depthFar = Inf;
    clear();
    ASSERT_TRUE(draw(LeftHalf).ok());
    EXPECT_TRUE(depthSane());
    state_.viewport = Viewport{0, 0, 32, 32};
    const std::vector<vec4> line = {vec4(-0.9f, 0.1f, 0, 1), vec4(0.9f, 0.2f, 0, 1)};
    for (float w : {Nan, Inf, -Inf, 0.0f, -3.0f, 1e30f}) {
        state_.lineWidth = w;
        state_.pointSize = w;
        clear();
        Result<DrawStats> r = draw(line, Topology::Lines);
        ASSERT_TRUE(r.ok());
        EXPECT_TRUE(depthSane());
        // A line always has a width of at least one pixel (GL clamps to the supported range).
        EXPECT_GE(lit(), 28) << "line width " << w;
        EXPECT_LE(lit(), 32 * 32) << "line width " << w;
        clear();
        r = draw(line, Topology::Points);
        ASSERT_TRUE(r.ok());
        EXPECT_TRUE(depthSane());
    }
}

/// A program that never writes gl_Position.
class NoPositionProgram final : public Program {
public:
    VaryingLayout layout() const override { return {}; }
    void vertex(const VertexAttribs&, uint32_t, VertexOut&) const override {}
    void fragment(FragmentQuad& q) const override {
        for (int i = 0; i < 4; ++i) q.gl_FragColor[i] = vec4(1, 1, 1, 1);
    }
};

/// A program whose layout is out of range.
class TooManyVaryings final : public Program {
public:
    int count = MaxVaryings + 1;
    VaryingLayout layout() const override {
        VaryingLayout l;
        l.count = count;
        return l;
    }
    void vertex(const VertexAttribs& in, uint32_t i, VertexOut& out) const override {
        out.gl_Position = in.attrib[0].fetch(i);
    }
    void fragment(FragmentQuad&) const override {}
};

TEST_F(BadInput, ProgramWithoutPositionGivesAnError) {
    NoPositionProgram p;
    DrawCall dc;
    dc.count = 6;
    Result<DrawStats> r = renderer_.draw(fb_, state_, p, harness::makeAttribs(LeftHalf), dc);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(lit(), 0);
    EXPECT_TRUE(depthSane());
    // The renderer is still usable afterwards.
    EXPECT_TRUE(draw(LeftHalf).ok());
    EXPECT_EQ(lit(), 16 * 32);
}

TEST_F(BadInput, ProgramWithBadVaryingCountGivesAnError) {
    TooManyVaryings p;
    DrawCall dc;
    dc.count = 6;
    for (int n : {MaxVaryings + 1, -1, INT_MAX}) {
        p.count = n;
        EXPECT_FALSE(renderer_.draw(fb_, state_, p, harness::makeAttribs(LeftHalf), dc).ok()) << n;
    }
    EXPECT_EQ(lit(), 0);
}

TEST_F(BadInput, HugeCoordinatesDoNotCrash) {
    for (float big : {1e30f, -1e30f, 3.4e38f}) {
        const std::vector<vec4> pos = {vec4(big, big, 0, 1), vec4(-big, big, 0, 1), vec4(0, -big, 0, 1),
                                       vec4(0, 0, big, 1),   vec4(big, 0, 0, big),  vec4(0, big, 0, 1e-30f)};
        for (Topology t : {Topology::Triangles, Topology::TriangleStrip, Topology::Lines, Topology::Points}) {
            clear();
            ASSERT_TRUE(draw(pos, t).ok());
            EXPECT_TRUE(depthSane());
        }
    }
    // Whether the image is right at these magnitudes is clipping_test.cpp's concern.
}

TEST(BadInputSizes, TinyAndOddFramebuffersStayInBounds) {
    // Quads straddle the framebuffer edge at odd sizes; wide lines and big points reach far
    // past it. Everything must stay inside the buffers (run under ASan) and match the
    // reference for triangles.
    std::mt19937 rng(41);
    auto uni = [&](float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); };
    std::vector<vec4> pos;
    for (int i = 0; i < 300; ++i) pos.push_back(vec4(uni(-1.5f, 1.5f), uni(-1.5f, 1.5f), uni(-1, 1), 1));
    Renderer r;
    ClipSpaceProgram prog;
    for (const auto& [w, h] : {std::pair{1, 1}, {2, 1}, {1, 3}, {5, 2}, {3, 97}, {131, 7}, {65, 1}, {1, 129}}) {
        for (DepthFormat f : {DepthFormat::None, DepthFormat::D16, DepthFormat::D24S8, DepthFormat::D32F}) {
            Framebuffer fb = std::move(Framebuffer::create(w, h, f).value());
            PipelineState st = harness::fullViewport(fb);
            st.depthTest = f != DepthFormat::None;
            st.lineWidth = 9;
            st.pointSize = 17;
            fb.clearColor(vec4(0, 0, 0, 0));
            fb.clearDepth(1.0);
            for (Topology t : {Topology::Triangles, Topology::Lines, Topology::Points, Topology::TriangleStrip}) {
                DrawCall dc;
                dc.topology = t;
                dc.count = uint32_t(pos.size());
                ASSERT_TRUE(r.draw(fb, st, prog, harness::makeAttribs(pos), dc).ok()) << w << "x" << h;
            }
            // One triangle alone against the reference.
            fb.clearColor(vec4(0, 0, 0, 0));
            const std::vector<vec4> tri = {pos[0], pos[1], pos[2]};
            st.depthTest = false;
            DrawCall dc;
            dc.count = 3;
            ASSERT_TRUE(r.draw(fb, st, prog, harness::makeAttribs(tri), dc).ok());
            const ref::WinVertex wv[3] = {harness::windowOfNdc(st.viewport, tri[0]),
                                          harness::windowOfNdc(st.viewport, tri[1]),
                                          harness::windowOfNdc(st.viewport, tri[2])};
            EXPECT_EQ(size_t(harness::countRed(fb, 255)), ref::rasterTriangle(wv, harness::boundsOf(fb)).size())
                << w << "x" << h;
        }
    }
}

TEST_F(BadInput, BadFramebufferSizesAreErrors) {
    for (const auto& [w, h] : {std::pair{0, 10}, {10, 0}, {-1, 5}, {16385, 1}, {1, INT_MAX}})
        EXPECT_FALSE(Framebuffer::create(w, h, DepthFormat::D24S8).ok()) << w << "x" << h;
    EXPECT_TRUE(Framebuffer::create(16384, 1, DepthFormat::None).ok());
}

}  // namespace
}  // namespace sgl
