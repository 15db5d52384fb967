// SPDX-License-Identifier: MIT
#include "app/lecture_common.h"

#include <cmath>
#include <cstdlib>
#include <cstring>

#include "math/transform.h"
#include "util/string_printf.h"

namespace sgl::lecture {

ParamSpec floatParam(std::string name, std::string description, double def, double min,
                     double max) {
    ParamSpec s;
    s.name = std::move(name);
    s.kind = ParamSpec::Kind::Float;
    s.description = std::move(description);
    s.min = min;
    s.max = max;
    s.defaultValue = stringPrintf("%g", def);
    return s;
}

ParamSpec intParam(std::string name, std::string description, int def, int min, int max) {
    ParamSpec s;
    s.name = std::move(name);
    s.kind = ParamSpec::Kind::Int;
    s.description = std::move(description);
    s.min = min;
    s.max = max;
    s.defaultValue = std::to_string(def);
    return s;
}

ParamSpec boolParam(std::string name, std::string description, bool def) {
    ParamSpec s;
    s.name = std::move(name);
    s.kind = ParamSpec::Kind::Bool;
    s.description = std::move(description);
    s.defaultValue = def ? "true" : "false";
    return s;
}

ParamSpec textParam(std::string name, std::string description, std::string def) {
    ParamSpec s;
    s.name = std::move(name);
    s.kind = ParamSpec::Kind::Text;
    s.description = std::move(description);
    s.defaultValue = std::move(def);
    return s;
}

ParamSpec choiceParam(std::string name, std::string description, std::string def,
                      std::vector<std::string> choices) {
    ParamSpec s;
    s.name = std::move(name);
    s.kind = ParamSpec::Kind::Choice;
    s.description = std::move(description);
    s.defaultValue = std::move(def);
    s.choices = std::move(choices);
    return s;
}

std::string formatVec3(const vec3& v) {
    return stringPrintf("%g,%g,%g", double(v.x), double(v.y), double(v.z));
}

void addCameraParams(std::vector<ParamSpec>& specs, const vec3& eye, const vec3& center,
                     const vec3& up) {
    specs.push_back(textParam("eye",
                              "camera position x,y,z (world units; the mouse trackball, "
                              "pan and zoom move it)",
                              formatVec3(eye)));
    specs.push_back(
        textParam("center", "point the camera looks at, x,y,z (world units)", formatVec3(center)));
    specs.push_back(textParam("up", "camera up direction x,y,z", formatVec3(up)));
}

namespace {

/// Splits on ',' and parses each piece as a finite number (blanks around it allowed).
bool parseNumbers(const std::string& text, int count, float* out) {
    const char* p = text.c_str();
    for (int i = 0; i < count; ++i) {
        while (*p == ' ' || *p == '\t') ++p;
        if (*p == '\0' || *p == ',') return false;
        char* end = nullptr;
        const double v = std::strtod(p, &end);
        if (end == p || !std::isfinite(v)) return false;
        out[i] = float(v);
        p = end;
        while (*p == ' ' || *p == '\t') ++p;
        if (i + 1 < count) {
            if (*p != ',') return false;
            ++p;
        }
    }
    return *p == '\0';
}

}  // namespace

Result<vec3> parseVec3(const std::string& text, const std::string& key) {
    float v[3];
    if (!parseNumbers(text, 3, v))
        return Error(
            stringPrintf("%s=%s: expected three numbers x,y,z", key.c_str(), text.c_str()));
    return vec3(v[0], v[1], v[2]);
}

Result<std::optional<vec2>> parseOptionalVec2(const std::string& text, const std::string& key) {
    if (text.find_first_not_of(" \t") == std::string::npos) return std::optional<vec2>();
    float v[2];
    if (!parseNumbers(text, 2, v))
        return Error(stringPrintf("%s=%s: expected two numbers x,y (window pixels) or nothing",
                                  key.c_str(), text.c_str()));
    return std::optional<vec2>(vec2(v[0], v[1]));
}

Result<vec3> vec3Param(const Params& params, const std::string& key) {
    return parseVec3(params.getText(key), key);
}

Result<OrbitCamera> cameraFromParams(const Params& params, float viewportWidth) {
    Result<vec3> eye = vec3Param(params, "eye");
    if (!eye) return eye.error();
    Result<vec3> center = vec3Param(params, "center");
    if (!center) return center.error();
    Result<vec3> up = vec3Param(params, "up");
    if (!up) return up.error();
    if (length(*eye - *center) == 0.0f)
        return Error("eye and center are the same point: the view direction is undefined");
    if (length(cross(*center - *eye, *up)) == 0.0f)
        return Error("up is parallel to the view direction (or zero)");
    OrbitCamera camera(viewportWidth);
    camera.eye = *eye;
    camera.center = *center;
    camera.up = *up;
    return camera;
}

std::unique_ptr<LegacyGL> makeDemoGL(Framebuffer& fb, std::unique_ptr<LegacyShader> shader) {
    auto gl = std::make_unique<LegacyGL>(fb, std::move(shader));
    gl->addUniform("modelview", UniformType::Mat4);
    gl->addUniform("projection", UniformType::Mat4);
    gl->addVertexAttribute("color", 3);
    return gl;
}

mat4& modelview(LegacyGL& gl) { return gl.uniform("modelview").as<mat4>(); }

void setProjectionAndCamera(LegacyGL& gl, float fovyRadians, float zNear, float zFar,
                            const OrbitCamera& camera) {
    const Viewport& vp = gl.state().viewport;
    const float aspect = float(vp.width) / float(vp.height);
    gl.uniform("projection").as<mat4>() = perspectiveRadians(fovyRadians, aspect, zNear, zFar);
    modelview(gl) = camera.lookAt();
}

namespace {

LegacyGL::Mode modeOf(Topology t) {
    switch (t) {
        case Topology::Points:
            return LegacyGL::Mode::Points;
        case Topology::Lines:
            return LegacyGL::Mode::Lines;
        case Topology::LineStrip:
            return LegacyGL::Mode::LineStrip;
        case Topology::LineLoop:
            return LegacyGL::Mode::LineLoop;
        case Topology::Triangles:
            return LegacyGL::Mode::Triangles;
        case Topology::TriangleStrip:
            return LegacyGL::Mode::TriangleStrip;
        case Topology::TriangleFan:
            return LegacyGL::Mode::TriangleFan;
        case Topology::Quads:
            return LegacyGL::Mode::Quads;
        case Topology::QuadStrip:
        case Topology::Polygon:
            break;  // drawutil geometry never uses these
    }
    return LegacyGL::Mode::Triangles;
}

}  // namespace

void drawGeometry(LegacyGL& gl, const drawutil::DrawGeometry& g) {
    const bool quads = !g.quads.empty();
    const std::vector<uint32_t>& order = quads ? g.quads : g.indices;
    gl.begin(quads ? LegacyGL::Mode::Quads : modeOf(g.topology));
    for (uint32_t i : order) {
        if (!g.colors.empty()) gl.color(g.colors[i]);
        gl.vertex(g.positions[i]);
    }
    gl.end();
}

void fillAndLine(LegacyGL& gl, const drawutil::DrawGeometry& fill,
                 const drawutil::DrawGeometry& line, const vec3& fillColor, const vec3& lineColor) {
    gl.enable(LegacyGL::Cap::PolygonOffsetFill);
    gl.color(fillColor);
    drawGeometry(gl, fill);
    gl.disable(LegacyGL::Cap::PolygonOffsetFill);
    gl.color(lineColor);
    drawGeometry(gl, line);
}

void copyColor(const Framebuffer& from, Framebuffer& to) {
    CHECK_EQ(from.width(), to.width());
    CHECK_EQ(from.height(), to.height());
    for (int y = 0; y < from.height(); ++y)
        std::memcpy(to.colorRow(y), const_cast<Framebuffer&>(from).colorRow(y),
                    size_t(from.width()) * 4);
}

Rect panelRect(const Framebuffer& fb, int col, int row, int cols, int rows) {
    const int x0 = fb.width() * col / cols, x1 = fb.width() * (col + 1) / cols;
    // Row 0 at the top: window y counts from the bottom.
    const int yTop0 = fb.height() * row / rows, yTop1 = fb.height() * (row + 1) / rows;
    return {x0, fb.height() - yTop1, x1 - x0, yTop1 - yTop0};
}

void beginPanel(LegacyGL& gl, const Rect& r, const vec4& clearColor) {
    gl.viewport(r.x, r.y, r.width, r.height);
    gl.state().scissor = r;
    gl.enable(LegacyGL::Cap::ScissorTest);
    gl.clearColor(clearColor);
    gl.clear(true, true);
}

ivec2 panelTopLeft(const Framebuffer& fb, const Rect& r) {
    return {r.x, fb.height() - (r.y + r.height)};
}

CatalogEntry lectureEntry(std::string name, std::string title, std::string explanation) {
    CatalogEntry e;
    e.name = std::move(name);
    e.title = std::move(title);
    e.explanation = std::move(explanation);
    e.section = "lecture";
    e.defaultWidth = CanvasWidth;
    e.defaultHeight = CanvasHeight;
    return e;
}

}  // namespace sgl::lecture
