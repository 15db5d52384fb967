// SPDX-License-Identifier: MIT
// GL behaviour through the C API, with expectations worked out from the GL 1.5 specification
// by hand (not by running softgl): display lists (§5.4), buffer objects (§2.9), glGet
// conversions (§6.1.2), light position / spot direction in eye coordinates (§2.14.2) and
// glColorMaterial tracking (§2.14.3).
#include <climits>
#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

#include "gl_test_util.h"

namespace {

using sgl::gltest::errorName;
using sgl::gltest::getMatrix;
using sgl::gltest::GlTest;

/// Column-major matrix comparison with a small tolerance (rotations go through sin/cos).
void expectMatrix(const std::vector<double>& got, const std::vector<double>& want,
                  const char* what) {
    ASSERT_EQ(got.size(), 16u);
    for (int i = 0; i < 16; ++i)
        EXPECT_NEAR(got[size_t(i)], want[size_t(i)], 1e-6) << what << " [" << i << "]";
}

const std::vector<double> kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

double modelviewX() { return getMatrix(GL_MODELVIEW_MATRIX)[12]; }

/// A list `name` that translates by (dx, 0, 0): which lists ran, and how often, shows in the
/// modelview's x translation.
void markerList(GLuint name, float dx) {
    glNewList(name, GL_COMPILE);
    glTranslatef(dx, 0, 0);
    glEndList();
}

// ---- Display lists (§5.4) ------------------------------------------------------------------

TEST_F(GlTest, ListRecordsTransformsAndPushPop) {
    glNewList(1, GL_COMPILE);
    glTranslatef(1, 2, 3);
    glPushMatrix();
    glScalef(5, 5, 5);
    glPopMatrix();
    glRotatef(90, 0, 0, 1);
    glEndList();
    expectMatrix(getMatrix(GL_MODELVIEW_MATRIX), kIdentity, "COMPILE executes nothing");
    glCallList(1);
    // T(1,2,3) R_z(90): columns (0,1,0), (-1,0,0), (0,0,1), translation (1,2,3).
    expectMatrix(getMatrix(GL_MODELVIEW_MATRIX), {0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1},
                 "one call");
    glCallList(1);
    // Twice: R_z(180), translation (1,2,3) + R_z(90)(1,2,3) = (1-2, 2+1, 3+3).
    expectMatrix(getMatrix(GL_MODELVIEW_MATRIX),
                 {-1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0, -1, 3, 6, 1}, "two calls");
    GLint depth = 0;
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 1);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

TEST_F(GlTest, CompileDoesNotExecuteCompileAndExecuteDoes) {
    glNewList(1, GL_COMPILE);
    GLint index = 0, mode = 0;
    glGetIntegerv(GL_LIST_INDEX, &index);
    glGetIntegerv(GL_LIST_MODE, &mode);
    EXPECT_EQ(index, 1);
    EXPECT_EQ(mode, GL_COMPILE);
    glTranslatef(4, 0, 0);
    glColor3f(0, 1, 0);
    glEndList();
    EXPECT_EQ(modelviewX(), 0.0);
    GLfloat color[4];
    glGetFloatv(GL_CURRENT_COLOR, color);
    EXPECT_EQ(color[1], 1.0f);  // still the initial white
    EXPECT_EQ(color[0], 1.0f);

    glNewList(2, GL_COMPILE_AND_EXECUTE);
    glGetIntegerv(GL_LIST_MODE, &mode);
    EXPECT_EQ(mode, GL_COMPILE_AND_EXECUTE);
    glTranslatef(8, 0, 0);
    glColor3f(1, 0, 0);
    glEndList();
    EXPECT_EQ(modelviewX(), 8.0);  // executed while compiled
    glGetFloatv(GL_CURRENT_COLOR, color);
    EXPECT_EQ(color[0], 1.0f);
    EXPECT_EQ(color[1], 0.0f);
    glCallList(2);
    glCallList(1);
    EXPECT_EQ(modelviewX(), 8.0 + 8.0 + 4.0);
    glGetFloatv(GL_CURRENT_COLOR, color);
    EXPECT_EQ(color[1], 1.0f);  // list 1's colour, run last
    glGetIntegerv(GL_LIST_INDEX, &index);
    EXPECT_EQ(index, 0);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

TEST_F(GlTest, CallListsEveryTypeWithListBase) {
    // Each list translates by its own power of two, so the sum says which ran.
    struct Marker {
        GLuint name;
        float dx;
    };
    const Marker markers[] = {{9, 1},      {12, 2},     {255, 4},      {998, 8},     {1300, 16},
                              {65535, 32}, {70000, 64}, {5, 128},      {65536, 256}, {23, 512},
                              {27, 1024},  {258, 2048}, {66051, 4096}, {65543, 8192}};
    for (const Marker& m : markers) markerList(m.name, m.dx);
    auto run = [](GLuint base, GLsizei n, GLenum type, const void* names) {
        glLoadIdentity();
        glListBase(base);
        glCallLists(n, type, names);
        return modelviewX();
    };
    const GLbyte bytes[] = {-1, 2};  // signed offsets: 10 - 1, 10 + 2
    EXPECT_EQ(run(10, 2, GL_BYTE, bytes), 1 + 2);
    const GLubyte ubytes[] = {255};
    EXPECT_EQ(run(0, 1, GL_UNSIGNED_BYTE, ubytes), 4);
    const GLshort shorts[] = {-2, 300};
    EXPECT_EQ(run(1000, 2, GL_SHORT, shorts), 8 + 16);
    const GLushort ushorts[] = {65535};
    EXPECT_EQ(run(0, 1, GL_UNSIGNED_SHORT, ushorts), 32);
    const GLint ints[] = {70000, -69995};  // 0 + 70000, 70000 - 69995 = 5 with base 70000
    EXPECT_EQ(run(0, 1, GL_INT, ints), 64);
    EXPECT_EQ(run(70000, 1, GL_INT, ints + 1), 128);
    const GLuint uints[] = {65536};
    EXPECT_EQ(run(0, 1, GL_UNSIGNED_INT, uints), 256);
    const GLfloat floats[] = {3.0f, 7.0f};
    EXPECT_EQ(run(20, 2, GL_FLOAT, floats), 512 + 1024);
    // GL_2_BYTES / 3 / 4: big-endian byte groups (§5.4).
    const GLubyte two[] = {0x01, 0x02};  // 258
    EXPECT_EQ(run(0, 1, GL_2_BYTES, two), 2048);
    const GLubyte three[] = {0x01, 0x02, 0x03};  // 66051
    EXPECT_EQ(run(0, 1, GL_3_BYTES, three), 4096);
    const GLubyte four[] = {0x00, 0x01, 0x00, 0x07, 0x00, 0x00, 0x00, 0x09};  // 65543, 9
    EXPECT_EQ(run(0, 2, GL_4_BYTES, four), 8192 + 1);
    // A name without a list is skipped (§5.4: calling an undefined list has no effect).
    const GLubyte undefinedThenDefined[] = {77, 9};
    EXPECT_EQ(run(0, 2, GL_UNSIGNED_BYTE, undefinedThenDefined), 1);
    GLint base = -1;
    glGetIntegerv(GL_LIST_BASE, &base);
    EXPECT_EQ(base, 0);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

TEST_F(GlTest, CallListsFloatNamesWithoutAnIntegerValue) {
    markerList(9, 1);
    markerList(13, 2);
    glListBase(10);
    const GLfloat names[] = {1e30f, -1e30f, std::nanf(""), INFINITY, -1.0f, 3.0f};
    glCallLists(6, GL_FLOAT, names);  // only 10 - 1 and 10 + 3 name lists
    EXPECT_EQ(modelviewX(), 3.0);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

TEST_F(GlTest, ListBaseIsCompiledIntoLists) {
    markerList(101, 1);
    markerList(201, 2);
    glNewList(1, GL_COMPILE);
    glListBase(200);
    glEndList();
    glListBase(100);
    glCallList(1);  // sets the base to 200
    const GLubyte one[] = {1};
    glCallLists(1, GL_UNSIGNED_BYTE, one);
    EXPECT_EQ(modelviewX(), 2.0);
}

TEST_F(GlTest, ListRedefinedWhileExecutingRunsTheOldDefinition) {
    GLint maxNesting = 0;
    glGetIntegerv(GL_MAX_LIST_NESTING, &maxNesting);
    ASSERT_GE(maxNesting, 64);  // GL 1.5 table 6.30 minimum
    markerList(1, 1);
    // Redefine list 1 while executing it: the old list 1 runs (the new one replaces it
    // only at glEndList), and the new list 1 calls itself.
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    glCallList(1);
    glTranslatef(10, 0, 0);
    glEndList();
    EXPECT_EQ(modelviewX(), 11.0);
    glLoadIdentity();
    // The new list recurses: each level calls list 1 before translating, until the nesting
    // limit ignores the call; every level that ran translates once.
    glCallList(1);
    EXPECT_EQ(modelviewX(), 10.0 * maxNesting);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

TEST_F(GlTest, DeletingAListWhileCompilingIt) {
    GLint maxNesting = 0;
    glGetIntegerv(GL_MAX_LIST_NESTING, &maxNesting);
    markerList(3, 1);
    glNewList(3, GL_COMPILE_AND_EXECUTE);
    glCallList(3);        // runs the old list 3 (+1) and is recorded
    glDeleteLists(3, 1);  // not compiled (§5.4): deletes the old list 3 now
    EXPECT_FALSE(glIsList(3));
    glTranslatef(2, 0, 0);
    glEndList();  // the new list 3 is created here
    EXPECT_EQ(modelviewX(), 3.0);
    EXPECT_TRUE(glIsList(3));
    glLoadIdentity();
    // The new list 3 is CallList(3), Translate(2): it recurses down to the nesting limit.
    glCallList(3);
    EXPECT_EQ(modelviewX(), 2.0 * maxNesting);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

TEST_F(GlTest, NestingPastMaxListNestingStopsWithoutError) {
    GLint maxNesting = 0;
    glGetIntegerv(GL_MAX_LIST_NESTING, &maxNesting);
    ASSERT_EQ(maxNesting, 64);
    const GLuint first = glGenLists(maxNesting + 6);
    ASSERT_NE(first, 0u);
    // List k translates by 1 and calls list k + 1: calling the first runs maxNesting levels.
    for (GLint k = 0; k < maxNesting + 6; ++k) {
        glNewList(first + GLuint(k), GL_COMPILE);
        glTranslatef(1, 0, 0);
        glCallList(first + GLuint(k) + 1);
        glEndList();
    }
    glCallList(first);
    EXPECT_EQ(modelviewX(), double(maxNesting));
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    // Started from the middle, the chain runs to its end (fewer than the limit).
    glLoadIdentity();
    glCallList(first + GLuint(maxNesting));
    EXPECT_EQ(modelviewX(), 6.0);
}

TEST_F(GlTest, GenListsReturnsConsecutiveUnusedNames) {
    for (GLuint n : {1u, 2u, 3u, 5u}) markerList(n, 1);
    EXPECT_EQ(glGenLists(0), 0u);  // §5.4: range 0 returns 0, no error
    std::set<GLuint> used = {1, 2, 3, 5};
    for (GLsizei range : {2, 1, 3}) {
        const GLuint first = glGenLists(range);
        ASSERT_NE(first, 0u);
        for (GLsizei k = 0; k < range; ++k) {
            const GLuint name = first + GLuint(k);
            EXPECT_EQ(used.count(name), 0u) << name << " was in use";
            // §5.4: an empty display list is created for each name.
            EXPECT_TRUE(glIsList(name)) << name;
            used.insert(name);
        }
    }
    EXPECT_FALSE(glIsList(0));
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

// ---- Buffer objects (§2.9) ---------------------------------------------------------------

TEST_F(GlTest, BufferDataSubDataGetSubDataRoundTrip) {
    GLuint b[2] = {0, 0};
    glGenBuffers(2, b);
    EXPECT_NE(b[0], 0u);
    EXPECT_NE(b[0], b[1]);
    EXPECT_FALSE(glIsBuffer(b[0]));  // §2.9: a name becomes a buffer at its first bind
    glBindBuffer(GL_ARRAY_BUFFER, b[0]);
    EXPECT_TRUE(glIsBuffer(b[0]));
    std::vector<unsigned char> data(100);
    for (size_t i = 0; i < data.size(); ++i) data[i] = static_cast<unsigned char>(3 * i + 1);
    glBufferData(GL_ARRAY_BUFFER, 100, data.data(), GL_DYNAMIC_DRAW);
    GLint v = 0;
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
    EXPECT_EQ(v, 100);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_USAGE, &v);
    EXPECT_EQ(v, GL_DYNAMIC_DRAW);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &v);
    EXPECT_EQ(v, GL_FALSE);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS, &v);
    EXPECT_EQ(v, GL_READ_WRITE);  // table 6.9 initial value
    const unsigned char patch[5] = {200, 201, 202, 203, 204};
    glBufferSubData(GL_ARRAY_BUFFER, 95, 5, patch);  // ends exactly at the end: valid
    std::vector<unsigned char> expected = data;
    std::copy(patch, patch + 5, expected.begin() + 95);
    std::vector<unsigned char> out(100, 0);
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 100, out.data());
    EXPECT_EQ(out, expected);
    unsigned char mid[3] = {0, 0, 0};
    glGetBufferSubData(GL_ARRAY_BUFFER, 10, 3, mid);
    EXPECT_EQ(mid[0], 31);
    EXPECT_EQ(mid[2], 37);
    glBufferSubData(GL_ARRAY_BUFFER, 100, 0, patch);  // empty range at the end: valid
    // The element target has its own binding.
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, 4, patch, GL_STREAM_READ);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &v);
    EXPECT_EQ(GLuint(v), b[0]);
    glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &v);
    EXPECT_EQ(GLuint(v), b[1]);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

TEST_F(GlTest, MapUnmapContents) {
    GLuint b = 0;
    glGenBuffers(1, &b);
    glBindBuffer(GL_ARRAY_BUFFER, b);
    const unsigned char data[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    glBufferData(GL_ARRAY_BUFFER, 8, data, GL_STATIC_DRAW);
    auto* p = static_cast<unsigned char*>(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE));
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(std::vector<unsigned char>(p, p + 8), std::vector<unsigned char>(data, data + 8));
    GLint v = 0;
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &v);
    EXPECT_EQ(v, GL_TRUE);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS, &v);
    EXPECT_EQ(v, GL_READ_WRITE);
    void* mp = nullptr;
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &mp);
    EXPECT_EQ(mp, static_cast<void*>(p));
    p[0] = 100;
    p[7] = 107;
    EXPECT_EQ(glUnmapBuffer(GL_ARRAY_BUFFER), GL_TRUE);
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &mp);
    EXPECT_EQ(mp, nullptr);  // table 6.9: NULL when unmapped
    unsigned char out[8] = {};
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 8, out);
    EXPECT_EQ(out[0], 100);
    EXPECT_EQ(out[1], 2);
    EXPECT_EQ(out[7], 107);
    // Write-only mapping: what is written lands in the store.
    auto* w = static_cast<unsigned char*>(glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY));
    ASSERT_NE(w, nullptr);
    for (int i = 0; i < 8; ++i) w[i] = static_cast<unsigned char>(50 + i);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS, &v);
    EXPECT_EQ(v, GL_WRITE_ONLY);
    EXPECT_EQ(glUnmapBuffer(GL_ARRAY_BUFFER), GL_TRUE);
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 8, out);
    EXPECT_EQ(out[3], 53);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

