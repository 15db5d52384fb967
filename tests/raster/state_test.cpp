// SPDX-License-Identifier: MIT
// Fixed-function state, one piece at a time: the eight depth functions, the depth write mask,
// the colour mask, the scissor, face culling with either front face (and gl_FrontFacing),
// flat against smooth varyings with the first or last provoking vertex, and the winding of
// triangle strips and fans.
#include <gtest/gtest.h>

#include <cmath>

#include "raster/pipeline.h"
#include "reference_raster.h"

namespace sgl {
namespace {

using harness::ClipSpaceProgram;

constexpr int S = 64;
const Viewport View{0, 0, S, S};

/// A window-space vertex (pixels, window depth) to NDC.
vec4 at(double x, double y, double z = 0.5) { return harness::ndcFromWindow(View, x, y, z); }

/// Two triangles covering window rectangle [x0, x1] x [y0, y1] at depth z.
std::vector<vec4> rect(double x0, double y0, double x1, double y1, double z) {
    return {at(x0, y0, z), at(x1, y0, z), at(x1, y1, z), at(x0, y0, z), at(x1, y1, z), at(x0, y1, z)};
}

class State : public ::testing::Test {
protected:
    State() : fb_(std::move(Framebuffer::create(S, S, DepthFormat::D24S8).value())) {
        st_ = harness::fullViewport(fb_);
        fb_.clearColor(vec4(0, 0, 0, 0));
        fb_.clearDepth(1.0);
    }
    Result<DrawStats> draw(const std::vector<vec4>& pos, vec4 color, Topology t = Topology::Triangles,
                           const std::vector<vec4>* varyings = nullptr, ClipSpaceProgram* custom = nullptr) {
        ClipSpaceProgram prog;
        prog.color = color;
        DrawCall dc;
        dc.topology = t;
        dc.count = uint32_t(pos.size());
        return renderer_.draw(fb_, st_, custom ? *custom : prog, harness::makeAttribs(pos, varyings), dc);
    }
    const uint8_t* px(int x, int y) const { return fb_.color(x, y); }
    int count(uint8_t r, uint8_t g, uint8_t b) const {
        int n = 0;
        for (int y = 0; y < S; ++y)
            for (int x = 0; x < S; ++x) {
                const uint8_t* c = px(x, y);
                n += c[0] == r && c[1] == g && c[2] == b;
            }
        return n;
    }

