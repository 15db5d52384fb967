// SPDX-License-Identifier: MIT
// Tests of the A3 tasks (a3_tasks.h): task 1's projection and viewport against hand-computed
// pixels, task 2's MVP against a matrix written out by hand, the behind-the-eye clipping of
// the wireframe divide, task 4's knee against a hand-computed pose (in the image), the A3
// lighting formula, every task's render at a small size, and the parameters' validation.
#include "app/a3_tasks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "math/transform.h"
#include "raster/pipeline.h"
#include "scene/a3_geometry.h"
#include "shader/builtin_programs.h"

namespace sgl::a3task {
namespace {

using Sets = std::vector<std::pair<std::string, std::string>>;

const CatalogEntry& entry(std::string_view name) {
    static const std::vector<CatalogEntry> entries = assignmentEntries();
    for (const CatalogEntry& e : entries)
        if (e.name == name) return e;
    ADD_FAILURE() << "no entry " << name;
    return entries.front();
}

Params params(const CatalogEntry& e, const Sets& sets = {}, double t = 0.0) {
    Result<Params> p = Params::make(e.params, sets, t);
    EXPECT_TRUE(p.ok()) << (p.ok() ? "" : p.error().message);
    return p.ok() ? *p : *Params::make(e.params, {}, t);
}

Image render(std::string_view name, int width, int height, const Sets& sets = {}, double t = 0.0) {
    const CatalogEntry& e = entry(name);
    Result<Framebuffer> fb = Framebuffer::create(width, height, DepthFormat::D24S8);
    EXPECT_TRUE(fb.ok());
    const Status st = e.render(*fb, params(e, sets, t));
    EXPECT_TRUE(st.ok()) << (st.ok() ? "" : st.error().message);
    return fb->readColor();
}

bool isBlack(const Image& im, int x, int y) {
    const uint8_t* p = im.pixel(x, y);
    return p[0] == 0 && p[1] == 0 && p[2] == 0;
}

int countBlack(const Image& im, int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = std::max(y0, 0); y <= std::min(y1, im.height - 1); ++y)
        for (int x = std::max(x0, 0); x <= std::min(x1, im.width - 1); ++x) n += isBlack(im, x, y);
    return n;
}

/// Whether some pixel within `radius` of canvas point p (image rows top first, as the
/// canvas) is black.
bool blackNear(const Image& im, vec2 p, int radius = 1) {
    const int x = int(std::floor(p.x)), y = int(std::floor(p.y));
    return countBlack(im, x - radius, y - radius, x + radius, y + radius) > 0;
}

// ---- Task 1 --------------------------------------------------------------------------------

TEST(A3Task1, CornersLandWhereTheViewportFormulaSays) {
    // u = (x / z + 0.5) W and v = (y / z + 0.5 / aspect) W, at 820 x 461 (aspect 820 / 461,
    // so 0.5 / aspect * W = 230.5).
    const float w = 820, h = 461;
    const struct {
        vec3 p;
        vec2 uv;
    } Cases[] = {
        // Left cube, near lower-left corner: (-4/12 + 0.5) 820, (-1/12) 820 + 230.5.
        {{-4, -1, 12}, {136.6667f, 162.1667f}},
        // Left cube, far upper-right corner: (-2/14 + 0.5) 820, (1/14) 820 + 230.5.
        {{-2, 1, 14}, {292.8571f, 289.0714f}},
        // Right cube, near upper-left corner: (2/12 + 0.5) 820, (1/12) 820 + 230.5.
        {{2, 1, 12}, {546.6667f, 298.8333f}},
    };
    for (const auto& c : Cases) {
        for (Divide d : {Divide::Z, Divide::W}) {
            const WireVertex v = wireVertex(task1ClipFromWorld(c.p), d);
            EXPECT_FLOAT_EQ(v.divisor, c.p.z);  // the matrix copies z into w
            const vec2 uv = task1CanvasFromProjected(vec2(v.x / v.divisor, v.y / v.divisor), w, h);
            EXPECT_NEAR(uv.x, c.uv.x, 1e-3) << c.p;
            EXPECT_NEAR(uv.y, c.uv.y, 1e-3) << c.p;
        }
    }
}

TEST(A3Task1, CubeCornersAreDrawnAtTheirPixels) {
    const Image im = render("task1", 820, 461);
    // The canvas v axis points down, and so do image rows: (u, v) is pixel (floor u, floor v).
    EXPECT_TRUE(blackNear(im, {136.6667f, 162.1667f}));
    EXPECT_TRUE(blackNear(im, {546.6667f, 298.8333f}));
    // Both divides give the same image in task 1.
    EXPECT_EQ(im, render("task1", 820, 461, {{"divide", "w"}}));
    // The middle of the left cube's near face (x = -3, z = 12, so u = 0.25 W) is empty.
    EXPECT_EQ(countBlack(im, 200, 225, 210, 235), 0);
}

TEST(A3Task1, SegmentsAreTheMeshEdges) {
    const std::vector<CanvasSegment> s = task1Segments(820, 461, Divide::Z);
    EXPECT_EQ(s.size(), 12u + 12u + size_t(a3::SphereLineIndexCount / 2));
}

// ---- The divide ----------------------------------------------------------------------------

TEST(A3Divide, SegmentsInFrontAreDividedUnchanged) {
    const auto r = divideSegment({2, 4, 2}, {-3, 3, 1});
    ASSERT_TRUE(r);
    EXPECT_EQ((*r)[0], vec2(1, 2));
    EXPECT_EQ((*r)[1], vec2(-3, 3));
}

TEST(A3Divide, SegmentsWhollyBehindTheEyeAreDropped) {
    EXPECT_FALSE(divideSegment({1, 1, -1}, {2, 2, -3}));
    EXPECT_FALSE(divideSegment({1, 1, 0}, {2, 2, 0}));
}

TEST(A3Divide, ASegmentThroughTheEyePlaneKeepsItsFrontPart) {
    // From (0, 0) in front (divisor 1) to x = 1 behind (divisor -1). The front half projects
    // to x / d with d -> 0+, i.e. off towards +infinity; dividing the end behind as A3 does
    // would instead put it at -1, on the wrong side.
    for (bool swapEnds : {false, true}) {
        const WireVertex front{0, 0, 1}, behind{1, 0, -1};
        const auto r = swapEnds ? divideSegment(behind, front) : divideSegment(front, behind);
        ASSERT_TRUE(r);
        const vec2 near = (*r)[swapEnds ? 1 : 0], cut = (*r)[swapEnds ? 0 : 1];
        EXPECT_EQ(near, vec2(0, 0));
        EXPECT_GT(cut.x, 100.0f);
        EXPECT_TRUE(std::isfinite(cut.x));
        EXPECT_EQ(cut.y, 0.0f);
    }
}

TEST(A3Divide, ACorridorThroughTheEyeIsSeenDownItsLength) {
    // A box 2 wide and 40 long centred on the task 2 camera (at z = 8): its far end is 20
    // units ahead, its near end 20 units behind the eye. The far end's 4 edges are in front,
    // the near end's 4 wholly behind (dropped), and the 4 long edges cross the eye plane:
    // their front parts run from the far end's corners out to the image's corners, whichever
    // divide. (A3 would divide the ends behind the eye by negative values and mirror them.)
    const WireDraw corridor{a3::WireCubePositions, a3::WireCubeIndices,
                            translate(vec3(0, 0, 8)) * scale(vec3(1, 1, 20))};
    A3Camera camera;
    for (Divide d : {Divide::Z, Divide::W}) {
        const std::vector<CanvasSegment> s = projectWire({&corridor, 1}, camera, d, 160, 90);
        EXPECT_EQ(s.size(), 8u);
        for (const CanvasSegment& seg : s)
            for (vec2 p : {seg.a, seg.b}) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
        Result<Framebuffer> fb = Framebuffer::create(160, 90, DepthFormat::D24S8);
        ASSERT_TRUE(fb.ok());
        ASSERT_TRUE(drawCanvasSegments(*fb, s).ok());
        const Image im = fb->readColor();
        // The far end is a small square around the centre (half-size 2.414 / 20 of the half
        // height, about 5 pixels); its inside is empty, its outline drawn.
        EXPECT_EQ(countBlack(im, 77, 42, 82, 47), 0);
        EXPECT_GT(countBlack(im, 70, 35, 89, 54), 20);
        // The long edges run from the square's corners to the image's border along the 45 deg
        // diagonals through the centre (x and y are scaled alike: f / aspect W / 2 = f H / 2),
        // meeting the top and bottom rows 45 pixels either side of the centre.
        for (int y : {0, 88})
            for (int x : {33, 123})
                EXPECT_GT(countBlack(im, x, y, x + 4, y + 1), 0) << x << "," << y;
    }
}

// ---- Task 2 --------------------------------------------------------------------------------

/// The Task 2 clip position written out by hand: the camera at (0, 0, 8) turned by `angle`
/// degrees about x, then gluPerspective(fovy, aspect, 0.1, 100).
vec4 handClip(vec3 world, float angleDegrees, float fovyDegrees, float aspect) {
    const double a = angleDegrees * PiD / 180.0;
    // cameraFromWorld = translate(0, 0, -8) * rotate(-angle, x).
    const double xe = world.x;
    const double ye = world.y * std::cos(a) + world.z * std::sin(a);
    const double ze = -world.y * std::sin(a) + world.z * std::cos(a) - 8.0;
    const double f = 1.0 / std::tan(fovyDegrees * PiD / 360.0), n = 0.1, fa = 100.0;
    return vec4(float(f / aspect * xe), float(f * ye),
                float((fa + n) / (n - fa) * ze + 2 * fa * n / (n - fa)), float(-ze));
}

TEST(A3Task2, MvpMatchesAHandWrittenMatrix) {
    const float aspect = 820.0f / 461.0f;
    const double t = 0.7;
    for (float angle : {0.0f, 30.0f, -75.0f}) {
        for (float fov : {45.0f, 30.0f}) {
            const Params p = params(entry("task2"), {{"camera-angle", std::to_string(angle)},
                                                     {"fov", std::to_string(fov)}});
            const A3Camera camera = cameraOf(p, A3CameraDistanceTask2);
            const mat4 circling = task2Models(t)[1];
            for (const vec3& corner : a3::WireCubePositions) {
                // The circling cube's corner, by hand: corner + (-3 + sin t, cos t, 0).
                const vec3 world = corner + vec3(float(-3 + std::sin(t)), float(std::cos(t)), 0);
                const vec4 expected = handClip(world, angle, fov, aspect);
                const vec4 got = camera.clipFromModel(circling, aspect) * vec4(corner, 1);
                for (int k = 0; k < 4; ++k) EXPECT_NEAR(got[k], expected[k], 2e-5f * 9) << k;
            }
        }
    }
}

TEST(A3Task2, PulsingCubeAndSphereModels) {
    const double t = 2.5;
    const std::array<mat4, 3> m = task2Models(t);
    const float c = float(std::fabs(std::cos(t)));
    const vec4 p = m[0] * vec4(1, 1, 1, 1);
    EXPECT_NEAR(p.x, c, 1e-6);
    EXPECT_NEAR(p.y, c, 1e-6);
    EXPECT_NEAR(p.z, 1.0f, 1e-6);
    // The sphere turns about (1, 1, 1) through (3, 0, 0): that axis point stays put.
    const vec4 onAxis = m[2] * vec4(1, 1, 1, 1);
    EXPECT_NEAR(onAxis.x, 4.0f, 1e-5);
    EXPECT_NEAR(onAxis.y, 1.0f, 1e-5);
    EXPECT_NEAR(onAxis.z, 1.0f, 1e-5);
}

TEST(A3Task2, ZDivideIsTheSkeletonsAndSlightlyLargerThanW) {
    // The circling cube's first edge endpoint through projectWire, against the hand clip
    // divided by clip z and by clip w (u = (x + 1) / 2 W, v = (1 - y) / 2 H).
    const float w = 820, h = 461, aspect = w / h;
    const double t = 1.3;
    const std::vector<WireDraw> scene = task2Scene(t);
    const A3Camera camera = cameraOf(params(entry("task2")), A3CameraDistanceTask2);
    const vec3 corner = a3::WireCubePositions[a3::WireCubeIndices[0]];
    const vec3 world = corner + vec3(float(-3 + std::sin(t)), float(std::cos(t)), 0);
    const vec4 clip = handClip(world, 0, 45, aspect);
    float uz = 0, uw = 0;
    for (Divide d : {Divide::Z, Divide::W}) {
        const float div = d == Divide::Z ? clip.z : clip.w;
        const vec2 expected((clip.x / div + 1) / 2 * w, (1 - clip.y / div) / 2 * h);
        const std::vector<CanvasSegment> s = projectWire({&scene[1], 1}, camera, d, w, h);
        ASSERT_EQ(s.size(), 12u);
        EXPECT_NEAR(s[0].a.x, expected.x, 0.01);
        EXPECT_NEAR(s[0].a.y, expected.y, 0.01);
        (d == Divide::Z ? uz : uw) = s[0].a.x;
    }
    // The corner is left of centre; the z divide puts it farther out (about 2-3%, §3.8).
    EXPECT_LT(uz, uw);
    EXPECT_GT((w / 2 - uz) / (w / 2 - uw), 1.01f);
    EXPECT_LT((w / 2 - uz) / (w / 2 - uw), 1.05f);
}

TEST(A3Task2, CameraAngleTiltsTheScene) {
    const Image level = render("task2", 164, 92, {}, 1.0);
    const Image tilted = render("task2", 164, 92, {{"camera-angle", "40"}}, 1.0);
    EXPECT_NE(level, tilted);
}

// ---- Task 3 --------------------------------------------------------------------------------

TEST(A3Task3, CubesOrbitTheirPivots) {
    // After 0.9 s (90 deg) the cube turning about +x through (7, 4.6, 0) has its centre at
    // pivot + R_x(90) (origin - pivot) = (7, 4.6, 0) + (-7, 0, -4.6) = (0, 4.6, -4.6).
    const std::vector<WireDraw> s = task3Scene(0.9);
    ASSERT_EQ(s.size(), 6u);
    const vec4 c = s[0].worldFromModel * vec4(0, 0, 0, 1);
    EXPECT_NEAR(c.x, 0.0f, 1e-4);
    EXPECT_NEAR(c.y, 4.6f, 1e-4);
    EXPECT_NEAR(c.z, -4.6f, 1e-4);
    // The -y cube about the same pivot: 90 deg about -y is -90 about +y, (x, y, z) ->
    // (-z, y, x), so (-7, -4.6, 0) -> (0, -4.6, -7) and the centre is (7, 0, -7).
    const vec4 d = s[1].worldFromModel * vec4(0, 0, 0, 1);
    EXPECT_NEAR(d.x, 7.0f, 1e-4);
    EXPECT_NEAR(d.y, 0.0f, 1e-4);
    EXPECT_NEAR(d.z, -7.0f, 1e-4);
    // Every pivot stays fixed under its cubes' transforms.
    const vec4 pivot = s[3].worldFromModel * vec4(-3, -2, 0, 1);
    EXPECT_NEAR(pivot.x, -3.0f, 1e-5);
    EXPECT_NEAR(pivot.y, -2.0f, 1e-5);
}

// ---- Task 4 --------------------------------------------------------------------------------

TEST(A3Task4, KneeAt90PutsTheShinWhereHandComputationSays) {
    // By hand, with only the knee at 90 deg: the thigh's origin is hip (0, 1.5, 0) + (0.5,
    // -1.1, 0.1) = (0.5, 0.4, 0.1). The shin's origin in thigh space is (0, -1.5, 0) + the
    // joint turn about (0, 0.7, 0): (0, 0.7, 0) + R_x(90) (0, -0.7, 0) = (0, 0.7, -0.7), so
    // (0, -0.8, -0.7); world (0.5, -0.4, -0.6). Its long axis (local y) now points along +z,
    // so its ends are at z = -0.6 -+ 0.7.
    const std::array<mat4, 4> m = task4Models({0, 0, 90, 0});
    const vec4 centre = m[2] * vec4(0, 0, 0, 1);
    const vec4 bottom = m[2] * vec4(0, -1, 0, 1);
    EXPECT_NEAR(centre.x, 0.5f, 1e-5);
    EXPECT_NEAR(centre.y, -0.4f, 1e-5);
    EXPECT_NEAR(centre.z, -0.6f, 1e-5);
    EXPECT_NEAR(bottom.y, -0.4f, 1e-5);
    EXPECT_NEAR(bottom.z, -1.3f, 1e-5);

    // In the image: the straight shin spans world y -1.8 .. -0.4 at x 0.4 .. 0.6; bent, that
    // stretch is empty (the foot swings up behind it to y -0.9 .. -0.3), and the shin's
    // end-on square around (0.5, -0.4) is drawn.
    const float w = 820, h = 461;
    const A3Camera camera = cameraOf(params(entry("task4")), A3CameraDistanceTask2);
    const auto pixel = [&](vec3 p) {
        const vec4 c = camera.clipFromCamera(w / h) * camera.cameraFromWorld() * vec4(p, 1);
        return task2CanvasFromProjected(vec2(c.x / c.z, c.y / c.z), w, h);
    };
    const vec2 a = pixel({0.4f, -1.05f, 0.1f}), b = pixel({0.6f, -1.75f, 0.1f});
    const Image straight = render("task4", 820, 461);
    const Image bent = render("task4", 820, 461, {{"knee-angle", "90"}});
    EXPECT_GT(countBlack(straight, int(a.x) - 2, int(a.y), int(b.x) + 2, int(b.y)), 50);
    EXPECT_EQ(countBlack(bent, int(a.x) - 2, int(a.y), int(b.x) + 2, int(b.y)), 0);
    // The near end of the bent shin (z = 0.1) is a square of half-size 0.1 around (0.5, -0.4).
    EXPECT_TRUE(blackNear(bent, pixel({0.4f, -0.45f, 0.1f})));
    EXPECT_TRUE(blackNear(bent, pixel({0.6f, -0.35f, 0.1f})));
}

TEST(A3Task4, SlidersAreIntegerDegreesInA3Ranges) {
    const CatalogEntry& e = entry("task4");
    EXPECT_FALSE(Params::make(e.params, {{"knee-angle", "161"}}).ok());
    EXPECT_FALSE(Params::make(e.params, {{"knee-angle", "-1"}}).ok());
    EXPECT_FALSE(Params::make(e.params, {{"hip-angle", "21"}}).ok());
    EXPECT_FALSE(Params::make(e.params, {{"ankle-angle", "-31"}}).ok());
    EXPECT_FALSE(Params::make(e.params, {{"hip-rotation", "91"}}).ok());
    EXPECT_FALSE(Params::make(e.params, {{"knee-angle", "45.5"}}).ok());
    EXPECT_TRUE(Params::make(e.params, {{"hip-angle", "-160"}, {"ankle-angle", "90"}}).ok());
    EXPECT_FALSE(e.animated);
}

// ---- Lighting ------------------------------------------------------------------------------

TEST(A3Lighting, FormulaByHand) {
    const A3Lighting l;
    // One unit in front of the light, facing it: r = 1, N.L = 1.
    const vec3 p(4, 1, 3), n(0, 0, 1);
    const vec3 diffuse = a3Shade(l, p, n, vec3(4, 1, 10), false);
    EXPECT_NEAR(diffuse.x, 0.3f + 0.7f * 20.0f, 1e-4);
    EXPECT_NEAR(diffuse.y, 0.15f + 0.35f * 20.0f, 1e-4);
    // With the eye on the same line, H = N: the lobe adds ks I.
    const vec3 both = a3Shade(l, p, n, vec3(4, 1, 10), true);
    EXPECT_NEAR(both.x - diffuse.x, 0.4f * 20.0f, 1e-4);
    // Two units away at 60 deg: kd I cos 60 / 4 on top of the unattenuated ambient.
    const vec3 q = vec3(4, 1, 4) - vec3(0, std::sqrt(3.0f), 1.0f);  // |light - q| = 2
    const vec3 tilted = a3Shade(l, q, vec3(0, 1, 0), vec3(0, 0, 100), false);
    EXPECT_NEAR(tilted.y, 0.15f + 0.35f * 20.0f * (std::sqrt(3.0f) / 2) / 4, 1e-4);
    // The light just behind the surface (L at 90.5 deg from N = +z) and the eye grazing it
    // from the other side (V at 80 deg): H = normalize(L + V) is within 6 deg of N, so the
    // bare lobe would be 0.4 * 20 * 0.996^60 ~ 6; A3 intends no highlight there, only ambient.
    const float a = radians(90.5f), b = radians(80.0f);
    const vec3 toLight(-std::sin(a), 0, std::cos(a)), toEye(std::sin(b), 0, std::cos(b));
    const vec3 s = l.lightPosition - toLight;  // r = 1
    const vec3 behind = a3Shade(l, s, vec3(0, 0, 1), s + toEye * 10.0f, true);
    EXPECT_NEAR(behind.x, 0.3f, 1e-6);
    EXPECT_NEAR(behind.z, 0.15f, 1e-6);
}

TEST(A3Lighting, WorldSpaceLambertEqualsTheEyeSpaceBuiltin) {
    // The view is rigid, so lighting in world space (A3's solutions) and in eye space (the
    // built-in Gouraud program, light moved to eye space) agree up to rounding.
    const int w = 205, h = 115;
    const Image ours = render("task6", w, h, {{"camera-angle", "25"}}, 1.7);
    Result<Framebuffer> fb = Framebuffer::create(w, h, DepthFormat::D24S8);
    ASSERT_TRUE(fb.ok());
    fb->clearColor(vec4(1.0f));
    fb->clearDepth(1.0);
    A3Camera camera;
    camera.distance = A3CameraDistanceTask6;
    camera.cameraAngleDegrees = 25;
    const std::array<mat4, 2> models = task6Models(1.7);
    const A3Lighting l;
    PipelineState state;
    state.viewport = {0, 0, w, h};
    state.depthTest = true;
    Renderer renderer;
    for (int i = 0; i < 2; ++i) {
        GouraudLambertProgram prog;
        prog.xf = Transforms::from(camera.clipFromCamera(float(w) / h),
                                   camera.cameraFromWorld() * models[size_t(i)]);
        prog.ka = l.ka;
        prog.kd = l.kd;
        prog.light.positionEye = vec3(camera.cameraFromWorld() * vec4(l.lightPosition, 1));
        prog.light.intensity = l.intensity;
        const bool sphere = i == 0;
        VertexAttribs va;
        va.vertexCount = sphere ? uint32_t(a3::SphereVertexCount) : 24u;
        va.attrib[attrib::Position].data =
            sphere ? a3::spherePositions().data() : a3::CubePositions.data();
        va.attrib[attrib::Position].size = 3;
        va.attrib[attrib::Normal].data =
            sphere ? a3::sphereNormals().data() : a3::CubeNormals.data();
        va.attrib[attrib::Normal].size = 3;
        DrawCall call;
        call.count = sphere ? uint32_t(a3::SphereTriIndexCount) : 36u;
        call.indexType = IndexType::UInt16;
        call.indices = sphere ? a3::sphereTriIndices().data() : a3::CubeIndices.data();
        ASSERT_TRUE(renderer.draw(*fb, state, prog, va, call).ok());
    }
    const Image builtin = fb->readColor();
    int maxDiff = 0, differing = 0;
    for (size_t i = 0; i < ours.rgba.size(); ++i) {
        const int d = std::abs(int(ours.rgba[i]) - int(builtin.rgba[i]));
        maxDiff = std::max(maxDiff, d);
        differing += d > 0;
    }
    EXPECT_LE(maxDiff, 1);
    EXPECT_LT(differing, int(ours.rgba.size() / 100));
}

// ---- Every task ----------------------------------------------------------------------------

TEST(A3Entries, AllSevenInOrderWithTheCanvasSize) {
    const std::vector<CatalogEntry> entries = assignmentEntries();
    ASSERT_EQ(entries.size(), 7u);
    for (size_t i = 0; i < entries.size(); ++i) {
        const CatalogEntry& e = entries[i];
        EXPECT_EQ(e.name, "task" + std::to_string(i + 1));
        EXPECT_EQ(e.section, "assignment");
        EXPECT_EQ(e.defaultWidth, 820);
        EXPECT_EQ(e.defaultHeight, 461);
        EXPECT_FALSE(e.title.empty());
        EXPECT_FALSE(e.explanation.empty());
        EXPECT_TRUE(bool(e.render));
        const bool animated = i == 1 || i == 2 || i == 4 || i == 5 || i == 6;
        EXPECT_EQ(e.animated, animated) << e.name;
        if (animated) {
            EXPECT_GT(e.animationSeconds, 0.0) << e.name;
        }
        // Every default is a valid value.
        EXPECT_TRUE(Params::make(e.params, {}).ok()) << e.name;
    }
}

TEST(A3Entries, WireAndSolidTasksDrawBlackOnWhite) {
    for (const char* name : {"task1", "task2", "task3", "task4", "task5"}) {
        const Image im = render(name, 164, 92, {}, 1.0);
        int black = 0, white = 0;
        for (int y = 0; y < im.height; ++y)
            for (int x = 0; x < im.width; ++x) {
                const uint8_t* p = im.pixel(x, y);
                black += p[0] == 0 && p[1] == 0 && p[2] == 0;
                white += p[0] == 255 && p[1] == 255 && p[2] == 255;
            }
        EXPECT_GT(black, 40) << name;
        EXPECT_EQ(black + white, im.width * im.height) << name;  // nothing but the two
        EXPECT_GT(white, im.width * im.height / 2) << name;
    }
}

TEST(A3Entries, Task5FillsWhatTask2Outlines) {
    // The pulsing cube is centred on the view axis: the middle of the image is inside its
    // outline in task 2 and inside its solid silhouette in task 5.
    const Image wire = render("task2", 164, 92, {}, 1.0);
    const Image solid = render("task5", 164, 92, {}, 1.0);
    EXPECT_EQ(countBlack(wire, 80, 44, 83, 47), 0);
    EXPECT_EQ(countBlack(solid, 80, 44, 83, 47), 16);
    EXPECT_GT(countBlack(solid, 0, 0, 163, 91), countBlack(wire, 0, 0, 163, 91));
}

/// max over pixels of r + g + b, and the number of distinct colours.
std::pair<int, size_t> brightestAndColours(const Image& im) {
    int brightest = 0;
    std::set<uint32_t> colours;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) {
            const uint8_t* p = im.pixel(x, y);
            if (p[0] == 255 && p[1] == 255 && p[2] == 255) continue;  // the background
            brightest = std::max(brightest, p[0] + p[1] + p[2]);
            colours.insert(uint32_t(p[0]) << 16 | uint32_t(p[1]) << 8 | p[2]);
        }
    return {brightest, colours.size()};
}

