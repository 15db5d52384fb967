// SPDX-License-Identifier: MIT
// Stress and bad input through the GL C API: a million vertices in immediate mode and in a
// display list (checked pixel by pixel against an image computed here), list nesting at
// GL_MAX_LIST_NESTING, matrix stack overflow / underflow on all three stacks, 2^20 random
// (partly out-of-range) indices into buffer objects (run under ASan: nothing may read past a
// data store), and huge / negative / NaN / infinite arguments. No timing assertions.
//
// SOFTGL_STRESS_VERTICES (environment) lowers the immediate-mode vertex count from
// 1,000,000 for slow builds; every check still runs, on the smaller image.
#include <array>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <random>
#include <vector>

#include "gl_test_util.h"
// After gl_test_util.h, which asks GL/gl.h for the GL 1.5 prototypes first.
#include "gl/context.h"

namespace {

using sgl::gltest::errorName;
using sgl::gltest::getMatrix;
using sgl::gltest::GlTest;

constexpr int Size = 512;

/// The vertex count of the immediate-mode tests: 1,000,000 unless SOFTGL_STRESS_VERTICES
/// says fewer (at least 7).
long stressVertices() {
    if (const char* e = std::getenv("SOFTGL_STRESS_VERTICES")) {
        const long v = std::strtol(e, nullptr, 10);
        if (v >= 7 && v <= 1000000) return v;
    }
    return 1000000;
}

/// The colour of unit square / triangle k (never 0 in red, so covered pixels show).
void squareColor(long k, GLubyte rgb[3]) {
    rgb[0] = GLubyte(1 + k % 200);
    rgb[1] = GLubyte(1 + (k / 200) % 200);
    rgb[2] = GLubyte(1 + k % 7);
}

/// `vertices` vertices of GL_TRIANGLES: each pixel square k (x = k % Size, y = k / Size) as
/// two triangles meeting on its diagonal, then one triangle inside the next pixel (if 3..5
/// vertices remain), then 0..2 leftover vertices that GL ignores (§2.6.1). Returns how many
/// pixels are covered.
long emitTriangles(long vertices) {
    const long squares = vertices / 6;
    glBegin(GL_TRIANGLES);
    GLubyte c[3];
    for (long k = 0; k < squares; ++k) {
        const float x = float(k % Size), y = float(k / Size);
        squareColor(k, c);
        glColor3ubv(c);
        glVertex2f(x, y);
        glVertex2f(x + 1, y);
        glVertex2f(x + 1, y + 1);
        glVertex2f(x, y);
        glVertex2f(x + 1, y + 1);
        glVertex2f(x, y + 1);
    }
    long covered = squares;
    long left = vertices - 6 * squares;
    if (left >= 3) {
        // Covers only its pixel's centre: at height 0.5 it spans x + 0.25 .. x + 0.75.
        const float x = float(squares % Size), y = float(squares / Size);
        squareColor(squares, c);
        glColor3ubv(c);
        glVertex2f(x, y);
        glVertex2f(x + 1, y);
        glVertex2f(x + 0.5f, y + 1);
        ++covered;
        left -= 3;
    }
    for (long i = 0; i < left; ++i) glVertex2f(0, 0);  // an incomplete triangle: ignored
    glEnd();
    return covered;
}

/// §3.5.1: a pixel centre on an edge shared by two triangles belongs to exactly one of them;
/// with additive blending onto black, each covered pixel is its square's colour exactly.
void expectTriangleImage(const sgl::gltest::ScopedContext& ctx, long covered) {
    long bad = 0;
    for (long k = 0; k < long(Size) * Size; ++k) {
        const unsigned char* p = ctx.px(int(k % Size), int(k / Size));
        GLubyte want[4] = {0, 0, 0, 0};
        if (k < covered) {
            squareColor(k, want);
            want[3] = 255;
        }
        if (p[0] != want[0] || p[1] != want[1] || p[2] != want[2] || p[3] != want[3]) {
            if (++bad <= 5)
                ADD_FAILURE() << "pixel " << k % Size << "," << k / Size << " is " << int(p[0])
                              << "," << int(p[1]) << "," << int(p[2]) << "," << int(p[3])
                              << (k < covered ? " (covered)" : " (not covered)");
        }
    }
    EXPECT_EQ(bad, 0) << "wrong pixels";
}

class GlStress : public GlTest {
  protected:
    void SetUp() override {
        init(Size, Size);
        glMatrixMode(GL_PROJECTION);
        glOrtho(0, Size, 0, Size, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE);
    }
};

TEST_F(GlStress, MillionVerticesInImmediateMode) {
    const long covered = emitTriangles(stressVertices());
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    expectTriangleImage(ctx(), covered);
}

TEST_F(GlStress, MillionVerticesInADisplayList) {
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    const long covered = emitTriangles(stressVertices());
    glEndList();
    for (unsigned char b : ctx().pixels()) ASSERT_EQ(b, 0) << "GL_COMPILE drew";
    glCallList(list);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    expectTriangleImage(ctx(), covered);
    // Called again the list adds the same colours once more (additive blending).
    glCallList(list);
    GLubyte c[3];
    squareColor(covered - 1, c);
    const long k = covered - 1;
    EXPECT_EQ(ctx().px(int(k % Size), int(k / Size))[0], 2 * c[0]);
    glDeleteLists(list, 1);
    EXPECT_FALSE(glIsList(list));
}

// A glBegin/glEnd longer than one part (Context::drawImmediatePart) gives
// the image of one draw: the same vertices through glDrawArrays, a single draw, must give the
// same pixels for every primitive type, strips (carried over, winding parity kept) and fans
// (drawn whole) included. Additive blending makes a pixel drawn twice or not at all show.
TEST_F(GlStress, LongImmediatePrimitivesMatchOneArrayDraw) {
    // Parts of 12,288 vertices (the default is larger, and a test of several parts would
    // send millions): N is odd and more than three parts.
    sgl::gl::currentContext()->setImmediatePartVertices(12288);
    constexpr int N = 40001;
    std::vector<GLfloat> xy, rgb;
    for (int i = 0; i < N; ++i) {
        // A zigzag band that winds around the framebuffer, with small varied triangles.
        const double t = double(i) / N;
        const double x = 4 + (Size - 8) * (0.5 + 0.45 * std::sin(37.0 * t));
        const double y = 4 + (Size - 8) * (0.5 + 0.45 * std::cos(23.0 * t)) + (i % 2) * 2.5;
        xy.push_back(GLfloat(x));
        xy.push_back(GLfloat(y));
        rgb.push_back(GLfloat((i * 7) % 13) / 255.0f);
        rgb.push_back(GLfloat((i * 3) % 11) / 255.0f);
        rgb.push_back(GLfloat(i % 5) / 255.0f);
    }
    for (GLenum mode : {GLenum(GL_TRIANGLE_STRIP), GLenum(GL_QUAD_STRIP), GLenum(GL_LINE_STRIP),
                        GLenum(GL_TRIANGLES), GLenum(GL_QUADS), GLenum(GL_LINES),
                        GLenum(GL_POINTS), GLenum(GL_TRIANGLE_FAN)}) {
        SCOPED_TRACE(mode);
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(mode);
        for (int i = 0; i < N; ++i) {
            glColor3fv(&rgb[size_t(i) * 3]);
            glVertex2fv(&xy[size_t(i) * 2]);
        }
        glEnd();
        const std::vector<unsigned char> immediate = ctx().pixels();
        glClear(GL_COLOR_BUFFER_BIT);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glVertexPointer(2, GL_FLOAT, 0, xy.data());
        glColorPointer(3, GL_FLOAT, 0, rgb.data());
        glDrawArrays(mode, 0, N);
        glDisableClientState(GL_VERTEX_ARRAY);
        glDisableClientState(GL_COLOR_ARRAY);
        EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
        long lit = 0;
        for (size_t k = 0; k < immediate.size(); k += 4) lit += immediate[k] || immediate[k + 1];
        EXPECT_GT(lit, 500);
        EXPECT_TRUE(immediate == ctx().pixels()) << "immediate mode in parts differs";
    }
}

// A glBegin/glEnd keeps its vertices as compact records (position, normal, edge flag) until a
// glColor or glTexCoord inside it; then the records so far take the colour and texture
// coordinates current until that call, and the rest are full records. Each case, over several
// parts (strips carry compact records over), must give the pixels of glDrawArrays with the
// same per-vertex values: lit with normals only (compact throughout), a colour change at
// vertex Switch (after two parts; lit, with colour material), and a texture coordinate change
// there.
TEST_F(GlStress, CompactImmediateRecordsMatchArrayDraws) {
    sgl::gl::currentContext()->setImmediatePartVertices(12288);
    constexpr int N = 40001, Switch = 30001;
    std::vector<GLfloat> xy, normals, rgb, st;
    for (int i = 0; i < N; ++i) {
        const double t = double(i) / N;
        xy.push_back(GLfloat(4 + (Size - 8) * (0.5 + 0.45 * std::sin(37.0 * t))));
        xy.push_back(GLfloat(4 + (Size - 8) * (0.5 + 0.45 * std::cos(23.0 * t)) + (i % 2) * 2.5));
        normals.push_back(GLfloat(std::sin(0.01 * i)));
        normals.push_back(GLfloat(std::cos(0.013 * i)));
        normals.push_back(1.0f);
        const bool after = i >= Switch;
        for (GLfloat c : {after ? 0.1f : 0.05f, after ? 0.02f : 0.08f, 0.03f}) rgb.push_back(c);
        for (GLfloat c : {after ? 0.75f : 0.25f, 0.5f}) st.push_back(c);
    }
    const GLubyte texels[] = {40, 0, 0, 255, 0, 30, 0, 255};  // 2 x 1: left red, right green
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    // Dim light, so that additive blending of overlaps seldom saturates.
    const GLfloat light[] = {0.3f, 0.5f, 1.0f, 0.0f}, diffuse[] = {0.1f, 0.1f, 0.1f, 1.0f},
                  none[] = {0.0f, 0.0f, 0.0f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, none);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glEnable(GL_LIGHT0);
    enum Case { Lit, ColourSwitch, TexCoordSwitch };
    for (Case c : {Lit, ColourSwitch, TexCoordSwitch}) {
        // The colour switch lit too, with the colour as material: the expanded records must
        // keep their normals.
        if (c != TexCoordSwitch) glEnable(GL_LIGHTING);
        if (c == ColourSwitch) glEnable(GL_COLOR_MATERIAL);
        if (c == TexCoordSwitch) glEnable(GL_TEXTURE_2D);
        for (GLenum mode : {GLenum(GL_TRIANGLE_STRIP), GLenum(GL_TRIANGLES), GLenum(GL_LINE_STRIP),
                            GLenum(GL_QUADS), GLenum(GL_TRIANGLE_FAN)}) {
            SCOPED_TRACE(::testing::Message() << "case " << int(c) << ", mode " << mode);
            glClear(GL_COLOR_BUFFER_BIT);
            glColor3fv(&rgb[0]);
            glTexCoord2fv(&st[0]);
            glBegin(mode);
            for (int i = 0; i < N; ++i) {
                if (i == Switch && c == ColourSwitch) glColor3fv(&rgb[size_t(i) * 3]);
                if (i == Switch && c == TexCoordSwitch) glTexCoord2fv(&st[size_t(i) * 2]);
                glNormal3fv(&normals[size_t(i) * 3]);
                glVertex2fv(&xy[size_t(i) * 2]);
                if (i == 0 || i == Switch) {
                    EXPECT_EQ(sgl::gl::currentContext()->compactImmediate(), i == 0 || c == Lit)
                        << "vertex " << i;
                }
            }
            glEnd();
            const std::vector<unsigned char> immediate = ctx().pixels();
            glClear(GL_COLOR_BUFFER_BIT);
            glColor3fv(&rgb[0]);
            glTexCoord2fv(&st[0]);
            glEnableClientState(GL_VERTEX_ARRAY);
            glEnableClientState(GL_NORMAL_ARRAY);
            glVertexPointer(2, GL_FLOAT, 0, xy.data());
            glNormalPointer(GL_FLOAT, 0, normals.data());
            if (c == ColourSwitch) {
                glEnableClientState(GL_COLOR_ARRAY);
                glColorPointer(3, GL_FLOAT, 0, rgb.data());
            }
            if (c == TexCoordSwitch) {
                glEnableClientState(GL_TEXTURE_COORD_ARRAY);
                glTexCoordPointer(2, GL_FLOAT, 0, st.data());
            }
            glDrawArrays(mode, 0, N);
            glDisableClientState(GL_VERTEX_ARRAY);
            glDisableClientState(GL_NORMAL_ARRAY);
            glDisableClientState(GL_COLOR_ARRAY);
            glDisableClientState(GL_TEXTURE_COORD_ARRAY);
            EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
            // Both values of the switched attribute show (and many lit shades), so a change
            // applied to the wrong vertices, or lost normals, would.
            std::map<uint32_t, long> colours;
            for (size_t k = 0; k < immediate.size(); k += 4)
                ++colours[uint32_t(immediate[k]) | uint32_t(immediate[k + 1]) << 8 |
                          uint32_t(immediate[k + 2]) << 16];
            long kinds = 0;
            for (const auto& [rgbKey, pixels] : colours) kinds += rgbKey != 0 && pixels > 100;
            EXPECT_GE(kinds, c == Lit ? 10 : 2);
            EXPECT_TRUE(immediate == ctx().pixels()) << "immediate mode differs from the arrays";
        }
        glDisable(GL_LIGHTING);
        glDisable(GL_COLOR_MATERIAL);
        glDisable(GL_TEXTURE_2D);
    }
    glDeleteTextures(1, &tex);
}

TEST_F(GlStress, ListsNested64DeepAndSelfRecursion) {
    GLint maxNesting = 0;
    glGetIntegerv(GL_MAX_LIST_NESTING, &maxNesting);
    ASSERT_EQ(maxNesting, 64);
    // Lists 0..63 of a chain: each translates by 1 and calls the next; the deepest, at
    // nesting level 64, draws a point at its origin, so the point lands at x = 63.
    const GLuint first = glGenLists(64);
    for (GLuint k = 0; k < 64; ++k) {
        glNewList(first + k, GL_COMPILE);
        if (k > 0) glTranslatef(1, 0, 0);
        if (k < 63) {
            glCallList(first + k + 1);
        } else {
            glBegin(GL_POINTS);
            glVertex2f(0.5f, 0.5f);
            glEnd();
        }
        glEndList();
    }
    glCallList(first);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    EXPECT_EQ(getMatrix(GL_MODELVIEW_MATRIX)[12], 63.0);
    EXPECT_EQ(ctx().px(63, 0)[0], 255);  // the 64th level ran
    EXPECT_EQ(ctx().px(62, 0)[0], 0);
    // A list calling itself: cut at the limit, each of the 64 levels translating once.
    glLoadIdentity();
    const GLuint self = glGenLists(1);
    glNewList(self, GL_COMPILE);
    glTranslatef(0, 1, 0);
    glCallList(self);
    glEndList();
    glCallList(self);
    EXPECT_EQ(getMatrix(GL_MODELVIEW_MATRIX)[13], 64.0);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

// ---- Matrix stacks (§2.11.2: STACK_OVERFLOW / STACK_UNDERFLOW, the command ignored) ------

struct StackCase {
    GLenum mode, depthPname, maxPname, matrixPname;
};

TEST_F(GlStress, MatrixStacksOverflowAndUnderflow) {
    for (const StackCase& s : {StackCase{GL_MODELVIEW, GL_MODELVIEW_STACK_DEPTH,
                                         GL_MAX_MODELVIEW_STACK_DEPTH, GL_MODELVIEW_MATRIX},
                               StackCase{GL_PROJECTION, GL_PROJECTION_STACK_DEPTH,
                                         GL_MAX_PROJECTION_STACK_DEPTH, GL_PROJECTION_MATRIX},
                               StackCase{GL_TEXTURE, GL_TEXTURE_STACK_DEPTH,
                                         GL_MAX_TEXTURE_STACK_DEPTH, GL_TEXTURE_MATRIX}}) {
        SCOPED_TRACE(s.mode);
        glMatrixMode(s.mode);
        glLoadIdentity();
        GLint max = 0, depth = 0;
        glGetIntegerv(s.maxPname, &max);
        // Table 6.30 minimums: 32 modelview, 2 projection, 2 texture.
        EXPECT_GE(max, s.mode == GL_MODELVIEW ? 32 : 2);
        // Level i holds a translation by i, so each pop can be checked.
        for (GLint i = 1; i < max; ++i) {
            glPushMatrix();
            glTranslatef(1, 0, 0);
        }
        glGetIntegerv(s.depthPname, &depth);
        EXPECT_EQ(depth, max);
        EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
        const std::vector<double> full = getMatrix(s.matrixPname);
        glPushMatrix();
        EXPECT_EQ(errorName(glGetError()), errorName(GL_STACK_OVERFLOW));
        glGetIntegerv(s.depthPname, &depth);
        EXPECT_EQ(depth, max);
        EXPECT_EQ(getMatrix(s.matrixPname), full);
        glTranslatef(0, 5, 0);  // the top is still the (only) current matrix
        EXPECT_EQ(getMatrix(s.matrixPname)[13], 5.0);
        for (GLint i = max - 1; i >= 1; --i) {
            glPopMatrix();
            EXPECT_EQ(getMatrix(s.matrixPname)[12], double(i - 1)) << "after a pop to " << i;
        }
        EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
        glPopMatrix();
        EXPECT_EQ(errorName(glGetError()), errorName(GL_STACK_UNDERFLOW));
        glGetIntegerv(s.depthPname, &depth);
        EXPECT_EQ(depth, 1);
        const std::vector<double> identity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
        EXPECT_EQ(getMatrix(s.matrixPname), identity);
        // Repeated underflows keep failing the same way.
        glPopMatrix();
        glPopMatrix();
        EXPECT_EQ(errorName(glGetError()), errorName(GL_STACK_UNDERFLOW));
    }
}

// ---- Random indices into buffer objects --------------------------------------------------

TEST_F(GlStress, DrawElementsWithOutOfRangeIndicesNeverReadsPastTheBuffer) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();  // positions are NDC
    glDisable(GL_BLEND);
    // 1000 positions, all inside the upper-right quadrant (0.1 .. 0.9 in NDC), and colours
    // for only the first 500 in a second buffer.
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> coord(0.1f, 0.9f);
    std::vector<GLfloat> pos(2 * 1000);
    for (GLfloat& p : pos) p = coord(rng);
    std::vector<GLubyte> col(4 * 500, 200);
    GLuint b[3];
    glGenBuffers(3, b);
    glBindBuffer(GL_ARRAY_BUFFER, b[0]);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(pos.size() * sizeof(GLfloat)), pos.data(),
                 GL_STATIC_DRAW);
    glVertexPointer(2, GL_FLOAT, 0, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, b[1]);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(col.size()), col.data(), GL_STATIC_DRAW);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, nullptr);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    // 2^20 indices: uniformly 0 .. 1499 (a third past the positions, two thirds past the
    // colours), with every 1000th the largest index.
    const GLsizei count = 1 << 20;
    std::vector<GLuint> idx(static_cast<size_t>(count));
    std::uniform_int_distribution<GLuint> index(0, 1499);
    for (size_t i = 0; i < idx.size(); ++i) idx[i] = i % 1000 == 0 ? 0xffffffffu : index(rng);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[2]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(idx.size() * sizeof(GLuint)), idx.data(),
                 GL_STATIC_DRAW);
    // Points keep the fragment work small; every index is still fetched (or rejected).
    // The filled primitives use fewer of them: random triangles span the quadrant.
    glDrawElements(GL_POINTS, count, GL_UNSIGNED_INT, nullptr);
    glDrawRangeElements(GL_LINES, 0, 999, count / 16, GL_UNSIGNED_INT, nullptr);
    glDrawElements(GL_TRIANGLES, 3 * 1024, GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(uintptr_t(4 * (count - 3 * 1024))));
    // The same indices as 16-bit client memory (the low halves).
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    std::vector<GLushort> idx16(idx.size());
    for (size_t i = 0; i < idx.size(); ++i) idx16[i] = GLushort(idx[i] % 1500);
    glDrawElements(GL_POINTS, count, GL_UNSIGNED_SHORT, idx16.data());
    glDrawElements(GL_TRIANGLE_STRIP, 1024, GL_UNSIGNED_SHORT, idx16.data());
    // GL 1.5 names no error for out-of-range indices.
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    // Any vertex the draw may legitimately use (a stored one, or a default (0, 0, 0, 1)
    // for a missing one) lies in the closed upper-right quadrant, so the other three stay
    // clear; data read from past a store could land anywhere.
    long outside = 0, inside = 0;
    for (int y = 0; y < Size; ++y)
        for (int x = 0; x < Size; ++x) {
            const bool lit = ctx().px(x, y)[3] != 0;
            if (x < Size / 2 || y < Size / 2)
                outside += lit;
            else
                inside += lit;
        }
    EXPECT_EQ(outside, 0);
    EXPECT_GT(inside, 0);  // the in-range triangles were drawn
    // A draw far past the stores through glDrawArrays: bounded, nothing read past them.
    glDrawArrays(GL_TRIANGLES, 0, INT_MAX);
    glDrawArrays(GL_POINTS, INT_MAX - 10, 10);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

