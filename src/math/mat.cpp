// SPDX-License-Identifier: MIT
// Determinant, inverse and normal matrix for the square matrices of mat.h (N = 2, 3, 4; float
// and double), by cofactor expansion (the adjugate over the determinant): closed-form, no
// pivoting branches, and accurate to a few ulps times the condition number for N <= 4. The
// singularity test is scale-invariant: see the comment on inverse() below.
#include "math/mat.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sgl {

namespace {

// The 2x2 minor of rows (r0, r1) and columns (c0, c1) of m, written in (row, column) terms:
// a(r0,c0) a(r1,c1) - a(r0,c1) a(r1,c0), where a(r, c) = m[c][r].
template <typename T>
T minor2(const Mat<4, T>& m, int r0, int r1, int c0, int c1) {
    return m[c0][r0] * m[c1][r1] - m[c1][r0] * m[c0][r1];
}

// The cofactor matrix C of a 4x4: C(i,j) = (-1)^(i+j) M(i,j), where the minor M(i,j) is the
// determinant of m without row i and column j. Each 3x3 minor is expanded along one of its
// rows against 2x2 minors of the two rows that remain (Laplace expansion), so only the 12
// distinct 2x2 minors of rows {0,1} and rows {2,3} are computed. Returned as cof[i][j].
template <typename T>
void cofactors4(const Mat<4, T>& m, T cof[4][4]) {
    // Rows 0,1 and rows 2,3: pair[c0][c1] = the 2x2 minor on columns (c0, c1).
    T top[4][4] = {};
    T bottom[4][4] = {};
    for (int c0 = 0; c0 < 4; ++c0) {
        for (int c1 = c0 + 1; c1 < 4; ++c1) {
            top[c0][c1] = minor2(m, 0, 1, c0, c1);
            bottom[c0][c1] = minor2(m, 2, 3, c0, c1);
        }
    }
    for (int j = 0; j < 4; ++j) {
        // The three columns left when column j is removed, in increasing order.
        int c[3];
        for (int k = 0, n = 0; k < 4; ++k)
            if (k != j) c[n++] = k;
        // Rows 0 and 1 removed in turn: the 3x3 keeps one of them on top of rows 2,3, so expand
        // along that top row: M = a(r,c0) B(c1,c2) - a(r,c1) B(c0,c2) + a(r,c2) B(c0,c1).
        auto topRowMinor = [&](int r) {
            return m[c[0]][r] * bottom[c[1]][c[2]] - m[c[1]][r] * bottom[c[0]][c[2]] +
                   m[c[2]][r] * bottom[c[0]][c[1]];
        };
        // Rows 2 and 3 removed in turn: the 3x3 keeps one of them below rows 0,1, so expand
        // along that bottom row (cofactor signs +,-,+ on the third row of a 3x3).
        auto bottomRowMinor = [&](int r) {
            return m[c[0]][r] * top[c[1]][c[2]] - m[c[1]][r] * top[c[0]][c[2]] +
                   m[c[2]][r] * top[c[0]][c[1]];
        };
        const T sign = (j % 2 == 0) ? T(1) : T(-1);
        cof[0][j] = sign * topRowMinor(1);
        cof[1][j] = -sign * topRowMinor(0);
        cof[2][j] = sign * bottomRowMinor(3);
        cof[3][j] = -sign * bottomRowMinor(2);
    }
}

template <int N, typename T>
bool allFinite(const Mat<N, T>& m) {
    for (int c = 0; c < N; ++c)
        for (int r = 0; r < N; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

// The transposed cofactor matrix (the adjugate) and the determinant. inverse = adj / det.
template <int N, typename T>
T adjugate(const Mat<N, T>& m, Mat<N, T>& adj) {
    if constexpr (N == 2) {
        // [a b; c d]^-1 = [d -b; -c a] / (ad - bc), stored column by column.
        adj[0] = Vec<2, T>(m[1][1], -m[0][1]);
        adj[1] = Vec<2, T>(-m[1][0], m[0][0]);
        return m[0][0] * m[1][1] - m[1][0] * m[0][1];
    } else if constexpr (N == 3) {
        // With columns c0, c1, c2, the rows of the inverse are (c1 x c2), (c2 x c0), (c0 x c1)
        // over det = c0 . (c1 x c2): each row is orthogonal to two columns, so A^-1 A = I.
        const Vec<3, T> r0 = cross(m[1], m[2]);
        const Vec<3, T> r1 = cross(m[2], m[0]);
        const Vec<3, T> r2 = cross(m[0], m[1]);
        for (int c = 0; c < 3; ++c) adj[c] = Vec<3, T>(r0[c], r1[c], r2[c]);
        return dot(m[0], r0);
    } else {
        static_assert(N == 4, "determinant/inverse are implemented for N = 2, 3, 4");
        T cof[4][4];
        cofactors4(m, cof);
        // adj(r, c) = C(c, r); in storage adj[c][r] = adj(r, c) = C(c, r) = cof[c][r].
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) adj[c][r] = cof[c][r];
        // Expansion along row 0: det = sum_j a(0, j) C(0, j).
        return m[0][0] * cof[0][0] + m[1][0] * cof[0][1] + m[2][0] * cof[0][2] +
               m[3][0] * cof[0][3];
    }
}

// Product of the column norms and product of the row norms of m (Hadamard's bound: |det m| is
// at most either product, with equality exactly for orthogonal columns / rows).
template <int N, typename T>
void hadamardBounds(const Mat<N, T>& m, T& columns, T& rows) {
    columns = T(1);
    rows = T(1);
    for (int i = 0; i < N; ++i) {
        T rowSq = T(0);
        for (int k = 0; k < N; ++k) rowSq += m[k][i] * m[k][i];
        columns *= length(m[i]);
        rows *= std::sqrt(rowSq);
    }
}

}  // namespace

template <int N, typename T>
T determinant(const Mat<N, T>& m) {
    Mat<N, T> adj;
    return adjugate(m, adj);
}

/// Singularity test. Let B = m / 2^e with 2^e the smallest power of two above max |m_ij| (an
/// exact scaling, so B's entries lie in (-1, 1) with the largest at least 1/2, and over- or
/// underflow in det B cannot come from the overall scale of m). B is treated as singular when
///
///     |det B| <= N^2 * epsilon(T) * min(prod_i |col_i(B)|, prod_i |row_i(B)|),
///
/// i.e. when det B is smaller than its Hadamard bound (the product of column norms, or of row
/// norms, whichever is smaller) by a factor of N^2 ulps: about 1.9e-6 for mat4 and 3.6e-15 for
/// dmat4. The ratio |det| / Hadamard bound is 1 for any orthogonal matrix and is invariant
/// under scaling the whole matrix, any single column (for the column bound) or any single row
/// (for the row bound), so m * 1e-6, diag(1e6, 1e6, 1e6, 1) and a perspective projection all
/// invert, while a rank-deficient matrix, whose cofactor-expanded det is only rounding noise
/// (a few ulps of the bound), does not. Below the threshold, det B is within a small factor
/// of the worst-case rounding error of its own expansion (about epsilon times the bound), so
/// neither its size nor its sign can be trusted. In condition-number terms (for B with columns
/// scaled to unit length): with one small singular value, as in the usual near-singular
/// matrix, the cut-off is a condition number of about 1 / (N^2 epsilon) (~5e5 for mat4); with
/// several comparably small ones (a nearly rank-1 matrix) it comes earlier, down to about 200
/// for mat4, a deliberately conservative choice for such matrices.
/// Non-finite entries, a zero matrix and a non-finite result also give nullopt.
template <int N, typename T>
std::optional<Mat<N, T>> inverse(const Mat<N, T>& m) {
    if (!allFinite(m)) return std::nullopt;

    // Scale by a power of two so that the largest entry is in [1/2, 1) (exact in floating point).
    T maxAbs = T(0);
    for (int c = 0; c < N; ++c)
        for (int r = 0; r < N; ++r) maxAbs = std::max(maxAbs, std::abs(m[c][r]));
    if (maxAbs == T(0)) return std::nullopt;
    int exponent = 0;
    std::frexp(maxAbs, &exponent);  // maxAbs = f * 2^exponent with f in [0.5, 1)
    Mat<N, T> b;
    for (int c = 0; c < N; ++c)
        for (int r = 0; r < N; ++r) b[c][r] = std::ldexp(m[c][r], -exponent);

    // Test |det B| against its Hadamard bound.
    Mat<N, T> adj;
    const T det = adjugate(b, adj);
    T columnBound, rowBound;
    hadamardBounds(b, columnBound, rowBound);
    const T threshold =
        T(N * N) * std::numeric_limits<T>::epsilon() * std::min(columnBound, rowBound);
    // Negated comparison, so that a NaN det also counts as singular.
    if (!(std::abs(det) > threshold)) return std::nullopt;

    // m^-1 = (B * 2^e)^-1 = B^-1 * 2^-e = adj(B) / det(B) * 2^-e.
    const T invDet = T(1) / det;
    Mat<N, T> result;
    for (int c = 0; c < N; ++c)
        for (int r = 0; r < N; ++r) result[c][r] = std::ldexp(adj[c][r] * invDet, -exponent);
    if (!allFinite(result)) return std::nullopt;
    return result;
}

std::optional<mat3> normalMatrix(const mat4& m) {
    const std::optional<mat3> inv = inverse(toMat3(m));
    if (!inv) return std::nullopt;
    return transpose(*inv);
}

// Explicit instantiations: the only sizes and scalar types the library provides.
template float determinant(const Mat<2, float>&);
template float determinant(const Mat<3, float>&);
template float determinant(const Mat<4, float>&);
template double determinant(const Mat<2, double>&);
template double determinant(const Mat<3, double>&);
template double determinant(const Mat<4, double>&);
template std::optional<Mat<2, float>> inverse(const Mat<2, float>&);
template std::optional<Mat<3, float>> inverse(const Mat<3, float>&);
template std::optional<Mat<4, float>> inverse(const Mat<4, float>&);
template std::optional<Mat<2, double>> inverse(const Mat<2, double>&);
template std::optional<Mat<3, double>> inverse(const Mat<3, double>&);
template std::optional<Mat<4, double>> inverse(const Mat<4, double>&);

}  // namespace sgl
