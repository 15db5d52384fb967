// SPDX-License-Identifier: MIT
// A3Camera and legacygl's OrbitCamera (camera.h).
#include "scene/camera.h"

#include "math/quat.h"
#include "math/transform.h"
#include "util/check.h"

namespace sgl {

namespace {
const vec3 XAxis(1.0f, 0.0f, 0.0f);
}  // namespace

mat4 A3Camera::worldFromCamera() const {
    return rotateDegrees(cameraAngleDegrees, XAxis) * translate(vec3(0.0f, 0.0f, distance));
}

mat4 A3Camera::cameraFromWorld() const {
    // (R T)^-1 = T^-1 R^-1, with R^-1 the rotation by the opposite angle.
    return translate(vec3(0.0f, 0.0f, -distance)) * rotateDegrees(-cameraAngleDegrees, XAxis);
}

mat4 A3Camera::clipFromCamera(float aspect) const {
    return perspectiveDegrees(fovyDegrees, aspect, zNear, zFar);
}

mat4 A3Camera::clipFromModel(const mat4& worldFromModel, float aspect) const {
    return clipFromCamera(aspect) * cameraFromWorld() * worldFromModel;
}

void A3Camera::dragCamera(float dyPixels) {
    cameraAngleDegrees = clamp(cameraAngleDegrees - 0.5f * dyPixels, -90.0f, 90.0f);
}

vec2 windowFromCanvasPixels(const vec2& canvasPixels, float canvasHeight) {
    return {canvasPixels.x, canvasHeight - canvasPixels.y};
}

OrbitCamera::OrbitCamera(float viewportWidth) : viewportWidth_(viewportWidth) {
    CHECK_GT(viewportWidth, 0.0f);
}

void OrbitCamera::setViewportWidth(float pixels) {
    CHECK_GT(pixels, 0.0f);
    viewportWidth_ = pixels;
}

vec3 OrbitCamera::right() const { return normalize(cross(eyeToCenter(), up)); }

mat4 OrbitCamera::lookAt() const { return sgl::lookAt(eye, center, up); }

void OrbitCamera::startMoving(const vec2& mousePos, CameraMode mode) {
    prevPos_ = mousePos;
    mode_ = mode;
    // Make up exactly perpendicular to the view direction (and unit) before dragging.
    up = normalize(cross(right(), eyeToCenter()));
}

void OrbitCamera::move(const vec2& mousePos) {
    // Both axes are normalised by the width, so a pixel means the same on x and y.
    const vec2 diff = (mousePos - prevPos_) / viewportWidth_;
    switch (mode_) {
        case CameraMode::Rotate: {
            // Horizontal motion turns about up, vertical about right; q applies the
            // horizontal turn first (q = qVert * qHoriz).
            const vec2 theta = diff * TrackballRadiansPerWidth;
            const quat qHoriz = angleAxis(-theta.x, up);
            const quat qVert = angleAxis(theta.y, right());
            const quat q = qVert * qHoriz;
            eye = center + rotate(q, centerToEye());
            up = rotate(q, up);
            break;
        }
        case CameraMode::Pan: {
            // Scaled by the eye distance, so the scene follows the mouse at the centre depth.
            const vec2 s = diff * length(centerToEye());
            const vec3 d = -(right() * s.x + up * s.y);
            eye += d;
            center += d;
            break;
        }
        case CameraMode::Zoom:
            eye += eyeToCenter() * (diff.x - diff.y);
            break;
        case CameraMode::None:
            break;
    }
    prevPos_ = mousePos;
}

}  // namespace sgl
