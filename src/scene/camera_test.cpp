// SPDX-License-Identifier: MIT
// Tests of the A3 camera (placement, view = inverse(placement), drag clamping, MVP against
// glm) and legacygl's orbit camera (lookAt against glm; rotate, pan and zoom cases derived by
// hand from camera.js's formulas).
#include "scene/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <random>
#include <sstream>

#include "math/transform.h"

namespace sgl {
namespace {

glm::mat4 toGlm(const mat4& m) {
    glm::mat4 r;
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) r[c][k] = m[c][k];
    return r;
}
mat4 fromGlm(const glm::mat4& m) {
    mat4 r;
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) r[c][k] = m[c][k];
    return r;
}

::testing::AssertionResult matNear(const mat4& a, const mat4& b, float tol) {
    float d = 0.0f;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
    if (d <= tol) return ::testing::AssertionSuccess();
    std::ostringstream s;
    s << "max diff " << d << "\n  actual   " << a << "\n  expected " << b;
    return ::testing::AssertionFailure() << s.str();
}

::testing::AssertionResult vecNear(const vec3& a, const vec3& b, float tol = 1e-5f) {
    const float d = std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
    if (d <= tol) return ::testing::AssertionSuccess();
    std::ostringstream s;
    s << "max diff " << d << ": actual " << a << ", expected " << b;
    return ::testing::AssertionFailure() << s.str();
}

// ---- A3 camera ------------------------------------------------------------------------------

TEST(A3Camera, PlacementIsRotateXThenTranslateZ) {
    A3Camera cam;
    EXPECT_EQ(cam.distance, 8.0f);
    EXPECT_TRUE(matNear(cam.worldFromCamera(), translate(vec3(0.0f, 0.0f, 8.0f)), 0.0f));
    // At 90 degrees Rx maps (x,y,z) to (x,-z,y): the camera sits at (0,-8,0) and its -z
    // (view direction) points along world +y.
    cam.cameraAngleDegrees = 90.0f;
    const mat4 p = cam.worldFromCamera();
    EXPECT_TRUE(vecNear(vec3(p * vec4(0.0f, 0.0f, 0.0f, 1.0f)), vec3(0.0f, -8.0f, 0.0f)));
    EXPECT_TRUE(vecNear(vec3(p * vec4(0.0f, 0.0f, -1.0f, 0.0f)), vec3(0.0f, 1.0f, 0.0f)));
}

TEST(A3Camera, ViewIsInverseOfPlacement) {
    for (float angle : {-90.0f, -33.5f, 0.0f, 12.0f, 45.0f, 90.0f}) {
        for (float dist : {A3CameraDistanceTask2, A3CameraDistanceTask3, A3CameraDistanceTask6}) {
            A3Camera cam;
            cam.cameraAngleDegrees = angle;
            cam.distance = dist;
            const mat4 placement = cam.worldFromCamera();
            const mat4 view = cam.cameraFromWorld();
            EXPECT_TRUE(matNear(view * placement, mat4(), 1e-5f)) << angle;
            EXPECT_TRUE(matNear(placement * view, mat4(), 1e-5f)) << angle;
            EXPECT_TRUE(matNear(view, fromGlm(glm::inverse(toGlm(placement))), 1e-5f)) << angle;
            const std::optional<mat4> inv = inverse(placement);
            ASSERT_TRUE(inv.has_value());
            EXPECT_TRUE(matNear(view, *inv, 1e-5f));
        }
    }
}

TEST(A3Camera, DragCameraClampsToPlusMinus90) {
    A3Camera cam;
    cam.dragCamera(10.0f);  // mouse down 10 px: angle - 5
    EXPECT_EQ(cam.cameraAngleDegrees, -5.0f);
    cam.dragCamera(-30.0f);  // up 30 px: +15
    EXPECT_EQ(cam.cameraAngleDegrees, 10.0f);
    cam.dragCamera(-400.0f);
    EXPECT_EQ(cam.cameraAngleDegrees, 90.0f);
    cam.dragCamera(-1.0f);  // already at the limit
    EXPECT_EQ(cam.cameraAngleDegrees, 90.0f);
    cam.dragCamera(1000.0f);
    EXPECT_EQ(cam.cameraAngleDegrees, -90.0f);
    cam.dragCamera(3.0f);
    EXPECT_EQ(cam.cameraAngleDegrees, -90.0f);
    cam.dragCamera(-2.0f);
    EXPECT_EQ(cam.cameraAngleDegrees, -89.0f);
}

