// SPDX-License-Identifier: MIT
// The 13 colormaps of legacygl's colormap.js (MATLAB's names): each maps t in [0, 1] to RGB by
// piecewise-linear interpolation through a few MATLAB-like key colours. Used to colour scalar
// fields on meshes (curvature, depth, ...). Not a perceptual-accuracy tool: the key colours
// approximate MATLAB's tables, they are not copies of them.
#pragma once

#include <span>
#include <string_view>

#include "math/vec.h"
#include "util/error.h"

namespace sgl {

/// One key colour: at parameter t (increasing along a map, first 0, last 1), RGB in [0, 1].
struct ColorKey {
    float t;
    vec3 rgb;
};

/// A colormap: a name and its key colours. Cheap to copy (the keys are static tables).
class Colormap {
  public:
    /// The colour at t. t is clamped to [0, 1]; NaN maps to t = 0.
    vec3 operator()(float t) const;

    std::string_view name() const { return name_; }
    std::span<const ColorKey> keys() const { return keys_; }

    static Colormap parula();
    static Colormap jet();
    static Colormap hsv();
    static Colormap hot();
    static Colormap cool();
    static Colormap spring();
    static Colormap summer();
    static Colormap autumn();
    static Colormap winter();
    static Colormap gray();
    static Colormap bone();
    static Colormap copper();
    static Colormap pink();

    /// All 13, in colormap.js's order (parula, jet, hsv, hot, cool, spring, summer, autumn,
    /// winter, gray, bone, copper, pink).
    static std::span<const Colormap> all();

    Colormap(std::string_view name, std::span<const ColorKey> keys) : name_(name), keys_(keys) {}

  private:
    std::string_view name_;
    std::span<const ColorKey> keys_;
};

/// The colormap called `name` (lower case, as in colormap.js: "jet", "parula", ...); an
/// Error listing the known names otherwise.
Result<Colormap> findColormap(std::string_view name);

}  // namespace sgl
