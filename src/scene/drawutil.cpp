// SPDX-License-Identifier: MIT
#include "scene/drawutil.h"

#include <cmath>

#include "util/check.h"

namespace sgl::drawutil {
namespace {

/// Lines along each polygon's boundary: corners c0..c(n-1) give (c0,c1), ..., (c(n-1),c0).
std::vector<uint32_t> polygonEdges(std::span<const uint32_t> faces, size_t n) {
    std::vector<uint32_t> lines;
    lines.reserve(faces.size() * 2);
    for (size_t f = 0; f + n <= faces.size(); f += n)
        for (size_t k = 0; k < n; ++k) {
            lines.push_back(faces[f + k]);
            lines.push_back(faces[f + (k + 1) % n]);
        }
    return lines;
}

/// The three in-plane coordinates a grid uses: `a` and `b` span the plane, the third is 0.
DrawGeometry grid(int size, int axisA, int axisB) {
    DrawGeometry g;
    g.topology = Topology::Lines;
    for (int k = -size; k <= size; ++k) {
        // A line along b at a = k, then a line along a at b = k.
        vec3 p0(0.0f), p1(0.0f), q0(0.0f), q1(0.0f);
        p0[axisA] = p1[axisA] = float(k);
        p0[axisB] = float(-size);
        p1[axisB] = float(size);
        q0[axisB] = q1[axisB] = float(k);
        q0[axisA] = float(-size);
        q1[axisA] = float(size);
        for (const vec3& p : {p0, p1, q0, q1}) {
            g.indices.push_back(uint32_t(g.positions.size()));
            g.positions.push_back(p);
        }
    }
    return g;
}

}  // namespace

std::vector<uint32_t> trianglesFromQuads(std::span<const uint32_t> quads) {
    std::vector<uint32_t> tris;
    tris.reserve(quads.size() / 4 * 6);
    for (size_t q = 0; q + 4 <= quads.size(); q += 4) {
        const uint32_t* v = &quads[q];
        tris.insert(tris.end(), {v[0], v[1], v[2], v[3], v[0], v[2]});
    }
    return tris;
}

DrawGeometry xyzAxis() {
    DrawGeometry g;
    g.topology = Topology::Lines;
    const vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (const vec3& a : axes) {
        // The axis colour equals its direction: red X, green Y, blue Z.
        g.positions.insert(g.positions.end(), {vec3(0.0f), a});
        g.colors.insert(g.colors.end(), {a, a});
    }
    g.indices = {0, 1, 2, 3, 4, 5};
    return g;
}

DrawGeometry xyGrid(int size) { return grid(size, 0, 1); }
DrawGeometry yzGrid(int size) { return grid(size, 1, 2); }
DrawGeometry zxGrid(int size) { return grid(size, 2, 0); }

DrawGeometry quadMesh(DrawMode mode, std::span<const vec3> verts, std::span<const uint32_t> faces) {
    DrawGeometry g;
    g.positions.assign(verts.begin(), verts.end());
    if (mode == DrawMode::Line) {
        g.topology = Topology::Lines;
        g.indices = polygonEdges(faces, 4);
    } else {
        g.topology = Topology::Triangles;
        g.quads.assign(faces.begin(), faces.end() - faces.size() % 4);
        g.indices = trianglesFromQuads(g.quads);
    }
    return g;
}

DrawGeometry triMesh(DrawMode mode, std::span<const vec3> verts, std::span<const uint32_t> faces) {
    DrawGeometry g;
    g.positions.assign(verts.begin(), verts.end());
    if (mode == DrawMode::Line) {
        g.topology = Topology::Lines;
        g.indices = polygonEdges(faces, 3);
    } else {
        g.topology = Topology::Triangles;
        g.indices.assign(faces.begin(), faces.end() - faces.size() % 3);
    }
    return g;
}

DrawGeometry cube(DrawMode mode, float size) {
    float h = size * 0.5f;
    vec3 verts[8];
    for (int k = 0; k < 8; ++k)
        verts[k] = vec3((k & 1) ? h : -h, (k & 2) ? h : -h, (k & 4) ? h : -h);
    // Each quad goes -u-v, +u-v, +u+v, -u+v with cross(u, v) the outward normal.
    const uint32_t faces[24] = {
        1, 3, 7, 5,  // +x (u = y, v = z)
        2, 6, 7, 3,  // +y (u = z, v = x)
        0, 4, 6, 2,  // -x (u = z, v = y)
        0, 1, 5, 4,  // -y (u = x, v = z)
        4, 5, 7, 6,  // +z (u = x, v = y)
        0, 2, 3, 1,  // -z (u = y, v = x)
    };
    return quadMesh(mode, verts, faces);
}

DrawGeometry circle(DrawMode mode, float size, int numdiv) {
    CHECK_GE(numdiv, 3);
    DrawGeometry g;
    g.topology = mode == DrawMode::Line ? Topology::LineLoop : Topology::TriangleFan;
    double r = 0.5 * size;
    for (int k = 0; k < numdiv; ++k) {
        double a = 2.0 * PiD * k / numdiv;
        g.indices.push_back(uint32_t(k));
        g.positions.push_back(vec3(float(r * std::cos(a)), float(r * std::sin(a)), 0.0f));
    }
    return g;
}

DrawGeometry sphere(DrawMode mode, float radius, int slices, int stacks) {
    CHECK_GE(slices, 3);
    CHECK_GE(stacks, 2);
    DrawGeometry g;
    auto at = [slices](int t, int s) { return uint32_t(t * slices + s % slices); };
    // Vertices, row t = 0 (phi = 0, +z pole) to t = stacks (-z pole); poles set exactly.
    for (int t = 0; t <= stacks; ++t) {
        double phi = PiD * t / stacks;
        double sp = (t == 0 || t == stacks) ? 0.0 : std::sin(phi);
        double cp = t == 0 ? 1.0 : (t == stacks ? -1.0 : std::cos(phi));
        for (int s = 0; s < slices; ++s) {
            double theta = 2.0 * PiD * s / slices;
            vec3 n(float(sp * std::cos(theta)), float(sp * std::sin(theta)), float(cp));
            g.normals.push_back(n);
            g.positions.push_back(n * radius);
        }
    }
    if (mode == DrawMode::Line) {
        g.topology = Topology::Lines;
        // Parallels on the inner rows (the pole rows would be points), then meridians.
        for (int t = 1; t < stacks; ++t)
            for (int s = 0; s < slices; ++s)
                g.indices.insert(g.indices.end(), {at(t, s), at(t, s + 1)});
        for (int t = 0; t < stacks; ++t)
            for (int s = 0; s < slices; ++s)
                g.indices.insert(g.indices.end(), {at(t, s), at(t + 1, s)});
    } else {
        g.topology = Topology::Triangles;
        // (t,s) -> (t+1,s) -> (t+1,s+1) -> (t,s+1) is counter-clockwise from outside, since
        // d/dphi x d/dtheta points outwards.
        for (int t = 0; t < stacks; ++t)
            for (int s = 0; s < slices; ++s)
                g.quads.insert(g.quads.end(),
                               {at(t, s), at(t + 1, s), at(t + 1, s + 1), at(t, s + 1)});
        g.indices = trianglesFromQuads(g.quads);
    }
    return g;
}

}  // namespace sgl::drawutil
