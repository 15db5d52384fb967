// SPDX-License-Identifier: MIT
// The per-build entry points of builtin_lanes.inc (one namespace per instruction-set build,
// chosen by builtin_programs.cpp from util/simd_target.h).
#pragma once

#include <cstdint>

#include "shader/shader.h"

namespace sgl {

class BlinnPhongProgram;

/// A whole shininess up to this is raised by exact binary powering: in double, each product
/// adds at most 2^-53 relative error and a squaring doubles the error it squares, so the result
/// is within about n 2^-53 (below 2^-42) of x^n, far inside float's half ulp (2^-24), and the
/// one rounding to float is the correctly rounded x^n except for values that close to a rounding
/// boundary (glibc's powf, within 0.82 ulp, can be one ulp off). Shininess is usually whole.
constexpr uint32_t MaxWholeExponent = 1024;

/// Which built-in vertex stage vertexLanes runs: gl_Position only (ConstantColorProgram,
/// DepthViewProgram), GouraudLambertProgram's, or BlinnPhongProgram's.
enum class VertexStage { Position, Lambert, Phong };

/// The attributes of a batch of vertices as the lanes read them: component c of vertex
/// k < MaxVertexBatch at [c][k] (entries past the batch's count are padding, finite).
struct VertexLaneBatch {
    alignas(64) float position[4][MaxVertexBatch];  ///< x, y, z, w
    alignas(64) float normal[3][MaxVertexBatch];
    alignas(64) float color[4][MaxVertexBatch];
};

/// Fetches the first `Components` (3 or 4) components of attribute `a` for indices[0 .. count)
/// into `out` (the entries past `count` repeat vertex 0, so every lane computes on finite values).
template <int Components>
void fetchLanes(const AttribArray& a, const uint32_t* indices, int count,
                float (*out)[MaxVertexBatch]);

/// The uniforms vertexLanes reads, as plain floats (the lane builds call no inline function of
/// the math headers, which the linker could otherwise take from an AVX build for every caller):
/// matrices column-major as math/mat.h stores them.
struct VertexLaneInput {
    float clipFromObject[16], eyeFromObject[16], eyeNormalFromObject[9];
    float lightPosition[3], lightIntensity;
    float ka[3], kd[3];
};

/// GL's fixed-function vertex stage (GL 1.5 §2.14.1) in the configurations
/// gl::FixedFunctionProgram hands to litVertexLanes: unlit, or lit with the front colour only,
/// no spot light, no specular term and no colour material; no texture coordinate or fog. Per-light
/// products are computed once by the caller as its vertex() computes them per vertex (the same
/// floats).
struct LitVertexInput {
    struct Light {
        bool positional;
        float position[3];   ///< positional: position.xyz / position.w
        float direction[3];  ///< directional: normalize(position.xyz)
        float attenuation[3];
        float ambient[3];  ///< material ambient * light ambient
        float diffuse[3];  ///< material diffuse * light diffuse
    };
    float clipFromObject[16], eyeFromObject[16], normalFromObject[9];
    /// GL_LIGHTING: off, the primary colour is the batch's colour clamped to [0, 1], and
    /// nothing below is read (nor the batch's normals).
    bool lighting;
    bool normalize;  ///< GL_NORMALIZE, else the normal is scaled by `rescale`
    float rescale;
    float base[3];  ///< emission + material ambient * model ambient
    float alpha;    ///< clamp(material diffuse alpha, 0, 1)
    int lights;     ///< enabled lights, in order
    Light light[8];
};

/// litVertexLanes of the build util/simd_target.h selects (builtin_programs.cpp).
void litVertices(const LitVertexInput& in, const VertexLaneBatch& batch, int count, VertexOut* out);

// Writes gl_FragColor of quads[0 .. count) as BlinnPhongProgram::fragment does (or, for
// blinnPhongQuadsRgba8, its RGBA8 bytes as floatToUnorm8 gives them into rgba, and those of
// the lanes for blinnPhongLanesRgba8: rgba must hold MaxLaneBatch words); writes
// out[0 .. count) as the `stage` program's vertex() does; writes out[0 .. count)'s
// gl_Position and primary colour (varyings 0-3) as FixedFunctionProgram::vertex does.
namespace simd_vector {
void blinnPhongQuads(const BlinnPhongProgram& p, FragmentQuad* quads, int count);
void blinnPhongQuadsRgba8(const BlinnPhongProgram& p, FragmentQuad* quads, int count,
                          uint32_t (*rgba)[4]);
void blinnPhongLanesRgba8(const BlinnPhongProgram& p, const FragmentLanes& lanes, uint32_t* rgba);
void vertexLanes(VertexStage stage, const VertexLaneInput& in, const VertexLaneBatch& batch,
                 int count, VertexOut* out);
void litVertexLanes(const LitVertexInput& in, const VertexLaneBatch& batch, int count,
                    VertexOut* out);
}  // namespace simd_vector
namespace simd_avx2 {
void blinnPhongQuads(const BlinnPhongProgram& p, FragmentQuad* quads, int count);
void blinnPhongQuadsRgba8(const BlinnPhongProgram& p, FragmentQuad* quads, int count,
                          uint32_t (*rgba)[4]);
void blinnPhongLanesRgba8(const BlinnPhongProgram& p, const FragmentLanes& lanes, uint32_t* rgba);
void vertexLanes(VertexStage stage, const VertexLaneInput& in, const VertexLaneBatch& batch,
                 int count, VertexOut* out);
void litVertexLanes(const LitVertexInput& in, const VertexLaneBatch& batch, int count,
                    VertexOut* out);
}  // namespace simd_avx2
namespace simd_avx512 {
void blinnPhongQuads(const BlinnPhongProgram& p, FragmentQuad* quads, int count);
void blinnPhongQuadsRgba8(const BlinnPhongProgram& p, FragmentQuad* quads, int count,
                          uint32_t (*rgba)[4]);
void blinnPhongLanesRgba8(const BlinnPhongProgram& p, const FragmentLanes& lanes, uint32_t* rgba);
void vertexLanes(VertexStage stage, const VertexLaneInput& in, const VertexLaneBatch& batch,
                 int count, VertexOut* out);
void litVertexLanes(const LitVertexInput& in, const VertexLaneBatch& batch, int count,
                    VertexOut* out);
}  // namespace simd_avx512

}  // namespace sgl