    Framebuffer fb_;
    PipelineState st_;
    Renderer renderer_;
};

// ---------------------------------------------------------------------------------------------
// Depth.

TEST_F(State, AllEightDepthFunctions) {
    const CompareFunc funcs[] = {CompareFunc::Never, CompareFunc::Less, CompareFunc::Equal,
                                 CompareFunc::LessEqual, CompareFunc::Greater, CompareFunc::NotEqual,
                                 CompareFunc::GreaterEqual, CompareFunc::Always};
    const double bandZ[3] = {0.25, 0.5, 0.75};
    for (CompareFunc f : funcs) {
        for (bool write : {true, false}) {
            // Three vertical bands of stored depth 0.25, 0.5 and 0.75 (drawn with Always), then
            // a full-screen quad at 0.5 with the function under test.
            fb_.clearColor(vec4(0, 0, 0, 0));
            fb_.clearDepth(1.0);
            st_.depthTest = true;
            st_.depthWrite = true;
            st_.depthFunc = CompareFunc::Always;
            for (int b = 0; b < 3; ++b)
                ASSERT_TRUE(draw(rect(b * 21.0, 0, b * 21.0 + 21.0, S, bandZ[b]), vec4(0, 0, 1, 1)).ok());
            uint32_t before[3];
            for (int b = 0; b < 3; ++b) before[b] = fb_.depthKey(b * 21 + 10, 5);
            st_.depthFunc = f;
            st_.depthWrite = write;
            ASSERT_TRUE(draw(rect(0, 0, S, S, 0.5), vec4(0, 1, 0, 1)).ok());
            const uint32_t key = depthToKey(DepthFormat::D24S8, 0.5);
            for (int b = 0; b < 3; ++b) {
                const int x = b * 21 + 10;
                const bool pass = ref::depthPasses(f, key, before[b]);
                EXPECT_EQ(px(x, 5)[1], pass ? 255 : 0) << "func " << int(f) << " band " << b;
                EXPECT_EQ(fb_.depthKey(x, 5), pass && write ? key : before[b])
                    << "func " << int(f) << " band " << b << " write " << write;
            }
            // The cleared column on the right (depth 1.0).
            const bool pass = ref::depthPasses(f, key, depthToKey(DepthFormat::D24S8, 1.0));
            EXPECT_EQ(px(S - 1, 5)[1], pass ? 255 : 0) << "func " << int(f) << " cleared";
        }
    }
}

TEST_F(State, DepthTestOffNeitherTestsNorWrites) {
    st_.depthTest = true;
    ASSERT_TRUE(draw(rect(0, 0, S, S, 0.25), vec4(0, 0, 1, 1)).ok());
    const uint32_t stored = fb_.depthKey(10, 10);
    st_.depthTest = false;  // GL: no depth test means no depth write either
    st_.depthWrite = true;
    ASSERT_TRUE(draw(rect(0, 0, S, S, 0.75), vec4(0, 1, 0, 1)).ok());
    EXPECT_EQ(px(10, 10)[1], 255);
    EXPECT_EQ(fb_.depthKey(10, 10), stored);
}

// ---------------------------------------------------------------------------------------------
// Colour mask, scissor.

TEST_F(State, ColorMaskKeepsMaskedChannels) {
    for (bool blend : {false, true}) {
        fb_.clearColor(vec4(0.2f, 0.4f, 0.6f, 0.8f));
        st_.colorWrite[0] = true;
        st_.colorWrite[1] = false;
        st_.colorWrite[2] = true;
        st_.colorWrite[3] = false;
        st_.blend.enabled = blend;  // One/Zero: the same result, through the blending path
        ASSERT_TRUE(draw(rect(0, 0, S, S, 0.5), vec4(1, 1, 1, 1)).ok());
        const uint8_t* c = px(30, 30);
        EXPECT_EQ(c[0], 255);
        EXPECT_EQ(c[1], 102);  // round(0.4 * 255)
        EXPECT_EQ(c[2], 255);
        EXPECT_EQ(c[3], 204);  // round(0.8 * 255)
    }
    // All channels masked: nothing changes, but fragments still count and depth is written.
    for (bool& w : st_.colorWrite) w = false;
    st_.depthTest = true;
    fb_.clearColor(vec4(0, 0, 0, 0));
    Result<DrawStats> r = draw(rect(0, 0, S, S, 0.25), vec4(1, 1, 1, 1));
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(count(0, 0, 0), S * S);
    EXPECT_EQ(r->fragments, uint64_t(S * S));
    EXPECT_EQ(fb_.depthKey(5, 5), depthToKey(DepthFormat::D24S8, 0.25));
}

TEST_F(State, ScissorLimitsFragmentsToItsRectangle) {
    st_.scissorTest = true;
    st_.scissor = Rect{5, 3, 10, 7};
    Result<DrawStats> r = draw(rect(0, 0, S, S, 0.5), vec4(1, 1, 1, 1));
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->fragments, 70u);
    for (int y = 0; y < S; ++y)
        for (int x = 0; x < S; ++x)
            EXPECT_EQ(px(x, y)[0], (x >= 5 && x < 15 && y >= 3 && y < 10) ? 255 : 0) << x << ", " << y;
    // Lines and points are scissored too; a scissor partly off the framebuffer is cut.
    fb_.clearColor(vec4(0, 0, 0, 0));
    st_.scissor = Rect{-10, 60, 30, 30};
    st_.pointSize = 9;
    ASSERT_TRUE(draw({at(2.5, 62.5), at(40.5, 61.5)}, vec4(1, 1, 1, 1), Topology::Points).ok());
    ASSERT_TRUE(draw({at(0.5, 60.5), at(63.5, 60.5)}, vec4(1, 1, 1, 1), Topology::Lines).ok());
    for (int y = 0; y < S; ++y)
        for (int x = 0; x < S; ++x)
            if (px(x, y)[0]) {
                EXPECT_TRUE(x < 20 && y >= 60) << x << ", " << y;
            }
    EXPECT_EQ(count(255, 255, 255), 7 * 4 + (20 - 7));  // the point's 7x4 corner, the line's rest
    st_.scissorTest = false;
    fb_.clearColor(vec4(0, 0, 0, 0));
    ASSERT_TRUE(draw(rect(0, 0, S, S, 0.5), vec4(1, 1, 1, 1)).ok());
    EXPECT_EQ(count(255, 255, 255), S * S);
}

// ---------------------------------------------------------------------------------------------
// Culling and facing.

TEST_F(State, CullingFollowsFrontFaceAndMode) {
    // Left: counter-clockwise in window coordinates; right: clockwise.
    const std::vector<vec4> ccw = {at(2, 2), at(30, 2), at(2, 60)};
    const std::vector<vec4> cw = {at(34, 2), at(34, 60), at(62, 2)};
    std::vector<vec4> both = ccw;
    both.insert(both.end(), cw.begin(), cw.end());
    ClipSpaceProgram facing;  // green front, red back
    facing.shade = [](const FragmentQuad& q, int) {
        return q.gl_FrontFacing ? vec4(0, 1, 0, 1) : vec4(1, 0, 0, 1);
    };
    for (FrontFace ff : {FrontFace::CCW, FrontFace::CW}) {
        for (CullMode cull : {CullMode::None, CullMode::Front, CullMode::Back, CullMode::FrontAndBack}) {
            fb_.clearColor(vec4(0, 0, 0, 0));
            st_.frontFace = ff;
            st_.cull = cull;
            Result<DrawStats> r = draw(both, vec4(), Topology::Triangles, nullptr, &facing);
            ASSERT_TRUE(r.ok());
            const bool leftFront = ff == FrontFace::CCW, rightFront = !leftFront;
            auto drawn = [&](bool front) {
                return !(cull == CullMode::FrontAndBack || (cull == CullMode::Front && front) ||
                         (cull == CullMode::Back && !front));
            };
            const std::string what = std::string(ff == FrontFace::CCW ? "CCW" : "CW") + " cull " +
                                     std::to_string(int(cull));
            const uint8_t* l = px(8, 20);
            const uint8_t* rt = px(42, 20);
            EXPECT_EQ(l[0] | l[1], drawn(leftFront) ? 255 : 0) << what;
            EXPECT_EQ(rt[0] | rt[1], drawn(rightFront) ? 255 : 0) << what;
            if (drawn(leftFront)) {
                EXPECT_EQ(l[1], leftFront ? 255 : 0) << what << ": gl_FrontFacing";
            }
            if (drawn(rightFront)) {
                EXPECT_EQ(rt[1], rightFront ? 255 : 0) << what << ": gl_FrontFacing";
            }
            EXPECT_EQ(r->culled, uint64_t(!drawn(leftFront)) + uint64_t(!drawn(rightFront))) << what;
        }
    }
}

TEST_F(State, FrontAndBackCullingLeavesLinesAndPoints) {
    st_.cull = CullMode::FrontAndBack;
    ASSERT_TRUE(draw({at(2, 2), at(30, 2), at(2, 60)}, vec4(1, 1, 1, 1)).ok());
    EXPECT_EQ(count(255, 255, 255), 0);
    ASSERT_TRUE(draw({at(2.5, 2.5), at(30.5, 2.5)}, vec4(1, 1, 1, 1), Topology::Lines).ok());
    ASSERT_TRUE(draw({at(40.5, 40.5)}, vec4(1, 1, 1, 1), Topology::Points).ok());
    EXPECT_EQ(count(255, 255, 255), 28 + 1);
}

// ---------------------------------------------------------------------------------------------
// Flat and smooth varyings, provoking vertex.

/// A program whose colour is a 4-component varying with the given interpolation.
ClipSpaceProgram colorProgram(Interpolation mode) {
    ClipSpaceProgram p;
    p.varyingCount = 4;
    p.interpolation = mode;
    p.shade = [](const FragmentQuad& q, int lane) { return q.varying4(0, lane); };
    return p;
}

const vec4 Red(1, 0, 0, 1), Green(0, 1, 0, 1), Blue(0, 0, 1, 1), White(1, 1, 1, 1);

TEST_F(State, FlatUsesTheProvokingVertexAndSmoothInterpolates) {
    const std::vector<vec4> tri = {at(2, 2), at(62, 2), at(2, 62)};
    const std::vector<vec4> colors = {Red, Green, Blue};
    for (ProvokingVertex pv : {ProvokingVertex::Last, ProvokingVertex::First}) {
        st_.provokingVertex = pv;
        fb_.clearColor(vec4(0, 0, 0, 0));
        ClipSpaceProgram flat = colorProgram(Interpolation::Flat);
        ASSERT_TRUE(draw(tri, vec4(), Topology::Triangles, &colors, &flat).ok());
        const bool last = pv == ProvokingVertex::Last;
        // Every covered pixel has the provoking vertex's colour.
        const ref::WinVertex w[3] = {{2, 2, 0.5}, {62, 2, 0.5}, {2, 62, 0.5}};
        const int covered = int(ref::rasterTriangle(w, {0, 0, S, S}).size());
        EXPECT_EQ(count(last ? 0 : 255, 0, last ? 255 : 0), covered) << (last ? "last" : "first");
        EXPECT_GT(covered, 1700);
    }
    // Smooth: the centroid is the mean of the three colours, each corner near its vertex's.
    fb_.clearColor(vec4(0, 0, 0, 0));
    ClipSpaceProgram smooth = colorProgram(Interpolation::Smooth);
    ASSERT_TRUE(draw(tri, vec4(), Topology::Triangles, &colors, &smooth).ok());
    const uint8_t* c = px(21, 21);  // centre (21.5, 21.5) vs centroid (22, 22): within 1/60 each
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], 255.0 / 3, 5.0) << k;
    EXPECT_GT(px(3, 3)[0], 240);
    EXPECT_GT(px(59, 3)[1], 230);
    EXPECT_GT(px(3, 59)[2], 230);
}

