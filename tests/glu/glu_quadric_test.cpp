// SPDX-License-Identifier: MIT
// Properties of softgl's GLU quadrics that follow from the GLU 1.3 spec (§6) alone, without
// Mesa: vertices on the surface, unit normals pointing outward (GLU_OUTSIDE) or inward,
// front faces (counter-clockwise) on the normals' side, total area close to the surface's,
// texture coordinates as the spec places them, the primitives of each draw style, and bad
// input (GLU_INVALID_VALUE / GLU_INVALID_ENUM through the callback, null quadrics, nothing
// drawn). The quadric source is compiled into this test; the GL entry points it calls are
// recording stubs defined here.
#include <GL/gl.h>
#include <GL/glu.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

namespace {

struct Vec {
    double x = 0, y = 0, z = 0;
};
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec operator*(double s, Vec a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec cross(Vec a, Vec b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double length(Vec a) { return std::sqrt(dot(a, a)); }

/// A vertex with the current normal and texture coordinate when glVertex3f was called.
struct Vertex {
    Vec p, n;
    double s = 0, t = 0;
};
struct Primitive {
    GLenum mode;
    std::vector<Vertex> v;
};

/// What the stubs saw since the last reset().
struct Recording {
    std::vector<Primitive> prims;
    int normalCalls = 0, texCalls = 0, outsideBeginEnd = 0;
    std::vector<GLenum> errors;
    Vec normal{0, 0, 1};
    double s = 0, t = 0;
    bool inside = false;
};
Recording rec;

void reset() { rec = Recording{}; }

void GLAPIENTRY onError(GLenum e) { rec.errors.push_back(e); }

}  // namespace

extern "C" {
void GLAPIENTRY glBegin(GLenum mode) {
    rec.prims.push_back({mode, {}});
    rec.inside = true;
}
void GLAPIENTRY glEnd(void) { rec.inside = false; }
void GLAPIENTRY glNormal3f(GLfloat x, GLfloat y, GLfloat z) {
    rec.normal = {x, y, z};
    ++rec.normalCalls;
}
void GLAPIENTRY glTexCoord2f(GLfloat s, GLfloat t) {
    rec.s = s, rec.t = t;
    ++rec.texCalls;
}
void GLAPIENTRY glVertex3f(GLfloat x, GLfloat y, GLfloat z) {
    if (!rec.inside || rec.prims.empty()) {
        ++rec.outsideBeginEnd;
        return;
    }
    rec.prims.back().v.push_back({{x, y, z}, rec.normal, rec.s, rec.t});
}
}

namespace {

/// The triangles of the filled primitives, in GL's vertex order (front = counter-clockwise).
std::vector<std::array<Vertex, 3>> triangles() {
    std::vector<std::array<Vertex, 3>> tris;
    for (const Primitive& p : rec.prims) {
        const auto& v = p.v;
        if (p.mode == GL_TRIANGLE_FAN)
            for (size_t i = 2; i < v.size(); ++i) tris.push_back({v[0], v[i - 1], v[i]});
        if (p.mode == GL_QUAD_STRIP)  // quad k: v[2k], v[2k+1], v[2k+3], v[2k+2]
            for (size_t i = 3; i < v.size(); i += 2) {
                tris.push_back({v[i - 3], v[i - 2], v[i]});
                tris.push_back({v[i - 3], v[i], v[i - 1]});
            }
    }
    return tris;
}

std::vector<Vertex> allVertices() {
    std::vector<Vertex> all;
    for (const Primitive& p : rec.prims) all.insert(all.end(), p.v.begin(), p.v.end());
    return all;
}

std::set<GLenum> modes() {
    std::set<GLenum> m;
    for (const Primitive& p : rec.prims) m.insert(p.mode);
    return m;
}

/// Checks every non-degenerate triangle: its front (counter-clockwise) side faces along
/// `outward(centroid)` times `side` (+1 GLU_OUTSIDE, -1 GLU_INSIDE). Returns the total area.
template <typename Outward>
double checkFaces(Outward outward, double side) {
    double area = 0;
    int checked = 0;
    for (const auto& t : triangles()) {
        const Vec n = cross(t[1].p - t[0].p, t[2].p - t[0].p);
        const double a = 0.5 * length(n);
        area += a;
        if (a < 1e-9) continue;  // the poles' degenerate quads, a cone's apex
        const Vec c = (1.0 / 3) * (t[0].p + t[1].p + t[2].p);
        EXPECT_GT(side * dot(n, outward(c)), 0.0)
            << "triangle at " << c.x << " " << c.y << " " << c.z << " faces the wrong way";
        ++checked;
    }
    EXPECT_GT(checked, 0);
    return area;
}

GLUquadric* newQuadric(GLenum style, GLenum normals, GLenum orientation, bool texture) {
    GLUquadric* q = gluNewQuadric();
    EXPECT_NE(q, nullptr);
    gluQuadricCallback(q, GLU_ERROR, reinterpret_cast<_GLUfuncptr>(onError));
    gluQuadricDrawStyle(q, style);
    gluQuadricNormals(q, normals);
    gluQuadricOrientation(q, orientation);
    gluQuadricTexture(q, texture ? GL_TRUE : GL_FALSE);
    return q;
}

constexpr double Pi = 3.14159265358979323846;

/// s of a point at angle theta from +y towards +x, as libGLU generates it: 1 at +y, falling
/// with the angle (0.75 at +x). The GLU 1.3 text says 0.25 at +x; libGLU, whose images
/// softgl reproduces, goes the other way round.
double expectedS(Vec p) {
    double theta = std::atan2(p.x, p.y);
    if (theta < 0) theta += 2 * Pi;
    return 1.0 - theta / (2 * Pi);
}
/// |a - b| on the circle of s values (s = 0 and s = 1 are the same seam).
double sDistance(double a, double b) {
    const double d = std::fabs(a - b);
    return std::min(d, std::fabs(1.0 - d));
}

struct Orientation {
    GLenum value;
    double side;
};
const Orientation Orientations[] = {{GLU_OUTSIDE, 1.0}, {GLU_INSIDE, -1.0}};

// ---- Sphere --------------------------------------------------------------------------------

TEST(GluSphere, FilledSphereLiesOnTheSurfaceFacesOutwardAndCoversIt) {
    for (const Orientation& o : Orientations)
        for (bool tex : {false, true})
            for (auto [slices, stacks] : {std::pair{64, 32}, std::pair{7, 3}, std::pair{3, 2}}) {
                SCOPED_TRACE(testing::Message() << "orientation " << o.value << " tex " << tex
                                                << " " << slices << "x" << stacks);
                reset();
                const double r = 1.5;
                GLUquadric* q = newQuadric(GLU_FILL, GLU_SMOOTH, o.value, tex);
                gluSphere(q, r, slices, stacks);
                gluDeleteQuadric(q);
                EXPECT_TRUE(rec.errors.empty());
                EXPECT_EQ(rec.outsideBeginEnd, 0);
                for (const Vertex& v : allVertices()) {
                    EXPECT_NEAR(length(v.p), r, 1e-6);
                    // Smooth normals: the unit radial direction, flipped for GLU_INSIDE.
                    EXPECT_NEAR(length(v.n), 1.0, 1e-6);
                    EXPECT_GT(o.side * dot(v.n, v.p), 0.99 * r);
                    if (tex) {
                        // t: 1 at z = r down to 0 at z = -r, linear in the polar angle.
                        EXPECT_NEAR(v.t, 1.0 - std::acos(std::clamp(v.p.z / r, -1.0, 1.0)) / Pi,
                                    1e-5);
                        if (std::hypot(v.p.x, v.p.y) > 1e-6) {
                            EXPECT_LT(sDistance(v.s, expectedS(v.p)), 1e-5);
                        }
                    }
                }
                EXPECT_EQ(rec.texCalls > 0, tex);
                const double area = checkFaces([](Vec c) { return c; }, o.side);
                // An inscribed polyhedron: less than 4 pi r^2, and close for 64 x 32.
                EXPECT_LT(area, 4 * Pi * r * r);
                if (slices == 64) {
                    EXPECT_GT(area, 0.99 * 4 * Pi * r * r);
                }
            }
}

TEST(GluSphere, FlatNormalsAreUnitAndOnTheFaceSide) {
    for (const Orientation& o : Orientations) {
        reset();
        GLUquadric* q = newQuadric(GLU_FILL, GLU_FLAT, o.value, false);
        gluSphere(q, 1.0, 12, 6);
        gluDeleteQuadric(q);
        // GL's flat shading takes a triangle's normal from its last vertex: v[i] of a fan's
        // triangle (v0, v[i-1], v[i]), v[2k+3] of a quad strip's quad k. It must be a unit
        // normal on the face's front side, and on the orientation's side of the surface.
        int checked = 0;
        for (const Primitive& p : rec.prims) {
            const bool fan = p.mode == GL_TRIANGLE_FAN;
            for (size_t i = fan ? 2 : 3; i < p.v.size(); i += fan ? 1 : 2) {
                const Vec a = fan ? p.v[0].p : p.v[i - 3].p;
                const Vec n = cross(p.v[i - (fan ? 1 : 2)].p - a, p.v[i].p - a);
                if (length(n) < 1e-9) continue;  // degenerate quads at the poles
                EXPECT_NEAR(length(p.v[i].n), 1.0, 1e-6);
                EXPECT_GT(dot(p.v[i].n, n), 0.0);
                EXPECT_GT(o.side * dot(p.v[i].n, p.v[i].p), 0.0);
                ++checked;
            }
        }
        EXPECT_GT(checked, 12 * 4);
    }
}

TEST(GluSphere, DrawStylesUseTheirPrimitives) {
    const std::pair<GLenum, std::set<GLenum>> expected[] = {
        {GLU_FILL, {GL_TRIANGLE_FAN, GL_QUAD_STRIP}},
        {GLU_LINE, {GL_LINE_STRIP}},
        {GLU_SILHOUETTE, {GL_LINE_STRIP}},
        {GLU_POINT, {GL_POINTS}},
    };
    for (const auto& [style, want] : expected) {
        reset();
        GLUquadric* q = newQuadric(style, GLU_NONE, GLU_OUTSIDE, false);
        gluSphere(q, 2.0, 10, 5);
        gluDeleteQuadric(q);
        EXPECT_EQ(modes(), want) << "style " << style;
        EXPECT_EQ(rec.normalCalls, 0) << "GLU_NONE gives no normals";
        for (const Vertex& v : allVertices()) EXPECT_NEAR(length(v.p), 2.0, 1e-6);
    }
    // Points: every ring (the poles included) once per slice.
    reset();
    GLUquadric* q = newQuadric(GLU_POINT, GLU_SMOOTH, GLU_OUTSIDE, false);
    gluSphere(q, 1.0, 10, 5);
    gluDeleteQuadric(q);
    EXPECT_EQ(allVertices().size(), 10u * 6u);
}

TEST(GluSphere, DefaultsAreFillSmoothOutsideUntextured) {
    reset();
    GLUquadric* q = gluNewQuadric();
    ASSERT_NE(q, nullptr);
    gluSphere(q, 1.0, 8, 4);
    gluDeleteQuadric(q);
    EXPECT_EQ(modes(), (std::set<GLenum>{GL_TRIANGLE_FAN, GL_QUAD_STRIP}));
    EXPECT_EQ(rec.texCalls, 0);
    EXPECT_GT(rec.normalCalls, 0);
    for (const Vertex& v : allVertices()) EXPECT_GT(dot(v.n, v.p), 0.99);
}

// ---- Cylinder ------------------------------------------------------------------------------

TEST(GluCylinder, SideLiesOnTheConeFacesOutwardAndCoversIt) {
    const double base = 1.0, top = 0.4, h = 2.0;
    const double slant = std::hypot(base - top, h);
    for (const Orientation& o : Orientations)
        for (GLenum normals : {GLenum(GLU_SMOOTH), GLenum(GLU_FLAT)}) {
            SCOPED_TRACE(testing::Message() << "orientation " << o.value << " normals " << normals);
            reset();
            GLUquadric* q = newQuadric(GLU_FILL, normals, o.value, true);
            gluCylinder(q, base, top, h, 64, 3);
            gluDeleteQuadric(q);
            EXPECT_TRUE(rec.errors.empty());
            for (const Vertex& v : allVertices()) {
                EXPECT_GE(v.p.z, -1e-7);
                EXPECT_LE(v.p.z, h + 1e-6);
                EXPECT_NEAR(std::hypot(v.p.x, v.p.y), base + (top - base) * v.p.z / h, 1e-6);
                EXPECT_NEAR(length(v.n), 1.0, 1e-6);
                // The radial part points out (in for GLU_INSIDE). libGLU keeps the normal's z
                // (the cone's slope) for both orientations.
                EXPECT_GT(o.side * (v.n.x * v.p.x + v.n.y * v.p.y), 0.0);
                EXPECT_NEAR(v.n.z, (base - top) / slant, 1e-6);
                // t: 0 at z = 0 to 1 at z = height; s as for the sphere.
                EXPECT_NEAR(v.t, v.p.z / h, 1e-6);
                EXPECT_LT(sDistance(v.s, expectedS(v.p)), 1e-5);
            }
            const double area = checkFaces([](Vec c) { return Vec{c.x, c.y, 0}; }, o.side);
            const double lateral = Pi * (base + top) * slant;
            EXPECT_LT(area, lateral);
            EXPECT_GT(area, 0.99 * lateral);
        }
}

TEST(GluCylinder, LinesAndSilhouette) {
    // GLU_LINE: stacks + 1 rings and one line per slice; GLU_SILHOUETTE: the two end rings
    // and the slice lines.
    for (auto [style, strips] :
         {std::pair{GLenum(GLU_LINE), 4 + 1 + 9}, std::pair{GLenum(GLU_SILHOUETTE), 2 + 9}}) {
        reset();
        GLUquadric* q = newQuadric(style, GLU_SMOOTH, GLU_OUTSIDE, false);
        gluCylinder(q, 1.0, 1.0, 1.0, 9, 4);
        gluDeleteQuadric(q);
        EXPECT_EQ(modes(), std::set<GLenum>{GL_LINE_STRIP});
        EXPECT_EQ(int(rec.prims.size()), strips) << "style " << style;
    }
}

// ---- Disks ---------------------------------------------------------------------------------

TEST(GluDisk, AnnulusAndFullDiskFaceUpAndCoverTheirArea) {
    for (const Orientation& o : Orientations)
        for (double inner : {0.0, 0.5}) {
            SCOPED_TRACE(testing::Message() << "orientation " << o.value << " inner " << inner);
            reset();
            const double outer = 2.0;
            GLUquadric* q = newQuadric(GLU_FILL, GLU_SMOOTH, o.value, true);
            gluDisk(q, inner, outer, 64, 3);
            gluDeleteQuadric(q);
            EXPECT_TRUE(rec.errors.empty());
            for (const Vertex& v : allVertices()) {
                EXPECT_EQ(v.p.z, 0.0);
                const double r = std::hypot(v.p.x, v.p.y);
                EXPECT_GE(r, inner - 1e-6);
                EXPECT_LE(r, outer + 1e-6);
                EXPECT_EQ(v.n.z, o.side);
                // The spec's disk texture: (x / 2 outer + 0.5, y / 2 outer + 0.5).
                EXPECT_NEAR(v.s, v.p.x / (2 * outer) + 0.5, 1e-6);
                EXPECT_NEAR(v.t, v.p.y / (2 * outer) + 0.5, 1e-6);
            }
            const double area = checkFaces([](Vec) { return Vec{0, 0, 1}; }, o.side);
            const double exact = Pi * (outer * outer - inner * inner);
            EXPECT_LT(area, exact);
            EXPECT_GT(area, 0.99 * exact);
        }
}

TEST(GluPartialDisk, StaysInsideItsSweep) {
    // start and sweep in degrees, clockwise from +y (towards +x); a negative sweep covers
    // [start + sweep, start].
    for (auto [start, sweep] : {std::pair{30.0, 120.0}, std::pair{200.0, -90.0}}) {
        reset();
        GLUquadric* q = newQuadric(GLU_FILL, GLU_NONE, GLU_OUTSIDE, false);
        gluPartialDisk(q, 0.5, 1.0, 48, 2, start, sweep);
        gluDeleteQuadric(q);
        const double lo = std::min(start, start + sweep), hi = std::max(start, start + sweep);
        for (const Vertex& v : allVertices()) {
            if (std::hypot(v.p.x, v.p.y) < 1e-9) continue;
            double deg = std::atan2(v.p.x, v.p.y) * 180 / Pi;
            while (deg < lo - 1e-4) deg += 360;
            while (deg > hi + 1e-4) deg -= 360;
            EXPECT_GE(deg, lo - 1e-4);
            EXPECT_LE(deg, hi + 1e-4);
        }
        const double area = checkFaces([](Vec) { return Vec{0, 0, 1}; }, 1.0);
        const double exact = std::fabs(sweep) / 360 * Pi * (1.0 - 0.25);
        EXPECT_LT(area, exact);
        EXPECT_GT(area, 0.99 * exact);
    }
}

TEST(GluPartialDisk, SilhouetteIsTheOutline) {
    reset();
    GLUquadric* q = newQuadric(GLU_SILHOUETTE, GLU_NONE, GLU_OUTSIDE, false);
    gluPartialDisk(q, 0.5, 1.0, 8, 3, 0.0, 90.0);
    gluDeleteQuadric(q);
    // Two end spokes (loops + 1 points each), then the outer and inner arcs (slices + 1).
    ASSERT_EQ(rec.prims.size(), 4u);
    EXPECT_EQ(rec.prims[0].v.size(), 4u);
    EXPECT_EQ(rec.prims[2].v.size(), 9u);
    for (const Vertex& v : rec.prims[2].v) EXPECT_NEAR(std::hypot(v.p.x, v.p.y), 1.0, 1e-6);
    for (const Vertex& v : rec.prims[3].v) EXPECT_NEAR(std::hypot(v.p.x, v.p.y), 0.5, 1e-6);
}

// ---- Bad input -----------------------------------------------------------------------------

TEST(GluQuadricErrors, InvalidValuesReportAndDrawNothing) {
    GLUquadric* q = newQuadric(GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, true);
    const std::vector<std::pair<const char*, void (*)(GLUquadric*)>> calls = {
        {"sphere radius < 0", [](GLUquadric* p) { gluSphere(p, -1, 8, 4); }},
        {"sphere slices 1", [](GLUquadric* p) { gluSphere(p, 1, 1, 4); }},
        {"sphere stacks 0", [](GLUquadric* p) { gluSphere(p, 1, 8, 0); }},
        {"cylinder base < 0", [](GLUquadric* p) { gluCylinder(p, -1, 1, 1, 8, 2); }},
        {"cylinder top < 0", [](GLUquadric* p) { gluCylinder(p, 1, -1, 1, 8, 2); }},
        {"cylinder height < 0", [](GLUquadric* p) { gluCylinder(p, 1, 1, -1, 8, 2); }},
        {"cylinder of no extent", [](GLUquadric* p) { gluCylinder(p, 1, 1, 0, 8, 2); }},
        {"cylinder slices -3", [](GLUquadric* p) { gluCylinder(p, 1, 1, 1, -3, 2); }},
        {"cylinder stacks 0", [](GLUquadric* p) { gluCylinder(p, 1, 1, 1, 8, 0); }},
        {"disk inner > outer", [](GLUquadric* p) { gluDisk(p, 2, 1, 8, 2); }},
        {"disk outer 0", [](GLUquadric* p) { gluDisk(p, 0, 0, 8, 2); }},
        {"disk inner < 0", [](GLUquadric* p) { gluDisk(p, -1, 1, 8, 2); }},
        {"disk loops 0", [](GLUquadric* p) { gluDisk(p, 0, 1, 8, 0); }},
        {"partial disk slices 1", [](GLUquadric* p) { gluPartialDisk(p, 0, 1, 1, 2, 0, 90); }},
    };
    for (const auto& [what, call] : calls) {
        reset();
        call(q);
        EXPECT_EQ(rec.errors, std::vector<GLenum>{GLU_INVALID_VALUE}) << what;
        EXPECT_TRUE(rec.prims.empty()) << what;
        EXPECT_EQ(rec.normalCalls + rec.texCalls + rec.outsideBeginEnd, 0) << what;
    }
    // Without a callback (cleared with a null one) the same calls are silent no-ops.
    gluQuadricCallback(q, GLU_ERROR, nullptr);
    for (const auto& [what, call] : calls) {
        reset();
        call(q);
        EXPECT_TRUE(rec.errors.empty()) << what;
        EXPECT_TRUE(rec.prims.empty()) << what;
    }
    gluDeleteQuadric(q);
}

TEST(GluQuadricErrors, InvalidEnumsReportAndKeepTheSetting) {
    GLUquadric* q = newQuadric(GLU_POINT, GLU_NONE, GLU_OUTSIDE, false);
    reset();
    gluQuadricDrawStyle(q, GLU_SMOOTH);
    gluQuadricNormals(q, GLU_FILL);
    gluQuadricOrientation(q, GLU_NONE);
    gluQuadricCallback(q, GLU_ERROR + 1, nullptr);
    EXPECT_EQ(rec.errors, std::vector<GLenum>(4, GLU_INVALID_ENUM));
    reset();
    gluSphere(q, 1.0, 6, 3);
    EXPECT_EQ(modes(), std::set<GLenum>{GL_POINTS});  // still GLU_POINT
    EXPECT_EQ(rec.normalCalls, 0);                    // still GLU_NONE
    gluDeleteQuadric(q);
}

TEST(GluQuadricErrors, NullQuadricIsANoOp) {
    reset();
    gluQuadricDrawStyle(nullptr, GLU_LINE);
    gluQuadricNormals(nullptr, GLU_FLAT);
    gluQuadricOrientation(nullptr, GLU_INSIDE);
    gluQuadricTexture(nullptr, GL_TRUE);
    gluQuadricCallback(nullptr, GLU_ERROR, reinterpret_cast<_GLUfuncptr>(onError));
    gluSphere(nullptr, 1, 8, 4);
    gluCylinder(nullptr, 1, 1, 1, 8, 2);
    gluDisk(nullptr, 0, 1, 8, 2);
    gluPartialDisk(nullptr, 0, 1, 8, 2, 0, 90);
    gluDeleteQuadric(nullptr);
    EXPECT_TRUE(rec.prims.empty());
    EXPECT_TRUE(rec.errors.empty());
    EXPECT_EQ(rec.normalCalls + rec.texCalls + rec.outsideBeginEnd, 0);
}

TEST(GluQuadricErrors, HugeCountsAreClampedNotOverflowed) {
    // libGLU caps slices (and the sphere's stacks) at 239; either way no crash, and the
    // vertices still lie on the sphere.
    reset();
    GLUquadric* q = newQuadric(GLU_POINT, GLU_NONE, GLU_OUTSIDE, false);
    gluSphere(q, 1.0, 1 << 30, 1 << 30);
    gluDeleteQuadric(q);
    EXPECT_TRUE(rec.errors.empty());
    EXPECT_EQ(allVertices().size(), 239u * 240u);
    for (const Vertex& v : allVertices()) EXPECT_NEAR(length(v.p), 1.0, 1e-6);
}

}  // namespace
