// SPDX-License-Identifier: MIT
// The fixed-function state of one draw: everything between the programmable stages that GL
// exposes through glViewport, glDepthFunc, glBlendFunc, glCullFace, ... raster/ never sees GL
// enums; gl/ translates them into these types.
#pragma once

#include <cstdint>

#include "math/vec.h"

namespace sgl {

enum class Topology : uint8_t {
    Points,
    Lines,
    LineStrip,
    LineLoop,
    Triangles,
    TriangleStrip,
    TriangleFan,
    // The classic GL polygons, split into triangles whose inner edges are flagged so that
    // polygon modes LINE and POINT draw only the outline (GL 1.5 §2.6.1, §3.5.4).
    Quads,      ///< independent quads v0 v1 v2 v3
    QuadStrip,  ///< quad k is v(2k) v(2k+1) v(2k+3) v(2k+2)
    Polygon,    ///< one convex polygon
};

enum class IndexType : uint8_t { None, UInt8, UInt16, UInt32 };

/// Comparison for the depth test: the fragment passes when `fragment OP stored` holds.
enum class CompareFunc : uint8_t { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };

/// Evaluates `a OP b` (the depth test on keys, GL's alpha test on floats).
template <typename T>
constexpr bool compare(CompareFunc f, T a, T b) {
    switch (f) {
        case CompareFunc::Never: return false;
        case CompareFunc::Less: return a < b;
        case CompareFunc::Equal: return a == b;
        case CompareFunc::LessEqual: return a <= b;
        case CompareFunc::Greater: return a > b;
        case CompareFunc::NotEqual: return a != b;
        case CompareFunc::GreaterEqual: return a >= b;
        case CompareFunc::Always: return true;
    }
    return false;
}

enum class CullMode : uint8_t { None, Front, Back, FrontAndBack };
enum class FrontFace : uint8_t { CCW, CW };  ///< orientation in window coordinates (y up)
enum class PolygonMode : uint8_t { Fill, Line, Point };
enum class ProvokingVertex : uint8_t { Last, First };  ///< GL's default is Last

enum class BlendFactor : uint8_t {
    Zero, One,
    SrcColor, OneMinusSrcColor, DstColor, OneMinusDstColor,
    SrcAlpha, OneMinusSrcAlpha, DstAlpha, OneMinusDstAlpha,
    ConstantColor, OneMinusConstantColor, ConstantAlpha, OneMinusConstantAlpha,
    SrcAlphaSaturate,
};
enum class BlendEquation : uint8_t { Add, Subtract, ReverseSubtract, Min, Max };

/// How clip-space z maps to NDC depth: GL's default [-1, 1], or [0, 1] (glClipControl's
/// GL_ZERO_TO_ONE), which reversed-Z with D32F needs to keep float precision.
enum class ClipDepth : uint8_t { NegativeOneToOne, ZeroToOne };

struct Viewport {
    int x = 0, y = 0, width = 0, height = 0;  ///< window pixels
    float depthNear = 0.0f, depthFar = 1.0f;   ///< glDepthRange, each clamped to [0, 1]
};

struct Rect {
    int x = 0, y = 0, width = 0, height = 0;  ///< window pixels, origin bottom-left
};

struct PolygonOffset {
    float factor = 0.0f;  ///< times the triangle's max depth slope
    float units = 0.0f;   ///< times the depth format's minimum resolvable difference
    bool fill = false, line = false, point = false;  ///< GL_POLYGON_OFFSET_FILL/LINE/POINT
};

struct BlendState {
    bool enabled = false;
    BlendFactor srcRgb = BlendFactor::One, dstRgb = BlendFactor::Zero;
    BlendFactor srcAlpha = BlendFactor::One, dstAlpha = BlendFactor::Zero;
    BlendEquation eqRgb = BlendEquation::Add, eqAlpha = BlendEquation::Add;
    vec4 constant{0, 0, 0, 0};  ///< glBlendColor
};

/// Everything fixed-function about a draw. The defaults are GL's initial state.
struct PipelineState {
    Viewport viewport;
    ClipDepth clipDepth = ClipDepth::NegativeOneToOne;

    bool scissorTest = false;
    Rect scissor;

    CullMode cull = CullMode::None;
    FrontFace frontFace = FrontFace::CCW;
    PolygonMode polygonModeFront = PolygonMode::Fill;
    PolygonMode polygonModeBack = PolygonMode::Fill;
    PolygonOffset polygonOffset;
    ProvokingVertex provokingVertex = ProvokingVertex::Last;

    float lineWidth = 1.0f;   ///< pixels
    float pointSize = 1.0f;   ///< pixels, unless programPointSize
    bool programPointSize = false;  ///< take the size from VertexOut::gl_PointSize

    bool depthTest = false;
    CompareFunc depthFunc = CompareFunc::Less;
    bool depthWrite = true;

    BlendState blend;
    bool colorWrite[4] = {true, true, true, true};  ///< glColorMask r, g, b, a

    /// Painter's algorithm: the triangles of each draw are drawn farthest first (by the mean
    /// window depth of their vertices) instead of in submission order. Meant to be used with
    /// the depth test off, to show what the Z-buffer fixes.
    bool painterSort = false;
};

}  // namespace sgl
