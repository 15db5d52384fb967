// SPDX-License-Identifier: MIT
// The lecture's hidden-surface demos: z-buffer.html (depth view with the demo's formula,
// polygon offset, near/far), the 2015 z-fighting.html (a plane on the cube's top face) and
// depth-range.html (near/far and depth bits), the lecture slide's 0.0001/1000 vs 50/100
// comparison, and the painter's algorithm against the Z-buffer, with cases where it fails.
#include <algorithm>
#include <cmath>

#include "app/lecture_common.h"
#include "app/lecture_demos.h"
#include "app/lecture_text.h"
#include "math/transform.h"
#include "util/string_printf.h"

namespace sgl::lecture {

namespace {

const vec4 White{1.0f, 1.0f, 1.0f, 1.0f};
const vec4 Black{0.0f, 0.0f, 0.0f, 1.0f};
const vec3 Orange{1.0f, 0.7f, 0.0f};

/// Sets pixel (x, y) (window coordinates) to black if it is inside fb.
void blacken(Framebuffer& fb, int x, int y) {
    if (x < 0 || y < 0 || x >= fb.width() || y >= fb.height()) return;
    uint8_t* p = fb.color(x, y);
    p[0] = p[1] = p[2] = 0;
}

Status checkNearFar(float zNear, float zFar) {
    if (!(zNear > 0.0f)) return Error(stringPrintf("znear=%g: must be positive", double(zNear)));
    if (!(zFar > zNear))
        return Error(
            stringPrintf("zfar=%g: must be greater than znear=%g", double(zFar), double(zNear)));
    return Ok{};
}

// ---------------------------------------------------------------------------------------
// z-buffer.html

/// z-buffer.html's shader: the colour shader plus, when u_show_zbuffer > 0, the grey of
/// zBufferDemoGrey computed from the interpolated clip position (v_fragCoord = gl_Position).
class ZBufferShader final : public LegacyShader {
  public:
    void bind(const UniformBlock& u, const AttributeSlots& slots) override {
        clipFromObject_ = u.get("projection", mat4()) * u.get("modelview", mat4());
        zNear_ = u.get("znear", 0.0f);
        zFar_ = u.get("zfar", 0.0f);
        showZBuffer_ = u.get("show_zbuffer", 0) > 0;
        colorSlot_ = slots.find("color");
    }
    VaryingLayout layout() const override {
        VaryingLayout l;
        l.count = 5;  // colour, clip z, clip w
        return l;
    }
    void vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const override {
        vec4 p = in.attrib[0].fetch(index);
        p.w = 1.0f;
        out.gl_Position = clipFromObject_ * p;
        out.gl_PointSize = 5.0f;
        const vec4 c =
            colorSlot_ >= 0 ? in.attrib[size_t(colorSlot_)].fetch(index) : vec4(0, 0, 0, 1);
        out.varyings[0] = c.x;
        out.varyings[1] = c.y;
        out.varyings[2] = c.z;
        out.varyings[3] = out.gl_Position.z;
        out.varyings[4] = out.gl_Position.w;
    }
    void fragment(FragmentQuad& quad) const override {
        for (int i = 0; i < 4; ++i) {
            if (showZBuffer_) {
                const float nz = (quad.varying(3, i) / quad.varying(4, i) + 1.0f) / 2.0f;
                const float c = zBufferDemoGrey(nz, zNear_, zFar_);
                quad.gl_FragColor[i] = vec4(c, c, c, 1.0f);
            } else {
                quad.gl_FragColor[i] = vec4(quad.varying3(0, i), 1.0f);
            }
        }
    }

