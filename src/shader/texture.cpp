// SPDX-License-Identifier: MIT
#include "shader/texture.h"

namespace sgl {

// SKELETON (issue #4): replaced by the real sampler.
void Texture2D::sampleQuad(const SamplerState&, const float*, const float*, vec4 out[4]) const {
    for (int i = 0; i < 4; ++i) out[i] = vec4(1, 1, 1, 1);
}

}  // namespace sgl