TEST(A3Camera, ProjectionDefaultsAndMvpMatchGlm) {
    A3Camera cam;
    EXPECT_EQ(cam.fovyDegrees, 45.0f);
    EXPECT_EQ(cam.zNear, 0.1f);
    EXPECT_EQ(cam.zFar, 100.0f);
    const float aspect = float(A3CanvasWidth) / float(A3CanvasHeight);
    const glm::mat4 proj = glm::perspective(glm::radians(45.0f), aspect, 0.1f, 100.0f);
    EXPECT_TRUE(matNear(cam.clipFromCamera(aspect), fromGlm(proj), 1e-5f));
    cam.cameraAngleDegrees = 25.0f;
    const mat4 model = translate(vec3(3.0f, 0.0f, 0.0f)) * rotateDegrees(30.0f, vec3(1.0f));
    const glm::mat4 placement = glm::translate(
        glm::rotate(glm::mat4(1.0f), glm::radians(25.0f), glm::vec3(1, 0, 0)), glm::vec3(0, 0, 8));
    const glm::mat4 mvp = proj * glm::inverse(placement) * toGlm(model);
    EXPECT_TRUE(matNear(cam.clipFromModel(model, aspect), fromGlm(mvp), 1e-5f));
    // A point at the orbit centre lands at the centre of the image (ndc x = y = 0) at any angle.
    const vec4 clip = cam.clipFromModel(mat4(), aspect) * vec4(0.0f, 0.0f, 0.0f, 1.0f);
    EXPECT_NEAR(clip.x / clip.w, 0.0f, 1e-6f);
    EXPECT_NEAR(clip.y / clip.w, 0.0f, 1e-6f);
    EXPECT_NEAR(clip.w, 8.0f, 1e-5f);
}

TEST(A3Camera, CanvasHeightIsFloorOfNineSixteenths) { EXPECT_EQ(A3CanvasHeight, 820 * 9 / 16); }

// ---- util.js mouse flip ---------------------------------------------------------------------

TEST(MouseFlip, CanvasToWindowFlipsY) {
    EXPECT_EQ(windowFromCanvasPixels(vec2(10.0f, 20.0f), 480.0f), vec2(10.0f, 460.0f));
    EXPECT_EQ(windowFromCanvasPixels(vec2(0.0f, 0.0f), 480.0f), vec2(0.0f, 480.0f));
    EXPECT_EQ(windowFromCanvasPixels(vec2(639.0f, 480.0f), 480.0f), vec2(639.0f, 0.0f));
}

// ---- legacygl orbit camera ------------------------------------------------------------------

// Mouse travel (pixels) that turns the trackball by 90 degrees: theta = d / W * 1.7 pi = pi/2.
float quarterTurnPixels(float viewportWidth) { return viewportWidth / (1.7f * 2.0f); }

TEST(OrbitCamera, DefaultsAndBasis) {
    OrbitCamera cam(640.0f);
    EXPECT_EQ(cam.eye, vec3(0.0f, 0.0f, 1.0f));
    EXPECT_EQ(cam.center, vec3(0.0f));
    EXPECT_EQ(cam.up, vec3(0.0f, 1.0f, 0.0f));
    EXPECT_EQ(cam.centerToEye(), vec3(0.0f, 0.0f, 1.0f));
    EXPECT_EQ(cam.eyeToCenter(), vec3(0.0f, 0.0f, -1.0f));
    EXPECT_TRUE(vecNear(cam.right(), vec3(1.0f, 0.0f, 0.0f)));
    EXPECT_FALSE(cam.isMoving());
    EXPECT_EQ(cam.mode(), CameraMode::None);
    // The eye at z = 1 looking down -z: eyeFromWorld only moves the world by -1 in z.
    EXPECT_TRUE(matNear(cam.lookAt(), translate(vec3(0.0f, 0.0f, -1.0f)), 1e-7f));
}

