// SPDX-License-Identifier: MIT
#include "scene/bounding_box.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace sgl {
namespace {

TEST(BoundingBox, DefaultIsEmptyAndSafe) {
    BoundingBox box;
    EXPECT_TRUE(box.isEmpty());
    EXPECT_EQ(box.diagonal(), vec3(0.0f));
    EXPECT_EQ(box.diagonalNorm(), 0.0f);
    EXPECT_EQ(box.center(), vec3(0.0f));
    EXPECT_FALSE(box.contains(vec3(0.0f)));
    EXPECT_TRUE(BoundingBox::of({}).isEmpty());
}

TEST(BoundingBox, ExtendGrowsToThePoints) {
    BoundingBox box;
    box.extend(vec3(1, 2, 3));
    box.extend(vec3(-1, 5, 0));
    box.extend(vec3(0, 3, 4));
    EXPECT_EQ(box.min, vec3(-1, 2, 0));
    EXPECT_EQ(box.max, vec3(1, 5, 4));
    EXPECT_EQ(box.diagonal(), vec3(2, 3, 4));
    EXPECT_FLOAT_EQ(box.diagonalNorm(), std::sqrt(29.0f));
    EXPECT_EQ(box.center(), vec3(0, 3.5f, 2));
    EXPECT_TRUE(box.contains(vec3(1, 5, 4)));  // closed
    EXPECT_FALSE(box.contains(vec3(1.5f, 3, 3)));
    box.setEmpty();
    EXPECT_TRUE(box.isEmpty());
}

TEST(BoundingBox, FlatAndPointBoxesAreNotEmpty) {
    // Regression for the 2020 legacygl quirk (strict min < max on every axis).
    BoundingBox point;
    point.extend(vec3(1, 1, 1));
    EXPECT_FALSE(point.isEmpty());
    EXPECT_EQ(point.diagonal(), vec3(0.0f));
    EXPECT_EQ(point.center(), vec3(1, 1, 1));
    std::vector<vec3> square = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
    BoundingBox flat = BoundingBox::of(square);
    EXPECT_FALSE(flat.isEmpty());
    EXPECT_FLOAT_EQ(flat.diagonalNorm(), std::sqrt(8.0f));
    EXPECT_TRUE(BoundingBox(vec3(1, 0, 0), vec3(0, 1, 1)).isEmpty());  // min.x > max.x
}

TEST(BoundingBox, MergeAndRandomPointsInside) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-10.0f, 10.0f);
    std::vector<vec3> pts;
    for (int i = 0; i < 200; ++i) pts.push_back(vec3(u(rng), u(rng), u(rng)));
    BoundingBox all = BoundingBox::of(pts);
    BoundingBox a = BoundingBox::of(std::span<const vec3>(pts).first(100));
    BoundingBox b = BoundingBox::of(std::span<const vec3>(pts).subspan(100));
    a.extend(b);
    a.extend(BoundingBox());  // an empty box changes nothing
    EXPECT_EQ(a.min, all.min);
    EXPECT_EQ(a.max, all.max);
    for (const vec3& p : pts) EXPECT_TRUE(all.contains(p));
}

}  // namespace
}  // namespace sgl
