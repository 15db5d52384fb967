// SPDX-License-Identifier: MIT
// The core's built-in demo scenes, section "core" of the catalog (app/catalog.h): small
// renders that each show one feature of the pipeline (shading, depth precision, polygon
// offset, blending, ...). The softgl command lists, renders, animates and collects them into
// the gallery, and tests/golden_test.cpp compares each with a checked-in image. Scenes draw
// straight through raster::Renderer; nothing here reads a clock.
#include <array>
#include <cmath>
#include <cstring>

#include "app/catalog.h"
#include "app/core_geometry.h"
#include "math/mat.h"
#include "math/transform.h"
#include "raster/pipeline.h"
#include "shader/builtin_programs.h"
#include "util/string_printf.h"

namespace sgl {

namespace {

// ---------------------------------------------------------------------------------------
// Helpers shared by the scenes.

/// One pass of draws into a framebuffer with a fixed-function state the caller edits
/// between draws.
struct Drawer {
    Framebuffer& fb;
    PipelineState state;
    Renderer renderer;

    explicit Drawer(Framebuffer& target) : fb(target) {
        state.viewport = {0, 0, fb.width(), fb.height()};
    }

    Status triangles(const Program& program, const CoreMesh& mesh) {
        return indexed(program, mesh, Topology::Triangles, mesh.triangles);
    }
    Status edges(const Program& program, const CoreMesh& mesh) {
        return indexed(program, mesh, Topology::Lines, mesh.edges);
    }

    /// Restricts drawing (viewport and scissor) to `r`, window pixels.
    void setPanel(const Rect& r) {
        state.viewport = {r.x, r.y, r.width, r.height};
        state.scissorTest = true;
        state.scissor = r;
    }

  private:
    Status indexed(const Program& program, const CoreMesh& mesh, Topology topology,
                   const std::vector<uint32_t>& indices) {
        DrawCall call;
        call.topology = topology;
        call.count = uint32_t(indices.size());
        call.indexType = IndexType::UInt32;
        call.indices = indices.data();
        Result<DrawStats> r = renderer.draw(fb, state, program, attribsOf(mesh), call);
        if (!r) return r.error();
        return Ok{};
    }
};

/// Panel i of n side by side across fb (full height); widths differ by at most a pixel.
Rect panelRect(const Framebuffer& fb, int i, int n) {
    const int x0 = fb.width() * i / n, x1 = fb.width() * (i + 1) / n;
    return {x0, 0, x1 - x0, fb.height()};
}

float aspectOf(const Rect& r) { return float(r.width) / float(r.height); }
float aspectOf(const Framebuffer& fb) { return float(fb.width()) / float(fb.height()); }

void clearPanel(Framebuffer& fb, const Rect& r, vec4 color, double depth) {
    fb.clearColor(color, &r);
    fb.clearDepth(depth, &r);
}

// The meshes are built once and shared (function-local statics initialise thread-safely).
const CoreMesh& sphereMesh() {
    static const CoreMesh m = makeUvSphere(0.62f, 24, 16);
    return m;
}
const CoreMesh& cubeMesh() {
    static const CoreMesh m = makeCube(0.42f);
    return m;
}

/// The lit "showcase": an orange sphere and a blue cube turning about world +y, seen from
/// slightly above. Shared by the shading, depth and normal views so they are comparable.
struct Showcase {
    struct Item {
        const CoreMesh* mesh;
        mat4 worldFromObject;
        vec3 albedo;
        const char* label;  ///< what picking reports
    };
    mat4 clipFromEye;
    mat4 eyeFromWorld;
    PointLight light;  ///< eye space
    std::array<Item, 2> items;