TEST(OrbitCamera, LookAtMatchesGlm) {
    OrbitCamera cam(640.0f);
    cam.eye = vec3(20.0f, 30.0f, 30.0f);
    cam.center = vec3(1.0f, -2.0f, 0.5f);
    cam.up = vec3(0.0f, 1.0f, 0.0f);
    const glm::mat4 g =
        glm::lookAt(glm::vec3(20, 30, 30), glm::vec3(1, -2, 0.5f), glm::vec3(0, 1, 0));
    EXPECT_TRUE(matNear(cam.lookAt(), fromGlm(g), 1e-5f));
}

TEST(OrbitCamera, StartMovingReorthogonalisesUp) {
    // right = normalize((0,0,-5) x (0,1,1)) = (1,0,0); up = normalize(right x (0,0,-5)) = (0,1,0).
    OrbitCamera cam(640.0f);
    cam.eye = vec3(0.0f, 0.0f, 5.0f);
    cam.up = vec3(0.0f, 1.0f, 1.0f);
    cam.startMoving(vec2(100.0f, 100.0f), CameraMode::Rotate);
    EXPECT_TRUE(cam.isMoving());
    EXPECT_EQ(cam.mode(), CameraMode::Rotate);
    EXPECT_TRUE(vecNear(cam.up, vec3(0.0f, 1.0f, 0.0f)));
    EXPECT_EQ(cam.eye, vec3(0.0f, 0.0f, 5.0f));  // only up changes
    cam.finishMoving();
    EXPECT_FALSE(cam.isMoving());
}

TEST(OrbitCamera, HorizontalDragOfQuarterTurnRotatesEyeMinus90AboutUp) {
    // Drag right by W / 3.4 px: -90 degrees about up = +y; Ry(-90) maps (0,0,4) to (-4,0,0).
    const float w = 640.0f;
    OrbitCamera cam(w);
    cam.center = vec3(1.0f, 2.0f, 3.0f);
    cam.eye = cam.center + vec3(0.0f, 0.0f, 4.0f);
    cam.startMoving(vec2(200.0f, 150.0f), CameraMode::Rotate);
    cam.move(vec2(200.0f + quarterTurnPixels(w), 150.0f));
    EXPECT_TRUE(vecNear(cam.eye, cam.center + vec3(-4.0f, 0.0f, 0.0f)));
    EXPECT_TRUE(vecNear(cam.up, vec3(0.0f, 1.0f, 0.0f)));
    EXPECT_EQ(cam.center, vec3(1.0f, 2.0f, 3.0f));
}

TEST(OrbitCamera, VerticalDragIsAlsoScaledByWidth) {
    // Drag up by W / 3.4 px (window y up): +90 degrees about right = +x. Rx(90) maps the
    // centre-to-eye vector (0,0,4) to (0,-4,0) and up (0,1,0) to (0,0,1). Using the viewport
    // height (480) instead would turn by 120 degrees.
    const float w = 640.0f;
    OrbitCamera cam(w);
    cam.eye = vec3(0.0f, 0.0f, 4.0f);
    cam.startMoving(vec2(300.0f, 100.0f), CameraMode::Rotate);
    cam.move(vec2(300.0f, 100.0f + quarterTurnPixels(w)));
    EXPECT_TRUE(vecNear(cam.eye, vec3(0.0f, -4.0f, 0.0f)));
    EXPECT_TRUE(vecNear(cam.up, vec3(0.0f, 0.0f, 1.0f)));
}

