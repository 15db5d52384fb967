// SPDX-License-Identifier: MIT
#include "scene/bounding_box.h"

namespace sgl {

BoundingBox BoundingBox::of(std::span<const vec3> points) {
    BoundingBox box;
    for (const vec3& p : points) box.extend(p);
    return box;
}

void BoundingBox::setEmpty() { *this = BoundingBox(); }

void BoundingBox::extend(vec3 p) {
    min = sgl::min(min, p);
    max = sgl::max(max, p);
}

void BoundingBox::extend(const BoundingBox& box) {
    if (box.isEmpty()) return;
    extend(box.min);
    extend(box.max);
}

bool BoundingBox::isEmpty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }

bool BoundingBox::contains(vec3 p) const {
    return min.x <= p.x && p.x <= max.x && min.y <= p.y && p.y <= max.y && min.z <= p.z &&
           p.z <= max.z;
}

vec3 BoundingBox::diagonal() const { return isEmpty() ? vec3(0.0f) : max - min; }

float BoundingBox::diagonalNorm() const { return length(diagonal()); }

vec3 BoundingBox::center() const { return isEmpty() ? vec3(0.0f) : (min + max) * 0.5f; }

}  // namespace sgl
