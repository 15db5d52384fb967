// SPDX-License-Identifier: MIT
// Mouse picking as legacygl's glu.js and its pick2d / pick3d demos do it: gluProject /
// gluUnProject, "nearest projected centre within 20 px" picking, and dragging an object along
// a plane by casting the ray from the eye through the unprojected mouse. Window coordinates are
// GL's (pixels, origin bottom-left, y up; window z in [0, 1]). Also the two demos' data and
// mouse handling, without drawing. Used by the legacygl demo scenes and their tests.
// @see shared/reference/seed-systems.md §1.3 (glu.js), §1.4 (pick2d, pick3d), §4 items 7, 8
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "math/mat.h"
#include "math/vec.h"
#include "scene/camera.h"

namespace sgl {

/// Pick radius of both demos, window pixels (a centre counts when strictly closer).
constexpr float PickRadiusPixels = 20.0f;

/// gluProject (glu.js project): objPos (object space) -> window (x, y in pixels, z in [0, 1]).
/// ndc = (clipFromEye * eyeFromObject * objPos).xyz / w; x = vp.x + (ndc.x + 1) vp.z / 2,
/// y = vp.y + (ndc.y + 1) vp.w / 2, z = (ndc.z + 1) / 2 (depth range ignored, as GLU).
/// viewport = (x, y, width, height) in window pixels. A point with clip w = 0 gives inf/NaN.
/// @see gluProject
vec3 project(const vec3& objPos, const mat4& eyeFromObject, const mat4& clipFromEye,
             const vec4& viewport);

/// gluUnProject (glu.js unproject): window (x, y pixels, z in [0, 1]) -> object space, by
/// inverting clipFromEye * eyeFromObject and dividing by w, in double precision (as GLU
/// does). nullopt when that matrix is singular or the resulting w is 0. @see gluUnProject
std::optional<vec3> unproject(const vec3& winPos, const mat4& eyeFromObject,
                              const mat4& clipFromEye, const vec4& viewport);

/// pick2d's click rule: the index of the object whose projected centre (window x, y) is
/// nearest to mouseWin and strictly within radiusPixels; the first such object on ties;
/// nullopt if none. centers are world-space points, eyeFromWorld the camera's modelview.
std::optional<std::size_t> pickNearestOnScreen(const vec2& mouseWin, std::span<const vec3> centers,
                                               const mat4& eyeFromWorld, const mat4& clipFromEye,
                                               const vec4& viewport,
                                               float radiusPixels = PickRadiusPixels);

/// pick3d's click rule: among the objects whose projected centre is strictly within
/// radiusPixels of mouseWin, the one whose centre is nearest to eyeWorld (3D distance); the
/// first such object on ties; nullopt if none.
std::optional<std::size_t> pickNearestToEye(const vec2& mouseWin, std::span<const vec3> centers,
                                            const vec3& eyeWorld, const mat4& eyeFromWorld,
                                            const mat4& clipFromEye, const vec4& viewport,
                                            float radiusPixels = PickRadiusPixels);

/// The demos' drag: unproject mouseWin at window z = 1 (the far plane) to world space, cast
/// the ray from eyeWorld through it and return where it meets the plane through planeOrigin
/// with normal planeNormal (world space, any nonzero length). nullopt when unproject fails
/// or the ray is parallel to the plane (|dot(ray, n)| below 1e-6 of |ray| |n|). Like the demos,
/// a plane behind the eye still gives a point (on the backward extension of the ray).
std::optional<vec3> dragOnPlane(const vec2& mouseWin, const vec3& eyeWorld, const vec3& planeOrigin,
                                const vec3& planeNormal, const mat4& eyeFromWorld,
                                const mat4& clipFromEye, const vec4& viewport);

/// pick2d's drag: dragOnPlane onto the plane z = 0.
std::optional<vec3> dragOnPlaneZ0(const vec2& mouseWin, const vec3& eyeWorld,
                                  const mat4& eyeFromWorld, const mat4& clipFromEye,
                                  const vec4& viewport);

/// pick3d's drag: dragOnPlane onto the plane through objectCenter whose normal is the view
/// direction normalize(centerWorld - eyeWorld).
std::optional<vec3> dragOnViewPlane(const vec2& mouseWin, const vec3& eyeWorld,
                                    const vec3& centerWorld, const vec3& objectCenter,
                                    const mat4& eyeFromWorld, const mat4& clipFromEye,
                                    const vec4& viewport);

/// One pickable object of the demos: a square (pick2d, half-size `scale`) or a cube (pick3d,
/// edge `scale`), centred at `position` (world space).
struct PickObject {
    vec3 position;
    float scale;
};

enum class PickDemoKind { TwoD, ThreeD };

/// The pick2d / pick3d demo state: objects, camera and projection, the selection, and the
/// mouse rules (click picks, drag moves the selection on the demo's plane). Window pixels,
/// y up. Drawing is elsewhere.
struct PickDemo {
    PickDemoKind kind = PickDemoKind::TwoD;
    std::vector<PickObject> objects;
    OrbitCamera camera{640.0f};
    float fovyRadians = Pi / 6.0f;  ///< both demos: mat4.perspective(pi / 6, aspect, ...)
    float zNear = 0.1f, zFar = 1000.0f;
    int width = 640, height = 480;  ///< canvas and viewport, pixels
    std::optional<std::size_t> selected;

    /// pick2d.html: squares at (5, 3), (-10, -5), (4, 10) with half-sizes 0.5, 1.2, 0.9 on
    /// z = 0; eye (0, 0, 50), center 0, up +y; fovy pi/6, near 0.1, far 1000; 640 x 480.
    static PickDemo pick2d();
    /// pick3d.html: cubes at (-2, 3, -4) s 2, (-3, 2, 5) s 4, (4, 3, -7) s 6; eye (20, 30, 30),
    /// center 0, up +y; fovy pi/6, near 0.1, far 1000; 640 x 480.
    static PickDemo pick3d();

    mat4 eyeFromWorld() const { return camera.lookAt(); }
    mat4 clipFromEye() const;
    /// (0, 0, width, height).
    vec4 viewport() const;
    std::vector<vec3> centers() const;

    /// A click at mouseWin: selects by the demo's rule (or clears the selection) and, if
    /// something is selected, starts dragging it. In 3D the drag plane (through the object's
    /// centre, normal to the current view direction) is fixed here. Returns the selection.
    std::optional<std::size_t> mouseDown(const vec2& mouseWin);
    /// While dragging, moves the selected object to where the mouse ray meets the drag
    /// plane. Returns whether it moved (false when not dragging or the ray is parallel).
    bool mouseMove(const vec2& mouseWin);
    /// Ends the drag (the selection stays).
    void mouseUp() { dragging_ = false; }
    bool isDragging() const { return dragging_; }

  private:
    bool dragging_ = false;
    vec3 planeOrigin_{0.0f};
    vec3 planeNormal_{0.0f, 0.0f, 1.0f};
};

}  // namespace sgl