TEST(OrbitCamera, DiagonalDragAppliesHorizontalTurnFirst) {
    // q = qVert * qHoriz with both axes taken before the move (up = +y, right = +x):
    // Ry(-90) sends (0,0,4) to (-4,0,0), then Rx(90) leaves it there; up goes to (0,0,1).
    // (The other order would give (0,-4,0).)
    const float w = 640.0f;
    OrbitCamera cam(w);
    cam.eye = vec3(0.0f, 0.0f, 4.0f);
    cam.startMoving(vec2(0.0f, 0.0f), CameraMode::Rotate);
    cam.move(vec2(quarterTurnPixels(w), quarterTurnPixels(w)));
    EXPECT_TRUE(vecNear(cam.eye, vec3(-4.0f, 0.0f, 0.0f)));
    EXPECT_TRUE(vecNear(cam.up, vec3(0.0f, 0.0f, 1.0f)));
}

TEST(OrbitCamera, RotateKeepsDistanceAndAnOrthonormalFrame) {
    std::mt19937 rng(84);
    std::uniform_real_distribution<float> step(-40.0f, 40.0f);
    OrbitCamera cam(800.0f);
    cam.eye = vec3(40.0f, 20.0f, 30.0f);
    cam.center = vec3(1.0f, 2.0f, 3.0f);
    const float dist = length(cam.centerToEye());
    vec2 mouse(400.0f, 300.0f);
    cam.startMoving(mouse, CameraMode::Rotate);
    for (int i = 0; i < 200; ++i) {
        mouse += vec2(step(rng), step(rng));
        cam.move(mouse);
        EXPECT_NEAR(length(cam.centerToEye()), dist, 1e-3f);
        EXPECT_NEAR(length(cam.up), 1.0f, 1e-4f);
        EXPECT_NEAR(dot(cam.up, normalize(cam.eyeToCenter())), 0.0f, 1e-4f);
    }
    EXPECT_EQ(cam.center, vec3(1.0f, 2.0f, 3.0f));
}

TEST(OrbitCamera, SuccessiveMovesUseThePreviousPosition) {
    // Two moves of 10 px equal one move of 20 px about the same (unchanging) up axis.
    OrbitCamera a(640.0f), b(640.0f);
    a.eye = b.eye = vec3(0.0f, 0.0f, 3.0f);
    a.startMoving(vec2(0.0f, 0.0f), CameraMode::Rotate);
    b.startMoving(vec2(0.0f, 0.0f), CameraMode::Rotate);
    a.move(vec2(10.0f, 0.0f));
    a.move(vec2(20.0f, 0.0f));
    b.move(vec2(20.0f, 0.0f));
    EXPECT_TRUE(vecNear(a.eye, b.eye, 1e-5f));
    // theta = 20 / 640 * 1.7 pi about +y, negated: eye = 3 (sin(-theta), 0, cos(-theta)).
    const float theta = 20.0f / 640.0f * 1.7f * Pi;
    EXPECT_TRUE(vecNear(b.eye, vec3(-3.0f * std::sin(theta), 0.0f, 3.0f * std::cos(theta))));
}

TEST(OrbitCamera, PanMovesEyeAndCenterEqually) {
    // diff = (64, 32) / 640 = (0.1, 0.05); s = diff * |centre - eye| = (1, 0.5);
    // d = -(right * 1 + up * 0.5) = (-1, -0.5, 0).
    OrbitCamera cam(640.0f);
    cam.eye = vec3(0.0f, 0.0f, 10.0f);
    cam.startMoving(vec2(100.0f, 100.0f), CameraMode::Pan);
    cam.move(vec2(164.0f, 132.0f));
    EXPECT_TRUE(vecNear(cam.eye, vec3(-1.0f, -0.5f, 10.0f)));
    EXPECT_TRUE(vecNear(cam.center, vec3(-1.0f, -0.5f, 0.0f)));
    EXPECT_TRUE(vecNear(cam.up, vec3(0.0f, 1.0f, 0.0f)));
}

