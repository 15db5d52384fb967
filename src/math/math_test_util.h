// SPDX-License-Identifier: MIT
// Test-only helpers shared by the math unit tests: conversions to and from glm (the oracle,
// used only here), seeded random inputs, and gtest assertions that print both values when a
// component-wise comparison fails. Not part of the softgl_math library.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <random>
#include <sstream>

#include "math/mat.h"
#include "math/quat.h"
#include "math/vec.h"

namespace sgl::test {

// Conversions. glm's quat constructor takes (w, x, y, z); its storage is x, y, z, w.
template <int N, typename T>
glm::vec<N, T> toGlm(const Vec<N, T>& v) {
    glm::vec<N, T> r;
    for (int i = 0; i < N; ++i) r[i] = v[i];
    return r;
}
template <int N, typename T>
Vec<N, T> fromGlm(const glm::vec<N, T>& v) {
    Vec<N, T> r;
    for (int i = 0; i < N; ++i) r[i] = v[i];
    return r;
}
template <int N, typename T>
glm::mat<N, N, T> toGlm(const Mat<N, T>& m) {
    glm::mat<N, N, T> r;
    for (int c = 0; c < N; ++c)
        for (int k = 0; k < N; ++k) r[c][k] = m[c][k];
    return r;
}
template <int N, typename T>
Mat<N, T> fromGlm(const glm::mat<N, N, T>& m) {
    Mat<N, T> r;
    for (int c = 0; c < N; ++c)
        for (int k = 0; k < N; ++k) r[c][k] = m[c][k];
    return r;
}
inline glm::quat toGlm(const quat& q) { return glm::quat(q.w, q.x, q.y, q.z); }
inline quat fromGlm(const glm::quat& q) { return quat::fromWXYZ(q.w, q.x, q.y, q.z); }

// Largest absolute component-wise difference.
template <int N, typename T>
T maxAbsDiff(const Vec<N, T>& a, const Vec<N, T>& b) {
    T d = T(0);
    for (int i = 0; i < N; ++i) d = std::max(d, std::abs(a[i] - b[i]));
    return d;
}
template <int N, typename T>
T maxAbsDiff(const Mat<N, T>& a, const Mat<N, T>& b) {
    T d = T(0);
    for (int c = 0; c < N; ++c) d = std::max(d, maxAbsDiff(a[c], b[c]));
    return d;
}
inline float maxAbsDiff(const quat& a, const quat& b) {
    return std::max(std::max(std::abs(a.x - b.x), std::abs(a.y - b.y)),
                    std::max(std::abs(a.z - b.z), std::abs(a.w - b.w)));
}
template <int N, typename T>
T maxAbs(const Mat<N, T>& m) {
    return maxAbsDiff(m, Mat<N, T>(T(0)));
}

// Component-wise |a - b| <= tol, with NaN failing; prints both on failure.
template <typename A>
::testing::AssertionResult allNear(const A& a, const A& b, double tol) {
    const double d = static_cast<double>(maxAbsDiff(a, b));
    if (d <= tol) return ::testing::AssertionSuccess();
    std::ostringstream s;
    s.precision(9);
    s << "max |a - b| = " << d << " > " << tol << "\n  a = " << a << "\n  b = " << b;
    return ::testing::AssertionFailure() << s.str();
}
// q and -q are the same rotation: near either.
inline ::testing::AssertionResult sameRotation(const quat& a, const quat& b, double tol) {
    const double d = std::min(maxAbsDiff(a, b), maxAbsDiff(a, -b));
    if (d <= tol) return ::testing::AssertionSuccess();
    std::ostringstream s;
    s.precision(9);
    s << "min(|a - b|, |a + b|) = " << d << " > " << tol << "\n  a = " << a << "\n  b = " << b;
    return ::testing::AssertionFailure() << s.str();
}

// Seeded random inputs. Every test owns its generator with a fixed seed, so a failure
// reproduces exactly.
class Random {
  public:
    explicit Random(unsigned seed) : engine_(seed) {}
    float uniform(float lo, float hi) {
        return std::uniform_real_distribution<float>(lo, hi)(engine_);
    }
    double uniformD(double lo, double hi) {
        return std::uniform_real_distribution<double>(lo, hi)(engine_);
    }
    float gaussian() { return std::normal_distribution<float>(0.0f, 1.0f)(engine_); }
    int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine_); }
    vec3 vec3In(float lo, float hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
    vec4 vec4In(float lo, float hi) {
        return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)};
    }
    /// A direction uniformly distributed on the unit sphere.
    vec3 unitVec3() {
        for (;;) {
            const vec3 v(gaussian(), gaussian(), gaussian());
            const float n = length(v);
            if (n > 1e-3f) return v / n;
        }
    }
    /// A rotation uniformly distributed over SO(3) (a uniform point on the unit 3-sphere).
    quat unitQuat() {
        for (;;) {
            const quat q = quat::fromXYZW(gaussian(), gaussian(), gaussian(), gaussian());
            const float n = length(q);
            if (n > 1e-3f) return q / n;
        }
    }
    template <int N, typename T>
    Mat<N, T> matrixIn(T lo, T hi) {
        Mat<N, T> m;
        for (int c = 0; c < N; ++c)
            for (int r = 0; r < N; ++r) m[c][r] = T(uniformD(double(lo), double(hi)));
        return m;
    }
    /// A matrix with condition number at most 4: Q1 diag(s) Q2 with random orthogonal Q1, Q2
    /// (Gram-Schmidt of random columns, computed in double) and singular values in [0.5, 2].
    template <int N, typename T>
    Mat<N, T> wellConditioned() {
        const Mat<N, double> q1 = orthogonal<N>(), q2 = orthogonal<N>();
        Mat<N, double> d(0.0);
        for (int i = 0; i < N; ++i) d[i][i] = uniformD(0.5, 2.0) * (integer(0, 1) ? 1.0 : -1.0);
        const Mat<N, double> md = q1 * d * q2;
        Mat<N, T> m;
        for (int c = 0; c < N; ++c)
            for (int r = 0; r < N; ++r) m[c][r] = T(md[c][r]);
        return m;
    }

  private:
    template <int N>
    Mat<N, double> orthogonal() {
        Mat<N, double> q;
        for (;;) {
            bool ok = true;
            for (int c = 0; c < N && ok; ++c) {
                Vec<N, double> v;
                for (int r = 0; r < N; ++r) v[r] = double(gaussian());
                for (int k = 0; k < c; ++k) v -= q[k] * dot(q[k], v);
                const double n = length(v);
                ok = n > 1e-3;
                q[c] = v / n;
            }
            if (ok) return q;
        }
    }
    std::mt19937 engine_;
};

}  // namespace sgl::test
