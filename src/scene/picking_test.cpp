// SPDX-License-Identifier: MIT
// Tests of glu-style project/unproject (against glm::project / glm::unProject), the pick2d
// and pick3d click rules and the drag-on-plane helpers, on the demos' own data. Expected window
// positions come from glm, not from the code under test.
#include "scene/picking.h"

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
glm::vec3 toGlm(const vec3& v) { return {v.x, v.y, v.z}; }
glm::vec4 toGlm(const vec4& v) { return {v.x, v.y, v.z, v.w}; }
vec3 fromGlm(const glm::vec3& v) { return {v.x, v.y, v.z}; }

::testing::AssertionResult vecNear(const vec3& a, const vec3& b, float tol) {
    const float d = std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
    if (d <= tol) return ::testing::AssertionSuccess();
    std::ostringstream s;
    s.precision(9);
    s << "max diff " << d << " > " << tol << ": actual " << a << ", expected " << b;
    return ::testing::AssertionFailure() << s.str();
}

// Window position of a world point in a demo, computed by glm (the oracle).
vec3 glmWindow(const PickDemo& demo, const vec3& world) {
    return fromGlm(glm::project(toGlm(world), toGlm(demo.eyeFromWorld()), toGlm(demo.clipFromEye()),
                                toGlm(demo.viewport())));
}

// ---- project / unproject --------------------------------------------------------------------

TEST(Project, MatchesGlmProject) {
    std::mt19937 rng(2020);
    std::uniform_real_distribution<float> u(-10.0f, 10.0f);
    const vec4 viewport(10.0f, 20.0f, 640.0f, 480.0f);
    for (int trial = 0; trial < 100; ++trial) {
        const vec3 eye(u(rng), u(rng), u(rng) + 30.0f);
        const mat4 modelview = lookAt(eye, vec3(u(rng), u(rng), 0.0f), vec3(0.0f, 1.0f, 0.0f)) *
                               rotateDegrees(u(rng) * 18.0f, vec3(u(rng), u(rng), 1.0f));
        const mat4 projection = perspectiveRadians(Pi / 6.0f, 4.0f / 3.0f, 0.1f, 1000.0f);
        const vec3 p(u(rng), u(rng), u(rng));
        const vec3 win = project(p, modelview, projection, viewport);
        const vec3 expected =
            fromGlm(glm::project(toGlm(p), toGlm(modelview), toGlm(projection), toGlm(viewport)));
        EXPECT_TRUE(vecNear(win, expected, 1e-3f)) << trial;
    }
}

TEST(Project, WindowDepthIsHalfNdcPlusHalf) {
    // Eye-space points on the near and far planes (identity modelview) land at depth 0 and 1.
    const mat4 projection = perspectiveRadians(Pi / 6.0f, 1.0f, 2.0f, 50.0f);
    const vec4 viewport(0.0f, 0.0f, 100.0f, 100.0f);
    const vec3 nearWin = project(vec3(0.0f, 0.0f, -2.0f), mat4(), projection, viewport);
    const vec3 farWin = project(vec3(0.0f, 0.0f, -50.0f), mat4(), projection, viewport);
    EXPECT_NEAR(nearWin.z, 0.0f, 1e-6f);
    EXPECT_NEAR(farWin.z, 1.0f, 1e-6f);
    EXPECT_NEAR(nearWin.x, 50.0f, 1e-4f);  // the view axis hits the viewport centre
    EXPECT_NEAR(nearWin.y, 50.0f, 1e-4f);
    // An orthographic box maps z linearly: eye z = -(2 + 50) / 2 is depth 0.5.
    const vec3 mid =
        project(vec3(0.0f, 0.0f, -26.0f), mat4(), ortho(-1, 1, -1, 1, 2, 50), viewport);
    EXPECT_NEAR(mid.z, 0.5f, 1e-6f);
}