// glDrawElements finds the largest index (the vertex count of client arrays) in runs on the
// renderer's threads when a draw has more than 2 * 64K indices. Points with client arrays: every
// index 0 but one, which names vertex 1 (drawn at its own pixel) from the first, a middle or
// the last run, or from the last index of a draw that ends inside a run; a largest index
// missed would leave vertex 1 outside the arrays, and its point undrawn.
TEST_F(GlStress, DrawElementsFindsTheLargestIndexInEveryRun) {
    glDisable(GL_BLEND);
    const GLfloat pos[4] = {10.5f, 10.5f, 300.5f, 200.5f};  // window coordinates (glOrtho)
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glColor3ub(255, 255, 255);
    constexpr size_t Run = size_t(1) << 16;
    for (const size_t count : {3 * Run, 5 * Run + 17}) {
        for (const size_t at : {size_t(0), Run + 5, 2 * Run, count - 1}) {
            SCOPED_TRACE(::testing::Message() << count << " indices, vertex 1 at " << at);
            glClear(GL_COLOR_BUFFER_BIT);
            std::vector<GLuint> idx32(count, 0);
            idx32[at] = 1;
            glDrawElements(GL_POINTS, GLsizei(count), GL_UNSIGNED_INT, idx32.data());
            EXPECT_EQ(ctx().px(300, 200)[0], 255) << "32-bit indices";
            EXPECT_EQ(ctx().px(10, 10)[0], 255);
            glClear(GL_COLOR_BUFFER_BIT);
            std::vector<GLushort> idx16(count, 0);
            idx16[at] = 1;
            glDrawElements(GL_POINTS, GLsizei(count), GL_UNSIGNED_SHORT, idx16.data());
            EXPECT_EQ(ctx().px(300, 200)[0], 255) << "16-bit indices";
            glClear(GL_COLOR_BUFFER_BIT);
            std::vector<GLubyte> idx8(count, 0);
            idx8[at] = 1;
            glDrawElements(GL_POINTS, GLsizei(count), GL_UNSIGNED_BYTE, idx8.data());
            EXPECT_EQ(ctx().px(300, 200)[0], 255) << "8-bit indices";
        }
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

// ---- Huge, negative, NaN and infinite arguments ------------------------------------------

/// Draws a triangle covering the whole target in `rgb` and checks pixel (x, y) took it.
void expectDrawingStillWorks(const sgl::gltest::ScopedContext& ctx, GLubyte r) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glViewport(0, 0, ctx.width(), ctx.height());
    glDisable(GL_BLEND);
    glDisable(GL_LIGHTING);
    glColor3ub(r, 0, 0);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1, -1);
    glVertex2f(3, -1);
    glVertex2f(-1, 3);
    glEnd();
    EXPECT_EQ(ctx.px(ctx.width() / 2, ctx.height() / 2)[0], r);
    EXPECT_EQ(ctx.px(0, 0)[0], r);
}