    Transforms transformsOf(const Item& item) const {
        return Transforms::from(clipFromEye, eyeFromWorld * item.worldFromObject);
    }
};

/// Near and far planes of the showcase camera, world units (it stands 4.3 units away).
constexpr float ShowcaseNear = 1.0f, ShowcaseFar = 10.0f;
/// Turntable speed of the animated scenes: radians per second (one turn in about 10.5 s).
constexpr float TurnRate = 0.6f;

Showcase makeShowcase(float aspect, double t) {
    Showcase s;
    s.clipFromEye = perspectiveDegrees(40.0f, aspect, ShowcaseNear, ShowcaseFar);
    s.eyeFromWorld = lookAt(vec3(0.0f, 1.4f, 4.1f), vec3(0.0f, 0.0f, 0.0f), vec3(0, 1, 0));
    // A light above, right and in front of the camera; intensity ~ r^2 (r ~ 6.5 to the
    // objects) puts the diffuse term near 1 on faces that look at it.
    s.light.positionEye = vec3(s.eyeFromWorld * vec4(3.0f, 4.5f, 4.0f, 1.0f));
    s.light.intensity = 42.0f;
    const float spin = float(std::fmod(t * TurnRate, 2.0 * PiD));
    const vec3 up(0, 1, 0);
    s.items[0] = {&sphereMesh(), translate(vec3(-0.68f, 0.0f, 0.0f)) * rotateRadians(spin, up),
                  vec3(0.90f, 0.42f, 0.20f), "orange sphere"};
    s.items[1] = {&cubeMesh(),
                  translate(vec3(0.72f, 0.0f, 0.0f)) * rotateRadians(0.6f + spin, up) *
                      rotateRadians(0.45f, vec3(1, 0, 0)),
                  vec3(0.25f, 0.50f, 0.92f), "blue cube"};
    return s;
}

const vec4 Backdrop{0.12f, 0.13f, 0.16f, 1.0f};

/// Draws the showcase's filled meshes over fb's colour (which the caller clears), depth
/// tested and back-face culled, each with the program `makeProgram(showcase, item)` returns.
template <typename MakeProgram>
Status drawShowcase(Framebuffer& fb, const Params& p, MakeProgram makeProgram) {
    fb.clearDepth(1.0);
    Drawer d(fb);
    d.state.depthTest = true;
    d.state.cull = CullMode::Back;
    const Showcase s = makeShowcase(aspectOf(fb), p.timeSeconds);
    for (const Showcase::Item& item : s.items)
        if (Status st = d.triangles(makeProgram(s, item), *item.mesh); !st) return st;
    return Ok{};
}

// ---------------------------------------------------------------------------------------
// The scenes.

Status renderHelloTriangle(Framebuffer& fb, const Params&) {
    fb.clearColor(Backdrop);
    // Clip coordinates directly (identity transforms): red, green and blue corners.
    static const float Positions[] = {-0.8f, -0.7f, 0.0f, 0.8f, -0.7f, 0.0f, 0.0f, 0.8f, 0.0f};
    static const float Colors[] = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1};
    VertexAttribs va;
    va.vertexCount = 3;
    va.attrib[attrib::Position].data = Positions;
    va.attrib[attrib::Position].size = 3;
    va.attrib[attrib::Color].data = Colors;
    va.attrib[attrib::Color].size = 4;
    Drawer d(fb);
    DrawCall call;
    call.count = 3;
    Result<DrawStats> r = d.renderer.draw(fb, d.state, VertexColorProgram(), va, call);
    if (!r) return r.error();
    return Ok{};
}

Status renderGouraudLambert(Framebuffer& fb, const Params& p) {
    fb.clearColor(Backdrop);
    const float intensity = float(p.getFloat("light-intensity"));
    const float ambient = float(p.getFloat("ambient"));
    return drawShowcase(fb, p, [&](const Showcase& s, const Showcase::Item& item) {
        GouraudLambertProgram prog;
        prog.xf = s.transformsOf(item);
        prog.light = s.light;
        prog.light.intensity = intensity;
        prog.kd = item.albedo;
        prog.ka = item.albedo * ambient;
        return prog;
    });
}

Status renderBlinnPhong(Framebuffer& fb, const Params& p) {
    fb.clearColor(Backdrop);
    const float intensity = float(p.getFloat("light-intensity"));
    const float ambient = float(p.getFloat("ambient"));
    const float specular = float(p.getFloat("specular"));
    const float shininess = float(p.getFloat("shininess"));
    return drawShowcase(fb, p, [&](const Showcase& s, const Showcase::Item& item) {
        BlinnPhongProgram prog;
        prog.xf = s.transformsOf(item);
        prog.light = s.light;
        prog.light.intensity = intensity;
        prog.kd = item.albedo;
        prog.ka = item.albedo * ambient;
        prog.ks = vec3(specular);
        prog.shininess = shininess;
        return prog;
    });
}

Status renderDepthView(Framebuffer& fb, const Params& p) {
    const float zNear = float(p.getFloat("near")), zFar = float(p.getFloat("far"));
    if (!(zNear < zFar)) return Error("near must be less than far");
    const bool linear = p.getBool("linear");
    fb.clearColor(vec4(1.0f));  // the background is far: white
    return drawShowcase(fb, p, [&](const Showcase& s, const Showcase::Item& item) {
        DepthViewProgram prog;
        prog.xf = s.transformsOf(item);
        // Raw window depth would crowd everything into a few grey levels near 1; by default
        // map the eye distances of the visible surfaces (about 3.6 to 4.6 units) to the
        // full range.
        prog.linearize = linear;
        prog.zNear = zNear;
        prog.zFar = zFar;
        return prog;
    });
}

Status renderNormalView(Framebuffer& fb, const Params& p) {
    fb.clearColor(vec4(0.0f, 0.0f, 0.0f, 1.0f));
    return drawShowcase(fb, p, [](const Showcase& s, const Showcase::Item& item) {
        NormalViewProgram prog;
        prog.xf = s.transformsOf(item);
        return prog;
    });
}

Status renderWireframe(Framebuffer& fb, const Params& p) {
    fb.clearColor(vec4(0.02f, 0.03f, 0.05f, 1.0f));
    Drawer d(fb);  // no depth test: hidden edges show too, as in a classic wireframe
    const Showcase s = makeShowcase(aspectOf(fb), p.timeSeconds);
    for (const Showcase::Item& item : s.items) {
        ConstantColorProgram prog;
        prog.xf = s.transformsOf(item);
        prog.color = vec4(item.albedo * 0.5f + vec3(0.5f), 1.0f);  // pale version of the albedo
        if (Status st = d.edges(prog, *item.mesh); !st) return st;
    }
    return Ok{};
}

/// Z-fighting: the same ladder of red/blue quad pairs in three panels, each with its own
/// depth buffer. Row k (bottom to top) is 4^k units away and scaled with the distance so that
/// every row looks the same size; the blue quad sits 0.2% of the distance in front of the
/// red one, which is drawn first. Where the depth buffer cannot tell the two apart, red
/// shows through (the second draw fails the strict depth test).
Status renderZFighting(Framebuffer& fb, const Params& p) {
    constexpr int Rows = 7;
    constexpr float FirstDistance = 1.0f, DistanceRatio = 4.0f;  // rows at 1, 4, ..., 4096
    const float RelativeGap = float(p.getFloat("gap"));          // blue-to-red, / distance
    constexpr float Fovy = 50.0f;
    // A near plane of 0.1 and a far plane past the last row. With the fixed-point formats,
    // window depth ~ 1 - near / distance, so a gap g at distance d is near * g / d^2 in
    // depth: D16 (step 1.5e-5) resolves the first rows only, D24 (step 6e-8) all but the
    // farthest. Reversed Z keeps a float's relative precision at every distance.
    const float Near = float(p.getFloat("near"));
    constexpr float Far = 30000.0f;
    const DepthFormat formats[3] = {DepthFormat::D16, DepthFormat::D24S8, DepthFormat::D32F};

    fb.clearColor(Backdrop);
    for (int panel = 0; panel < 3; ++panel) {
        const Rect r = panelRect(fb, panel, 3);
        if (r.width == 0) continue;
        const bool reversed = formats[panel] == DepthFormat::D32F;
        Result<Framebuffer> own = Framebuffer::create(fb.width(), fb.height(), formats[panel]);
        if (!own) return own.error();
        Framebuffer& target = *own;
        clearPanel(target, r, Backdrop, reversed ? 0.0 : 1.0);

        Drawer d(target);
        d.setPanel(r);
        d.state.depthTest = true;
        d.state.depthFunc = reversed ? CompareFunc::Greater : CompareFunc::Less;
        if (reversed) d.state.clipDepth = ClipDepth::ZeroToOne;
        const float fovy = radians(Fovy), aspect = aspectOf(r);
        const mat4 clipFromEye = reversed ? perspectiveReversedZRadians(fovy, aspect, Near)
                                          : perspectiveRadians(fovy, aspect, Near, Far);
        const float tanHalf = std::tan(fovy * 0.5f);
        // Each quad covers 80% of the panel's width and of its row's height at distance 1.
        static const CoreMesh quad = makeQuad(-1.0f, -1.0f, 1.0f, 1.0f, 0.0f);
        const float halfW = 0.8f * aspect * tanHalf, halfH = 0.8f * tanHalf / Rows;
        float distance = FirstDistance;
        for (int row = 0; row < Rows; ++row, distance *= DistanceRatio) {
            // Row centre in NDC y, bottom row first.
            const float ndcY = -1.0f + (2.0f * float(row) + 1.0f) / Rows;
            // Turning the pair about y makes depth vary across the quad, so rounding gives
            // the banded look of z-fighting rather than all-or-nothing rows.
            const mat4 tilt = rotateRadians(0.8f, vec3(0, 1, 0));
            const mat4 shape = scale(vec3(halfW, halfH, 1.0f));
            for (int layer = 0; layer < 2; ++layer) {
                const float d0 = layer == 0 ? distance : distance * (1.0f - RelativeGap);
                const mat4 eyeFromObject =
                    scale(vec3(d0)) * translate(vec3(0.0f, ndcY * tanHalf, -1.0f)) * tilt * shape;
                ConstantColorProgram prog;
                prog.xf = Transforms::from(clipFromEye, eyeFromObject);
                prog.color =
                    layer == 0 ? vec4(0.85f, 0.15f, 0.12f, 1) : vec4(0.2f, 0.45f, 0.95f, 1);
                if (Status st = d.triangles(prog, quad); !st) return st;
            }
        }
        // Copy the panel into the output.
        for (int y = r.y; y < r.y + r.height; ++y)
            std::memcpy(fb.color(r.x, y), target.color(r.x, y), size_t(r.width) * 4);
    }
    return Ok{};
}

/// Polygon offset: a lit cube with a 4x4 grid of black lines on each face, drawn twice. Left
/// without offset: lines and faces have the same depth, so the lines break up where rounding
/// favours the face. Right: glPolygonOffset(1, 1) pushes the faces back and the lines are
/// whole.
Status renderPolygonOffset(Framebuffer& fb, const Params& p) {
    static const CoreMesh cube = makeCube(0.5f, 4);
    fb.clearColor(Backdrop);
    fb.clearDepth(1.0);
    const float spin = float(std::fmod(p.timeSeconds * TurnRate, 2.0 * PiD));
    for (int panel = 0; panel < 2; ++panel) {
        const Rect r = panelRect(fb, panel, 2);
        if (r.width == 0) continue;
        Drawer d(fb);
        d.setPanel(r);
        d.state.depthTest = true;
        d.state.cull = CullMode::Back;
        const mat4 clipFromEye = perspectiveDegrees(40.0f, aspectOf(r), 1.0f, 10.0f);
        const mat4 eyeFromWorld = lookAt(vec3(0.0f, 2.0f, 3.6f), vec3(0.0f), vec3(0, 1, 0));
        const mat4 worldFromObject =
            rotateRadians(0.5f + spin, vec3(0, 1, 0)) * rotateRadians(0.3f, vec3(1, 0, 0));
        const Transforms xf = Transforms::from(clipFromEye, eyeFromWorld * worldFromObject);

        GouraudLambertProgram fill;
        fill.xf = xf;
        fill.kd = vec3(0.85f, 0.8f, 0.7f);
        fill.ka = vec3(0.15f);
        fill.light.positionEye = vec3(eyeFromWorld * vec4(2.0f, 4.0f, 3.0f, 1.0f));
        fill.light.intensity = 28.0f;
        d.state.polygonOffset.fill = panel == 1;
        d.state.polygonOffset.factor = float(p.getFloat("factor"));
        d.state.polygonOffset.units = float(p.getFloat("units"));
        if (Status st = d.triangles(fill, cube); !st) return st;

        ConstantColorProgram line;
        line.xf = xf;
        line.color = vec4(0.0f, 0.0f, 0.0f, 1.0f);
        if (Status st = d.edges(line, cube); !st) return st;
    }
    return Ok{};
}

/// Painter's algorithm vs Z-buffer: two triangles that pierce each other. Sorting whole
/// triangles by mean depth (left) must put one entirely in front; the depth buffer (right)
/// resolves each pixel and shows where they cross.
/// `colors` gives each vertex an RGBA colour (the triangles' own, or picking ids) and
/// `background` the clear colour.
Status drawPainterVsZBuffer(Framebuffer& fb, const float* colors, vec4 background) {
    // Eye space (the camera at the origin looking down -z). Each triangle has a near vertical
    // edge on one side and a far apex on the other, so they cross along a vertical line.
    static const float Positions[] = {
        -0.5f, -0.65f, -2.6f, -0.5f, 0.55f, -2.6f, 0.6f,  0.05f,  -4.6f,  // red
        0.5f,  -0.55f, -2.6f, 0.5f,  0.65f, -2.6f, -0.6f, -0.05f, -4.8f,  // green
    };
    VertexAttribs va;
    va.vertexCount = 6;
    va.attrib[attrib::Position].data = Positions;
    va.attrib[attrib::Position].size = 3;
    va.attrib[attrib::Color].data = colors;
    va.attrib[attrib::Color].size = 4;
    DrawCall call;
    call.count = 6;

    fb.clearColor(background);
    fb.clearDepth(1.0);
    for (int panel = 0; panel < 2; ++panel) {
        const Rect r = panelRect(fb, panel, 2);
        if (r.width == 0) continue;
        Drawer d(fb);
        d.setPanel(r);
        d.state.painterSort = panel == 0;
        d.state.depthTest = panel == 1;
        VertexColorProgram prog;
        prog.xf = Transforms::from(perspectiveDegrees(50.0f, aspectOf(r), 1.0f, 10.0f), mat4());
        Result<DrawStats> res = d.renderer.draw(fb, d.state, prog, va, call);
        if (!res) return res.error();
    }
    return Ok{};
}

Status renderPainterVsZBuffer(Framebuffer& fb, const Params&) {
    static const float Colors[] = {
        0.9f, 0.2f, 0.15f, 1, 0.9f, 0.2f, 0.15f, 1, 0.9f, 0.2f, 0.15f, 1,
        0.2f, 0.8f, 0.3f,  1, 0.2f, 0.8f, 0.3f,  1, 0.2f, 0.8f, 0.3f,  1,
    };
    return drawPainterVsZBuffer(fb, Colors, Backdrop);
}

/// Alpha blending: three half-transparent quads over a checkerboard and a lit sphere, drawn
/// back to front with src * alpha + dst * (1 - alpha); the depth test hides them behind the
/// sphere where they are behind it, and they do not write depth.
Status renderAlphaBlending(Framebuffer& fb, const Params& p) {
    static const CoreMesh board =
        makeCheckerboard(8, 1.0f, vec4(0.85f, 0.85f, 0.85f, 1), vec4(0.35f, 0.35f, 0.38f, 1));
    static const CoreMesh quad = makeQuad(-0.5f, -0.5f, 0.5f, 0.5f, 0.0f);
    fb.clearColor(Backdrop);
    fb.clearDepth(1.0);
    Drawer d(fb);
    d.state.depthTest = true;
    const mat4 clipFromEye = perspectiveDegrees(40.0f, aspectOf(fb), 1.0f, 10.0f);
    const mat4 eyeFromWorld = translate(vec3(0.0f, 0.0f, -4.0f));

    // Opaque first: the board (as a backdrop 1 unit behind the origin) and the sphere.
    VertexColorProgram boardProg;
    boardProg.xf = Transforms::from(
        clipFromEye, eyeFromWorld * translate(vec3(0, 0, -1.0f)) * scale(vec3(1.6f)));
    if (Status st = d.triangles(boardProg, board); !st) return st;
    GouraudLambertProgram sphereProg;
    sphereProg.xf = Transforms::from(clipFromEye, eyeFromWorld * scale(vec3(0.75f)));
    sphereProg.kd = vec3(0.9f, 0.85f, 0.3f);
    sphereProg.ka = vec3(0.12f, 0.11f, 0.04f);
    sphereProg.light.positionEye = vec3(2.0f, 3.0f, 1.0f);
    sphereProg.light.intensity = 30.0f;
    if (Status st = d.triangles(sphereProg, sphereMesh()); !st) return st;

    // Translucent quads, farthest first. The red one passes behind the sphere.
    const float alpha = float(p.getFloat("alpha"));
    d.state.depthWrite = false;
    d.state.blend.enabled = true;
    d.state.blend.srcRgb = d.state.blend.srcAlpha = BlendFactor::SrcAlpha;
    d.state.blend.dstRgb = d.state.blend.dstAlpha = BlendFactor::OneMinusSrcAlpha;
    struct Pane {
        vec3 center;  ///< world
        vec3 color;   ///< straight (not premultiplied); the alpha is the parameter's
    };
    static const Pane Panes[] = {
        {{-0.35f, 0.3f, -0.6f}, {0.95f, 0.15f, 0.1f}},
        {{0.35f, 0.25f, 0.3f}, {0.1f, 0.8f, 0.25f}},
        {{0.0f, -0.3f, 0.8f}, {0.15f, 0.3f, 1.0f}},
    };
    for (const Pane& pane : Panes) {
        ConstantColorProgram prog;
        prog.xf = Transforms::from(clipFromEye,
                                   eyeFromWorld * translate(pane.center) * scale(vec3(1.1f)));
        prog.color = vec4(pane.color, alpha);
        if (Status st = d.triangles(prog, quad); !st) return st;
    }
    return Ok{};
}

// ---------------------------------------------------------------------------------------
// Picking: the scene drawn again with each object in a colour that encodes its index (red
// = index + 1, 0 for the background) and no lighting, then the pixel read back. The result
// is exactly what the image shows at that pixel, depth test, culling and painter's order
// included.

vec4 idColor(int index) { return vec4(float(index + 1) / 255.0f, 0.0f, 0.0f, 1.0f); }

/// The object index at window pixel `at` of an id image, -1 for the background.
Result<int> idAt(const Framebuffer& fb, vec2 at) {
    const int x = int(std::floor(at.x)), y = int(std::floor(at.y));
    if (!(at.x >= 0.0f && at.y >= 0.0f) || x >= fb.width() || y >= fb.height())
        return Error(stringPrintf("(%g, %g) is outside the %dx%d image", double(at.x), double(at.y),
                                  fb.width(), fb.height()));
    return int(fb.color(x, y)[0]) - 1;
}

Result<PickResult> pickShowcase(int width, int height, vec2 at, const Params& p) {
    Result<Framebuffer> fb = Framebuffer::create(width, height, DepthFormat::D24S8);
    if (!fb) return fb.error();
    fb->clearColor(vec4(0.0f, 0.0f, 0.0f, 1.0f));
    const Status drawn = drawShowcase(*fb, p, [](const Showcase& s, const Showcase::Item& item) {
        ConstantColorProgram prog;
        prog.xf = s.transformsOf(item);
        prog.color = idColor(int(&item - s.items.data()));
        return prog;
    });
    if (!drawn) return drawn.error();
    Result<int> index = idAt(*fb, at);
    if (!index) return index.error();
    PickResult r;
    r.index = *index;
    // The labels do not depend on the time, so any showcase gives them.
    r.label = r.index < 0 ? "nothing" : makeShowcase(1.0f, 0.0).items[size_t(r.index)].label;
    return r;
}

Result<PickResult> pickPainterVsZBuffer(int width, int height, vec2 at, const Params&) {
    static const float Ids[] = {
        1 / 255.0f, 0, 0, 1, 1 / 255.0f, 0, 0, 1, 1 / 255.0f, 0, 0, 1,
        2 / 255.0f, 0, 0, 1, 2 / 255.0f, 0, 0, 1, 2 / 255.0f, 0, 0, 1,
    };
    Result<Framebuffer> fb = Framebuffer::create(width, height, DepthFormat::D24S8);
    if (!fb) return fb.error();
    if (Status s = drawPainterVsZBuffer(*fb, Ids, vec4(0.0f, 0.0f, 0.0f, 1.0f)); !s)
        return s.error();
    Result<int> index = idAt(*fb, at);
    if (!index) return index.error();
    PickResult r;
    r.index = *index;
    if (r.index < 0) {
        r.label = "nothing";
    } else {
        const bool painterPanel = at.x < float(panelRect(*fb, 1, 2).x);
        r.label = std::string(r.index == 0 ? "red triangle" : "green triangle") +
                  (painterPanel ? " (painter's algorithm)" : " (Z-buffer)");
    }
    return r;
}

// ---------------------------------------------------------------------------------------
// The registry.

ParamSpec floatParam(std::string name, double min, double max, std::string defaultValue,
                     std::string description) {
    ParamSpec p;
    p.name = std::move(name);
    p.kind = ParamSpec::Kind::Float;
    p.min = min;
    p.max = max;
    p.defaultValue = std::move(defaultValue);
    p.description = std::move(description);
    return p;
}

ParamSpec boolParam(std::string name, std::string defaultValue, std::string description) {
    ParamSpec p;
    p.name = std::move(name);
    p.kind = ParamSpec::Kind::Bool;
    p.defaultValue = std::move(defaultValue);
    p.description = std::move(description);
    return p;
}

/// One turn of the turntable, seconds: the animated scenes loop after it.
constexpr double TurnPeriod = 2.0 * PiD / TurnRate;

CatalogEntry entry(std::string name, std::string title, std::string explanation, bool animated,
                   std::function<Status(Framebuffer&, const Params&)> render,
                   std::vector<ParamSpec> params = {}) {
    CatalogEntry e;
    e.name = std::move(name);
    e.title = std::move(title);
    e.explanation = std::move(explanation);
    e.section = "core";
    e.defaultWidth = e.defaultHeight = 256;
    e.animated = animated;
    e.stillTime = 0.0;
    e.animationSeconds = animated ? TurnPeriod : 0.0;
    e.params = std::move(params);
    e.render = std::move(render);
    return e;
}

ParamSpec lightIntensity() {
    return floatParam(
        "light-intensity", 0.0, 1000.0, "42",
        "point light intensity (falls off as 1/r^2; the objects are ~6.5 units away)");
}
ParamSpec ambient() {
    return floatParam("ambient", 0.0, 1.0, "0.15",
                      "ambient reflectance, as a fraction of the albedo");
}

}  // namespace