TEST(Unproject, MatchesGlmUnprojectAndRoundTrips) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const vec4 viewport(0.0f, 0.0f, 640.0f, 480.0f);
    const mat4 modelview = lookAt(vec3(20.0f, 30.0f, 30.0f), vec3(0.0f), vec3(0.0f, 1.0f, 0.0f));
    const mat4 projection = perspectiveRadians(Pi / 6.0f, 640.0f / 480.0f, 0.1f, 1000.0f);
    for (int trial = 0; trial < 100; ++trial) {
        const vec3 win(u(rng) * 640.0f, u(rng) * 480.0f, 0.9f + 0.1f * u(rng));
        const std::optional<vec3> obj = unproject(win, modelview, projection, viewport);
        ASSERT_TRUE(obj.has_value());
        // The oracle in double from the same float matrices (unproject works in double; a
        // float inversion near the far plane of a 1e4 far/near ratio is off by ~1e-4).
        const glm::dvec3 e =
            glm::unProject(glm::dvec3(toGlm(win)), glm::dmat4(toGlm(modelview)),
                           glm::dmat4(toGlm(projection)), glm::dvec4(toGlm(viewport)));
        const vec3 expected(float(e.x), float(e.y), float(e.z));
        EXPECT_TRUE(vecNear(*obj, expected, 1e-6f * (1.0f + length(expected)))) << trial;
        const vec3 back = project(*obj, modelview, projection, viewport);
        EXPECT_NEAR(back.x, win.x, 2e-2f);
        EXPECT_NEAR(back.y, win.y, 2e-2f);
        EXPECT_NEAR(back.z, win.z, 1e-4f);
    }
}

TEST(Unproject, SingularMatrixGivesNullopt) {
    const vec4 viewport(0.0f, 0.0f, 640.0f, 480.0f);
    EXPECT_FALSE(unproject(vec3(1.0f, 2.0f, 0.5f), mat4(), mat4(0.0f), viewport));
    EXPECT_FALSE(
        unproject(vec3(1.0f, 2.0f, 0.5f), scale(vec3(1.0f, 0.0f, 1.0f)), mat4(), viewport));
}

TEST(Unproject, ZeroWGivesNullopt) {
    // clipFromEye swapping z and w (its own inverse): window depth 0.5 is ndc z = 0, which
    // maps back to w = 0, a point at infinity.
    const float swapZW[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0};
    const mat4 projection = mat4::fromRows(swapZW);
    const vec4 viewport(0.0f, 0.0f, 100.0f, 100.0f);
    EXPECT_FALSE(unproject(vec3(30.0f, 40.0f, 0.5f), mat4(), projection, viewport));
    const std::optional<vec3> finite =
        unproject(vec3(30.0f, 40.0f, 1.0f), mat4(), projection, viewport);
    ASSERT_TRUE(finite.has_value());  // ndc (-0.4, -0.2, 1, 1) -> (-0.4, -0.2, 1, 1)
    EXPECT_TRUE(vecNear(*finite, vec3(-0.4f, -0.2f, 1.0f), 1e-6f));
}

// ---- the demos' data ------------------------------------------------------------------------

TEST(PickDemo, Pick2dData) {
    const PickDemo d = PickDemo::pick2d();
    EXPECT_EQ(d.kind, PickDemoKind::TwoD);
    ASSERT_EQ(d.objects.size(), 3u);
    EXPECT_EQ(d.objects[0].position, vec3(5.0f, 3.0f, 0.0f));
    EXPECT_EQ(d.objects[1].position, vec3(-10.0f, -5.0f, 0.0f));
    EXPECT_EQ(d.objects[2].position, vec3(4.0f, 10.0f, 0.0f));
    EXPECT_EQ(d.objects[0].scale, 0.5f);
    EXPECT_EQ(d.objects[1].scale, 1.2f);
    EXPECT_EQ(d.objects[2].scale, 0.9f);
    EXPECT_EQ(d.camera.eye, vec3(0.0f, 0.0f, 50.0f));
    EXPECT_EQ(d.camera.center, vec3(0.0f));
    EXPECT_EQ(d.camera.viewportWidth(), 640.0f);
    EXPECT_EQ(d.width, 640);
    EXPECT_EQ(d.height, 480);
    EXPECT_EQ(d.viewport(), vec4(0.0f, 0.0f, 640.0f, 480.0f));
    const glm::mat4 proj =
        glm::perspective(glm::pi<float>() / 6.0f, 640.0f / 480.0f, 0.1f, 1000.0f);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(d.clipFromEye()[c][r], proj[c][r], 1e-6f);
}

