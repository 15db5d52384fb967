// SPDX-License-Identifier: MIT
// The GL 1.x C entry points, with exactly the signatures of the system's <GL/gl.h>. Each one
// fetches the calling thread's current context and forwards to a Context method, which
// validates and records GL errors. Without a current context every call is a no-op (queries
// return 0 / null). Nothing is thrown across this boundary.
#include <GL/gl.h>

#include "gl/context.h"

using sgl::mat4;
using sgl::gl::Context;
using sgl::gl::currentContext;

namespace {

/// Runs f(ctx) on the current context; a no-op without one.
template <typename F>
void withContext(F&& f) {
    if (Context* ctx = currentContext()) f(*ctx);
}

template <typename T>
mat4 toMat4(const T* m) {
    mat4 r;
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) r[c][k] = float(m[c * 4 + k]);
    return r;
}

float ubToFloat(GLubyte v) { return float(v) / 255.0f; }  // GL 1.5 table 2.9

}  // namespace

extern "C" {

// ---- Errors, flush, queries --------------------------------------------------------------

GLenum GLAPIENTRY glGetError(void) {
    Context* ctx = currentContext();
    return ctx ? ctx->getError() : GLenum(GL_NO_ERROR);
}
void GLAPIENTRY glFlush(void) {
    withContext([](Context& c) { c.flush(); });
}
void GLAPIENTRY glFinish(void) {
    withContext([](Context& c) { c.finish(); });
}
void GLAPIENTRY glGetIntegerv(GLenum pname, GLint* params) {
    withContext([&](Context& c) { c.getIntegerv(pname, params); });
}
void GLAPIENTRY glGetFloatv(GLenum pname, GLfloat* params) {
    withContext([&](Context& c) { c.getFloatv(pname, params); });
}
const GLubyte* GLAPIENTRY glGetString(GLenum name) {
    Context* ctx = currentContext();
    return ctx ? ctx->getString(name) : nullptr;
}

// ---- Clearing, window transform ----------------------------------------------------------

void GLAPIENTRY glClear(GLbitfield mask) {
    withContext([&](Context& c) { c.clear(mask); });
}
void GLAPIENTRY glClearColor(GLclampf red, GLclampf green, GLclampf blue, GLclampf alpha) {
    withContext([&](Context& c) { c.clearColor(red, green, blue, alpha); });
}
void GLAPIENTRY glClearDepth(GLclampd depth) {
    withContext([&](Context& c) { c.clearDepth(depth); });
}
void GLAPIENTRY glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
    withContext([&](Context& c) { c.viewport(x, y, width, height); });
}
void GLAPIENTRY glDepthRange(GLclampd near_val, GLclampd far_val) {
    withContext([&](Context& c) { c.depthRange(near_val, far_val); });
}
void GLAPIENTRY glScissor(GLint x, GLint y, GLsizei width, GLsizei height) {
    withContext([&](Context& c) { c.scissor(x, y, width, height); });
}

// ---- Capabilities and fixed-function state -----------------------------------------------