TEST_F(State, ProvokingVertexOfStripsFansAndLines) {
    // Five vertices, each its own colour; where does each primitive take its flat colour?
    const vec4 palette[5] = {Red, Green, Blue, White, vec4(1, 1, 0, 1)};
    auto colorIndex = [&](const uint8_t* c) {
        for (int i = 0; i < 5; ++i)
            if (c[0] == uint8_t(palette[i].x * 255) && c[1] == uint8_t(palette[i].y * 255) &&
                c[2] == uint8_t(palette[i].z * 255))
                return i;
        return -1;
    };
    const std::vector<vec4> colors(palette, palette + 5);
    ClipSpaceProgram flat = colorProgram(Interpolation::Flat);

    // Strip: a row of three triangles, probed at their centroids (GL 4.6 table 13.2:
    // triangle i takes vertex i (first) or i + 2 (last)).
    const std::vector<vec4> strip = {at(2, 2), at(2, 30), at(22, 2), at(22, 30), at(42, 2)};
    const double stripProbe[3][2] = {{8, 11}, {15, 20}, {28, 11}};
    // Fan around (32, 32): triangle i takes vertex i + 1 (first) or i + 2 (last), never the hub.
    const std::vector<vec4> fan = {at(32, 32), at(62, 32), at(54, 54), at(32, 62), at(10, 54)};
    const double fanProbe[3][2] = {{48, 38}, {40, 48}, {28, 48}};
    for (ProvokingVertex pv : {ProvokingVertex::First, ProvokingVertex::Last}) {
        st_.provokingVertex = pv;
        const bool last = pv == ProvokingVertex::Last;
        fb_.clearColor(vec4(0, 0, 0, 0));
        ASSERT_TRUE(draw(strip, vec4(), Topology::TriangleStrip, &colors, &flat).ok());
        for (int i = 0; i < 3; ++i)
            EXPECT_EQ(colorIndex(px(int(stripProbe[i][0]), int(stripProbe[i][1]))), last ? i + 2 : i)
                << "strip triangle " << i << (last ? " last" : " first");
        fb_.clearColor(vec4(0, 0, 0, 0));
        ASSERT_TRUE(draw(fan, vec4(), Topology::TriangleFan, &colors, &flat).ok());
        for (int i = 0; i < 3; ++i)
            EXPECT_EQ(colorIndex(px(int(fanProbe[i][0]), int(fanProbe[i][1]))), last ? i + 2 : i + 1)
                << "fan triangle " << i << (last ? " last" : " first");
        // Line strip: segment i takes vertex i (first) or i + 1 (last).
        fb_.clearColor(vec4(0, 0, 0, 0));
        const std::vector<vec4> lines = {at(2.5, 40.5), at(20.5, 40.5), at(40.5, 40.5), at(60.5, 40.5)};
        ASSERT_TRUE(draw(lines, vec4(), Topology::LineStrip, &colors, &flat).ok());
        for (int i = 0; i < 3; ++i)
            EXPECT_EQ(colorIndex(px(10 + 19 * i, 40)), last ? i + 1 : i) << "line " << i;
    }
}

