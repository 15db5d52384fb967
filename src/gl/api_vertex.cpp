// SPDX-License-Identifier: MIT
// The vertex attribute entry points of GL 1.5 §2.7 in all their forms: glVertex{234}
// {sifd}(v), glColor{34}{b,ub,s,us,i,ui,f,d}(v), glNormal3{bsifd}(v), glTexCoord{1234}
// {sifd}(v), glEdgeFlag(v) and glRect{sifd}(v). Integer colours and normals convert as
// GL 1.5 table 2.9 says: unsigned c / (2^b - 1), signed (2c + 1) / (2^b - 1). Each is a
// display-list command (gl/dispatch.h).
#include <GL/gl.h>

#include "gl/dispatch.h"

using sgl::gl::command;
using sgl::gl::Context;

namespace {

// GL 1.5 table 2.9.
constexpr float norm(GLbyte c) { return (2.0f * float(c) + 1.0f) / 255.0f; }
constexpr float norm(GLubyte c) { return float(c) / 255.0f; }
constexpr float norm(GLshort c) { return (2.0f * float(c) + 1.0f) / 65535.0f; }
constexpr float norm(GLushort c) { return float(c) / 65535.0f; }
constexpr float norm(GLint c) { return float((2.0 * double(c) + 1.0) / 4294967295.0); }
constexpr float norm(GLuint c) { return float(double(c) / 4294967295.0); }
constexpr float norm(GLfloat c) { return c; }
constexpr float norm(GLdouble c) { return float(c); }

void vertex4(float x, float y, float z, float w) {
    command([=](Context& c) { c.vertex(x, y, z, w); });
}
void color4(float r, float g, float b, float a) {
    command([=](Context& c) { c.color(r, g, b, a); });
}
void normal3(float x, float y, float z) {
    command([=](Context& c) { c.normal(x, y, z); });
}
void texCoord4(float s, float t, float r, float q) {
    command([=](Context& c) { c.texCoord(s, t, r, q); });
}
void rect4(float x1, float y1, float x2, float y2) {
    command([=](Context& c) { c.rect(x1, y1, x2, y2); });
}

}  // namespace

// glVertex: components convert directly; missing z = 0, w = 1.
#define SGL_VERTEX(suffix, T)                                                                \
    void GLAPIENTRY glVertex2##suffix(T x, T y) { vertex4(float(x), float(y), 0.0f, 1.0f); } \
    void GLAPIENTRY glVertex3##suffix(T x, T y, T z) {                                       \
        vertex4(float(x), float(y), float(z), 1.0f);                                         \
    }                                                                                        \
    void GLAPIENTRY glVertex4##suffix(T x, T y, T z, T w) {                                  \
        vertex4(float(x), float(y), float(z), float(w));                                     \
    }                                                                                        \
    void GLAPIENTRY glVertex2##suffix##v(const T* v) {                                       \
        vertex4(float(v[0]), float(v[1]), 0.0f, 1.0f);                                       \
    }                                                                                        \
    void GLAPIENTRY glVertex3##suffix##v(const T* v) {                                       \
        vertex4(float(v[0]), float(v[1]), float(v[2]), 1.0f);                                \
    }                                                                                        \
    void GLAPIENTRY glVertex4##suffix##v(const T* v) {                                       \
        vertex4(float(v[0]), float(v[1]), float(v[2]), float(v[3]));                         \
    }

