// SPDX-License-Identifier: MIT
// glPushAttrib / glPopAttrib and the client attribute stack (GL 1.5 §6.1.14, table 6.3): a pop
// restores exactly the groups its push named, the stacks overflow and underflow with the GL
// errors, and the server stack is compiled into display lists while the client one is not.
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <vector>

namespace {

class GlAttrib : public ::testing::Test {
  protected:
    void SetUp() override {
        ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
        ASSERT_NE(ctx_, nullptr);
        ASSERT_TRUE(OSMesaMakeCurrent(ctx_, pixels_.data(), GL_UNSIGNED_BYTE, 8, 8));
    }
    void TearDown() override { OSMesaDestroyContext(ctx_); }

    OSMesaContext ctx_ = nullptr;
    std::vector<unsigned char> pixels_ = std::vector<unsigned char>(8 * 8 * 4, 0);
};

GLint getInt(GLenum p) {
    GLint v = -1;
    glGetIntegerv(p, &v);
    return v;
}
GLfloat getFloat(GLenum p) {
    GLfloat v = -1;
    glGetFloatv(p, &v);
    return v;
}

TEST_F(GlAttrib, AllBitsRestoreEveryGroup) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GEQUAL);
    glLineWidth(3.0f);
    glShadeModel(GL_FLAT);
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    const GLfloat red[4] = {1, 0, 0, 1};
    glLightfv(GL_LIGHT1, GL_DIFFUSE, red);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    EXPECT_EQ(getInt(GL_ATTRIB_STACK_DEPTH), 1);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_NEVER);
    glLineWidth(7.0f);
    glShadeModel(GL_SMOOTH);
    glColor4f(0, 0, 0, 0);
    const GLfloat blue[4] = {0, 0, 1, 1};
    glLightfv(GL_LIGHT1, GL_DIFFUSE, blue);
    glEnable(GL_LIGHTING);
    glPopAttrib();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(getInt(GL_ATTRIB_STACK_DEPTH), 0);
    EXPECT_TRUE(glIsEnabled(GL_DEPTH_TEST));
    EXPECT_FALSE(glIsEnabled(GL_LIGHTING));
    EXPECT_EQ(getInt(GL_DEPTH_FUNC), GL_GEQUAL);
    EXPECT_EQ(getFloat(GL_LINE_WIDTH), 3.0f);
    EXPECT_EQ(getInt(GL_SHADE_MODEL), GL_FLAT);
    GLfloat c[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
    EXPECT_EQ(c[2], 0.75f);
    glGetLightfv(GL_LIGHT1, GL_DIFFUSE, c);
    EXPECT_EQ(c[0], 1.0f);
    EXPECT_EQ(c[2], 0.0f);
}

TEST_F(GlAttrib, OnlyTheNamedGroupsAreRestored) {
    glPushAttrib(GL_LINE_BIT);
    glLineWidth(5.0f);
    glPointSize(4.0f);  // GL_POINT_BIT: not saved, so it stays
    glPopAttrib();
    EXPECT_EQ(getFloat(GL_LINE_WIDTH), 1.0f);
    EXPECT_EQ(getFloat(GL_POINT_SIZE), 4.0f);
    // GL_ENABLE_BIT restores enables but not the values they enable.
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE);
    glPopAttrib();
    EXPECT_FALSE(glIsEnabled(GL_BLEND));
    EXPECT_EQ(getInt(GL_BLEND_SRC), GL_SRC_ALPHA);
    // GL_VIEWPORT_BIT: viewport and depth range.
    glPushAttrib(GL_VIEWPORT_BIT);
    glViewport(1, 2, 3, 4);
    glDepthRange(0.25, 0.5);
    glPopAttrib();
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    EXPECT_EQ(vp[2], 8);
    GLfloat dr[2];
    glGetFloatv(GL_DEPTH_RANGE, dr);
    EXPECT_EQ(dr[0], 0.0f);
    EXPECT_EQ(dr[1], 1.0f);
}

TEST_F(GlAttrib, StacksOverflowAndUnderflow) {
    EXPECT_EQ(getInt(GL_MAX_ATTRIB_STACK_DEPTH), 16);
    glPopAttrib();
    EXPECT_EQ(glGetError(), GLenum(GL_STACK_UNDERFLOW));
    for (int i = 0; i < 16; ++i) glPushAttrib(GL_CURRENT_BIT);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glPushAttrib(GL_CURRENT_BIT);
    EXPECT_EQ(glGetError(), GLenum(GL_STACK_OVERFLOW));
    EXPECT_EQ(getInt(GL_ATTRIB_STACK_DEPTH), 16);
    glPopClientAttrib();
    EXPECT_EQ(glGetError(), GLenum(GL_STACK_UNDERFLOW));
    for (int i = 0; i < 16; ++i) glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    EXPECT_EQ(glGetError(), GLenum(GL_STACK_OVERFLOW));
    EXPECT_EQ(getInt(GL_CLIENT_ATTRIB_STACK_DEPTH), 16);
    // Inside glBegin/glEnd both are INVALID_OPERATION and change nothing.
    glBegin(GL_POINTS);
    glPopAttrib();
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(getInt(GL_ATTRIB_STACK_DEPTH), 16);
}

TEST_F(GlAttrib, ClientStackRestoresPixelStoreAndArrays) {
    const GLfloat v[6] = {0, 0, 1, 0, 0, 1};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT | GL_CLIENT_VERTEX_ARRAY_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, v);
    glPopClientAttrib();
    EXPECT_EQ(getInt(GL_UNPACK_ALIGNMENT), 2);
    EXPECT_FALSE(glIsEnabled(GL_VERTEX_ARRAY));
    void* p = reinterpret_cast<void*>(1);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    EXPECT_EQ(p, nullptr);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlAttrib, ServerStackIsCompiledClientStackIsNot) {
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPushAttrib(GL_LINE_BIT);
    glLineWidth(9.0f);
    glPopAttrib();
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);  // executed now, not recorded
    glEndList();
    EXPECT_EQ(getInt(GL_ATTRIB_STACK_DEPTH), 0);
    EXPECT_EQ(getInt(GL_CLIENT_ATTRIB_STACK_DEPTH), 1);
    glLineWidth(2.0f);
    glCallList(list);
    EXPECT_EQ(getFloat(GL_LINE_WIDTH), 2.0f);
    EXPECT_EQ(getInt(GL_ATTRIB_STACK_DEPTH), 0);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
