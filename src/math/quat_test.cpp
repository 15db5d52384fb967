// SPDX-License-Identifier: MIT
// Tests for math/quat.h: storage order and factories, the Hamilton product, rotation of
// vectors and matrices, Shepperd's matrix-to-quaternion conversion, axis-angle, and the
// interpolations (nlerp, short-path slerp, oriented mix), against glm and on exact cases.
#include "math/quat.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <limits>
#include <sstream>
#include <vector>

#include "math/math_test_util.h"

namespace sgl {
namespace {

using test::allNear;
using test::fromGlm;
using test::Random;
using test::sameRotation;
using test::toGlm;

constexpr int RandomCases = 500;
constexpr float Eps = std::numeric_limits<float>::epsilon();

// The 4D angle between two unit quaternions, accurate at every angle: 2 atan2(|a-b|, |a+b|).
// (acos of the dot product loses half the digits near 0.)
float angle4(const quat& a, const quat& b) {
    return 2.0f * std::atan2(length(a - b), length(a + b));
}

glm::dquat toGlmD(const quat& q) { return glm::dquat(q.w, q.x, q.y, q.z); }
quat fromGlmD(const glm::dquat& q) {
    return quat::fromWXYZ(float(q.w), float(q.x), float(q.y), float(q.z));
}

TEST(Quat, FactoriesAndStorageOrder) {
    const quat q = quat::fromWXYZ(1.0f, 2.0f, 3.0f, 4.0f);
    EXPECT_EQ(q.w, 1.0f);
    EXPECT_EQ(q.x, 2.0f);
    EXPECT_EQ(q.y, 3.0f);
    EXPECT_EQ(q.z, 4.0f);
    EXPECT_EQ(quat::fromXYZW(2.0f, 3.0f, 4.0f, 1.0f), q);
    EXPECT_EQ(quat::fromScalarVector(1.0f, vec3(2.0f, 3.0f, 4.0f)), q);
    EXPECT_EQ(q.xyz(), vec3(2.0f, 3.0f, 4.0f));
    // Storage is x, y, z, w, so a quat can be read from / written to a vec4 (x, y, z, w).
    static_assert(sizeof(quat) == 4 * sizeof(float));
    static_assert(offsetof(quat, x) == 0 && offsetof(quat, w) == 3 * sizeof(float));
    EXPECT_EQ(quat::identity(), quat::fromWXYZ(1.0f, 0.0f, 0.0f, 0.0f));
    EXPECT_EQ(quat(), quat::identity());
    // The same numbers through glm's (w, x, y, z) constructor.
    const glm::quat g = toGlm(q);
    EXPECT_EQ(g.w, 1.0f);
    EXPECT_EQ(g.x, 2.0f);
    std::ostringstream s;
    s << q;
    EXPECT_EQ(s.str(), "quat(w=1, x=2, y=3, z=4)");
}

TEST(Quat, HamiltonBasis) {
    const quat one = quat::identity();
    const quat i = quat::fromWXYZ(0, 1, 0, 0), j = quat::fromWXYZ(0, 0, 1, 0),
               k = quat::fromWXYZ(0, 0, 0, 1);
    // i^2 = j^2 = k^2 = ijk = -1; ij = k, jk = i, ki = j, ji = -k.
    EXPECT_EQ(i * i, -one);
    EXPECT_EQ(j * j, -one);
    EXPECT_EQ(k * k, -one);
    EXPECT_EQ(i * j * k, -one);
    EXPECT_EQ(i * j, k);
    EXPECT_EQ(j * k, i);
    EXPECT_EQ(k * i, j);
    EXPECT_EQ(j * i, -k);
    EXPECT_EQ(one * i, i);
}

TEST(Quat, ArithmeticMatchesGlm) {
    // The Hamilton product is a sum of 4 terms per component in both libraries, possibly added
    // in another order: allow 4 ulps of the sum of |terms|, which is at most 4 |a| |b|.
    Random rng(301);
    for (int i = 0; i < RandomCases; ++i) {
        const quat a = rng.unitQuat() * rng.uniform(0.5f, 2.0f);
        const quat b = rng.unitQuat() * rng.uniform(0.5f, 2.0f);
        const float s = rng.uniform(-3.0f, 3.0f);
        const glm::quat ga = toGlm(a), gb = toGlm(b);
        const float mag = length(a) * length(b);
        EXPECT_TRUE(allNear(a * b, fromGlm(ga * gb), 4 * 4 * Eps * mag));
        EXPECT_EQ(a + b, fromGlm(ga + gb));  // one IEEE operation per component
        EXPECT_EQ(a - b, fromGlm(ga - gb));
        EXPECT_EQ(a * s, fromGlm(ga * s));
        EXPECT_EQ(s * a, fromGlm(s * ga));
        EXPECT_EQ(-a, fromGlm(-ga));
        EXPECT_EQ(conjugate(a), fromGlm(glm::conjugate(ga)));
        EXPECT_NEAR(dot(a, b), glm::dot(ga, gb), 4 * Eps * mag);
        EXPECT_NEAR(length(a), glm::length(ga), 4 * Eps * length(a));
        EXPECT_TRUE(allNear(normalize(a), fromGlm(glm::normalize(ga)), 4 * Eps));
        EXPECT_TRUE(allNear(inverse(a), fromGlm(glm::inverse(ga)), 8 * Eps / length(a)));
        // q q^-1 = 1 for non-unit q.
        EXPECT_TRUE(allNear(a * inverse(a), quat::identity(), 8 * Eps));
        EXPECT_TRUE(allNear(inverse(a) * a, quat::identity(), 8 * Eps));
    }
}

TEST(Quat, NormalizeZeroIsIdentity) {
    EXPECT_EQ(normalize(quat::fromWXYZ(0, 0, 0, 0)), quat::identity());
    EXPECT_EQ(normalize(quat::fromWXYZ(0, 0, -3, 0)), quat::fromWXYZ(0, 0, -1, 0));
}

TEST(Quat, ProductAliasing) {
    Random rng(302);
    for (int i = 0; i < RandomCases; ++i) {
        const quat a0 = rng.unitQuat(), b = rng.unitQuat();
        const quat expected = a0 * b;
        quat a = a0;
        a = a * b;
        EXPECT_EQ(a, expected);
        a = a0;
        a *= b;
        EXPECT_EQ(a, expected);
        a = a0;
        a *= a;
        EXPECT_EQ(a, a0 * a0);
        quat c = b;
        c = a0 * c;
        EXPECT_EQ(c, expected);
    }
}

TEST(Quat, RotateQuarterTurnAboutZ) {
    // cos/sin(pi/4) in float are correctly rounded, so the products are within 1 ulp.
    const quat q = angleAxis(Pi / 2.0f, vec3(0.0f, 0.0f, 1.0f));
    EXPECT_TRUE(allNear(rotate(q, vec3(1.0f, 0.0f, 0.0f)), vec3(0.0f, 1.0f, 0.0f), 2 * Eps));
    EXPECT_TRUE(allNear(rotate(q, vec3(0.0f, 1.0f, 0.0f)), vec3(-1.0f, 0.0f, 0.0f), 2 * Eps));
    EXPECT_TRUE(allNear(rotate(q, vec3(0.0f, 0.0f, 1.0f)), vec3(0.0f, 0.0f, 1.0f), 2 * Eps));
    const mat3 m = toMat3(q);
    EXPECT_TRUE(allNear(m * vec3(1.0f, 0.0f, 0.0f), vec3(0.0f, 1.0f, 0.0f), 2 * Eps));
    // Half a turn about x maps y to -y and z to -z.
    const quat h = angleAxis(Pi, vec3(3.0f, 0.0f, 0.0f));  // axis length 3: normalized
    EXPECT_TRUE(allNear(rotate(h, vec3(0.0f, 1.0f, 0.0f)), vec3(0.0f, -1.0f, 0.0f), 2 * Eps));
    EXPECT_TRUE(allNear(rotate(h, vec3(0.0f, 0.0f, 1.0f)), vec3(0.0f, 0.0f, -1.0f), 2 * Eps));
    EXPECT_EQ(angleAxis(1.0f, vec3(0.0f)), quat::identity());  // zero axis: documented
}

TEST(Quat, RotateAndMatricesMatchGlm) {
    // glm rotates with its own expansion of q v q*; rotations of |v| <= 10 by unit q agree to
    // a few ulps of |v| (the matrices to a few ulps of 1).
    Random rng(303);
    for (int i = 0; i < RandomCases; ++i) {
        const quat q = rng.unitQuat();
        const vec3 v = rng.vec3In(-10.0f, 10.0f);
        const glm::quat g = toGlm(q);
        EXPECT_TRUE(allNear(rotate(q, v), fromGlm(g * toGlm(v)), 16 * Eps * 10.0f));
        EXPECT_TRUE(allNear(toMat3(q), fromGlm(glm::mat3_cast(g)), 8 * Eps));
        EXPECT_TRUE(allNear(toMat4(q), fromGlm(glm::mat4_cast(g)), 8 * Eps));
        EXPECT_EQ(toMat4(q)[3], vec4(0.0f, 0.0f, 0.0f, 1.0f));
        // rotate() and toMat3() are the same map.
        EXPECT_TRUE(allNear(toMat3(q) * v, rotate(q, v), 16 * Eps * 10.0f));
        // q and -q are the same rotation.
        EXPECT_TRUE(allNear(rotate(-q, v), rotate(q, v), 16 * Eps * 10.0f));
        // A non-unit q rotates without scaling (q v q^-1, not q v q*).
        const float s = rng.uniform(0.1f, 10.0f);
        EXPECT_TRUE(allNear(rotate(q * s, v), rotate(q, v), 32 * Eps * 10.0f));
        EXPECT_TRUE(allNear(toMat3(q * s), toMat3(q), 16 * Eps));
        EXPECT_NEAR(determinant(toMat3(q)), 1.0f, 16 * Eps);
    }
}

TEST(Quat, ProductComposesRotations) {
    // (a b) v (a b)^-1 = a (b v b^-1) a^-1: b first, then a.
    Random rng(304);
    for (int i = 0; i < RandomCases; ++i) {
        const quat a = rng.unitQuat(), b = rng.unitQuat();
        const vec3 v = rng.vec3In(-1.0f, 1.0f);
        EXPECT_TRUE(allNear(rotate(a * b, v), rotate(a, rotate(b, v)), 32 * Eps));
        EXPECT_TRUE(allNear(toMat3(a * b), toMat3(a) * toMat3(b), 32 * Eps));
        EXPECT_TRUE(allNear(rotate(inverse(a), rotate(a, v)), v, 32 * Eps));
    }
    // A concrete order check. rz * rx applies rx first: y -> z (about x), then z -> z (about
    // z). rx * rz applies rz first: y -> -x (about z), then -x -> -x (about x).
    const quat rx = angleAxis(Pi / 2.0f, vec3(1.0f, 0.0f, 0.0f));
    const quat rz = angleAxis(Pi / 2.0f, vec3(0.0f, 0.0f, 1.0f));
    EXPECT_TRUE(allNear(rotate(rz * rx, vec3(0.0f, 1.0f, 0.0f)), vec3(0.0f, 0.0f, 1.0f), 4 * Eps));
    EXPECT_TRUE(allNear(rotate(rx * rz, vec3(0.0f, 1.0f, 0.0f)), vec3(-1.0f, 0.0f, 0.0f), 4 * Eps));
}

TEST(Quat, AngleAxisMatchesGlm) {
    // angle/axis from glm use acos/asin branches; both are accurate to a few ulps away from
    // angle 0 (where the axis is undefined), so sample angles in [0.05, 2 pi - 0.05].
    Random rng(305);
    for (int i = 0; i < RandomCases; ++i) {
        const float a = rng.uniform(0.05f, 2.0f * Pi - 0.05f);
        const vec3 n = rng.unitVec3();
        const float len = rng.uniform(0.1f, 10.0f);  // axis normalized internally
        const quat q = angleAxis(a, n * len);
        EXPECT_TRUE(allNear(q, fromGlm(glm::angleAxis(a, toGlm(n))), 4 * Eps));
        EXPECT_NEAR(angle(q), a, 64 * Eps);
        // glm 0.9.9.8 switches to 2 asin(|v|) when |w| > cos(1/2) but ignores the sign of w
        // there, returning 2 pi - angle for w < -cos(1/2); compare only outside that case.
        if (q.w > -std::cos(0.5f)) {
            EXPECT_NEAR(angle(q), glm::angle(toGlm(q)), 64 * Eps);
        }
        EXPECT_TRUE(allNear(axis(q), n, 16 * Eps / std::sin(0.5f * 0.05f)));
        // glm takes |v| as sqrt(1 - w^2), which loses digits as w -> +-1: eps / sin^2(a/2).
        const float sh = std::sin(0.5f * a);
        EXPECT_TRUE(allNear(axis(q), fromGlm(glm::axis(toGlm(q))), 8 * Eps / (sh * sh)));
        // Rotating a vector perpendicular to the axis turns it by a (Rodrigues).
        const vec3 p = normalize(cross(n, rng.unitVec3()));
        const vec3 rp = rotate(q, p);
        EXPECT_NEAR(dot(rp, p), std::cos(a), 16 * Eps);
        EXPECT_TRUE(allNear(cross(p, rp), n * std::sin(a), 16 * Eps));
    }
    // Small angles keep their digits (2 acos(w) would give 0 here: cos(5e-5) rounds to 1).
    EXPECT_NEAR(angle(angleAxis(1e-4f, vec3(0.0f, 1.0f, 0.0f))), 1e-4f, 1e-4f * 4 * Eps);
    // Non-unit q: the angle of the rotation it performs.
    EXPECT_NEAR(angle(angleAxis(1.0f, vec3(1.0f, 0.0f, 0.0f)) * 3.0f), 1.0f, 4 * Eps);
    EXPECT_EQ(angle(quat::identity()), 0.0f);
    EXPECT_EQ(axis(quat::identity()), vec3(0.0f, 0.0f, 1.0f));  // documented fallback
}

TEST(Quat, FromMat3RoundTrip) {
    // quatFromMat3(toMat3(q)) = +-q. The matrix has ~1 ulp entries; Shepperd divides by a
    // component >= 1/2, so the error stays within a few ulps for every rotation.
    Random rng(306);
    std::vector<quat> cases;
    for (int i = 0; i < RandomCases; ++i) cases.push_back(rng.unitQuat());
    // Half turns (w = 0) about axes and near-half turns, where a trace-only formula fails.
    const vec3 axes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {1, -1, 1}, {0, -3, 4}};
    for (const vec3& a : axes) {
        cases.push_back(angleAxis(Pi, a));
        cases.push_back(angleAxis(Pi - 1e-4f, a));
        cases.push_back(angleAxis(Pi + 1e-3f, a));
        cases.push_back(angleAxis(1e-4f, a));
    }
    for (int i = 0; i < 100; ++i) cases.push_back(angleAxis(Pi, rng.unitVec3()));
    cases.push_back(quat::identity());
    for (const quat& q : cases) {
        const quat back = quatFromMat3(toMat3(q));
        EXPECT_TRUE(sameRotation(back, q, 8 * Eps)) << "from " << toMat3(q);
        EXPECT_NEAR(length(back), 1.0f, 2 * Eps);
        // And against glm's quat_cast (which also uses the largest-component branch).
        EXPECT_TRUE(sameRotation(back, fromGlm(glm::quat_cast(toGlm(toMat3(q)))), 16 * Eps));
    }
    // Exact cases.
    EXPECT_TRUE(sameRotation(quatFromMat3(mat3()), quat::identity(), 0.0));
    mat3 halfX;  // diag(1, -1, -1): half turn about x
    halfX[1][1] = halfX[2][2] = -1.0f;
    EXPECT_TRUE(sameRotation(quatFromMat3(halfX), quat::fromWXYZ(0, 1, 0, 0), 0.0));
    mat3 halfZ;
    halfZ[0][0] = halfZ[1][1] = -1.0f;
    EXPECT_TRUE(sameRotation(quatFromMat3(halfZ), quat::fromWXYZ(0, 0, 0, 1), 0.0));
}

TEST(Quat, SlerpMatchesGlmInDouble) {
    // Oracle: glm's slerp / mix in double on the same (float) inputs. Float rounding of the
    // inputs and of sin/cos/atan2 gives a few ulps (~4e-7); allow 1e-6.
    Random rng(307);
    for (int i = 0; i < RandomCases; ++i) {
        const quat a = rng.unitQuat(), b = rng.unitQuat();
        const float t = rng.uniform(0.0f, 1.0f);
        const glm::dquat ga = toGlmD(a), gb = toGlmD(b);
        EXPECT_TRUE(allNear(slerp(a, b, t), fromGlmD(glm::slerp(ga, gb, double(t))), 1e-6));
        // mix is ill-conditioned near dot = -1 (the great circle through a and -a is
        // undefined), so compare only away from it; exact opposition is tested below.
        if (dot(a, b) > -0.99f) {
            EXPECT_TRUE(allNear(mix(a, b, t), fromGlmD(glm::mix(ga, gb, double(t))), 2e-6));
        }
        // nlerp = normalize(lerp) of the short-path pair.
        const glm::dquat gbShort = dot(a, b) < 0.0f ? -gb : gb;
        EXPECT_TRUE(allNear(nlerp(a, b, t),
                            fromGlmD(glm::normalize(glm::lerp(ga, gbShort, double(t)))), 1e-6));
    }
}

TEST(Quat, SlerpEndpointsAndUnitLength) {
    Random rng(308);
    for (int i = 0; i < RandomCases; ++i) {
        const quat a = rng.unitQuat(), b = rng.unitQuat();
        const quat bShort = dot(a, b) < 0.0f ? -b : b;
        // At t = 0 and 1 the arc formula reproduces the inputs up to sin/cos rounding.
        EXPECT_TRUE(allNear(slerp(a, b, 0.0f), a, 4 * Eps));
        EXPECT_TRUE(allNear(slerp(a, b, 1.0f), bShort, 8 * Eps));
        EXPECT_TRUE(allNear(mix(a, b, 0.0f), a, 4 * Eps));
        EXPECT_TRUE(allNear(mix(a, b, 1.0f), b, 8 * Eps));
        EXPECT_TRUE(allNear(nlerp(a, b, 0.0f), a, 4 * Eps));
        EXPECT_TRUE(allNear(nlerp(a, b, 1.0f), bShort, 4 * Eps));
        const float t = rng.uniform(-0.5f, 1.5f);
        EXPECT_NEAR(length(slerp(a, b, t)), 1.0f, 4 * Eps);
        EXPECT_NEAR(length(mix(a, b, t)), 1.0f, 4 * Eps);
        EXPECT_NEAR(length(nlerp(a, b, t)), 1.0f, 4 * Eps);
        // Non-unit inputs are normalized first.
        EXPECT_TRUE(allNear(slerp(a * 3.0f, b * 0.5f, t), slerp(a, b, t), 4 * Eps));
    }
}

TEST(Quat, SlerpTakesShortPath) {
    // b = 270 degrees about z. As a quaternion dot(identity, b) = cos(135) < 0, and the same
    // rotation is -90 degrees about z. slerp must go the short way: halfway is -45 degrees.
    const vec3 z(0.0f, 0.0f, 1.0f), x(1.0f, 0.0f, 0.0f);
    const quat a = quat::identity();
    const quat b = angleAxis(radians(270.0f), z);
    ASSERT_LT(dot(a, b), 0.0f);
    const vec3 half = rotate(slerp(a, b, 0.5f), x);
    const float c45 = std::cos(Pi / 4.0f);
    EXPECT_TRUE(allNear(half, vec3(c45, -c45, 0.0f), 4 * Eps));
    // Over the whole path the rotation angle never exceeds 90 degrees.
    for (int i = 0; i <= 32; ++i) {
        const quat q = slerp(a, b, float(i) / 32.0f);
        const float turned = std::acos(clamp(dot(rotate(q, x), x), -1.0f, 1.0f));
        EXPECT_LE(turned, Pi / 2.0f + 1e-5f) << "t = " << float(i) / 32.0f;
    }
    // nlerp also takes the short path.
    EXPECT_TRUE(allNear(rotate(nlerp(a, b, 0.5f), x), vec3(c45, -c45, 0.0f), 4 * Eps));
    // Random pairs: the slerp path is at most 90 degrees in 4D (180 as a rotation).
    Random rng(309);
    for (int i = 0; i < RandomCases; ++i) {
        const quat p = rng.unitQuat(), q = rng.unitQuat();
        const quat mid = slerp(p, q, 0.5f);
        EXPECT_LE(angle4(p, mid), Pi / 4.0f + 1e-6f);
        EXPECT_GE(dot(p, mid), 0.0f);
    }
}

TEST(Quat, MixWithoutFlipTakesLongPath) {
    // Same endpoints as SlerpTakesShortPath: the oriented mix turns +270 degrees, so halfway
    // it has turned +135 degrees (not -45).
    const vec3 z(0.0f, 0.0f, 1.0f), x(1.0f, 0.0f, 0.0f);
    const quat a = quat::identity();
    const quat b = angleAxis(radians(270.0f), z);
    const vec3 half = rotate(mix(a, b, 0.5f), x);
    const float c45 = std::cos(Pi / 4.0f);
    EXPECT_TRUE(allNear(half, vec3(-c45, c45, 0.0f), 4 * Eps));
    // The total rotation swept: sum of successive 3D rotation angles (= 2 x 4D angle).
    float sweptMix = 0.0f, sweptSlerp = 0.0f;
    constexpr int Steps = 64;
    for (int i = 0; i < Steps; ++i) {
        const float t0 = float(i) / Steps, t1 = float(i + 1) / Steps;
        sweptMix += 2.0f * angle4(mix(a, b, t0), mix(a, b, t1));
        sweptSlerp += 2.0f * angle4(slerp(a, b, t0), slerp(a, b, t1));
    }
    EXPECT_NEAR(sweptMix, radians(270.0f), 1e-4f);
    EXPECT_NEAR(sweptSlerp, radians(90.0f), 1e-4f);
    // With dot >= 0, mix and slerp agree.
    const quat c = angleAxis(radians(60.0f), vec3(1.0f, 2.0f, 3.0f));
    EXPECT_TRUE(allNear(mix(a, c, 0.3f), slerp(a, c, 0.3f), 0.0));
}

TEST(Quat, SlerpHasConstantAngularSpeed) {
    // Equal steps in t give equal angles: every step is theta / Steps. angle4 is accurate to
    // ~1e-7 rad; allow 2e-6 rad per step.
    Random rng(310);
    constexpr int Steps = 16;
    for (int i = 0; i < RandomCases / 5; ++i) {
        const quat a = rng.unitQuat(), b = rng.unitQuat();
        const quat bShort = dot(a, b) < 0.0f ? -b : b;
        const float theta = angle4(a, bShort);
        if (theta < 0.05f) continue;  // too short to tell speeds apart
        for (int s = 0; s < Steps; ++s) {
            const float step =
                angle4(slerp(a, b, float(s) / Steps), slerp(a, b, float(s + 1) / Steps));
            EXPECT_NEAR(step, theta / Steps, 2e-6f) << "step " << s;
        }
        // And for the oriented mix, along its (possibly long) arc.
        const float thetaMix = angle4(a, b);
        if (thetaMix > Pi - 0.05f) continue;  // nearly opposite: ill-conditioned
        for (int s = 0; s < Steps; ++s) {
            const float step = angle4(mix(a, b, float(s) / Steps), mix(a, b, float(s + 1) / Steps));
            EXPECT_NEAR(step, thetaMix / Steps, 2e-6f) << "step " << s;
        }
    }
}

TEST(Quat, NlerpSpeedIsNotUniform) {
    // nlerp's middle steps are longer than its end steps: at a 4D angle of 80 degrees (160
    // degrees of rotation), with 16 steps, the ratio is about 1.6, far beyond rounding.
    const quat a = quat::identity();
    const quat b = angleAxis(radians(160.0f), vec3(0.0f, 1.0f, 0.0f));
    constexpr int Steps = 16;
    const float first = angle4(nlerp(a, b, 0.0f), nlerp(a, b, 1.0f / Steps));
    const float middle = angle4(nlerp(a, b, 0.5f), nlerp(a, b, 0.5f + 1.0f / Steps));
    EXPECT_GT(middle / first, 1.2f);
    // slerp over the same pair: equal.
    const float sFirst = angle4(slerp(a, b, 0.0f), slerp(a, b, 1.0f / Steps));
    const float sMiddle = angle4(slerp(a, b, 0.5f), slerp(a, b, 0.5f + 1.0f / Steps));
    EXPECT_NEAR(sMiddle / sFirst, 1.0f, 1e-5f);
    // But nlerp stays on the same great arc: at t = 0.5 it is the slerp midpoint.
    EXPECT_TRUE(allNear(nlerp(a, b, 0.5f), slerp(a, b, 0.5f), 4 * Eps));
}

TEST(Quat, SlerpOfNearlyParallelQuatsIsFinite) {
    // Identical, one-ulp-apart and nearly opposite inputs (slerp flips the latter to nearly
    // identical): no NaN, unit length, and the result stays between the inputs.
    Random rng(311);
    for (int i = 0; i < RandomCases; ++i) {
        const quat a = rng.unitQuat();
        const float d = (i % 3 == 0) ? 0.0f : (i % 3 == 1 ? 1e-7f : 1e-4f);
        const quat b = normalize(a + quat::fromXYZW(d, -d, d, 0.0f));
        for (const quat& other : {b, -b}) {
            for (const float t : {0.0f, 0.25f, 0.5f, 1.0f, -0.5f, 1.5f}) {
                const quat q = slerp(a, other, t);
                ASSERT_TRUE(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) &&
                            std::isfinite(q.w))
                    << a << " " << other << " t=" << t;
                EXPECT_NEAR(length(q), 1.0f, 4 * Eps);
                EXPECT_LE(angle4(q, a), 2.0f * angle4(a, b) + 8 * Eps);
            }
        }
    }
}

