// SPDX-License-Identifier: MIT
// Tests for math/mat.h and mat.cpp: layout, products, transpose, determinant, inverse (with
// the scale-invariant singularity test) and normalMatrix, against glm and on exact cases.
#include "math/mat.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <limits>
#include <sstream>

#include "math/math_test_util.h"

namespace sgl {
namespace {

using test::allNear;
using test::fromGlm;
using test::maxAbs;
using test::Random;
using test::toGlm;

constexpr int RandomCases = 300;

template <typename T>
constexpr T Eps = std::numeric_limits<T>::epsilon();

TEST(Mat, ConstructionAndLayout) {
    const mat3 id;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) EXPECT_EQ(id[c][r], c == r ? 1.0f : 0.0f);
    EXPECT_EQ(mat2(3.0f)[0][0], 3.0f);
    EXPECT_EQ(mat2(3.0f)[1][0], 0.0f);

    // fromRows takes the matrix as printed; fromColumnMajor the glLoadMatrix array.
    const float rows[4] = {1, 2,   // row 0
                           3, 4};  // row 1
    const mat2 m = mat2::fromRows(rows);
    EXPECT_EQ(m[1][0], 2.0f);  // column 1, row 0
    EXPECT_EQ(m[0][1], 3.0f);  // column 0, row 1
    const float cols[4] = {1, 3, 2, 4};
    EXPECT_EQ(mat2::fromColumnMajor(cols), m);
    // data() is column-major: the glUniformMatrix / glLoadMatrix layout.
    const float* d = m.data();
    EXPECT_EQ(d[0], 1.0f);
    EXPECT_EQ(d[1], 3.0f);
    EXPECT_EQ(d[2], 2.0f);
    EXPECT_EQ(d[3], 4.0f);
    static_assert(sizeof(mat4) == 16 * sizeof(float));
}

TEST(Mat, ExactProducts) {
    const float a[9] = {1, 2, 3,  //
                        4, 5, 6,  //
                        7, 8, 10};
    const float b[9] = {0, 1, 0,  //
                        1, 0, 0,  //
                        0, 0, 2};
    const mat3 A = mat3::fromRows(a), B = mat3::fromRows(b);
    // A * B swaps A's first two columns and doubles the third.
    const float ab[9] = {2, 1, 6,   //
                         5, 4, 12,  //
                         8, 7, 20};
    EXPECT_EQ(A * B, mat3::fromRows(ab));
    EXPECT_EQ(A * vec3(1.0f, 0.0f, -1.0f), vec3(-2.0f, -2.0f, -3.0f));
    EXPECT_EQ(A * mat3(), A);
    EXPECT_EQ(mat3() * A, A);
    const float at[9] = {1, 4, 7, 2, 5, 8, 3, 6, 10};
    EXPECT_EQ(transpose(A), mat3::fromRows(at));
}

template <int N, typename T>
void expectProductsMatchGlm(unsigned seed) {
    // Each entry is an N-term dot product; the order of the terms may differ from glm, so
    // allow N ulps of the sum of |terms| (entries in [-4, 4]: sum <= 16 N).
    Random rng(seed);
    const T tol = T(N) * Eps<T> * T(16 * N);
    for (int i = 0; i < RandomCases; ++i) {
        const Mat<N, T> a = rng.matrixIn<N, T>(T(-4), T(4));
        const Mat<N, T> b = rng.matrixIn<N, T>(T(-4), T(4));
        Vec<N, T> v;
        for (int k = 0; k < N; ++k) v[k] = T(rng.uniformD(-4, 4));
        EXPECT_TRUE(allNear(a * b, fromGlm(toGlm(a) * toGlm(b)), tol));
        EXPECT_TRUE(allNear(a * v, fromGlm(toGlm(a) * toGlm(v)), tol));
        EXPECT_EQ(transpose(a), fromGlm(glm::transpose(toGlm(a))));  // pure data movement
    }
}

TEST(Mat, ProductsMatchGlm) {
    expectProductsMatchGlm<2, float>(201);
    expectProductsMatchGlm<3, float>(202);
    expectProductsMatchGlm<4, float>(203);
    expectProductsMatchGlm<4, double>(204);
}

TEST(Mat, ProductAliasing) {
    // a = a * b and a *= a read all of a before writing it.
    Random rng(205);
    for (int i = 0; i < RandomCases; ++i) {
        const mat4 a0 = rng.matrixIn<4, float>(-2.0f, 2.0f);
        const mat4 b = rng.matrixIn<4, float>(-2.0f, 2.0f);
        const mat4 expectedAB = a0 * b;
        const mat4 expectedAA = a0 * a0;
        mat4 a = a0;
        a = a * b;
        EXPECT_EQ(a, expectedAB);
        a = a0;
        a *= b;
        EXPECT_EQ(a, expectedAB);
        a = a0;
        a *= a;
        EXPECT_EQ(a, expectedAA);
        mat4 c = b;
        c = a0 * c;
        EXPECT_EQ(c, expectedAB);
    }
}

TEST(Mat, ToMat3AndToMat4) {
    mat4 m;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m[c][r] = float(10 * c + r);
    const mat3 m3 = toMat3(m);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) EXPECT_EQ(m3[c][r], float(10 * c + r));
    const mat4 back = toMat4(m3);
    EXPECT_EQ(back[3], vec4(0.0f, 0.0f, 0.0f, 1.0f));
    EXPECT_EQ(back[0], vec4(0.0f, 1.0f, 2.0f, 0.0f));
    EXPECT_EQ(toMat3(back), m3);
}

