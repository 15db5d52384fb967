// SPDX-License-Identifier: MIT
// Tests of the legacygl layer: QUADS emulation (vertex copies and winding), uniforms captured
// at begin(), per-uniform push/pop, display lists (compile and execute, stale until
// invalidated, uniform changes not recorded), AUTO_NORMAL, point size and recorded errors.
#include "scene/legacygl.h"

#include <gtest/gtest.h>

#include <vector>

#include "math/transform.h"

namespace sgl {
namespace {

constexpr int W = 64, H = 64;

Framebuffer makeFb() {
    Result<Framebuffer> fb = Framebuffer::create(W, H, DepthFormat::D24S8);
    CHECK(fb.ok());
    return std::move(fb).value();
}

/// The demos' standard setup: modelview and projection uniforms (identity) and colour.
void standardSetup(LegacyGL& gl) {
    gl.addUniform("modelview", UniformType::Mat4);
    gl.addUniform("projection", UniformType::Mat4);
    gl.addVertexAttribute("color", 3);
    gl.clearColor(vec4(1.0f));
    gl.clear(true, true);
}

/// Pixels of fb whose colour is exactly (r, g, b) in 0..255.
int countColor(const Framebuffer& fb, int r, int g, int b) {
    int n = 0;
    for (int y = 0; y < fb.height(); ++y)
        for (int x = 0; x < fb.width(); ++x) {
            const uint8_t* p = fb.color(x, y);
            n += p[0] == r && p[1] == g && p[2] == b;
        }
    return n;
}

bool isColor(const Framebuffer& fb, int x, int y, int r, int g, int b) {
    const uint8_t* p = fb.color(x, y);
    return p[0] == r && p[1] == g && p[2] == b;
}

/// A clip-space quad [x0, x1] x [y0, y1] at z = 0, counter-clockwise.
void quad(LegacyGL& gl, float x0, float y0, float x1, float y1) {
    gl.begin(LegacyGL::Mode::Quads);
    gl.vertex(x0, y0, 0.0f);
    gl.vertex(x1, y0, 0.0f);
    gl.vertex(x1, y1, 0.0f);
    gl.vertex(x0, y1, 0.0f);
    gl.end();
}

TEST(LegacyGL, QuadsBecomeTwoTrianglesWithCopiedAttributes) {
    Framebuffer fb = makeFb();
    LegacyGL gl(fb);
    standardSetup(gl);
    gl.begin(LegacyGL::Mode::Quads);
    const vec3 p[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    for (int i = 0; i < 4; ++i) {
        gl.color(float(i), 0.0f, 0.0f);  // tags each corner
        gl.vertex(p[i]);
        EXPECT_EQ(gl.pendingVertices(), i < 3 ? uint32_t(i + 1) : 6u);
    }
    gl.end();
    // (v0, v1, v2) and (v3, v0, v2).
    const int expected[6] = {0, 1, 2, 3, 0, 2};
    const std::span<const float> pos = gl.vertexData("vertex");
    const std::span<const float> col = gl.vertexData("color");
    ASSERT_EQ(pos.size(), 18u);
    ASSERT_EQ(col.size(), 18u);
    for (int k = 0; k < 6; ++k) {
        EXPECT_EQ(pos[size_t(3 * k)], p[expected[k]].x) << k;
        EXPECT_EQ(pos[size_t(3 * k + 1)], p[expected[k]].y) << k;
        EXPECT_EQ(col[size_t(3 * k)], float(expected[k])) << k;
    }
    // A second quad in the same batch continues the pattern; a trailing partial quad
    // (two vertices) is kept in the array but not drawn.
    gl.begin(LegacyGL::Mode::Quads);
    for (int q = 0; q < 2; ++q)
        for (int i = 0; i < 4; ++i) gl.vertex(p[i] + vec3(float(2 * q), 0.0f, 0.0f));
    gl.vertex(9, 9, 9);
    gl.vertex(8, 8, 8);
    EXPECT_EQ(gl.pendingVertices(), 14u);
    EXPECT_EQ(gl.vertexData("vertex")[3 * 10], 2.0f);  // copy of the second quad's v0
    gl.end();
    EXPECT_TRUE(gl.status().ok());
}

TEST(LegacyGL, QuadsKeepTheWindingSoBackFaceCullingKeepsBothHalves) {
    Framebuffer fb = makeFb();
    LegacyGL gl(fb);
    standardSetup(gl);
    gl.enable(LegacyGL::Cap::CullFace);  // back faces (clockwise) are dropped
    gl.color(1, 0, 0);
    quad(gl, -0.5f, -0.5f, 0.5f, 0.5f);  // counter-clockwise: both triangles front-facing
    EXPECT_EQ(countColor(fb, 255, 0, 0), 32 * 32);
    // The same corners clockwise: both halves are back faces.
    gl.clear(true, true);
    gl.begin(LegacyGL::Mode::Quads);
    gl.vertex(-0.5f, -0.5f, 0.0f);
    gl.vertex(-0.5f, 0.5f, 0.0f);
    gl.vertex(0.5f, 0.5f, 0.0f);
    gl.vertex(0.5f, -0.5f, 0.0f);
    gl.end();
    EXPECT_EQ(countColor(fb, 255, 0, 0), 0);
}

TEST(LegacyGL, UniformsAreCapturedAtBegin) {
    Framebuffer fb = makeFb();
    LegacyGL gl(fb);
    standardSetup(gl);
    mat4& modelview = gl.uniform("modelview").as<mat4>();
    modelview = translate(vec3(-0.5f, 0.0f, 0.0f));
    gl.color(0, 0, 1);
    gl.begin(LegacyGL::Mode::Quads);
    modelview = translate(vec3(0.5f, 0.0f, 0.0f));  // too late for this batch
    gl.vertex(-0.25f, -0.25f, 0.0f);
    gl.vertex(0.25f, -0.25f, 0.0f);
    gl.vertex(0.25f, 0.25f, 0.0f);
    gl.vertex(-0.25f, 0.25f, 0.0f);
    gl.end();
    // Drawn around clip x = -0.5, i.e. window x = 16.
    EXPECT_TRUE(isColor(fb, 16, 32, 0, 0, 255));
    EXPECT_TRUE(isColor(fb, 48, 32, 255, 255, 255));
    // The next batch sees the new value.
    gl.color(0, 1, 0);
    quad(gl, -0.25f, -0.25f, 0.25f, 0.25f);
    EXPECT_TRUE(isColor(fb, 48, 32, 0, 255, 0));
}

TEST(LegacyGL, PushPopWorksForAnyUniform) {
    Framebuffer fb = makeFb();
    LegacyGL gl(fb);
    Uniform& m = gl.addUniform("modelview", UniformType::Mat4);
    Uniform& f = gl.addUniform("znear", UniformType::Float);
    Uniform& v = gl.addUniform("tint", UniformType::Vec3);
    Uniform& i = gl.addUniform("use_material", UniformType::Int);
    // Initial values: identity matrices, zeros.
    EXPECT_EQ(m.as<mat4>(), mat4());
    EXPECT_EQ(f.as<float>(), 0.0f);
    EXPECT_EQ(v.as<vec3>().x, 0.0f);
    EXPECT_EQ(i.as<int>(), 0);
    EXPECT_EQ(gl.addUniform("m3", UniformType::Mat3).as<mat3>(), mat3());

    m.push();
    m.as<mat4>() = translate(vec3(1, 2, 3));
    m.push();
    m.as<mat4>() = scale(vec3(2.0f));
    EXPECT_EQ(m.stackDepth(), 2u);
    gl.popUniform("modelview");
    EXPECT_EQ(m.as<mat4>(), translate(vec3(1, 2, 3)));
    gl.popUniform("modelview");
    EXPECT_EQ(m.as<mat4>(), mat4());

    f.as<float>() = 1.0f;
    f.push();
    f.as<float>() = 50.0f;
    i.push();
    i.as<int>() = 1;
    gl.popUniform("znear");
    gl.popUniform("use_material");
    EXPECT_EQ(f.as<float>(), 1.0f);
    EXPECT_EQ(i.as<int>(), 0);
    EXPECT_TRUE(gl.status().ok());

    // Underflow is recorded, the value stays.
    gl.popUniform("znear");
    EXPECT_FALSE(gl.status().ok());
    EXPECT_EQ(f.as<float>(), 1.0f);
}

TEST(LegacyGL, UniformArraysReachTheShader) {
    Framebuffer fb = makeFb();
    LegacyGL gl(fb);
    std::vector<UniformValue>& a = gl.addUniformArray("weights", UniformType::Float, 3);
    ASSERT_EQ(a.size(), 3u);
    a[1] = 0.5f;
    const UniformBlock b = gl.snapshot();
    ASSERT_EQ(b.array("weights").size(), 3u);
    EXPECT_EQ(std::get<float>(b.array("weights")[1]), 0.5f);
    EXPECT_TRUE(b.array("missing").empty());
}

/// Draws `n` thin vertical bars (clip x from -1 in steps of 0.25) in the current colour.
void bars(LegacyGL& gl, int n) {
    for (int k = 0; k < n; ++k) {
        const float x = -1.0f + 0.25f * float(k);
        quad(gl, x, -1.0f, x + 0.125f, 1.0f);
    }
}

TEST(LegacyGL, DisplayListStaysStaleUntilInvalidated) {
    Framebuffer fb = makeFb();
    LegacyGL gl(fb);
    standardSetup(gl);
    DisplistWrapper list = gl.displistWrapper("bars");
    int count = 2;
    auto drawFunc = [&] {
        gl.color(0, 0, 0);
        bars(gl, count);
    };
    // First draw records and draws (compile and execute).
    EXPECT_FALSE(list.isValid());
    list.draw(drawFunc);
    EXPECT_TRUE(list.isValid());
    const int bar = 4 * 64;  // 0.125 clip units = 4 px wide, full height
    EXPECT_EQ(countColor(fb, 0, 0, 0), 2 * bar);
    EXPECT_EQ(gl.listSize("bars"), std::make_pair(std::size_t(2), std::size_t(12)));

    // More geometry, but the list replays what it recorded.
    count = 5;
    gl.clear(true, true);
    list.draw(drawFunc);
    EXPECT_EQ(countColor(fb, 0, 0, 0), 2 * bar);

    // Invalidate: the next draw records again.
    list.invalidate();
    gl.clear(true, true);
    list.draw(drawFunc);
    EXPECT_EQ(countColor(fb, 0, 0, 0), 5 * bar);
    gl.clear(true, true);
    list.draw(drawFunc);
    EXPECT_EQ(countColor(fb, 0, 0, 0), 5 * bar);
    EXPECT_TRUE(gl.status().ok());
}

TEST(LegacyGL, DisplayListsRecordVertexDataNotUniformChanges) {
    Framebuffer fb = makeFb();
    LegacyGL gl(fb);
    standardSetup(gl);
    mat4& modelview = gl.uniform("modelview").as<mat4>();
    // While recording, the second batch is moved right by a uniform change: it is drawn
    // there now (compile and execute) ...
    gl.newList("two");
    gl.color(1, 0, 0);
    quad(gl, -0.75f, -0.25f, -0.25f, 0.25f);
    modelview = translate(vec3(1.0f, 0.0f, 0.0f));
    gl.color(0, 0, 1);
    quad(gl, -0.75f, -0.25f, -0.25f, 0.25f);
    gl.endList();
    EXPECT_TRUE(isColor(fb, 48, 32, 0, 0, 255));

    // ... but a replay uses the uniforms current at callList for every batch.
    modelview = mat4();
    gl.clear(true, true);
    EXPECT_TRUE(gl.callList("two"));
    EXPECT_TRUE(isColor(fb, 48, 32, 255, 255, 255));
    EXPECT_TRUE(isColor(fb, 16, 32, 0, 0, 255));  // blue drawn last, over red
    EXPECT_FALSE(gl.callList("missing"));
    EXPECT_TRUE(gl.status().ok());
}

TEST(LegacyGL, NewListReplacesAnOldListOfTheSameName) {
    Framebuffer fb = makeFb();
    LegacyGL gl(fb);
    standardSetup(gl);
    gl.newList("l");
    bars(gl, 3);
    gl.endList();
    gl.newList("l");
    bars(gl, 1);
    gl.endList();
    EXPECT_EQ(gl.listSize("l").first, 1u);
    gl.endList();  // not recording
    EXPECT_FALSE(gl.status().ok());
}

TEST(LegacyGL, AutoNormalWritesFlatNormalsForTriangleDraws) {
    Framebuffer fb = makeFb();
    LegacyGL gl(fb);
    standardSetup(gl);
    gl.addVertexAttribute("normal", 3);
    gl.enable(LegacyGL::Cap::AutoNormal);
    gl.normal(7, 7, 7);  // overwritten
    gl.begin(LegacyGL::Mode::Triangles);
    gl.vertex(0, 0, 0);
    gl.vertex(0, 0, 2);  // (v1 - v0) x (v2 - v0) = (0,0,2) x (2,0,0) = (0, 4, 0)
    gl.vertex(2, 0, 0);
    gl.vertex(0, 0, 0);  // second triangle, counter-clockwise in xy: +z
    gl.vertex(1, 0, 0);
    gl.vertex(0, 1, 0);
    gl.end();
    const std::span<const float> n = gl.vertexData("normal");
    ASSERT_EQ(n.size(), 18u);
    for (int k = 0; k < 3; ++k) {
        EXPECT_FLOAT_EQ(n[size_t(3 * k + 1)], 1.0f);
        EXPECT_FLOAT_EQ(n[size_t(3 * k)], 0.0f);
        EXPECT_FLOAT_EQ(n[size_t(9 + 3 * k + 2)], 1.0f);
    }
    // QUADS too (after the emulation): a quad in the xy plane gets +z everywhere.
    gl.begin(LegacyGL::Mode::Quads);
    gl.vertex(0, 0, 0);
    gl.vertex(1, 0, 0);
    gl.vertex(1, 1, 0);
    gl.vertex(0, 1, 0);
    gl.end();
    for (int k = 0; k < 6; ++k) EXPECT_FLOAT_EQ(gl.vertexData("normal")[size_t(3 * k + 2)], 1.0f);
    // Not for other modes, nor when disabled.
    gl.begin(LegacyGL::Mode::TriangleFan);
    gl.vertex(0, 0, 0);
    gl.vertex(1, 0, 0);
    gl.vertex(0, 1, 0);
    gl.end();
    EXPECT_FLOAT_EQ(gl.vertexData("normal")[2], 7.0f);
    gl.disable(LegacyGL::Cap::AutoNormal);
    gl.begin(LegacyGL::Mode::Triangles);
    gl.vertex(0, 0, 0);
    gl.vertex(1, 0, 0);
    gl.vertex(0, 1, 0);
    gl.end();
    EXPECT_FLOAT_EQ(gl.vertexData("normal")[0], 7.0f);
    // A degenerate triangle gets the zero vector, not NaN.
    gl.enable(LegacyGL::Cap::AutoNormal);
    gl.begin(LegacyGL::Mode::Triangles);
    for (int k = 0; k < 3; ++k) gl.vertex(1, 1, 1);
    gl.end();
    EXPECT_EQ(gl.vertexData("normal")[0], 0.0f);
    EXPECT_TRUE(gl.status().ok());
}

TEST(LegacyGL, VertexSnapshotsCurrentValuesAcrossBatches) {
    Framebuffer fb = makeFb();
    LegacyGL gl(fb);
    standardSetup(gl);
    gl.color(0.25f, 0.5f, 0.75f);
    gl.begin(LegacyGL::Mode::Points);
    gl.vertex(0, 0, 0);
    gl.color(1, 0, 0);
    gl.vertex(0, 0, 0);
    gl.end();
    // The current value persists into the next batch.
    gl.begin(LegacyGL::Mode::Points);
    gl.vertex(0, 0, 0);
    gl.end();
    EXPECT_EQ(gl.vertexData("color")[0], 1.0f);
    EXPECT_EQ(gl.currentAttribute("color").x, 1.0f);
}

TEST(LegacyGL, PointsAreFivePixelsAsTheDemosWrite) {
    Framebuffer fb = makeFb();
    LegacyGL gl(fb);
    standardSetup(gl);
    gl.color(0, 0, 0);
    gl.begin(LegacyGL::Mode::Points);
    gl.vertex(0.01f, 0.01f, 0.0f);
    gl.end();
    EXPECT_EQ(countColor(fb, 0, 0, 0), 25);
}

TEST(LegacyGL, AttributesExistOnlyWhenRegistered) {
    Framebuffer fb = makeFb();
    LegacyGL gl(fb);
    gl.addUniform("modelview", UniformType::Mat4);
    gl.addUniform("projection", UniformType::Mat4);
    EXPECT_FALSE(gl.hasAttribute("color"));
    gl.color(1, 0, 0);  // like calling legacygl.color when it was never added
    EXPECT_FALSE(gl.status().ok());
    gl.clearError();
    gl.clearColor(vec4(1.0f));
    gl.clear(true, false);
    // Without a colour attribute the shader reads (0, 0, 0, 1).
    quad(gl, -1, -1, 1, 1);
    EXPECT_EQ(countColor(fb, 0, 0, 0), W * H);
    EXPECT_TRUE(gl.status().ok());
}

TEST(LegacyGL, MisuseIsRecordedNotFatal) {
    Framebuffer fb = makeFb();
    LegacyGL gl(fb);
    gl.end();
    EXPECT_FALSE(gl.status().ok());
    EXPECT_NE(gl.status().error().message.find("end() without begin()"), std::string::npos);
    gl.clearError();
    gl.vertex(0, 0, 0);
    EXPECT_FALSE(gl.status().ok());
    gl.clearError();
    gl.begin(LegacyGL::Mode::Lines);
    gl.begin(LegacyGL::Mode::Lines);
    EXPECT_FALSE(gl.status().ok());
    gl.end();
}

TEST(LegacyGL, RawStateSwitches) {
    Framebuffer fb = makeFb();
    LegacyGL gl(fb);
    gl.enable(LegacyGL::Cap::DepthTest);
    gl.enable(LegacyGL::Cap::PolygonOffsetFill);
    gl.polygonOffset(1, 1);
    gl.enable(LegacyGL::Cap::Blend);
    gl.blendFunc(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha);
    gl.lineWidth(5);
    EXPECT_TRUE(gl.state().depthTest);
    EXPECT_TRUE(gl.state().polygonOffset.fill);
    EXPECT_FALSE(gl.state().polygonOffset.line);
    EXPECT_EQ(gl.state().polygonOffset.factor, 1.0f);
    EXPECT_TRUE(gl.state().blend.enabled);
    EXPECT_EQ(gl.state().blend.dstRgb, BlendFactor::OneMinusSrcAlpha);
    EXPECT_EQ(gl.state().lineWidth, 5.0f);
    EXPECT_TRUE(gl.isEnabled(LegacyGL::Cap::DepthTest));
    EXPECT_FALSE(gl.isEnabled(LegacyGL::Cap::AutoNormal));
    EXPECT_EQ(gl.state().viewport.width, W);
}

}  // namespace
}  // namespace sgl
