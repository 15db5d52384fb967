// SPDX-License-Identifier: MIT
// The programmable stages as C++ objects, with GLSL-named built-ins. A Program maps one
// vertex's attributes to gl_Position and varyings, and maps a 2x2 quad of interpolated
// varyings to colours. raster/ calls these; a runtime-compiled GLSL program (later) and the
// GL layer's fixed-function pipeline implement the same interface.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>

#include "math/mat.h"
#include "math/vec.h"

namespace sgl {

/// Most varying floats a program may write (GL_MAX_VARYING_FLOATS of GL 2.0 is 32).
constexpr int MaxVaryings = 32;
/// Vertex attribute slots (GL_MAX_VERTEX_ATTRIBS minimum is 16).
constexpr int MaxAttributes = 16;

/// How a varying is interpolated across a primitive (GLSL smooth / flat / noperspective).
enum class Interpolation : uint8_t { Smooth, Flat, NoPerspective };

/// The component type of a vertex attribute array.
enum class AttribType : uint8_t { Float, Double, Int8, UInt8, Int16, UInt16, Int32, UInt32 };

/// One vertex attribute: an array in client memory, or a constant when data is null (GL's
/// current attribute value, e.g. the glColor of a draw without a colour array).
struct AttribArray {
    const void* data = nullptr;
    AttribType type = AttribType::Float;
    int size = 4;          ///< components per vertex, 1..4
    int stride = 0;        ///< bytes between vertices; 0 means tightly packed
    bool normalized = false;  ///< integer types map to [0,1] / [-1,1] (GL 2.1 table 2.9)
    vec4 constant{0, 0, 0, 1};

    /// The attribute of vertex `index` as a vec4, missing components from (0, 0, 0, 1).
    /// Inline for the common cases (a constant; float components), which every vertex of
    /// every draw takes.
    vec4 fetch(uint32_t index) const {
        if (!data) return constant;
        if (type == AttribType::Float && size >= 1 && size <= 4) {
            const size_t step = stride != 0 ? size_t(stride) : size_t(size) * sizeof(float);
            const auto* p = static_cast<const unsigned char*>(data) + size_t(index) * step;
            float f[4] = {0.0f, 0.0f, 0.0f, 1.0f};
            std::memcpy(f, p, size_t(size) * sizeof(float));
            return {f[0], f[1], f[2], f[3]};
        }
        return fetchConverted(index);
    }
    int byteStride() const;

  private:
    vec4 fetchConverted(uint32_t index) const;
};

/// The attribute arrays of a draw. vertexCount bounds every index: primitives that use an
/// index >= vertexCount are dropped (defined behaviour for bad input).
struct VertexAttribs {
    std::array<AttribArray, MaxAttributes> attrib{};
    uint32_t vertexCount = 0;
    /// GL edge flags (glEdgeFlag / glEdgeFlagPointer): x != 0 marks the polygon edge that
    /// starts at the vertex as a boundary edge; polygon modes LINE and POINT draw only
    /// boundary edges and their first vertices. Used by Triangles, Quads and Polygon only.
    AttribArray edgeFlag{.constant = {1, 0, 0, 1}};
};

/// What the vertex stage writes for one vertex. gl_Position is in clip space.
struct VertexOut {
    vec4 gl_Position;
    float gl_PointSize = 1.0f;  ///< pixels; used when the state says the program sets it
    float varyings[MaxVaryings];
};

/// One 2x2 quad of fragments. Lane i is at pixel (x + (i & 1), y + (i >> 1)) in GL window
/// coordinates (origin bottom-left), so lane 1 - lane 0 is d/dx and lane 2 - lane 0 is d/dy.
/// Lanes outside the primitive are helpers: their inputs are extrapolated so derivatives
/// exist, and nothing they output is written.
struct FragmentQuad {
    // Inputs.
    float varyings[MaxVaryings][4];  ///< [component][lane], interpolated per Program::layout
    vec4 gl_FragCoord[4];  ///< window x, y (pixel centres), depth z in [0, 1], w = 1 / clip w
    bool gl_FrontFacing = true;
    int x = 0, y = 0;      ///< window position of lane 0, pixels
    /// Coverage: bit i set when lane i is inside the primitive. Clear bits to discard.
    uint32_t mask = 0;

    // Outputs.
    vec4 gl_FragColor[4];   ///< colour per lane; components are clamped to [0, 1] for RGBA8
    float gl_FragDepth[4];  ///< read only when Program::writesDepth(); preset to gl_FragCoord.z

    bool covered(int lane) const { return (mask >> lane) & 1u; }
    void discard(int lane) { mask &= ~(1u << lane); }
    float varying(int slot, int lane) const { return varyings[slot][lane]; }
    vec2 varying2(int slot, int lane) const {
        return {varyings[slot][lane], varyings[slot + 1][lane]};
    }
    vec3 varying3(int slot, int lane) const {
        return {varyings[slot][lane], varyings[slot + 1][lane], varyings[slot + 2][lane]};
    }
    vec4 varying4(int slot, int lane) const {
        return {varyings[slot][lane], varyings[slot + 1][lane], varyings[slot + 2][lane],
                varyings[slot + 3][lane]};
    }
    /// Screen-space derivatives of a varying component (coarse, as GLSL dFdx/dFdy allow).
    float dFdx(int slot) const { return varyings[slot][1] - varyings[slot][0]; }
    float dFdy(int slot) const { return varyings[slot][2] - varyings[slot][0]; }
};

/// Most quads the rasterizer hands to Program::fragmentQuads at once.
constexpr int MaxQuadBatch = 4;
/// Most fragments the rasterizer hands to Program::fragmentLanesRgba8 at once.
constexpr int MaxLaneBatch = 16;

/// Fragments shaded one per lane, each on its own (Program::shadesLanes): they may be of
/// different primitives and anywhere in the window.
struct FragmentLanes {
    /// varyings[c][i]: component c of lane i, interpolated per Program::layout. MaxLaneBatch
    /// floats of each component are readable; lanes from `count` on are not shaded.
    const float* varyings[MaxVaryings];
    int count = 0;  ///< 1 .. MaxLaneBatch
};
/// Most vertices the vertex stage hands to Program::vertices at once.
constexpr int MaxVertexBatch = 16;

/// The varyings a program writes: how many floats, and how each is interpolated.
struct VaryingLayout {
    int count = 0;
    std::array<Interpolation, MaxVaryings> interpolation{};  ///< Smooth by default