void GLAPIENTRY glEnable(GLenum cap) {
    withContext([&](Context& c) { c.enable(cap, true); });
}
void GLAPIENTRY glDisable(GLenum cap) {
    withContext([&](Context& c) { c.enable(cap, false); });
}
GLboolean GLAPIENTRY glIsEnabled(GLenum cap) {
    Context* ctx = currentContext();
    return ctx && ctx->isEnabled(cap) ? GL_TRUE : GL_FALSE;
}
void GLAPIENTRY glDepthFunc(GLenum func) {
    withContext([&](Context& c) { c.depthFunc(func); });
}
void GLAPIENTRY glDepthMask(GLboolean flag) {
    withContext([&](Context& c) { c.depthMask(flag != GL_FALSE); });
}
void GLAPIENTRY glColorMask(GLboolean red, GLboolean green, GLboolean blue, GLboolean alpha) {
    withContext([&](Context& c) {
        c.colorMask(red != GL_FALSE, green != GL_FALSE, blue != GL_FALSE, alpha != GL_FALSE);
    });
}
void GLAPIENTRY glBlendFunc(GLenum sfactor, GLenum dfactor) {
    withContext([&](Context& c) { c.blendFunc(sfactor, dfactor); });
}
void GLAPIENTRY glBlendEquation(GLenum mode) {
    withContext([&](Context& c) { c.blendEquation(mode); });
}
void GLAPIENTRY glCullFace(GLenum mode) {
    withContext([&](Context& c) { c.cullFace(mode); });
}
void GLAPIENTRY glFrontFace(GLenum mode) {
    withContext([&](Context& c) { c.frontFace(mode); });
}
void GLAPIENTRY glShadeModel(GLenum mode) {
    withContext([&](Context& c) { c.shadeModel(mode); });
}
void GLAPIENTRY glLineWidth(GLfloat width) {
    withContext([&](Context& c) { c.lineWidth(width); });
}
void GLAPIENTRY glPointSize(GLfloat size) {
    withContext([&](Context& c) { c.pointSize(size); });
}
void GLAPIENTRY glPolygonMode(GLenum face, GLenum mode) {
    withContext([&](Context& c) { c.polygonMode(face, mode); });
}
void GLAPIENTRY glPolygonOffset(GLfloat factor, GLfloat units) {
    withContext([&](Context& c) { c.polygonOffset(factor, units); });
}

// ---- Matrices ----------------------------------------------------------------------------

void GLAPIENTRY glMatrixMode(GLenum mode) {
    withContext([&](Context& c) { c.matrixMode(mode); });
}
void GLAPIENTRY glLoadIdentity(void) {
    withContext([](Context& c) { c.loadIdentity(); });
}
void GLAPIENTRY glLoadMatrixf(const GLfloat* m) {
    withContext([&](Context& c) { c.loadMatrix(toMat4(m)); });
}
void GLAPIENTRY glLoadMatrixd(const GLdouble* m) {
    withContext([&](Context& c) { c.loadMatrix(toMat4(m)); });
}
void GLAPIENTRY glMultMatrixf(const GLfloat* m) {
    withContext([&](Context& c) { c.multMatrix(toMat4(m)); });
}
void GLAPIENTRY glMultMatrixd(const GLdouble* m) {
    withContext([&](Context& c) { c.multMatrix(toMat4(m)); });
}
void GLAPIENTRY glPushMatrix(void) {
    withContext([](Context& c) { c.pushMatrix(); });
}
void GLAPIENTRY glPopMatrix(void) {
    withContext([](Context& c) { c.popMatrix(); });
}
void GLAPIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
    withContext([&](Context& c) { c.translate(x, y, z); });
}
void GLAPIENTRY glTranslated(GLdouble x, GLdouble y, GLdouble z) {
    withContext([&](Context& c) { c.translate(float(x), float(y), float(z)); });
}
void GLAPIENTRY glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) {
    withContext([&](Context& c) { c.rotate(angle, x, y, z); });
}
void GLAPIENTRY glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z) {
    withContext([&](Context& c) { c.rotate(float(angle), float(x), float(y), float(z)); });
}
void GLAPIENTRY glScalef(GLfloat x, GLfloat y, GLfloat z) {
    withContext([&](Context& c) { c.scale(x, y, z); });
}
void GLAPIENTRY glScaled(GLdouble x, GLdouble y, GLdouble z) {
    withContext([&](Context& c) { c.scale(float(x), float(y), float(z)); });
}
void GLAPIENTRY glFrustum(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top,
                          GLdouble near_val, GLdouble far_val) {
    withContext([&](Context& c) { c.frustum(left, right, bottom, top, near_val, far_val); });
}
void GLAPIENTRY glOrtho(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top,
                        GLdouble near_val, GLdouble far_val) {
    withContext([&](Context& c) { c.ortho(left, right, bottom, top, near_val, far_val); });
}

