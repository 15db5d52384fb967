// SPDX-License-Identifier: MIT
// The two seed systems' cameras. A3Camera: A3 tasks 2-7's camera, placed on +z at a distance
// and tilted about the world x axis by a vertical mouse drag (angles in DEGREES, as A3).
// OrbitCamera: legacygl's camera.js, an eye/center/up camera with a free trackball, pan and
// dolly driven by mouse positions in GL window pixels (angles in RADIANS, as gl-matrix).
// Neither reads a clock or an input device; the caller feeds positions and deltas.
// @see shared/reference/seed-systems.md §1.3 (camera.js, util.js), §3.6 (Tasks 2-4), §4 (7, 9,
// 13, 16)
#pragma once

#include "math/mat.h"
#include "math/vec.h"

namespace sgl {

/// A3's camera-to-scene distances along +z by task.
constexpr float A3CameraDistanceTask2 = 8.0f;  ///< tasks 2, 4 and 5
constexpr float A3CameraDistanceTask3 = 30.0f;
constexpr float A3CameraDistanceTask6 = 6.0f;  ///< tasks 6 and 7
/// A3 tasks 2-7 projection: perspective(45, aspect, 0.1, 100), vertical fov in degrees.
constexpr float A3FovyDegrees = 45.0f;
constexpr float A3ZNear = 0.1f;
constexpr float A3ZFar = 100.0f;
/// A3 canvas at full size: 820 x floor(820 * 9 / 16) pixels.
constexpr int A3CanvasWidth = 820;
constexpr int A3CanvasHeight = 461;

/// The A3 camera. It sits at z = distance and orbits the world x axis by cameraAngle. A3
/// calls the placement (camera -> world) `view` and builds MVP = projection * view^-1 * model.
struct A3Camera {
    float cameraAngleDegrees = 0.0f;         ///< tilt about world +x, degrees, kept in [-90, 90]
    float distance = A3CameraDistanceTask2;  ///< world units from the orbit centre
    float fovyDegrees = A3FovyDegrees;       ///< vertical full angle, degrees
    float zNear = A3ZNear, zFar = A3ZFar;    ///< positive distances along the view direction

    /// The camera's placement, A3's `view`: worldFromCamera = rotate(cameraAngle, x) *
    /// translate(0, 0, distance).
    mat4 worldFromCamera() const;
    /// The view matrix, inverse(placement): cameraFromWorld = translate(0, 0, -distance) *
    /// rotate(-cameraAngle, x). Written out as the rigid inverse (exact, never singular).
    mat4 cameraFromWorld() const;
    /// clipFromCamera = perspective(fovyDegrees, aspect, zNear, zFar); aspect = width / height.
    mat4 clipFromCamera(float aspect) const;
    /// The A3 MVP: clipFromModel = clipFromCamera * cameraFromWorld * worldFromModel.
    mat4 clipFromModel(const mat4& worldFromModel, float aspect) const;
    /// A3's dragCamera: dyPixels is the change of the mouse's screen y (down is positive)
    /// since the last event; cameraAngle = clamp(cameraAngle - 0.5 dy, -90, 90) degrees.
    void dragCamera(float dyPixels);
};

/// util.js get_mousepos: canvas pixels (origin top-left, y down) to GL window pixels (origin
/// bottom-left, y up): (x, canvasHeight - y).
vec2 windowFromCanvasPixels(const vec2& canvasPixels, float canvasHeight);

/// What a mouse drag of the orbit camera does (camera.js mode "none", "rotate", "pan", "zoom").
enum class CameraMode { None, Rotate, Pan, Zoom };

/// Trackball speed: radians of rotation per viewport width of mouse travel (camera.js 1.7 pi).
constexpr float TrackballRadiansPerWidth = 1.7f * Pi;

/// legacygl's orbit camera (camera.js get_camera). All points and directions are in world
/// space; mouse positions are GL window pixels (y up, util.js). Mouse deltas are divided by
/// the viewport WIDTH on both axes.
class OrbitCamera {
  public:
    vec3 eye{0.0f, 0.0f, 1.0f};
    vec3 center{0.0f, 0.0f, 0.0f};
    vec3 up{0.0f, 1.0f, 0.0f};  ///< unit after startMoving (re-orthogonalised there)

    /// viewportWidth in pixels (get_camera's argument), > 0.
    explicit OrbitCamera(float viewportWidth = 640.0f);

    float viewportWidth() const { return viewportWidth_; }
    void setViewportWidth(float pixels);

    vec3 centerToEye() const { return eye - center; }
    vec3 eyeToCenter() const { return center - eye; }
    /// normalize(eyeToCenter x up): the screen's +x direction in world space.
    vec3 right() const;
    /// eyeFromWorld, the modelview before any model transform (mat4.lookAt(eye, center, up)).
    mat4 lookAt() const;

    CameraMode mode() const { return mode_; }
    bool isMoving() const { return mode_ != CameraMode::None; }
    /// Starts a drag at mousePos (window pixels) in the given mode. Re-orthogonalises up:
    /// up = normalize(right() x eyeToCenter).
    void startMoving(const vec2& mousePos, CameraMode mode);
    /// Continues the drag to mousePos. With diff = (mousePos - previous) / viewportWidth:
    ///  - Rotate: theta = diff * 1.7 pi; q = angleAxis(theta.y, right()) * angleAxis(-theta.x,
    ///    up); centerToEye and up are both rotated by q (a free trackball, no fixed world up).
    ///  - Pan: s = diff * |centerToEye|; eye and center both move by -(right() s.x + up s.y).
    ///  - Zoom: eye += eyeToCenter * (diff.x - diff.y); not clamped, so it passes through the
    ///    center (and beyond) when the factor reaches 1.
    /// In every mode (None included) mousePos becomes the previous position.
    void move(const vec2& mousePos);
    void finishMoving() { mode_ = CameraMode::None; }

  private:
    float viewportWidth_;
    CameraMode mode_ = CameraMode::None;
    vec2 prevPos_{0.0f};  ///< window pixels
};

}  // namespace sgl
