// SPDX-License-Identifier: MIT
// Records the GL calls that GLU makes. Built twice from this one source: glu_trace_mesa links
// Mesa's libGLU, glu_trace_softgl compiles softgl's src/gl/glu*.cpp in. Either way this file
// defines the gl* entry points GLU calls as recording stubs, and the executable exports them
// (ENABLE_EXPORTS = -rdynamic): the dynamic linker searches the executable before libGLU's own
// dependency (libOpenGL.so.0), so libGLU's undefined gl* references bind to these stubs.
// main() runs the cases of one group of glu_trace_cases.h (all groups without an argument)
// and prints to stdout one line per GL call, floats as exact hex (%a), under a "== NAME"
// header per case; glu_trace_test.cpp compares the two programs' outputs.
#include <GL/gl.h>
#include <GL/glu.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "glu_trace_cases.h"

namespace {

std::FILE* const out = stdout;
int stubCalls = 0;  // a check that interposition works: the stubs must see calls

void line(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
void line(const char* fmt, ...) {
    va_list args;
    va_start(args, fmt);
    std::vfprintf(out, fmt, args);
    va_end(args);
    std::fputc('\n', out);
    ++stubCalls;
}

template <typename T>
void matrixLine(const char* name, const T* m) {
    std::fprintf(out, "%s", name);
    for (int i = 0; i < 16; ++i) std::fprintf(out, " %a", double(m[i]));
    std::fputc('\n', out);
    ++stubCalls;
}

}  // namespace

extern "C" {

// The entry points libGLU's quadric and matrix code may call (nm -D libGLU.so.1 | grep ' U gl').
GLAPI void GLAPIENTRY glBegin(GLenum mode) { line("Begin %u", mode); }
GLAPI void GLAPIENTRY glEnd(void) { line("End"); }
GLAPI void GLAPIENTRY glVertex2f(GLfloat x, GLfloat y) { line("Vertex2f %a %a", x, y); }
GLAPI void GLAPIENTRY glVertex2fv(const GLfloat* v) { line("Vertex2f %a %a", v[0], v[1]); }
GLAPI void GLAPIENTRY glVertex3f(GLfloat x, GLfloat y, GLfloat z) {
    line("Vertex3f %a %a %a", x, y, z);
}
GLAPI void GLAPIENTRY glVertex3fv(const GLfloat* v) { glVertex3f(v[0], v[1], v[2]); }
GLAPI void GLAPIENTRY glNormal3f(GLfloat x, GLfloat y, GLfloat z) {
    line("Normal3f %a %a %a", x, y, z);
}
GLAPI void GLAPIENTRY glNormal3fv(const GLfloat* v) { glNormal3f(v[0], v[1], v[2]); }
GLAPI void GLAPIENTRY glTexCoord2f(GLfloat s, GLfloat t) { line("TexCoord2f %a %a", s, t); }
GLAPI void GLAPIENTRY glColor3f(GLfloat r, GLfloat g, GLfloat b) {
    line("Color3f %a %a %a", r, g, b);
}
GLAPI void GLAPIENTRY glMultMatrixd(const GLdouble* m) { matrixLine("MultMatrix", m); }
GLAPI void GLAPIENTRY glMultMatrixf(const GLfloat* m) { matrixLine("MultMatrix", m); }
GLAPI void GLAPIENTRY glTranslated(GLdouble x, GLdouble y, GLdouble z) {
    line("Translate %a %a %a", x, y, z);
}
GLAPI void GLAPIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
    line("Translate %a %a %a", x, y, z);
}
GLAPI void GLAPIENTRY glScaled(GLdouble x, GLdouble y, GLdouble z) {
    line("Scale %a %a %a", x, y, z);
}
GLAPI void GLAPIENTRY glScalef(GLfloat x, GLfloat y, GLfloat z) { line("Scale %a %a %a", x, y, z); }
GLAPI void GLAPIENTRY glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n,
                              GLdouble f) {
    line("Ortho %a %a %a %a %a %a", l, r, b, t, n, f);
}
GLAPI void GLAPIENTRY glPolygonMode(GLenum face, GLenum mode) {
    line("PolygonMode %u %u", face, mode);
}
GLAPI void GLAPIENTRY glEnable(GLenum cap) { line("Enable %u", cap); }
GLAPI void GLAPIENTRY glDisable(GLenum cap) { line("Disable %u", cap); }
GLAPI void GLAPIENTRY glPushAttrib(GLbitfield mask) { line("PushAttrib %u", mask); }
GLAPI void GLAPIENTRY glPopAttrib(void) { line("PopAttrib"); }

}  // extern "C"

