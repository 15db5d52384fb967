// SPDX-License-Identifier: MIT
// The GL C API of softgl through its entry points: error semantics (table-driven: the right
// error, and the offending call leaves state unchanged), the first-error rule, calls without
// a current context, and the matrix calls against math/transform.h.
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <array>
#include <functional>
#include <vector>

#include "math/transform.h"

namespace {

constexpr int W = 16, H = 12;

class GlApi : public ::testing::Test {
  protected:
    void SetUp() override {
        ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
        ASSERT_NE(ctx_, nullptr);
        ASSERT_TRUE(OSMesaMakeCurrent(ctx_, pixels_.data(), GL_UNSIGNED_BYTE, W, H));
        ASSERT_EQ(OSMesaGetCurrentContext(), ctx_);
    }
    void TearDown() override { OSMesaDestroyContext(ctx_); }

    OSMesaContext ctx_ = nullptr;
    std::vector<unsigned char> pixels_ = std::vector<unsigned char>(W * H * 4, 0);
};

/// The state an invalid call must not change.
struct Snapshot {
    std::array<GLint, 4> viewport{};
    GLint matrixMode = 0, depthFunc = 0, shadeModel = 0, mvDepth = 0, projDepth = 0;
    std::array<GLfloat, 16> modelview{}, projection{};
    GLfloat lineWidth = 0, pointSize = 0;
    std::array<GLboolean, 3> enabled{};
    bool operator==(const Snapshot&) const = default;

    static Snapshot take() {
        Snapshot s;
        glGetIntegerv(GL_VIEWPORT, s.viewport.data());
        glGetIntegerv(GL_MATRIX_MODE, &s.matrixMode);
        glGetIntegerv(GL_DEPTH_FUNC, &s.depthFunc);
        glGetIntegerv(GL_SHADE_MODEL, &s.shadeModel);
        glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &s.mvDepth);
        glGetIntegerv(GL_PROJECTION_STACK_DEPTH, &s.projDepth);
        glGetFloatv(GL_MODELVIEW_MATRIX, s.modelview.data());
        glGetFloatv(GL_PROJECTION_MATRIX, s.projection.data());
        glGetFloatv(GL_LINE_WIDTH, &s.lineWidth);
        glGetFloatv(GL_POINT_SIZE, &s.pointSize);
        s.enabled = {glIsEnabled(GL_DEPTH_TEST), glIsEnabled(GL_CULL_FACE), glIsEnabled(GL_BLEND)};
        return s;
    }
};

struct ErrorCase {
    const char* name;
    std::function<void()> setup;  ///< valid calls before the snapshot
    std::function<void()> call;   ///< the invalid call (wrapped in glBegin/glEnd if needed)
    GLenum expected;
};

void inBeginEnd(const std::function<void()>& f) {
    glBegin(GL_TRIANGLES);
    f();
    glEnd();
}