TEST(A3Entries, ShadedTasksHaveARangeAndTask7AHighlight) {
    for (double t : {0.0, 1.0, 2.3}) {
        const Image lambert = render("task6", 205, 115, {}, t);
        const Image phong = render("task7", 205, 115, {}, t);
        const auto [b6, n6] = brightestAndColours(lambert);
        const auto [b7, n7] = brightestAndColours(phong);
        EXPECT_GT(n6, 50u) << t;
        EXPECT_GT(n7, 50u) << t;
        // Salmon: red dominates every lit pixel; the diffuse sphere saturates red but stays
        // well below white, the highlight reaches (near) white.
        EXPECT_LT(b6, 255 + 2 * 200) << t;
        EXPECT_GT(b7, b6 + 60) << t;
        EXPECT_GE(b7, 3 * 250) << t;
    }
}

TEST(A3Entries, AnimatedTasksMoveWithTime) {
    for (const char* name : {"task2", "task3", "task5", "task6", "task7"})
        EXPECT_NE(render(name, 82, 46, {}, 0.3), render(name, 82, 46, {}, 0.8)) << name;
}

TEST(A3Entries, BadSettingsAreRejected) {
    EXPECT_FALSE(Params::make(entry("task1").params, {{"divide", "x"}}).ok());
    EXPECT_FALSE(Params::make(entry("task1").params, {{"camera-angle", "10"}}).ok());  // no camera
    EXPECT_FALSE(Params::make(entry("task2").params, {{"camera-angle", "91"}}).ok());
    EXPECT_FALSE(Params::make(entry("task2").params, {{"camera-angle", "up"}}).ok());
    EXPECT_FALSE(Params::make(entry("task3").params, {{"fov", "0"}}).ok());
    EXPECT_FALSE(Params::make(entry("task5").params, {{"divide", "z"}}).ok());  // WebGL: w only
    EXPECT_FALSE(Params::make(entry("task7").params, {{"fov", "180"}}).ok());
    EXPECT_TRUE(Params::make(entry("task3").params, {{"divide", "w"}, {"fov", "30"}}).ok());
}

}  // namespace
}  // namespace sgl::a3task