TEST(PickDemo, Pick3dData) {
    const PickDemo d = PickDemo::pick3d();
    EXPECT_EQ(d.kind, PickDemoKind::ThreeD);
    ASSERT_EQ(d.objects.size(), 3u);
    EXPECT_EQ(d.objects[0].position, vec3(-2.0f, 3.0f, -4.0f));
    EXPECT_EQ(d.objects[1].position, vec3(-3.0f, 2.0f, 5.0f));
    EXPECT_EQ(d.objects[2].position, vec3(4.0f, 3.0f, -7.0f));
    EXPECT_EQ(d.objects[0].scale, 2.0f);
    EXPECT_EQ(d.objects[1].scale, 4.0f);
    EXPECT_EQ(d.objects[2].scale, 6.0f);
    EXPECT_EQ(d.camera.eye, vec3(20.0f, 30.0f, 30.0f));
    EXPECT_EQ(d.zNear, 0.1f);
    EXPECT_EQ(d.zFar, 1000.0f);
    EXPECT_NEAR(d.fovyRadians, glm::radians(30.0f), 1e-7f);
}

// ---- pick2d rule ----------------------------------------------------------------------------

TEST(Pick2d, ClickOnProjectedCentrePicksIt) {
    PickDemo d = PickDemo::pick2d();
    for (std::size_t i = 0; i < d.objects.size(); ++i) {
        const vec3 w = glmWindow(d, d.objects[i].position);
        const std::optional<std::size_t> hit = d.mouseDown(w.xy());
        ASSERT_TRUE(hit.has_value()) << i;
        EXPECT_EQ(*hit, i);
        EXPECT_EQ(d.selected, hit);
        EXPECT_TRUE(d.isDragging());
        d.mouseUp();
    }
}

TEST(Pick2d, TwentyFivePixelsAwayPicksNothing) {
    PickDemo d = PickDemo::pick2d();
    const vec3 w = glmWindow(d, d.objects[0].position);
    for (const vec2 offset : {vec2(25.0f, 0.0f), vec2(0.0f, -25.0f), vec2(-15.0f, 20.0f)}) {
        EXPECT_FALSE(d.mouseDown(w.xy() + offset).has_value()) << offset;
        EXPECT_FALSE(d.selected.has_value());
        EXPECT_FALSE(d.isDragging());
        EXPECT_FALSE(d.mouseMove(w.xy()));
    }
    // The radius is strict: 19.5 px picks, 20.5 px does not.
    const std::vector<vec3> c = d.centers();
    EXPECT_EQ(pickNearestOnScreen(w.xy() + vec2(19.5f, 0.0f), c, d.eyeFromWorld(), d.clipFromEye(),
                                  d.viewport()),
              std::optional<std::size_t>(0));
    EXPECT_FALSE(pickNearestOnScreen(w.xy() + vec2(20.5f, 0.0f), c, d.eyeFromWorld(),
                                     d.clipFromEye(), d.viewport()));
}

TEST(Pick2d, PointBetweenTwoPicksTheNearer) {
    // At distance 50 with fovy 30 degrees a world unit is 240 cot(15) / 50 = 17.9 px, so a
    // square added at (6, 3) is 17.9 px right of square 0: both within 20 px of points between.
    PickDemo d = PickDemo::pick2d();
    d.objects.push_back({vec3(6.0f, 3.0f, 0.0f), 1.0f});
    const vec2 a = glmWindow(d, d.objects[0].position).xy();
    const vec2 b = glmWindow(d, d.objects[3].position).xy();
    ASSERT_LT(distance(a, b), 20.0f);
    EXPECT_EQ(d.mouseDown(mix(a, b, 1.0f / 3.0f)), std::optional<std::size_t>(0));
    EXPECT_EQ(d.mouseDown(mix(a, b, 2.0f / 3.0f)), std::optional<std::size_t>(3));
    // Off the line, still nearer to b.
    EXPECT_EQ(d.mouseDown(mix(a, b, 0.6f) + vec2(0.0f, 5.0f)), std::optional<std::size_t>(3));
}

// ---- pick3d rule ----------------------------------------------------------------------------