TEST_F(GlTest, DeletingBoundBuffersResetsBindingsAndDrawsNothing) {
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 16, 0, 16, -1, 1);
    GLuint b[2] = {0, 0};
    glGenBuffers(2, b);
    const GLfloat tri[] = {0, 0, 16, 0, 0, 16};
    glBindBuffer(GL_ARRAY_BUFFER, b[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof tri, tri, GL_STATIC_DRAW);
    glVertexPointer(2, GL_FLOAT, 0, nullptr);
    glColorPointer(3, GL_FLOAT, 0, nullptr);
    glEnableClientState(GL_VERTEX_ARRAY);
    const GLubyte idx[] = {0, 1, 2};
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, 3, idx, GL_STATIC_DRAW);
    GLint v = -1;
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &v);
    EXPECT_EQ(GLuint(v), b[0]);
    // Drawn while the buffers live: the triangle covers pixel (2, 2).
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_EQ(ctx().px(2, 2)[0], 255);
    glClear(GL_COLOR_BUFFER_BIT);

    glDeleteBuffers(2, b);
    EXPECT_FALSE(glIsBuffer(b[0]));
    EXPECT_FALSE(glIsBuffer(b[1]));
    // §2.9: every binding to a deleted buffer reverts to zero, the arrays' ones included.
    for (GLenum pname : {GL_ARRAY_BUFFER_BINDING, GL_ELEMENT_ARRAY_BUFFER_BINDING,
                         GL_VERTEX_ARRAY_BUFFER_BINDING, GL_COLOR_ARRAY_BUFFER_BINDING}) {
        glGetIntegerv(pname, &v);
        EXPECT_EQ(v, 0) << std::hex << pname;
    }
    // The arrays that pointed into them have no storage: drawing from them draws nothing.
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEnableClientState(GL_COLOR_ARRAY);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, idx);
    glBegin(GL_TRIANGLES);
    glArrayElement(0);
    glArrayElement(1);
    glArrayElement(2);
    glEnd();
    glFinish();  // the image is complete in the buffer (the clear above was deferred)
    for (size_t i = 0; i < ctx().pixels().size(); ++i) ASSERT_EQ(ctx().pixels()[i], 0) << i;
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

