// SPDX-License-Identifier: MIT
// The wireframe pipeline of A3 tasks 1-4 (a3_tasks.h): the students' CPU projection (matrix,
// divide by z or w, the skeleton's viewports) and the drawing of the resulting canvas-2D
// segments with the raster line rasterizer.

#include "app/a3_tasks.h"
#include "math/transform.h"
#include "raster/pipeline.h"
#include "scene/a3_geometry.h"
#include "shader/builtin_programs.h"

namespace sgl::a3task {

static_assert(sizeof(vec3) == 3 * sizeof(float), "positions are passed as packed float triples");

WireVertex wireVertex(const vec4& clip, Divide divide) {
    return {clip.x, clip.y, divide == Divide::Z ? clip.z : clip.w};
}

std::optional<std::array<vec2, 2>> divideSegment(const WireVertex& a, const WireVertex& b) {
    // Clip to divisor >= MinDivisor before dividing. x, y and the divisor are all affine in
    // the 3D point, so interpolating them linearly gives the pre-divide values of the 3D
    // point at the cut (the usual homogeneous clipping argument).
    WireVertex p = a, q = b;
    const bool pIn = p.divisor >= MinDivisor, qIn = q.divisor >= MinDivisor;
    if (!pIn && !qIn) return std::nullopt;
    if (!pIn || !qIn) {
        const WireVertex& in = pIn ? p : q;
        const WireVertex& out = pIn ? q : p;
        // in.divisor >= MinDivisor > out.divisor, so the denominator is positive.
        const double t = (double(in.divisor) - MinDivisor) / (double(in.divisor) - out.divisor);
        const WireVertex cut{float(in.x + t * (double(out.x) - in.x)),
                             float(in.y + t * (double(out.y) - in.y)), MinDivisor};
        (pIn ? q : p) = cut;
    }
    return std::array<vec2, 2>{vec2(p.x / p.divisor, p.y / p.divisor),
                               vec2(q.x / q.divisor, q.y / q.divisor)};
}

vec4 task1ClipFromWorld(const vec3& p) {
    // The assignment's matrix [1 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 1 0], written row by row.
    static const float Rows[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0};
    static const mat4 ClipFromWorld = mat4::fromRows(Rows);
    return ClipFromWorld * vec4(p, 1.0f);
}

vec2 task1CanvasFromProjected(const vec2& xy, float width, float height) {
    const float aspect = width / height;
    return {(xy.x + 0.5f) * width, (xy.y + 0.5f / aspect) * width};
}

vec2 task2CanvasFromProjected(const vec2& xy, float width, float height) {
    return {(xy.x + 1.0f) * 0.5f * width, (1.0f - xy.y) * 0.5f * height};
}

namespace {

/// Appends the segments of one line mesh: clip position by `clipOf`, then divide and map by
/// `canvasOf`.
template <typename ClipOf, typename CanvasOf>
void appendSegments(std::span<const vec3> positions, std::span<const uint16_t> indices,
                    Divide divide, ClipOf clipOf, CanvasOf canvasOf,
                    std::vector<CanvasSegment>& out) {
    // Transform each vertex once (A3 transforms per segment end; the result is the same).
    std::vector<WireVertex> projected(positions.size());
    for (size_t i = 0; i < positions.size(); ++i)
        projected[i] = wireVertex(clipOf(positions[i]), divide);
    for (size_t i = 0; i + 1 < indices.size(); i += 2) {
        const std::optional<std::array<vec2, 2>> xy =
            divideSegment(projected[indices[i]], projected[indices[i + 1]]);
        if (xy) out.push_back({canvasOf((*xy)[0]), canvasOf((*xy)[1])});
    }
}

}  // namespace

std::vector<CanvasSegment> task1Segments(float width, float height, Divide divide) {
    std::vector<CanvasSegment> out;
    const auto canvasOf = [&](const vec2& xy) {
        return task1CanvasFromProjected(xy, width, height);
    };
    appendSegments(a3::Task1WireCubePositionsOne, a3::WireCubeIndices, divide, task1ClipFromWorld,
                   canvasOf, out);
    appendSegments(a3::Task1WireCubePositionsTwo, a3::WireCubeIndices, divide, task1ClipFromWorld,
                   canvasOf, out);
    appendSegments(a3::task1SpherePositions(), a3::sphereIndices(), divide, task1ClipFromWorld,
                   canvasOf, out);
    return out;
}

std::vector<CanvasSegment> projectWire(std::span<const WireDraw> draws, const A3Camera& camera,
                                       Divide divide, float width, float height) {
    std::vector<CanvasSegment> out;
    const float aspect = width / height;
    const auto canvasOf = [&](const vec2& xy) {
        return task2CanvasFromProjected(xy, width, height);
    };
    for (const WireDraw& d : draws) {
        const mat4 clipFromModel = camera.clipFromModel(d.worldFromModel, aspect);
        const auto clipOf = [&](const vec3& p) { return clipFromModel * vec4(p, 1.0f); };
        appendSegments(d.positions, d.indices, divide, clipOf, canvasOf, out);
    }
    return out;
}

Status drawCanvasSegments(Framebuffer& fb, std::span<const CanvasSegment> segments) {
    fb.clearColor(vec4(1.0f));
    if (segments.empty()) return Ok{};

    // Canvas pixels to GL window coordinates: the canvas's pixel (i, j) (top-left origin) is
    // the window's pixel (i, H - 1 - j), so a canvas point (u, v) is window (u, H - v).
    const float h = float(fb.height());
    std::vector<float> positions;
    positions.reserve(segments.size() * 6);
    for (const CanvasSegment& s : segments)
        for (const vec2& p : {s.a, s.b}) {
            positions.push_back(p.x);
            positions.push_back(h - p.y);
            positions.push_back(0.0f);
        }

    VertexAttribs attribs;
    attribs.vertexCount = uint32_t(segments.size() * 2);
    attribs.attrib[attrib::Position].data = positions.data();
    attribs.attrib[attrib::Position].size = 3;

    ConstantColorProgram black;
    black.color = vec4(0.0f, 0.0f, 0.0f, 1.0f);
    // Window coordinates in, window coordinates out: x, y in [0, W] x [0, H] map onto the
    // viewport exactly. Lines off the canvas are cut by the pipeline's clipper, as the canvas
    // cuts them; nothing else is clipped.
    black.xf.clipFromObject = ortho2D(0.0f, float(fb.width()), 0.0f, h);

    PipelineState state;
    state.viewport = {0, 0, fb.width(), fb.height()};
    state.lineWidth = 1.0f;

    DrawCall call;
    call.topology = Topology::Lines;
    call.count = attribs.vertexCount;

    Renderer renderer;
    Result<DrawStats> r = renderer.draw(fb, state, black, attribs, call);
    if (!r) return r.error();
    return Ok{};
}

}  // namespace sgl::a3task
