// SPDX-License-Identifier: MIT
// The assignment's tasks 1-7 as catalog entries (a3_tasks.h): each task's scene at a time t and
// its parameters. The wireframe projection lives in a3_wire.cpp, the lighting in
// a3_shading.cpp. Time is Params::timeSeconds, A3's Date.now() / 1000 (never a clock).
// @see shared/reference/seed-systems.md §3.6 (the scenes), §3.9 (what each should show)
#include "app/a3_tasks.h"

#include <algorithm>
#include <cmath>

#include "math/transform.h"
#include "raster/pipeline.h"
#include "scene/a3_geometry.h"
#include "scene/bone.h"
#include "shader/builtin_programs.h"

namespace sgl::a3task {

namespace {

const vec3 XAxis(1, 0, 0), YAxis(0, 1, 0);

/// Degrees of an angle that grows at `degreesPerSecond`, reduced to [0, 360) in double so
/// that float keeps its precision at large t.
float degreesAt(double t, double degreesPerSecond) {
    double a = std::fmod(t * degreesPerSecond, 360.0);
    if (a < 0) a += 360.0;
    return float(a);
}

}  // namespace

// ---- Scenes --------------------------------------------------------------------------------

std::array<mat4, 3> task2Models(double t) {
    const float c = float(std::cos(t)), s = float(std::sin(t));
    return {
        scale(vec3(std::fabs(c), std::fabs(c), 1.0f)),
        translate(vec3(-3, 0, 0)) * translate(vec3(s, c, 0)),
        translate(vec3(3, 0, 0)) * rotateDegrees(degreesAt(t, 30.0), vec3(1, 1, 1)),
    };
}

std::vector<WireDraw> task2Scene(double t) {
    const std::array<mat4, 3> m = task2Models(t);
    return {
        {a3::WireCubePositions, a3::WireCubeIndices, m[0]},
        {a3::WireCubePositions, a3::WireCubeIndices, m[1]},
        {a3::spherePositions(), a3::sphereIndices(), m[2]},
    };
}

std::vector<WireDraw> task3Scene(double t) {
    // A3's angle = Date.now() / 10 degrees: 100 degrees per second.
    const float angle = radians(degreesAt(t, 100.0));
    const vec3 pivotOne(7.0f, 4.6f, 0.0f), pivotTwo(-3.0f, -2.0f, 0.0f);
    std::vector<WireDraw> draws;
    const struct {
        vec3 axis, pivot;
    } Orbits[] = {{XAxis, pivotOne}, {-YAxis, pivotOne}, {YAxis, pivotTwo}, {-XAxis, pivotTwo}};
    for (const auto& o : Orbits)
        draws.push_back({a3::WireCubePositions, a3::WireCubeIndices,
                         rotateAroundAxisAtPoint(angle, o.axis, o.pivot)});
    for (const vec3& pivot : {pivotOne, pivotTwo})
        draws.push_back({a3::spherePositions(), a3::sphereIndices(), translate(pivot)});
    return draws;
}

std::array<mat4, 4> task4Models(const Task4Pose& pose) {
    // The rig clamps each slider to its A3 range and turns its bone's joint.
    Task4Rig rig;
    const int values[4] = {pose.hipRotation, pose.hipAngle, pose.kneeAngle, pose.ankleAngle};
    for (int i = 0; i < 4; ++i) rig.setSliderValue(i, values[i]);
    const std::vector<mat4> models = rig.skeleton().computeModelMatrices();
    CHECK_EQ(int(models.size()), 4);
    return {models[0], models[1], models[2], models[3]};
}

std::vector<WireDraw> task4Scene(const Task4Pose& pose) {
    std::vector<WireDraw> draws;
    for (const mat4& m : task4Models(pose))
        draws.push_back({a3::WireCubePositions, a3::WireCubeIndices, m});
    return draws;
}

std::array<mat4, 2> task6Models(double t) {
    // A3's rotate(Date.now() / 25, 0, 1, 0): 40 degrees per second about y.
    const mat4 rotation = rotateDegrees(degreesAt(t, 40.0), YAxis);
    return {
        translate(vec3(1.8f, 0, 0)) * rotation * scale(vec3(1.2f)),
        translate(vec3(-1.8f, 0, 0)) * rotation,
    };
}

A3Camera cameraOf(const Params& params, float distance) {
    A3Camera camera;
    camera.distance = distance;
    camera.cameraAngleDegrees = float(params.getFloat("camera-angle"));
    camera.fovyDegrees = float(params.getFloat("fov"));
    return camera;
}

namespace {

// ---- Parameters ----------------------------------------------------------------------------

ParamSpec divideParam(bool task1) {
    ParamSpec p;
    p.name = "divide";
    p.kind = ParamSpec::Kind::Choice;
    p.description = task1 ? "perspective divide: z = x/z, y/z as the assignment asks; w = by "
                            "clip w, the same here (the matrix copies z into w)"
                          : "perspective divide: z = by clip z, as the skeleton does (images "
                            "~2-3% larger); w = by clip w (the correct homogeneous divide)";
    p.defaultValue = "z";
    p.choices = {"z", "w"};
    return p;
}

ParamSpec floatParam(std::string name, std::string description, double min, double max,
                     std::string defaultValue) {
    ParamSpec p;
    p.name = std::move(name);
    p.kind = ParamSpec::Kind::Float;
    p.description = std::move(description);
    p.min = min;
    p.max = max;
    p.defaultValue = std::move(defaultValue);
    return p;
}

ParamSpec cameraAngleParam() {
    return floatParam("camera-angle",
                      "camera tilt about world x, degrees (A3's vertical mouse drag, 0.5 deg/px)",
                      -90, 90, "0");
}

ParamSpec fovParam() {
    return floatParam("fov", "vertical field of view, degrees (A3: 45)", 1, 179, "45");
}

ParamSpec sliderParam(std::string name, const SliderDef& def) {
    ParamSpec p;
    p.name = std::move(name);
    p.kind = ParamSpec::Kind::Int;
    p.description = std::string(def.label) + " slider, integer degrees";
    p.min = def.min;
    p.max = def.max;
    p.defaultValue = std::to_string(def.initial);
    return p;
}

Divide divideOf(const Params& params) {
    return params.getText("divide") == "w" ? Divide::W : Divide::Z;
}

// ---- Renders -------------------------------------------------------------------------------

Status renderTask1(Framebuffer& fb, const Params& params) {
    return drawCanvasSegments(
        fb, task1Segments(float(fb.width()), float(fb.height()), divideOf(params)));
}

Status renderWire(Framebuffer& fb, const Params& params, std::span<const WireDraw> draws,
                  float distance) {
    return drawCanvasSegments(fb, projectWire(draws, cameraOf(params, distance), divideOf(params),
                                              float(fb.width()), float(fb.height())));
}

/// Draws indexed triangles with `program`: positions in attribute 0, normals (if any) in 1.
Status drawTriangles(Framebuffer& fb, const PipelineState& state, const Program& program,
                     std::span<const vec3> positions, std::span<const vec3> normals,
                     std::span<const uint16_t> indices) {
    VertexAttribs attribs;
    attribs.vertexCount = uint32_t(positions.size());
    attribs.attrib[attrib::Position].data = positions.data();
    attribs.attrib[attrib::Position].size = 3;
    if (!normals.empty()) {
        attribs.attrib[attrib::Normal].data = normals.data();
        attribs.attrib[attrib::Normal].size = 3;
    }
    DrawCall call;
    call.topology = Topology::Triangles;
    call.count = uint32_t(indices.size());
    call.indexType = IndexType::UInt16;
    call.indices = indices.data();
    Renderer renderer;
    Result<DrawStats> r = renderer.draw(fb, state, program, attribs, call);
    if (!r) return r.error();
    return Ok{};
}

/// WebGL's state in tasks 5-7: the whole canvas, depth test LESS on, no culling.
PipelineState webglState(const Framebuffer& fb) {
    PipelineState state;
    state.viewport = {0, 0, fb.width(), fb.height()};
    state.depthTest = true;
    return state;
}

Status renderTask5(Framebuffer& fb, const Params& params) {
    fb.clearColor(vec4(1.0f));
    fb.clearDepth(1.0);
    const PipelineState state = webglState(fb);
    const A3Camera camera = cameraOf(params, A3CameraDistanceTask2);
    const float aspect = float(fb.width()) / float(fb.height());
    const std::array<mat4, 3> models = task2Models(params.timeSeconds);
    ConstantColorProgram black;
    black.color = vec4(0.0f, 0.0f, 0.0f, 1.0f);
    for (int i = 0; i < 3; ++i) {
        black.xf.clipFromObject = camera.clipFromModel(models[size_t(i)], aspect);
        const bool sphere = i == 2;
        Status st =
            sphere
                ? drawTriangles(fb, state, black, a3::spherePositions(), {}, a3::sphereTriIndices())
                : drawTriangles(fb, state, black, a3::CubePositions, {}, a3::CubeIndices);
        if (!st) return st;
    }
    return Ok{};
}

/// Tasks 6 and 7: the sphere, then the cube, lit with A3's constants.
template <typename ProgramT>
Status renderShaded(Framebuffer& fb, const Params& params) {
    fb.clearColor(vec4(1.0f));
    fb.clearDepth(1.0);
    const PipelineState state = webglState(fb);
    const A3Camera camera = cameraOf(params, A3CameraDistanceTask6);
    const float aspect = float(fb.width()) / float(fb.height());
    const std::array<mat4, 2> models = task6Models(params.timeSeconds);
    ProgramT program;
    if constexpr (requires { program.eyeWorld; })
        program.eyeWorld = vec3(camera.worldFromCamera() * vec4(0, 0, 0, 1));
    program.xf = A3Transforms::from(camera, models[0], aspect);
    if (Status st = drawTriangles(fb, state, program, a3::spherePositions(), a3::sphereNormals(),
                                  a3::sphereTriIndices());
        !st)
        return st;
    program.xf = A3Transforms::from(camera, models[1], aspect);
    return drawTriangles(fb, state, program, a3::CubePositions, a3::CubeNormals, a3::CubeIndices);
}

Task4Pose poseOf(const Params& params) {
    Task4Pose pose;
    pose.hipRotation = params.getInt("hip-rotation");
    pose.hipAngle = params.getInt("hip-angle");
    pose.kneeAngle = params.getInt("knee-angle");
    pose.ankleAngle = params.getInt("ankle-angle");
    return pose;
}

CatalogEntry baseEntry(std::string name, std::string title, std::string explanation) {
    CatalogEntry e;
    e.name = std::move(name);
    e.title = std::move(title);
    e.explanation = std::move(explanation);
    e.section = "assignment";
    e.defaultWidth = A3CanvasWidth;
    e.defaultHeight = A3CanvasHeight;
    return e;
}

void setAnimated(CatalogEntry& e, double stillTime, double seconds) {
    e.animated = true;
    e.stillTime = stillTime;
    e.animationSeconds = seconds;
}

}  // namespace

}  // namespace sgl::a3task

