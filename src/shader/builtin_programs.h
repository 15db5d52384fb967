// SPDX-License-Identifier: MIT
// The built-in shader programs: constant colour, per-vertex colour, Gouraud Lambert, per-pixel
// Blinn-Phong, depth view and normal view. All read positions from attribute 0; Lambert,
// Blinn-Phong and the normal view read normals from attribute 1; the vertex-colour program
// reads colours from attribute 2. Lights and normals are in eye space.
#pragma once

#include "math/mat.h"
#include "math/vec.h"
#include "shader/shader.h"

namespace sgl {

/// Conventional attribute locations of the built-in programs.
namespace attrib {
constexpr int Position = 0;
constexpr int Normal = 1;
constexpr int Color = 2;
constexpr int TexCoord = 3;
}  // namespace attrib

/// Transform uniforms shared by the built-ins.
struct Transforms {
    mat4 clipFromObject;       ///< projection * view * model
    mat4 eyeFromObject;        ///< view * model
    mat3 eyeNormalFromObject;  ///< normalMatrix(eyeFromObject)

    /// Fills all three from eyeFromObject and clipFromEye; the normal matrix falls back to
    /// mat3(eyeFromObject) when that is singular.
    static Transforms from(const mat4& clipFromEye, const mat4& eyeFromObject);
};

/// A point light with inverse-square falloff: radiance intensity / r^2 at distance r.
struct PointLight {
    vec3 positionEye{0, 0, 0};  ///< eye space
    float intensity = 1.0f;
};

/// Every fragment gets `color`.
class ConstantColorProgram final : public Program {
public:
    Transforms xf;
    vec4 color{1, 1, 1, 1};

    VaryingLayout layout() const override { return {}; }
    void vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const override;
    /// vertex() on a batch, in SIMD lanes (shader/builtin_lanes.inc), with its results.
    void vertices(const VertexAttribs& in, const uint32_t* indices, int count,
                  VertexOut* out) const override;
    void fragment(FragmentQuad& quad) const override;
    bool readsFragCoord() const override { return false; }
    bool directColor(DirectColor& out) const override {
        out = {0, 0, color};
        return true;
    }
};

/// Colour from attribute 2, interpolated (smooth, or flat when `flat`).
class VertexColorProgram final : public Program {
public:
    Transforms xf;
    bool flat = false;

    VaryingLayout layout() const override;
    void vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const override;
    void fragment(FragmentQuad& quad) const override;
    bool readsFragCoord() const override { return false; }
    bool directColor(DirectColor& out) const override {
        out = {0, 4, vec4(0, 0, 0, 1)};
        return true;
    }
};

/// Gouraud shading: per vertex, c = ka + kd * I * max(0, N.L) / r^2, interpolated.
class GouraudLambertProgram final : public Program {
public:
    Transforms xf;
    vec3 ka{0.1f, 0.1f, 0.1f};  ///< ambient colour
    vec3 kd{0.8f, 0.8f, 0.8f};  ///< diffuse reflectance
    PointLight light;

    VaryingLayout layout() const override;
    void vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const override;
    /// vertex() on a batch, in SIMD lanes (shader/builtin_lanes.inc), with its results.
    void vertices(const VertexAttribs& in, const uint32_t* indices, int count,
                  VertexOut* out) const override;
    void fragment(FragmentQuad& quad) const override;
    bool readsFragCoord() const override { return false; }
    bool directColor(DirectColor& out) const override {
        out = {0, 3, vec4(0, 0, 0, 1)};
        return true;
    }
};

/// Per-pixel Blinn-Phong: c = ka + I / r^2 * (kd max(0, N.L) + ks max(0, N.H)^shininess),
/// with N interpolated and renormalised per fragment and H = normalize(L + V).
class BlinnPhongProgram final : public Program {
public:
    Transforms xf;
    vec3 ka{0.1f, 0.1f, 0.1f};
    vec3 kd{0.8f, 0.8f, 0.8f};
    vec3 ks{0.4f, 0.4f, 0.4f};
    float shininess = 60.0f;
    PointLight light;

    VaryingLayout layout() const override;
    void vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const override;
    /// vertex() on a batch, in SIMD lanes (shader/builtin_lanes.inc), with its results.
    void vertices(const VertexAttribs& in, const uint32_t* indices, int count,
                  VertexOut* out) const override;
    void fragment(FragmentQuad& quad) const override;
    /// Up to four quads in one pass of 16 lanes where the CPU has AVX-512 (builtin_lanes.inc).
    void fragmentQuads(FragmentQuad* quads, int count) const override;
    /// The same lanes, their colours converted to RGBA8 in the lanes (true).
    bool fragmentQuadsRgba8(FragmentQuad* quads, int count, uint32_t (*rgba)[4]) const override;
    bool readsFragCoord() const override { return false; }
    /// A lane's colour is a function of its eye position and normal: shaded in 16 lanes (or
    /// 8, 4) of any fragments, `rgba` with room for MaxLaneBatch words.
    bool shadesLanes() const override { return true; }
    void fragmentLanesRgba8(const FragmentLanes& lanes, uint32_t* rgba) const override;
};

/// Grey = window depth gl_FragCoord.z, or, when linearize is set, the eye distance (1 / w_clip
/// of a perspective projection) mapped linearly from [zNear, zFar] to [0, 1]; the range need
/// not be the projection's planes.
class DepthViewProgram final : public Program {
public:
    Transforms xf;
    bool linearize = false;
    float zNear = 0.1f, zFar = 100.0f;

    VaryingLayout layout() const override { return {}; }
    void vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const override;
    void fragment(FragmentQuad& quad) const override;
};

/// Colour = eye-space normal * 0.5 + 0.5, renormalised per fragment.
class NormalViewProgram final : public Program {
public:
    Transforms xf;

    VaryingLayout layout() const override;
    void vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const override;
    void fragment(FragmentQuad& quad) const override;
    bool readsFragCoord() const override { return false; }
};

}  // namespace sgl
