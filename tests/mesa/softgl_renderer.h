// SPDX-License-Identifier: MIT
// Test-only: draws a mesatest::Scene through softgl's Renderer (raster/pipeline.h) with the
// built-in VertexColorProgram, mapping each SceneDraw onto a PipelineState, so that
// mesa_diff_test can compare the result with osmesa_renderer.h's.
#pragma once

#include "raster/pipeline.h"
#include "scene.h"
#include "util/error.h"

namespace sgl::mesatest {

class SoftglRenderer {
public:
    /// Renders `scene` into a new framebuffer (D16 for 16 depth bits, D24S8 for 24). Fails on
    /// a bad size or depth, or when a draw reports an Error.
    Result<RenderResult> render(const Scene& scene);

    /// The PipelineState a draw maps to (viewport = the whole w x h framebuffer).
    static PipelineState pipelineState(const SceneDraw& d, int w, int h);

private:
    Renderer renderer_;
};

}  // namespace sgl::mesatest
