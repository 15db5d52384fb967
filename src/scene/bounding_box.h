// SPDX-License-Identifier: MIT
// An axis-aligned bounding box (legacygl's boundingbox.js): min/max corners grown point by
// point. Used to frame meshes (center and diagonal give a camera distance) and by tests.
#pragma once

#include <limits>
#include <span>

#include "math/vec.h"

namespace sgl {

/// An axis-aligned box [min, max] in whatever space its points are in.
///
/// Emptiness: a box is empty only when min > max on some axis. A box holding one point, or
/// points in a plane (a "flat" box, min == max on an axis), is NOT empty. This fixes the 2020
/// legacygl quirk where is_empty() used a strict min < max on every axis, so that a flat
/// mesh's box counted as empty.
struct BoundingBox {
    vec3 min{std::numeric_limits<float>::infinity()};
    vec3 max{-std::numeric_limits<float>::infinity()};

    /// The empty box (min = +inf, max = -inf), which any extend() replaces.
    BoundingBox() = default;
    BoundingBox(vec3 lo, vec3 hi) : min(lo), max(hi) {}
    /// The smallest box holding every point (empty for no points).
    static BoundingBox of(std::span<const vec3> points);

    void setEmpty();
    void extend(vec3 p);
    void extend(const BoundingBox& box);

    bool isEmpty() const;
    bool contains(vec3 p) const;  ///< closed box: points on a face are inside
    /// max - min; zero for an empty box (instead of -inf).
    vec3 diagonal() const;
    /// length(diagonal()); zero for an empty box.
    float diagonalNorm() const;
    /// (min + max) / 2; zero for an empty box (instead of NaN).
    vec3 center() const;
};

}  // namespace sgl