  private:
    mat4 clipFromObject_;
    float zNear_ = 0.0f, zFar_ = 0.0f;
    bool showZBuffer_ = false;
    int colorSlot_ = -1;
};

Status renderZBuffer(Framebuffer& fb, const Params& params) {
    Result<OrbitCamera> camera = cameraFromParams(params, float(fb.width()));
    if (!camera) return camera.error();
    const float zNear = float(params.getFloat("znear")), zFar = float(params.getFloat("zfar"));
    if (Status s = checkNearFar(zNear, zFar); !s) return s;
    const bool showZ = params.getBool("show-zbuffer");

    std::unique_ptr<LegacyGL> gl = makeDemoGL(fb, std::make_unique<ZBufferShader>());
    gl->addUniform("znear", UniformType::Float).as<float>() = zNear;
    gl->addUniform("zfar", UniformType::Float).as<float>() = zFar;
    gl->addUniform("show_zbuffer", UniformType::Int).as<int>() = showZ ? 1 : 0;
    gl->enable(LegacyGL::Cap::DepthTest);
    gl->polygonOffset(1.0f, 1.0f);
    gl->setEnabled(LegacyGL::Cap::PolygonOffsetFill, params.getBool("polygon-offset"));
    gl->clearColor(showZ ? Black : White);
    gl->clear(true, true);
    setProjectionAndCamera(*gl, DemoFovyRadians, zNear, zFar, *camera);
    // The grey ground quad and, exactly on it, the dark grid.
    gl->color(0.5f, 0.5f, 0.5f);
    gl->begin(LegacyGL::Mode::Quads);
    gl->vertex(-50, 0, -50);
    gl->vertex(50, 0, -50);
    gl->vertex(50, 0, 50);
    gl->vertex(-50, 0, 50);
    gl->end();
    gl->color(0.2f, 0.2f, 0.2f);
    drawGeometry(*gl, drawutil::zxGrid(50));
    // The cube, filled and outlined.
    modelview(*gl) = modelview(*gl) * translate(vec3(1, 5, 2));
    gl->color(DemoBlue);
    drawGeometry(*gl, drawutil::cube(drawutil::DrawMode::Fill, 10));
    gl->color(0, 0, 0);
    drawGeometry(*gl, drawutil::cube(drawutil::DrawMode::Line, 10));
    return gl->status();
}

// ---------------------------------------------------------------------------------------
// z-fighting.html and depth-range.html (2015): eye (200, 50, 100), 30 degrees, 0.1..1000.

const vec3 Eye2015{200, 50, 100};

Result<DepthFormat> depthFormatParam(const Params& params) {
    const std::string& bits = params.getText("depth-bits");
    if (bits == "16") return DepthFormat::D16;
    if (bits == "24") return DepthFormat::D24S8;
    if (bits == "32") return DepthFormat::D32F;
    return Error("depth-bits=" + bits + ": expected 16, 24 or 32");
}

/// The 2015 pages draw into a buffer of the chosen depth-bits (copied to the target at the
/// end), with the depth test on and glPolygonOffset(1, 1) set (enabled per draw).
struct DepthDemo {
    DepthFormat format;
    std::unique_ptr<Framebuffer> work;  // heap: `gl` keeps a reference to it
    std::unique_ptr<LegacyGL> gl;
};
Result<DepthDemo> beginDepthDemo(const Framebuffer& fb, const Params& params) {
    Result<DepthFormat> format = depthFormatParam(params);
    if (!format) return format.error();
    Result<Framebuffer> work = Framebuffer::create(fb.width(), fb.height(), *format);
    if (!work) return work.error();
    DepthDemo d{*format, std::make_unique<Framebuffer>(std::move(work).value()), nullptr};
    d.gl = makeDemoGL(*d.work);
    d.gl->enable(LegacyGL::Cap::DepthTest);
    d.gl->polygonOffset(1.0f, 1.0f);
    return d;
}

Status renderZFighting(Framebuffer& fb, const Params& params) {
    Result<OrbitCamera> camera = cameraFromParams(params, float(fb.width()));
    if (!camera) return camera.error();
    const float planeY = float(params.getFloat("plane-y"));
    const bool offset = params.getBool("polygon-offset");
    Result<DepthDemo> demo = beginDepthDemo(fb, params);
    if (!demo) return demo.error();
    LegacyGL* gl = demo->gl.get();
    gl->clearColor(White);
    gl->clear(true, true);
    setProjectionAndCamera(*gl, DemoFovyRadians, 0.1f, 1000.0f, *camera);
    gl->color(0.2f, 0.2f, 0.2f);
    drawGeometry(*gl, drawutil::zxGrid(50));
    // The orange plane; at y = 10.1 it lies exactly on the cube's top face (5.1 + 10 / 2).
    const vec3 plane[4] = {{-4, planeY, -5}, {4, planeY, -5}, {4, planeY, 5}, {-4, planeY, 5}};
    const uint32_t quad[4] = {0, 1, 2, 3};
    auto fillThenLine = [&](const drawutil::DrawGeometry& fill, const drawutil::DrawGeometry& line,
                            const vec3& color) {
        if (offset) {
            fillAndLine(*gl, fill, line, color, vec3(0.0f));
        } else {
            gl->color(color);
            drawGeometry(*gl, fill);
            gl->color(0, 0, 0);
            drawGeometry(*gl, line);
        }
    };
    fillThenLine(drawutil::quadMesh(drawutil::DrawMode::Fill, plane, quad),
                 drawutil::quadMesh(drawutil::DrawMode::Line, plane, quad), Orange);
    modelview(*gl) = modelview(*gl) * translate(vec3(5.5f, 5.1f, 4.5f));
    fillThenLine(drawutil::cube(drawutil::DrawMode::Fill, 10),
                 drawutil::cube(drawutil::DrawMode::Line, 10), DemoBlue);
    if (Status s = gl->status(); !s) return s;
    copyColor(*demo->work, fb);
    return Ok{};
}

/// depth-range.html's scene: the dark grid and the outlined cube (fill offset when `offset`).
void drawDepthRangeScene(LegacyGL& gl, const OrbitCamera& camera, float zNear, float zFar,
                         bool offset) {
    setProjectionAndCamera(gl, DemoFovyRadians, zNear, zFar, camera);
    gl.color(0.2f, 0.2f, 0.2f);
    drawGeometry(gl, drawutil::zxGrid(50));
    modelview(gl) = modelview(gl) * translate(vec3(5.5f, 5.1f, 4.5f));
    gl.color(DemoBlue);
    gl.setEnabled(LegacyGL::Cap::PolygonOffsetFill, offset);
    drawGeometry(gl, drawutil::cube(drawutil::DrawMode::Fill, 10));
    gl.disable(LegacyGL::Cap::PolygonOffsetFill);
    gl.color(0, 0, 0);
    drawGeometry(gl, drawutil::cube(drawutil::DrawMode::Line, 10));
}

Status renderDepthRange(Framebuffer& fb, const Params& params) {
    Result<OrbitCamera> camera = cameraFromParams(params, float(fb.width()));
    if (!camera) return camera.error();
    const float zNear = float(params.getFloat("znear")), zFar = float(params.getFloat("zfar"));
    if (Status s = checkNearFar(zNear, zFar); !s) return s;
    Result<DepthDemo> demo = beginDepthDemo(fb, params);
    if (!demo) return demo.error();
    LegacyGL* gl = demo->gl.get();
    gl->clearColor(White);
    gl->clear(true, true);
    drawDepthRangeScene(*gl, *camera, zNear, zFar, params.getBool("polygon-offset"));
    if (Status s = gl->status(); !s) return s;
    copyColor(*demo->work, fb);
    const int s = textScaleFor(fb.height());
    drawText(fb, 4 * s, 4 * s,
             stringPrintf("ZNEAR %g  ZFAR %g  DEPTH %d BITS", double(zNear), double(zFar),
                          depthBits(demo->format)),
             vec3(0.0f), s);
    return Ok{};
}

/// The lecture slide's pair: zNear = 0.0001 / zFar = 1000 (precision lost) against 50 / 100
/// (precise, but clipped), side by side from a camera about 80 units away.
Status renderDepthRangeLecture(Framebuffer& fb, const Params& params) {
    Result<OrbitCamera> camera = cameraFromParams(params, float(fb.width()) / 2.0f);
    if (!camera) return camera.error();
    Result<DepthDemo> demo = beginDepthDemo(fb, params);
    if (!demo) return demo.error();
    LegacyGL* gl = demo->gl.get();
    Framebuffer* work = demo->work.get();
    const float ranges[2][2] = {{0.0001f, 1000.0f}, {50.0f, 100.0f}};
    for (int i = 0; i < 2; ++i) {
        const Rect r = panelRect(*work, i, 0, 2, 1);
        beginPanel(*gl, r, White);
        drawDepthRangeScene(*gl, *camera, ranges[i][0], ranges[i][1], true);
    }
    if (Status s = gl->status(); !s) return s;
    copyColor(*work, fb);
    const int s = textScaleFor(fb.height());
    for (int i = 0; i < 2; ++i) {
        const ivec2 at = panelTopLeft(fb, panelRect(fb, i, 0, 2, 1));
        drawText(fb, at.x + 4 * s, at.y + 4 * s,
                 stringPrintf("ZNEAR=%g\nZFAR =%g\n%d-BIT DEPTH", double(ranges[i][0]),
                              double(ranges[i][1]), depthBits(demo->format)),
                 vec3(0.0f), s);
    }
    // The panel border.
    for (int y = 0; y < fb.height(); ++y) blacken(fb, fb.width() / 2, y);
    return Ok{};
}

// ---------------------------------------------------------------------------------------
// Painter's algorithm vs Z-buffer

struct PainterTriangle {
    vec3 p[3];
    vec3 color;
};

const vec3 PainterColors[3] = {{0.90f, 0.30f, 0.25f}, {0.25f, 0.75f, 0.35f}, {0.25f, 0.45f, 0.95f}};

/// Three squares at different depths, submitted front to back: sorting fixes the order.
std::vector<PainterTriangle> separateCase() {
    std::vector<PainterTriangle> t;
    for (int i = 0; i < 3; ++i) {
        const float z = 1.0f - float(i);  // front (z = 1) first
        const vec3 c(-0.7f + 0.7f * float(i), 0.35f - 0.35f * float(i), z);
        const vec3 a = c + vec3(-0.8f, -0.8f, 0), b = c + vec3(0.8f, -0.8f, 0),
                   d = c + vec3(0.8f, 0.8f, 0), e = c + vec3(-0.8f, 0.8f, 0);
        t.push_back({{a, b, d}, PainterColors[i]});
        t.push_back({{a, d, e}, PainterColors[i]});
    }
    return t;
}

/// Two triangles that pierce each other: one facing the camera, one tilted through it.
std::vector<PainterTriangle> intersectingCase() {
    return {
        {{{-1.6f, -1.1f, 0.0f}, {1.6f, -1.1f, 0.0f}, {0.0f, 1.4f, 0.0f}}, PainterColors[0]},
        {{{-1.4f, 1.2f, -1.2f}, {1.4f, 1.2f, -1.2f}, {0.0f, -1.3f, 1.3f}}, PainterColors[2]},
    };
}

/// Three bars along the edges of a triangle, each high (+z) at its first corner and low at
/// the next: at every corner the next bar is on top, so no drawing order is right.
std::vector<PainterTriangle> cyclicCase() {
    std::vector<PainterTriangle> t;
    const float radius = 1.05f, halfWidth = 0.22f, extend = 0.45f, h = 0.5f;
    vec2 corner[3];
    for (int i = 0; i < 3; ++i) {
        const float a = Pi / 2.0f + 2.0f * Pi / 3.0f * float(i);
        corner[i] = vec2(radius * std::cos(a), radius * std::sin(a) - 0.15f);
    }
    for (int i = 0; i < 3; ++i) {
        const vec2 p0 = corner[i], p1 = corner[(i + 1) % 3];
        const vec2 d = normalize(p1 - p0);
        const vec2 n(-d.y, d.x);
        const float len = length(p1 - p0);
        // z goes from +h at p0 to -h at p1, linearly along the bar (extended both ways).
        auto at = [&](float s, float side) {
            const vec2 q = p0 + d * s + n * side;
            return vec3(q.x, q.y, h - 2.0f * h * s / len);
        };
        const vec3 a = at(-extend, -halfWidth), b = at(len + extend, -halfWidth),
                   c = at(len + extend, halfWidth), e = at(-extend, halfWidth);
        t.push_back({{a, b, c}, PainterColors[i]});
        t.push_back({{a, c, e}, PainterColors[i]});
    }
    return t;
}

/// Draws one case into panel `r`: one TRIANGLES batch, sorted farthest first (painter's,
/// depth test off) or in submission order with the depth test (Z-buffer).
void drawPainterPanel(LegacyGL& gl, const Rect& r, const std::vector<PainterTriangle>& tris,
                      bool painter) {
    beginPanel(gl, r, White);
    // Frame the scenes (all within 1.9 of the origin) in the narrower field of view, with
    // room above them for the labels.
    const float aspect = float(r.width) / float(r.height);
    const float tanHalf = std::tan(DemoFovyRadians / 2.0f) * std::min(1.0f, aspect);
    const float distance = 2.5f / tanHalf;
    gl.uniform("projection").as<mat4>() =
        perspectiveRadians(DemoFovyRadians, aspect, distance - 4.0f, distance + 4.0f);
    const vec3 target(0.0f, 0.45f, 0.0f);
    const vec3 eye = target + normalize(vec3(0.0f, -0.15f, 1.0f)) * distance;
    modelview(gl) = lookAt(eye, target, vec3(0, 1, 0));
    gl.state().painterSort = painter;
    gl.setEnabled(LegacyGL::Cap::DepthTest, !painter);
    gl.begin(LegacyGL::Mode::Triangles);
    for (const PainterTriangle& t : tris) {
        gl.color(t.color);
        for (const vec3& p : t.p) gl.vertex(p);
    }
    gl.end();
    gl.state().painterSort = false;
}

Status renderPainter(Framebuffer& fb, const Params& params) {
    const std::string& which = params.getText("case");
    struct Case {
        const char* label;
        std::vector<PainterTriangle> tris;
    };
    std::vector<Case> cases;
    if (which == "all" || which == "separate")
        cases.push_back({"SEPARATE - CORRECT", separateCase()});
    if (which == "all" || which == "intersecting")
        cases.push_back({"INTERSECTING - WRONG", intersectingCase()});
    if (which == "all" || which == "cyclic") cases.push_back({"CYCLIC - WRONG", cyclicCase()});

    std::unique_ptr<LegacyGL> gl = makeDemoGL(fb);
    const int rows = int(cases.size());
    for (int row = 0; row < rows; ++row)
        for (int col = 0; col < 2; ++col)
            drawPainterPanel(*gl, panelRect(fb, col, row, 2, rows), cases[size_t(row)].tris,
                             col == 0);
    if (Status s = gl->status(); !s) return s;

    // Labels and panel borders.
    const int s = textScaleFor(fb.height());
    for (int row = 0; row < rows; ++row)
        for (int col = 0; col < 2; ++col) {
            const Rect r = panelRect(fb, col, row, 2, rows);
            const ivec2 at = panelTopLeft(fb, r);
            std::string text = col == 0 ? "PAINTER'S ALGORITHM" : "Z-BUFFER";
            if (col == 0) text += std::string("\n") + cases[size_t(row)].label;
            drawText(fb, at.x + 3 * s, at.y + 3 * s, text, vec3(0.0f), s);
            // Black borders along the panel's bottom and left edges (empty panels have none).
            if (r.width <= 0 || r.height <= 0) continue;
            for (int x = r.x; x < r.x + r.width; ++x) blacken(fb, x, r.y);
            for (int y = r.y; y < r.y + r.height; ++y) blacken(fb, r.x, y);
        }
    return Ok{};
}

}  // namespace

float zBufferDemoGrey(float windowDepth, float zNear, float zFar) {
    return 1.0f - (2.0f * zNear) / (zNear + zFar - windowDepth * (zFar - zNear));
}

CatalogEntry zBufferEntry() {
    CatalogEntry e =
        lectureEntry("z-buffer", "Z-buffer, polygon offset and depth view",
                     "A cube on a grey ground with a grid lying exactly on it: polygon offset "
                     "keeps the lines and edges visible over the faces, and the depth view shows "
                     "the demo's non-linear grey (white near, black at the far plane).");
    e.params.push_back(boolParam("show-zbuffer",
                                 "show the depth view: black clear and "
                                 "c = 1 - 2n / (n + f - z (f - n)) per fragment",
                                 false));
    e.params.push_back(boolParam("polygon-offset",
                                 "glPolygonOffset(1, 1) on the filled faces "
                                 "(off: the grid and edges z-fight)",
                                 true));
    e.params.push_back(floatParam("znear", "near plane distance, world units", 1.0, 1e-6, 1e6));
    e.params.push_back(floatParam("zfar", "far plane distance, world units", 1000.0, 1e-6, 1e9));
    addCameraParams(e.params, vec3(40, 20, 30), vec3(0, 0, 0), vec3(0, 1, 0));
    e.render = renderZBuffer;
    return e;
}

CatalogEntry zFightingEntry() {
    CatalogEntry e =
        lectureEntry("z-fighting-2015", "Z-fighting",
                     "An orange plane placed exactly on the cube's top face (y = 10.1): the two "
                     "coplanar faces fight for the pixels, a pattern of rounding errors.");
    e.params.push_back(floatParam("plane-y",
                                  "height of the orange plane; the cube's top face "
                                  "is at 10.1",
                                  10.1, -100.0, 100.0));
    e.params.push_back(boolParam("polygon-offset",
                                 "polygon offset on both fills (it separates "
                                 "them from their outlines, not from each other)",
                                 true));
    e.params.push_back(choiceParam("depth-bits",
                                   "depth buffer: 16 or 24 bit fixed point, 32 bit "
                                   "float",
                                   "24", {"16", "24", "32"}));
    addCameraParams(e.params, Eye2015, vec3(0, 0, 0), vec3(0, 1, 0));
    e.render = renderZFighting;
    return e;
}

CatalogEntry depthRangeEntry() {
    CatalogEntry e =
        lectureEntry("depth-range", "Depth range and depth precision",
                     "The grid and cube of the 2015 depth-range page with its near/far inputs "
                     "and the depth buffer's bits: a wide range or few bits cost precision.");
    e.params.push_back(floatParam("znear", "near plane distance, world units", 0.1, 1e-7, 1e6));
    e.params.push_back(floatParam("zfar", "far plane distance, world units", 1000.0, 1e-6, 1e9));
    e.params.push_back(choiceParam("depth-bits",
                                   "depth buffer: 16 or 24 bit fixed point, 32 bit "
                                   "float",
                                   "24", {"16", "24", "32"}));
    e.params.push_back(boolParam("polygon-offset", "polygon offset on the cube's faces", true));
    addCameraParams(e.params, Eye2015, vec3(0, 0, 0), vec3(0, 1, 0));
    e.render = renderDepthRange;
    return e;
}

CatalogEntry depthRangeLectureEntry() {
    CatalogEntry e =
        lectureEntry("depth-range-lecture", "Depth range: zNear 0.0001 vs 50",
                     "The lecture's comparison: zNear = 0.0001 / zFar = 1000 leaves too little "
                     "depth precision (faces and lines break up), zNear = 50 / zFar = 100 is "
                     "precise but clips the scene.");
    e.params.push_back(choiceParam("depth-bits",
                                   "depth buffer: 16 or 24 bit fixed point, 32 bit "
                                   "float",
                                   "24", {"16", "24", "32"}));
    addCameraParams(e.params, vec3(70, 20, 35), vec3(0, 0, 0), vec3(0, 1, 0));
    e.render = renderDepthRangeLecture;
    return e;
}

CatalogEntry painterEntry() {
    CatalogEntry e =
        lectureEntry("painter", "Painter's algorithm vs Z-buffer",
                     "Triangles sorted far to near and painted over each other (left) against "
                     "the per-pixel depth test (right): sorting works for separate objects but "
                     "not for intersecting or cyclically overlapping ones.");
    e.params.push_back(choiceParam("case", "which scene(s): all three rows, or one of them", "all",
                                   {"all", "separate", "intersecting", "cyclic"}));
    e.render = renderPainter;
    return e;
}

}  // namespace sgl::lecture