namespace sgl {

std::vector<CatalogEntry> assignmentEntries() {
    using namespace a3task;
    std::vector<CatalogEntry> entries;

    {
        CatalogEntry e = baseEntry(
            "task1", "A3 task 1: perspective divide",
            "Two wire cubes and a wire sphere at z = 12..14 projected by dividing x and y by z "
            "(no matrix pipeline) through the skeleton's viewport, which scales both axes by "
            "the width and does not flip y: the near faces of the cubes come out larger.");
        e.params = {divideParam(true)};
        e.render = renderTask1;
        entries.push_back(std::move(e));
    }
    {
        CatalogEntry e = baseEntry(
            "task2", "A3 task 2: model, view and projection",
            "Wireframes moved by MVP = projection * view^-1 * model: a cube pulsing in x and y "
            "(|cos t|), a cube circling on the left and a sphere tumbling about (1, 1, 1) at "
            "30 deg/s on the right, seen from z = 8 with a 45 deg vertical field of view.");
        e.params = {divideParam(false), cameraAngleParam(), fovParam()};
        // The circling and pulsing loop after 2 pi seconds.
        setAnimated(e, 1.0, 2.0 * PiD);
        e.render = [](Framebuffer& fb, const Params& p) {
            return renderWire(fb, p, task2Scene(p.timeSeconds), A3CameraDistanceTask2);
        };
        entries.push_back(std::move(e));
    }
    {
        CatalogEntry e = baseEntry(
            "task3", "A3 task 3: rotation about a point",
            "Four wire cubes orbit two wire spheres at 100 deg/s by translate(p) * rotate * "
            "translate(-p): about (7, 4.6, 0) on axes +x and -y, about (-3, -2, 0) on +y and "
            "-x, seen from z = 30.");
        e.params = {divideParam(false), cameraAngleParam(), fovParam()};
        // One revolution takes 3.6 s.
        setAnimated(e, 1.2, 3.6);
        e.render = [](Framebuffer& fb, const Params& p) {
            return renderWire(fb, p, task3Scene(p.timeSeconds), A3CameraDistanceTask3);
        };
        entries.push_back(std::move(e));
    }
    {
        CatalogEntry e = baseEntry(
            "task4", "A3 task 4: hierarchical skeleton",
            "A hip and one leg (thigh, shin, foot) as scaled wire cubes, each bone's pose the "
            "parent's pose * translate * rotation about its joint, posed by A3's four integer "
            "sliders.");
        e.params = {sliderParam("hip-rotation", Task4Sliders[0]),
                    sliderParam("hip-angle", Task4Sliders[1]),
                    sliderParam("knee-angle", Task4Sliders[2]),
                    sliderParam("ankle-angle", Task4Sliders[3]),
                    divideParam(false),
                    cameraAngleParam(),
                    fovParam()};
        e.render = [](Framebuffer& fb, const Params& p) {
            return renderWire(fb, p, task4Scene(poseOf(p)), A3CameraDistanceTask2);
        };
        entries.push_back(std::move(e));
    }
    {
        CatalogEntry e = baseEntry(
            "task5", "A3 task 5: solid triangles",
            "Task 2's animation drawn by the real pipeline (clipping, divide by w, depth test) "
            "as black triangles on white: two solid cubes and a solid sphere.");
        e.params = {cameraAngleParam(), fovParam()};
        setAnimated(e, 1.0, 2.0 * PiD);
        e.render = renderTask5;
        entries.push_back(std::move(e));
    }
    {
        CatalogEntry e = baseEntry(
            "task6", "A3 task 6: Gouraud Lambert",
            "A salmon cube and sphere turning at 40 deg/s, lit per vertex by a point light at "
            "(4, 1, 4) with inverse-square falloff (ka 0.3, kd 0.7 of (1, .5, .5), I = 20) in "
            "world space: the sphere, nearer the light, is brighter.");
        e.params = {cameraAngleParam(), fovParam()};
        // After 4.5 s (180 deg) both shapes look as at 0: the cube repeats every 90 deg, the
        // sphere's 30 longitude bands every 12 deg.
        setAnimated(e, 1.0, 4.5);
        e.render = renderShaded<A3LambertProgram>;
        entries.push_back(std::move(e));
    }
    {
        CatalogEntry e = baseEntry(
            "task7", "A3 task 7: per-pixel Blinn-Phong",
            "Task 6's scene shaded per pixel with a Blinn-Phong highlight (ks 0.4, n 60) added "
            "to the diffuse term, lighting in world space.");
        e.params = {cameraAngleParam(), fovParam()};
        setAnimated(e, 1.0, 4.5);
        e.render = renderShaded<A3BlinnPhongProgram>;
        entries.push_back(std::move(e));
    }
    return entries;
}

}  // namespace sgl