TEST(OrbitCamera, PanUsesTheCameraFrame) {
    // Eye on +x looking at the origin: right = normalize((-5,0,0) x (0,1,0)) = (0,0,-1).
    // diff = (32, -64) / 640 = (0.05, -0.1); s = diff * 5 = (0.25, -0.5);
    // d = -((0,0,-1) * 0.25 + (0,1,0) * -0.5) = (0, 0.5, 0.25).
    OrbitCamera cam(640.0f);
    cam.eye = vec3(5.0f, 0.0f, 0.0f);
    cam.startMoving(vec2(0.0f, 0.0f), CameraMode::Pan);
    cam.move(vec2(32.0f, -64.0f));
    EXPECT_TRUE(vecNear(cam.eye, vec3(5.0f, 0.5f, 0.25f)));
    EXPECT_TRUE(vecNear(cam.center, vec3(0.0f, 0.5f, 0.25f)));
}

TEST(OrbitCamera, ZoomMovesEyeTowardCenterByDxMinusDy) {
    OrbitCamera cam(640.0f);
    cam.eye = vec3(0.0f, 0.0f, 10.0f);
    cam.startMoving(vec2(0.0f, 0.0f), CameraMode::Zoom);
    cam.move(vec2(64.0f, 0.0f));  // factor 0.1: eye += (0,0,-10) * 0.1
    EXPECT_TRUE(vecNear(cam.eye, vec3(0.0f, 0.0f, 9.0f)));
    cam.move(vec2(64.0f, 288.0f));  // diff (0, 0.45): factor -0.45, moves away: eye z 9 + 4.05
    EXPECT_TRUE(vecNear(cam.eye, vec3(0.0f, 0.0f, 13.05f)));
    EXPECT_EQ(cam.center, vec3(0.0f));
}

TEST(OrbitCamera, ZoomIsUnclampedAndPassesThroughTheCenter) {
    OrbitCamera cam(640.0f);
    cam.eye = vec3(0.0f, 0.0f, 10.0f);
    cam.startMoving(vec2(0.0f, 0.0f), CameraMode::Zoom);
    cam.move(vec2(640.0f, 0.0f));  // factor exactly 1: the eye lands on the centre
    EXPECT_TRUE(vecNear(cam.eye, vec3(0.0f)));
    OrbitCamera far(640.0f);
    far.eye = vec3(0.0f, 0.0f, 10.0f);
    far.startMoving(vec2(0.0f, 0.0f), CameraMode::Zoom);
    far.move(vec2(320.0f, -640.0f));  // factor 0.5 - (-1) = 1.5: 10 - 15 = -5, past the centre
    EXPECT_TRUE(vecNear(far.eye, vec3(0.0f, 0.0f, -5.0f)));
}

TEST(OrbitCamera, MoveWithoutModeOnlyTracksTheMouse) {
    OrbitCamera cam(640.0f);
    cam.eye = vec3(0.0f, 0.0f, 10.0f);
    cam.move(vec2(300.0f, 300.0f));
    EXPECT_EQ(cam.eye, vec3(0.0f, 0.0f, 10.0f));
    // A later zoom started elsewhere measures from its own start position.
    cam.startMoving(vec2(0.0f, 0.0f), CameraMode::Zoom);
    cam.move(vec2(64.0f, 0.0f));
    EXPECT_TRUE(vecNear(cam.eye, vec3(0.0f, 0.0f, 9.0f)));
    cam.finishMoving();
    cam.move(vec2(500.0f, 0.0f));
    EXPECT_TRUE(vecNear(cam.eye, vec3(0.0f, 0.0f, 9.0f)));
}

TEST(OrbitCamera, ViewportWidthSetsTheScale) {
    OrbitCamera cam(320.0f);
    cam.eye = vec3(0.0f, 0.0f, 10.0f);
    cam.startMoving(vec2(0.0f, 0.0f), CameraMode::Zoom);
    cam.move(vec2(32.0f, 0.0f));  // 32 / 320 = 0.1
    EXPECT_TRUE(vecNear(cam.eye, vec3(0.0f, 0.0f, 9.0f)));
    cam.setViewportWidth(640.0f);
    EXPECT_EQ(cam.viewportWidth(), 640.0f);
    cam.move(vec2(96.0f, 0.0f));  // 64 / 640 = 0.1 of (0,0,-9)
    EXPECT_TRUE(vecNear(cam.eye, vec3(0.0f, 0.0f, 8.1f)));
}

}  // namespace
}  // namespace sgl
