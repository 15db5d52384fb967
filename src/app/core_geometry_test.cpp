// SPDX-License-Identifier: MIT
#include "app/core_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sgl {
namespace {

// Every triangle has positive area and faces outwards: for a mesh around the origin, its
// normal points away from it (the triangle's plane does not pass through the origin).
void expectClosedAndOutward(const CoreMesh& m, const char* what) {
    ASSERT_EQ(m.triangles.size() % 3, 0u) << what;
    ASSERT_EQ(m.edges.size() % 2, 0u) << what;
    ASSERT_EQ(m.normals.size(), m.positions.size()) << what;
    for (uint32_t i : m.triangles) ASSERT_LT(i, m.positions.size()) << what;
    for (uint32_t i : m.edges) ASSERT_LT(i, m.positions.size()) << what;
    for (size_t t = 0; t < m.triangles.size(); t += 3) {
        const vec3 a = m.positions[m.triangles[t]], b = m.positions[m.triangles[t + 1]],
                   c = m.positions[m.triangles[t + 2]];
        const vec3 n = cross(b - a, c - a);
        EXPECT_GT(length(n), 1e-6f) << what << " triangle " << t / 3 << " is degenerate";
        EXPECT_GT(dot(n, a + b + c), 0.0f) << what << " triangle " << t / 3 << " faces inwards";
    }
    for (const vec3& n : m.normals) EXPECT_NEAR(length(n), 1.0f, 1e-6f) << what;
}

TEST(CoreGeometry, UvSphereIsClosedAndOutward) {
    const CoreMesh m = makeUvSphere(0.5f, 12, 7);
    expectClosedAndOutward(m, "sphere");
    EXPECT_EQ(m.positions.size(), size_t(13 * 8));
    // Two triangles per cell except one at each pole cell.
    EXPECT_EQ(m.triangles.size() / 3, size_t(12 * 7 * 2 - 2 * 12));
    for (size_t i = 0; i < m.positions.size(); ++i) {
        EXPECT_NEAR(length(m.positions[i]), 0.5f, 1e-6f);
        // A sphere's normal is its position direction.
        EXPECT_NEAR(dot(m.normals[i], m.positions[i] / 0.5f), 1.0f, 1e-5f);
    }
    // Meridians (12 x 7 segments) and 6 inner parallels of 12 segments.
    EXPECT_EQ(m.edges.size() / 2, size_t(12 * 7 + 6 * 12));
}

TEST(CoreGeometry, CubeFacesAreFlatAndOutward) {
    for (int div : {1, 3}) {
        const CoreMesh m = makeCube(2.0f, div);
        expectClosedAndOutward(m, "cube");
        EXPECT_EQ(m.positions.size(), size_t(6 * (div + 1) * (div + 1)));
        EXPECT_EQ(m.triangles.size() / 3, size_t(6 * 2 * div * div));
        EXPECT_EQ(m.edges.size() / 2, size_t(6 * 2 * div * (div + 1)));
        for (size_t i = 0; i < m.positions.size(); ++i) {
            // On the face its normal names: that coordinate is +-halfSize.
            EXPECT_FLOAT_EQ(dot(m.positions[i], m.normals[i]), 2.0f);
            for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(m.positions[i][k]), 2.0f);
        }
    }
}

TEST(CoreGeometry, QuadAndCheckerboardFacePlusZ) {
    for (const CoreMesh& m : {makeQuad(-1, -2, 3, 4, 0.5f),
                              makeCheckerboard(3, 1.0f, vec4(1), vec4(0, 0, 0, 1))}) {
        for (size_t t = 0; t < m.triangles.size(); t += 3) {
            const vec3 a = m.positions[m.triangles[t]], b = m.positions[m.triangles[t + 1]],
                       c = m.positions[m.triangles[t + 2]];
            EXPECT_GT(cross(b - a, c - a).z, 0.0f);
        }
    }
    const CoreMesh board = makeCheckerboard(3, 1.0f, vec4(1), vec4(0, 0, 0, 1));
    EXPECT_EQ(board.colors.size(), board.positions.size());
    EXPECT_EQ(board.triangles.size() / 3, size_t(2 * 9));
}

TEST(CoreGeometry, AttribsPointIntoTheMesh) {
    const CoreMesh m = makeCube(1.0f);
    const VertexAttribs va = attribsOf(m);
    EXPECT_EQ(va.vertexCount, m.positions.size());
    const vec4 p = va.attrib[0].fetch(5), n = va.attrib[1].fetch(5);
    EXPECT_EQ(vec3(p), m.positions[5]);
    EXPECT_EQ(p.w, 1.0f);
    EXPECT_EQ(vec3(n), m.normals[5]);
    EXPECT_EQ(va.attrib[2].data, nullptr);  // no colours
}

}  // namespace
}  // namespace sgl