TEST(Pick3d, ClickOnEachCubeCentrePicksIt) {
    PickDemo d = PickDemo::pick3d();
    // Precondition: the three centres are well apart on screen.
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = i + 1; j < 3; ++j)
            ASSERT_GT(distance(glmWindow(d, d.objects[i].position).xy(),
                               glmWindow(d, d.objects[j].position).xy()),
                      40.0f);
    for (std::size_t i = 0; i < 3; ++i) {
        const std::optional<std::size_t> hit =
            d.mouseDown(glmWindow(d, d.objects[i].position).xy() + vec2(3.0f, -4.0f));
        EXPECT_EQ(hit, std::optional<std::size_t>(i));
    }
    EXPECT_FALSE(d.mouseDown(vec2(5.0f, 5.0f)).has_value());
}

TEST(Pick3d, ChoosesTheCandidateNearestToTheEye) {
    PickDemo d = PickDemo::pick3d();
    const vec3 eye = d.camera.eye;
    const vec3 dir = normalize(d.camera.center - eye);
    // Three cubes on one line of sight (same projected centre), nearest listed last.
    d.objects = {{eye + dir * 40.0f, 1.0f}, {eye + dir * 60.0f, 1.0f}, {eye + dir * 20.0f, 1.0f}};
    const vec2 mouse = glmWindow(d, d.objects[0].position).xy();
    EXPECT_EQ(d.mouseDown(mouse), std::optional<std::size_t>(2));
}

TEST(Pick3d, NearestToEyeBeatsNearestOnScreen) {
    // A near cube 10-19 px off the mouse against a far cube right under it: pick3d takes the
    // near one, pick2d's rule the far one.
    PickDemo d = PickDemo::pick3d();
    const vec3 eye = d.camera.eye;
    const vec3 dir = normalize(d.camera.center - eye);
    const vec3 right = normalize(cross(dir, vec3(0.0f, 1.0f, 0.0f)));
    const vec3 farCube = eye + dir * 50.0f;
    const vec3 nearCube = eye + dir * 20.0f + right * 0.33f;  // ~44.8 px per unit at 20
    d.objects = {{farCube, 1.0f}, {nearCube, 1.0f}};
    const vec2 mouse = glmWindow(d, farCube).xy();
    const float nearPixels = distance(mouse, glmWindow(d, nearCube).xy());
    ASSERT_GT(nearPixels, 10.0f);
    ASSERT_LT(nearPixels, 19.0f);
    const std::vector<vec3> c = d.centers();
    EXPECT_EQ(pickNearestToEye(mouse, c, eye, d.eyeFromWorld(), d.clipFromEye(), d.viewport()),
              std::optional<std::size_t>(1));
    EXPECT_EQ(pickNearestOnScreen(mouse, c, d.eyeFromWorld(), d.clipFromEye(), d.viewport()),
              std::optional<std::size_t>(0));
    EXPECT_EQ(d.mouseDown(mouse), std::optional<std::size_t>(1));
    // Move the near cube out past 20 px: only the far one is a candidate.
    d.objects[1].position = eye + dir * 20.0f + right * 0.6f;
    EXPECT_EQ(d.mouseDown(mouse), std::optional<std::size_t>(0));
}

// ---- drags ----------------------------------------------------------------------------------

TEST(Drag, UnprojectAtWindowDepthOneIsOnTheFarPlane) {
    const PickDemo d = PickDemo::pick2d();
    const std::optional<vec3> p =
        unproject(vec3(320.0f, 240.0f, 1.0f), d.eyeFromWorld(), d.clipFromEye(), d.viewport());
    ASSERT_TRUE(p.has_value());
    // On the view axis, 1000 in front of the eye. The depth is only good to ~0.1%: the float
    // projection entries (f + n) / (n - f) = -1.0002 lose ~6e-8, and eye depth at the far plane
    // divides by their difference from 1, 2e-4.
    EXPECT_EQ(p->x, 0.0f);
    EXPECT_EQ(p->y, 0.0f);
    EXPECT_NEAR(p->z, 50.0f - 1000.0f, 1.0f);
}