TEST_F(GlTest, DeletingTheBoundTextureRevertsTheBindingToZero) {
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    GLint v = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
    EXPECT_EQ(GLuint(v), t);
    glDeleteTextures(1, &t);  // §3.8.12
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
    EXPECT_EQ(v, 0);
    EXPECT_FALSE(glIsTexture(t));
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

// ---- glGet conversions (§6.1.2) ------------------------------------------------------------

/// §6.1.2 with table 2.9 inverted: a colour component f read as an integer is
/// ((2^32 - 1) f - 1) / 2, so 1 -> 2^31 - 1 and -1 -> -2^31.
double colorAsInt(double f) { return (4294967295.0 * f - 1.0) / 2.0; }

TEST_F(GlTest, GetConversionsOfColoursBooleansEnumsAndFloats) {
    glColor4f(1.0f, -1.0f, 0.5f, 0.25f);
    GLint iv[16];
    glGetIntegerv(GL_CURRENT_COLOR, iv);
    EXPECT_EQ(iv[0], INT_MAX);
    EXPECT_EQ(iv[1], INT_MIN);
    EXPECT_NEAR(iv[2], colorAsInt(0.5), 1.0);
    EXPECT_NEAR(iv[3], colorAsInt(0.25), 1.0);
    glNormal3f(1, -1, 1);
    glGetIntegerv(GL_CURRENT_NORMAL, iv);
    EXPECT_EQ(iv[0], INT_MAX);
    EXPECT_EQ(iv[1], INT_MIN);
    glClearColor(1, 1, 1, 1);
    glGetIntegerv(GL_COLOR_CLEAR_VALUE, iv);
    EXPECT_EQ(iv[3], INT_MAX);
    glDepthRange(1, 1);
    glGetIntegerv(GL_DEPTH_RANGE, iv);
    EXPECT_EQ(iv[0], INT_MAX);
    glFogfv(GL_FOG_COLOR, std::vector<GLfloat>{1, 0.5f, 1, 1}.data());
    glGetIntegerv(GL_FOG_COLOR, iv);
    EXPECT_EQ(iv[0], INT_MAX);
    EXPECT_NEAR(iv[1], colorAsInt(0.5), 1.0);

    // Booleans: non-zero is TRUE; read as numbers they are 0 / 1.
    GLboolean bv[16];
    glColor4f(0.0f, 0.25f, -1.0f, 0.0f);
    glGetBooleanv(GL_CURRENT_COLOR, bv);
    EXPECT_EQ(bv[0], GL_FALSE);
    EXPECT_EQ(bv[1], GL_TRUE);
    EXPECT_EQ(bv[2], GL_TRUE);
    EXPECT_EQ(bv[3], GL_FALSE);
    glEnable(GL_DEPTH_TEST);
    GLfloat fv[16];
    GLdouble dv[16];
    glGetFloatv(GL_DEPTH_TEST, fv);
    EXPECT_EQ(fv[0], 1.0f);
    glGetIntegerv(GL_CULL_FACE, iv);
    EXPECT_EQ(iv[0], 0);
    glGetBooleanv(GL_DEPTH_TEST, bv);
    EXPECT_EQ(bv[0], GL_TRUE);
    // Enums read as they are, as any type.
    glDepthFunc(GL_GEQUAL);
    glGetFloatv(GL_DEPTH_FUNC, fv);
    EXPECT_EQ(fv[0], float(GL_GEQUAL));
    glGetDoublev(GL_DEPTH_FUNC, dv);
    EXPECT_EQ(dv[0], double(GL_GEQUAL));
    glGetIntegerv(GL_DEPTH_FUNC, iv);
    EXPECT_EQ(iv[0], GL_GEQUAL);
    glGetBooleanv(GL_DEPTH_FUNC, bv);
    EXPECT_EQ(bv[0], GL_TRUE);
    // Floats read as integers round to the nearest integer.
    glLineWidth(2.4f);
    glGetIntegerv(GL_LINE_WIDTH, iv);
    EXPECT_EQ(iv[0], 2);
    glLineWidth(2.6f);
    glGetIntegerv(GL_LINE_WIDTH, iv);
    EXPECT_EQ(iv[0], 3);
    glPointSize(1.75f);
    glGetIntegerv(GL_POINT_SIZE, iv);
    EXPECT_EQ(iv[0], 2);
    glFogf(GL_FOG_DENSITY, 0.3f);
    glGetIntegerv(GL_FOG_DENSITY, iv);
    EXPECT_EQ(iv[0], 0);
    glScalef(1.4f, 2.6f, -3.7f);
    glGetIntegerv(GL_MODELVIEW_MATRIX, iv);
    EXPECT_EQ(iv[0], 1);
    EXPECT_EQ(iv[5], 3);
    EXPECT_EQ(iv[10], -4);
    EXPECT_EQ(iv[15], 1);
    glGetBooleanv(GL_MODELVIEW_MATRIX, bv);
    EXPECT_EQ(bv[0], GL_TRUE);
    EXPECT_EQ(bv[1], GL_FALSE);
    // Integers read as floats are exact.
    glViewport(3, 4, 1000, 2000);
    glGetFloatv(GL_VIEWPORT, fv);
    EXPECT_EQ(fv[0], 3.0f);
    EXPECT_EQ(fv[3], 2000.0f);
    glGetDoublev(GL_CURRENT_COLOR, dv);
    EXPECT_EQ(dv[1], 0.25);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

TEST_F(GlTest, GetLightAndMaterialAsIntegers) {
    // glGetLightiv / glGetMaterialiv: colours map like §6.1.2 (1.0 -> the most positive
    // integer); positions, directions, exponents, cutoffs, attenuations and shininess round.
    GLint iv[4];
    glGetLightiv(GL_LIGHT0, GL_DIFFUSE, iv);  // light 0 diffuse is (1, 1, 1, 1)
    EXPECT_EQ(iv[0], INT_MAX);
    EXPECT_EQ(iv[3], INT_MAX);
    glGetLightiv(GL_LIGHT1, GL_AMBIENT, iv);  // (0, 0, 0, 1)
    EXPECT_EQ(iv[3], INT_MAX);
    const GLfloat pos[4] = {1.4f, -2.6f, 3.2f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glGetLightiv(GL_LIGHT0, GL_POSITION, iv);
    EXPECT_EQ(iv[0], 1);
    EXPECT_EQ(iv[1], -3);
    EXPECT_EQ(iv[2], 3);
    EXPECT_EQ(iv[3], 1);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 44.6f);
    glGetLightiv(GL_LIGHT0, GL_SPOT_CUTOFF, iv);
    EXPECT_EQ(iv[0], 45);
    glGetMaterialiv(GL_FRONT, GL_AMBIENT, iv);  // (0.2, 0.2, 0.2, 1)
    EXPECT_NEAR(iv[0], colorAsInt(double(0.2f)), 1.0);
    EXPECT_EQ(iv[3], INT_MAX);
    const GLfloat emission[4] = {-1, 0.5f, 1, 1};
    glMaterialfv(GL_BACK, GL_EMISSION, emission);
    glGetMaterialiv(GL_BACK, GL_EMISSION, iv);
    EXPECT_EQ(iv[0], INT_MIN);
    EXPECT_NEAR(iv[1], colorAsInt(0.5), 1.0);
    glMaterialf(GL_BACK, GL_SHININESS, 10.6f);
    glGetMaterialiv(GL_BACK, GL_SHININESS, iv);
    EXPECT_EQ(iv[0], 11);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

TEST_F(GlTest, IntegerColourParametersMapToFloats) {
    // §2.14.2: glLightiv / glMaterialiv colours map like table 2.9 (max int -> 1.0).
    const GLint white[4] = {INT_MAX, INT_MAX, INT_MAX, INT_MAX};
    glLightiv(GL_LIGHT2, GL_SPECULAR, white);
    GLfloat fv[4];
    glGetLightfv(GL_LIGHT2, GL_SPECULAR, fv);
    EXPECT_FLOAT_EQ(fv[0], 1.0f);
    const GLint pos[4] = {3, -4, 5, 1};  // positions convert directly
    glLightiv(GL_LIGHT2, GL_POSITION, pos);
    glGetLightfv(GL_LIGHT2, GL_POSITION, fv);
    EXPECT_EQ(fv[1], -4.0f);
}

// ---- Light position and spot direction (§2.14.2) --------------------------------------------

TEST_F(GlTest, LightPositionAndSpotDirectionUseTheModelviewAtTheCall) {
    glTranslatef(1, 2, 3);
    glRotatef(90, 0, 0, 1);  // M = T(1,2,3) R_z(90): x -> y, y -> -x
    const GLfloat point[4] = {1, 0, 0, 1}, pointW2[4] = {1, 0, 0, 2};
    const GLfloat directional[4] = {1, 0, 0, 0};
    const GLfloat dir[3] = {1, 0, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, point);
    glLightfv(GL_LIGHT1, GL_POSITION, directional);
    glLightfv(GL_LIGHT2, GL_POSITION, pointW2);
    glPushMatrix();
    glScalef(2, 2, 2);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);  // the upper 3x3 of M S(2)
    glPopMatrix();
    glLoadIdentity();  // later changes do not move the stored (eye-space) values
    glTranslatef(100, 100, 100);
    GLfloat v[4];
    auto expect4 = [&](GLenum light, GLenum pname, std::vector<float> want) {
        for (float& x : v) x = -99;
        glGetLightfv(light, pname, v);
        for (size_t i = 0; i < want.size(); ++i)
            EXPECT_NEAR(v[i], want[i], 1e-5) << std::hex << light << " " << pname << " " << i;
    };
    expect4(GL_LIGHT0, GL_POSITION, {1, 3, 3, 1});  // (1,2,3) + R(1,0,0) = (1, 3, 3)
    expect4(GL_LIGHT1, GL_POSITION, {0, 1, 0, 0});  // directions ignore the translation
    expect4(GL_LIGHT2, GL_POSITION, {2, 5, 6, 2});  // R(1,0,0) + 2 (1,2,3)
    expect4(GL_LIGHT0, GL_SPOT_DIRECTION, {0, 2, 0});
    expect4(GL_LIGHT1, GL_SPOT_DIRECTION, {0, 0, -1});  // table 6.11 initial value
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

// ---- glColorMaterial (§2.14.3) -----------------------------------------------------------

void expectMaterial(GLenum face, GLenum pname, std::vector<float> want) {
    GLfloat v[4] = {-9, -9, -9, -9};
    glGetMaterialfv(face, pname, v);
    for (size_t i = 0; i < 4; ++i)
        EXPECT_FLOAT_EQ(v[i], want[i])
            << (face == GL_FRONT ? "front " : "back ") << std::hex << pname << " [" << i << "]";
}

TEST_F(GlTest, ColorMaterialTracksTheCurrentColour) {
    glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
    expectMaterial(GL_FRONT, GL_DIFFUSE, {0.8f, 0.8f, 0.8f, 1});  // not tracking yet
    // Default: FRONT_AND_BACK, AMBIENT_AND_DIFFUSE (table 6.10); enabling applies the
    // current colour at once.
    glEnable(GL_COLOR_MATERIAL);
    for (GLenum face : {GL_FRONT, GL_BACK}) {
        expectMaterial(face, GL_AMBIENT, {0.1f, 0.2f, 0.3f, 0.4f});
        expectMaterial(face, GL_DIFFUSE, {0.1f, 0.2f, 0.3f, 0.4f});
        expectMaterial(face, GL_SPECULAR, {0, 0, 0, 1});
    }
    glColor3f(0.5f, 0.6f, 0.7f);
    expectMaterial(GL_BACK, GL_AMBIENT, {0.5f, 0.6f, 0.7f, 1});
    expectMaterial(GL_FRONT, GL_DIFFUSE, {0.5f, 0.6f, 0.7f, 1});
    // Front emission only: the others keep their last tracked values.
    glColorMaterial(GL_FRONT, GL_EMISSION);
    expectMaterial(GL_FRONT, GL_EMISSION, {0.5f, 0.6f, 0.7f, 1});
    glColor3f(0.9f, 0.8f, 0.7f);
    expectMaterial(GL_FRONT, GL_EMISSION, {0.9f, 0.8f, 0.7f, 1});
    expectMaterial(GL_BACK, GL_EMISSION, {0, 0, 0, 1});
    expectMaterial(GL_FRONT, GL_DIFFUSE, {0.5f, 0.6f, 0.7f, 1});
    // glColor inside glBegin/glEnd tracks too.
    glColorMaterial(GL_BACK, GL_SPECULAR);
    glBegin(GL_POINTS);
    glColor3f(0.25f, 0.5f, 0.75f);
    glEnd();
    expectMaterial(GL_BACK, GL_SPECULAR, {0.25f, 0.5f, 0.75f, 1});
    // Disabled: the material no longer follows.
    glDisable(GL_COLOR_MATERIAL);
    glColor3f(0, 0, 0);
    expectMaterial(GL_BACK, GL_SPECULAR, {0.25f, 0.5f, 0.75f, 1});
    GLint v = 0;
    glGetIntegerv(GL_COLOR_MATERIAL_FACE, &v);
    EXPECT_EQ(v, GL_BACK);
    glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, &v);
    EXPECT_EQ(v, GL_SPECULAR);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

}  // namespace

// ---- Immediate mode drawn over its distinct vertices (Context::dedupeVertices) ------------

namespace {

// A lit 16 x 16 grid, every corner of every triangle sent separately, so each vertex repeats.
struct Corner {
    float pos[3], normal[3], color[4];
};
std::vector<Corner> gridCorners() {
    std::vector<Corner> out;
    auto at = [](int i, int j) {
        const float x = float(i) / 8.0f - 1.0f, y = float(j) / 8.0f - 1.0f;
        return Corner{{x * 0.9f, y * 0.9f, 0.3f * std::sin(3.0f * x) * std::cos(2.0f * y)},
                      {0.3f * x, 0.2f * y, 1.0f},
                      {0.5f + 0.5f * x, 0.5f - 0.5f * y, 0.7f, 1.0f}};
    };
    for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i)
            for (auto [a, b] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}})
                out.push_back(at(i + a, j + b));
    return out;
}