const std::vector<ErrorCase>& errorCases() {
    static const std::vector<ErrorCase> cases = {
        {"EnableBadCap", {}, [] { glEnable(0x1234); }, GL_INVALID_ENUM},
        {"IsEnabledBadCap", {}, [] { (void)glIsEnabled(GL_FLOAT); }, GL_INVALID_ENUM},
        {"DepthFuncBad", {}, [] { glDepthFunc(GL_FLOAT); }, GL_INVALID_ENUM},
        {"MatrixModeBad", {}, [] { glMatrixMode(GL_LINE); }, GL_INVALID_ENUM},
        {"BeginBadMode", {}, [] { glBegin(GL_POLYGON + 1); }, GL_INVALID_ENUM},
        {"ShadeModelBad", {}, [] { glShadeModel(GL_LINE); }, GL_INVALID_ENUM},
        {"PolygonModeBadMode", {}, [] { glPolygonMode(GL_FRONT, GL_FRONT); }, GL_INVALID_ENUM},
        {"PolygonModeBadFace", {}, [] { glPolygonMode(GL_LINE, GL_LINE); }, GL_INVALID_ENUM},
        {"BlendFuncSaturateAsDst",
         {},
         [] { glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE); },
         GL_INVALID_ENUM},
        {"CullFaceBad", {}, [] { glCullFace(GL_CCW); }, GL_INVALID_ENUM},
        {"FrontFaceBad", {}, [] { glFrontFace(GL_BACK); }, GL_INVALID_ENUM},
        {"GetIntegervBad",
         {},
         [] {
             GLint v[16];
             glGetIntegerv(0x7777, v);
         },
         GL_INVALID_ENUM},
        {"GetStringBad", {}, [] { EXPECT_EQ(glGetString(GL_FLOAT), nullptr); }, GL_INVALID_ENUM},
        {"ViewportNegativeWidth", {}, [] { glViewport(0, 0, -1, 4); }, GL_INVALID_VALUE},
        {"ViewportNegativeHeight", {}, [] { glViewport(1, 1, 4, -3); }, GL_INVALID_VALUE},
        {"ScissorNegative", {}, [] { glScissor(0, 0, -2, 2); }, GL_INVALID_VALUE},
        {"LineWidthZero", {}, [] { glLineWidth(0.0f); }, GL_INVALID_VALUE},
        {"LineWidthNegative", {}, [] { glLineWidth(-2.0f); }, GL_INVALID_VALUE},
        {"PointSizeZero", {}, [] { glPointSize(0.0f); }, GL_INVALID_VALUE},
        {"FrustumZeroNear", {}, [] { glFrustum(-1, 1, -1, 1, 0, 10); }, GL_INVALID_VALUE},
        {"FrustumEqualLeftRight", {}, [] { glFrustum(1, 1, -1, 1, 1, 10); }, GL_INVALID_VALUE},
        {"OrthoEqualNearFar", {}, [] { glOrtho(-1, 1, -1, 1, 2, 2); }, GL_INVALID_VALUE},
        {"ClearBadBits", {}, [] { glClear(0x1); }, GL_INVALID_VALUE},
        {"EndWithoutBegin", {}, [] { glEnd(); }, GL_INVALID_OPERATION},
        {"ViewportInsideBegin",
         {},
         [] { inBeginEnd([] { glViewport(0, 0, 2, 2); }); },
         GL_INVALID_OPERATION},
        {"MatrixModeInsideBegin",
         {},
         [] { inBeginEnd([] { glMatrixMode(GL_PROJECTION); }); },
         GL_INVALID_OPERATION},
        {"TranslateInsideBegin",
         {},
         [] { inBeginEnd([] { glTranslatef(1, 2, 3); }); },
         GL_INVALID_OPERATION},
        {"PushMatrixInsideBegin",
         {},
         [] { inBeginEnd([] { glPushMatrix(); }); },
         GL_INVALID_OPERATION},
        {"EnableInsideBegin",
         {},
         [] { inBeginEnd([] { glEnable(GL_DEPTH_TEST); }); },
         GL_INVALID_OPERATION},
        {"LineWidthInsideBegin",
         {},
         [] { inBeginEnd([] { glLineWidth(3.0f); }); },
         GL_INVALID_OPERATION},
        {"BeginInsideBegin",
         {},
         [] { inBeginEnd([] { glBegin(GL_POINTS); }); },
         GL_INVALID_OPERATION},
        {"ModelviewOverflow",
         [] {
             glTranslatef(1, 2, 3);
             for (int i = 1; i < 32; ++i) glPushMatrix();  // depth 32: full
         },
         [] { glPushMatrix(); }, GL_STACK_OVERFLOW},
        {"ProjectionOverflow",
         [] {
             glMatrixMode(GL_PROJECTION);
             for (int i = 1; i < 4; ++i) glPushMatrix();
         },
         [] { glPushMatrix(); }, GL_STACK_OVERFLOW},
        {"ModelviewUnderflow", [] { glTranslatef(4, 5, 6); }, [] { glPopMatrix(); },
         GL_STACK_UNDERFLOW},
        {"TextureUnderflow", [] { glMatrixMode(GL_TEXTURE); }, [] { glPopMatrix(); },
         GL_STACK_UNDERFLOW},
    };
    return cases;
}

class GlError : public GlApi, public ::testing::WithParamInterface<size_t> {};

