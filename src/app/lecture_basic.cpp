// SPDX-License-Identifier: MIT
// The lecture's first three legacygl demos: hello2d (2D camera, grid, LINE_LOOP and a QUAD
// with per-vertex colours), hello3d (3D camera, a QUAD on a grid) and displist (display-list
// caching and the stale list that "Add Triangles" without "Invalidate" shows).
#include <cmath>
#include <cstdint>

#include "app/lecture_common.h"
#include "app/lecture_demos.h"
#include "app/lecture_text.h"
#include "math/transform.h"
#include "util/string_printf.h"

namespace sgl::lecture {

namespace {

const vec4 White{1.0f, 1.0f, 1.0f, 1.0f};
const vec3 Grey{0.5f, 0.5f, 0.5f};

// ---------------------------------------------------------------------------------------
// hello2d.html

Status renderHello2d(Framebuffer& fb, const Params& params) {
    Result<OrbitCamera> camera = cameraFromParams(params, float(fb.width()));
    if (!camera) return camera.error();
    const float eyeZ = camera->eye.z;
    if (!(eyeZ > 0.0f))
        return Error("eye: z must be positive (the near/far slab is 0.9..1.1 eye z)");
    std::unique_ptr<LegacyGL> gl = makeDemoGL(fb);
    gl->clearColor(White);
    gl->clear(true, true);
    // The near/far slab follows the zoom: 0.9 and 1.1 times the eye's z.
    setProjectionAndCamera(*gl, DemoFovyRadians, eyeZ * 0.9f, eyeZ * 1.1f, *camera);
    // xy-grid, then the x (red) and y (green) axes.
    gl->color(Grey);
    gl->lineWidth(1.0f);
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
    // Closed polygon line.
    gl->color(0.8f, 0.2f, 0.7f);
    gl->begin(LegacyGL::Mode::LineLoop);
    gl->vertex(-3, 2, 0);
    gl->vertex(-2, 5, 0);
    gl->vertex(-1, 1, 0);
    gl->end();
    // A quad with a colour per vertex.
    gl->begin(LegacyGL::Mode::Quads);
    gl->color(0.9f, 0.5f, 0.2f);
    gl->vertex(3, 4, 0);
    gl->color(0.1f, 0.8f, 0.6f);
    gl->vertex(2, 7, 0);
    gl->color(0.9f, 0.1f, 0.5f);
    gl->vertex(-1, 5, 0);
    gl->color(0.9f, 0.1f, 0.5f);
    gl->vertex(1, 3, 0);
    gl->end();
    return gl->status();
}

// ---------------------------------------------------------------------------------------
// hello3d.html

Status renderHello3d(Framebuffer& fb, const Params& params) {
    Result<OrbitCamera> camera = cameraFromParams(params, float(fb.width()));
    if (!camera) return camera.error();
    std::unique_ptr<LegacyGL> gl = makeDemoGL(fb);
    gl->enable(LegacyGL::Cap::DepthTest);
    gl->clearColor(White);
    gl->clear(true, true);
    setProjectionAndCamera(*gl, DemoFovyRadians, 0.1f, 1000.0f, *camera);
    gl->color(Grey);
    drawGeometry(*gl, drawutil::zxGrid(50));
    // mat4.rotateY_ip(modelview, 1.1): the quad turned 1.1 rad about y.
    modelview(*gl) = modelview(*gl) * rotateRadians(1.1f, vec3(0, 1, 0));
    gl->color(DemoBlue);
    gl->begin(LegacyGL::Mode::Quads);
    gl->vertex(1, 0, 0);
    gl->vertex(0.5f, 1, 0);
    gl->vertex(0, 1, 0.5f);
    gl->vertex(0, 0, 1);
    gl->end();
    return gl->status();
}

// ---------------------------------------------------------------------------------------
// displist.html

/// SplitMix64: a small seeded generator, so that the "random" soup is the same everywhere.
struct Random {
    uint64_t state;
    double next() {  // [0, 1)
        uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        z ^= z >> 31;
        return double(z >> 11) * 0x1.0p-53;
    }
    /// gl-matrix vec3.random(out, s): a uniform random point ON the sphere of radius s.
    vec3 onSphere(float s) {
        const double a = next() * 2.0 * PiD;
        const double z = next() * 2.0 - 1.0;
        const double r = std::sqrt(1.0 - z * z) * s;
        return vec3(float(std::cos(a) * r), float(std::sin(a) * r), float(z * s));
    }
};

/// "Add Triangles": 2 (count + 10) triangles, each with its corners on a unit sphere about a
/// random point of the radius-20 sphere.
void addTriangles(std::vector<vec3>& corners, Random& rng) {
    const int n = 2 * (int(corners.size() / 3) + 10);
    for (int i = 0; i < n; ++i) {
        const vec3 offset = rng.onSphere(20.0f);
        for (int j = 0; j < 3; ++j) corners.push_back(rng.onSphere(1.0f) + offset);
    }
}

Status renderDisplist(Framebuffer& fb, const Params& params) {
    Result<OrbitCamera> camera = cameraFromParams(params, float(fb.width()));
    if (!camera) return camera.error();
    const bool useList = params.getBool("use-list");
    const int additions = params.getInt("added");
    const bool invalidated = params.getBool("invalidated");
    Random rng{uint64_t(params.getInt("seed"))};

    std::unique_ptr<LegacyGL> gl = makeDemoGL(fb);
    gl->enable(LegacyGL::Cap::DepthTest);
    gl->clearColor(White);
    DisplistWrapper displist = gl->displistWrapper("displist");
    std::vector<vec3> corners;  // 3 per triangle; faces index them in order
    addTriangles(corners, rng);

    auto draw = [&] {
        gl->clear(true, true);
        setProjectionAndCamera(*gl, DemoFovyRadians, 0.1f, 1000.0f, *camera);
        gl->color(Grey);
        drawGeometry(*gl, drawutil::zxGrid(50));
        modelview(*gl) = modelview(*gl) * rotateRadians(1.1f, vec3(0, 1, 0));
        auto drawFunc = [&] {
            std::vector<uint32_t> faces(corners.size());
            for (uint32_t i = 0; i < faces.size(); ++i) faces[i] = i;
            gl->color(DemoBlue);
            drawGeometry(*gl, drawutil::triMesh(drawutil::DrawMode::Fill, corners, faces));
            gl->color(0, 0, 0);
            drawGeometry(*gl, drawutil::triMesh(drawutil::DrawMode::Line, corners, faces));
        };
        if (useList)
            displist.draw(drawFunc);
        else
            drawFunc();
    };
    // The page's history: the first draw on load, one per "Add Triangles", then one after
    // "Invalidate Display List" if it was pressed.
    draw();
    for (int i = 0; i < additions; ++i) {
        addTriangles(corners, rng);
        draw();
    }
    if (invalidated) {
        displist.invalidate();
        draw();
    }
    if (Status s = gl->status(); !s) return s;

    // What the image shows, since the stale list looks like any other soup.
    const int meshTriangles = int(corners.size() / 3);
    // The list holds 3 fill vertices and 3 edges (6 line vertices) per triangle.
    const int listTriangles = int(gl->listSize("displist").second / 9);
    std::string text = stringPrintf("MESH: %d TRIANGLES\n", meshTriangles);
    if (!useList)
        text += "DISPLAY LIST: OFF (DRAWN DIRECTLY)";
    else
        text += stringPrintf("DISPLAY LIST: %d TRIANGLES%s", listTriangles,
                             listTriangles != meshTriangles ? " - STALE" : "");
    const int s = textScaleFor(fb.height());
    const vec3 paper(1.0f);
    drawText(fb, 4 * s, 4 * s, text, vec3(0.0f), s, &paper);
    return Ok{};
}

}  // namespace

int displistTriangleCount(int additions) {
    int n = 20;
    for (int i = 0; i < additions; ++i) n += 2 * (n + 10);
    return n;
}

CatalogEntry hello2dEntry() {
    CatalogEntry e =
        lectureEntry("hello2d", "legacygl: Hello World 2D",
                     "A 2D view through a perspective camera at z = 50 with a near/far slab "
                     "that follows the zoom: grid, red x and green y axes, a LINE_LOOP and a "
                     "QUAD (two triangles) with a colour per vertex.");
    addCameraParams(e.params, vec3(0, 0, 50), vec3(0, 0, 0), vec3(0, 1, 0));
    e.render = renderHello2d;
    return e;
}

CatalogEntry hello3dEntry() {
    CatalogEntry e =
        lectureEntry("hello3d", "legacygl: Hello World 3D",
                     "The 3D camera of the demos (eye (40, 20, 30), 30 degree field of view, "
                     "depth test on): a grid on the zx plane and one QUAD turned 1.1 rad about y.");
    addCameraParams(e.params, vec3(40, 20, 30), vec3(0, 0, 0), vec3(0, 1, 0));
    e.render = renderHello3d;
    return e;
}

CatalogEntry displistEntry() {
    CatalogEntry e = lectureEntry(
        "displist", "legacygl: display lists",
        "A soup of random triangles drawn through a display list: after 'Add "
        "Triangles' the cached list still shows the old soup until it is invalidated.");
    e.params.push_back(boolParam("use-list", "draw through the display list (the checkbox)", true));
    e.params.push_back(intParam("added",
                                "times 'Add Triangles' was pressed after the first "
                                "draw (each adds 2 (count + 10) triangles)",
                                0, 0, 5));
    e.params.push_back(boolParam("invalidated",
                                 "'Invalidate Display List' pressed after the "
                                 "additions",
                                 false));
    e.params.push_back(intParam("seed", "seed of the random triangles", 1, 0, 1000000));
    addCameraParams(e.params, vec3(40, 20, 30), vec3(0, 0, 0), vec3(0, 1, 0));
    e.render = renderDisplist;
    return e;
}

}  // namespace sgl::lecture
