// SPDX-License-Identifier: MIT
// The GL 1.x C entry points of the core state, matrices, immediate mode, display lists,
// lighting, fog, client arrays and buffer objects, with exactly the signatures of the
// system's <GL/gl.h> (and <GL/glext.h> for the GL 1.2-1.5 additions). Each forwards to a
// Context method through gl/dispatch.h, which compiles it into the display list being
// built (command) or runs it at once (immediate, the commands GL 1.5 §5.4 never compiles).
// Pointer arguments are read into values before a command is recorded. Without a current
// context every call is a no-op and queries return 0 / null. Nothing is thrown across this
// boundary. Vertex attribute variants are in api_vertex.cpp, textures in api_texture.cpp.
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "gl/dispatch.h"

using sgl::mat4;
using sgl::gl::command;
using sgl::gl::Context;
using sgl::gl::immediate;

namespace {

template <typename T>
mat4 toMat4(const T* m, bool transpose = false) {
    mat4 r;
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) r[c][k] = float(transpose ? m[k * 4 + c] : m[c * 4 + k]);
    return r;
}

/// How many values a glLight / glMaterial / glLightModel / glFog vector parameter holds
/// (1 for the scalar ones); unknown names read one value and fail validation.
int paramCount(GLenum pname) {
    switch (pname) {
        case GL_AMBIENT:
        case GL_DIFFUSE:
        case GL_SPECULAR:
        case GL_POSITION:
        case GL_EMISSION:
        case GL_AMBIENT_AND_DIFFUSE:
        case GL_LIGHT_MODEL_AMBIENT:
        case GL_FOG_COLOR:
            return 4;
        case GL_SPOT_DIRECTION:
        case GL_COLOR_INDEXES:
            return 3;
        default:
            return 1;
    }
}

/// The parameters of a vector call, copied (so the command owns them).
template <typename T>
std::array<float, 4> readParams(GLenum pname, const T* p, bool colorInts) {
    std::array<float, 4> v{0, 0, 0, 0};
    const int n = paramCount(pname);
    for (int i = 0; i < n; ++i) {
        // GL 1.5 §2.14.2: integer colour components map linearly, the most positive integer
        // to 1.0 and the most negative to -1.0 (table 2.9); other integers convert directly.
        if constexpr (std::is_integral_v<T>)
            v[size_t(i)] = colorInts && n == 4 && pname != GL_POSITION
                               ? float((2.0 * double(p[i]) + 1.0) / 4294967295.0)
                               : float(p[i]);
        else
            v[size_t(i)] = float(p[i]);
    }
    return v;
}

/// A glGetLight / glGetMaterial value read as an integer (GL 1.5 §6.1.3 with §6.1.2, and
/// the glGetLight man page): colours (AMBIENT, DIFFUSE, SPECULAR, EMISSION) map [-1, 1]
/// linearly onto the full integer range, 1.0 to the most positive; everything else
/// (positions, directions, exponents, cutoffs, attenuations, shininess, colour indices)
/// rounds to the nearest integer. Out-of-range values clamp; NaN reads 0.
GLint lightValueAsInt(GLenum pname, float v) {
    const bool color =
        pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR || pname == GL_EMISSION;
    double x = color ? (4294967295.0 * double(v) - 1.0) / 2.0 : double(v);
    if (std::isnan(x)) return 0;
    x = std::round(x);
    return GLint(std::clamp(x, double(std::numeric_limits<GLint>::min()),
                            double(std::numeric_limits<GLint>::max())));
}

}  // namespace

