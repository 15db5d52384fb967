// SPDX-License-Identifier: MIT
// GL texture state of a context (GL 1.5 §3.8): texture objects and names, the
// GL_TEXTURE_2D binding, glTexImage2D / glTexSubImage2D / glTexParameter validation and
// storage, and the texture environment (glTexEnv) with its texture functions.
// SKELETON (issue #4): interface used by the fixed-function program, being written.
#pragma once

#include <GL/gl.h>

#include <optional>

#include "math/vec.h"
#include "shader/texture.h"

namespace sgl::gl {

/// What the fixed-function fragment stage samples: a complete texture and its parameters.
struct SampledTexture {
    const Texture2D* image = nullptr;
    SamplerState sampler;
    GLenum baseFormat = GL_RGBA;  ///< GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA
};

/// glTexEnv state of GL_TEXTURE_ENV (GL 1.5 table 6.19).
struct TexEnvState {
    GLenum mode = GL_MODULATE;
    vec4 color{0, 0, 0, 0};
};

/// The texture function of GL 1.5 tables 3.22 and 3.23: fragment colour `cf`, texel `ct`
/// of base format `baseFormat`, environment colour env.color.
vec4 applyTexEnv(const TexEnvState& env, GLenum baseFormat, vec4 cf, vec4 ct);

class TextureManager {
  public:
    /// The texture bound to GL_TEXTURE_2D when it is complete for its sampler state, else
    /// nullopt (GL 1.5 §3.8.10: texturing then behaves as if disabled).
    std::optional<SampledTexture> bound2D() const;
    const TexEnvState& env() const { return env_; }

  private:
    TexEnvState env_;
};

}  // namespace sgl::gl
