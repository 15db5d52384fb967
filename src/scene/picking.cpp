// SPDX-License-Identifier: MIT
// glu-style project/unproject, the pick2d/pick3d click and drag rules, and the demos' data
// (picking.h).
#include "scene/picking.h"

#include <cmath>

#include "math/transform.h"

namespace sgl {

vec3 project(const vec3& objPos, const mat4& eyeFromObject, const mat4& clipFromEye,
             const vec4& viewport) {
    // Object -> clip -> NDC (divide by w) -> window.
    const vec4 clip = clipFromEye * (eyeFromObject * vec4(objPos, 1.0f));
    const vec3 ndc = vec3(clip) / clip.w;
    return {viewport.x + (ndc.x + 1.0f) * viewport.z * 0.5f,
            viewport.y + (ndc.y + 1.0f) * viewport.w * 0.5f, (ndc.z + 1.0f) * 0.5f};
}

std::optional<vec3> unproject(const vec3& winPos, const mat4& eyeFromObject,
                              const mat4& clipFromEye, const vec4& viewport) {
    // Window -> NDC, then through objectFromClip = inverse(clipFromEye * eyeFromObject). Done
    // in double: near the far plane of a perspective with a large far / near ratio the
    // inversion is ill-conditioned, and float would add its own error to what the float
    // input matrices already imply.
    auto toDouble = [](const mat4& m) {
        dmat4 d;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) d[c][r] = double(m[c][r]);
        return d;
    };
    const dvec4 ndc((double(winPos.x) - viewport.x) * 2.0 / viewport.z - 1.0,
                    (double(winPos.y) - viewport.y) * 2.0 / viewport.w - 1.0,
                    double(winPos.z) * 2.0 - 1.0, 1.0);
    const std::optional<dmat4> objectFromClip =
        inverse(toDouble(clipFromEye) * toDouble(eyeFromObject));
    if (!objectFromClip) return std::nullopt;
    const dvec4 obj = *objectFromClip * ndc;
    if (obj.w == 0.0) return std::nullopt;
    return vec3(dvec3(obj.x, obj.y, obj.z) / obj.w);
}

namespace {

// Window-space distance (x, y only) from mouseWin to the projected world point p.
float screenDistance(const vec2& mouseWin, const vec3& p, const mat4& eyeFromWorld,
                     const mat4& clipFromEye, const vec4& viewport) {
    return distance(mouseWin, project(p, eyeFromWorld, clipFromEye, viewport).xy());
}

}  // namespace

std::optional<std::size_t> pickNearestOnScreen(const vec2& mouseWin, std::span<const vec3> centers,
                                               const mat4& eyeFromWorld, const mat4& clipFromEye,
                                               const vec4& viewport, float radiusPixels) {
    std::optional<std::size_t> best;
    float bestDistance = radiusPixels;  // strict: a centre at exactly the radius is not picked
    for (std::size_t i = 0; i < centers.size(); ++i) {
        const float d = screenDistance(mouseWin, centers[i], eyeFromWorld, clipFromEye, viewport);
        if (d < bestDistance) {
            bestDistance = d;
            best = i;
        }
    }
    return best;
}

std::optional<std::size_t> pickNearestToEye(const vec2& mouseWin, std::span<const vec3> centers,
                                            const vec3& eyeWorld, const mat4& eyeFromWorld,
                                            const mat4& clipFromEye, const vec4& viewport,
                                            float radiusPixels) {
    std::optional<std::size_t> best;
    float bestEyeDistance = 0.0f;
    for (std::size_t i = 0; i < centers.size(); ++i) {
        const float d = screenDistance(mouseWin, centers[i], eyeFromWorld, clipFromEye, viewport);
        if (!(d < radiusPixels)) continue;
        // pick3d sorts the candidates by eye distance (a stable sort): the first minimum wins.
        const float eyeDistance = distance(eyeWorld, centers[i]);
        if (!best || eyeDistance < bestEyeDistance) {
            bestEyeDistance = eyeDistance;
            best = i;
        }
    }
    return best;
}

