// SPDX-License-Identifier: MIT
#include "scene/drawutil.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sgl::drawutil {
namespace {

/// Every index is in range and the index count fits the topology.
void expectWellFormed(const DrawGeometry& g) {
    for (uint32_t i : g.indices) EXPECT_LT(i, g.positions.size());
    EXPECT_TRUE(g.colors.empty() || g.colors.size() == g.positions.size());
    EXPECT_TRUE(g.normals.empty() || g.normals.size() == g.positions.size());
    EXPECT_TRUE(g.topology != Topology::Lines || g.indices.size() % 2 == 0);
    EXPECT_TRUE(g.topology != Topology::Triangles || g.indices.size() % 3 == 0);
    EXPECT_TRUE(g.quads.empty() || g.indices == trianglesFromQuads(g.quads));
}

/// Sum over triangles of dot(winding normal, centroid): all > 0 means all face outwards.
void expectTrianglesFaceOutwards(const DrawGeometry& g, vec3 centre) {
    ASSERT_EQ(g.topology, Topology::Triangles);
    for (size_t t = 0; t < g.indices.size(); t += 3) {
        vec3 a = g.positions[g.indices[t]], b = g.positions[g.indices[t + 1]],
             c = g.positions[g.indices[t + 2]];
        vec3 n = cross(b - a, c - a);
        if (length(n) < 1e-6f) continue;  // degenerate at a pole
        EXPECT_GT(dot(n, (a + b + c) / 3.0f - centre), 0.0f) << "triangle " << t / 3;
    }
}

TEST(Drawutil, QuadsBecomeTrianglesKeepingWinding) {
    std::vector<uint32_t> quads = {0, 1, 2, 3, 4, 5, 6, 7, 9};
    EXPECT_EQ(trianglesFromQuads(quads),
              (std::vector<uint32_t>{0, 1, 2, 3, 0, 2, 4, 5, 6, 7, 4, 6}));
}

TEST(Drawutil, XyzAxisColours) {
    DrawGeometry g = xyzAxis();
    expectWellFormed(g);
    EXPECT_EQ(g.topology, Topology::Lines);
    ASSERT_EQ(g.positions.size(), 6u);
    const vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int a = 0; a < 3; ++a) {
        EXPECT_EQ(g.positions[size_t(2 * a)], vec3(0.0f));
        EXPECT_EQ(g.positions[size_t(2 * a + 1)], axes[a]);
        EXPECT_EQ(g.colors[size_t(2 * a)], axes[a]);  // red X, green Y, blue Z
        EXPECT_EQ(g.colors[size_t(2 * a + 1)], axes[a]);
    }
}

TEST(Drawutil, GridsLieInTheirPlanes) {
    for (int size : {0, 1, 3}) {
        DrawGeometry g[3] = {xyGrid(size), yzGrid(size), zxGrid(size)};
        const int zeroAxis[3] = {2, 0, 1};
        for (int k = 0; k < 3; ++k) {
            expectWellFormed(g[k]);
            EXPECT_EQ(g[k].topology, Topology::Lines);
            EXPECT_EQ(g[k].indices.size(), size_t(4 * (2 * size + 1)));
            for (const vec3& p : g[k].positions) {
                EXPECT_EQ(p[zeroAxis[k]], 0.0f);
                for (int c = 0; c < 3; ++c) {
                    EXPECT_LE(std::abs(p[c]), float(size));
                    EXPECT_EQ(p[c], std::round(p[c]));  // unit spacing
                }
            }
        }
    }
    EXPECT_TRUE(xyGrid(-1).positions.empty());
}

