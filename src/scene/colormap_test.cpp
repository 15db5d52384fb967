// SPDX-License-Identifier: MIT
#include "scene/colormap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

namespace sgl {
namespace {

void expectColor(vec3 actual, vec3 expected, const std::string& what) {
    EXPECT_NEAR(actual.x, expected.x, 1e-4f) << what;
    EXPECT_NEAR(actual.y, expected.y, 1e-4f) << what;
    EXPECT_NEAR(actual.z, expected.z, 1e-4f) << what;
}

TEST(Colormap, ThirteenNamedMapsInOrder) {
    const char* names[] = {"parula", "jet",    "hsv",  "hot",  "cool",   "spring", "summer",
                           "autumn", "winter", "gray", "bone", "copper", "pink"};
    ASSERT_EQ(Colormap::all().size(), 13u);
    for (size_t i = 0; i < 13; ++i) {
        EXPECT_EQ(Colormap::all()[i].name(), names[i]);
        Result<Colormap> found = findColormap(names[i]);
        ASSERT_TRUE(found.ok()) << names[i];
        EXPECT_EQ(found->name(), names[i]);
    }
    EXPECT_EQ(Colormap::jet().name(), "jet");
    EXPECT_EQ(Colormap::pink().name(), "pink");
}

TEST(Colormap, UnknownNameIsAnError) {
    Result<Colormap> r = findColormap("viridis");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("viridis"), std::string::npos);
    EXPECT_NE(r.error().message.find("parula"), std::string::npos);  // lists the known ones
    EXPECT_FALSE(findColormap("Jet").ok());                          // names are lower case
}

TEST(Colormap, KeysAreWellFormed) {
    for (const Colormap& map : Colormap::all()) {
        auto keys = map.keys();
        ASSERT_GE(keys.size(), 2u) << map.name();
        ASSERT_LE(keys.size(), 7u) << map.name();
        EXPECT_EQ(keys.front().t, 0.0f) << map.name();
        EXPECT_EQ(keys.back().t, 1.0f) << map.name();
        for (size_t k = 0; k < keys.size(); ++k) {
            if (k > 0) {
                EXPECT_LT(keys[k - 1].t, keys[k].t) << map.name();
            }
            for (int c = 0; c < 3; ++c) {
                EXPECT_GE(keys[k].rgb[c], 0.0f) << map.name();
                EXPECT_LE(keys[k].rgb[c], 1.0f) << map.name();
            }
            // The map passes through its keys.
            expectColor(map(keys[k].t), keys[k].rgb, std::string(map.name()));
        }
    }
}

TEST(Colormap, ClampsTAndHandlesNaN) {
    for (const Colormap& map : Colormap::all()) {
        std::string n(map.name());
        expectColor(map(-3.0f), map(0.0f), n);
        expectColor(map(42.0f), map(1.0f), n);
        expectColor(map(std::numeric_limits<float>::infinity()), map(1.0f), n);
        expectColor(map(std::numeric_limits<float>::quiet_NaN()), map(0.0f), n);
    }
}

TEST(Colormap, KnownValues) {
    expectColor(Colormap::gray()(0.25f), vec3(0.25f), "gray");
    expectColor(Colormap::jet()(0.0f), vec3(0, 0, 0.5f), "jet 0");
    expectColor(Colormap::jet()(0.5f), vec3(0.5f, 1, 0.5f), "jet 0.5");
    expectColor(Colormap::jet()(1.0f), vec3(0.5f, 0, 0), "jet 1");
    expectColor(Colormap::hot()(0.375f), vec3(1, 0, 0), "hot");
    expectColor(Colormap::hot()(1.0f), vec3(1, 1, 1), "hot");
    expectColor(Colormap::hsv()(0.5f), vec3(0, 1, 1), "hsv");
    expectColor(Colormap::hsv()(0.0f), Colormap::hsv()(1.0f), "hsv wraps");
    expectColor(Colormap::cool()(0.5f), vec3(0.5f, 0.5f, 1), "cool");
    expectColor(Colormap::spring()(0.0f), vec3(1, 0, 1), "spring");
    expectColor(Colormap::summer()(1.0f), vec3(1, 1, 0.4f), "summer");
    expectColor(Colormap::autumn()(0.5f), vec3(1, 0.5f, 0), "autumn");
    expectColor(Colormap::winter()(1.0f), vec3(0, 1, 0.5f), "winter");
    expectColor(Colormap::copper()(0.4f), vec3(0.5f, 0.4f * 0.7812f, 0.4f * 0.4975f), "copper");
    expectColor(Colormap::bone()(1.0f), vec3(1.0f), "bone");
    expectColor(Colormap::pink()(0.375f), vec3(std::sqrt(1.75f / 3), 0.5f, 0.5f), "pink");
    // parula starts dark blue and ends yellow.
    vec3 p0 = Colormap::parula()(0.0f), p1 = Colormap::parula()(1.0f);
    EXPECT_GT(p0.z, p0.x);
    EXPECT_GT(p1.x + p1.y, 1.8f);
}

TEST(Colormap, GrayAndBoneAreMonotoneInBrightness) {
    for (const Colormap& map : {Colormap::gray(), Colormap::bone(), Colormap::hot(),
                                Colormap::copper(), Colormap::pink()}) {
        float last = -1.0f;
        for (int i = 0; i <= 100; ++i) {
            vec3 c = map(float(i) / 100.0f);
            float sum = c.x + c.y + c.z;
            EXPECT_GE(sum, last) << map.name() << " at " << i;
            last = sum;
        }
    }
}

}  // namespace
}  // namespace sgl
