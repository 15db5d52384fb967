// SPDX-License-Identifier: MIT
// Shared pieces of the lecture demos (app/lecture_*.cpp): the demos' constants, parameter
// specs and parsing (camera eye/center/up as "x,y,z" text), the LegacyGL setup every demo
// shares, and drawutil geometry drawn through legacygl. Nothing here is a catalog entry.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/catalog.h"
#include "math/mat.h"
#include "math/vec.h"
#include "scene/camera.h"
#include "scene/drawutil.h"
#include "scene/legacygl.h"

namespace sgl::lecture {

/// Canvas of every legacygl demo, pixels.
constexpr int CanvasWidth = 640, CanvasHeight = 480;
/// mat4.perspective(..., Math.PI / 6, ...): the demos' vertical field of view, radians.
constexpr float DemoFovyRadians = Pi / 6.0f;
/// The demos' fill colour (0, 0.7, 1).
constexpr vec3 DemoBlue{0.0f, 0.7f, 1.0f};

// ---- Parameter specs ----
ParamSpec floatParam(std::string name, std::string description, double def, double min, double max);
ParamSpec intParam(std::string name, std::string description, int def, int min, int max);
ParamSpec boolParam(std::string name, std::string description, bool def);
ParamSpec textParam(std::string name, std::string description, std::string def);
ParamSpec choiceParam(std::string name, std::string description, std::string def,
                      std::vector<std::string> choices);
/// "x,y,z" with %g numbers.
std::string formatVec3(const vec3& v);
/// The orbit camera's eye, center and up as Text parameters "x,y,z" (world space): the
/// demos' mouse trackball, pan and zoom become these.
void addCameraParams(std::vector<ParamSpec>& specs, const vec3& eye, const vec3& center,
                     const vec3& up);

// ---- Parameter parsing ----
/// Parses "x,y,z" (three finite numbers, blanks allowed around them); the error names `key`.
Result<vec3> parseVec3(const std::string& text, const std::string& key);
/// Parses "x,y" or "" (nullopt); the error names `key`.
Result<std::optional<vec2>> parseOptionalVec2(const std::string& text, const std::string& key);
Result<vec3> vec3Param(const Params& params, const std::string& key);
/// The camera from addCameraParams' parameters, for a viewport `viewportWidth` wide.
Result<OrbitCamera> cameraFromParams(const Params& params, float viewportWidth);

// ---- Drawing ----
/// get_legacygl with the demos' registrations: uniforms "modelview" and "projection"
/// (Matrix4f), attribute "color" (3). `shader` null means the demos' colour shader.
std::unique_ptr<LegacyGL> makeDemoGL(Framebuffer& fb,
                                     std::unique_ptr<LegacyShader> shader = nullptr);
/// mat4.perspective(projection, fovy, aspect of the viewport, near, far) and
/// camera.lookAt(modelview).
void setProjectionAndCamera(LegacyGL& gl, float fovyRadians, float zNear, float zFar,
                            const OrbitCamera& camera);
/// legacygl.uniforms.modelview.value.
mat4& modelview(LegacyGL& gl);

/// Draws drawutil geometry through legacygl the way drawutil.js does: with the current colour
/// (or the geometry's own colours, which then stay current), QUADS fills as legacygl QUADS.
void drawGeometry(LegacyGL& gl, const drawutil::DrawGeometry& g);
/// drawutil.js's fill_and_line(drawfunc, fill, line) as the 2015 demos use it: the fill with
/// POLYGON_OFFSET_FILL on, then the outline in `lineColor` with it off.
void fillAndLine(LegacyGL& gl, const drawutil::DrawGeometry& fill,
                 const drawutil::DrawGeometry& line, const vec3& fillColor, const vec3& lineColor);

/// Copies `from`'s colour into `to` (same size), e.g. after drawing into a framebuffer of
/// another depth format.
void copyColor(const Framebuffer& from, Framebuffer& to);

/// The rectangle of panel (col, row) of a cols x rows grid over fb (row 0 at the top), window
/// pixels; widths and heights differ by at most a pixel.
Rect panelRect(const Framebuffer& fb, int col, int row, int cols, int rows);
/// Restricts gl's viewport and scissor to `r` and clears it (colour and depth).
void beginPanel(LegacyGL& gl, const Rect& r, const vec4& clearColor);
/// The top-left corner of `r` in image pixels (origin top left), for drawText.
ivec2 panelTopLeft(const Framebuffer& fb, const Rect& r);

/// A catalog entry of the lecture section at the demos' 640x480 canvas size.
CatalogEntry lectureEntry(std::string name, std::string title, std::string explanation);

}  // namespace sgl::lecture