std::vector<CatalogEntry> coreEntries() {
    std::vector<CatalogEntry> e;
    e.push_back(entry("hello-triangle", "Hello triangle",
                      "One triangle with red, green and blue corners; the colours are interpolated "
                      "across it (Gouraud shading of a vertex colour).",
                      false, renderHelloTriangle));
    e.push_back(
        entry("gouraud-lambert", "Gouraud Lambert",
              "A sphere and a cube lit by one point light; Lambert diffuse is computed at the "
              "vertices and interpolated across each triangle, so there is no highlight.",
              true, renderGouraudLambert, {lightIntensity(), ambient()}));
    e.back().pick = pickShowcase;
    e.push_back(
        entry("blinn-phong", "Per-pixel Blinn-Phong",
              "The same objects with normals interpolated and lighting computed per pixel: "
              "smooth shading and a specular highlight Gouraud shading would miss.",
              true, renderBlinnPhong,
              {lightIntensity(), ambient(),
               floatParam("specular", 0.0, 1.0, "0.5", "specular reflectance ks (grey)"),
               floatParam("shininess", 1.0, 1000.0, "40",
                          "Blinn-Phong exponent: larger is a smaller, sharper highlight")}));
    e.back().pick = pickShowcase;
    e.push_back(
        entry("depth-view", "Depth view",
              "Eye distance as grey, mapped linearly from 3.5 (black) to 4.8 units (white): "
              "what the depth buffer sorts by.",
              true, renderDepthView,
              {floatParam("near", 0.0, 100.0, "3.5", "eye distance shown black, world units"),
               floatParam("far", 0.0, 100.0, "4.8", "eye distance shown white, world units"),
               boolParam("linear", "true",
                         "map eye distance from near..far; false shows raw window depth")}));
    e.back().pick = pickShowcase;
    e.push_back(entry("normal-view", "Normal view",
                      "Eye-space normals as colour (x to red, y to green, z to blue, each from "
                      "[-1, 1]): flat cube faces, smoothly varying sphere.",
                      true, renderNormalView));
    e.back().pick = pickShowcase;
    e.push_back(entry("wireframe", "Wireframe",
                      "The meshes' edges as one-pixel lines in a constant colour, with no depth "
                      "test, so the back edges show too.",
                      true, renderWireframe));
    e.push_back(
        entry("z-fighting", "Z-fighting: D16 vs D24 vs D32F",
              "Blue quads 0.2% of their distance in front of red ones, rows 1 to 4096 units "
              "away (x4 each, bottom to top); left D16, middle D24, right D32F with reversed "
              "Z. Red shows where the depth buffer cannot separate them.",
              false, renderZFighting,
              {floatParam("gap", 0.0, 0.5, "0.002",
                          "blue-to-red distance as a fraction of the row's distance"),
               floatParam("near", 0.001, 10.0, "0.1",
                          "near plane, world units (far is 30000; reversed Z has none)")}));
    e.push_back(
        entry("polygon-offset", "Polygon offset",
              "Grid lines drawn over a filled cube; left without polygon offset the lines "
              "break up against the faces at equal depth, right glPolygonOffset(1, 1) keeps "
              "them whole.",
              true, renderPolygonOffset,
              {floatParam("factor", -16.0, 16.0, "1",
                          "glPolygonOffset factor of the right panel (times the depth slope)"),
               floatParam("units", -16.0, 16.0, "1",
                          "glPolygonOffset units of the right panel (times the depth step)")}));
    e.push_back(
        entry("painter-vs-zbuffer", "Painter's algorithm vs Z-buffer",
              "Two triangles that pierce each other: sorting whole triangles by depth (left) "
              "puts one in front everywhere; the Z-buffer (right) shows where they cross.",
              false, renderPainterVsZBuffer));
    e.back().pick = pickPainterVsZBuffer;
    e.push_back(
        entry("alpha-blending", "Alpha blending",
              "Three 55%-opaque quads blended back to front over a checkerboard and a sphere "
              "(src * alpha + dst * (1 - alpha)); the red one is partly behind the sphere.",
              false, renderAlphaBlending,
              {floatParam("alpha", 0.0, 1.0, "0.55", "opacity of the three quads")}));
    return e;
}

}  // namespace sgl
