// SPDX-License-Identifier: MIT
// Unit quaternions for rotations (scene/ node orientations, camera control, keyframe
// interpolation). Hamilton convention (i^2 = j^2 = k^2 = ijk = -1), acting on column vectors
// as v' = q v q^-1, so toMat3(a * b) = toMat3(a) * toMat3(b): the product applies b first.
// Names follow glm/GLSL extensions (angleAxis, slerp, mix, conjugate, toMat4); storage order is
// x, y, z, w, and values are built only through named factories so that the order of
// arguments is always visible at the call site.
#pragma once

#include <ostream>

#include "math/mat.h"
#include "math/vec.h"

namespace sgl {

/// A quaternion w + x i + y j + z k, stored as x, y, z, w (the layout of a vec4 with w last).
/// Not an aggregate on purpose: quat{a, b, c, d} does not compile, so use fromWXYZ/fromXYZW.
/// The default value is the identity rotation.
struct quat {
    float x = 0.0f, y = 0.0f, z = 0.0f, w = 1.0f;

    constexpr quat() = default;

    /// Scalar part first, as the quaternion is written on paper (and as glm's quat(w, x, y, z)).
    static constexpr quat fromWXYZ(float w_, float x_, float y_, float z_) {
        return quat(x_, y_, z_, w_);
    }
    /// Storage order, e.g. from a glTF rotation or a vec4 read from a file.
    static constexpr quat fromXYZW(float x_, float y_, float z_, float w_) {
        return quat(x_, y_, z_, w_);
    }
    /// From the scalar part w and the vector part v = (x, y, z).
    static constexpr quat fromScalarVector(float w_, const vec3& v) {
        return quat(v.x, v.y, v.z, w_);
    }
    /// The identity rotation (0, 0, 0, 1).
    static constexpr quat identity() { return quat(); }

    /// The vector (imaginary) part (x, y, z).
    constexpr vec3 xyz() const { return {x, y, z}; }

