// SPDX-License-Identifier: MIT
#include "softgl_renderer.h"

#include <vector>

#include "shader/builtin_programs.h"
#include "util/string_printf.h"

namespace sgl::mesatest {

PipelineState SoftglRenderer::pipelineState(const SceneDraw& d, int w, int h) {
    PipelineState s;
    s.viewport = Viewport{0, 0, w, h, 0.0f, 1.0f};
    s.depthTest = d.depthTest;
    s.depthFunc = d.depthFunc;
    s.depthWrite = d.depthWrite;
    s.cull = d.cull;
    s.frontFace = d.frontFace;
    s.polygonModeFront = d.polygonModeFront;
    s.polygonModeBack = d.polygonModeBack;
    s.polygonOffset = d.polygonOffset;
    s.blend = d.blend;
    s.lineWidth = d.lineWidth;
    s.pointSize = d.pointSize;
    s.scissorTest = d.scissorTest;
    s.scissor = d.scissor;
    s.provokingVertex = ProvokingVertex::Last;  // glShadeModel(GL_FLAT) uses the last vertex
    return s;
}

Result<RenderResult> SoftglRenderer::render(const Scene& scene) {
    DepthFormat format = DepthFormat::None;
    switch (scene.depthBits) {
        case 0: break;
        case 16: format = DepthFormat::D16; break;
        case 24: format = DepthFormat::D24S8; break;
        default: return Error(stringPrintf("depthBits %d: use 0, 16 or 24", scene.depthBits));
    }
    Result<Framebuffer> created = Framebuffer::create(scene.width, scene.height, format);
    if (!created) return created.error();
    Framebuffer& fb = *created;
    fb.clearColor(scene.clearColor);
    if (format != DepthFormat::None) fb.clearDepth(scene.clearDepth);

    std::vector<vec4> positions, colors;
    for (const SceneDraw& d : scene.draws) {
        positions.clear();
        colors.clear();
        for (const SceneVertex& v : d.vertices) {
            positions.push_back(v.position);
            colors.push_back(v.color);
        }
        VertexAttribs attribs;
        attribs.vertexCount = uint32_t(d.vertices.size());
        attribs.attrib[attrib::Position].data = positions.data();
        attribs.attrib[attrib::Position].size = 4;
        attribs.attrib[attrib::Color].data = colors.data();
        attribs.attrib[attrib::Color].size = 4;
        VertexColorProgram program;
        program.xf = Transforms::from(d.clipFromEye, d.eyeFromObject);
        program.flat = d.flatShading;
        DrawCall call;
        call.topology = d.topology;
        call.count = attribs.vertexCount;
        Result<DrawStats> stats =
            renderer_.draw(fb, pipelineState(d, scene.width, scene.height), program, attribs, call);
        if (!stats) return stats.error();
    }

    RenderResult r;
    r.width = fb.width();
    r.height = fb.height();
    r.rgba.resize(size_t(r.width) * size_t(r.height) * 4);
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x)
            for (int k = 0; k < 4; ++k)
                r.rgba[(size_t(y) * size_t(r.width) + size_t(x)) * 4 + size_t(k)] =
                    fb.color(x, y)[k];
    if (format != DepthFormat::None) {
        r.depth.resize(size_t(r.width) * size_t(r.height));
        for (int y = 0; y < r.height; ++y)
            for (int x = 0; x < r.width; ++x)
                r.depth[size_t(y) * size_t(r.width) + size_t(x)] = fb.depthKey(x, y);
    }
    return r;
}

}  // namespace sgl::mesatest