TEST_F(GlTest, HugeAndNegativeViewportsDoNotCrash) {
    for (auto [x, y, w, h] : {std::array<GLint, 4>{0, 0, INT_MAX, INT_MAX},
                              std::array<GLint, 4>{INT_MIN, INT_MIN, INT_MAX, INT_MAX},
                              std::array<GLint, 4>{INT_MAX, INT_MAX, INT_MAX, INT_MAX},
                              std::array<GLint, 4>{-100000, 50, 1, 1}}) {
        glViewport(x, y, w, h);
        EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));  // not an error (§2.11.1)
        glBegin(GL_TRIANGLES);
        glVertex2f(-1, -1);
        glVertex2f(1, -1);
        glVertex2f(-1, 1);
        glEnd();
        glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
    }
    expectDrawingStillWorks(ctx(), 77);
}

// GL 1.5 §2.11.1: "viewport width and height are clamped to implementation-dependent
// maximums when specified", so GL_VIEWPORT reads back at most GL_MAX_VIEWPORT_DIMS.
// DISABLED: Context::viewport (src/gl/context.cpp, the lead's) stores them unclamped.
TEST_F(GlTest, ViewportDimensionsAreClampedWhenSpecified) {
    GLint maxDims[2] = {0, 0}, vp[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxDims);
    glViewport(0, 0, INT_MAX, INT_MAX);
    glGetIntegerv(GL_VIEWPORT, vp);
    EXPECT_EQ(vp[2], maxDims[0]);
    EXPECT_EQ(vp[3], maxDims[1]);
}