namespace {

using sgl::glutrace::QuadricCase;
using sgl::glutrace::Shape;

void GLAPIENTRY errorCallback(GLenum error) { line("Error %u", error); }

void runQuadric(const QuadricCase& c) {
    GLUquadric* q = gluNewQuadric();
    if (!q) {
        line("gluNewQuadric failed");
        return;
    }
    if (c.errorCallback) gluQuadricCallback(q, GLU_ERROR, _GLUfuncptr(errorCallback));
    gluQuadricDrawStyle(q, c.drawStyle);
    gluQuadricNormals(q, c.normals);
    gluQuadricOrientation(q, c.orientation);
    gluQuadricTexture(q, c.texture ? GL_TRUE : GL_FALSE);
    if (c.badEnum == GLU_FILL) gluQuadricDrawStyle(q, GLU_SMOOTH);
    if (c.badEnum == GLU_SMOOTH) gluQuadricNormals(q, GLU_FILL);
    if (c.badEnum == GLU_OUTSIDE) gluQuadricOrientation(q, GLU_NONE);
    if (c.badEnum == GLU_ERROR) gluQuadricCallback(q, GLU_ERROR + 1, nullptr);
    switch (c.shape) {
        case Shape::Sphere:
            gluSphere(q, c.a, c.slices, c.stacks);
            break;
        case Shape::Cylinder:
            gluCylinder(q, c.a, c.b, c.c, c.slices, c.stacks);
            break;
        case Shape::Disk:
            gluDisk(q, c.a, c.b, c.slices, c.stacks);
            break;
        case Shape::PartialDisk:
            gluPartialDisk(q, c.a, c.b, c.slices, c.stacks, c.c, c.d);
            break;
    }
    gluDeleteQuadric(q);
}

void runMatrices() {
    gluPerspective(60.0, 4.0 / 3.0, 0.1, 100.0);
    gluPerspective(90.0, 1.0, 1.0, 2.0);
    gluPerspective(17.5, 0.3, 0.01, 1e4);
    gluPerspective(60.0, 1.0, 1.0, 1.0);  // zNear == zFar: nothing
    gluPerspective(0.0, 1.0, 1.0, 2.0);   // sin(0) == 0: nothing
    gluPerspective(60.0, 0.0, 1.0, 2.0);  // aspect 0: nothing
    gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0);
    gluLookAt(1, 2, 3, -0.5, 0.25, 0.1, 0.1, 1, 0.2);
    gluLookAt(3, 3, 3, 0, 0, 0, 0, 0, 1);
    gluLookAt(1e3, -20, 7, 4, 4, 4, 0, -1, 0);
    gluOrtho2D(0, 640, 0, 480);
    gluOrtho2D(-1.5, 2.5, 3, -3);
    GLint viewport[4] = {10, 20, 640, 480};
    gluPickMatrix(100, 200, 5, 5, viewport);
    gluPickMatrix(0.5, 479.5, 1, 3, viewport);
    gluPickMatrix(100, 200, 0, 5, viewport);   // delX <= 0: nothing
    gluPickMatrix(100, 200, 5, -1, viewport);  // delY <= 0: nothing
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-10.0, 10.0);
    for (int i = 0; i < 20; ++i) {
        const double e[3] = {u(rng), u(rng), u(rng)};
        const double c[3] = {u(rng), u(rng), u(rng)};
        const double up[3] = {u(rng), u(rng), u(rng)};
        gluLookAt(e[0], e[1], e[2], c[0], c[1], c[2], up[0], up[1], up[2]);
        gluPerspective(1.0 + std::abs(u(rng)) * 17.0, 0.1 + std::abs(u(rng)), 0.05,
                       1.0 + std::abs(u(rng)) * 100.0);
    }
}

void projectLine(const char* what, GLint ok, const double* v, int n) {
    std::fprintf(out, "%s %d", what, int(ok));
    if (ok)
        for (int i = 0; i < n; ++i) std::fprintf(out, " %a", v[i]);
    std::fputc('\n', out);
}

