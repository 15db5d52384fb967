// SPDX-License-Identifier: MIT
// GL's fixed-function vertex and fragment processing as one Program (shader/shader.h), built
// per draw from a snapshot of the GL state: transform, lighting with colour material,
// normalize / rescale-normal, the texture matrix (GL 1.5 §2.10-2.14), then texturing with
// the texture environment, the secondary colour sum, fog and the alpha test (§3.8-3.10,
// §4.1.4). Reads attributes at the builtin locations: position 0, normal 1, colour 2,
// texture coordinate 3.
#pragma once

#include <optional>

#include "gl/lighting.h"
#include "gl/texture.h"
#include "math/mat.h"
#include "raster/state.h"
#include "shader/builtin_lanes.h"
#include "shader/shader.h"

namespace sgl::gl {

/// Everything the fixed-function program reads, copied from the context at the draw.
struct FixedFunctionState {
    mat4 clipFromObject;  ///< projection * modelview
    mat4 eyeFromObject;   ///< modelview
    mat4 texFromObject;   ///< the texture matrix (object texture coordinates -> texture space)
    bool flat = false;    ///< glShadeModel(GL_FLAT)
    LightingState lighting;
    bool texturing = false;  ///< GL_TEXTURE_2D enabled and a complete texture bound
    SampledTexture texture;
    TexEnvState texEnv;
    FogState fog;
    bool alphaTest = false;
    CompareFunc alphaFunc = CompareFunc::Always;
    float alphaRef = 0.0f;  ///< clamped to [0, 1]
    /// The draw's colour attribute when it has no array (the current colour, the same for every
    /// vertex): lets directColor() report constants instead of interpolated varyings.
    std::optional<vec4> constantColor;
};

class FixedFunctionProgram final : public Program {
  public:
    explicit FixedFunctionProgram(const FixedFunctionState& s);

    VaryingLayout layout() const override { return layout_; }
    void vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const override;
    /// vertex() on a batch: in SIMD lanes (shader/builtin_lanes.inc) for the lit configuration
    /// they cover (litLanes_), else one vertex at a time; the same records either way.
    void vertices(const VertexAttribs& in, const uint32_t* indices, int count,
                  VertexOut* out) const override;
    void fragment(FragmentQuad& quad) const override;
    bool mayDiscard() const override { return s_.alphaTest; }
    bool readsFragCoord() const override { return false; }  // fog uses a varying
    /// The primary colour alone: no texture, colour sum, fog, alpha test or back colour. A
    /// component that is the same at every vertex is reported as a constant (see directColor in
    /// fixed_function.cpp).
    bool directColor(DirectColor& out) const override;

  private:
    FixedFunctionState s_;
    mat3 normalFromObject_;    ///< transpose(inverse(mat3(modelview)))
    float rescale_ = 1.0f;     ///< GL_RESCALE_NORMAL factor (GL 1.5 §2.11.3)
    PreparedLights lights_{};  ///< per-light terms, once per draw
    bool twoSided_ = false;
    bool secondary_ = false;
    // Varying slots; -1 when unused. Colours are 4 floats (secondary 3), texcoords 4, fog 1.
    int frontSecondary_ = -1, back_ = -1, backSecondary_ = -1, texCoord_ = -1, fogCoord_ = -1;
    VaryingLayout layout_;
    /// The draw's constants for the lit vertex lanes, when its state is one they cover.
    std::optional<LitVertexInput> litLanes_;
};

}  // namespace sgl::gl
