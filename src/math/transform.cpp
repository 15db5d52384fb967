// SPDX-License-Identifier: MIT
// The matrices of transform.h, each written out entry by entry as its GL / GLU reference page
// prints it (row r, column c of the page is m[c][r] here).
#include "math/transform.h"

#include <cmath>

namespace sgl {

namespace {

// The rotation about a unit axis n with the given sine and cosine (Rodrigues' formula,
// R = c I + s [n]x + (1 - c) n n^T), as printed on the glRotate reference page.
mat4 rotationFromSinCos(float s, float c, const vec3& n) {
    const float k = 1.0f - c;
    mat4 m;
    m[0] = vec4(n.x * n.x * k + c, n.y * n.x * k + n.z * s, n.x * n.z * k - n.y * s, 0.0f);
    m[1] = vec4(n.x * n.y * k - n.z * s, n.y * n.y * k + c, n.y * n.z * k + n.x * s, 0.0f);
    m[2] = vec4(n.x * n.z * k + n.y * s, n.y * n.z * k - n.x * s, n.z * n.z * k + c, 0.0f);
    return m;
}

// sin and cos of an angle in degrees, exact (0, +-1) at whole multiples of 90. Reduce to
// r in [-180, 180], split r = 90 q + rest with rest in [-45, 45], evaluate sin/cos of rest in
// double, then advance by q quarter turns: (sin, cos)(a + 90) = (cos a, -sin a), so the pair
// for quarter q is (cycle[q], cycle[q + 1]) in the cycle sin, cos, -sin, -cos.
struct SinCos {
    float sin, cos;
};
SinCos sinCosDegrees(float angleDegrees) {
    const double r = std::remainder(static_cast<double>(angleDegrees), 360.0);
    const double quarter = std::nearbyint(r / 90.0);
    const double rest = (r - 90.0 * quarter) * (PiD / 180.0);
    const float s = float(std::sin(rest)), c = float(std::cos(rest));
    const float cycle[4] = {s, c, -s, -c};
    const int q = (static_cast<int>(quarter) % 4 + 4) % 4;
    return {cycle[q], cycle[(q + 1) % 4]};
}

}  // namespace

mat4 translate(const vec3& offset) {
    mat4 m;
    m[3] = vec4(offset, 1.0f);
    return m;
}

mat4 scale(const vec3& factors) {
    mat4 m;
    m[0][0] = factors.x;
    m[1][1] = factors.y;
    m[2][2] = factors.z;
    return m;
}

mat4 rotateRadians(float angleRadians, const vec3& axis) {
    const float len = length(axis);
    if (len == 0.0f) return mat4();
    return rotationFromSinCos(std::sin(angleRadians), std::cos(angleRadians), axis / len);
}

mat4 rotateDegrees(float angleDegrees, const vec3& axis) {
    const float len = length(axis);
    if (len == 0.0f) return mat4();
    const SinCos sc = sinCosDegrees(angleDegrees);
    return rotationFromSinCos(sc.sin, sc.cos, axis / len);
}

mat4 shear(float xy, float xz, float yx, float yz, float zx, float zy) {
    // Row r of the matrix holds the coefficients of x', y', z'; stored by columns.
    mat4 m;
    m[0] = vec4(1.0f, yx, zx, 0.0f);
    m[1] = vec4(xy, 1.0f, zy, 0.0f);
    m[2] = vec4(xz, yz, 1.0f, 0.0f);
    return m;
}

mat4 lookAt(const vec3& eye, const vec3& center, const vec3& up) {
    // The eye basis in world space: forward f, side s = f x up, true up u = s x f. The
    // rotation part has rows s, u, -f (it maps them to +x, +y, +z), and the translation
    // moves the eye to the origin.
    const vec3 f = normalize(center - eye);
    const vec3 s = normalize(cross(f, up));
    const vec3 u = cross(s, f);
    mat4 m;
    m[0] = vec4(s.x, u.x, -f.x, 0.0f);
    m[1] = vec4(s.y, u.y, -f.y, 0.0f);
    m[2] = vec4(s.z, u.z, -f.z, 0.0f);
    m[3] = vec4(-dot(s, eye), -dot(u, eye), dot(f, eye), 1.0f);
    return m;
}

mat4 perspectiveRadians(float fovyRadians, float aspect, float zNear, float zFar) {
    // gluPerspective: f = cot(fovy / 2) on the diagonal; z row maps -zNear -> -1, -zFar -> 1.
    const float f = 1.0f / std::tan(0.5f * fovyRadians);
    mat4 m(0.0f);
    m[0][0] = f / aspect;
    m[1][1] = f;
    m[2][2] = (zFar + zNear) / (zNear - zFar);
    m[2][3] = -1.0f;
    m[3][2] = 2.0f * zFar * zNear / (zNear - zFar);
    return m;
}

mat4 perspectiveDegrees(float fovyDegrees, float aspect, float zNear, float zFar) {
    return perspectiveRadians(radians(fovyDegrees), aspect, zNear, zFar);
}

mat4 frustum(float left, float right, float bottom, float top, float zNear, float zFar) {
    mat4 m(0.0f);
    m[0][0] = 2.0f * zNear / (right - left);
    m[1][1] = 2.0f * zNear / (top - bottom);
    m[2][0] = (right + left) / (right - left);
    m[2][1] = (top + bottom) / (top - bottom);
    m[2][2] = -(zFar + zNear) / (zFar - zNear);
    m[2][3] = -1.0f;
    m[3][2] = -2.0f * zFar * zNear / (zFar - zNear);
    return m;
}

mat4 ortho(float left, float right, float bottom, float top, float zNear, float zFar) {
    mat4 m;
    m[0][0] = 2.0f / (right - left);
    m[1][1] = 2.0f / (top - bottom);
    m[2][2] = -2.0f / (zFar - zNear);
    m[3][0] = -(right + left) / (right - left);
    m[3][1] = -(top + bottom) / (top - bottom);
    m[3][2] = -(zFar + zNear) / (zFar - zNear);
    return m;
}

mat4 ortho2D(float left, float right, float bottom, float top) {
    return ortho(left, right, bottom, top, -1.0f, 1.0f);
}

mat4 windowFromNdc(float x, float y, float width, float height, float depthNear, float depthFar) {
    mat4 m;
    m[0][0] = 0.5f * width;
    m[1][1] = 0.5f * height;
    m[2][2] = 0.5f * (depthFar - depthNear);
    m[3] = vec4(x + 0.5f * width, y + 0.5f * height, 0.5f * (depthNear + depthFar), 1.0f);
    return m;
}

mat4 rotateAroundAxisAtPoint(float angleRadians, const vec3& axis, const vec3& point) {
    // T(p) R T(-p) = [R | p - R p]: the same rotation, with the translation that keeps p fixed.
    mat4 m = rotateRadians(angleRadians, axis);
    const vec3 rp = vec3(m * vec4(point, 0.0f));
    m[3] = vec4(point - rp, 1.0f);
    return m;
}

mat4 perspectiveReversedZRadians(float fovyRadians, float aspect, float zNear) {
    // The limit zFar -> infinity of the [0, 1] perspective with near and far swapped: clip
    // z = zNear (constant), clip w = -eye z, so z_ndc = zNear / -eye z.
    const float f = 1.0f / std::tan(0.5f * fovyRadians);
    mat4 m(0.0f);
    m[0][0] = f / aspect;
    m[1][1] = f;
    m[2][3] = -1.0f;
    m[3][2] = zNear;
    return m;
}

}  // namespace sgl