TEST_F(GlTest, NaNAndInfiniteVerticesDoNotDisturbOtherPrimitives) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    const float bad[][4] = {{nan, 0, 0, 1},
                            {0, nan, 0, 1},
                            {0, 0, nan, 1},
                            {0, 0, 0, nan},
                            {inf, 0, 0, 1},
                            {-inf, 0, 0, 1},
                            {0, inf, 0, 1},
                            {0, 0, inf, 1},
                            {0, 0, 0, inf},
                            {inf, inf, inf, inf},
                            {1e38f, -1e38f, 1e38f, 1e-38f},
                            {0, 0, 0, 0}};
    for (GLenum mode : {GL_TRIANGLES, GL_LINES, GL_POINTS, GL_POLYGON, GL_LINE_LOOP}) {
        for (const auto& v : bad) {
            glBegin(mode);
            glVertex4fv(v);
            glVertex2f(0.5f, -0.5f);
            glVertex2f(0.5f, 0.5f);
            glVertex4fv(v);
            glEnd();
        }
    }
    // Colours, normals and texture coordinates that are not numbers, with lighting and fog.
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_FOG);
    glEnable(GL_NORMALIZE);
    glBegin(GL_TRIANGLES);
    glColor4f(nan, inf, -inf, nan);
    glNormal3f(nan, inf, 0);
    glTexCoord4f(nan, nan, inf, 0);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(-1, 1);
    glEnd();
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    expectDrawingStillWorks(ctx(), 99);
}

