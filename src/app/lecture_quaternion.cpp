// SPDX-License-Identifier: MIT
// The lecture's quaternion topics: quaternion-schematic.html (rotation about the z axis by
// theta as two reflections, in the planes f and g = f turned by theta / 2: the geometry of
// q p q^-1) and an interpolation sheet comparing slerp (constant angular speed), nlerp
// (non-uniform speed) and slerp without the sign flip (the long way round).
#include <algorithm>
#include <cmath>

#include "app/lecture_common.h"
#include "app/lecture_demos.h"
#include "app/lecture_text.h"
#include "math/quat.h"
#include "math/transform.h"
#include "scene/colormap.h"
#include "util/string_printf.h"

namespace sgl::lecture {

namespace {

const vec4 White{1.0f, 1.0f, 1.0f, 1.0f};

// ---------------------------------------------------------------------------------------
// quaternion-schematic.html

void segment(LegacyGL& gl, const vec3& a, const vec3& b) {
    gl.begin(LegacyGL::Mode::Lines);
    gl.vertex(a);
    gl.vertex(b);
    gl.end();
}

/// A hatched reflection plane in xz (y = 0): horizontal hatching and a border.
void hatchedPlane(LegacyGL& gl) {
    gl.lineWidth(1.0f);
    gl.begin(LegacyGL::Mode::Lines);
    for (int k = 0;; ++k) {
        const float z = -0.2f + 0.027f * float(k);  // for (z = -0.2; z < 2.2; z += 0.027)
        if (!(z < 2.2f)) break;
        gl.vertex(-0.2f, 0, z);
        gl.vertex(1.7f, 0, z);
    }
    gl.end();
    gl.lineWidth(2.0f);
    gl.begin(LegacyGL::Mode::LineLoop);
    gl.vertex(-0.2f, 0, -0.2f);
    gl.vertex(1.7f, 0, -0.2f);
    gl.vertex(1.7f, 0, 2.2f);
    gl.vertex(-0.2f, 0, 2.2f);
    gl.end();
}

Status renderSchematic(Framebuffer& fb, const Params& params) {
    Result<OrbitCamera> camera = cameraFromParams(params, float(fb.width()));
    if (!camera) return camera.error();
    const float theta = radians(float(params.getFloat("angle")));

    std::unique_ptr<LegacyGL> gl = makeDemoGL(fb);
    gl->enable(LegacyGL::Cap::Blend);
    gl->blendFunc(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha);
    gl->enable(LegacyGL::Cap::DepthTest);
    gl->clearColor(White);
    gl->clear(true, true);
    setProjectionAndCamera(*gl, DemoFovyRadians, 0.1f, 1000.0f, *camera);
    Uniform& mv = gl->uniform("modelview");

    // A faint xy grid over [-2, 2]^2. It writes no depth here, so that the thick u vector
    // lying on its x = 0 line is not split by the equal-depth grid line drawn first.
    gl->lineWidth(1.0f);
    gl->color(0.95f, 0.95f, 0.9f);
    mv.push();
    mv.as<mat4>() = mv.as<mat4>() * scale(vec3(0.1f));
    gl->state().depthWrite = false;
    drawGeometry(*gl, drawutil::xyGrid(20));
    gl->state().depthWrite = true;
    gl->popUniform("modelview");

    // The rotation axis (z), thick over its unit part.
    gl->color(1, 0, 0);
    gl->lineWidth(1.0f);
    segment(*gl, vec3(0, 0, -10), vec3(0, 0, 10));
    gl->lineWidth(5.0f);
    segment(*gl, vec3(0, 0, 0), vec3(0, 0, 1));
    // u = (1.5, 0, 0) with a thin line up to the point x.
    gl->color(0, 0.5f, 1);
    gl->lineWidth(1.0f);
    segment(*gl, vec3(1.5f, 0, 0), vec3(1.5f, 0, 2));
    gl->lineWidth(5.0f);
    segment(*gl, vec3(0, 0, 0), vec3(1.5f, 0, 0));
    // v = (0, 1.5, 0).
    gl->color(1, 0.5f, 0);
    segment(*gl, vec3(0, 0, 0), vec3(0, 1.5f, 0));
    // The point x and its image y, rotated by theta about z.
    const vec3 x(1.5f, 0, 2);
    const vec3 y(1.5f * std::cos(theta), 1.5f * std::sin(theta), 2);
    gl->color(0, 0, 0);
    gl->lineWidth(1.0f);
    for (const vec3& p : {x, y}) {
        gl->begin(LegacyGL::Mode::Points);
        gl->vertex(p);
        gl->end();
        segment(*gl, vec3(0.0f), p);
    }
    // Faint helper lines and the quarter arcs at z = 0 and z = 2.
    gl->color(0.7f, 0.7f, 0.7f);
    gl->begin(LegacyGL::Mode::LineStrip);
    gl->vertex(0, 0, 0);
    gl->vertex(y.x, y.y, 0);
    gl->vertex(y);
    gl->end();
    gl->begin(LegacyGL::Mode::Lines);
    for (int i = 0; i < 50; ++i) {
        const float t0 = Pi * 0.5f * float(i) / 50.0f, t1 = Pi * 0.5f * float(i + 1) / 50.0f;
        for (float z : {0.0f, 2.0f}) {
            gl->vertex(1.5f * std::cos(t0), 1.5f * std::sin(t0), z);
            gl->vertex(1.5f * std::cos(t1), 1.5f * std::sin(t1), z);
        }
    }
    gl->end();
    gl->begin(LegacyGL::Mode::LineStrip);
    gl->vertex(1.5f, 0, 2);
    gl->vertex(0, 0, 2);
    gl->vertex(0, 1.5f, 2);
    gl->vertex(0, 1.5f, 0);
    gl->end();

    // Reflection plane f: the xz plane (containing the axis and x).
    if (params.getBool("show-plane-f")) {
        gl->color(1, 0.5f, 0);
        hatchedPlane(*gl);
    }
    // Reflection plane g: f turned by theta / 2 about the axis, with its normal's partner v.
    if (params.getBool("show-plane-g")) {
        mv.push();
        mv.as<mat4>() = mv.as<mat4>() * rotateRadians(theta / 2.0f, vec3(0, 0, 1));
        gl->color(0, 0.5f, 0);
        gl->lineWidth(5.0f);
        segment(*gl, vec3(0, 0, 0), vec3(0, 1.5f, 0));
        hatchedPlane(*gl);
        gl->popUniform("modelview");
    }
    return gl->status();
}

// ---------------------------------------------------------------------------------------
// slerp vs nlerp vs mix (no sign flip)

enum class Interp { Slerp, Nlerp, NoFlip };

quat interpolate(Interp m, const quat& a, const quat& b, float t) {
    switch (m) {
        case Interp::Slerp:
            return slerp(a, b, t);
        case Interp::Nlerp:
            return nlerp(a, b, t);
        case Interp::NoFlip:
            return mix(a, b, t);
    }
    return a;
}

/// The rotation angle about +z of a quaternion about z, degrees, continuous along these paths
/// (half-angles stay within (-180, 180)).
float angleAboutZDegrees(const quat& q) { return degrees(2.0f * std::atan2(q.z, q.w)); }

const vec3 MethodColors[3] = {{0.0f, 0.35f, 0.85f}, {0.9f, 0.45f, 0.0f}, {0.6f, 0.1f, 0.6f}};
const char* MethodLabels[3] = {"SLERP\nCONSTANT SPEED", "NLERP\nUNEVEN SPEED",
                               "NO SIGN FLIP\nLONG WAY ROUND"};

Status renderInterpolation(Framebuffer& fb, const Params& params) {
    const float angle = float(params.getFloat("angle"));
    const int steps = params.getInt("steps");
    const float period = 4.0f;
    const float tNow = float(std::fmod(params.timeSeconds, double(period))) / period;
    // q2 is stored with the "wrong" sign: -angleAxis(angle) is the same rotation, but its dot
    // product with q1 = identity is negative, so the short path needs the flip.
    const quat q1 = quat::identity();
    const quat q2 = -angleAxis(radians(angle), vec3(0, 0, 1));
    const Colormap ramp = Colormap::parula();

    std::unique_ptr<LegacyGL> gl = makeDemoGL(fb);
    gl->clearColor(White);
    gl->clear(true, true);
    const int textScale = textScaleFor(fb.height());

    // Fans: arrows for t = k / steps, coloured by t; the animated arrow in black.
    // Layout: a title line, three fans side by side, the plot across the bottom 30%.
    const int plotHeight = fb.height() * 3 / 10;
    const int fanTop = fb.height() * 92 / 100;  // window y of the fans' top edge
    auto fanRect = [&](int m) {
        const Rect column = panelRect(fb, m, 0, 3, 1);
        return Rect{column.x, plotHeight, column.width, fanTop - plotHeight};
    };
    for (int m = 0; m < 3; ++m) {
        const Rect fan = fanRect(m);
        beginPanel(*gl, fan, White);
        // The unit circle with a margin, in the narrower direction of the panel.
        const float aspect = float(fan.width) / float(fan.height);
        const float hx = 1.25f * std::max(1.0f, aspect), hy = 1.25f * std::max(1.0f, 1.0f / aspect);
        gl->uniform("projection").as<mat4>() = ortho2D(-hx, hx, -hy * 0.85f, hy * 1.15f);
        modelview(*gl) = mat4();
        gl->lineWidth(1.0f);
        gl->color(0.8f, 0.8f, 0.8f);
        drawGeometry(*gl, drawutil::circle(drawutil::DrawMode::Line, 2.0f, 96));
        gl->lineWidth(2.0f);
        for (int k = 0; k <= steps; ++k) {
            const float t = float(k) / float(steps);
            const vec3 tip = rotate(interpolate(Interp(m), q1, q2, t), vec3(1, 0, 0));
            gl->color(ramp(t));
            gl->begin(LegacyGL::Mode::Lines);
            gl->vertex(0, 0, 0);
            gl->vertex(tip);
            gl->end();
            gl->begin(LegacyGL::Mode::Points);
            gl->vertex(tip);
            gl->end();
        }
        const vec3 now = rotate(interpolate(Interp(m), q1, q2, tNow), vec3(1, 0, 0));
        gl->color(0, 0, 0);
        gl->lineWidth(3.0f);
        gl->begin(LegacyGL::Mode::Lines);
        gl->vertex(0, 0, 0);
        gl->vertex(now * 1.15f);
        gl->end();
    }

    // Two plots: the rotation angle against t, and the angular speed |d angle / dt|.
    auto angleAt = [&](int m, float t) {
        return angleAboutZDegrees(interpolate(Interp(m), q1, q2, t));
    };
    auto speedAt = [&](int m, float t) {
        const float h = 1e-3f;
        const float t0 = std::max(0.0f, t - h), t1 = std::min(1.0f, t + h);
        return std::abs(angleAt(m, t1) - angleAt(m, t0)) / (t1 - t0);
    };
    float speedMax = 0.0f;
    for (int m = 0; m < 3; ++m)
        for (int i = 0; i <= 100; ++i) speedMax = std::max(speedMax, speedAt(m, float(i) / 100.0f));
    const float angleMax = std::max(angle, 360.0f - angle) * 1.15f;
    speedMax *= 1.25f;
    const Rect plots[2] = {{0, 0, fb.width() / 2, plotHeight},
                           {fb.width() / 2, 0, fb.width() - fb.width() / 2, plotHeight}};
    for (int p = 0; p < 2; ++p) {
        beginPanel(*gl, plots[p], White);
        const float yLo = p == 0 ? -angleMax : -0.1f * speedMax, yHi = p == 0 ? angleMax : speedMax;
        gl->uniform("projection").as<mat4>() = ortho2D(-0.06f, 1.04f, yLo, yHi);
        modelview(*gl) = mat4();
        gl->lineWidth(1.0f);
        gl->color(0.6f, 0.6f, 0.6f);
        gl->begin(LegacyGL::Mode::Lines);
        gl->vertex(0, yLo, 0);
        gl->vertex(0, yHi, 0);
        gl->vertex(0, 0, 0);
        gl->vertex(1, 0, 0);
        gl->vertex(tNow, yLo, 0);
        gl->vertex(tNow, yHi, 0);
        gl->end();
        for (int m = 0; m < 3; ++m) {
            gl->color(MethodColors[m]);
            gl->lineWidth(2.0f);
            gl->begin(LegacyGL::Mode::LineStrip);
            for (int i = 0; i <= 100; ++i) {
                const float t = float(i) / 100.0f;
                gl->vertex(t, p == 0 ? angleAt(m, t) : speedAt(m, t), 0);
            }
            gl->end();
            if (p == 0) {
                gl->begin(LegacyGL::Mode::Points);
                for (int k = 0; k <= steps; ++k) {
                    const float t = float(k) / float(steps);
                    gl->vertex(t, angleAt(m, t), 0);
                }
                gl->end();
            }
        }
    }
    if (Status s = gl->status(); !s) return s;

    // Labels.
    const vec3 ink(0.0f);
    drawText(fb, 4 * textScale, 4 * textScale,
             stringPrintf("Q1 = 1, Q2 = -ANGLEAXIS(%g, Z): DOT < 0", double(angle)), ink,
             textScale);
    for (int m = 0; m < 3; ++m) {
        const ivec2 at = panelTopLeft(fb, fanRect(m));
        drawText(fb, at.x + 4 * textScale, at.y + 2 * textScale, MethodLabels[m], MethodColors[m],
                 textScale);
    }
    const char* plotLabels[2] = {"ANGLE (DEG) VS T", "SPEED (DEG PER UNIT T)"};
    for (int p = 0; p < 2; ++p) {
        const ivec2 at = panelTopLeft(fb, plots[p]);
        drawText(fb, at.x + 4 * textScale, at.y + 2 * textScale, plotLabels[p], ink, textScale);
    }
    for (int x = 0; x < fb.width() && plotHeight < fb.height(); ++x) {
        uint8_t* c = fb.color(x, plotHeight);
        c[0] = c[1] = c[2] = 160;
    }
    return Ok{};
}

}  // namespace

CatalogEntry quaternionEntry() {
    CatalogEntry e =
        lectureEntry("quaternion", "Axis-angle rotation with quaternions",
                     "The point x = (1.5, 0, 2) turned by theta about the z axis, drawn as two "
                     "reflections: in the plane f through the axis and x, then in g, f turned by "
                     "theta / 2 (the geometry behind q p q^-1).");
    e.params.push_back(
        floatParam("angle", "'Angle in degree': the rotation theta", 60.0, -360.0, 360.0));
    // The page's checkboxes start unchecked; the planes are the point of the picture.
    e.params.push_back(boolParam("show-plane-f", "'Show reflection plane by f'", true));
    e.params.push_back(boolParam("show-plane-g",
                                 "'Show reflection plane by g' (turned by "
                                 "theta / 2)",
                                 true));
    addCameraParams(e.params, vec3(-1.5f, -4.5f, 4.5f), vec3(0.5f, 0.5f, 1.2f), vec3(0, 0, 1));
    e.render = renderSchematic;
    return e;
}

CatalogEntry quaternionInterpolationEntry() {
    CatalogEntry e =
        lectureEntry("quaternion-interpolation", "slerp vs nlerp and the sign flip",
                     "Rotations at equal steps of t from the identity to a quaternion stored "
                     "with negative dot product: slerp turns at constant speed, nlerp bunches "
                     "at the ends, and without the sign flip slerp goes the long way round.");
    e.animated = true;
    e.stillTime = 1.0;
    e.animationSeconds = 4.0;
    e.params.push_back(floatParam("angle", "rotation from q1 to q2 about z, degrees (short way)",
                                  160.0, 1.0, 359.0));
    e.params.push_back(intParam("steps", "number of equal steps of t", 8, 1, 32));
    e.render = renderInterpolation;
    return e;
}

}  // namespace sgl::lecture
