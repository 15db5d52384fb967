// SPDX-License-Identifier: MIT
// The A3 geometry against seed-systems.md §3.5: counts, exact vertex order, per-face unit
// normals, pole rows, index ranges and winding.
#include "scene/a3_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

namespace sgl::a3 {
namespace {

TEST(A3Geometry, WireCubeCornerOrder) {
    const vec3 expected[8] = {{1, 1, 1},   {1, 1, -1},  {1, -1, 1},  {-1, 1, 1},
                              {-1, -1, 1}, {-1, 1, -1}, {1, -1, -1}, {-1, -1, -1}};
    ASSERT_EQ(WireCubePositions.size(), 8u);
    for (int i = 0; i < 8; ++i) EXPECT_EQ(WireCubePositions[i], expected[i]) << "corner " << i;
}

TEST(A3Geometry, WireCubeEdgesAreTheTwelveCubeEdgesInOrder) {
    const uint16_t expected[24] = {0, 1, 0, 2, 0, 3, 1, 6, 1, 5, 2, 4,
                                   2, 6, 4, 3, 7, 6, 7, 5, 7, 4, 3, 5};
    std::set<std::pair<int, int>> edges;
    for (size_t k = 0; k < 24; ++k) EXPECT_EQ(WireCubeIndices[k], expected[k]) << "index " << k;
    for (size_t k = 0; k < 24; k += 2) {
        vec3 d = WireCubePositions[WireCubeIndices[k]] - WireCubePositions[WireCubeIndices[k + 1]];
        // A cube edge differs in exactly one coordinate, by 2.
        EXPECT_FLOAT_EQ(dot(d, d), 4.0f) << "segment " << k / 2;
        edges.insert(std::minmax(int(WireCubeIndices[k]), int(WireCubeIndices[k + 1])));
    }
    EXPECT_EQ(edges.size(), 12u);
}

TEST(A3Geometry, Task1CubesAreWireCubesMovedAndResized) {
    for (int i = 0; i < 8; ++i) {
        vec3 c = WireCubePositions[i];
        EXPECT_EQ(Task1WireCubePositionsOne[i],
                  vec3(c.x > 0 ? -2.0f : -4.0f, c.y, c.z > 0 ? 14.0f : 12.0f));
        EXPECT_EQ(Task1WireCubePositionsTwo[i],
                  vec3(c.x > 0 ? 4.0f : 2.0f, c.y, c.z > 0 ? 14.0f : 12.0f));
        EXPECT_EQ(Task2WireCubePositions[i], vec3(c.x, c.y, c.z > 0 ? 14.0f : 12.0f));
    }
    EXPECT_EQ(Task1WireCubePositionsOne[0], vec3(-2, 1, 14));
    EXPECT_EQ(Task1WireCubePositionsTwo[7], vec3(2, -1, 12));
}

TEST(A3Geometry, CubeFacesInOrderWithUnitFlatNormals) {
    const vec3 faceNormals[6] = {{0, 0, 1},  {0, 0, -1}, {0, 1, 0},
                                 {0, -1, 0}, {1, 0, 0},  {-1, 0, 0}};
    ASSERT_EQ(CubePositions.size(), 24u);
    ASSERT_EQ(CubeNormals.size(), 24u);
    for (int f = 0; f < 6; ++f)
        for (int k = 0; k < 4; ++k) {
            int v = 4 * f + k;
            EXPECT_EQ(CubeNormals[v], faceNormals[f]) << "vertex " << v;
            EXPECT_FLOAT_EQ(length(CubeNormals[v]), 1.0f);
            // The vertex lies on its face's plane and is a cube corner.
            EXPECT_FLOAT_EQ(dot(CubePositions[v], faceNormals[f]), 1.0f) << "vertex " << v;
            EXPECT_EQ(abs(CubePositions[v]), vec3(1.0f)) << "vertex " << v;
        }
    // The +z face in the MDN/lightgl order.
    EXPECT_EQ(CubePositions[0], vec3(-1, -1, 1));
    EXPECT_EQ(CubePositions[1], vec3(1, -1, 1));
    EXPECT_EQ(CubePositions[2], vec3(1, 1, 1));
    EXPECT_EQ(CubePositions[3], vec3(-1, 1, 1));
    EXPECT_EQ(CubePositions[4], vec3(-1, -1, -1));
    EXPECT_EQ(CubePositions[5], vec3(-1, 1, -1));
}

TEST(A3Geometry, CubeIndicesAreTwoCounterClockwiseTrianglesPerFace) {
    ASSERT_EQ(CubeIndices.size(), 36u);
    const int pattern[6] = {0, 1, 2, 0, 2, 3};
    for (int i = 0; i < 36; ++i) EXPECT_EQ(CubeIndices[i], 4 * (i / 6) + pattern[i % 6]);
    for (int t = 0; t < 12; ++t) {
        vec3 a = CubePositions[CubeIndices[3 * t]], b = CubePositions[CubeIndices[3 * t + 1]],
             c = CubePositions[CubeIndices[3 * t + 2]];
        vec3 n = cross(b - a, c - a);
        // Counter-clockwise from outside: the winding normal is the face normal (area 2).
        EXPECT_EQ(n, CubeNormals[CubeIndices[3 * t]] * 4.0f) << "triangle " << t;
    }
}

TEST(A3Geometry, SphereCounts) {
    EXPECT_EQ(SphereVertexCount, 480);
    ASSERT_EQ(spherePositions().size(), 480u);
    ASSERT_EQ(sphereNormals().size(), 480u);
    ASSERT_EQ(sphereIndices().size(), 1800u);
    ASSERT_EQ(sphereTriIndices().size(), 2700u);
    ASSERT_EQ(task1SpherePositions().size(), 480u);
    for (uint16_t i : sphereIndices()) EXPECT_LT(i, 480);
    for (uint16_t i : sphereTriIndices()) EXPECT_LT(i, 480);
}

TEST(A3Geometry, SpherePoleRowsAndUnitRadius) {
    auto pos = spherePositions();
    for (int j = 0; j < NumPhiBands; ++j) {
        EXPECT_EQ(pos[size_t(sphereVertexIndex(0, j))], vec3(0, 1, 0)) << "north, j = " << j;
        EXPECT_EQ(pos[size_t(sphereVertexIndex(NumThetaBands, j))], vec3(0, -1, 0))
            << "south, j = " << j;
    }
    for (int i = 0; i <= NumThetaBands; ++i)
        for (int j = 0; j < NumPhiBands; ++j) {
            vec3 p = pos[size_t(sphereVertexIndex(i, j))];
            EXPECT_NEAR(length(p), 1.0f, 1e-6f);
            // Row i is the parallel at colatitude pi i / 15 from +y.
            EXPECT_NEAR(p.y, std::cos(PiD * i / NumThetaBands), 1e-6);
            EXPECT_EQ(sphereNormals()[size_t(sphereVertexIndex(i, j))], p);
        }
    // Longitude starts at +x and goes towards +z.
    EXPECT_NEAR(pos[size_t(sphereVertexIndex(7, 0))].z, 0.0f, 1e-7f);
    EXPECT_GT(pos[size_t(sphereVertexIndex(7, 0))].x, 0.99f);
    EXPECT_GT(pos[size_t(sphereVertexIndex(7, 1))].z, 0.0f);
}

TEST(A3Geometry, SphereIndicesFollowTheCellPattern) {
    auto lines = sphereIndices();
    auto tris = sphereTriIndices();
    size_t l = 0, t = 0;
    for (int i = 0; i < NumThetaBands; ++i)
        for (int j = 0; j < NumPhiBands; ++j) {
            auto at = [](int a, int b) { return uint16_t(sphereVertexIndex(a, b)); };
            EXPECT_EQ(lines[l++], at(i, j));
            EXPECT_EQ(lines[l++], at(i, j + 1));
            EXPECT_EQ(lines[l++], at(i + 1, j));
            EXPECT_EQ(lines[l++], at(i, j));
            const uint16_t expected[6] = {at(i, j), at(i, j + 1),     at(i + 1, j + 1),
                                          at(i, j), at(i + 1, j + 1), at(i + 1, j)};
            for (uint16_t e : expected) EXPECT_EQ(tris[t++], e);
        }
    // The seam wraps: column 29's neighbour is column 0.
    EXPECT_EQ(lines[4 * 29 + 1], 0);
}

TEST(A3Geometry, SphereTrianglesFaceOutwardsExceptDegenerateOnes) {
    auto pos = spherePositions();
    auto tris = sphereTriIndices();
    int degenerate = 0;
    for (size_t t = 0; t < tris.size(); t += 3) {
        vec3 a = pos[tris[t]], b = pos[tris[t + 1]], c = pos[tris[t + 2]];
        vec3 n = cross(b - a, c - a);
        if (length(n) < 1e-6f) {
            ++degenerate;
            continue;
        }
        EXPECT_GT(dot(n, a + b + c), 0.0f) << "triangle " << t / 3;
    }
    EXPECT_EQ(degenerate, 2 * NumPhiBands);  // one per cell of each pole row
}

TEST(A3Geometry, Task1SphereIsShiftedToZ13) {
    for (size_t v = 0; v < 480; ++v)
        EXPECT_EQ(task1SpherePositions()[v], spherePositions()[v] + vec3(0, 0, 13));
}

TEST(A3Geometry, MeshesMatchTheArrays) {
    Mesh cube = cubeMesh();
    EXPECT_EQ(cube.vertexCount(), 24);
    EXPECT_EQ(cube.faceCount(), 12);
    EXPECT_TRUE(cube.validate().ok());
    EXPECT_EQ(cube.triangleIndices(),
              std::vector<uint32_t>(CubeIndices.begin(), CubeIndices.end()));
    Mesh sphere = sphereMesh();
    EXPECT_EQ(sphere.vertexCount(), 480);
    EXPECT_EQ(sphere.faceCount(), 900);
    EXPECT_TRUE(sphere.validate().ok());
}

}  // namespace
}  // namespace sgl::a3