TEST(Drawutil, CubeFacesInOrderAndOutwards) {
    DrawGeometry fill = cube(DrawMode::Fill, 2.0f);
    expectWellFormed(fill);
    ASSERT_EQ(fill.positions.size(), 8u);
    ASSERT_EQ(fill.quads.size(), 24u);
    EXPECT_EQ(fill.indices.size(), 36u);
    for (const vec3& p : fill.positions) EXPECT_EQ(abs(p), vec3(1.0f));
    expectTrianglesFaceOutwards(fill, vec3(0.0f));
    // Quad order +x, +y, -x, -y, +z, -z: check each quad's centre.
    const vec3 centres[6] = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int q = 0; q < 6; ++q) {
        vec3 c(0.0f);
        for (int k = 0; k < 4; ++k) c += fill.positions[fill.quads[size_t(4 * q + k)]];
        EXPECT_EQ(c / 4.0f, centres[q]) << "quad " << q;
    }
    DrawGeometry line = cube(DrawMode::Line, 1.0f);
    expectWellFormed(line);
    EXPECT_EQ(line.topology, Topology::Lines);
    EXPECT_EQ(line.indices.size(), 48u);  // 6 quads x 4 edges
    EXPECT_EQ(line.positions[7], vec3(0.5f));
}

TEST(Drawutil, CircleDiameterAndModes) {
    DrawGeometry loop = circle(DrawMode::Line, 4.0f);
    expectWellFormed(loop);
    EXPECT_EQ(loop.topology, Topology::LineLoop);
    ASSERT_EQ(loop.positions.size(), 12u);
    for (const vec3& p : loop.positions) {
        EXPECT_NEAR(length(p), 2.0f, 1e-6f);  // size is the diameter
        EXPECT_EQ(p.z, 0.0f);
    }
    EXPECT_EQ(loop.positions[0], vec3(2, 0, 0));
    EXPECT_GT(loop.positions[1].y, 0.0f);  // counter-clockwise from +z
    DrawGeometry fan = circle(DrawMode::Fill, 1.0f, 5);
    EXPECT_EQ(fan.topology, Topology::TriangleFan);
    EXPECT_EQ(fan.positions.size(), 5u);
}

TEST(Drawutil, SpherePolesOnZAndOutwardQuads) {
    const int slices = 8, stacks = 5;
    DrawGeometry fill = sphere(DrawMode::Fill, 2.0f, slices, stacks);
    expectWellFormed(fill);
    EXPECT_EQ(fill.positions.size(), size_t(slices * (stacks + 1)));
    EXPECT_EQ(fill.quads.size(), size_t(4 * slices * stacks));
    for (int s = 0; s < slices; ++s) {
        EXPECT_EQ(fill.positions[size_t(s)], vec3(0, 0, 2));
        EXPECT_EQ(fill.positions[size_t(stacks * slices + s)], vec3(0, 0, -2));
    }
    for (size_t v = 0; v < fill.positions.size(); ++v) {
        EXPECT_NEAR(length(fill.positions[v]), 2.0f, 1e-5f);
        EXPECT_NEAR(length(fill.normals[v] * 2.0f - fill.positions[v]), 0.0f, 1e-6f);
    }
    expectTrianglesFaceOutwards(fill, vec3(0.0f));
    DrawGeometry line = sphere(DrawMode::Line, 1.0f, slices, stacks);
    expectWellFormed(line);
    EXPECT_EQ(line.topology, Topology::Lines);
    // Parallels on the stacks - 1 inner rows, plus slices meridians of stacks segments.
    EXPECT_EQ(line.indices.size(), size_t(2 * (slices * (stacks - 1) + slices * stacks)));
}

TEST(Drawutil, MeshesInBothModes) {
    std::vector<vec3> verts = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    std::vector<uint32_t> quad = {0, 1, 2, 3};
    std::vector<uint32_t> tris = {0, 1, 2, 0, 2, 3};
    DrawGeometry ql = quadMesh(DrawMode::Line, verts, quad);
    EXPECT_EQ(ql.indices, (std::vector<uint32_t>{0, 1, 1, 2, 2, 3, 3, 0}));
    DrawGeometry qf = quadMesh(DrawMode::Fill, verts, quad);
    EXPECT_EQ(qf.topology, Topology::Triangles);
    EXPECT_EQ(qf.indices, (std::vector<uint32_t>{0, 1, 2, 3, 0, 2}));
    DrawGeometry tl = triMesh(DrawMode::Line, verts, tris);
    EXPECT_EQ(tl.indices.size(), 12u);
    DrawGeometry tf = triMesh(DrawMode::Fill, verts, tris);
    EXPECT_EQ(tf.indices, tris);
    for (const auto* g : {&ql, &qf, &tl, &tf}) expectWellFormed(*g);
}

}  // namespace
}  // namespace sgl::drawutil