  private:
    constexpr quat(float x_, float y_, float z_, float w_) : x(x_), y(y_), z(z_), w(w_) {}
};

/// If the cosine of the angle between two quaternions (their dot product, after the short-path
/// sign flip for slerp) is above this, slerp and mix use a normalized linear interpolation.
/// At cos = 0.9999 the 4D angle is 0.0141 rad; the largest deviation of the normalized lerp
/// from the great-circle arc is about 0.016 * angle^3 = 4.5e-8 rad there (t near 0.21), below
/// the spacing of floats just under 1 (6e-8), so the switch is invisible in float.
constexpr float SlerpLinearCosThreshold = 0.9999f;

// Component-wise arithmetic (quaternions as 4-vectors).
constexpr quat operator+(const quat& a, const quat& b) {
    return quat::fromXYZW(a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w);
}
constexpr quat operator-(const quat& a, const quat& b) {
    return quat::fromXYZW(a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w);
}
constexpr quat operator-(const quat& q) { return quat::fromXYZW(-q.x, -q.y, -q.z, -q.w); }
constexpr quat operator*(const quat& q, float s) {
    return quat::fromXYZW(q.x * s, q.y * s, q.z * s, q.w * s);
}
constexpr quat operator*(float s, const quat& q) { return q * s; }
constexpr quat operator/(const quat& q, float s) {
    return quat::fromXYZW(q.x / s, q.y / s, q.z / s, q.w / s);
}

/// The Hamilton product: (w1 w2 - v1.v2, w1 v2 + w2 v1 + v1 x v2). Not commutative; as a
/// rotation, a * b applies b first, then a.
constexpr quat operator*(const quat& a, const quat& b) {
    return quat::fromWXYZ(a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
                          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
                          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w);
}
constexpr quat& operator*=(quat& a, const quat& b) { return a = a * b; }

/// Exact component-wise equality (q and -q, the same rotation, compare unequal).
constexpr bool operator==(const quat& a, const quat& b) {
    return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
}
/// Prints "quat(w=…, x=…, y=…, z=…)", scalar part first.
std::ostream& operator<<(std::ostream& os, const quat& q);

/// The 4D dot product; for unit quaternions, the cosine of half the rotation between them.
constexpr float dot(const quat& a, const quat& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}
/// The 4D Euclidean norm.
float length(const quat& q);
/// q / length(q). The zero quaternion, which has no direction, gives the identity (as glm).
quat normalize(const quat& q);
/// (w, -v): the inverse of a unit quaternion.
constexpr quat conjugate(const quat& q) { return quat::fromXYZW(-q.x, -q.y, -q.z, q.w); }
/// conjugate(q) / dot(q, q), so q * inverse(q) = identity for any nonzero q. q must be nonzero
/// (the zero quaternion gives infinities and NaNs, as 1 / 0 does).
quat inverse(const quat& q);

/// Rotates v by q: the vector part of q (0, v) q^-1. Valid for any nonzero q (the norm cancels,
/// so a non-unit q rotates without scaling); the zero quaternion leaves v unchanged.
vec3 rotate(const quat& q, const vec3& v);
/// The rotation matrix of q: toMat3(q) * v == rotate(q, v). Same conventions as rotate().
mat3 toMat3(const quat& q);
/// toMat3(q) embedded in a 4x4 (no translation).
mat4 toMat4(const quat& q);
/// The unit quaternion of a rotation matrix (orthonormal, determinant +1), by Shepperd's method
/// (S. W. Shepperd, "Quaternion from rotation matrix", J. Guidance and Control 1(3), 1978):
/// the largest of |w|, |x|, |y|, |z| is taken from a square root of the diagonal and the others
/// from off-diagonal sums over it, so no division by a small number happens, for any rotation
/// including 180 degrees. The result is normalized; which of q and -q comes back is unspecified.
quat quatFromMat3(const mat3& m);

/// The rotation by angleRadians (right-hand rule) about axis (any nonzero length; normalized
/// here): (axis sin(angle/2), cos(angle/2)). A zero axis gives the identity.
quat angleAxis(float angleRadians, const vec3& axis);
/// The rotation angle of q in radians, 2 atan2(|v|, w), in [0, 2 pi] (a unit q with w < 0 gives
/// an angle above pi; -q gives 2 pi minus it about the same axis). Any nonzero q.
float angle(const quat& q);
/// The unit rotation axis of q; (0, 0, 1) when q has no vector part (the identity).
vec3 axis(const quat& q);

/// Normalized linear interpolation, short path: b is negated when dot(a, b) < 0, then
/// normalize((1 - t) a + t b). Cheaper than slerp and on the same arc, but not constant speed: the
/// angle advances faster near t = 0.5 than at the ends.
quat nlerp(const quat& a, const quat& b, float t);
/// Spherical linear interpolation (K. Shoemake, "Animating rotation with quaternion curves",
/// SIGGRAPH 1985), short path: b is negated when dot(a, b) < 0, so the rotation goes the short
/// way round (at most 180 degrees). Constant angular speed in t. Inputs are normalized first;
/// the result is a unit quaternion, and is never NaN for finite inputs: below the angle of
/// SlerpLinearCosThreshold it is the normalized lerp. t outside [0, 1] extrapolates.
quat slerp(const quat& a, const quat& b, float t);
/// Oriented slerp, as glm's mix and GLSL-style mix(x, y, a): like slerp but WITHOUT the sign
/// flip, so when dot(a, b) < 0 it takes the long way (more than 180 degrees of rotation)
/// although a and -a are the same rotation. When a and b are exactly opposite (sin of the 4D
/// angle below 1e-6) the arc is undefined; it then turns through a fixed quaternion
/// perpendicular to a. Never NaN for finite inputs.
quat mix(const quat& a, const quat& b, float t);

}  // namespace sgl
