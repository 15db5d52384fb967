// SPDX-License-Identifier: MIT
#include "osmesa_renderer.h"

// GL 1.4/2.0 entry points (glBlendFuncSeparate, ...) are declared in glext.h, which gl.h
// includes; libOSMesa exports them, so link-time prototypes are fine.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>

#include "util/string_printf.h"

namespace sgl::mesatest {

namespace {

GLenum glTopology(Topology t) {
    switch (t) {
        case Topology::Points: return GL_POINTS;
        case Topology::Lines: return GL_LINES;
        case Topology::LineStrip: return GL_LINE_STRIP;
        case Topology::LineLoop: return GL_LINE_LOOP;
        case Topology::Triangles: return GL_TRIANGLES;
        case Topology::TriangleStrip: return GL_TRIANGLE_STRIP;
        case Topology::TriangleFan: return GL_TRIANGLE_FAN;
        case Topology::Quads: return GL_QUADS;
        case Topology::QuadStrip: return GL_QUAD_STRIP;
        case Topology::Polygon: return GL_POLYGON;
    }
    return GL_POINTS;
}

GLenum glCompare(CompareFunc f) {
    switch (f) {
        case CompareFunc::Never: return GL_NEVER;
        case CompareFunc::Less: return GL_LESS;
        case CompareFunc::Equal: return GL_EQUAL;
        case CompareFunc::LessEqual: return GL_LEQUAL;
        case CompareFunc::Greater: return GL_GREATER;
        case CompareFunc::NotEqual: return GL_NOTEQUAL;
        case CompareFunc::GreaterEqual: return GL_GEQUAL;
        case CompareFunc::Always: return GL_ALWAYS;
    }
    return GL_ALWAYS;
}

GLenum glPolygonModeEnum(PolygonMode m) {
    switch (m) {
        case PolygonMode::Fill: return GL_FILL;
        case PolygonMode::Line: return GL_LINE;
        case PolygonMode::Point: return GL_POINT;
    }
    return GL_FILL;
}

GLenum glBlendFactor(BlendFactor f) {
    switch (f) {
        case BlendFactor::Zero: return GL_ZERO;
        case BlendFactor::One: return GL_ONE;
        case BlendFactor::SrcColor: return GL_SRC_COLOR;
        case BlendFactor::OneMinusSrcColor: return GL_ONE_MINUS_SRC_COLOR;
        case BlendFactor::DstColor: return GL_DST_COLOR;
        case BlendFactor::OneMinusDstColor: return GL_ONE_MINUS_DST_COLOR;
        case BlendFactor::SrcAlpha: return GL_SRC_ALPHA;
        case BlendFactor::OneMinusSrcAlpha: return GL_ONE_MINUS_SRC_ALPHA;
        case BlendFactor::DstAlpha: return GL_DST_ALPHA;
        case BlendFactor::OneMinusDstAlpha: return GL_ONE_MINUS_DST_ALPHA;
        case BlendFactor::ConstantColor: return GL_CONSTANT_COLOR;
        case BlendFactor::OneMinusConstantColor: return GL_ONE_MINUS_CONSTANT_COLOR;
        case BlendFactor::ConstantAlpha: return GL_CONSTANT_ALPHA;
        case BlendFactor::OneMinusConstantAlpha: return GL_ONE_MINUS_CONSTANT_ALPHA;
        case BlendFactor::SrcAlphaSaturate: return GL_SRC_ALPHA_SATURATE;
    }
    return GL_ONE;
}

GLenum glBlendEquationEnum(BlendEquation e) {
    switch (e) {
        case BlendEquation::Add: return GL_FUNC_ADD;
        case BlendEquation::Subtract: return GL_FUNC_SUBTRACT;
        case BlendEquation::ReverseSubtract: return GL_FUNC_REVERSE_SUBTRACT;
        case BlendEquation::Min: return GL_MIN;
        case BlendEquation::Max: return GL_MAX;
    }
    return GL_FUNC_ADD;
}

void enable(GLenum cap, bool on) {
    if (on)
        glEnable(cap);
    else
        glDisable(cap);
}

// Sets every piece of state a draw may change, so that nothing leaks from one scene to the
// next through the reused context.
void applyState(const SceneDraw& d) {
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(d.clipFromEye.data());  // both column-major
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(d.eyeFromObject.data());

    glShadeModel(d.flatShading ? GL_FLAT : GL_SMOOTH);
    enable(GL_DEPTH_TEST, d.depthTest);
    glDepthFunc(glCompare(d.depthFunc));
    glDepthMask(d.depthWrite ? GL_TRUE : GL_FALSE);

    enable(GL_CULL_FACE, d.cull != CullMode::None);
    if (d.cull != CullMode::None)
        glCullFace(d.cull == CullMode::Front  ? GL_FRONT
                   : d.cull == CullMode::Back ? GL_BACK
                                              : GL_FRONT_AND_BACK);
    glFrontFace(d.frontFace == FrontFace::CCW ? GL_CCW : GL_CW);
    glPolygonMode(GL_FRONT, glPolygonModeEnum(d.polygonModeFront));
    glPolygonMode(GL_BACK, glPolygonModeEnum(d.polygonModeBack));

    enable(GL_POLYGON_OFFSET_FILL, d.polygonOffset.fill);
    enable(GL_POLYGON_OFFSET_LINE, d.polygonOffset.line);
    enable(GL_POLYGON_OFFSET_POINT, d.polygonOffset.point);
    glPolygonOffset(d.polygonOffset.factor, d.polygonOffset.units);

    enable(GL_BLEND, d.blend.enabled);
    glBlendFuncSeparate(glBlendFactor(d.blend.srcRgb), glBlendFactor(d.blend.dstRgb),
                        glBlendFactor(d.blend.srcAlpha), glBlendFactor(d.blend.dstAlpha));
    glBlendEquationSeparate(glBlendEquationEnum(d.blend.eqRgb),
                            glBlendEquationEnum(d.blend.eqAlpha));
    glBlendColor(d.blend.constant.x, d.blend.constant.y, d.blend.constant.z, d.blend.constant.w);

    glLineWidth(d.lineWidth);
    glPointSize(d.pointSize);
    enable(GL_SCISSOR_TEST, d.scissorTest);
    glScissor(d.scissor.x, d.scissor.y, d.scissor.width, d.scissor.height);
}

}  // namespace

OsMesaRenderer::~OsMesaRenderer() {
    for (auto& [bits, ctx] : contexts_) OSMesaDestroyContext(ctx);
}

Result<osmesa_context*> OsMesaRenderer::contextFor(int depthBits) {
    if (depthBits != 0 && depthBits != 16 && depthBits != 24)
        return Error(
            stringPrintf("depthBits %d: only 0, 16 and 24 are compared with Mesa "
                         "(Mesa turns a 32-bit request into 24 bits)",
                         depthBits));
    auto it = contexts_.find(depthBits);
    if (it != contexts_.end()) return it->second;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, depthBits, 0, 0, nullptr);
    if (!ctx) return Error(stringPrintf("OSMesaCreateContextExt(depth %d) failed", depthBits));
    contexts_[depthBits] = ctx;
    return ctx;
}