extern "C" {

// ---- Errors, flush, queries --------------------------------------------------------------

GLenum GLAPIENTRY glGetError(void) {
    return immediate([](Context& c) { return c.getError(); }, GLenum(GL_NO_ERROR));
}
// GL 1.5 §2.6.3: glFlush / glFinish between glBegin and glEnd are INVALID_OPERATION.
void GLAPIENTRY glFlush(void) {
    immediate([](Context& c) {
        if (c.outside()) c.flush();
    });
}
void GLAPIENTRY glFinish(void) {
    immediate([](Context& c) {
        if (c.outside()) c.finish();
    });
}
void GLAPIENTRY glGetBooleanv(GLenum pname, GLboolean* params) {
    immediate([&](Context& c) { c.getBooleanv(pname, params); });
}
void GLAPIENTRY glGetIntegerv(GLenum pname, GLint* params) {
    immediate([&](Context& c) { c.getIntegerv(pname, params); });
}
void GLAPIENTRY glGetFloatv(GLenum pname, GLfloat* params) {
    immediate([&](Context& c) { c.getFloatv(pname, params); });
}
void GLAPIENTRY glGetDoublev(GLenum pname, GLdouble* params) {
    immediate([&](Context& c) { c.getDoublev(pname, params); });
}
const GLubyte* GLAPIENTRY glGetString(GLenum name) {
    return immediate([&](Context& c) { return c.getString(name); },
                     static_cast<const GLubyte*>(nullptr));
}
GLboolean GLAPIENTRY glIsEnabled(GLenum cap) {
    return immediate(
        [&](Context& c) { return c.isEnabled(cap) ? GLboolean(GL_TRUE) : GLboolean(GL_FALSE); },
        GLboolean(GL_FALSE));
}
void GLAPIENTRY glGetPointerv(GLenum pname, GLvoid** params) {
    immediate([&](Context& c) { c.getPointerv(pname, params); });
}

// ---- Clearing, window transform ----------------------------------------------------------

void GLAPIENTRY glClear(GLbitfield mask) {
    command([=](Context& c) { c.clear(mask); });
}
void GLAPIENTRY glClearColor(GLclampf red, GLclampf green, GLclampf blue, GLclampf alpha) {
    command([=](Context& c) { c.clearColor(red, green, blue, alpha); });
}
void GLAPIENTRY glClearDepth(GLclampd depth) {
    command([=](Context& c) { c.clearDepth(depth); });
}
void GLAPIENTRY glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
    command([=](Context& c) { c.viewport(x, y, width, height); });
}
void GLAPIENTRY glDepthRange(GLclampd near_val, GLclampd far_val) {
    command([=](Context& c) { c.depthRange(near_val, far_val); });
}
void GLAPIENTRY glScissor(GLint x, GLint y, GLsizei width, GLsizei height) {
    command([=](Context& c) { c.scissor(x, y, width, height); });
}

// ---- Capabilities and fixed-function state -----------------------------------------------

void GLAPIENTRY glEnable(GLenum cap) {
    command([=](Context& c) { c.enable(cap, true); });
}
void GLAPIENTRY glDisable(GLenum cap) {
    command([=](Context& c) { c.enable(cap, false); });
}
void GLAPIENTRY glDepthFunc(GLenum func) {
    command([=](Context& c) { c.depthFunc(func); });
}
void GLAPIENTRY glDepthMask(GLboolean flag) {
    command([=](Context& c) { c.depthMask(flag != GL_FALSE); });
}
void GLAPIENTRY glColorMask(GLboolean red, GLboolean green, GLboolean blue, GLboolean alpha) {
    command([=](Context& c) {
        c.colorMask(red != GL_FALSE, green != GL_FALSE, blue != GL_FALSE, alpha != GL_FALSE);
    });
}
void GLAPIENTRY glBlendFunc(GLenum sfactor, GLenum dfactor) {
    command([=](Context& c) { c.blendFunc(sfactor, dfactor); });
}
void GLAPIENTRY glBlendFuncSeparate(GLenum sfactorRGB, GLenum dfactorRGB, GLenum sfactorAlpha,
                                    GLenum dfactorAlpha) {
    command([=](Context& c) {
        c.blendFuncSeparate(sfactorRGB, dfactorRGB, sfactorAlpha, dfactorAlpha);
    });
}
void GLAPIENTRY glBlendEquation(GLenum mode) {
    command([=](Context& c) { c.blendEquation(mode); });
}
void GLAPIENTRY glBlendColor(GLclampf red, GLclampf green, GLclampf blue, GLclampf alpha) {
    command([=](Context& c) { c.blendColor(red, green, blue, alpha); });
}
void GLAPIENTRY glAlphaFunc(GLenum func, GLclampf ref) {
    command([=](Context& c) { c.alphaFunc(func, ref); });
}
void GLAPIENTRY glCullFace(GLenum mode) {
    command([=](Context& c) { c.cullFace(mode); });
}
void GLAPIENTRY glFrontFace(GLenum mode) {
    command([=](Context& c) { c.frontFace(mode); });
}
void GLAPIENTRY glShadeModel(GLenum mode) {
    command([=](Context& c) { c.shadeModel(mode); });
}
void GLAPIENTRY glLineWidth(GLfloat width) {
    command([=](Context& c) { c.lineWidth(width); });
}
void GLAPIENTRY glPointSize(GLfloat size) {
    command([=](Context& c) { c.pointSize(size); });
}
void GLAPIENTRY glPolygonMode(GLenum face, GLenum mode) {
    command([=](Context& c) { c.polygonMode(face, mode); });
}
void GLAPIENTRY glPolygonOffset(GLfloat factor, GLfloat units) {
    command([=](Context& c) { c.polygonOffset(factor, units); });
}
void GLAPIENTRY glHint(GLenum target, GLenum mode) {
    command([=](Context& c) { c.hint(target, mode); });
}

