// SPDX-License-Identifier: MIT
// The frames of glPushAttrib / glPushClientAttrib (GL 1.5 §6.1.14, table 6.3): a copy of the
// context state each attribute group covers. Only the groups in `mask` are restored by the
// matching pop. Private to the gl module (context.cpp and attrib_stack.cpp).
#pragma once

#include <map>

#include "gl/context.h"

namespace sgl::gl {

struct Context::AttribFrame {
    GLbitfield mask = 0;
    // GL_CURRENT_BIT
    vec4 color, texCoord;
    vec3 normal;
    bool edgeFlag = true;
    // The groups kept in the raster state (viewport, scissor, depth, blend, colour mask,
    // polygon, line and point state) and the GL enums queries return.
    PipelineState state;
    float lineWidth = 1.0f, pointSize = 1.0f;  // as specified
    bool cullEnabled = false;
    GLenum cullFace = 0, frontFace = 0, depthFunc = 0;
    GLenum blendSrcRgb = 0, blendDstRgb = 0, blendSrcAlpha = 0, blendDstAlpha = 0, blendEq = 0;
    GLenum polygonModeFront = 0, polygonModeBack = 0, shadeModel = 0;
    bool alphaTest = false;
    GLenum alphaFunc = 0;
    float alphaRef = 0.0f;
    std::map<GLenum, bool> inertCaps;
    std::map<GLenum, GLenum> hints;
    LightingState lighting;
    FogState fog;
    bool texture2D = false;
    GLenum matrixMode = 0;
    vec4 clearColor;
    double clearDepth = 1.0;
    GLuint listBase = 0;
};

struct Context::ClientAttribFrame {
    GLbitfield mask = 0;
    PixelStore pixelStore;  // GL_CLIENT_PIXEL_STORE_BIT
    ClientArrays arrays;    // GL_CLIENT_VERTEX_ARRAY_BIT, with the array buffer binding
    GLuint arrayBuffer = 0, elementArrayBuffer = 0;
};

}  // namespace sgl::gl