void runProject() {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const GLint view[4] = {3, -7, 320, 200};
    for (int i = 0; i < 30; ++i) {
        double model[16], proj[16];
        for (double& m : model) m = u(rng);
        for (double& m : proj) m = u(rng);
        double r[4];
        GLint ok = gluProject(u(rng), u(rng), u(rng), model, proj, view, &r[0], &r[1], &r[2]);
        projectLine("Project", ok, r, 3);
        ok = gluUnProject(u(rng) * 300, u(rng) * 200, u(rng), model, proj, view, &r[0], &r[1],
                          &r[2]);
        projectLine("UnProject", ok, r, 3);
        ok = gluUnProject4(u(rng) * 300, u(rng) * 200, u(rng), u(rng), model, proj, view, 0.1, 0.9,
                           &r[0], &r[1], &r[2], &r[3]);
        projectLine("UnProject4", ok, r, 4);
    }
    // w == 0 after the transform: a zero projection.
    const double zero[16] = {};
    const double ident[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    double r[4];
    projectLine("ProjectW0", gluProject(1, 2, 3, ident, zero, view, &r[0], &r[1], &r[2]), r, 3);
    // Singular: zero matrix and a matrix with two equal rows.
    projectLine("UnProjectSingular",
                gluUnProject(1, 2, 0.5, ident, zero, view, &r[0], &r[1], &r[2]), r, 3);
    const double twoRows[16] = {1, 2, 1, 0, 3, 4, 3, 0, 5, 6, 5, 0, 7, 8, 7, 1};
    projectLine("UnProjectSingular2",
                gluUnProject(1, 2, 0.5, ident, twoRows, view, &r[0], &r[1], &r[2]), r, 3);
    projectLine("UnProject4Singular",
                gluUnProject4(1, 2, 0.5, 1, zero, ident, view, 0, 1, &r[0], &r[1], &r[2], &r[3]), r,
                4);
}

void runErrorStrings() {
    std::vector<GLenum> codes = {GL_NO_ERROR,
                                 GL_INVALID_ENUM,
                                 GL_INVALID_VALUE,
                                 GL_INVALID_OPERATION,
                                 GL_STACK_OVERFLOW,
                                 GL_STACK_UNDERFLOW,
                                 GL_OUT_OF_MEMORY,
                                 0x8031 /* GL_TABLE_TOO_LARGE */,
                                 0x0506 /* GL_INVALID_FRAMEBUFFER_OPERATION */,
                                 GLU_INVALID_ENUM,
                                 GLU_INVALID_VALUE,
                                 GLU_OUT_OF_MEMORY,
                                 GLU_INCOMPATIBLE_GL_VERSION,
                                 GLU_INVALID_OPERATION,
                                 1,
                                 0x0507,
                                 0xFFFFFFFFu,
                                 100899,
                                 100905,
                                 100150,
                                 100159,
                                 100250,
                                 100288};
    for (GLenum e = GLU_TESS_ERROR1; e <= GLU_TESS_ERROR8; ++e) codes.push_back(e);
    for (GLenum e = GLU_NURBS_ERROR1; e <= GLU_NURBS_ERROR37; ++e) codes.push_back(e);
    for (GLenum e : codes) {
        const GLubyte* s = gluErrorString(e);
        if (s)
            std::fprintf(out, "ErrorString %u \"%s\"\n", e, reinterpret_cast<const char*>(s));
        else
            std::fprintf(out, "ErrorString %u (null)\n", e);
    }
}

void runGetString() {
    // GLU_EXTENSIONS differs on purpose (softgl has no tessellator/NURBS): not printed.
    for (GLenum name : {GLenum(GLU_VERSION), GLenum(GL_VENDOR), GLenum(0)}) {
        const GLubyte* s = gluGetString(name);
        std::fprintf(out, "GetString %u %s\n", name,
                     s ? reinterpret_cast<const char*>(s) : "(null)");
    }
}

void runCheckExtension() {
    const char* names[] = {"GL_A", "GL_B", "GL_AB", "GL_", "", "GL_A ", "GL_C", "B"};
    const char* lists[] = {"GL_A GL_B", "GL_AB",       "GL_A",         " GL_B  GL_C ",
                           "",          "GL_ABC GL_A", "GL_BGL_A GL_C"};
    for (const char* n : names)
        for (const char* l : lists)
            std::fprintf(out, "CheckExtension \"%s\" \"%s\" %d\n", n, l,
                         int(gluCheckExtension(reinterpret_cast<const GLubyte*>(n),
                                               reinterpret_cast<const GLubyte*>(l))));
}

}  // namespace

/// glu_trace_X [GROUP]: prints the cases of GROUP (all without one) to stdout.
int main(int argc, char** argv) {
    const std::string group = argc > 1 ? argv[1] : "";
    auto wanted = [&](const std::string& g) { return group.empty() || group == g; };
    bool any = false;
    for (const QuadricCase& c : sgl::glutrace::quadricCases()) {
        if (!wanted(c.group)) continue;
        std::fprintf(out, "== %s\n", c.name.c_str());
        runQuadric(c);
        any = true;
    }
    const std::pair<const char*, void (*)()> others[] = {{"matrices", runMatrices},
                                                         {"project", runProject},
                                                         {"error_strings", runErrorStrings},
                                                         {"get_string", runGetString},
                                                         {"check_extension", runCheckExtension}};
    for (const auto& [name, run] : others) {
        if (!wanted(name)) continue;
        std::fprintf(out, "== %s\n", name);
        run();
        any = true;
    }
    if (!any) {
        std::fprintf(stderr, "no group named %s\n", group.c_str());
        return 2;
    }
    // The quadric groups must reach the stubs (else libGLU called the real GL instead).
    if (stubCalls == 0 && group != "error_strings" && group != "get_string" &&
        group != "check_extension" && group != "project") {
        std::fprintf(stderr, "no GL call reached the stubs: interposition failed\n");
        return 3;
    }
    return std::fflush(out) == 0 ? 0 : 2;
}