    /// Marks `n` components starting at `slot` with mode `mode`.
    void set(int slot, int n, Interpolation mode) {
        for (int i = 0; i < n; ++i) interpolation[size_t(slot + i)] = mode;
    }
};

/// A fragment stage that only copies interpolated varyings (or constants) to gl_FragColor:
/// gl_FragColor[c] = varying[first + c] for c < count, constant[c] for the rest. A program that
/// describes itself so (Program::directColor) lets the rasterizer compute the colour inline,
/// four lanes at a time, without calling fragment() (issue #5: a tight loop for the built-in
/// programs). The result must be the one fragment() gives.
struct DirectColor {
    int first = 0;  ///< varying slot of the first component taken from varyings
    int count = 0;  ///< components from varyings, 0..4
    vec4 constant{0, 0, 0, 1};
};

/// A shader program. Implementations hold their uniforms as members; raster/ calls vertex()
/// once per unique vertex of a draw and fragment() (or fragmentQuads()) once per 2x2 quad that
/// has coverage.
/// Both are const and may be called from several threads at once.
class Program {
public:
    virtual ~Program() = default;

    virtual VaryingLayout layout() const = 0;
    /// Reads vertex `index` from `in`, writes out.gl_Position and out.varyings[0..count).
    virtual void vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const = 0;
    /// vertex() for indices[0 .. count) into out[0 .. count), 1 <= count <= MaxVertexBatch;
    /// each out[k] arrives as vertex() would receive it. A program may shade them together
    /// (wider SIMD), with the results vertex() gives each. (Out of line, as fragmentQuads.)
    virtual void vertices(const VertexAttribs& in, const uint32_t* indices, int count,
                          VertexOut* out) const;
    /// Writes quad.gl_FragColor for the covered lanes; may clear quad.mask bits (discard).
    virtual void fragment(FragmentQuad& quad) const = 0;
    /// fragment() on each of quads[0 .. count), 1 <= count <= MaxQuadBatch: quads of one
    /// primitive that do not overlap. A program may shade them together (wider SIMD), with the
    /// results fragment() gives each.
    /// (Defined out of line in shader.cpp: an inline definition would be emitted by every SIMD
    /// build of the kernel that calls it; tests/raster/check_kernel_symbols.sh.)
    virtual void fragmentQuads(FragmentQuad* quads, int count) const;
    /// fragmentQuads for a rasterizer that stores RGBA8 without blending: either shades the
    /// quads as fragmentQuads does and returns false (the default), or leaves gl_FragColor
    /// unwritten, sets rgba[q][i] to the bytes of the gl_FragColor fragment() gives lane i
    /// of quad q (r, g, b, a in bytes 0-3 of the little-endian word, each 0 for NaN and
    /// c <= 0, 255 for c >= 1, else nearbyint(c * 255): floatToUnorm8 of math/vec.h)
    /// and returns true. Either way quads[q].mask is fragment()'s.
    virtual bool fragmentQuadsRgba8(FragmentQuad* quads, int count, uint32_t (*rgba)[4]) const;
    /// True when the colour fragment() gives a lane depends on that lane's varyings alone: it
    /// reads no derivative, gl_FragCoord, gl_FrontFacing or window position, never discards
    /// and writes no depth. The rasterizer may then shade only the fragment that each pixel
    /// keeps, after the others are hidden, through fragmentLanesRgba8, and never call
    /// fragment() (raster/tile_rasterizer.h, deferred shading).
    virtual bool shadesLanes() const { return false; }
    /// For a program that shadesLanes(): sets rgba[i] to the RGBA8 bytes (as
    /// fragmentQuadsRgba8's) of the colour fragment() gives lane i, for i < lanes.count;
    /// `rgba` has room for MaxLaneBatch words, and those past the count may be written too.
    /// The default shades the lanes as quads through fragmentQuadsRgba8.
    virtual void fragmentLanesRgba8(const FragmentLanes& lanes, uint32_t* rgba) const;

    /// True when fragment() writes gl_FragDepth (disables early depth testing).
    virtual bool writesDepth() const { return false; }
    /// True when fragment() may discard (clear mask bits).
    virtual bool mayDiscard() const { return false; }
    /// False when fragment() never reads gl_FragCoord, so the rasterizer may leave it unset
    /// (a saving per quad for the built-in programs).
    virtual bool readsFragCoord() const { return true; }
    /// Fills `out` and returns true when fragment() is exactly a DirectColor (no discard, no
    /// depth, no other input); the rasterizer may then skip fragment().
    virtual bool directColor(DirectColor& out) const {
        (void)out;
        return false;
    }
};

}  // namespace sgl
