// SPDX-License-Identifier: MIT
#include "scene/mesh.h"

#include <gtest/gtest.h>

namespace sgl {
namespace {

Mesh quadAndTriangle() {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}};
    m.addFace({0, 1, 2, 3});
    m.addFace({1, 4, 2});
    return m;
}

TEST(Mesh, EmptyMesh) {
    Mesh m;
    EXPECT_TRUE(m.empty());
    EXPECT_EQ(m.faceCount(), 0);
    EXPECT_TRUE(m.isTriangleMesh());
    EXPECT_TRUE(m.triangleIndices().empty());
    EXPECT_TRUE(m.validate().ok());
    EXPECT_TRUE(m.bounds().isEmpty());
}

TEST(Mesh, FacesAndFanTriangulation) {
    Mesh m = quadAndTriangle();
    EXPECT_EQ(m.faceCount(), 2);
    EXPECT_EQ(m.faceSize(0), 4);
    EXPECT_EQ(m.face(1)[1], 4u);
    EXPECT_FALSE(m.isTriangleMesh());
    EXPECT_EQ(m.triangleCount(), 3);
    EXPECT_EQ(m.triangleIndices(), (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 1, 4, 2}));
    // The shared edge 1-2 appears once.
    EXPECT_EQ(m.edgeIndices(), (std::vector<uint32_t>{0, 1, 1, 2, 2, 3, 0, 3, 1, 4, 2, 4}));
    EXPECT_TRUE(m.validate().ok());
    EXPECT_EQ(m.bounds().max, vec3(2, 1, 0));
    m.clearFaces();
    EXPECT_EQ(m.faceCount(), 0);
    EXPECT_EQ(m.vertexCount(), 5);
}

TEST(Mesh, ValidateFindsBadData) {
    Mesh m = quadAndTriangle();
    m.addFace({0, 7, 1});
    Status s = m.validate();
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("face 2"), std::string::npos) << s.error().message;

    Mesh small = quadAndTriangle();
    small.addFace({0, 1});
    EXPECT_FALSE(small.validate().ok());

    Mesh normals = quadAndTriangle();
    normals.normals.resize(2);
    EXPECT_FALSE(normals.validate().ok());
}

}  // namespace
}  // namespace sgl
