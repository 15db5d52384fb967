// SPDX-License-Identifier: MIT
// Tests for math/vec.h: construction and layout, component-wise arithmetic and the GLSL
// geometric functions, checked exactly on small cases and against glm on seeded random input.
#include "math/vec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <glm/glm.hpp>
#include <limits>
#include <sstream>

#include "math/math_test_util.h"

namespace sgl {
namespace {

using test::allNear;
using test::fromGlm;
using test::Random;
using test::toGlm;

constexpr int RandomCases = 500;

TEST(Vec, ConstructionAndAccess) {
    const vec4 v4(vec3(1.0f, 2.0f, 3.0f), 4.0f);
    EXPECT_EQ(v4.x, 1.0f);
    EXPECT_EQ(v4.w, 4.0f);
    EXPECT_EQ(v4[2], 3.0f);
    EXPECT_EQ(vec3(v4), vec3(1.0f, 2.0f, 3.0f));  // drops w
    EXPECT_EQ(v4.xyz(), vec3(1.0f, 2.0f, 3.0f));
    EXPECT_EQ(v4.xy(), vec2(1.0f, 2.0f));
    EXPECT_EQ(vec4(vec2(5.0f, 6.0f), 7.0f, 8.0f), vec4(5.0f, 6.0f, 7.0f, 8.0f));
    EXPECT_EQ(vec3(vec2(5.0f, 6.0f), 7.0f), vec3(5.0f, 6.0f, 7.0f));
    EXPECT_EQ(vec3(2.0f), vec3(2.0f, 2.0f, 2.0f));
    EXPECT_EQ(vec3(), vec3(0.0f, 0.0f, 0.0f));
    EXPECT_EQ(vec3(ivec3(1, -2, 3)), vec3(1.0f, -2.0f, 3.0f));
    EXPECT_EQ(ivec2(vec2(1.75f, -1.75f)), ivec2(1, -1));  // conversion truncates, as GLSL

    vec3 w(0.0f);
    w[1] = 5.0f;
    EXPECT_EQ(w, vec3(0.0f, 5.0f, 0.0f));
}

TEST(Vec, LayoutIsTightlyPacked) {
    // Vertex arrays and mat data() rely on vecN being N packed scalars.
    static_assert(sizeof(vec2) == 2 * sizeof(float));
    static_assert(sizeof(vec3) == 3 * sizeof(float));
    static_assert(sizeof(vec4) == 4 * sizeof(float));
    static_assert(sizeof(dvec4) == 4 * sizeof(double));
    static_assert(offsetof(vec4, w) == 3 * sizeof(float));
    vec4 v(1.0f, 2.0f, 3.0f, 4.0f);
    const float* p = &v.x;
    EXPECT_EQ(p[3], 4.0f);
}

TEST(Vec, EqualityIsExact) {
    EXPECT_TRUE(vec3(1.0f, 2.0f, 3.0f) == vec3(1.0f, 2.0f, 3.0f));
    EXPECT_FALSE(vec3(1.0f, 2.0f, 3.0f) == vec3(1.0f, 2.0f, std::nextafter(3.0f, 4.0f)));
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(vec2(nan, 0.0f) == vec2(nan, 0.0f));  // IEEE: NaN != NaN
}

TEST(Vec, ArithmeticMatchesGlm) {
    // Each component is one IEEE operation in both libraries, so results are bit-identical.
    Random rng(101);
    for (int i = 0; i < RandomCases; ++i) {
        const vec4 a = rng.vec4In(-100.0f, 100.0f);
        const vec4 b = rng.vec4In(0.5f, 100.0f);  // away from 0: divisor
        const float s = rng.uniform(0.5f, 10.0f);
        const glm::vec4 ga = toGlm(a), gb = toGlm(b);
        EXPECT_EQ(a + b, fromGlm(ga + gb));
        EXPECT_EQ(a - b, fromGlm(ga - gb));
        EXPECT_EQ(a * b, fromGlm(ga * gb));
        EXPECT_EQ(a / b, fromGlm(ga / gb));
        EXPECT_EQ(a * s, fromGlm(ga * s));
        EXPECT_EQ(s * a, fromGlm(s * ga));
        EXPECT_EQ(a / s, fromGlm(ga / s));
        EXPECT_EQ(s / b, fromGlm(s / gb));
        EXPECT_EQ(a + s, fromGlm(ga + s));
        EXPECT_EQ(a - s, fromGlm(ga - s));
        EXPECT_EQ(-a, fromGlm(-ga));
        vec4 c = a;
        c += b;
        c *= s;
        c -= a;
        c /= b;
        glm::vec4 gc = ga;
        gc += gb;
        gc *= s;
        gc -= ga;
        gc /= gb;
        EXPECT_EQ(c, fromGlm(gc));
    }
}

TEST(Vec, GeometricFunctionsMatchGlm) {
    // dot/length may differ from glm in summation order and sqrt rounding: allow a few ulps of
    // the magnitudes involved (inputs are O(10), so sums are O(300); 4 ulps ~ 1.5e-4 there).
    Random rng(102);
    constexpr float Ulp = std::numeric_limits<float>::epsilon();
    for (int i = 0; i < RandomCases; ++i) {
        const vec3 a = rng.vec3In(-10.0f, 10.0f);
        const vec3 b = rng.vec3In(-10.0f, 10.0f);
        const vec3 n = rng.unitVec3();
        const float t = rng.uniform(-0.5f, 1.5f);
        const glm::vec3 ga = toGlm(a), gb = toGlm(b), gn = toGlm(n);
        const float scale = length(a) * length(b);

        EXPECT_NEAR(dot(a, b), glm::dot(ga, gb), 4 * Ulp * scale);
        EXPECT_TRUE(allNear(cross(a, b), fromGlm(glm::cross(ga, gb)), 4 * Ulp * scale));
        EXPECT_NEAR(length(a), glm::length(ga), 4 * Ulp * length(a));
        EXPECT_NEAR(distance(a, b), glm::distance(ga, gb), 4 * Ulp * (length(a) + length(b)));
        EXPECT_TRUE(allNear(normalize(a), fromGlm(glm::normalize(ga)), 4 * Ulp));
        EXPECT_TRUE(allNear(reflect(a, n), fromGlm(glm::reflect(ga, gn)), 8 * Ulp * length(a)));
        EXPECT_TRUE(
            allNear(mix(a, b, t), fromGlm(glm::mix(ga, gb, t)), 4 * Ulp * (length(a) + length(b))));
        // min/max/clamp/abs select or negate: exact.
        EXPECT_EQ(min(a, b), fromGlm(glm::min(ga, gb)));
        EXPECT_EQ(max(a, b), fromGlm(glm::max(ga, gb)));
        EXPECT_EQ(clamp(a, -3.0f, 4.0f), fromGlm(glm::clamp(ga, -3.0f, 4.0f)));
        EXPECT_EQ(abs(a), fromGlm(glm::abs(ga)));
        EXPECT_EQ(clamp(t, 0.0f, 1.0f), glm::clamp(t, 0.0f, 1.0f));
        EXPECT_NEAR(mix(a.x, b.x, t), glm::mix(a.x, b.x, t), 4 * Ulp * 10.0f);
    }
}

TEST(Vec, DoubleVectorsMatchGlm) {
    // Same reasoning as the float test, at double precision.
    Random rng(103);
    constexpr double Ulp = std::numeric_limits<double>::epsilon();
    for (int i = 0; i < RandomCases; ++i) {
        const dvec3 a(rng.uniformD(-10, 10), rng.uniformD(-10, 10), rng.uniformD(-10, 10));
        const dvec3 b(rng.uniformD(-10, 10), rng.uniformD(-10, 10), rng.uniformD(-10, 10));
        const glm::dvec3 ga = toGlm(a), gb = toGlm(b);
        const double scale = length(a) * length(b);
        EXPECT_NEAR(dot(a, b), glm::dot(ga, gb), 4 * Ulp * scale);
        EXPECT_TRUE(allNear(cross(a, b), fromGlm(glm::cross(ga, gb)), 4 * Ulp * scale));
        EXPECT_TRUE(allNear(normalize(a), fromGlm(glm::normalize(ga)), 4 * Ulp));
    }
}

TEST(Vec, ExactSmallCases) {
    const vec3 x(1.0f, 0.0f, 0.0f), y(0.0f, 1.0f, 0.0f), z(0.0f, 0.0f, 1.0f);
    // Right-handed cross products.
    EXPECT_EQ(cross(x, y), z);
    EXPECT_EQ(cross(y, z), x);
    EXPECT_EQ(cross(z, x), y);
    EXPECT_EQ(cross(y, x), -z);
    EXPECT_EQ(dot(vec3(1.0f, 2.0f, 3.0f), vec3(4.0f, -5.0f, 6.0f)), 12.0f);
    EXPECT_EQ(length(vec2(3.0f, 4.0f)), 5.0f);
    EXPECT_EQ(distance(vec2(1.0f, 1.0f), vec2(4.0f, 5.0f)), 5.0f);
    EXPECT_EQ(normalize(vec3(0.0f, -4.0f, 0.0f)), vec3(0.0f, -1.0f, 0.0f));
    // Reflection off the floor flips the vertical component.
    EXPECT_EQ(reflect(vec3(1.0f, -1.0f, 0.5f), y), vec3(1.0f, 1.0f, 0.5f));
    EXPECT_EQ(mix(vec2(0.0f, 10.0f), vec2(4.0f, 20.0f), 0.25f), vec2(1.0f, 12.5f));
    EXPECT_EQ(mix(2.0f, 6.0f, 0.5f), 4.0f);
    EXPECT_EQ(clamp(vec3(-2.0f, 0.5f, 3.0f), 0.0f, 1.0f), vec3(0.0f, 0.5f, 1.0f));
    EXPECT_EQ(clamp(7, 0, 5), 5);
    EXPECT_EQ(min(ivec2(1, 5), ivec2(3, 2)), ivec2(1, 2));
    EXPECT_EQ(max(ivec2(1, 5), ivec2(3, 2)), ivec2(3, 5));
    EXPECT_EQ(abs(ivec3(-1, 0, 2)), ivec3(1, 0, 2));
}

TEST(Vec, IntegerArithmeticIsExact) {
    const ivec3 a(7, -8, 9), b(2, 3, -4);
    EXPECT_EQ(a + b, ivec3(9, -5, 5));
    EXPECT_EQ(a - b, ivec3(5, -11, 13));
    EXPECT_EQ(a * b, ivec3(14, -24, -36));
    EXPECT_EQ(a / b, ivec3(3, -2, -2));  // C++ integer division truncates toward zero
    EXPECT_EQ(a * 2, ivec3(14, -16, 18));
    EXPECT_EQ(dot(a, b), 14 - 24 - 36);
    EXPECT_EQ(cross(ivec3(1, 0, 0), ivec3(0, 1, 0)), ivec3(0, 0, 1));
}

TEST(Vec, NormalizeZeroIsNaN) {
    // Documented: GLSL leaves normalize(0) undefined; we produce NaNs rather than a value that
    // looks valid.
    const vec3 n = normalize(vec3(0.0f));
    EXPECT_TRUE(std::isnan(n.x) && std::isnan(n.y) && std::isnan(n.z));
}

TEST(Vec, AliasingIsSafe) {
    vec3 a(1.0f, 2.0f, 3.0f);
    const vec3 b(4.0f, 5.0f, 6.0f);
    a = a * b;
    EXPECT_EQ(a, vec3(4.0f, 10.0f, 18.0f));
    a += a;
    EXPECT_EQ(a, vec3(8.0f, 20.0f, 36.0f));
    a = cross(a, b);  // the result depends on every component of a: no partial overwrite
    EXPECT_EQ(a, vec3(20.0f * 6.0f - 36.0f * 5.0f, 36.0f * 4.0f - 8.0f * 6.0f,
                      8.0f * 5.0f - 20.0f * 4.0f));
    vec3 c(0.0f, 3.0f, 4.0f);
    c = normalize(c);
    EXPECT_EQ(c, vec3(0.0f, 0.6f, 0.8f));
    vec3 d(1.0f, -1.0f, 2.0f);
    d = reflect(d, vec3(0.0f, 1.0f, 0.0f));
    EXPECT_EQ(d, vec3(1.0f, 1.0f, 2.0f));
}

TEST(Vec, RadiansAndDegrees) {
    EXPECT_EQ(radians(180.0f), Pi);
    EXPECT_FLOAT_EQ(degrees(Pi), 180.0f);
    EXPECT_FLOAT_EQ(radians(90.0f), Pi / 2.0f);
    Random rng(104);
    for (int i = 0; i < RandomCases; ++i) {
        const float d = rng.uniform(-720.0f, 720.0f);
        // One multiplication by a constant in both; the constants may round differently by
        // one ulp, so allow 2 ulps of the result.
        EXPECT_NEAR(radians(d), glm::radians(d),
                    2 * std::numeric_limits<float>::epsilon() * std::abs(glm::radians(d)));
        EXPECT_NEAR(degrees(radians(d)), d, 4 * std::numeric_limits<float>::epsilon() * 720.0f);
    }
}

TEST(Vec, Printing) {
    std::ostringstream s;
    s << vec3(1.0f, -2.5f, 3.0f) << " " << ivec2(4, 5);
    EXPECT_EQ(s.str(), "(1, -2.5, 3) (4, 5)");
}

}  // namespace
}  // namespace sgl