// glTexCoord: components convert directly; missing t = r = 0, q = 1.
#define SGL_TEXCOORD(suffix, T)                                                                  \
    void GLAPIENTRY glTexCoord1##suffix(T s) { texCoord4(float(s), 0.0f, 0.0f, 1.0f); }          \
    void GLAPIENTRY glTexCoord2##suffix(T s, T t) { texCoord4(float(s), float(t), 0.0f, 1.0f); } \
    void GLAPIENTRY glTexCoord3##suffix(T s, T t, T r) {                                         \
        texCoord4(float(s), float(t), float(r), 1.0f);                                           \
    }                                                                                            \
    void GLAPIENTRY glTexCoord4##suffix(T s, T t, T r, T q) {                                    \
        texCoord4(float(s), float(t), float(r), float(q));                                       \
    }                                                                                            \
    void GLAPIENTRY glTexCoord1##suffix##v(const T* v) {                                         \
        texCoord4(float(v[0]), 0.0f, 0.0f, 1.0f);                                                \
    }                                                                                            \
    void GLAPIENTRY glTexCoord2##suffix##v(const T* v) {                                         \
        texCoord4(float(v[0]), float(v[1]), 0.0f, 1.0f);                                         \
    }                                                                                            \
    void GLAPIENTRY glTexCoord3##suffix##v(const T* v) {                                         \
        texCoord4(float(v[0]), float(v[1]), float(v[2]), 1.0f);                                  \
    }                                                                                            \
    void GLAPIENTRY glTexCoord4##suffix##v(const T* v) {                                         \
        texCoord4(float(v[0]), float(v[1]), float(v[2]), float(v[3]));                           \
    }

// glColor: normalized per table 2.9; missing alpha = 1.
#define SGL_COLOR(suffix, T)                                                                     \
    void GLAPIENTRY glColor3##suffix(T r, T g, T b) { color4(norm(r), norm(g), norm(b), 1.0f); } \
    void GLAPIENTRY glColor4##suffix(T r, T g, T b, T a) {                                       \
        color4(norm(r), norm(g), norm(b), norm(a));                                              \
    }                                                                                            \
    void GLAPIENTRY glColor3##suffix##v(const T* v) {                                            \
        color4(norm(v[0]), norm(v[1]), norm(v[2]), 1.0f);                                        \
    }                                                                                            \
    void GLAPIENTRY glColor4##suffix##v(const T* v) {                                            \
        color4(norm(v[0]), norm(v[1]), norm(v[2]), norm(v[3]));                                  \
    }

// glNormal: signed integers normalized per table 2.9.
#define SGL_NORMAL(suffix, T)                                                                \
    void GLAPIENTRY glNormal3##suffix(T x, T y, T z) { normal3(norm(x), norm(y), norm(z)); } \
    void GLAPIENTRY glNormal3##suffix##v(const T* v) {                                       \
        normal3(norm(v[0]), norm(v[1]), norm(v[2]));                                         \
    }

#define SGL_RECT(suffix, T)                                            \
    void GLAPIENTRY glRect##suffix(T x1, T y1, T x2, T y2) {           \
        rect4(float(x1), float(y1), float(x2), float(y2));             \
    }                                                                  \
    void GLAPIENTRY glRect##suffix##v(const T* v1, const T* v2) {      \
        rect4(float(v1[0]), float(v1[1]), float(v2[0]), float(v2[1])); \
    }

extern "C" {

SGL_VERTEX(s, GLshort)
SGL_VERTEX(i, GLint)
SGL_VERTEX(f, GLfloat)
SGL_VERTEX(d, GLdouble)

SGL_TEXCOORD(s, GLshort)
SGL_TEXCOORD(i, GLint)
SGL_TEXCOORD(f, GLfloat)
SGL_TEXCOORD(d, GLdouble)

SGL_COLOR(b, GLbyte)
SGL_COLOR(ub, GLubyte)
SGL_COLOR(s, GLshort)
SGL_COLOR(us, GLushort)
SGL_COLOR(i, GLint)
SGL_COLOR(ui, GLuint)
SGL_COLOR(f, GLfloat)
SGL_COLOR(d, GLdouble)

SGL_NORMAL(b, GLbyte)
SGL_NORMAL(s, GLshort)
SGL_NORMAL(i, GLint)
SGL_NORMAL(f, GLfloat)
SGL_NORMAL(d, GLdouble)

SGL_RECT(s, GLshort)
SGL_RECT(i, GLint)
SGL_RECT(f, GLfloat)
SGL_RECT(d, GLdouble)

void GLAPIENTRY glEdgeFlag(GLboolean flag) {
    command([=](Context& c) { c.edgeFlag(flag != GL_FALSE); });
}
void GLAPIENTRY glEdgeFlagv(const GLboolean* flag) { glEdgeFlag(*flag); }

}  // extern "C"

#undef SGL_VERTEX
#undef SGL_TEXCOORD
#undef SGL_COLOR
#undef SGL_NORMAL
#undef SGL_RECT
