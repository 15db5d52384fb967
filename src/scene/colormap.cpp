// SPDX-License-Identifier: MIT
// Key colours. Where MATLAB defines a map by a formula that is piecewise linear (jet, hot,
// hsv, bone, copper and the two-colour ramps), the keys are that formula's breakpoints, so the
// interpolation reproduces it exactly. parula is sampled at 7 evenly spaced points, and pink
// (sqrt((2 gray + hot) / 3), not piecewise linear) at the breakpoints of hot.
#include "scene/colormap.h"

#include <array>
#include <cmath>

namespace sgl {
namespace {

constexpr ColorKey ParulaKeys[] = {
    {0.0f / 6, {0.2422f, 0.1504f, 0.6603f}}, {1.0f / 6, {0.1786f, 0.5289f, 0.9682f}},
    {2.0f / 6, {0.0689f, 0.6948f, 0.8394f}}, {3.0f / 6, {0.2161f, 0.7843f, 0.5923f}},
    {4.0f / 6, {0.6720f, 0.7793f, 0.2227f}}, {5.0f / 6, {0.9970f, 0.7659f, 0.2199f}},
    {6.0f / 6, {0.9769f, 0.9839f, 0.0805f}},
};
// Dark blue -> blue -> cyan -> yellow -> red -> dark red, breakpoints at odd eighths.
constexpr ColorKey JetKeys[] = {
    {0.0f, {0.0f, 0.0f, 0.5f}},   {0.125f, {0.0f, 0.0f, 1.0f}}, {0.375f, {0.0f, 1.0f, 1.0f}},
    {0.625f, {1.0f, 1.0f, 0.0f}}, {0.875f, {1.0f, 0.0f, 0.0f}}, {1.0f, {0.5f, 0.0f, 0.0f}},
};
// Hue 0..1 at full saturation and value: the six corners of the RGB cube's hue hexagon.
constexpr ColorKey HsvKeys[] = {
    {0.0f / 6, {1, 0, 0}}, {1.0f / 6, {1, 1, 0}}, {2.0f / 6, {0, 1, 0}}, {3.0f / 6, {0, 1, 1}},
    {4.0f / 6, {0, 0, 1}}, {5.0f / 6, {1, 0, 1}}, {6.0f / 6, {1, 0, 0}},
};
// Black -> red -> yellow -> white; red, then green, then blue ramp over 3/8, 3/8, 2/8.
constexpr ColorKey HotKeys[] = {
    {0.0f, {0, 0, 0}},
    {0.375f, {1, 0, 0}},
    {0.75f, {1, 1, 0}},
    {1.0f, {1, 1, 1}},
};
constexpr ColorKey CoolKeys[] = {{0.0f, {0, 1, 1}}, {1.0f, {1, 0, 1}}};
constexpr ColorKey SpringKeys[] = {{0.0f, {1, 0, 1}}, {1.0f, {1, 1, 0}}};
constexpr ColorKey SummerKeys[] = {{0.0f, {0, 0.5f, 0.4f}}, {1.0f, {1, 1, 0.4f}}};
constexpr ColorKey AutumnKeys[] = {{0.0f, {1, 0, 0}}, {1.0f, {1, 1, 0}}};
constexpr ColorKey WinterKeys[] = {{0.0f, {0, 0, 1}}, {1.0f, {0, 1, 0.5f}}};
constexpr ColorKey GrayKeys[] = {{0.0f, {0, 0, 0}}, {1.0f, {1, 1, 1}}};
// bone = (7 gray + hot with r and b swapped) / 8, so it breaks where hot does.
constexpr ColorKey BoneKeys[] = {
    {0.0f, {0, 0, 0}},
    {0.375f, {7 * 0.375f / 8, 7 * 0.375f / 8, (7 * 0.375f + 1) / 8}},
    {0.75f, {7 * 0.75f / 8, (7 * 0.75f + 1) / 8, (7 * 0.75f + 1) / 8}},
    {1.0f, {1, 1, 1}},
};
// copper = min(1, t (1.25, 0.7812, 0.4975)); red saturates at t = 0.8.
constexpr ColorKey CopperKeys[] = {
    {0.0f, {0, 0, 0}},
    {0.8f, {1.0f, 0.8f * 0.7812f, 0.8f * 0.4975f}},
    {1.0f, {1.0f, 0.7812f, 0.4975f}},
};
// pink = sqrt((2 gray + hot) / 3), evaluated at t = 0, 3/16, 3/8, 3/4, 1.
constexpr ColorKey PinkKeys[] = {
    {0.0f, {0, 0, 0}},
    {0.1875f, {0.5401f, 0.3536f, 0.3536f}},
    {0.375f, {0.7638f, 0.5f, 0.5f}},
    {0.75f, {0.9129f, 0.9129f, 0.7071f}},
    {1.0f, {1, 1, 1}},
};

const std::array<Colormap, 13>& table() {
    static const std::array<Colormap, 13> maps = {
        Colormap("parula", ParulaKeys), Colormap("jet", JetKeys),
        Colormap("hsv", HsvKeys),       Colormap("hot", HotKeys),
        Colormap("cool", CoolKeys),     Colormap("spring", SpringKeys),
        Colormap("summer", SummerKeys), Colormap("autumn", AutumnKeys),
        Colormap("winter", WinterKeys), Colormap("gray", GrayKeys),
        Colormap("bone", BoneKeys),     Colormap("copper", CopperKeys),
        Colormap("pink", PinkKeys),
    };
    return maps;
}

}  // namespace

vec3 Colormap::operator()(float t) const {
    // Clamp (NaN compares false both ways, so test it first).
    if (std::isnan(t) || t < 0.0f) t = 0.0f;
    if (t > 1.0f) t = 1.0f;
    // Find the segment [k0, k1] holding t and interpolate linearly.
    for (size_t i = 1; i < keys_.size(); ++i) {
        const ColorKey& k0 = keys_[i - 1];
        const ColorKey& k1 = keys_[i];
        if (t <= k1.t) {
            float s = (t - k0.t) / (k1.t - k0.t);
            return mix(k0.rgb, k1.rgb, s);
        }
    }
    return keys_.back().rgb;
}

Colormap Colormap::parula() { return table()[0]; }
Colormap Colormap::jet() { return table()[1]; }
Colormap Colormap::hsv() { return table()[2]; }
Colormap Colormap::hot() { return table()[3]; }
Colormap Colormap::cool() { return table()[4]; }
Colormap Colormap::spring() { return table()[5]; }
Colormap Colormap::summer() { return table()[6]; }
Colormap Colormap::autumn() { return table()[7]; }
Colormap Colormap::winter() { return table()[8]; }
Colormap Colormap::gray() { return table()[9]; }
Colormap Colormap::bone() { return table()[10]; }
Colormap Colormap::copper() { return table()[11]; }
Colormap Colormap::pink() { return table()[12]; }

std::span<const Colormap> Colormap::all() { return table(); }

Result<Colormap> findColormap(std::string_view name) {
    std::string known;
    for (const Colormap& map : table()) {
        if (map.name() == name) return map;
        known += (known.empty() ? "" : ", ") + std::string(map.name());
    }
    return Error("unknown colormap '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace sgl