TEST_P(GlError, RecordsErrorAndLeavesStateUnchanged) {
    const ErrorCase& c = errorCases()[GetParam()];
    if (c.setup) c.setup();
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << "setup of " << c.name;
    const Snapshot before = Snapshot::take();
    c.call();
    EXPECT_EQ(glGetError(), c.expected) << c.name;
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << c.name << ": flag cleared by glGetError";
    EXPECT_TRUE(Snapshot::take() == before) << c.name << " changed state";
}

INSTANTIATE_TEST_SUITE_P(Table, GlError, ::testing::Range(size_t(0), errorCases().size()),
                         [](const auto& p) { return std::string(errorCases()[p.param].name); });

TEST_F(GlApi, FirstErrorIsKeptUntilGetError) {
    glEnable(0x1234);          // INVALID_ENUM
    glViewport(0, 0, -1, -1);  // INVALID_VALUE, not recorded
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlApi, InitialStateAndStrings) {
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);  // the first MakeCurrent sizes the viewport
    EXPECT_EQ(vp[0], 0);
    EXPECT_EQ(vp[1], 0);
    EXPECT_EQ(vp[2], W);
    EXPECT_EQ(vp[3], H);
    GLint v = 0;
    glGetIntegerv(GL_MATRIX_MODE, &v);
    EXPECT_EQ(v, GL_MODELVIEW);
    glGetIntegerv(GL_DEPTH_BITS, &v);
    EXPECT_EQ(v, 24);
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &v);
    EXPECT_EQ(v, 1);
    EXPECT_STREQ(reinterpret_cast<const char*>(glGetString(GL_VENDOR)), "softgl");
    EXPECT_STREQ(reinterpret_cast<const char*>(glGetString(GL_VERSION)), "1.5 softgl");
    EXPECT_NE(glGetString(GL_RENDERER), nullptr);
    EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
    glEnable(GL_DEPTH_TEST);
    EXPECT_TRUE(glIsEnabled(GL_DEPTH_TEST));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlApi, DepthBitsFollowCreateContextExt) {
    for (auto [bits, expected] : {std::pair{16, 16}, {24, 24}, {32, 32}, {0, 0}}) {
        OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, bits, 0, 0, nullptr);
        ASSERT_NE(c, nullptr);
        std::vector<unsigned char> buf(4 * 4 * 4);
        ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 4, 4));
        GLint v = -1;
        glGetIntegerv(GL_DEPTH_BITS, &v);
        EXPECT_EQ(v, expected) << bits;
        OSMesaDestroyContext(c);
    }
    EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
}

TEST_F(GlApi, NoCurrentContextIsANoOp) {
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
    glViewport(0, 0, -1, -1);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glEnd();
    glClear(GL_COLOR_BUFFER_BIT);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(glGetString(GL_VENDOR), nullptr);
    EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
}

sgl::mat4 get(GLenum pname) {
    GLfloat m[16];
    glGetFloatv(pname, m);
    return sgl::mat4::fromColumnMajor(m);
}

