// SPDX-License-Identifier: MIT
// Quaternion functions that are too long to inline: norms, rotation of vectors, conversion to
// and from rotation matrices, axis-angle and the interpolations (nlerp, slerp, mix).
#include "math/quat.h"

#include <algorithm>
#include <cmath>

namespace sgl {

namespace {

// A unit quaternion orthogonal to q in 4D (for |q| = 1): (x, y, z, w) . (-y, x, -w, z) = 0.
quat perpendicular(const quat& q) { return quat::fromXYZW(-q.y, q.x, -q.w, q.z); }

// The point at parameter t on the great-circle arc of the unit 3-sphere from a to b (both
// unit), without any sign flip. This is Shoemake's slerp, (sin((1-t)θ) a + sin(tθ) b) / sin θ,
// written in the equivalent Gram-Schmidt form a cos(tθ) + b⊥ sin(tθ), where
// b⊥ = (b - cos θ a) / sin θ is the unit direction of b orthogonal to a. The two are equal
// algebraically; this one never divides the result by sin θ, so it stays accurate near
// θ = pi (which mix() can reach), and θ = atan2(sin θ, cos θ) is accurate at every angle.
quat greatArc(const quat& a, const quat& b, float t) {
    const float cosTheta = dot(a, b);
    // Nearly parallel: sin θ -> 0 and the arc is a straight chord to float precision
    // (see SlerpLinearCosThreshold); the normalized lerp cannot produce 0 / 0.
    if (cosTheta > SlerpLinearCosThreshold) return normalize(a * (1.0f - t) + b * t);

    const quat orthogonal = b - a * cosTheta;
    const float sinTheta = length(orthogonal);
    const float theta = std::atan2(sinTheta, cosTheta);
    // Exactly opposite (only reachable from mix): every great circle through a reaches -a, so
    // pick a fixed one rather than normalizing rounding noise (or dividing 0 by 0).
    constexpr float OppositeSinThreshold = 1e-6f;
    const quat direction =
        sinTheta < OppositeSinThreshold ? perpendicular(a) : orthogonal / sinTheta;
    return a * std::cos(t * theta) + direction * std::sin(t * theta);
}

}  // namespace

std::ostream& operator<<(std::ostream& os, const quat& q) {
    return os << "quat(w=" << q.w << ", x=" << q.x << ", y=" << q.y << ", z=" << q.z << ")";
}

float length(const quat& q) { return std::sqrt(dot(q, q)); }

quat normalize(const quat& q) {
    const float n = length(q);
    if (n == 0.0f) return quat::identity();
    return q / n;
}

quat inverse(const quat& q) { return conjugate(q) / dot(q, q); }

vec3 rotate(const quat& q, const vec3& v) {
    // q (0, v) q* / |q|^2 expands to v + (2 / |q|^2) (w (u x v) + u x (u x v)) with u the
    // vector part (from (w^2 - u.u) v + 2 (u.v) u + 2 w (u x v) and u x (u x v) =
    // (u.v) u - (u.u) v): two cross products instead of two quaternion products.
    const float n = dot(q, q);
    if (n == 0.0f) return v;
    const vec3 u = q.xyz();
    const vec3 uv = cross(u, v);
    return v + (q.w * uv + cross(u, uv)) * (2.0f / n);
}

mat3 toMat3(const quat& q) {
    // The matrix of v -> q v q* / |q|^2. With s = 2 / |q|^2 this is the usual unit-quaternion
    // rotation matrix (s = 2), and it stays a pure rotation for any nonzero q.
    const float n = dot(q, q);
    const float s = n == 0.0f ? 0.0f : 2.0f / n;
    const float xx = q.x * q.x * s, yy = q.y * q.y * s, zz = q.z * q.z * s;
    const float xy = q.x * q.y * s, xz = q.x * q.z * s, yz = q.y * q.z * s;
    const float wx = q.w * q.x * s, wy = q.w * q.y * s, wz = q.w * q.z * s;
    mat3 m;
    m[0] = vec3(1.0f - (yy + zz), xy + wz, xz - wy);
    m[1] = vec3(xy - wz, 1.0f - (xx + zz), yz + wx);
    m[2] = vec3(xz + wy, yz - wx, 1.0f - (xx + yy));
    return m;
}

mat4 toMat4(const quat& q) { return sgl::toMat4(toMat3(q)); }

quat quatFromMat3(const mat3& m) {
    // a(r, c) = m[c][r]. For a rotation matrix of a unit q:
    //   1 + trace = 4 w^2,  1 + 2 a(i,i) - trace = 4 (component i)^2,
    //   a(2,1) - a(1,2) = 4 w x,  a(0,2) - a(2,0) = 4 w y,  a(1,0) - a(0,1) = 4 w z,
    //   a(0,1) + a(1,0) = 4 x y,  a(0,2) + a(2,0) = 4 x z,  a(1,2) + a(2,1) = 4 y z.
    // The largest of trace, a(0,0), a(1,1), a(2,2) picks the largest of w^2, x^2, y^2, z^2
    // (Shepperd 1978); that component is at least 1/2, so dividing by it is safe.
    const float m00 = m[0][0], m11 = m[1][1], m22 = m[2][2];
    const float trace = m00 + m11 + m22;
    quat q;
    if (trace >= m00 && trace >= m11 && trace >= m22) {
        const float w4 = 2.0f * std::sqrt(std::max(0.0f, 1.0f + trace));  // = 4|w|
        q = quat::fromWXYZ(0.25f * w4, (m[1][2] - m[2][1]) / w4, (m[2][0] - m[0][2]) / w4,
                           (m[0][1] - m[1][0]) / w4);
    } else if (m00 >= m11 && m00 >= m22) {
        const float x4 = 2.0f * std::sqrt(std::max(0.0f, 1.0f + m00 - m11 - m22));
        q = quat::fromWXYZ((m[1][2] - m[2][1]) / x4, 0.25f * x4, (m[1][0] + m[0][1]) / x4,
                           (m[2][0] + m[0][2]) / x4);
    } else if (m11 >= m22) {
        const float y4 = 2.0f * std::sqrt(std::max(0.0f, 1.0f - m00 + m11 - m22));
        q = quat::fromWXYZ((m[2][0] - m[0][2]) / y4, (m[1][0] + m[0][1]) / y4, 0.25f * y4,
                           (m[2][1] + m[1][2]) / y4);
    } else {
        const float z4 = 2.0f * std::sqrt(std::max(0.0f, 1.0f - m00 - m11 + m22));
        q = quat::fromWXYZ((m[0][1] - m[1][0]) / z4, (m[2][0] + m[0][2]) / z4,
                           (m[2][1] + m[1][2]) / z4, 0.25f * z4);
    }
    // Absorb any departure of m from orthonormality.
    return normalize(q);
}

quat angleAxis(float angleRadians, const vec3& axis) {
    const float len = length(axis);
    if (len == 0.0f) return quat::identity();
    const float half = 0.5f * angleRadians;
    return quat::fromScalarVector(std::cos(half), axis * (std::sin(half) / len));
}

float angle(const quat& q) { return 2.0f * std::atan2(length(q.xyz()), q.w); }

vec3 axis(const quat& q) {
    const vec3 v = q.xyz();
    const float n = length(v);
    if (n == 0.0f) return {0.0f, 0.0f, 1.0f};
    return v / n;
}

quat nlerp(const quat& a, const quat& b, float t) {
    const quat b2 = dot(a, b) < 0.0f ? -b : b;
    return normalize(a * (1.0f - t) + b2 * t);
}

quat slerp(const quat& a, const quat& b, float t) {
    const quat a1 = normalize(a);
    quat b1 = normalize(b);
    // Short path: -b is the same rotation as b and lies within 90 degrees (4D) of a.
    if (dot(a1, b1) < 0.0f) b1 = -b1;
    return greatArc(a1, b1, t);
}

quat mix(const quat& a, const quat& b, float t) { return greatArc(normalize(a), normalize(b), t); }

}  // namespace sgl