TEST(Mat, DeterminantExactCases) {
    const float a2[4] = {1, 2, 3, 4};
    EXPECT_EQ(determinant(mat2::fromRows(a2)), -2.0f);
    const float a3[9] = {2, 0, 0, 0, 3, 0, 0, 0, 4};
    EXPECT_EQ(determinant(mat3::fromRows(a3)), 24.0f);
    const float a3b[9] = {1, 2, 3, 4, 5, 6, 7, 8, 10};
    EXPECT_EQ(determinant(mat3::fromRows(a3b)), -3.0f);
    // An odd permutation of the 4x4 identity (swap rows 1 and 2).
    const float p4[16] = {1, 0, 0, 0,  //
                          0, 0, 1, 0,  //
                          0, 1, 0, 0,  //
                          0, 0, 0, 1};
    EXPECT_EQ(determinant(mat4::fromRows(p4)), -1.0f);
    // Upper triangular: the product of the diagonal.
    const double u4[16] = {2, 7,  -3, 5,   //
                           0, -1, 4,  8,   //
                           0, 0,  3,  -6,  //
                           0, 0,  0,  0.5};
    EXPECT_EQ(determinant(dmat4::fromRows(u4)), -3.0);
    // A lower-triangular 4x4 with every sub-determinant exercised.
    EXPECT_EQ(determinant(transpose(dmat4::fromRows(u4))), -3.0);
    EXPECT_EQ(determinant(mat4(0.0f)), 0.0f);
}

// prod_c sum_r |m[c][r]|: bounds the permanent of |m|, i.e. the sum of |terms| of the Leibniz
// formula, so the rounding error of any expansion of det m is a few N ulps of it.
template <int N, typename T>
T leibnizBound(const Mat<N, T>& m) {
    T p = T(1);
    for (int c = 0; c < N; ++c) {
        T colSum = T(0);
        for (int r = 0; r < N; ++r) colSum += std::abs(m[c][r]);
        p *= colSum;
    }
    return p;
}
template <int N, typename T>
Mat<N, T> absEntries(const Mat<N, T>& m) {
    Mat<N, T> a;
    for (int c = 0; c < N; ++c) a[c] = abs(m[c]);
    return a;
}

template <int N, typename T>
void expectDeterminantMatchesGlm(unsigned seed) {
    // Expansion orders differ between libraries; each is within about N ulps of the Leibniz
    // bound, so allow 4N ulps of it for the difference of the two.
    Random rng(seed);
    for (int i = 0; i < RandomCases; ++i) {
        const Mat<N, T> m = rng.matrixIn<N, T>(T(-2), T(2));
        const T tol = T(4 * N) * Eps<T> * leibnizBound(m);
        EXPECT_NEAR(determinant(m), glm::determinant(toGlm(m)), tol);
        EXPECT_NEAR(determinant(transpose(m)), determinant(m), tol);
        // det(A B) = det A det B. The product's entries carry N ulps of |A| |B| each, so bound
        // the difference by 8N ulps of the Leibniz bound of |A| |B|.
        const Mat<N, T> b = rng.matrixIn<N, T>(T(-2), T(2));
        EXPECT_NEAR(determinant(m * b), determinant(m) * determinant(b),
                    T(8 * N) * Eps<T> * leibnizBound(absEntries(m) * absEntries(b)));
    }
}