Result<std::string> OsMesaRenderer::rendererName(int depthBits) {
    Result<osmesa_context*> ctx = contextFor(depthBits);
    if (!ctx) return ctx.error();
    color_.assign(16 * 16 * 4, 0);
    if (!OSMesaMakeCurrent(*ctx, color_.data(), GL_UNSIGNED_BYTE, 16, 16))
        return Error("OSMesaMakeCurrent failed");
    const GLubyte* name = glGetString(GL_RENDERER);
    return std::string(name ? reinterpret_cast<const char*>(name) : "(null)");
}

Result<RenderResult> OsMesaRenderer::render(const Scene& scene) {
    Result<osmesa_context*> ctx = contextFor(scene.depthBits);
    if (!ctx) return ctx.error();
    const int w = scene.width, h = scene.height;
    color_.assign(size_t(w) * size_t(h) * 4, 0);
    if (!OSMesaMakeCurrent(*ctx, color_.data(), GL_UNSIGNED_BYTE, w, h))
        return Error(stringPrintf("OSMesaMakeCurrent(%dx%d) failed", w, h));
    OSMesaPixelStore(OSMESA_Y_UP, 1);  // buffer row 0 is the bottom row, as GL window rows
    while (glGetError() != GL_NO_ERROR) {
    }

    // Clear the whole buffer (the scissor test applies to glClear, so switch it off first).
    glViewport(0, 0, w, h);
    glDepthRange(0.0, 1.0);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DITHER);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glClearColor(scene.clearColor.x, scene.clearColor.y, scene.clearColor.z, scene.clearColor.w);
    glClearDepth(scene.clearDepth);
    glClear(GL_COLOR_BUFFER_BIT | (scene.depthBits ? GL_DEPTH_BUFFER_BIT : 0));

    for (const SceneDraw& d : scene.draws) {
        applyState(d);
        glBegin(glTopology(d.topology));
        for (const SceneVertex& v : d.vertices) {
            glColor4f(v.color.x, v.color.y, v.color.z, v.color.w);
            glVertex4f(v.position.x, v.position.y, v.position.z, v.position.w);
        }
        glEnd();
    }
    glFinish();
    if (const GLenum e = glGetError(); e != GL_NO_ERROR)
        return Error(stringPrintf("GL error 0x%04x while rendering", unsigned(e)));

    RenderResult r;
    r.width = w;
    r.height = h;
    r.rgba = color_;
    if (scene.depthBits) {
        // glReadPixels returns rows bottom first. As GL_UNSIGNED_INT, Z16 reads back as
        // raw * 0x10001 and Z24 as (raw << 8) | (raw >> 16), so the top N bits are the raw
        // value (measured, /tmp/mesa_findings.md §3).
        std::vector<GLuint> z(size_t(w) * size_t(h));
        glDisable(GL_SCISSOR_TEST);
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z.data());
        if (const GLenum e = glGetError(); e != GL_NO_ERROR)
            return Error(stringPrintf("GL error 0x%04x reading depth", unsigned(e)));
        GLint bits = 0;
        glGetIntegerv(GL_DEPTH_BITS, &bits);
        if (bits != scene.depthBits)
            return Error(
                stringPrintf("asked OSMesa for %d depth bits, got %d", scene.depthBits, int(bits)));
        r.depth.resize(z.size());
        for (size_t i = 0; i < z.size(); ++i) r.depth[i] = z[i] >> (32 - scene.depthBits);
    }
    return r;
}

}  // namespace sgl::mesatest