// ---- Matrices ----------------------------------------------------------------------------

void GLAPIENTRY glMatrixMode(GLenum mode) {
    command([=](Context& c) { c.matrixMode(mode); });
}
void GLAPIENTRY glLoadIdentity(void) {
    command([](Context& c) { c.loadIdentity(); });
}
void GLAPIENTRY glLoadMatrixf(const GLfloat* m) {
    command([m = toMat4(m)](Context& c) { c.loadMatrix(m); });
}
void GLAPIENTRY glLoadMatrixd(const GLdouble* m) {
    command([m = toMat4(m)](Context& c) { c.loadMatrix(m); });
}
void GLAPIENTRY glMultMatrixf(const GLfloat* m) {
    command([m = toMat4(m)](Context& c) { c.multMatrix(m); });
}
void GLAPIENTRY glMultMatrixd(const GLdouble* m) {
    command([m = toMat4(m)](Context& c) { c.multMatrix(m); });
}
void GLAPIENTRY glLoadTransposeMatrixf(const GLfloat* m) {
    command([m = toMat4(m, true)](Context& c) { c.loadMatrix(m); });
}
void GLAPIENTRY glLoadTransposeMatrixd(const GLdouble* m) {
    command([m = toMat4(m, true)](Context& c) { c.loadMatrix(m); });
}
void GLAPIENTRY glMultTransposeMatrixf(const GLfloat* m) {
    command([m = toMat4(m, true)](Context& c) { c.multMatrix(m); });
}
void GLAPIENTRY glMultTransposeMatrixd(const GLdouble* m) {
    command([m = toMat4(m, true)](Context& c) { c.multMatrix(m); });
}
void GLAPIENTRY glPushMatrix(void) {
    command([](Context& c) { c.pushMatrix(); });
}
void GLAPIENTRY glPopMatrix(void) {
    command([](Context& c) { c.popMatrix(); });
}
void GLAPIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
    command([=](Context& c) { c.translate(x, y, z); });
}
void GLAPIENTRY glTranslated(GLdouble x, GLdouble y, GLdouble z) {
    glTranslatef(GLfloat(x), GLfloat(y), GLfloat(z));
}
void GLAPIENTRY glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) {
    command([=](Context& c) { c.rotate(angle, x, y, z); });
}
void GLAPIENTRY glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z) {
    glRotatef(GLfloat(angle), GLfloat(x), GLfloat(y), GLfloat(z));
}
void GLAPIENTRY glScalef(GLfloat x, GLfloat y, GLfloat z) {
    command([=](Context& c) { c.scale(x, y, z); });
}
void GLAPIENTRY glScaled(GLdouble x, GLdouble y, GLdouble z) {
    glScalef(GLfloat(x), GLfloat(y), GLfloat(z));
}
void GLAPIENTRY glFrustum(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top,
                          GLdouble near_val, GLdouble far_val) {
    command([=](Context& c) { c.frustum(left, right, bottom, top, near_val, far_val); });
}
void GLAPIENTRY glOrtho(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top,
                        GLdouble near_val, GLdouble far_val) {
    command([=](Context& c) { c.ortho(left, right, bottom, top, near_val, far_val); });
}

