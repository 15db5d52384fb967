// SPDX-License-Identifier: MIT
// Test-only reference renderer: draws a mesatest::Scene with Mesa's OSMesa (llvmpipe) through
// legacy GL calls (matrix stacks, glBegin/glEnd) into client memory and reads colour and depth
// back. Used only by mesa_diff_test; nothing in src/ may link OSMesa. OSMesa has one current
// context per thread and llvmpipe keeps global state, so use it from one thread only.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "scene.h"
#include "util/error.h"

struct osmesa_context;  // OSMesaContext from GL/osmesa.h, kept out of this header

namespace sgl::mesatest {

class OsMesaRenderer {
public:
    OsMesaRenderer() = default;
    ~OsMesaRenderer();
    OsMesaRenderer(const OsMesaRenderer&) = delete;
    OsMesaRenderer& operator=(const OsMesaRenderer&) = delete;

    /// Renders `scene`. Fails when OSMesa cannot create or bind a context, when the depth
    /// buffer it gives has an unexpected format, or when GL reports an error.
    Result<RenderResult> render(const Scene& scene);

    /// GL_RENDERER of the context for `depthBits` (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
    Result<std::string> rendererName(int depthBits);

private:
    /// The context for a depth size, created on first use and kept (creating one costs
    /// milliseconds of LLVM set-up).
    Result<osmesa_context*> contextFor(int depthBits);

    std::map<int, osmesa_context*> contexts_;
    std::vector<uint8_t> color_;
};

}  // namespace sgl::mesatest
