// SPDX-License-Identifier: MIT
// pick2d.html and pick3d.html: objects picked by their projected centres (20 px; pick3d takes
// the one nearest the eye) and dragged on the demo's plane. The mouse becomes parameters:
// a selected index or a click position, a drag target, the scale input and "Add Object".
// The picking rules themselves are scene/picking.h's.
#include "app/lecture_common.h"
#include "app/lecture_demos.h"
#include "math/transform.h"
#include "scene/picking.h"
#include "util/string_printf.h"

namespace sgl::lecture {

namespace {

const vec4 White{1.0f, 1.0f, 1.0f, 1.0f};
const vec3 Red{1.0f, 0.0f, 0.0f};

/// The demo after the parameters' interaction, for a width x height canvas.
Result<PickDemo> buildPickDemo(PickDemoKind kind, int width, int height, const Params& params) {
    PickDemo demo = kind == PickDemoKind::TwoD ? PickDemo::pick2d() : PickDemo::pick3d();
    demo.width = width;
    demo.height = height;
    Result<OrbitCamera> camera = cameraFromParams(params, float(width));
    if (!camera) return camera.error();
    demo.camera = *camera;
    // "Add Object": a unit object at the origin per press.
    for (int i = 0; i < params.getInt("added"); ++i) demo.objects.push_back({vec3(0.0f), 1.0f});

    const int selected = params.getInt("selected");
    if (selected >= int(demo.objects.size()))
        return Error(stringPrintf("selected=%d: there are only %d objects (0..%d)", selected,
                                  int(demo.objects.size()), int(demo.objects.size()) - 1));
    if (selected >= 0) demo.selected = size_t(selected);
    Result<std::optional<vec2>> click = parseOptionalVec2(params.getText("click"), "click");
    if (!click) return click.error();
    if (*click) demo.mouseDown(**click);  // the demo's pick rule; may select nothing

    Result<std::optional<vec2>> dragTo = parseOptionalVec2(params.getText("drag-to"), "drag-to");
    if (!dragTo) return dragTo.error();
    if (*dragTo && demo.selected) {
        // The drag plane: z = 0 in 2D; in 3D through the object's centre, normal to the view.
        PickObject& o = demo.objects[*demo.selected];
        const std::optional<vec3> p =
            kind == PickDemoKind::TwoD
                ? dragOnPlaneZ0(**dragTo, demo.camera.eye, demo.eyeFromWorld(), demo.clipFromEye(),
                                demo.viewport())
                : dragOnViewPlane(**dragTo, demo.camera.eye, demo.camera.center, o.position,
                                  demo.eyeFromWorld(), demo.clipFromEye(), demo.viewport());
        if (p) o.position = *p;
    }
    const double scaleValue = params.getFloat("scale");
    if (scaleValue > 0.0 && demo.selected) demo.objects[*demo.selected].scale = float(scaleValue);
    return demo;
}

void drawSquare(LegacyGL& gl, bool line, float size) {
    gl.begin(line ? LegacyGL::Mode::LineLoop : LegacyGL::Mode::Quads);
    gl.vertex(-size, -size, 0);
    gl.vertex(size, -size, 0);
    gl.vertex(size, size, 0);
    gl.vertex(-size, size, 0);
    gl.end();
}

Status renderPick(PickDemoKind kind, Framebuffer& fb, const Params& params) {
    Result<PickDemo> demo = buildPickDemo(kind, fb.width(), fb.height(), params);
    if (!demo) return demo.error();
    std::unique_ptr<LegacyGL> gl = makeDemoGL(fb);
    if (kind == PickDemoKind::ThreeD) {
        gl->enable(LegacyGL::Cap::DepthTest);
        gl->enable(LegacyGL::Cap::PolygonOffsetFill);
        gl->polygonOffset(1.0f, 1.0f);
    }
    gl->clearColor(White);
    gl->clear(true, true);
    setProjectionAndCamera(*gl, demo->fovyRadians, demo->zNear, demo->zFar, demo->camera);
    Uniform& mv = gl->uniform("modelview");
    if (kind == PickDemoKind::TwoD) {
        gl->lineWidth(1.0f);
        gl->color(0.5f, 0.5f, 0.5f);
        drawGeometry(*gl, drawutil::xyGrid(100));
        gl->lineWidth(2.0f);
        gl->begin(LegacyGL::Mode::Lines);
        gl->color(1, 0, 0);
        gl->vertex(-100, 0, 0);
        gl->vertex(100, 0, 0);
        gl->color(0, 1, 0);
        gl->vertex(0, -100, 0);
        gl->vertex(0, 100, 0);
        gl->end();
        gl->lineWidth(1.0f);
    } else {
        gl->color(0.5f, 0.5f, 0.5f);
        drawGeometry(*gl, drawutil::zxGrid(50));
    }
    for (std::size_t i = 0; i < demo->objects.size(); ++i) {
        const PickObject& o = demo->objects[i];
        mv.push();
        mv.as<mat4>() = mv.as<mat4>() * translate(o.position);
        if (kind == PickDemoKind::ThreeD) mv.as<mat4>() = mv.as<mat4>() * scale(vec3(o.scale));
        gl->color(demo->selected == i ? Red : DemoBlue);
        if (kind == PickDemoKind::TwoD) {
            drawSquare(*gl, false, o.scale);
            gl->color(0, 0, 0);
            drawSquare(*gl, true, o.scale);
        } else {
            drawGeometry(*gl, drawutil::cube(drawutil::DrawMode::Fill, 1.0f));
            gl->color(0, 0, 0);
            drawGeometry(*gl, drawutil::cube(drawutil::DrawMode::Line, 1.0f));
        }
        gl->popUniform("modelview");
    }
    return gl->status();
}

Result<PickResult> pickAt(PickDemoKind kind, int width, int height, vec2 at, const Params& params) {
    Result<PickDemo> demo = buildPickDemo(kind, width, height, params);
    if (!demo) return demo.error();
    const std::optional<std::size_t> hit = demo->mouseDown(at);
    PickResult r;
    if (!hit) {
        r.label = "nothing";
        return r;
    }
    r.index = int(*hit);
    const vec3 p = demo->objects[*hit].position;
    r.label = kind == PickDemoKind::TwoD
                  ? stringPrintf("square %d at (%g, %g)", r.index, double(p.x), double(p.y))
                  : stringPrintf("cube %d at (%g, %g, %g)", r.index, double(p.x), double(p.y),
                                 double(p.z));
    return r;
}

void addPickParams(std::vector<ParamSpec>& specs, bool threeD) {
    specs.push_back(
        intParam("selected", "index of the selected object (drawn red); -1: none", -1, -1, 99));
    specs.push_back(
        textParam("click",
                  std::string("a click at window pixel x,y (origin bottom-left) that picks ") +
                      (threeD ? "the cube nearest the eye among those whose projected centre is "
                                "within 20 px (overrides selected)"
                              : "the square whose projected centre is nearest and within 20 px "
                                "(overrides selected)"),
                  ""));
    specs.push_back(textParam(
        "drag-to",
        std::string("drag the selected object to window pixel x,y on ") +
            (threeD ? "the plane through its centre normal to the view" : "the plane z = 0"),
        ""));
    specs.push_back(floatParam("scale",
                               std::string("'Scaling for Selected Object': ") +
                                   (threeD ? "edge length" : "half-size") +
                                   " of the selected object; 0 keeps it",
                               0.0, 0.0, 100.0));
    specs.push_back(intParam("added",
                             "times 'Add Object' was pressed (unit objects at the "
                             "origin, indices 3, 4, ...)",
                             0, 0, 20));
}

}  // namespace

CatalogEntry pick2dEntry() {
    CatalogEntry e =
        lectureEntry("pick2d", "Pick and move objects in 2D",
                     "Three squares on the xy plane: a click selects the one whose projected "
                     "centre is nearest within 20 px (red), and a drag moves it on z = 0 along "
                     "the ray from the eye through the mouse.");
    addPickParams(e.params, false);
    addCameraParams(e.params, vec3(0, 0, 50), vec3(0, 0, 0), vec3(0, 1, 0));
    e.render = [](Framebuffer& fb, const Params& p) {
        return renderPick(PickDemoKind::TwoD, fb, p);
    };
    e.pick = [](int w, int h, vec2 at, const Params& p) {
        return pickAt(PickDemoKind::TwoD, w, h, at, p);
    };
    return e;
}

CatalogEntry pick3dEntry() {
    CatalogEntry e =
        lectureEntry("pick3d", "Pick and move objects in 3D",
                     "Three cubes: a click takes those whose projected centre is within 20 px "
                     "and selects the one nearest the eye (red); a drag moves it in the plane "
                     "through its centre facing the camera.");
    addPickParams(e.params, true);
    addCameraParams(e.params, vec3(20, 30, 30), vec3(0, 0, 0), vec3(0, 1, 0));
    e.render = [](Framebuffer& fb, const Params& p) {
        return renderPick(PickDemoKind::ThreeD, fb, p);
    };
    e.pick = [](int w, int h, vec2 at, const Params& p) {
        return pickAt(PickDemoKind::ThreeD, w, h, at, p);
    };
    return e;
}

}  // namespace sgl::lecture
