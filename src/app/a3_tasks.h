// SPDX-License-Identifier: MIT
// The A3 assignment's tasks 1-7 (WWU CSCI 480/580 after Jarosz CS 77; seed-systems.md §3) as
// catalog entries, and the pieces they are made of, exposed for a3_tasks_test.cpp: the
// wireframe tasks' own CPU projection (tasks 1-4 transform and divide on the CPU and draw 2D
// lines, as the students' canvas-2D code does), each task's scene transforms at a time t, and
// the A3 lighting programs (world space) of tasks 6 and 7. Tasks 5-7 go through the real
// pipeline (clipping, divide by w). app/catalog.cpp collects assignmentEntries().
// @see shared/reference/seed-systems.md §3.5-§3.9, §4 items 13-18
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "app/catalog.h"
#include "math/mat.h"
#include "math/vec.h"
#include "raster/framebuffer.h"
#include "scene/camera.h"
#include "shader/shader.h"
#include "util/error.h"

namespace sgl::a3task {

// ---- The wireframe pipeline of tasks 1-4 ---------------------------------------------------

/// What the wireframe tasks divide projected x and y by. Z is the assignment's way: task 1's
/// x/z, and tasks 2-4's division by CLIP z, because the skeleton's multiplyVector returns only
/// (x, y, z) (§3.8). W is the true homogeneous divide by clip w. For task 1 the two coincide:
/// its projection matrix copies z into w.
enum class Divide { Z, W };

/// Endpoints whose divisor is below this are cut off: each segment is clipped, before the
/// divide, to the half-space divisor >= MinDivisor (in the divisor's units: world units for
/// task 1 and for the w divide, clip z units for the z divide). This is NOT near-plane
/// clipping (tasks 1-4 have none, as in A3): everything in front of the eye is drawn, however
/// close, and a segment that passes behind the eye keeps its front part, projected out
/// towards the screen edge as a pinhole camera sees it. The originals instead divided by a
/// negative or zero divisor and drew mirrored or infinite garbage lines.
constexpr float MinDivisor = 1e-3f;

/// A pre-divide vertex of a wireframe: projected x and y and the divisor chosen by Divide.
struct WireVertex {
    float x = 0, y = 0, divisor = 1;
};

/// The pre-divide vertex of clip-space point `clip` under `divide`: (x, y, z) or (x, y, w).
WireVertex wireVertex(const vec4& clip, Divide divide);

/// Segment (a, b) clipped to divisor >= MinDivisor and divided: the projected (x / d, y / d)
/// of both ends, or nullopt when nothing of it is in front of the eye.
std::optional<std::array<vec2, 2>> divideSegment(const WireVertex& a, const WireVertex& b);

/// Task 1's clip position of world point p: the assignment's matrix
///   [1 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 1 0]
/// (the camera at the origin looking along +z, image plane at z = 1), so clip = (x, y, z, z).
vec4 task1ClipFromWorld(const vec3& p);

/// Task 1's viewport, as the skeleton gives it: projected (x, y) to canvas pixels
///   u = (x + 0.5) W,  v = (y + 0.5 / aspect) W,  aspect = W / H.
/// No y flip (canvas v grows downward, so world +y points DOWN on screen) and both axes are
/// scaled by the width W. width, height in pixels.
vec2 task1CanvasFromProjected(const vec2& xy, float width, float height);

/// Tasks 2-4's viewport: NDC-like (x, y) to canvas pixels u = (x + 1) / 2 W, v = (1 - y) / 2 H
/// (y flipped: +y up on screen).
vec2 task2CanvasFromProjected(const vec2& xy, float width, float height);

/// A 2D segment in canvas pixels: origin at the top-left corner, v downward (HTML canvas).
struct CanvasSegment {
    vec2 a, b;
};

/// A line mesh with its placement: A3's WireframeMesh(_Two) and the model matrix it is
/// rendered with.
struct WireDraw {
    std::span<const vec3> positions;    ///< model space
    std::span<const uint16_t> indices;  ///< pairs, for Lines
    mat4 worldFromModel;
};

/// Task 1's segments in canvas pixels for a width x height canvas (two cubes and a sphere).
std::vector<CanvasSegment> task1Segments(float width, float height, Divide divide);

/// Segments of tasks 2-4: each draw's vertices by camera.clipFromModel, then wireVertex,
/// divideSegment and task2CanvasFromProjected.
std::vector<CanvasSegment> projectWire(std::span<const WireDraw> draws, const A3Camera& camera,
                                       Divide divide, float width, float height);

/// Clears fb to white and draws `segments` as 1-pixel black lines (the raster line
/// rasterizer, aliased, no depth test) through an orthographic projection of canvas pixels
/// onto fb: canvas (u, v) is GL window (u, height - v).
Status drawCanvasSegments(Framebuffer& fb, std::span<const CanvasSegment> segments);

// ---- Scenes --------------------------------------------------------------------------------

/// Task 2's (and 5's) three model matrices at time t seconds (A3's s = Date.now() / 1000):
///   [0] the pulsing cube scale(|cos t|, |cos t|, 1);
///   [1] the circling cube translate(-3, 0, 0) translate(sin t, cos t, 0);
///   [2] the tumbling sphere translate(3, 0, 0) rotate(30 t degrees, (1, 1, 1)).
std::array<mat4, 3> task2Models(double t);

/// Task 2's wireframes at time t: the wire cube with task2Models [0] and [1], the wire sphere
/// with [2].
std::vector<WireDraw> task2Scene(double t);

/// Task 3 at time t: the cubes orbit at 100 degrees per second, by
/// rotateAroundAxisAtPoint(axis, angle, pivot): +x and -y about (7, 4.6, 0), +y and -x about
/// (-3, -2, 0); the two spheres mark the pivots.
std::vector<WireDraw> task3Scene(double t);

/// Task 4's slider values, integer degrees (A3 Slider values): hip rotation [-90, 90], hip
/// angle [-160, 20], knee [0, 160], ankle [-30, 90]. Out of range values are clamped.
struct Task4Pose {
    int hipRotation = 0, hipAngle = 0, kneeAngle = 0, ankleAngle = 0;
};

/// The four bones' figureFromUnitCube matrices (hip, thigh, shin, foot) for a pose.
std::array<mat4, 4> task4Models(const Task4Pose& pose);
/// The four bones as wire cubes.
std::vector<WireDraw> task4Scene(const Task4Pose& pose);

/// Task 6's (and 7's) model matrices at time t: {sphere, cube}, drawn in that order.
///   sphere: translate(1.8, 0, 0) R scale(1.2), cube: translate(-1.8, 0, 0) R, with
///   R = rotate(40 t degrees, y) (A3's Date.now() / 25).
std::array<mat4, 2> task6Models(double t);

// ---- Lighting (tasks 6, 7) -----------------------------------------------------------------

/// The constants of A3's Lambert and Phong shaders (§3.6, §4 item 18), in WORLD space.
struct A3Lighting {
    vec3 lightPosition{4.0f, 1.0f, 4.0f};     ///< world space
    float intensity = 20.0f;                  ///< I: radiance I / r^2 at distance r
    vec3 ka = vec3(1.0f, 0.5f, 0.5f) * 0.3f;  ///< ambient colour (not attenuated)
    vec3 kd = vec3(1.0f, 0.5f, 0.5f) * 0.7f;  ///< diffuse reflectance
    vec3 ks{0.4f, 0.4f, 0.4f};                ///< specular reflectance (task 7)
    float shininess = 60.0f;                  ///< A3's n, the Blinn-Phong exponent (task 7)
};

/// A3's colour at world point p with unit world normal n:
///   ka + kd I max(0, N.L) / r^2                                (specular off: task 6)
///   ka + (kd I max(0, N.L) + ks I max(0, N.H)^n) / r^2        (specular on: task 7)
/// with L = normalize(light - p), r = |light - p|, H = normalize(L + V) and
/// V = normalize(eye - p) (eye: world position of the camera). The specular term is 0 where
/// N.L <= 0 (no highlight on faces turned from the light). Not clamped.
vec3 a3Shade(const A3Lighting& lighting, const vec3& p, const vec3& n, const vec3& eye,
             bool specular);

/// The transforms of one A3 shaded draw.
struct A3Transforms {
    mat4 clipFromObject;         ///< projection * view^-1 * model
    mat4 worldFromObject;        ///< the model matrix
    mat3 worldNormalFromObject;  ///< its inverse-transpose (normalMatrix)

    /// The normal matrix falls back to mat3(worldFromObject) when that is singular.
    static A3Transforms from(const A3Camera& camera, const mat4& worldFromObject, float aspect);
};

/// Task 6: a3Shade without specular per vertex (Gouraud), interpolated. Positions from
/// attribute 0, normals from attribute 1 (builtin_programs.h's locations).
class A3LambertProgram final : public Program {
  public:
    A3Transforms xf;
    A3Lighting lighting;

    VaryingLayout layout() const override;
    void vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const override;
    void fragment(FragmentQuad& quad) const override;
};

/// Task 7: a3Shade with specular per fragment; world position and normal interpolated, the
/// normal renormalised.
class A3BlinnPhongProgram final : public Program {
  public:
    A3Transforms xf;
    A3Lighting lighting;
    vec3 eyeWorld{0.0f};  ///< world position of the camera

    VaryingLayout layout() const override;
    void vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const override;
    void fragment(FragmentQuad& quad) const override;
};

/// The A3 camera of a task's parameters: camera-angle and fov (when the entry has them) and
/// the task's distance.
A3Camera cameraOf(const Params& params, float distance);

}  // namespace sgl::a3task