TEST(Quat, SlerpIsAccurateAcrossTheLinearThreshold) {
    // Angles straddling SlerpLinearCosThreshold (4D angle 0.0141 rad): the normalized-lerp
    // branch and the arc branch must both match the double-precision slerp to ~1 ulp.
    Random rng(312);
    const float thresholdAngle = std::acos(SlerpLinearCosThreshold);
    for (int i = 0; i < RandomCases; ++i) {
        const quat a = rng.unitQuat();
        const quat r = rng.unitQuat();
        const quat perp = normalize(r - a * dot(r, a));
        const float theta = thresholdAngle * rng.uniform(0.01f, 3.0f);
        // b on the great circle through a and perp, at 4D angle theta from a.
        const quat b = normalize(a * std::cos(theta) + perp * std::sin(theta));
        const float t = rng.uniform(0.0f, 1.0f);
        const quat ref = fromGlmD(glm::slerp(toGlmD(a), toGlmD(b), double(t)));
        EXPECT_TRUE(allNear(slerp(a, b, t), ref, 3 * Eps)) << "theta " << theta;
    }
}

TEST(Quat, MixOfOppositeQuatsIsFinite) {
    // mix(a, -a, t): the oriented arc is a full 360-degree turn in an undefined plane. The
    // result must still be finite, unit length, at angle pi t from a, and end at -a.
    Random rng(313);
    for (int i = 0; i < RandomCases; ++i) {
        const quat a = rng.unitQuat();
        for (const float t : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f}) {
            const quat q = mix(a, -a, t);
            ASSERT_TRUE(std::isfinite(q.x) && std::isfinite(q.w)) << a << " t=" << t;
            EXPECT_NEAR(length(q), 1.0f, 4 * Eps);
            EXPECT_NEAR(angle4(a, q), Pi * t, 1e-5f) << "t=" << t;
        }
        EXPECT_TRUE(allNear(mix(a, -a, 1.0f), -a, 4 * Eps));
    }
}

}  // namespace
}  // namespace sgl
