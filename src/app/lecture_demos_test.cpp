// SPDX-License-Identifier: MIT
// Tests of the lecture demos through the catalog: picking in pick2d / pick3d (the 20 px rule
// on projected centres, nearest to the eye among overlapping cubes), z-buffer's depth view
// against the demo's formula at a ray-cast depth, the display list's stale image, the
// meshviewer on a small OBJ written here (V/E/F, boundary edges red), the painter's
// algorithm against the Z-buffer, and bad parameters.
#include "app/lecture_demos.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "app/catalog.h"
#include "math/transform.h"
#include "scene/picking.h"

namespace sgl {
namespace {

using Sets = std::vector<std::pair<std::string, std::string>>;

const CatalogEntry& entry(std::string_view name) {
    const CatalogEntry* e = findEntry(name);
    CHECK(e != nullptr);
    return *e;
}

Params params(const CatalogEntry& e, const Sets& sets = {}) {
    Result<Params> p = Params::make(e.params, sets, e.stillTime);
    if (!p) ADD_FAILURE() << p.error().toString();
    return p.ok() ? *p : *Params::make(e.params, {});
}

Image render(std::string_view name, int w, int h, const Sets& sets = {}) {
    const CatalogEntry& e = entry(name);
    Result<Image> img = renderEntry(e, w, h, params(e, sets));
    if (!img) {
        ADD_FAILURE() << name << ": " << img.error().toString();
        return Image(w, h);
    }
    return *img;
}

PickResult pick(std::string_view name, vec2 at, const Sets& sets = {}, int w = 640, int h = 480) {
    const CatalogEntry& e = entry(name);
    EXPECT_TRUE(bool(e.pick));
    Result<PickResult> r = e.pick(w, h, at, params(e, sets));
    if (!r) {
        ADD_FAILURE() << r.error().toString();
        return {};
    }
    return *r;
}

/// Window position of world point p with the pick demos' projection (fov pi/6, 0.1..1000).
vec2 projected(const vec3& p, const vec3& eye, int w = 640, int h = 480) {
    const mat4 view = lookAt(eye, vec3(0.0f), vec3(0, 1, 0));
    const mat4 proj = perspectiveRadians(Pi / 6.0f, float(w) / float(h), 0.1f, 1000.0f);
    return project(p, view, proj, vec4(0, 0, float(w), float(h))).xy();
}

bool isRgb(const Image& img, int x, int yFromTop, int r, int g, int b) {
    const uint8_t* p = img.pixel(x, yFromTop);
    return p[0] == r && p[1] == g && p[2] == b;
}

int countRgb(const Image& img, int r, int g, int b) {
    int n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) n += isRgb(img, x, y, r, g, b);
    return n;
}

// ---------------------------------------------------------------------------------------
// pick2d / pick3d

TEST(LecturePick2d, ClickOnAProjectedCentreSelectsThatSquare) {
    const vec3 eye(0, 0, 50);
    const vec3 centres[3] = {{5, 3, 0}, {-10, -5, 0}, {4, 10, 0}};
    for (int i = 0; i < 3; ++i) {
        const vec2 c = projected(centres[i], eye);
        const PickResult r = pick("pick2d", c);
        EXPECT_EQ(r.index, i) << r.label;
        // 19 px away still picks it, 25 px away nothing (the squares are far apart).
        EXPECT_EQ(pick("pick2d", c + vec2(0.0f, 19.0f)).index, i);
        const PickResult none = pick("pick2d", c + vec2(25.0f, 0.0f));
        EXPECT_EQ(none.index, -1) << none.label;
        EXPECT_EQ(none.label, "nothing");
    }
    EXPECT_EQ(pick("pick2d", projected(centres[2], eye)).label, "square 2 at (4, 10)");
}

TEST(LecturePick2d, SelectionIsDrawnRedAndDragMovesItOnZ0) {
    const vec3 eye(0, 0, 50);
    const vec2 c = projected(vec3(-10, -5, 0), eye);
    // Click on square 1: its centre pixel turns red.
    Image img = render("pick2d", 640, 480, {{"click", std::to_string(c.x) + "," + std::to_string(c.y)}});
    EXPECT_TRUE(isRgb(img, int(c.x), 480 - 1 - int(c.y), 255, 0, 0));
    // Drag it to the window centre: it lands at the origin of z = 0, where a later click finds it.
    const Sets drag = {{"selected", "1"}, {"drag-to", "320,240"}};
    img = render("pick2d", 640, 480, drag);
    EXPECT_TRUE(isRgb(img, 325, 480 - 1 - 235, 255, 0, 0));
    EXPECT_TRUE(isRgb(img, int(c.x), 480 - 1 - int(c.y), 255, 255, 255) ||
                isRgb(img, int(c.x), 480 - 1 - int(c.y), 128, 128, 128));
    const PickResult r = pick("pick2d", vec2(320, 240), drag);
    EXPECT_EQ(r.index, 1);
    EXPECT_EQ(r.label, "square 1 at (0, 0)");
}

TEST(LecturePick3d, OverlappingCubesPickTheOneNearestTheEye) {
    // "Add Object" puts cube 3 at the origin. Looking at the origin along the line through
    // cube 0 (-2, 3, -4), both centres project to the window centre.
    const vec3 c0(-2, 3, -4);
    const vec3 eyeBehindOrigin = c0 * -5.0f;  // the origin cube is nearer
    const vec3 eyeBehindCube0 = c0 * 5.0f;    // cube 0 is nearer
    auto eyeSet = [](const vec3& e) {
        return std::to_string(e.x) + "," + std::to_string(e.y) + "," + std::to_string(e.z);
    };
    PickResult r = pick("pick3d", vec2(320, 240), {{"added", "1"}, {"eye", eyeSet(eyeBehindOrigin)}});
    EXPECT_EQ(r.index, 3) << r.label;
    r = pick("pick3d", vec2(320, 240), {{"added", "1"}, {"eye", eyeSet(eyeBehindCube0)}});
    EXPECT_EQ(r.index, 0) << r.label;
    // Default view: each cube's own centre picks it; 25 px beside the small cube 0 nothing.
    const vec3 eye(20, 30, 30);
    const vec3 centres[3] = {{-2, 3, -4}, {-3, 2, 5}, {4, 3, -7}};
    for (int i = 0; i < 3; ++i) EXPECT_EQ(pick("pick3d", projected(centres[i], eye)).index, i);
    EXPECT_EQ(pick("pick3d", projected(centres[0], eye) + vec2(0.0f, 25.0f)).index, -1);
}

TEST(LecturePick3d, SelectedCubeIsRed) {
    const vec2 c = projected(vec3(-3, 2, 5), vec3(20, 30, 30));
    const Image plain = render("pick3d", 640, 480);
    const Image selected = render("pick3d", 640, 480, {{"selected", "1"}});
    const int x = int(c.x), y = 480 - 1 - int(c.y);
    EXPECT_TRUE(isRgb(plain, x, y, 0, 178, 255));  // 0.7 * 255 = 178.5 rounds to even
    EXPECT_TRUE(isRgb(selected, x, y, 255, 0, 0));
    EXPECT_EQ(countRgb(plain, 255, 0, 0), 0);
}

TEST(LecturePick, BadParametersAreErrors) {
    const CatalogEntry& e = entry("pick2d");
    EXPECT_FALSE(e.pick(640, 480, vec2(1, 1), params(e, {{"selected", "3"}})).ok());
    EXPECT_FALSE(e.pick(640, 480, vec2(1, 1), params(e, {{"click", "1,x"}})).ok());
    EXPECT_FALSE(e.pick(640, 480, vec2(1, 1), params(e, {{"eye", "1,2"}})).ok());
}

// ---------------------------------------------------------------------------------------
// z-buffer

TEST(LectureZBuffer, DemoFormula) {
    // White-ish near, exactly black at the far plane; not linear in between.
    EXPECT_FLOAT_EQ(lecture::zBufferDemoGrey(1.0f, 1.0f, 1000.0f), 0.0f);
    EXPECT_NEAR(lecture::zBufferDemoGrey(0.0f, 1.0f, 1000.0f), 1.0f - 2.0f / 1001.0f, 1e-6f);
    EXPECT_NEAR(lecture::zBufferDemoGrey(0.5f, 1.0f, 1000.0f), 1.0f - 2.0f / 501.5f, 1e-6f);
}

TEST(LectureZBuffer, DepthViewPixelsFollowTheDemoFormula) {
    const int w = 320, h = 240;
    const float n = 1.0f, f = 1000.0f;
    const Image img = render("z-buffer", w, h, {{"show-zbuffer", "true"}});
    const vec3 eye(40, 20, 30);
    const mat4 view = lookAt(eye, vec3(0.0f), vec3(0, 1, 0));
    const mat4 proj = perspectiveRadians(Pi / 6.0f, float(w) / float(h), n, f);
    const vec4 viewport(0, 0, float(w), float(h));
    int checked = 0;
    // Pixels low in the image see the ground (y = 0) in front of the cube.
    for (const ivec2 px : {ivec2(20, 10), ivec2(160, 5), ivec2(300, 30), ivec2(60, 60)}) {
        // Cast the ray through the pixel centre and meet the ground plane.
        const vec2 win(float(px.x) + 0.5f, float(px.y) + 0.5f);
        const std::optional<vec3> p = dragOnPlane(win, eye, vec3(0.0f), vec3(0, 1, 0), view, proj, viewport);
        ASSERT_TRUE(p.has_value());
        ASSERT_LT(std::abs(p->x), 50.0f);
        ASSERT_LT(std::abs(p->z), 50.0f);
        const float windowDepth = project(*p, view, proj, viewport).z;
        const float grey = lecture::zBufferDemoGrey(windowDepth, n, f);
        const uint8_t* got = img.pixel(px.x, h - 1 - px.y);
        EXPECT_NEAR(float(got[0]), grey * 255.0f, 1.0f) << px.x << "," << px.y;
        EXPECT_EQ(got[0], got[1]);
        ++checked;
    }
    EXPECT_EQ(checked, 4);
    // The sky is the black clear colour.
    EXPECT_TRUE(isRgb(img, w / 2, 0, 0, 0, 0));
}

TEST(LectureZBuffer, PolygonOffsetKeepsTheGridOverTheGround) {
    // Dark grid pixels (0.2 grey = 51) on the ground survive only with the offset.
    const Image with = render("z-buffer", 320, 240);
    const Image without = render("z-buffer", 320, 240, {{"polygon-offset", "false"}});
    EXPECT_GT(countRgb(with, 51, 51, 51), countRgb(without, 51, 51, 51));
}

TEST(LectureZBuffer, BadNearFarAreErrors) {
    const CatalogEntry& e = entry("z-buffer");
    EXPECT_FALSE(renderEntry(e, 32, 24, params(e, {{"znear", "10"}, {"zfar", "5"}})).ok());
    const CatalogEntry& d = entry("depth-range");
    EXPECT_FALSE(renderEntry(d, 32, 24, params(d, {{"znear", "10"}, {"zfar", "10"}})).ok());
}

// ---------------------------------------------------------------------------------------
// displist

/// Whether two images agree below the first `skipRows` rows (the text overlay).
int differingPixelsBelow(const Image& a, const Image& b, int skipRows) {
    int n = 0;
    for (int y = skipRows; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            n += !std::equal(a.pixel(x, y), a.pixel(x, y) + 3, b.pixel(x, y));
    return n;
}

TEST(LectureDisplist, StaleListUntilInvalidated) {
    EXPECT_EQ(lecture::displistTriangleCount(0), 20);
    EXPECT_EQ(lecture::displistTriangleCount(1), 80);
    EXPECT_EQ(lecture::displistTriangleCount(2), 260);
    const int w = 320, h = 240, text = 24;
    const Image first = render("displist", w, h);
    const Image stale = render("displist", w, h, {{"added", "1"}, {"invalidated", "false"}});
    const Image fresh = render("displist", w, h, {{"added", "1"}, {"invalidated", "true"}});
    const Image direct = render("displist", w, h, {{"added", "1"}, {"use-list", "false"}});
    // The stale list still shows the first 20 triangles; invalidating (or drawing without
    // the list) shows all 80.
    EXPECT_EQ(differingPixelsBelow(stale, first, text), 0);
    EXPECT_GT(differingPixelsBelow(stale, fresh, text), 100);
    EXPECT_EQ(differingPixelsBelow(fresh, direct, text), 0);
}

// ---------------------------------------------------------------------------------------
// meshviewer

/// A tetrahedron with its bottom face missing: 4 vertices, 3 faces, 6 edges, 3 on the
/// boundary; plus an OBJ quirk or two (a comment, vn lines, i//k corners).
std::string writeOpenTetrahedron() {
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() / "softgl_lecture_test_open_tet.obj";
    std::ofstream out(path);
    out << "# open tetrahedron\n"
           "v 0 0 0\nv 1 0 0\nv 0 0 -1\nv 0.3 1 -0.3\n"
           "vn 0 1 0\n"
           "f 1//1 2//1 4//1\nf 2 3 4\nf 3 1 4\n";
    return path.string();
}

TEST(LectureMeshViewer, CountsAndBoundaryOfASmallObj) {
    const std::string path = writeOpenTetrahedron();
    Result<lecture::MeshViewerModel> m = lecture::loadMeshViewerModel(path);
    ASSERT_TRUE(m.ok()) << m.error().toString();
    EXPECT_EQ(m->mesh.numVertices(), 4);
    EXPECT_EQ(m->mesh.numFaces(), 3);
    EXPECT_EQ(m->mesh.numEdges(), 6);
    EXPECT_EQ(m->mesh.boundaryEdges().size(), 3u);
    EXPECT_TRUE(m->note.empty());

    for (const char* normals : {"vertex", "face", "auto"}) {
        // From below, into the open bottom (level with it, its edges hide behind the box).
        const Image img = render("meshviewer", 160, 120,
                                 {{"mesh", path}, {"normals", normals}, {"show-normals", "true"},
                                  {"pitch", "-35"}});
        EXPECT_GT(countRgb(img, 255, 0, 0), 10) << normals;  // boundary edges
        EXPECT_GT(countRgb(img, 0, 51, 128), 10) << normals;  // interior edges
        EXPECT_GT(countRgb(img, 128, 128, 128), 10) << normals;  // bounding box
    }
    // Flat shading shows the flat colour; the matcap does not.
    const Image flat = render("meshviewer", 160, 120, {{"mesh", path}, {"flat", "true"}, {"edges", "false"}});
    const Image metal = render("meshviewer", 160, 120, {{"mesh", path}, {"edges", "false"}});
    EXPECT_GT(countRgb(flat, 0, 178, 255), 100);
    EXPECT_EQ(countRgb(metal, 0, 178, 255), 0);
    std::filesystem::remove(path);
}

TEST(LectureMeshViewer, BuiltinTorusAndErrors) {
    Result<lecture::MeshViewerModel> t = lecture::loadMeshViewerModel("builtin:torus");
    ASSERT_TRUE(t.ok());
    EXPECT_EQ(t->mesh.numVertices(), 512);
    EXPECT_EQ(t->mesh.numFaces(), 1024);
    EXPECT_EQ(t->mesh.numEdges(), 1536);
    EXPECT_EQ(t->mesh.eulerCharacteristic(), 0);
    EXPECT_TRUE(t->mesh.boundaryEdges().empty());

    Result<lecture::MeshViewerModel> missing = lecture::loadMeshViewerModel("no/such/mesh.obj");
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().toString().find("no/such/mesh.obj"), std::string::npos);
    const CatalogEntry& e = entry("meshviewer");
    EXPECT_FALSE(renderEntry(e, 32, 24, params(e, {{"mesh", "no/such/mesh.off"}})).ok());
    EXPECT_FALSE(renderEntry(e, 32, 24, params(e, {{"matcap", "no/such/matcap.png"}})).ok());
}

// ---------------------------------------------------------------------------------------
// painter

/// Pixels that differ between the left and the right half, below the labels of each row.
int leftRightDifferences(const Image& img, int rows, int labelRows) {
    int n = 0;
    const int half = img.width / 2, rowHeight = img.height / rows;
    for (int y = 0; y < img.height; ++y) {
        if (y % rowHeight < labelRows) continue;
        for (int x = 1; x < half; ++x)
            n += !std::equal(img.pixel(x, y), img.pixel(x, y) + 3, img.pixel(x + half, y));
    }
    return n;
}

TEST(LecturePainter, FailingCasesDifferFromTheZBuffer) {
    const int w = 320, h = 240, labels = 22;
    EXPECT_GT(leftRightDifferences(render("painter", w, h, {{"case", "cyclic"}}), 1, labels), 30);
    EXPECT_GT(leftRightDifferences(render("painter", w, h, {{"case", "intersecting"}}), 1, labels), 100);
    // Separate objects: sorting gets them right, the two halves agree.
    EXPECT_EQ(leftRightDifferences(render("painter", w, h, {{"case", "separate"}}), 1, labels), 0);
}

// ---------------------------------------------------------------------------------------
// Every entry

TEST(LectureEntries, AllRenderAtSmallAndDefaultSizes) {
    int lectures = 0;
    for (const CatalogEntry& e : catalog()) {
        if (e.section != "lecture") continue;
        ++lectures;
        EXPECT_EQ(e.defaultWidth, 640) << e.name;
        EXPECT_EQ(e.defaultHeight, 480) << e.name;
        // The meshviewer's default bunny may not be fetched; its fallback is tested above.
        const Sets sets = e.name == "meshviewer" ? Sets{{"mesh", "builtin:torus"}} : Sets{};
        for (const ivec2 size : {ivec2(96, 72), ivec2(17, 9)}) {
            Result<Image> img = renderEntry(e, size.x, size.y, params(e, sets));
            EXPECT_TRUE(img.ok()) << e.name << ": " << (img.ok() ? "" : img.error().toString());
        }
    }
    EXPECT_EQ(lectures, 13);
}

TEST(LectureEntries, CameraTextParametersAreValidated) {
    const CatalogEntry& e = entry("hello3d");
    for (const char* bad : {"1,2", "a,b,c", "1,2,3,4", "", "1,,2"}) {
        Result<Image> img = renderEntry(e, 16, 12, params(e, {{"eye", bad}}));
        EXPECT_FALSE(img.ok()) << bad;
        if (!img.ok()) {
            EXPECT_NE(img.error().message.find("eye"), std::string::npos);
        }
    }
    EXPECT_FALSE(renderEntry(e, 16, 12, params(e, {{"eye", "0,0,0"}})).ok());  // eye == center
    EXPECT_FALSE(renderEntry(e, 16, 12, params(e, {{"up", "40,20,30"}})).ok());  // up parallel
    EXPECT_TRUE(renderEntry(e, 16, 12, params(e, {{"eye", " 10 , 5,2 "}})).ok());
}

}  // namespace
}  // namespace sgl