std::optional<vec3> dragOnPlane(const vec2& mouseWin, const vec3& eyeWorld, const vec3& planeOrigin,
                                const vec3& planeNormal, const mat4& eyeFromWorld,
                                const mat4& clipFromEye, const vec4& viewport) {
    // The mouse on the far plane, in world space; the ray runs from the eye through it.
    const std::optional<vec3> mouseWorld =
        unproject(vec3(mouseWin, 1.0f), eyeFromWorld, clipFromEye, viewport);
    if (!mouseWorld) return std::nullopt;
    const vec3 eyeToMouse = *mouseWorld - eyeWorld;
    const vec3 eyeToOrigin = planeOrigin - eyeWorld;
    // eye + t (mouse - eye) lies on the plane when t dot(eyeToMouse, n) = dot(eyeToOrigin, n).
    const float s1 = dot(eyeToMouse, planeNormal);
    const float s2 = dot(eyeToOrigin, planeNormal);
    if (!(std::abs(s1) > 1e-6f * length(eyeToMouse) * length(planeNormal))) return std::nullopt;
    return eyeWorld + eyeToMouse * (s2 / s1);
}

std::optional<vec3> dragOnPlaneZ0(const vec2& mouseWin, const vec3& eyeWorld,
                                  const mat4& eyeFromWorld, const mat4& clipFromEye,
                                  const vec4& viewport) {
    return dragOnPlane(mouseWin, eyeWorld, vec3(0.0f), vec3(0.0f, 0.0f, 1.0f), eyeFromWorld,
                       clipFromEye, viewport);
}

std::optional<vec3> dragOnViewPlane(const vec2& mouseWin, const vec3& eyeWorld,
                                    const vec3& centerWorld, const vec3& objectCenter,
                                    const mat4& eyeFromWorld, const mat4& clipFromEye,
                                    const vec4& viewport) {
    return dragOnPlane(mouseWin, eyeWorld, objectCenter, normalize(centerWorld - eyeWorld),
                       eyeFromWorld, clipFromEye, viewport);
}

PickDemo PickDemo::pick2d() {
    PickDemo demo;
    demo.kind = PickDemoKind::TwoD;
    demo.objects = {
        {{5.0f, 3.0f, 0.0f}, 0.5f}, {{-10.0f, -5.0f, 0.0f}, 1.2f}, {{4.0f, 10.0f, 0.0f}, 0.9f}};
    demo.camera = OrbitCamera(float(demo.width));
    demo.camera.eye = vec3(0.0f, 0.0f, 50.0f);
    return demo;
}

PickDemo PickDemo::pick3d() {
    PickDemo demo;
    demo.kind = PickDemoKind::ThreeD;
    demo.objects = {
        {{-2.0f, 3.0f, -4.0f}, 2.0f}, {{-3.0f, 2.0f, 5.0f}, 4.0f}, {{4.0f, 3.0f, -7.0f}, 6.0f}};
    demo.camera = OrbitCamera(float(demo.width));
    demo.camera.eye = vec3(20.0f, 30.0f, 30.0f);
    return demo;
}

mat4 PickDemo::clipFromEye() const {
    return perspectiveRadians(fovyRadians, float(width) / float(height), zNear, zFar);
}

vec4 PickDemo::viewport() const { return {0.0f, 0.0f, float(width), float(height)}; }

std::vector<vec3> PickDemo::centers() const {
    std::vector<vec3> c;
    c.reserve(objects.size());
    for (const PickObject& o : objects) c.push_back(o.position);
    return c;
}

std::optional<std::size_t> PickDemo::mouseDown(const vec2& mouseWin) {
    const std::vector<vec3> c = centers();
    selected =
        kind == PickDemoKind::TwoD
            ? pickNearestOnScreen(mouseWin, c, eyeFromWorld(), clipFromEye(), viewport())
            : pickNearestToEye(mouseWin, c, camera.eye, eyeFromWorld(), clipFromEye(), viewport());
    dragging_ = selected.has_value();
    if (!selected) return selected;
    if (kind == PickDemoKind::TwoD) {
        planeOrigin_ = vec3(0.0f);
        planeNormal_ = vec3(0.0f, 0.0f, 1.0f);
    } else {
        // pick3d fixes the plane at the click: through the centre, normal to the view.
        planeOrigin_ = objects[*selected].position;
        planeNormal_ = normalize(camera.eyeToCenter());
    }
    return selected;
}

bool PickDemo::mouseMove(const vec2& mouseWin) {
    if (!dragging_ || !selected) return false;
    const std::optional<vec3> p = dragOnPlane(mouseWin, camera.eye, planeOrigin_, planeNormal_,
                                              eyeFromWorld(), clipFromEye(), viewport());
    if (!p) return false;
    objects[*selected].position = *p;
    return true;
}

}  // namespace sgl