// ---- Immediate mode (attribute variants: api_vertex.cpp) ---------------------------------

void GLAPIENTRY glBegin(GLenum mode) {
    command([=](Context& c) { c.begin(mode); });
}
void GLAPIENTRY glEnd(void) {
    command([](Context& c) { c.end(); });
}

// ---- Display lists -----------------------------------------------------------------------

GLuint GLAPIENTRY glGenLists(GLsizei range) {
    return immediate([=](Context& c) { return c.genLists(range); }, GLuint(0));
}
void GLAPIENTRY glNewList(GLuint list, GLenum mode) {
    immediate([=](Context& c) { c.newList(list, mode); });
}
void GLAPIENTRY glEndList(void) {
    immediate([](Context& c) { c.endList(); });
}
void GLAPIENTRY glCallList(GLuint list) {
    command([=](Context& c) { c.callList(list); });
}
void GLAPIENTRY glCallLists(GLsizei n, GLenum type, const GLvoid* lists) {
    // The names are copied so that a compiled glCallLists owns them.
    int bytes = 0;
    switch (type) {
        case GL_BYTE:
        case GL_UNSIGNED_BYTE:
            bytes = 1;
            break;
        case GL_SHORT:
        case GL_UNSIGNED_SHORT:
        case GL_2_BYTES:
            bytes = 2;
            break;
        case GL_3_BYTES:
            bytes = 3;
            break;
        case GL_INT:
        case GL_UNSIGNED_INT:
        case GL_FLOAT:
        case GL_4_BYTES:
            bytes = 4;
            break;
        default:
            break;  // callLists reports INVALID_ENUM
    }
    std::vector<unsigned char> names;
    if (n > 0 && lists && bytes > 0) {
        const auto* p = static_cast<const unsigned char*>(lists);
        names.assign(p, p + size_t(n) * size_t(bytes));
    }
    command([=, names = std::move(names)](Context& c) {
        c.callLists(n, type, names.empty() ? nullptr : names.data());
    });
}
void GLAPIENTRY glDeleteLists(GLuint list, GLsizei range) {
    immediate([=](Context& c) { c.deleteLists(list, range); });
}
GLboolean GLAPIENTRY glIsList(GLuint list) {
    return immediate(
        [=](Context& c) { return c.isList(list) ? GLboolean(GL_TRUE) : GLboolean(GL_FALSE); },
        GLboolean(GL_FALSE));
}
void GLAPIENTRY glListBase(GLuint base) {
    command([=](Context& c) { c.listBase(base); });
}

// ---- Lighting and fog --------------------------------------------------------------------

