// SPDX-License-Identifier: MIT
// The scene description that the Mesa comparison tests render twice, once through OSMesa
// (osmesa_renderer.h, the reference) and once through softgl (softgl_renderer.h), and the
// rendered result both return. Plain data for tests only; it reuses raster/state.h's enums so
// that both renderers read the same words.
#pragma once

#include <cstdint>
#include <vector>

#include "math/mat.h"
#include "math/vec.h"
#include "raster/state.h"
#include "util/image.h"

namespace sgl::mesatest {

/// One vertex: an object-space position (clip space when both matrices are the identity)
/// and a colour in [0, 1].
struct SceneVertex {
    vec4 position{0, 0, 0, 1};
    vec4 color{1, 1, 1, 1};
};

/// One draw call and the fixed-function state it runs with. The viewport is always the whole
/// framebuffer and the depth range [0, 1].
struct SceneDraw {
    Topology topology = Topology::Triangles;
    std::vector<SceneVertex> vertices;
    mat4 clipFromEye;    ///< GL_PROJECTION; the identity by default
    mat4 eyeFromObject;  ///< GL_MODELVIEW; the identity by default

    bool flatShading = false;  ///< glShadeModel(GL_FLAT); the last vertex provokes
    bool depthTest = false;
    CompareFunc depthFunc = CompareFunc::Less;
    bool depthWrite = true;
    CullMode cull = CullMode::None;
    FrontFace frontFace = FrontFace::CCW;
    PolygonMode polygonModeFront = PolygonMode::Fill;
    PolygonMode polygonModeBack = PolygonMode::Fill;
    PolygonOffset polygonOffset;
    BlendState blend;
    float lineWidth = 1.0f;  ///< pixels
    float pointSize = 1.0f;  ///< pixels
    bool scissorTest = false;
    Rect scissor;  ///< window pixels, origin bottom-left
};

/// A framebuffer and the draws into it, in order.
struct Scene {
    int width = 64, height = 64;  ///< pixels
    int depthBits = 0;            ///< 0 (no depth buffer), 16 or 24
    vec4 clearColor{0, 0, 0, 0};
    double clearDepth = 1.0;
    std::vector<SceneDraw> draws;
};

/// What a renderer produced.
struct RenderResult {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;    ///< width * height * 4, row 0 at the bottom (GL window rows)
    std::vector<uint32_t> depth;  ///< raw fixed-point values round(z * (2^N - 1)), row 0 at the
                                  ///< bottom; empty without a depth buffer

    const uint8_t* pixel(int x, int y) const {
        return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4];
    }
    uint32_t depthAt(int x, int y) const { return depth[size_t(y) * size_t(width) + size_t(x)]; }

    /// The colour buffer as an Image (top row first, for writePng).
    Image toImage() const {
        Image img(width, height);
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x)
                for (int k = 0; k < 4; ++k) img.pixel(x, height - 1 - y)[k] = pixel(x, y)[k];
        return img;
    }
};

}  // namespace sgl::mesatest
