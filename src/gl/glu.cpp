// SPDX-License-Identifier: MIT
// GLU 1.3 matrix helpers, projection, and strings (GLU 1.3 §2, §4): gluPerspective, gluLookAt,
// gluOrtho2D, gluPickMatrix, gluProject, gluUnProject(4), gluErrorString, gluGetString and
// gluCheckExtension, with the exact signatures of <GL/glu.h>. Like GLU, these sit on top of
// the GL and call only public entry points (glMultMatrixd/f, glTranslatef/d, glScalef,
// glOrtho) on the current matrix stack; they keep no state. The quadrics are glu_quadric.cpp.
//
// The matrices are the spec's. Where the spec leaves the arithmetic open this follows Mesa's
// libGLU (double for gluPerspective, float for gluLookAt, the same operation order), so that
// the GL receives bit-identical matrices (checked by tests/glu/glu_trace_test.cpp).
#include <GL/gl.h>
#include <GL/glu.h>

#include <cmath>
#include <cstring>
#include <utility>

namespace {

constexpr double Pi = 3.14159265358979323846;

// ---- float 3-vectors for gluLookAt ---------------------------------------------------------

struct Vec3f {
    float x, y, z;
};

Vec3f cross(const Vec3f& a, const Vec3f& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// Scales v to unit length; a zero vector stays zero (gluLookAt then degenerates, as in GLU).
void normalize(Vec3f& v) {
    // sqrt in double of a float is the correctly rounded float sqrt after the cast.
    const float len = float(std::sqrt(double(v.x * v.x + v.y * v.y + v.z * v.z)));
    if (len == 0.0f) return;
    v.x /= len, v.y /= len, v.z /= len;
}

// ---- 4x4 double matrices, column-major as GL stores them (m[col * 4 + row]) ---------------

/// out = m * v for a column vector v.
void transform(const GLdouble m[16], const double v[4], double out[4]) {
    for (int r = 0; r < 4; ++r)
        out[r] = m[r] * v[0] + m[4 + r] * v[1] + m[8 + r] * v[2] + m[12 + r] * v[3];
}

/// out = a * b.
void multiply(const GLdouble a[16], const GLdouble b[16], double out[16]) {
    for (int c = 0; c < 4; ++c) transform(a, &b[c * 4], &out[c * 4]);
}

/// Inverts m by Gauss-Jordan elimination with partial pivoting, in double. Returns false for
/// a singular matrix (a zero pivot column); exactly dependent rows give exact zeros, since
/// subtracting an equal row (factor 1) is exact.
bool invert(const double m[16], double inv[16]) {
    double a[4][8];  // [row][col]: m | identity
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            a[r][c] = m[c * 4 + r];
            a[r][4 + c] = r == c ? 1.0 : 0.0;
        }
    for (int c = 0; c < 4; ++c) {
        int pivot = c;
        for (int r = c + 1; r < 4; ++r)
            if (std::fabs(a[r][c]) > std::fabs(a[pivot][c])) pivot = r;
        if (a[pivot][c] == 0.0 || !std::isfinite(a[pivot][c])) return false;
        if (pivot != c)
            for (int k = 0; k < 8; ++k) std::swap(a[c][k], a[pivot][k]);
        const double p = a[c][c];
        for (int k = 0; k < 8; ++k) a[c][k] /= p;
        for (int r = 0; r < 4; ++r) {
            if (r == c || a[r][c] == 0.0) continue;
            const double f = a[r][c];
            for (int k = 0; k < 8; ++k) a[r][k] -= f * a[c][k];
        }
    }
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) inv[c * 4 + r] = a[r][4 + c];
    return true;
}

/// Window coordinates -> object coordinates through (proj * model)^-1 (GLU 1.3 §4.3): x and y
/// from the viewport, z from [nearVal, farVal], all mapped to [-1, 1]; w = clipW.
bool unproject(GLdouble winX, GLdouble winY, GLdouble winZ, GLdouble clipW, const GLdouble* model,
               const GLdouble* proj, const GLint* view, GLdouble nearVal, GLdouble farVal,
               double out[4]) {
    if (!model || !proj || !view) return false;
    double pm[16], inv[16];
    multiply(proj, model, pm);
    if (!invert(pm, inv)) return false;
    const double ndc[4] = {(winX - view[0]) / view[2] * 2 - 1, (winY - view[1]) / view[3] * 2 - 1,
                           (winZ - nearVal) / (farVal - nearVal) * 2 - 1, clipW};
    transform(inv, ndc, out);
    return out[3] != 0.0;
}

