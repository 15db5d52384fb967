// SPDX-License-Identifier: MIT
#include "gl/texture.h"

namespace sgl::gl {

// SKELETON (issue #4): replaced by the real texture state.
vec4 applyTexEnv(const TexEnvState&, GLenum, vec4 cf, vec4) { return cf; }

std::optional<SampledTexture> TextureManager::bound2D() const { return std::nullopt; }

}  // namespace sgl::gl