TEST(Mat, DeterminantMatchesGlm) {
    expectDeterminantMatchesGlm<2, float>(211);
    expectDeterminantMatchesGlm<3, float>(212);
    expectDeterminantMatchesGlm<4, float>(213);
    expectDeterminantMatchesGlm<2, double>(214);
    expectDeterminantMatchesGlm<3, double>(215);
    expectDeterminantMatchesGlm<4, double>(216);
}

template <int N, typename T>
void expectInverseMatchesGlm(unsigned seed) {
    // The oracle is glm's inverse in double of the same (rounded) input. For condition number
    // kappa <= 4 and |inverse| entries <= 2, forward error is below about kappa * 8N ulps;
    // use 32 N ulps (float: 1.5e-5 for N = 4).
    Random rng(seed);
    const T tol = T(32 * N) * Eps<T>;
    for (int i = 0; i < RandomCases; ++i) {
        const Mat<N, T> m = rng.wellConditioned<N, T>();
        const std::optional<Mat<N, T>> inv = inverse(m);
        ASSERT_TRUE(inv.has_value()) << m;
        Mat<N, double> md;
        for (int c = 0; c < N; ++c)
            for (int r = 0; r < N; ++r) md[c][r] = double(m[c][r]);
        const Mat<N, double> oracle = fromGlm(glm::inverse(toGlm(md)));
        Mat<N, double> invd;
        for (int c = 0; c < N; ++c)
            for (int r = 0; r < N; ++r) invd[c][r] = double((*inv)[c][r]);
        EXPECT_TRUE(allNear(invd, oracle, double(tol)));
        // And the defining property, m * m^-1 = I.
        EXPECT_TRUE(allNear(m * *inv, Mat<N, T>(), tol));
        EXPECT_TRUE(allNear(*inv * m, Mat<N, T>(), tol));
    }
}

TEST(Mat, InverseMatchesGlm) {
    expectInverseMatchesGlm<2, float>(221);
    expectInverseMatchesGlm<3, float>(222);
    expectInverseMatchesGlm<4, float>(223);
    expectInverseMatchesGlm<2, double>(224);
    expectInverseMatchesGlm<3, double>(225);
    expectInverseMatchesGlm<4, double>(226);
}

TEST(Mat, InverseExactCases) {
    const float a[4] = {4, 7, 2, 6};  // det 10
    const float ainv[4] = {0.6f, -0.7f, -0.2f, 0.4f};
    EXPECT_TRUE(allNear(*inverse(mat2::fromRows(a)), mat2::fromRows(ainv), 1e-7));
    // Diagonal and permutation matrices invert exactly.
    mat4 d(0.0f);
    d[0][0] = 2.0f;
    d[1][1] = -4.0f;
    d[2][2] = 0.5f;
    d[3][3] = 8.0f;
    mat4 dinv(0.0f);
    dinv[0][0] = 0.5f;
    dinv[1][1] = -0.25f;
    dinv[2][2] = 2.0f;
    dinv[3][3] = 0.125f;
    EXPECT_EQ(inverse(d).value(), dinv);
    const float p3[9] = {0, 1, 0, 0, 0, 1, 1, 0, 0};
    EXPECT_EQ(inverse(mat3::fromRows(p3)).value(), transpose(mat3::fromRows(p3)));
    // An affine transform: the inverse of [I t] is [I -t].
    mat4 t;
    t[3] = vec4(1.0f, -2.0f, 3.0f, 1.0f);
    mat4 tinv;
    tinv[3] = vec4(-1.0f, 2.0f, -3.0f, 1.0f);
    EXPECT_EQ(inverse(t).value(), tinv);
}

TEST(Mat, InverseAliasing) {
    Random rng(227);
    for (int i = 0; i < RandomCases; ++i) {
        mat4 m = rng.wellConditioned<4, float>();
        const mat4 expected = inverse(m).value();
        m = inverse(m).value();
        EXPECT_EQ(m, expected);
    }
}