TEST_F(GlApi, MatrixCallsMatchTransformH) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 2, -0.5, 1.5, 1, 30);
    EXPECT_EQ(get(GL_PROJECTION_MATRIX), sgl::frustum(-1, 2, -0.5f, 1.5f, 1, 30));
    glLoadIdentity();
    glOrtho(-3, 1, -2, 2, -1, 5);
    EXPECT_EQ(get(GL_PROJECTION_MATRIX), sgl::ortho(-3, 1, -2, 2, -1, 5));

    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(1, 2, 3);
    glRotatef(30, 0, 1, 1);
    glScaled(2, 3, 4);
    const sgl::mat4 expected =
        sgl::translate({1, 2, 3}) * sgl::rotateDegrees(30, {0, 1, 1}) * sgl::scale({2, 3, 4});
    EXPECT_EQ(get(GL_MODELVIEW_MATRIX), expected);
    EXPECT_EQ(get(GL_PROJECTION_MATRIX), sgl::ortho(-3, 1, -2, 2, -1, 5));  // untouched

    // glLoadMatrix/glMultMatrix take column-major arrays; mult post-multiplies.
    const GLdouble m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1};
    glLoadIdentity();
    glMultMatrixd(m);
    glRotatef(90, 0, 0, 1);
    EXPECT_EQ(get(GL_MODELVIEW_MATRIX),
              sgl::translate({5, 6, 7}) * sgl::rotateDegrees(90, {0, 0, 1}));
    GLfloat mf[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, mf);
    glLoadIdentity();
    glLoadMatrixf(mf);
    EXPECT_EQ(get(GL_MODELVIEW_MATRIX),
              sgl::translate({5, 6, 7}) * sgl::rotateDegrees(90, {0, 0, 1}));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlApi, PushPopRestoresPerStack) {
    glTranslatef(1, 0, 0);
    glPushMatrix();
    glScalef(2, 2, 2);
    GLint depth = 0;
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 2);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glPopMatrix();
    EXPECT_EQ(get(GL_PROJECTION_MATRIX), sgl::mat4());
    glMatrixMode(GL_MODELVIEW);
    glPopMatrix();
    EXPECT_EQ(get(GL_MODELVIEW_MATRIX), sgl::translate({1, 0, 0}));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlApi, ClearWritesTheCallersBuffer) {
    glClearColor(1.0f, 0.5f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    // A fast clear: it reaches the buffer at the next draw or, as here, at glFinish.
    glFinish();
    EXPECT_EQ(pixels_[0], 255);
    EXPECT_EQ(pixels_[1], 128);
    EXPECT_EQ(pixels_[2], 0);
    EXPECT_EQ(pixels_[3], 255);
    EXPECT_EQ(pixels_[W * H * 4 - 3], 128);
}

// glClear is deferred (a fast clear); whatever reads or writes pixels next sees it applied:
// glReadPixels, the next draw (which clears each tile before its primitives), or the context
// being released.
TEST_F(GlApi, DeferredClearIsAppliedBeforeAnyReadOrDraw) {
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    GLubyte px[4] = {0, 0, 0, 0};
    glReadPixels(W - 1, H - 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_EQ(std::vector<int>(px, px + 4), (std::vector<int>{0, 255, 0, 255}));
    EXPECT_EQ(pixels_[1], 255);  // glReadPixels applied it to the whole buffer

    // A draw: a red point at pixel (0, 0) on a blue clear; every other pixel is blue.
    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glColor3f(1, 0, 0);
    glBegin(GL_POINTS);
    glVertex2f(0.5f, 0.5f);
    glEnd();
    EXPECT_EQ(pixels_[0], 255);
    EXPECT_EQ(pixels_[2], 0);
    for (size_t i = 4; i < pixels_.size(); i += 4) {
        ASSERT_EQ(pixels_[i], 0) << i / 4;
        ASSERT_EQ(pixels_[i + 2], 255) << i / 4;
    }

    // Released with a clear pending: it reaches the buffer (Mesa flushes there too).
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ASSERT_TRUE(OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0));
    for (unsigned char b : pixels_) ASSERT_EQ(b, 255);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx_, pixels_.data(), GL_UNSIGNED_BYTE, W, H));
}

TEST_F(GlApi, FlatPolygonTakesFirstVertexColourAndTrianglesTheLast) {
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, W, 0, H, -1, 1);
    glShadeModel(GL_FLAT);
    glBegin(GL_POLYGON);
    glColor3f(1, 0, 0);
    glVertex2i(0, 0);
    glColor3f(0, 1, 0);
    glVertex2i(8, 0);
    glColor3f(0, 0, 1);
    glVertex2i(8, H);
    glColor3f(1, 1, 1);
    glVertex2i(0, H);
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2i(8, 0);
    glColor3f(0, 1, 0);
    glVertex2i(W, 0);
    glColor3f(0, 0, 1);
    glVertex2i(W, H);
    glEnd();
    auto px = [&](int x, int y) { return &pixels_[size_t(y * W + x) * 4]; };
    EXPECT_EQ(px(2, 5)[0], 255);  // polygon: first vertex red
    EXPECT_EQ(px(2, 5)[1], 0);
    EXPECT_EQ(px(14, 2)[2], 255);  // triangle: last vertex blue
    EXPECT_EQ(px(14, 2)[0], 0);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