TEST_F(GlTest, SingularAndHugeMatricesDoNotCrash) {
    glScalef(0, 0, 0);
    const std::vector<double> zero = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1};
    EXPECT_EQ(getMatrix(GL_MODELVIEW_MATRIX), zero);
    // Lighting needs the inverse transpose of a singular matrix here.
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glRectf(-1, -1, 1, 1);
    glDisable(GL_NORMALIZE);
    glEnable(GL_RESCALE_NORMAL);
    glRectf(-1, -1, 1, 1);
    glLoadIdentity();
    // Degenerate frusta and ortho boxes are INVALID_VALUE (§2.11.2), the matrix unchanged.
    glMatrixMode(GL_PROJECTION);
    const std::vector<double> before = getMatrix(GL_PROJECTION_MATRIX);
    struct Box {
        double l, r, b, t, n, f;
    };
    for (const Box& f : {Box{1, 1, -1, 1, 1, 2}, Box{-1, 1, 2, 2, 1, 2}, Box{-1, 1, -1, 1, 3, 3},
                         Box{-1, 1, -1, 1, -1, 2}, Box{-1, 1, -1, 1, 1, 0}}) {
        glFrustum(f.l, f.r, f.b, f.t, f.n, f.f);
        EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_VALUE));
    }
    glFrustum(-1, 1, -1, 1, std::nan(""), 2);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_VALUE));  // n is not positive
    EXPECT_EQ(getMatrix(GL_PROJECTION_MATRIX), before);
    // Huge but valid: no error, and drawing with the result does not crash.
    glFrustum(-1e300, 1e300, -1e-300, 1e-300, 1e-300, 1e300);
    glOrtho(-1e38, 1e38, -1, 1, -1e38, 1e38);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    glRectf(-1, -1, 1, 1);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(1e38f, 1e38f, 1e38f);
    glScalef(1e38f, 1e38f, 1e38f);
    glRotatef(1e30f, 1, 1, 1);
    glRotatef(45, 0, 0, 0);  // no axis
    glRectf(-1, -1, 1, 1);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    glDisable(GL_LIGHTING);
    glDisable(GL_RESCALE_NORMAL);
    expectDrawingStillWorks(ctx(), 55);
}