void GLAPIENTRY glLightf(GLenum light, GLenum pname, GLfloat param) {
    command([=](Context& c) { c.light(light, pname, &param, 1); });
}
void GLAPIENTRY glLighti(GLenum light, GLenum pname, GLint param) {
    glLightf(light, pname, GLfloat(param));
}
void GLAPIENTRY glLightfv(GLenum light, GLenum pname, const GLfloat* params) {
    const auto v = readParams(pname, params, false);
    command([=](Context& c) { c.light(light, pname, v.data(), paramCount(pname)); });
}
void GLAPIENTRY glLightiv(GLenum light, GLenum pname, const GLint* params) {
    const auto v = readParams(pname, params, true);
    command([=](Context& c) { c.light(light, pname, v.data(), paramCount(pname)); });
}
void GLAPIENTRY glMaterialf(GLenum face, GLenum pname, GLfloat param) {
    command([=](Context& c) { c.material(face, pname, &param, 1); });
}
void GLAPIENTRY glMateriali(GLenum face, GLenum pname, GLint param) {
    glMaterialf(face, pname, GLfloat(param));
}
void GLAPIENTRY glMaterialfv(GLenum face, GLenum pname, const GLfloat* params) {
    const auto v = readParams(pname, params, false);
    command([=](Context& c) { c.material(face, pname, v.data(), paramCount(pname)); });
}
void GLAPIENTRY glMaterialiv(GLenum face, GLenum pname, const GLint* params) {
    const auto v = readParams(pname, params, pname != GL_COLOR_INDEXES);
    command([=](Context& c) { c.material(face, pname, v.data(), paramCount(pname)); });
}
void GLAPIENTRY glLightModelf(GLenum pname, GLfloat param) {
    command([=](Context& c) { c.lightModel(pname, &param, 1); });
}
void GLAPIENTRY glLightModeli(GLenum pname, GLint param) { glLightModelf(pname, GLfloat(param)); }
void GLAPIENTRY glLightModelfv(GLenum pname, const GLfloat* params) {
    const auto v = readParams(pname, params, false);
    command([=](Context& c) { c.lightModel(pname, v.data(), paramCount(pname)); });
}
void GLAPIENTRY glLightModeliv(GLenum pname, const GLint* params) {
    const auto v = readParams(pname, params, true);
    command([=](Context& c) { c.lightModel(pname, v.data(), paramCount(pname)); });
}
void GLAPIENTRY glColorMaterial(GLenum face, GLenum mode) {
    command([=](Context& c) { c.colorMaterial(face, mode); });
}
void GLAPIENTRY glGetLightfv(GLenum light, GLenum pname, GLfloat* params) {
    immediate([&](Context& c) { c.getLight(light, pname, params); });
}
void GLAPIENTRY glGetLightiv(GLenum light, GLenum pname, GLint* params) {
    immediate([&](Context& c) {
        GLfloat v[4];
        if (!c.getLight(light, pname, v)) return;
        for (int i = 0; i < paramCount(pname); ++i) params[i] = lightValueAsInt(pname, v[i]);
    });
}
void GLAPIENTRY glGetMaterialfv(GLenum face, GLenum pname, GLfloat* params) {
    immediate([&](Context& c) { c.getMaterial(face, pname, params); });
}
void GLAPIENTRY glGetMaterialiv(GLenum face, GLenum pname, GLint* params) {
    immediate([&](Context& c) {
        GLfloat v[4];
        if (!c.getMaterial(face, pname, v)) return;
        for (int i = 0; i < paramCount(pname); ++i) params[i] = lightValueAsInt(pname, v[i]);
    });
}
void GLAPIENTRY glFogf(GLenum pname, GLfloat param) {
    command([=](Context& c) { c.fog(pname, &param, 1); });
}
void GLAPIENTRY glFogi(GLenum pname, GLint param) { glFogf(pname, GLfloat(param)); }
void GLAPIENTRY glFogfv(GLenum pname, const GLfloat* params) {
    const auto v = readParams(pname, params, false);
    command([=](Context& c) { c.fog(pname, v.data(), paramCount(pname)); });
}
void GLAPIENTRY glFogiv(GLenum pname, const GLint* params) {
    const auto v = readParams(pname, params, true);
    command([=](Context& c) { c.fog(pname, v.data(), paramCount(pname)); });
}

// ---- Client arrays and buffer objects (GL 1.1 / 1.5) -------------------------------------

