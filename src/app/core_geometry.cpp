// SPDX-License-Identifier: MIT
#include "app/core_geometry.h"

#include <cmath>

#include "shader/builtin_programs.h"
#include "util/check.h"

namespace sgl {

CoreMesh makeUvSphere(float radius, int slices, int stacks) {
    CHECK_GE(slices, 3);
    CHECK_GE(stacks, 2);
    CoreMesh m;
    // Grid of (slices + 1) x (stacks + 1) vertices: column i at longitude theta, row j at
    // polar angle phi from +y. theta = 0 is +z and grows towards +x, so seen from outside
    // columns run left to right and rows top to bottom.
    const auto index = [slices](int i, int j) { return uint32_t(j * (slices + 1) + i); };
    for (int j = 0; j <= stacks; ++j) {
        const double phi = PiD * j / stacks;
        for (int i = 0; i <= slices; ++i) {
            const double theta = 2.0 * PiD * i / slices;
            const vec3 n(float(std::sin(phi) * std::sin(theta)), float(std::cos(phi)),
                         float(std::sin(phi) * std::cos(theta)));
            m.positions.push_back(n * radius);
            m.normals.push_back(n);
        }
    }
    // Each grid cell a (top left), b (bottom left), c (bottom right), d (top right) gives
    // a-b-c and a-c-d, counter-clockwise from outside; at the poles one of them collapses to
    // zero area and is left out.
    for (int j = 0; j < stacks; ++j) {
        for (int i = 0; i < slices; ++i) {
            const uint32_t a = index(i, j), b = index(i, j + 1), c = index(i + 1, j + 1),
                           d = index(i + 1, j);
            if (j != stacks - 1) m.triangles.insert(m.triangles.end(), {a, b, c});
            if (j != 0) m.triangles.insert(m.triangles.end(), {a, c, d});
        }
    }
    // Wireframe: meridians (not the duplicated seam column) and the inner parallels.
    for (int i = 0; i < slices; ++i)
        for (int j = 0; j < stacks; ++j) m.edges.insert(m.edges.end(), {index(i, j), index(i, j + 1)});
    for (int j = 1; j < stacks; ++j)
        for (int i = 0; i < slices; ++i)
            m.edges.insert(m.edges.end(), {index(i, j), index(i + 1, j)});
    return m;
}

CoreMesh makeCube(float halfSize, int divisions) {
    CHECK_GE(divisions, 1);
    struct Face {
        vec3 n, u, v;  // outward normal and in-plane axes with cross(u, v) == n
    };
    static constexpr Face Faces[6] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    };
    CoreMesh m;
    const int side = divisions + 1;  // vertices per grid row
    for (const Face& f : Faces) {
        const uint32_t base = uint32_t(m.positions.size());
        const auto index = [base, side](int i, int j) { return base + uint32_t(j * side + i); };
        for (int j = 0; j <= divisions; ++j) {
            for (int i = 0; i <= divisions; ++i) {
                // s, t in [-1, 1] along u and v.
                const float s = -1.0f + 2.0f * float(i) / float(divisions);
                const float t = -1.0f + 2.0f * float(j) / float(divisions);
                m.positions.push_back((f.n + f.u * s + f.v * t) * halfSize);
                m.normals.push_back(f.n);
            }
        }
        // Cell a (s, t), b (s+, t), c (s+, t+), d (s, t+): counter-clockwise about n.
        for (int j = 0; j < divisions; ++j) {
            for (int i = 0; i < divisions; ++i) {
                const uint32_t a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1),
                               d = index(i, j + 1);
                m.triangles.insert(m.triangles.end(), {a, b, c, a, c, d});
            }
        }
        // Every grid line of the face. Lines on the cube's edges appear once per adjacent
        // face; the second copy fails a Less depth test, so drawing it twice is harmless.
        for (int j = 0; j <= divisions; ++j)
            for (int i = 0; i < divisions; ++i)
                m.edges.insert(m.edges.end(), {index(i, j), index(i + 1, j)});
        for (int i = 0; i <= divisions; ++i)
            for (int j = 0; j < divisions; ++j)
                m.edges.insert(m.edges.end(), {index(i, j), index(i, j + 1)});
    }
    return m;
}

CoreMesh makeQuad(float x0, float y0, float x1, float y1, float z) {
    CoreMesh m;
    m.positions = {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
    m.normals.assign(4, vec3(0, 0, 1));
    m.triangles = {0, 1, 2, 0, 2, 3};
    m.edges = {0, 1, 1, 2, 2, 3, 3, 0};
    return m;
}

CoreMesh makeCheckerboard(int cells, float halfSize, vec4 a, vec4 b) {
    CHECK_GE(cells, 1);
    CoreMesh m;
    const float step = 2.0f * halfSize / float(cells);
    for (int j = 0; j < cells; ++j) {
        for (int i = 0; i < cells; ++i) {
            const float x0 = -halfSize + step * float(i), y0 = -halfSize + step * float(j);
            const uint32_t base = uint32_t(m.positions.size());
            m.positions.insert(m.positions.end(), {{x0, y0, 0}, {x0 + step, y0, 0},
                                                   {x0 + step, y0 + step, 0}, {x0, y0 + step, 0}});
            m.normals.insert(m.normals.end(), 4, vec3(0, 0, 1));
            m.colors.insert(m.colors.end(), 4, (i + j) % 2 == 0 ? a : b);
            m.triangles.insert(m.triangles.end(),
                               {base, base + 1, base + 2, base, base + 2, base + 3});
        }
    }
    return m;
}

VertexAttribs attribsOf(const CoreMesh& mesh) {
    CHECK_EQ(mesh.normals.size(), mesh.positions.size());
    CHECK(mesh.colors.empty() || mesh.colors.size() == mesh.positions.size());
    VertexAttribs va;
    va.vertexCount = uint32_t(mesh.positions.size());
    AttribArray& p = va.attrib[attrib::Position];
    p.data = mesh.positions.data();
    p.size = 3;
    p.stride = int(sizeof(vec3));
    AttribArray& n = va.attrib[attrib::Normal];
    n.data = mesh.normals.data();
    n.size = 3;
    n.stride = int(sizeof(vec3));
    if (!mesh.colors.empty()) {
        AttribArray& c = va.attrib[attrib::Color];
        c.data = mesh.colors.data();
        c.size = 4;
        c.stride = int(sizeof(vec4));
    }
    return va;
}

}  // namespace sgl
