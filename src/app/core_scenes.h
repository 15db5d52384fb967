// SPDX-License-Identifier: MIT
// The core's built-in demo scenes: a registry of small renders, each showing one feature of
// the pipeline (shading, depth precision, polygon offset, blending, ...). The softgl command
// (app/cli.cpp) lists, renders and collects them into a gallery, and tests/golden_test.cpp
// compares each with a checked-in image. Scenes draw straight through raster::Renderer.
#pragma once

#include <span>
#include <string_view>

#include "raster/framebuffer.h"
#include "util/error.h"
#include "util/image.h"

namespace sgl {

/// What a scene may vary besides the framebuffer size. Rendering never reads a clock: the
/// same parameters give the same image.
struct SceneParams {
    double timeSeconds = 0.0;  ///< animated scenes turn with it; finite
};

/// One entry of the registry.
struct CoreScene {
    std::string_view name;         ///< command-line and file name: lower case, '-' separated
    std::string_view title;        ///< a few words for humans
    std::string_view explanation;  ///< one sentence: what the image shows and why
    bool animated;                 ///< whether the image changes with SceneParams::timeSeconds
    /// Clears and draws all of `fb` (any size); D24S8 is the depth format callers give it,
    /// and scenes that need another format render into framebuffers of their own.
    Status (*render)(Framebuffer& fb, const SceneParams& params);
};

/// Every core scene, in gallery order.
std::span<const CoreScene> coreScenes();

/// The scene called `name`, or null.
const CoreScene* findCoreScene(std::string_view name);

/// Renders `scene` into a new width x height framebuffer and returns its colour, top row
/// first. Errors: a size the framebuffer refuses, or a draw error.
Result<Image> renderCoreScene(const CoreScene& scene, int width, int height,
                              const SceneParams& params);

}  // namespace sgl