// ---- Immediate mode ----------------------------------------------------------------------

void GLAPIENTRY glBegin(GLenum mode) {
    withContext([&](Context& c) { c.begin(mode); });
}
void GLAPIENTRY glEnd(void) {
    withContext([](Context& c) { c.end(); });
}

void GLAPIENTRY glVertex2f(GLfloat x, GLfloat y) {
    withContext([&](Context& c) { c.vertex(x, y, 0.0f, 1.0f); });
}
void GLAPIENTRY glVertex3f(GLfloat x, GLfloat y, GLfloat z) {
    withContext([&](Context& c) { c.vertex(x, y, z, 1.0f); });
}
void GLAPIENTRY glVertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
    withContext([&](Context& c) { c.vertex(x, y, z, w); });
}
void GLAPIENTRY glVertex2d(GLdouble x, GLdouble y) { glVertex2f(GLfloat(x), GLfloat(y)); }
void GLAPIENTRY glVertex3d(GLdouble x, GLdouble y, GLdouble z) {
    glVertex3f(GLfloat(x), GLfloat(y), GLfloat(z));
}
void GLAPIENTRY glVertex2i(GLint x, GLint y) { glVertex2f(GLfloat(x), GLfloat(y)); }
void GLAPIENTRY glVertex3i(GLint x, GLint y, GLint z) {
    glVertex3f(GLfloat(x), GLfloat(y), GLfloat(z));
}
void GLAPIENTRY glVertex2fv(const GLfloat* v) { glVertex2f(v[0], v[1]); }
void GLAPIENTRY glVertex3fv(const GLfloat* v) { glVertex3f(v[0], v[1], v[2]); }
void GLAPIENTRY glVertex4fv(const GLfloat* v) { glVertex4f(v[0], v[1], v[2], v[3]); }
void GLAPIENTRY glVertex2dv(const GLdouble* v) { glVertex2d(v[0], v[1]); }
void GLAPIENTRY glVertex3dv(const GLdouble* v) { glVertex3d(v[0], v[1], v[2]); }
void GLAPIENTRY glVertex2iv(const GLint* v) { glVertex2i(v[0], v[1]); }
void GLAPIENTRY glVertex3iv(const GLint* v) { glVertex3i(v[0], v[1], v[2]); }

void GLAPIENTRY glColor3f(GLfloat red, GLfloat green, GLfloat blue) {
    withContext([&](Context& c) { c.color(red, green, blue, 1.0f); });
}
void GLAPIENTRY glColor4f(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
    withContext([&](Context& c) { c.color(red, green, blue, alpha); });
}
void GLAPIENTRY glColor3d(GLdouble red, GLdouble green, GLdouble blue) {
    glColor3f(GLfloat(red), GLfloat(green), GLfloat(blue));
}
void GLAPIENTRY glColor3ub(GLubyte red, GLubyte green, GLubyte blue) {
    glColor3f(ubToFloat(red), ubToFloat(green), ubToFloat(blue));
}
void GLAPIENTRY glColor4ub(GLubyte red, GLubyte green, GLubyte blue, GLubyte alpha) {
    glColor4f(ubToFloat(red), ubToFloat(green), ubToFloat(blue), ubToFloat(alpha));
}
void GLAPIENTRY glColor3fv(const GLfloat* v) { glColor3f(v[0], v[1], v[2]); }
void GLAPIENTRY glColor4fv(const GLfloat* v) { glColor4f(v[0], v[1], v[2], v[3]); }
void GLAPIENTRY glColor3dv(const GLdouble* v) { glColor3d(v[0], v[1], v[2]); }
void GLAPIENTRY glColor3ubv(const GLubyte* v) { glColor3ub(v[0], v[1], v[2]); }
void GLAPIENTRY glColor4ubv(const GLubyte* v) { glColor4ub(v[0], v[1], v[2], v[3]); }

}  // extern "C"