TEST(Drag, Pick2dDragLandsOnPlaneZ0UnderTheMouse) {
    PickDemo d = PickDemo::pick2d();
    ASSERT_EQ(d.mouseDown(glmWindow(d, d.objects[1].position).xy()), std::optional<std::size_t>(1));
    for (const vec3 target : {vec3(7.0f, -2.0f, 0.0f), vec3(-12.5f, 8.25f, 0.0f)}) {
        EXPECT_TRUE(d.mouseMove(glmWindow(d, target).xy()));
        EXPECT_TRUE(vecNear(d.objects[1].position, target, 2e-3f));
        EXPECT_NEAR(d.objects[1].position.z, 0.0f, 1e-4f);
    }
    // The other squares stay put.
    EXPECT_EQ(d.objects[0].position, vec3(5.0f, 3.0f, 0.0f));
    d.mouseUp();
    EXPECT_FALSE(d.isDragging());
    EXPECT_FALSE(d.mouseMove(vec2(10.0f, 10.0f)));
    EXPECT_EQ(d.selected, std::optional<std::size_t>(1));  // the selection survives mouseUp
}

TEST(Drag, Pick2dDragFromAnOffAxisEye) {
    // After a pan the eye is off the z axis; the drag still lands on z = 0 under the mouse.
    PickDemo d = PickDemo::pick2d();
    d.camera.eye = vec3(3.0f, -4.0f, 40.0f);
    d.camera.center = vec3(3.0f, -4.0f, 0.0f);
    const vec3 target(1.0f, 1.0f, 0.0f);
    const std::optional<vec3> p = dragOnPlaneZ0(glmWindow(d, target).xy(), d.camera.eye,
                                                d.eyeFromWorld(), d.clipFromEye(), d.viewport());
    ASSERT_TRUE(p.has_value());
    EXPECT_TRUE(vecNear(*p, target, 2e-3f));
}

TEST(Drag, Pick3dDragStaysOnTheViewPlaneThroughTheCentre) {
    PickDemo d = PickDemo::pick3d();
    const vec3 c = d.objects[1].position;
    ASSERT_EQ(d.mouseDown(glmWindow(d, c).xy()), std::optional<std::size_t>(1));
    const vec3 view = normalize(d.camera.center - d.camera.eye);
    const vec3 right = normalize(cross(view, d.camera.up));
    const vec3 up = cross(right, view);
    // Points of the plane through c with normal `view`.
    for (const vec3 target : {c + right * 3.0f + up * 2.0f, c - right * 5.0f + up * 0.5f}) {
        EXPECT_TRUE(d.mouseMove(glmWindow(d, target).xy()));
        EXPECT_TRUE(vecNear(d.objects[1].position, target, 1e-2f));
        EXPECT_NEAR(dot(d.objects[1].position - c, view), 0.0f, 1e-2f);
    }
    // The free helper gives the same point.
    const vec3 target = c + up * 4.0f;
    const std::optional<vec3> p =
        dragOnViewPlane(glmWindow(d, target).xy(), d.camera.eye, d.camera.center, c,
                        d.eyeFromWorld(), d.clipFromEye(), d.viewport());
    ASSERT_TRUE(p.has_value());
    EXPECT_TRUE(vecNear(*p, target, 1e-2f));
}

TEST(Drag, RayParallelToThePlaneGivesNullopt) {
    // Mouse at the viewport centre of the pick2d camera: the ray is -z; a plane with normal +x
    // contains that direction.
    const PickDemo d = PickDemo::pick2d();
    EXPECT_FALSE(dragOnPlane(vec2(320.0f, 240.0f), d.camera.eye, vec3(0.0f), vec3(1.0f, 0.0f, 0.0f),
                             d.eyeFromWorld(), d.clipFromEye(), d.viewport()));
    // Off centre (ray toward +x) the plane x = 2 is hit.
    const std::optional<vec3> p =
        dragOnPlane(vec2(400.0f, 300.0f), d.camera.eye, vec3(2.0f, 0.0f, 0.0f),
                    vec3(1.0f, 0.0f, 0.0f), d.eyeFromWorld(), d.clipFromEye(), d.viewport());
    ASSERT_TRUE(p.has_value());
    EXPECT_NEAR(p->x, 2.0f, 1e-4f);
    // A singular projection cannot be unprojected.
    EXPECT_FALSE(
        dragOnPlaneZ0(vec2(1.0f, 1.0f), d.camera.eye, d.eyeFromWorld(), mat4(0.0f), d.viewport()));
}

}  // namespace
}  // namespace sgl