// ---------------------------------------------------------------------------------------------
// Strip and fan winding.

TEST_F(State, StripsAndFansKeepOneWinding) {
    // A zig-zag strip and a convex fan, both counter-clockwise: back-face culling keeps every
    // triangle, front-face culling removes every one, and the union matches the reference.
    std::vector<vec4> strip, fan;
    for (int i = 0; i < 8; ++i) {
        strip.push_back(at(2 + 8 * i, i % 2 ? 3.7 : 20.3));  // first triangle counter-clockwise
    }
    fan.push_back(at(40.3, 44.1));
    for (int i = 0; i <= 9; ++i) {
        const double a = 2 * PiD * i / 9;
        fan.push_back(at(40.3 + 17 * std::cos(a), 44.1 + 17 * std::sin(a)));
    }
    for (const auto& [topology, pos] : {std::pair{Topology::TriangleStrip, strip}, std::pair{Topology::TriangleFan, fan}}) {
        const size_t triangles = pos.size() - 2;
        for (CullMode cull : {CullMode::None, CullMode::Back, CullMode::Front}) {
            st_.cull = cull;
            fb_.clearColor(vec4(0, 0, 0, 0));
            Result<DrawStats> r = draw(pos, vec4(1, 1, 1, 1), topology);
            ASSERT_TRUE(r.ok());
            EXPECT_EQ(r->culled, cull == CullMode::Front ? triangles : 0u) << int(topology);
            if (cull == CullMode::Front) {
                EXPECT_EQ(count(255, 255, 255), 0);
                continue;
            }
            // The reference for the same triangles, each in strip/fan vertex order.
            std::vector<int> hit(S * S, 0);
            for (size_t i = 0; i < triangles; ++i) {
                size_t a = i, b = i + 1, c = i + 2;
                if (topology == Topology::TriangleFan) a = 0;
                ref::WinVertex w[3] = {harness::windowOfNdc(View, pos[a]), harness::windowOfNdc(View, pos[b]),
                                       harness::windowOfNdc(View, pos[c])};
                for (const ref::Fragment& f : ref::rasterTriangle(w, {0, 0, S, S})) hit[size_t(f.y * S + f.x)] = 1;
            }
            int wrong = 0;
            for (int y = 0; y < S; ++y)
                for (int x = 0; x < S; ++x) wrong += (px(x, y)[0] == 255) != (hit[size_t(y * S + x)] == 1);
            EXPECT_EQ(wrong, 0) << int(topology) << " cull " << int(cull);
        }
    }
}

}  // namespace
}  // namespace sgl