// ---- strings -------------------------------------------------------------------------------

struct ErrorText {
    GLenum code;
    const char* text;
};

// The texts of Mesa's libGLU, so programs print the same messages. GLU_TESS_ERROR7/8 and
// codes outside these have no text: gluErrorString returns null for them, as libGLU does.
constexpr ErrorText ErrorTexts[] = {
    {GL_NO_ERROR, "no error"},
    {GL_INVALID_ENUM, "invalid enumerant"},
    {GL_INVALID_VALUE, "invalid value"},
    {GL_INVALID_OPERATION, "invalid operation"},
    {GL_STACK_OVERFLOW, "stack overflow"},
    {GL_STACK_UNDERFLOW, "stack underflow"},
    {GL_OUT_OF_MEMORY, "out of memory"},
    {0x8031, "table too large"},                // GL_TABLE_TOO_LARGE (ARB_imaging)
    {0x0506, "invalid framebuffer operation"},  // GL_INVALID_FRAMEBUFFER_OPERATION
    {GLU_INVALID_ENUM, "invalid enumerant"},
    {GLU_INVALID_VALUE, "invalid value"},
    {GLU_OUT_OF_MEMORY, "out of memory"},
    {GLU_INCOMPATIBLE_GL_VERSION, "incompatible gl version"},
    {GLU_INVALID_OPERATION, "invalid operation"},
    // Tessellator (GLU 1.3 §5.7).
    {GLU_TESS_MISSING_BEGIN_POLYGON, "gluTessBeginPolygon() must precede a gluTessEndPolygon()"},
    {GLU_TESS_MISSING_BEGIN_CONTOUR, "gluTessBeginContour() must precede a gluTessEndContour()"},
    {GLU_TESS_MISSING_END_POLYGON, "gluTessEndPolygon() must follow a gluTessBeginPolygon()"},
    {GLU_TESS_MISSING_END_CONTOUR, "gluTessEndContour() must follow a gluTessBeginContour()"},
    {GLU_TESS_COORD_TOO_LARGE, "a coordinate is too large"},
    {GLU_TESS_NEED_COMBINE_CALLBACK, "need combine callback"},
    // NURBS (GLU 1.3 §7.6), GLU_NURBS_ERROR1 + n; the spellings are libGLU's.
    {GLU_NURBS_ERROR1, "spline order un-supported"},
    {GLU_NURBS_ERROR2, "too few knots"},
    {GLU_NURBS_ERROR3, "valid knot range is empty"},
    {GLU_NURBS_ERROR4, "decreasing knot sequence knot"},
    {GLU_NURBS_ERROR5, "knot multiplicity greater than order of spline"},
    {GLU_NURBS_ERROR6, "gluEndCurve() must follow gluBeginCurve()"},
    {GLU_NURBS_ERROR7, "gluBeginCurve() must precede gluEndCurve()"},
    {GLU_NURBS_ERROR8, "missing or extra geometric data"},
    {GLU_NURBS_ERROR9, "can't draw piecewise linear trimming curves"},
    {GLU_NURBS_ERROR10, "missing or extra domain data"},
    {GLU_NURBS_ERROR11, "missing or extra domain data"},
    {GLU_NURBS_ERROR12, "gluEndTrim() must precede gluEndSurface()"},
    {GLU_NURBS_ERROR13, "gluBeginSurface() must precede gluEndSurface()"},
    {GLU_NURBS_ERROR14, "curve of improper type passed as trim curve"},
    {GLU_NURBS_ERROR15, "gluBeginSurface() must precede gluBeginTrim()"},
    {GLU_NURBS_ERROR16, "gluEndTrim() must follow gluBeginTrim()"},
    {GLU_NURBS_ERROR17, "gluBeginTrim() must precede gluEndTrim()"},
    {GLU_NURBS_ERROR18, "invalid or missing trim curve"},
    {GLU_NURBS_ERROR19, "gluBeginTrim() must precede gluPwlCurve()"},
    {GLU_NURBS_ERROR20, "piecewise linear trimming curve referenced twice"},
    {GLU_NURBS_ERROR21, "piecewise linear trimming curve and nurbs curve mixed"},
    {GLU_NURBS_ERROR22, "improper usage of trim data type"},
    {GLU_NURBS_ERROR23, "nurbs curve referenced twice"},
    {GLU_NURBS_ERROR24, "nurbs curve and piecewise linear trimming curve mixed"},
    {GLU_NURBS_ERROR25, "nurbs surface referenced twice"},
    {GLU_NURBS_ERROR26, "invalid property"},
    {GLU_NURBS_ERROR27, "gluEndSurface() must follow gluBeginSurface()"},
    {GLU_NURBS_ERROR28, "intersecting or misoriented trim curves"},
    {GLU_NURBS_ERROR29, "intersecting trim curves"},
    {GLU_NURBS_ERROR30, "UNUSED"},
    {GLU_NURBS_ERROR31, "unconnected trim curves"},
    {GLU_NURBS_ERROR32, "unknown knot error"},
    {GLU_NURBS_ERROR33, "negative vertex count encountered"},
    {GLU_NURBS_ERROR34, "negative byte-stride encounteed"},
    {GLU_NURBS_ERROR35, "unknown type descriptor"},
    {GLU_NURBS_ERROR36, "null control point reference"},
    {GLU_NURBS_ERROR37, "duplicate point on piecewise linear trimming curve"},
};

