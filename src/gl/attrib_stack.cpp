// SPDX-License-Identifier: MIT
// glPushAttrib / glPopAttrib and glPushClientAttrib / glPopClientAttrib (GL 1.5 §6.1.14,
// table 6.3 gives which state each group holds). A push copies the state; a pop restores only
// the groups its push named. Groups with no state in softgl (accumulation, stencil,
// evaluators, pixel modes, polygon stipple) are accepted and restore nothing.
#include "gl/attrib_stack.h"

namespace sgl::gl {

void Context::pushAttrib(GLbitfield mask) {
    if (!outside()) return;
    if (int(attribStack_.size()) >= MaxAttribStackDepth) return setError(GL_STACK_OVERFLOW);
    AttribFrame f;
    f.mask = mask;
    f.color = current_.color, f.texCoord = current_.texCoord, f.normal = current_.normal,
    f.edgeFlag = current_.edgeFlag != 0.0f;
    f.state = state_;
    f.lineWidth = lineWidth_, f.pointSize = pointSize_;
    f.cullEnabled = cullEnabled_, f.cullFace = cullFace_, f.frontFace = frontFace_;
    f.depthFunc = depthFunc_;
    f.blendSrcRgb = blendSrcRgb_, f.blendDstRgb = blendDstRgb_;
    f.blendSrcAlpha = blendSrcAlpha_, f.blendDstAlpha = blendDstAlpha_, f.blendEq = blendEq_;
    f.polygonModeFront = polygonModeFront_, f.polygonModeBack = polygonModeBack_;
    f.shadeModel = shadeModel_;
    f.alphaTest = alphaTest_, f.alphaFunc = alphaFunc_, f.alphaRef = alphaRef_;
    f.inertCaps = inertCaps_, f.hints = hints_;
    f.lighting = lighting_, f.fog = fog_, f.texture2D = texture2D_;
    f.matrixMode = matrixMode_, f.clearColor = clearColor_, f.clearDepth = clearDepth_;
    f.listBase = listBase_;
    attribStack_.push_back(std::move(f));
}

void Context::popAttrib() {
    if (!outside()) return;
    if (attribStack_.empty()) return setError(GL_STACK_UNDERFLOW);
    const AttribFrame f = std::move(attribStack_.back());
    attribStack_.pop_back();
    const GLbitfield m = f.mask;
    const PipelineState& s = f.state;
    auto inert = [&](GLenum cap) {
        if (auto it = f.inertCaps.find(cap); it != f.inertCaps.end()) inertCaps_[cap] = it->second;
    };
    if (m & GL_CURRENT_BIT) {
        current_.color = f.color, current_.texCoord = f.texCoord, current_.normal = f.normal,
        current_.edgeFlag = f.edgeFlag ? 1.0f : 0.0f;
    }
    if (m & GL_POINT_BIT) {
        state_.pointSize = s.pointSize;
        pointSize_ = f.pointSize;
        inert(GL_POINT_SMOOTH);
    }
    if (m & GL_LINE_BIT) {
        state_.lineWidth = s.lineWidth;
        lineWidth_ = f.lineWidth;
        inert(GL_LINE_SMOOTH);
        inert(GL_LINE_STIPPLE);
    }
    if (m & GL_POLYGON_BIT) {
        cullEnabled_ = f.cullEnabled, cullFace_ = f.cullFace, frontFace_ = f.frontFace;
        polygonModeFront_ = f.polygonModeFront, polygonModeBack_ = f.polygonModeBack;
        state_.polygonModeFront = s.polygonModeFront, state_.polygonModeBack = s.polygonModeBack;
        state_.polygonOffset = s.polygonOffset;
        inert(GL_POLYGON_SMOOTH);
        inert(GL_POLYGON_STIPPLE);
    }
    if (m & GL_LIGHTING_BIT) {
        lighting_ = f.lighting;
        shadeModel_ = f.shadeModel;
    }
    if (m & GL_FOG_BIT) fog_ = f.fog;
    if (m & GL_DEPTH_BUFFER_BIT) {
        state_.depthTest = s.depthTest, state_.depthFunc = s.depthFunc;
        state_.depthWrite = s.depthWrite;
        depthFunc_ = f.depthFunc, clearDepth_ = f.clearDepth;
    }
    if (m & GL_STENCIL_BUFFER_BIT) inert(GL_STENCIL_TEST);
    if (m & GL_VIEWPORT_BIT) state_.viewport = s.viewport;
    if (m & GL_TRANSFORM_BIT) {
        matrixMode_ = f.matrixMode;
        lighting_.normalize = f.lighting.normalize;
        lighting_.rescaleNormal = f.lighting.rescaleNormal;
        for (GLenum p = GL_CLIP_PLANE0; p <= GL_CLIP_PLANE5; ++p) inert(p);
    }
    if (m & GL_COLOR_BUFFER_BIT) {
        alphaTest_ = f.alphaTest, alphaFunc_ = f.alphaFunc, alphaRef_ = f.alphaRef;
        state_.blend = s.blend;
        blendSrcRgb_ = f.blendSrcRgb, blendDstRgb_ = f.blendDstRgb;
        blendSrcAlpha_ = f.blendSrcAlpha, blendDstAlpha_ = f.blendDstAlpha, blendEq_ = f.blendEq;
        for (int k = 0; k < 4; ++k) state_.colorWrite[k] = s.colorWrite[k];
        clearColor_ = f.clearColor;
        inert(GL_DITHER);
        inert(GL_COLOR_LOGIC_OP);
        inert(GL_INDEX_LOGIC_OP);
    }
    if (m & GL_HINT_BIT) hints_ = f.hints;
    if (m & GL_SCISSOR_BIT) {
        state_.scissorTest = s.scissorTest;
        state_.scissor = s.scissor;
    }
    if (m & GL_LIST_BIT) listBase_ = f.listBase;
    // GL_TEXTURE_BIT: the enable; bindings, parameters and the environment are not saved yet
    // (docs/GL.md).
    if (m & GL_TEXTURE_BIT) texture2D_ = f.texture2D;
    if (m & GL_ENABLE_BIT) {
        state_.depthTest = s.depthTest;
        cullEnabled_ = f.cullEnabled;
        state_.blend.enabled = s.blend.enabled;
        state_.scissorTest = s.scissorTest;
        state_.polygonOffset.fill = s.polygonOffset.fill;
        state_.polygonOffset.line = s.polygonOffset.line;
        state_.polygonOffset.point = s.polygonOffset.point;
        alphaTest_ = f.alphaTest;
        lighting_.enabled = f.lighting.enabled;
        for (int i = 0; i < MaxLights; ++i)
            lighting_.lights[size_t(i)].enabled = f.lighting.lights[size_t(i)].enabled;
        lighting_.colorMaterial = f.lighting.colorMaterial;
        lighting_.normalize = f.lighting.normalize;
        lighting_.rescaleNormal = f.lighting.rescaleNormal;
        fog_.enabled = f.fog.enabled;
        texture2D_ = f.texture2D;
        inertCaps_ = f.inertCaps;
    }
}

void Context::pushClientAttrib(GLbitfield mask) {
    if (!outside()) return;
    if (int(clientAttribStack_.size()) >= MaxAttribStackDepth) return setError(GL_STACK_OVERFLOW);
    ClientAttribFrame f;
    f.mask = mask;
    f.pixelStore = pixelStore_;
    f.arrays = arrays_;
    f.arrayBuffer = arrayBuffer_, f.elementArrayBuffer = elementArrayBuffer_;
    clientAttribStack_.push_back(f);
}

void Context::popClientAttrib() {
    if (!outside()) return;
    if (clientAttribStack_.empty()) return setError(GL_STACK_UNDERFLOW);
    const ClientAttribFrame f = clientAttribStack_.back();
    clientAttribStack_.pop_back();
    if (f.mask & GL_CLIENT_PIXEL_STORE_BIT) pixelStore_ = f.pixelStore;
    if (f.mask & GL_CLIENT_VERTEX_ARRAY_BIT) {
        // A buffer deleted since the push cannot come back: its arrays stay orphaned.
        auto alive = [&](GLuint b) { return b == 0 || buffers_.count(b) != 0; };
        arrays_ = f.arrays;
        for (ClientArray* a : arrays_.all())
            if (!alive(a->buffer)) {
                a->buffer = 0;
                a->orphaned = true;
            }
        arrayBuffer_ = alive(f.arrayBuffer) ? f.arrayBuffer : 0;
        elementArrayBuffer_ = alive(f.elementArrayBuffer) ? f.elementArrayBuffer : 0;
    }
}

}  // namespace sgl::gl
