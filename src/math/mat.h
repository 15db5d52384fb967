// SPDX-License-Identifier: MIT
// Column-major matrices with column vectors, as OpenGL and GLSL use them: m[c] is column c,
// m[c][r] the element in row r. mat3/mat4 (float) and dmat4 (double).
#pragma once

#include <optional>

#include "math/vec.h"

namespace sgl {

template <int N, typename T>
struct Mat {
    Vec<N, T> col[N];

    /// The identity (GLSL mat4(1)).
    constexpr Mat() {
        for (int c = 0; c < N; ++c)
            for (int r = 0; r < N; ++r) col[c][r] = (c == r) ? T(1) : T(0);
    }
    /// s on the diagonal (GLSL matN(s)).
    constexpr explicit Mat(T s) {
        for (int c = 0; c < N; ++c)
            for (int r = 0; r < N; ++r) col[c][r] = (c == r) ? s : T(0);
    }
    constexpr Vec<N, T>& operator[](int c) { return col[c]; }
    constexpr const Vec<N, T>& operator[](int c) const { return col[c]; }

    /// From N*N values in column-major order (the glLoadMatrix layout).
    static constexpr Mat fromColumnMajor(const T* v) {
        Mat m;
        for (int c = 0; c < N; ++c)
            for (int r = 0; r < N; ++r) m[c][r] = v[c * N + r];
        return m;
    }
    /// From N*N values written row by row, as a matrix is printed on paper.
    static constexpr Mat fromRows(const T* v) {
        Mat m;
        for (int c = 0; c < N; ++c)
            for (int r = 0; r < N; ++r) m[c][r] = v[r * N + c];
        return m;
    }
    constexpr const T* data() const { return &col[0].x; }
};

using mat2 = Mat<2, float>;
using mat3 = Mat<3, float>;
using mat4 = Mat<4, float>;
using dmat3 = Mat<3, double>;
using dmat4 = Mat<4, double>;

template <int N, typename T>
constexpr Vec<N, T> operator*(const Mat<N, T>& m, const Vec<N, T>& v) {
    Vec<N, T> r(T(0));
    for (int c = 0; c < N; ++c) r += m[c] * v[c];
    return r;
}
template <int N, typename T>
constexpr Mat<N, T> operator*(const Mat<N, T>& a, const Mat<N, T>& b) {
    Mat<N, T> r;
    for (int c = 0; c < N; ++c) r[c] = a * b[c];
    return r;
}
template <int N, typename T>
constexpr Mat<N, T>& operator*=(Mat<N, T>& a, const Mat<N, T>& b) {
    return a = a * b;
}
template <int N, typename T>
constexpr bool operator==(const Mat<N, T>& a, const Mat<N, T>& b) {
    for (int c = 0; c < N; ++c)
        if (!(a[c] == b[c])) return false;
    return true;
}
template <int N, typename T>
std::ostream& operator<<(std::ostream& os, const Mat<N, T>& m) {
    os << "[";
    for (int r = 0; r < N; ++r) {
        os << (r ? "; " : "");
        for (int c = 0; c < N; ++c) os << (c ? " " : "") << m[c][r];
    }
    return os << "]";
}

template <int N, typename T>
constexpr Mat<N, T> transpose(const Mat<N, T>& m) {
    Mat<N, T> r;
    for (int c = 0; c < N; ++c)
        for (int rr = 0; rr < N; ++rr) r[c][rr] = m[rr][c];
    return r;
}

/// Upper-left 3x3 of a 4x4 (GLSL mat3(m4)).
template <typename T>
constexpr Mat<3, T> toMat3(const Mat<4, T>& m) {
    Mat<3, T> r;
    for (int c = 0; c < 3; ++c) r[c] = Vec<3, T>(m[c]);
    return r;
}
/// Embeds a 3x3 in a 4x4 with identity elsewhere.
template <typename T>
constexpr Mat<4, T> toMat4(const Mat<3, T>& m) {
    Mat<4, T> r;
    for (int c = 0; c < 3; ++c) r[c] = Vec<4, T>(m[c], T(0));
    return r;
}

template <int N, typename T>
T determinant(const Mat<N, T>& m);
/// The inverse, or nullopt when the matrix is singular (|det| not above a tiny relative
/// threshold, or not finite). The threshold is scale-invariant: m counts as singular when
/// |det| <= N^2 * epsilon(T) times the smaller of (product of column norms) and (product of
/// row norms), computed on m divided by a power of two (against over/underflow): about 1.9e-6 of
/// Hadamard's bound for mat4 (3.6e-15 for dmat4). So m * 1e-6 or diag(1e6, 1e6, 1e6, 1) still
/// inverts; rank-deficient, zero, NaN/inf input, or an inverse that overflows give nullopt.
/// Details in mat.cpp. Provided for N = 2, 3, 4 and T = float, double.
template <int N, typename T>
std::optional<Mat<N, T>> inverse(const Mat<N, T>& m);
/// The normal matrix transpose(inverse(mat3(m))); nullopt when mat3(m) is singular.
std::optional<mat3> normalMatrix(const mat4& m);

}  // namespace sgl