const GLubyte* bytes(const char* s) { return reinterpret_cast<const GLubyte*>(s); }

}  // namespace

extern "C" {

// ---- Matrices (GLU 1.3 §4.1, §4.2) ---------------------------------------------------------

void GLAPIENTRY gluOrtho2D(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top) {
    glOrtho(left, right, bottom, top, -1.0, 1.0);
}

void GLAPIENTRY gluPerspective(GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar) {
    // f = cot(fovy / 2), fovy in degrees. Nothing happens for matrices that would divide by
    // zero (zNear == zFar, fovy a multiple of 360, aspect 0), as in libGLU.
    const double half = fovy / 2 * Pi / 180;
    const double depth = zFar - zNear;
    const double s = std::sin(half);
    if (depth == 0 || s == 0 || aspect == 0) return;
    const double f = std::cos(half) / s;
    GLdouble m[16] = {};
    m[0] = f / aspect;
    m[5] = f;
    m[10] = -(zFar + zNear) / depth;  // = (zFar + zNear) / (zNear - zFar), the spec's
    m[11] = -1;
    m[14] = -2 * zNear * zFar / depth;  // = 2 zFar zNear / (zNear - zFar)
    glMultMatrixd(m);
}

void GLAPIENTRY gluLookAt(GLdouble eyeX, GLdouble eyeY, GLdouble eyeZ, GLdouble centerX,
                          GLdouble centerY, GLdouble centerZ, GLdouble upX, GLdouble upY,
                          GLdouble upZ) {
    // f = normalized (center - eye), s = normalized (f x up), u = s x f; rows s, u, -f, then
    // a translation by -eye. Normalizing s makes the spec's normalization of UP redundant
    // (and s must be normalized for the matrix to be a rotation when up is not
    // perpendicular to f).
    Vec3f f{float(centerX - eyeX), float(centerY - eyeY), float(centerZ - eyeZ)};
    const Vec3f up{float(upX), float(upY), float(upZ)};
    normalize(f);
    Vec3f s = cross(f, up);
    normalize(s);
    const Vec3f u = cross(s, f);
    const GLfloat m[16] = {s.x, u.x, -f.x, 0, s.y, u.y, -f.y, 0, s.z, u.z, -f.z, 0, 0, 0, 0, 1};
    glMultMatrixf(m);
    glTranslated(-eyeX, -eyeY, -eyeZ);
}

void GLAPIENTRY gluPickMatrix(GLdouble x, GLdouble y, GLdouble delX, GLdouble delY,
                              GLint* viewport) {
    // Maps the delX x delY window region centred on (x, y) onto the whole clip volume.
    if (!viewport || delX <= 0 || delY <= 0) return;
    glTranslatef(GLfloat((viewport[2] - 2 * (x - viewport[0])) / delX),
                 GLfloat((viewport[3] - 2 * (y - viewport[1])) / delY), 0.0f);
    glScalef(GLfloat(viewport[2] / delX), GLfloat(viewport[3] / delY), 1.0f);
}

// ---- Projection (GLU 1.3 §4.3) -------------------------------------------------------------

GLint GLAPIENTRY gluProject(GLdouble objX, GLdouble objY, GLdouble objZ, const GLdouble* model,
                            const GLdouble* proj, const GLint* view, GLdouble* winX, GLdouble* winY,
                            GLdouble* winZ) {
    if (!model || !proj || !view || !winX || !winY || !winZ) return GL_FALSE;
    const double obj[4] = {objX, objY, objZ, 1.0};
    double eye[4], clip[4];
    transform(model, obj, eye);
    transform(proj, eye, clip);
    if (clip[3] == 0.0) return GL_FALSE;
    // NDC in [-1, 1] to window: x, y by the viewport, z to [0, 1] (the default depth range).
    const double nx = clip[0] / clip[3], ny = clip[1] / clip[3], nz = clip[2] / clip[3];
    *winX = view[0] + view[2] * (nx * 0.5 + 0.5);
    *winY = view[1] + view[3] * (ny * 0.5 + 0.5);
    *winZ = nz * 0.5 + 0.5;
    return GL_TRUE;
}

GLint GLAPIENTRY gluUnProject(GLdouble winX, GLdouble winY, GLdouble winZ, const GLdouble* model,
                              const GLdouble* proj, const GLint* view, GLdouble* objX,
                              GLdouble* objY, GLdouble* objZ) {
    double out[4];
    if (!objX || !objY || !objZ ||
        !unproject(winX, winY, winZ, 1.0, model, proj, view, 0.0, 1.0, out))
        return GL_FALSE;
    *objX = out[0] / out[3];
    *objY = out[1] / out[3];
    *objZ = out[2] / out[3];
    return GL_TRUE;
}

GLint GLAPIENTRY gluUnProject4(GLdouble winX, GLdouble winY, GLdouble winZ, GLdouble clipW,
                               const GLdouble* model, const GLdouble* proj, const GLint* view,
                               GLdouble nearVal, GLdouble farVal, GLdouble* objX, GLdouble* objY,
                               GLdouble* objZ, GLdouble* objW) {
    // Homogeneous: the result is not divided by its w, which is returned in objW.
    double out[4];
    if (!objX || !objY || !objZ || !objW ||
        !unproject(winX, winY, winZ, clipW, model, proj, view, nearVal, farVal, out))
        return GL_FALSE;
    *objX = out[0];
    *objY = out[1];
    *objZ = out[2];
    *objW = out[3];
    return GL_TRUE;
}

// ---- Strings (GLU 1.3 §2, §3) --------------------------------------------------------------

const GLubyte* GLAPIENTRY gluErrorString(GLenum error) {
    for (const ErrorText& e : ErrorTexts)
        if (e.code == error) return bytes(e.text);
    return nullptr;
}

const GLubyte* GLAPIENTRY gluGetString(GLenum name) {
    // No GLU extension is implemented (libGLU lists its NURBS and tessellator ones).
    if (name == GLU_VERSION) return bytes("1.3");
    if (name == GLU_EXTENSIONS) return bytes("");
    return nullptr;
}

GLboolean GLAPIENTRY gluCheckExtension(const GLubyte* extName, const GLubyte* extString) {
    // True when extName is one of the space-separated words of extString (GLU 1.3 §3.2).
    if (!extName || !extString) return GL_FALSE;
    const char* name = reinterpret_cast<const char*>(extName);
    const size_t len = std::strlen(name);
    if (len == 0) return GL_FALSE;
    const char* p = reinterpret_cast<const char*>(extString);
    while (*p) {
        while (*p == ' ') ++p;
        const char* end = p;
        while (*end && *end != ' ') ++end;
        if (size_t(end - p) == len && std::memcmp(p, name, len) == 0) return GL_TRUE;
        p = end;
    }
    return GL_FALSE;
}

}  // extern "C"