template <int N, typename T>
void expectInverseIsScaleInvariant(unsigned seed) {
    // inverse(s m) = inverse(m) / s. With s a power of two this is exact (the implementation
    // scales by powers of two); with s = 1e-6 or 1e6 only the rounding of s m differs, so
    // compare relative to |inverse| with the InverseMatchesGlm tolerance.
    Random rng(seed);
    const T scales[] = {T(1e-6), T(1e6), T(1e-20), T(1e20), T(0x1p-30)};
    for (int i = 0; i < RandomCases / 3; ++i) {
        const Mat<N, T> m = rng.wellConditioned<N, T>();
        const Mat<N, T> inv = inverse(m).value();
        for (const T s : scales) {
            Mat<N, T> sm;
            for (int c = 0; c < N; ++c) sm[c] = m[c] * s;
            const std::optional<Mat<N, T>> sinv = inverse(sm);
            ASSERT_TRUE(sinv.has_value()) << "scale " << s << ": " << sm;
            Mat<N, T> rescaled;
            for (int c = 0; c < N; ++c) rescaled[c] = (*sinv)[c] * s;
            EXPECT_TRUE(allNear(rescaled, inv, double(T(32 * N) * Eps<T>))) << "scale " << s;
        }
    }
}

TEST(Mat, InverseIsScaleInvariant) {
    expectInverseIsScaleInvariant<2, float>(231);
    expectInverseIsScaleInvariant<3, float>(232);
    expectInverseIsScaleInvariant<4, float>(233);
    expectInverseIsScaleInvariant<4, double>(234);
}

TEST(Mat, InverseOfColumnAndRowScaledMatrices) {
    // Scaling one axis by 1e6 (a large scene scale) keeps the matrix invertible: the test is
    // relative to the Hadamard bound, not to max|m|^N (which would reject it).
    mat4 s;
    s[0][0] = s[1][1] = s[2][2] = 1e6f;
    const mat4 sinv = inverse(s).value();
    EXPECT_FLOAT_EQ(sinv[0][0], 1.0f / 1e6f);
    EXPECT_EQ(sinv[3][3], 1.0f);
    // Row-scaled: [[1e7, 1e7], [1, 2]] = diag(1e7, 1) [[1, 1], [1, 2]]. Against the column
    // bound alone its ratio is 1e-7 (below threshold); the row bound sees ratio 0.32.
    const float r[4] = {1e7f, 1e7f, 1.0f, 2.0f};
    const mat2 m = mat2::fromRows(r);
    const std::optional<mat2> minv = inverse(m);
    ASSERT_TRUE(minv.has_value());
    EXPECT_TRUE(allNear(m * *minv, mat2(), 1e-6));
    // Its transpose is column-scaled; the column bound accepts it.
    const std::optional<mat2> mtinv = inverse(transpose(m));
    ASSERT_TRUE(mtinv.has_value());
    EXPECT_TRUE(allNear(transpose(m) * *mtinv, mat2(), 1e-6));
}

template <int N, typename T>
Mat<N, T> rankDeficient(Random& rng) {
    // Last column a random combination of the others, computed in T: the result is singular up
    // to the rounding of that combination (relative error ~ 1 ulp).
    Mat<N, T> m = rng.matrixIn<N, T>(T(-1), T(1));
    Vec<N, T> last(T(0));
    for (int c = 0; c < N - 1; ++c) last += m[c] * T(rng.uniformD(0.25, 1.0));
    const int slot = rng.integer(0, N - 1);  // move the dependent column anywhere
    m[N - 1] = m[slot];
    m[slot] = last;
    return rng.integer(0, 1) ? m : transpose(m);  // and sometimes a dependent row instead
}

template <int N, typename T>
void expectSingularIsRejected(unsigned seed) {
    Random rng(seed);
    for (int i = 0; i < RandomCases; ++i) {
        const Mat<N, T> m = rankDeficient<N, T>(rng);
        EXPECT_FALSE(inverse(m).has_value()) << "det " << determinant(m) << " " << m;
    }
    EXPECT_FALSE(inverse(Mat<N, T>(T(0))).has_value());
    // Two equal columns; a zero row.
    Mat<N, T> m = rng.matrixIn<N, T>(T(-1), T(1));
    m[1] = m[0];
    EXPECT_FALSE(inverse(m).has_value());
    m = rng.matrixIn<N, T>(T(-1), T(1));
    for (int c = 0; c < N; ++c) m[c][N - 1] = T(0);
    EXPECT_FALSE(inverse(m).has_value());
    // Non-finite input, anywhere in the matrix, even when the rest is the identity.
    const T bad[] = {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity(),
                     -std::numeric_limits<T>::infinity()};
    for (const T b : bad) {
        for (int c = 0; c < N; ++c) {
            Mat<N, T> id;
            id[c][(c + 1) % N] = b;
            EXPECT_FALSE(inverse(id).has_value()) << id;
        }
        EXPECT_FALSE(inverse(Mat<N, T>(b)).has_value());
    }
}

