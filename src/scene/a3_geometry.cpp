// SPDX-License-Identifier: MIT
#include "scene/a3_geometry.h"

#include <cmath>
#include <vector>

namespace sgl::a3 {
namespace {

struct SphereData {
    std::vector<vec3> positions, task1Positions;
    std::vector<uint16_t> lines, triangles;
};

const SphereData& sphereData() {
    static const SphereData data = [] {
        SphereData d;
        for (int i = 0; i <= NumThetaBands; ++i)
            for (int j = 0; j < NumPhiBands; ++j) d.positions.push_back(sphereVertex(i, j));
        for (const vec3& p : d.positions) d.task1Positions.push_back(p + vec3(0, 0, 13));
        auto at = [](int i, int j) { return uint16_t(sphereVertexIndex(i, j)); };
        for (int i = 0; i < NumThetaBands; ++i)
            for (int j = 0; j < NumPhiBands; ++j) {
                // A parallel segment and a meridian segment per cell.
                d.lines.insert(d.lines.end(), {at(i, j), at(i, j + 1), at(i + 1, j), at(i, j)});
                d.triangles.insert(d.triangles.end(), {at(i, j), at(i, j + 1), at(i + 1, j + 1),
                                                       at(i, j), at(i + 1, j + 1), at(i + 1, j)});
            }
        return d;
    }();
    return data;
}

Mesh meshFrom(std::span<const vec3> positions, std::span<const vec3> normals,
              std::span<const uint16_t> triangles) {
    Mesh m;
    m.positions.assign(positions.begin(), positions.end());
    m.normals.assign(normals.begin(), normals.end());
    for (size_t t = 0; t + 2 < triangles.size(); t += 3)
        m.addFace({triangles[t], triangles[t + 1], triangles[t + 2]});
    return m;
}

}  // namespace

vec3 sphereVertex(int i, int j) {
    // Double precision, then rounded once; the poles are set exactly (sin(pi) != 0 in float).
    double theta = PiD * i / NumThetaBands;
    double phi = 2.0 * PiD * j / NumPhiBands;
    double s = (i == 0 || i == NumThetaBands) ? 0.0 : std::sin(theta);
    double c = i == 0 ? 1.0 : (i == NumThetaBands ? -1.0 : std::cos(theta));
    return vec3(float(s * std::cos(phi)), float(c), float(s * std::sin(phi)));
}

std::span<const vec3> spherePositions() { return sphereData().positions; }
std::span<const vec3> sphereNormals() { return sphereData().positions; }
std::span<const uint16_t> sphereIndices() { return sphereData().lines; }
std::span<const uint16_t> sphereTriIndices() { return sphereData().triangles; }
std::span<const vec3> task1SpherePositions() { return sphereData().task1Positions; }

Mesh cubeMesh() { return meshFrom(CubePositions, CubeNormals, CubeIndices); }

Mesh sphereMesh() { return meshFrom(spherePositions(), sphereNormals(), sphereTriIndices()); }

}  // namespace sgl::a3
