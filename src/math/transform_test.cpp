// SPDX-License-Identifier: MIT
// Tests for math/transform.h: every GL/GLU matrix against glm (RH_NO variants named
// explicitly) on seeded random parameters, plus exact cases and the geometric properties each
// matrix is defined by (planes map to NDC faces, the eye to the origin, fixed points stay).
#include "math/transform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>

#include "math/math_test_util.h"
#include "math/quat.h"

namespace sgl {
namespace {

using test::allNear;
using test::fromGlm;
using test::Random;
using test::toGlm;

constexpr int RandomCases = 300;
constexpr float Eps = std::numeric_limits<float>::epsilon();

vec3 transformPoint(const mat4& m, const vec3& p) {
    const vec4 h = m * vec4(p, 1.0f);
    return vec3(h) / h.w;
}

TEST(Transform, TranslateAndScaleMatchGlm) {
    // glm builds these as products with the identity: exact (every extra term is x * 0 + ...).
    Random rng(401);
    for (int i = 0; i < RandomCases; ++i) {
        const vec3 v = rng.vec3In(-100.0f, 100.0f);
        EXPECT_EQ(translate(v), fromGlm(glm::translate(glm::mat4(1.0f), toGlm(v))));
        EXPECT_EQ(scale(v), fromGlm(glm::scale(glm::mat4(1.0f), toGlm(v))));
    }
    EXPECT_EQ(transformPoint(translate(vec3(1, 2, 3)), vec3(10, 20, 30)), vec3(11, 22, 33));
    EXPECT_EQ(translate(vec3(1, 2, 3)) * vec4(5, 6, 7, 0), vec4(5, 6, 7, 0));  // directions
    EXPECT_EQ(transformPoint(scale(vec3(2, -1, 0.5f)), vec3(1, 2, 4)), vec3(2, -2, 2));
    // Order: translate * scale scales first.
    EXPECT_EQ(transformPoint(translate(vec3(1, 0, 0)) * scale(vec3(2, 2, 2)), vec3(1, 1, 1)),
              vec3(3, 2, 2));
}

TEST(Transform, RotateMatchesGlm) {
    // Both use the glRotate formula with float sin/cos; the axis is normalized in slightly
    // different ways, so allow a few ulps of 1 (entries are in [-1, 1]).
    Random rng(402);
    for (int i = 0; i < RandomCases; ++i) {
        const float a = rng.uniform(-2.0f * Pi, 2.0f * Pi);
        const vec3 axis = rng.unitVec3() * rng.uniform(0.1f, 10.0f);
        const mat4 expected = fromGlm(glm::rotate(glm::mat4(1.0f), a, toGlm(axis)));
        EXPECT_TRUE(allNear(rotateRadians(a, axis), expected, 8 * Eps));
        // rotateDegrees computes sin/cos in double after reducing the angle: the same matrix
        // to float rounding of the angle (degrees -> radians) and of sin/cos.
        const float deg = rng.uniform(-720.0f, 720.0f);
        EXPECT_TRUE(allNear(rotateDegrees(deg, axis),
                            fromGlm(glm::rotate(glm::mat4(1.0f), glm::radians(deg), toGlm(axis))),
                            64 * Eps));
        // A rotation: orthonormal with determinant +1, and the same as the quaternion's.
        const mat4 r = rotateRadians(a, axis);
        // (Products and sums of O(1) entries: allow 16 ulps of 1.)
        EXPECT_TRUE(allNear(transpose(r) * r, mat4(), 16 * Eps));
        EXPECT_NEAR(determinant(r), 1.0f, 16 * Eps);
        EXPECT_TRUE(allNear(r, toMat4(angleAxis(a, axis)), 16 * Eps));
        // The axis is fixed.
        EXPECT_TRUE(allNear(transformPoint(r, axis), axis, 16 * Eps * length(axis)));
    }
    EXPECT_EQ(rotateRadians(1.0f, vec3(0.0f)), mat4());  // zero axis: documented identity
    EXPECT_EQ(rotateDegrees(1.0f, vec3(0.0f)), mat4());
}

TEST(Transform, RotateDegreesQuarterTurnsAreExact) {
    const vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    EXPECT_EQ(transformPoint(rotateDegrees(90.0f, z), x), y);
    EXPECT_EQ(transformPoint(rotateDegrees(90.0f, z), y), -x);
    EXPECT_EQ(transformPoint(rotateDegrees(180.0f, z), x), -x);
    EXPECT_EQ(transformPoint(rotateDegrees(270.0f, z), x), -y);
    EXPECT_EQ(transformPoint(rotateDegrees(-90.0f, z), x), -y);
    EXPECT_EQ(transformPoint(rotateDegrees(450.0f, z), x), y);
    EXPECT_EQ(transformPoint(rotateDegrees(-720.0f, z), x), x);
    EXPECT_EQ(transformPoint(rotateDegrees(90.0f, x), y), z);
    EXPECT_EQ(transformPoint(rotateDegrees(90.0f, y), z), x);
    EXPECT_EQ(transformPoint(rotateDegrees(90.0f, vec3(0, 0, 5)), x), y);  // normalized axis
    EXPECT_EQ(rotateDegrees(0.0f, vec3(1, 2, 3)), mat4());
    // A general angle is not exact, but matches the radians version.
    EXPECT_TRUE(allNear(rotateDegrees(30.0f, z), rotateRadians(radians(30.0f), z), 2 * Eps));
    EXPECT_NEAR(rotateDegrees(30.0f, z)[0][1], 0.5f, Eps);  // sin 30
    // The radians version is only close: cos(pi/2) in float is -4.4e-8.
    EXPECT_TRUE(allNear(transformPoint(rotateRadians(Pi / 2.0f, z), x), y, 2 * Eps));
}

TEST(Transform, ShearFollowsItsFormula) {
    // The matrix product forms the same sums as the formula (plus exact zeros), so they agree
    // to rounding: a few ulps of the largest term (|terms| <= 2 * 10 * 2 + 10 = 50).
    Random rng(403);
    for (int i = 0; i < RandomCases; ++i) {
        const float xy = rng.uniform(-2, 2), xz = rng.uniform(-2, 2), yx = rng.uniform(-2, 2),
                    yz = rng.uniform(-2, 2), zx = rng.uniform(-2, 2), zy = rng.uniform(-2, 2);
        const vec3 p = rng.vec3In(-10.0f, 10.0f);
        const vec3 expected(p.x + xy * p.y + xz * p.z, yx * p.x + p.y + yz * p.z,
                            zx * p.x + zy * p.y + p.z);
        EXPECT_TRUE(
            allNear(transformPoint(shear(xy, xz, yx, yz, zx, zy), p), expected, 8 * Eps * 50.0f));
    }
    // One coefficient at a time.
    EXPECT_EQ(transformPoint(shear(2, 0, 0, 0, 0, 0), vec3(1, 1, 1)), vec3(3, 1, 1));
    EXPECT_EQ(transformPoint(shear(0, 0, 0, 0, 0, 3), vec3(1, 1, 1)), vec3(1, 1, 4));
    EXPECT_EQ(transformPoint(shear(0, 0, -1, 0, 0, 0), vec3(1, 1, 1)), vec3(1, 0, 1));
    EXPECT_EQ(shear(0, 0, 0, 0, 0, 0), mat4());
}

TEST(Transform, LookAtMatchesGlm) {
    // Same construction in both (normalize, cross, normalize, cross); entries are O(|eye|)
    // in the translation column, O(1) elsewhere.
    Random rng(404);
    for (int i = 0; i < RandomCases; ++i) {
        const vec3 eye = rng.vec3In(-20.0f, 20.0f);
        const vec3 center = eye + rng.unitVec3() * rng.uniform(0.5f, 20.0f);
        vec3 up = rng.unitVec3();
        const vec3 f = normalize(center - eye);
        if (length(cross(f, up)) < 0.1f) continue;  // nearly parallel: ill-conditioned
        const mat4 m = lookAt(eye, center, up);
        const mat4 expected = fromGlm(glm::lookAtRH(toGlm(eye), toGlm(center), toGlm(up)));
        EXPECT_TRUE(allNear(m, expected, 64 * Eps * (1.0f + length(eye))));
        // The eye goes to the origin, the center onto the -z axis at its distance.
        const float dist = length(center - eye);
        EXPECT_TRUE(allNear(transformPoint(m, eye), vec3(0.0f), 64 * Eps * length(eye)));
        EXPECT_TRUE(allNear(transformPoint(m, center), vec3(0.0f, 0.0f, -dist),
                            64 * Eps * (length(eye) + dist)));
        // up maps into the y >= 0 half of the x = 0 plane (screen up).
        const vec4 upEye = m * vec4(up, 0.0f);
        EXPECT_NEAR(upEye.x, 0.0f, 16 * Eps);
        EXPECT_GT(upEye.y, 0.0f);
    }
    // The canonical camera: at +z looking at the origin, y up, is a translation by -z.
    EXPECT_EQ(lookAt(vec3(0, 0, 5), vec3(0, 0, 0), vec3(0, 1, 0)), translate(vec3(0, 0, -5)));
}

TEST(Transform, PerspectiveMatchesGlm) {
    // Same closed forms as glm's perspectiveRH_NO; tan and divisions may round differently:
    // a few ulps relative to the entries (f / aspect up to ~100 for narrow fields of view).
    Random rng(405);
    for (int i = 0; i < RandomCases; ++i) {
        const float fovy = rng.uniform(0.1f, 3.0f);
        const float aspect = rng.uniform(0.25f, 4.0f);
        const float zNear = rng.uniform(0.01f, 10.0f);
        const float zFar = zNear * rng.uniform(1.5f, 1e4f);
        const mat4 p = perspectiveRadians(fovy, aspect, zNear, zFar);
        const mat4 expected = fromGlm(glm::perspectiveRH_NO(fovy, aspect, zNear, zFar));
        EXPECT_TRUE(allNear(p, expected, 8 * Eps * test::maxAbs(expected))) << p;
        const float fovyDeg = degrees(fovy);
        EXPECT_TRUE(
            allNear(perspectiveDegrees(fovyDeg, aspect, zNear, zFar),
                    fromGlm(glm::perspectiveRH_NO(glm::radians(fovyDeg), aspect, zNear, zFar)),
                    8 * Eps * test::maxAbs(expected)));
        // The near plane goes to NDC z = -1 and the far plane to +1 (the z row cancels terms
        // of size <= ~3: a few ulps of 3).
        EXPECT_NEAR(transformPoint(p, vec3(0.0f, 0.0f, -zNear)).z, -1.0f, 16 * Eps * 3.0f);
        EXPECT_NEAR(transformPoint(p, vec3(0.0f, 0.0f, -zFar)).z, 1.0f, 16 * Eps * 3.0f);
        // The top edge of the near plane maps to NDC y = 1.
        const float top = zNear * std::tan(0.5f * fovy);
        EXPECT_NEAR(transformPoint(p, vec3(0.0f, top, -zNear)).y, 1.0f, 1e-5f);
        EXPECT_NEAR(transformPoint(p, vec3(top * aspect, 0.0f, -zNear)).x, 1.0f, 1e-5f);
        // Invertible despite its small entries (the inverse's relative test).
        EXPECT_TRUE(inverse(p).has_value());
    }
    // gluPerspective(90, 1, 1, 3): f = 1, z row (-2, -3).
    const mat4 p = perspectiveDegrees(90.0f, 1.0f, 1.0f, 3.0f);
    EXPECT_NEAR(p[0][0], 1.0f, Eps);
    EXPECT_NEAR(p[1][1], 1.0f, Eps);
    EXPECT_EQ(p[2][2], -2.0f);
    EXPECT_EQ(p[3][2], -3.0f);
    EXPECT_EQ(p[2][3], -1.0f);
    EXPECT_EQ(p[3][3], 0.0f);
}

TEST(Transform, FrustumOrthoAndOrtho2DMatchGlm) {
    // Exact closed forms with the same operations as glm: a couple of ulps of the entries.
    Random rng(406);
    for (int i = 0; i < RandomCases; ++i) {
        const float l = rng.uniform(-10.0f, -0.1f), r = rng.uniform(0.1f, 10.0f);
        const float b = rng.uniform(-10.0f, -0.1f), t = rng.uniform(0.1f, 10.0f);
        const float n = rng.uniform(0.1f, 10.0f), f = n + rng.uniform(0.5f, 100.0f);
        const mat4 fr = frustum(l, r, b, t, n, f);
        const mat4 frg = fromGlm(glm::frustumRH_NO(l, r, b, t, n, f));
        EXPECT_TRUE(allNear(fr, frg, 4 * Eps * test::maxAbs(frg))) << fr;
        const mat4 o = ortho(l, r, b, t, n, f);
        const mat4 og = fromGlm(glm::orthoRH_NO(l, r, b, t, n, f));
        EXPECT_TRUE(allNear(o, og, 4 * Eps * test::maxAbs(og))) << o;
        const mat4 o2 = ortho2D(l, r, b, t);
        const mat4 o2g = fromGlm(glm::ortho(l, r, b, t));  // glm's 4-argument ortho = gluOrtho2D
        EXPECT_TRUE(allNear(o2, o2g, 4 * Eps * test::maxAbs(o2g))) << o2;
        // Frustum corners on the near plane go to NDC (-1, -1, -1) and (1, 1, -1); the
        // far corners along the same rays to z = +1. Ortho maps its box to the NDC cube.
        const float tolF = 64 * Eps * (1.0f + f / n);
        EXPECT_TRUE(allNear(transformPoint(fr, vec3(l, b, -n)), vec3(-1, -1, -1), tolF));
        EXPECT_TRUE(allNear(transformPoint(fr, vec3(r, t, -n)), vec3(1, 1, -1), tolF));
        EXPECT_TRUE(allNear(transformPoint(fr, vec3(r, t, -n) * (f / n)), vec3(1, 1, 1), tolF));
        // (ortho's z row cancels terms of size (f + n) / (f - n), up to ~40 here.)
        const float tolO = 16 * Eps * (1.0f + (f + n) / (f - n));
        EXPECT_TRUE(allNear(transformPoint(o, vec3(l, b, -n)), vec3(-1, -1, -1), tolO));
        EXPECT_TRUE(allNear(transformPoint(o, vec3(r, t, -f)), vec3(1, 1, 1), tolO));
        // frustum(-r, r, -t, t) with t = n tan(fovy / 2) is the perspective.
        const float fovy = 2.0f * std::atan(t / n);
        const mat4 persp = perspectiveRadians(fovy, 1.5f, n, f);
        EXPECT_TRUE(allNear(frustum(-t * 1.5f, t * 1.5f, -t, t, n, f), persp,
                            16 * Eps * test::maxAbs(persp)));
    }
    // glOrtho(0, 2, 0, 2, -1, 1) is scale 1 and translation -1 in x and y, z flipped.
    const mat4 o = ortho(0, 2, 0, 2, -1, 1);
    EXPECT_EQ(transformPoint(o, vec3(0, 0, 0)), vec3(-1, -1, 0));
    EXPECT_EQ(transformPoint(o, vec3(2, 2, 1)), vec3(1, 1, -1));
    EXPECT_EQ(ortho2D(0, 2, 0, 2), o);
}

TEST(Transform, WindowFromNdcMatchesGlViewportAndDepthRange) {
    Random rng(407);
    for (int i = 0; i < RandomCases; ++i) {
        const float x = float(rng.integer(-100, 100)), y = float(rng.integer(-100, 100));
        const float w = float(rng.integer(1, 4096)), h = float(rng.integer(1, 4096));
        const float n = rng.uniform(0.0f, 1.0f), f = rng.uniform(0.0f, 1.0f);  // f < n allowed
        const mat4 m = windowFromNdc(x, y, w, h, n, f);
        const vec3 ndc = rng.vec3In(-1.0f, 1.0f);
        const vec3 win = transformPoint(m, ndc);
        // The formulas, term by term; a few ulps of the window size.
        const vec3 expected(x + (ndc.x + 1.0f) * w / 2.0f, y + (ndc.y + 1.0f) * h / 2.0f,
                            (f - n) / 2.0f * ndc.z + (n + f) / 2.0f);
        EXPECT_TRUE(allNear(win, expected, 4 * Eps * (std::abs(x) + w + std::abs(y) + h)));
        // NDC corners go to the viewport corners and the depth range ends.
        EXPECT_TRUE(allNear(transformPoint(m, vec3(-1, -1, -1)), vec3(x, y, n), 4 * Eps * (w + h)));
        EXPECT_TRUE(allNear(transformPoint(m, vec3(1, 1, 1)), vec3(x + w, y + h, f),
                            4 * Eps * (w + h + 200.0f)));
    }
    // Against glm::project (glViewport with the default glDepthRange(0, 1)).
    Random rng2(408);
    for (int i = 0; i < RandomCases; ++i) {
        const mat4 proj = perspectiveRadians(1.0f, 1.5f, 0.5f, 50.0f);
        const vec3 obj = vec3(rng2.uniform(-1, 1), rng2.uniform(-1, 1), rng2.uniform(-20, -1));
        const glm::vec4 viewport(10.0f, 20.0f, 640.0f, 480.0f);
        const glm::vec3 expected =
            glm::projectNO(toGlm(obj), glm::mat4(1.0f), toGlm(proj), viewport);
        const vec4 clip = proj * vec4(obj, 1.0f);
        const vec3 ndc = vec3(clip) / clip.w;
        const vec3 win =
            transformPoint(windowFromNdc(10.0f, 20.0f, 640.0f, 480.0f, 0.0f, 1.0f), ndc);
        EXPECT_TRUE(allNear(win, fromGlm(expected), 1e-3));  // pixels: 2 ulps of ~700
    }
}

TEST(Transform, RotateAroundAxisAtPoint) {
    Random rng(409);
    for (int i = 0; i < RandomCases; ++i) {
        const float a = rng.uniform(-2.0f * Pi, 2.0f * Pi);
        const vec3 axis = rng.unitVec3() * rng.uniform(0.5f, 2.0f);
        const vec3 point = rng.vec3In(-10.0f, 10.0f);
        const mat4 m = rotateAroundAxisAtPoint(a, axis, point);
        // The definition T(p) R T(-p), entries O(|p|).
        const mat4 def = translate(point) * rotateRadians(a, axis) * translate(-point);
        EXPECT_TRUE(allNear(m, def, 16 * Eps * 10.0f));
        // The point and every point on the axis line stay fixed.
        EXPECT_TRUE(allNear(transformPoint(m, point), point, 32 * Eps * 10.0f));
        const vec3 onAxis = point + axis * rng.uniform(-3.0f, 3.0f);
        EXPECT_TRUE(allNear(transformPoint(m, onAxis), onAxis, 64 * Eps * 20.0f));
        // Other points rotate about the line: the offset from the point is rotated by the
        // quaternion of the same angle and axis.
        const vec3 q = rng.vec3In(-10.0f, 10.0f);
        const vec3 expected = point + rotate(angleAxis(a, axis), q - point);
        EXPECT_TRUE(allNear(transformPoint(m, q), expected, 64 * Eps * 20.0f));
    }
    // A quarter turn about the vertical line through (1, 0, 0): (2, 0, 0) goes to (1, 1, 0).
    const mat4 m = rotateAroundAxisAtPoint(Pi / 2.0f, vec3(0, 0, 1), vec3(1, 0, 0));
    EXPECT_TRUE(allNear(transformPoint(m, vec3(2, 0, 0)), vec3(1, 1, 0), 4 * Eps));
    EXPECT_TRUE(allNear(transformPoint(m, vec3(1, 0, 7)), vec3(1, 0, 7), 4 * Eps));
}

TEST(Transform, PerspectiveReversedZ) {
    Random rng(410);
    for (int i = 0; i < RandomCases; ++i) {
        const float fovy = rng.uniform(0.2f, 2.5f), aspect = rng.uniform(0.5f, 3.0f);
        const float zNear = rng.uniform(0.01f, 5.0f);
        const mat4 p = perspectiveReversedZRadians(fovy, aspect, zNear);
        // x and y rows are the ordinary perspective's.
        const mat4 ordinary = perspectiveRadians(fovy, aspect, zNear, 100.0f * zNear);
        for (int c = 0; c < 4; ++c) {
            EXPECT_EQ(p[c][0], ordinary[c][0]);
            EXPECT_EQ(p[c][1], ordinary[c][1]);
            EXPECT_EQ(p[c][3], ordinary[c][3]);
        }
        // The limit of glm's [0, 1] perspective with near and far swapped, far -> infinity:
        // m22 = n / (F - n) -> 0 and m32 = n F / (F - n) -> n, within n / F = 1e-7 of it.
        const mat4 swapped = fromGlm(glm::perspectiveRH_ZO(fovy, aspect, 1e7f * zNear, zNear));
        EXPECT_TRUE(allNear(p, swapped, 1e-6 * test::maxAbs(p))) << p;
        // Near plane -> 1 (exactly: zNear / zNear); depth decreases with distance toward 0.
        EXPECT_EQ(transformPoint(p, vec3(0.0f, 0.0f, -zNear)).z, 1.0f);
        float previous = 1.0f;
        for (float d = 2.0f * zNear; d < 1e8f; d *= 3.0f) {
            const float depth = transformPoint(p, vec3(0.0f, 0.0f, -d)).z;
            EXPECT_LT(depth, previous);
            EXPECT_GT(depth, 0.0f);
            EXPECT_NEAR(depth, zNear / d, 2 * Eps * (zNear / d));
            previous = depth;
        }
        // A point behind the eye has clip w < 0 (it is clipped, never mistaken for near).
        EXPECT_LT((p * vec4(0.0f, 0.0f, 1.0f, 1.0f)).w, 0.0f);
    }
}

}  // namespace
}  // namespace sgl