TEST(Mat, InverseOfSingularIsNullopt) {
    expectSingularIsRejected<2, float>(241);
    expectSingularIsRejected<3, float>(242);
    expectSingularIsRejected<4, float>(243);
    expectSingularIsRejected<2, double>(244);
    expectSingularIsRejected<3, double>(245);
    expectSingularIsRejected<4, double>(246);
}

TEST(Mat, InverseThresholdBoundary) {
    // [[1, 1], [1, 1 + d]]: det = d, Hadamard bound ~ 2, so the ratio is d / 2. The threshold
    // is N^2 ulps = 4.8e-7 for mat2: one ulp of perturbation (d = 1.2e-7) is rejected as
    // rounding noise, d = 1e-5 (condition number ~4e5) still inverts.
    const float tiny[4] = {1.0f, 1.0f, 1.0f, std::nextafter(1.0f, 2.0f)};
    EXPECT_FALSE(inverse(mat2::fromRows(tiny)).has_value());
    const float small[4] = {1.0f, 1.0f, 1.0f, 1.0f + 1e-5f};
    const std::optional<mat2> inv = inverse(mat2::fromRows(small));
    ASSERT_TRUE(inv.has_value());
    EXPECT_NEAR((*inv)[0][0], 1.0f / 1e-5f, 0.01f * 1e5f);  // 1 + 1e-5f is 1 + 1.0014e-5
    // The same one-ulp matrix in double is far above double's threshold.
    const double tinyD[4] = {1.0, 1.0, 1.0, 1.0 + 1.1920929e-7};
    EXPECT_TRUE(inverse(Mat<2, double>::fromRows(tinyD)).has_value());
}

TEST(Mat, InverseThatOverflowsIsNullopt) {
    // diag(1e-39, 1) is well conditioned after column scaling, but 1 / 1e-39 overflows float.
    mat2 m;
    m[0][0] = 1e-39f;  // subnormal
    EXPECT_FALSE(inverse(m).has_value());
    // In double it is fine.
    Mat<2, double> md;
    md[0][0] = 1e-39;
    EXPECT_DOUBLE_EQ(inverse(md).value()[0][0], 1.0 / 1e-39);
}

mat4 scale4(float x, float y, float z) {
    mat4 m;
    m[0][0] = x;
    m[1][1] = y;
    m[2][2] = z;
    return m;
}

TEST(Mat, NormalMatrixMatchesGlm) {
    // normalMatrix = transpose(inverse(mat3(m))); glm::inverseTranspose computes the same
    // from the same float input, so they agree to a few ulps of |entries| (<= ~4 here).
    Random rng(251);
    for (int i = 0; i < RandomCases; ++i) {
        mat4 m = toMat4(rng.wellConditioned<3, float>());
        m[3] = vec4(rng.vec3In(-10.0f, 10.0f), 1.0f);  // translation must not matter
        const std::optional<mat3> n = normalMatrix(m);
        ASSERT_TRUE(n.has_value());
        EXPECT_TRUE(allNear(*n, fromGlm(glm::inverseTranspose(glm::mat3(toGlm(m)))), 2e-5));
        // The defining property: a normal stays perpendicular to transformed tangents.
        const vec3 normal = rng.unitVec3();
        vec3 tangent = cross(normal, rng.unitVec3());
        tangent = normalize(tangent);
        const vec3 mt = toMat3(m) * tangent;
        const vec3 mn = *n * normal;
        EXPECT_NEAR(dot(mn, mt), 0.0f, 1e-5f * length(mn) * length(mt));
    }
    // A non-uniform scale: normals scale by the reciprocal.
    const std::optional<mat3> ns = normalMatrix(scale4(1.0f, 2.0f, 4.0f));
    ASSERT_TRUE(ns.has_value());
    EXPECT_TRUE(allNear(*ns, toMat3(scale4(1.0f, 0.5f, 0.25f)), 0.0));
    // A flattening scale has no normal matrix.
    mat4 flat;
    flat[2][2] = 0.0f;
    EXPECT_FALSE(normalMatrix(flat).has_value());
}

TEST(Mat, Printing) {
    const float r[4] = {1, 2, 3, 4};
    std::ostringstream s;
    s << mat2::fromRows(r);
    EXPECT_EQ(s.str(), "[1 2; 3 4]");
}

}  // namespace
}  // namespace sgl