void setupLitScene() {
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_NORMALIZE);
    const GLfloat lightPos[] = {1.0f, 1.5f, 2.0f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, lightPos);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.1f);
}

}  // namespace

TEST_F(GlTest, ImmediateModeOverDistinctVerticesMatchesDrawArrays) {
    init(96, 80);
    // Every corner repeated (289 distinct of 1536); 3 in 5 made distinct by their alpha
    // (~1000, under the 3/4 that is worth an indexed draw); all distinct (more than that: the
    // scan stops and the draw is not indexed).
    for (int variant = 0; variant < 3; ++variant) {
        std::vector<Corner> corners = gridCorners();
        for (size_t k = 0; k < corners.size(); ++k)
            if ((variant == 1 && k % 5 < 3) || variant == 2)
                corners[k].color[3] = 1.0f - float(k) * 1e-4f;
        for (GLenum mode : {GLenum(GL_TRIANGLES), GLenum(GL_LINES)}) {
            setupLitScene();
            glBegin(mode);
            for (const Corner& c : corners) {
                glColor4fv(c.color);
                glNormal3fv(c.normal);
                glVertex3fv(c.pos);
            }
            glEnd();
            const std::vector<unsigned char> immediate = ctx().pixels();
            setupLitScene();
            glEnableClientState(GL_VERTEX_ARRAY);
            glEnableClientState(GL_NORMAL_ARRAY);
            glEnableClientState(GL_COLOR_ARRAY);
            glVertexPointer(3, GL_FLOAT, sizeof(Corner), corners[0].pos);
            glNormalPointer(GL_FLOAT, sizeof(Corner), corners[0].normal);
            glColorPointer(4, GL_FLOAT, sizeof(Corner), corners[0].color);
            glDrawArrays(mode, 0, GLsizei(corners.size()));
            glDisableClientState(GL_VERTEX_ARRAY);
            glDisableClientState(GL_NORMAL_ARRAY);
            glDisableClientState(GL_COLOR_ARRAY);
            EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
            size_t lit = 0;
            for (size_t i = 0; i < immediate.size(); i += 4) lit += immediate[i + 2] != 51 ? 1 : 0;
            EXPECT_GT(lit, 500u) << "mode " << mode << ": the grid is drawn";
            EXPECT_TRUE(immediate == ctx().pixels()) << "mode " << mode << ", variant " << variant;
        }
    }
}
