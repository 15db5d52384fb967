// SPDX-License-Identifier: MIT
// The classic OpenGL / GLU transform matrices as free functions returning mat4: modelling
// (translate, scale, rotate, shear), viewing (lookAt), projection (perspective, frustum, ortho)
// and the viewport (windowFromNdc). Conventions, unless a name says otherwise: column vectors
// (p' = M p), right-handed eye space looking down -z, OpenGL clip depth -1..1 (glm's RH_NO),
// angles in the unit the name says (…Radians / …Degrees), positive angles counter-clockwise
// when looking from the tip of the axis toward the origin (right-hand rule). Used by gl/
// (the glRotate / glFrustum entry points, the matrix stacks) and scene/ (cameras).
#pragma once

#include "math/mat.h"
#include "math/vec.h"

namespace sgl {

/// Translation by offset (any space; p' = p + offset for w = 1, directions unchanged).
/// @see glTranslate
mat4 translate(const vec3& offset);

/// Non-uniform scale about the origin by factors (x, y, z). @see glScale
mat4 scale(const vec3& factors);

/// Rotation by angleRadians about axis through the origin (right-hand rule). axis may have any
/// nonzero length; it is normalized here. A zero axis gives the identity.
mat4 rotateRadians(float angleRadians, const vec3& axis);

/// The glRotate matrix: rotation by angleDegrees about axis (normalized here; zero gives the
/// identity). Whole multiples of 90 degrees give exact 0 and +-1 entries (the angle is reduced
/// to [-45, 45] degrees before sin/cos), so rotateDegrees(90, z) maps x to y exactly.
/// @see glRotate (OpenGL 2.1 reference page)
mat4 rotateDegrees(float angleDegrees, const vec3& axis);

/// Shear with the six off-diagonal coefficients (each unitless, "amount of one axis added to
/// another"): x' = x + xy*y + xz*z,  y' = yx*x + y + yz*z,  z' = zx*x + zy*y + z.
mat4 shear(float xy, float xz, float yx, float yz, float zx, float zy);

/// eyeFromWorld as gluLookAt: the eye at `eye` looks toward `center` (both world-space
/// points), with `up` (a world-space direction, not parallel to center - eye) projected to the
/// screen's +y. Eye space is right-handed with the view direction along -z. @see gluLookAt
mat4 lookAt(const vec3& eye, const vec3& center, const vec3& up);

/// clipFromEye as gluPerspective: symmetric frustum with vertical field of view fovyRadians,
/// aspect = width / height, and positive distances 0 < zNear < zFar to the clip planes along
/// the view direction. Eye z = -zNear maps to NDC z = -1, eye z = -zFar to +1.
mat4 perspectiveRadians(float fovyRadians, float aspect, float zNear, float zFar);

/// perspectiveRadians with the vertical field of view in degrees (gluPerspective's unit).
/// @see gluPerspective
mat4 perspectiveDegrees(float fovyDegrees, float aspect, float zNear, float zFar);

/// clipFromEye as glFrustum: left/right/bottom/top are eye-space x and y of the frustum edges
/// on the near plane; zNear and zFar are positive distances (0 < zNear < zFar). @see glFrustum
mat4 frustum(float left, float right, float bottom, float top, float zNear, float zFar);

/// clipFromEye as glOrtho: the eye-space box [left, right] x [bottom, top] x [-zFar, -zNear]
/// maps to the NDC cube [-1, 1]^3 (zNear and zFar are signed distances along -z; may be
/// negative). @see glOrtho
mat4 ortho(float left, float right, float bottom, float top, float zNear, float zFar);

/// gluOrtho2D: ortho(left, right, bottom, top, -1, 1). @see gluOrtho2D
mat4 ortho2D(float left, float right, float bottom, float top);

/// windowFromNdc: glViewport(x, y, width, height) and glDepthRange(depthNear, depthFar) as
/// one matrix, applied to NDC points (after the divide by w):
///   xw = x + (xn + 1) * width / 2,   yw = y + (yn + 1) * height / 2,
///   zw = (depthFar - depthNear) / 2 * zn + (depthNear + depthFar) / 2.
/// x, y, width, height in pixels (window space, origin at the lower left); depth range in
/// window depth units (normally 0..1). @see glViewport, glDepthRange
mat4 windowFromNdc(float x, float y, float width, float height, float depthNear, float depthFar);

/// Rotation by angleRadians about the line through `point` with direction `axis` (any nonzero
/// length): translate(point) * rotateRadians(angle, axis) * translate(-point). `point` stays
/// fixed.
mat4 rotateAroundAxisAtPoint(float angleRadians, const vec3& axis, const vec3& point);

/// clipFromEye for a reversed-Z, infinite-far perspective (fovyRadians vertical, aspect =
/// width / height, zNear > 0 the distance to the near plane). NOT the -1..1 convention: clip
/// z = zNear and clip w = -eye z, so NDC depth is zNear / distance: 1 at the near plane,
/// decreasing toward 0 as the distance goes to infinity (no far plane, nothing clipped far).
/// For use with a [0, 1] clip-depth convention (glClipControl GL_ZERO_TO_ONE), a 32-bit float
/// depth buffer (D32F) cleared to 0, and the depth test GREATER (or GEQUAL). Float's
/// exponent then cancels the 1/distance crowding, giving near-constant relative depth
/// precision over the whole range. With -1..1 clip depth the far half of the range is wasted,
/// and with a fixed-point depth buffer the gain is lost.
mat4 perspectiveReversedZRadians(float fovyRadians, float aspect, float zNear);

}  // namespace sgl