void GLAPIENTRY glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
    immediate([&](Context& c) { c.arrayPointer(GL_VERTEX_ARRAY, size, type, stride, ptr); });
}
void GLAPIENTRY glNormalPointer(GLenum type, GLsizei stride, const GLvoid* ptr) {
    immediate([&](Context& c) { c.arrayPointer(GL_NORMAL_ARRAY, 3, type, stride, ptr); });
}
void GLAPIENTRY glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
    immediate([&](Context& c) { c.arrayPointer(GL_COLOR_ARRAY, size, type, stride, ptr); });
}
void GLAPIENTRY glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
    immediate([&](Context& c) { c.arrayPointer(GL_TEXTURE_COORD_ARRAY, size, type, stride, ptr); });
}
void GLAPIENTRY glEdgeFlagPointer(GLsizei stride, const GLvoid* ptr) {
    immediate(
        [&](Context& c) { c.arrayPointer(GL_EDGE_FLAG_ARRAY, 1, GL_UNSIGNED_BYTE, stride, ptr); });
}
void GLAPIENTRY glEnableClientState(GLenum cap) {
    immediate([&](Context& c) { c.clientState(cap, true); });
}
void GLAPIENTRY glDisableClientState(GLenum cap) {
    immediate([&](Context& c) { c.clientState(cap, false); });
}
void GLAPIENTRY glInterleavedArrays(GLenum format, GLsizei stride, const GLvoid* pointer) {
    immediate([&](Context& c) { c.interleavedArrays(format, stride, pointer); });
}
// The array draws decide themselves about display-list compilation: they dereference the
// arrays at compile time (Context::drawArrays & co.).
void GLAPIENTRY glArrayElement(GLint i) {
    immediate([&](Context& c) { c.arrayElement(i); });
}
void GLAPIENTRY glDrawArrays(GLenum mode, GLint first, GLsizei count) {
    immediate([&](Context& c) { c.drawArrays(mode, first, count); });
}
void GLAPIENTRY glDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) {
    immediate([&](Context& c) { c.drawElements(mode, count, type, indices); });
}
void GLAPIENTRY glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count,
                                    GLenum type, const GLvoid* indices) {
    immediate([&](Context& c) { c.drawRangeElements(mode, start, end, count, type, indices); });
}
void GLAPIENTRY glGenBuffers(GLsizei n, GLuint* buffers) {
    immediate([&](Context& c) { c.genBuffers(n, buffers); });
}
void GLAPIENTRY glDeleteBuffers(GLsizei n, const GLuint* buffers) {
    immediate([&](Context& c) { c.deleteBuffers(n, buffers); });
}
GLboolean GLAPIENTRY glIsBuffer(GLuint buffer) {
    return immediate(
        [&](Context& c) { return c.isBuffer(buffer) ? GLboolean(GL_TRUE) : GLboolean(GL_FALSE); },
        GLboolean(GL_FALSE));
}
void GLAPIENTRY glBindBuffer(GLenum target, GLuint buffer) {
    immediate([&](Context& c) { c.bindBuffer(target, buffer); });
}
void GLAPIENTRY glBufferData(GLenum target, GLsizeiptr size, const void* data, GLenum usage) {
    immediate([&](Context& c) { c.bufferData(target, size, data, usage); });
}
void GLAPIENTRY glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const void* data) {
    immediate([&](Context& c) { c.bufferSubData(target, offset, size, data); });
}
void GLAPIENTRY glGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, void* data) {
    immediate([&](Context& c) { c.getBufferSubData(target, offset, size, data); });
}
void* GLAPIENTRY glMapBuffer(GLenum target, GLenum access) {
    return immediate([&](Context& c) { return c.mapBuffer(target, access); },
                     static_cast<void*>(nullptr));
}
GLboolean GLAPIENTRY glUnmapBuffer(GLenum target) {
    return immediate(
        [&](Context& c) {
            return c.unmapBuffer(target) ? GLboolean(GL_TRUE) : GLboolean(GL_FALSE);
        },
        GLboolean(GL_FALSE));
}
void GLAPIENTRY glGetBufferParameteriv(GLenum target, GLenum pname, GLint* params) {
    immediate([&](Context& c) { c.getBufferParameteriv(target, pname, params); });
}
void GLAPIENTRY glGetBufferPointerv(GLenum target, GLenum pname, void** params) {
    immediate([&](Context& c) { c.getBufferPointerv(target, pname, params); });
}

}  // extern "C"

// ---- Attribute stacks (GL 1.5 §6.1.14) -----------------------------------------------------

extern "C" {

void GLAPIENTRY glPushAttrib(GLbitfield mask) {
    command([=](Context& c) { c.pushAttrib(mask); });
}
void GLAPIENTRY glPopAttrib(void) {
    command([](Context& c) { c.popAttrib(); });
}
// The client stack is client state: never compiled into display lists (§5.4).
void GLAPIENTRY glPushClientAttrib(GLbitfield mask) {
    immediate([=](Context& c) { c.pushClientAttrib(mask); });
}
void GLAPIENTRY glPopClientAttrib(void) {
    immediate([](Context& c) { c.popClientAttrib(); });
}

}  // extern "C"