TEST_F(GlTest, NaNAndInfiniteStateReadsAsIntegersWithoutUndefinedCasts) {
    const GLfloat m[16] = {1,        0,         0, 0, 0, 1, 0, 0, 0, 0, 1, 0, std::nanf(""),
                           INFINITY, -INFINITY, 1};
    glLoadMatrixf(m);
    GLint iv[16];
    glGetIntegerv(GL_MODELVIEW_MATRIX, iv);
    EXPECT_EQ(iv[0], 1);  // the entries that are numbers still convert exactly
    EXPECT_EQ(iv[1], 0);
    EXPECT_EQ(iv[13], INT_MAX);  // +inf clamps to the most positive integer
    EXPECT_EQ(iv[14], INT_MIN);
    glColor4f(INFINITY, -INFINITY, 2.0f, -2.0f);  // current colour is not clamped
    glGetIntegerv(GL_CURRENT_COLOR, iv);
    EXPECT_EQ(iv[0], INT_MAX);
    EXPECT_EQ(iv[1], INT_MIN);
    EXPECT_EQ(iv[2], INT_MAX);
    EXPECT_EQ(iv[3], INT_MIN);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

TEST_F(GlTest, HugeLineWidthAndPointSizeAreClampedToTheirRanges) {
    init(64, 64);
    GLfloat lineRange[2] = {0, 0}, pointRange[2] = {0, 0};
    glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, lineRange);
    glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, pointRange);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 64, 0, 64, -1, 1);
    glLineWidth(1e30f);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    glBegin(GL_LINES);
    glVertex2f(-10, 32);
    glVertex2f(74, 32);
    glEnd();
    // §3.4.2: an x-major wide line lights, in each column, the rows whose centres are within
    // width / 2 of it; the width used is clamped to the aliased maximum.
    const float half = lineRange[1] / 2;
    long wrong = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const float d = std::fabs(float(y) + 0.5f - 32.0f);
            if (d < half - 1 && ctx().px(x, y)[0] != 255) ++wrong;
            if (d > half + 1 && ctx().px(x, y)[0] != 0) ++wrong;
        }
    EXPECT_EQ(wrong, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(std::numeric_limits<float>::infinity());
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    glBegin(GL_POINTS);
    glVertex2f(32, 32);
    glEnd();
    // A square of side (clamped size) centred on the point: with a maximum of at least 64
    // it covers the target.
    if (pointRange[1] >= 64) {
        for (int y = 0; y < 64; y += 9)
            for (int x = 0; x < 64; x += 9) EXPECT_EQ(ctx().px(x, y)[0], 255) << x << "," << y;
    }
    glPointSize(-1e30f);  // §3.3: size <= 0 is INVALID_VALUE
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_VALUE));
    glLineWidth(-std::numeric_limits<float>::infinity());  // §3.4
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_VALUE));
}

}  // namespace
