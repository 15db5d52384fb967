// SPDX-License-Identifier: MIT
// The geometry of the A3 skeleton (cube.js, sphere.js; seed-systems.md §3.5): the 8-corner
// wire cube and its Task 1/2 variants, the 24-vertex flat-normal cube, and the 30 x 15 band
// sphere with y-axis poles. Index lists are uint16, as the skeleton's Uint16Array buffers.
// The A3 tasks (app/) draw these; tests pin the exact vertex order.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "math/vec.h"
#include "scene/mesh.h"

namespace sgl::a3 {

// ---- Wire cube -----------------------------------------------------------------------------

/// The corners (+-1, +-1, +-1) in cube.js's order.
inline constexpr std::array<vec3, 8> WireCubePositions = {{
    {1, 1, 1},
    {1, 1, -1},
    {1, -1, 1},
    {-1, 1, 1},
    {-1, -1, 1},
    {-1, 1, -1},
    {1, -1, -1},
    {-1, -1, -1},
}};

/// The 12 edges as index pairs for Lines, in cube.js's order.
inline constexpr std::array<uint16_t, 24> WireCubeIndices = {
    0, 1, 0, 2, 0, 3, 1, 6, 1, 5, 2, 4, 2, 6, 4, 3, 7, 6, 7, 5, 7, 4, 3, 5,
};

namespace detail {
/// WireCubePositions mapped onto the box [lo, hi]: a -1 coordinate becomes lo, +1 becomes hi.
constexpr std::array<vec3, 8> wireBox(vec3 lo, vec3 hi) {
    std::array<vec3, 8> out{};
    for (size_t i = 0; i < 8; ++i) {
        const vec3& c = WireCubePositions[i];
        out[i] = vec3(c.x > 0 ? hi.x : lo.x, c.y > 0 ? hi.y : lo.y, c.z > 0 ? hi.z : lo.z);
    }
    return out;
}
}  // namespace detail

/// Task 1's left cube: x in {-4, -2}, y in {-1, 1}, z in {12, 14}; WireCubeIndices topology.
inline constexpr std::array<vec3, 8> Task1WireCubePositionsOne =
    detail::wireBox({-4, -1, 12}, {-2, 1, 14});
/// Task 1's right cube: x in {2, 4}, y in {-1, 1}, z in {12, 14}.
inline constexpr std::array<vec3, 8> Task1WireCubePositionsTwo =
    detail::wireBox({2, -1, 12}, {4, 1, 14});
/// Defined by the skeleton but unused by its tasks: x, y in {-1, 1}, z in {12, 14}.
inline constexpr std::array<vec3, 8> Task2WireCubePositions =
    detail::wireBox({-1, -1, 12}, {1, 1, 14});

// ---- Solid cube ----------------------------------------------------------------------------

namespace detail {
/// One face of the solid cube: outward normal n and tangents u, v with cross(u, v) = n. The
/// corners are n - u - v, n + u - v, n + u + v, n - u + v: counter-clockwise seen from outside.
struct CubeFace {
    vec3 n, u, v;
};
inline constexpr std::array<CubeFace, 6> CubeFaces = {{
    {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   // +z
    {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}},  // -z
    {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},   // +y
    {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},  // -y
    {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},   // +x
    {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},  // -x
}};
constexpr std::array<vec3, 24> cubePositions() {
    constexpr float su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
    std::array<vec3, 24> out{};
    for (size_t f = 0; f < 6; ++f)
        for (size_t k = 0; k < 4; ++k) {
            const CubeFace& c = CubeFaces[f];
            out[4 * f + k] = c.n + c.u * su[k] + c.v * sv[k];
        }
    return out;
}
constexpr std::array<vec3, 24> cubeNormals() {
    std::array<vec3, 24> out{};
    for (size_t i = 0; i < 24; ++i) out[i] = CubeFaces[i / 4].n;
    return out;
}
constexpr std::array<uint16_t, 36> cubeIndices() {
    constexpr uint16_t corner[6] = {0, 1, 2, 0, 2, 3};
    std::array<uint16_t, 36> out{};
    for (size_t i = 0; i < 36; ++i) out[i] = uint16_t(4 * (i / 6) + corner[i % 6]);
    return out;
}
}  // namespace detail

/// 24 vertices of the cube [-1, 1]^3, 4 per face, faces in the order +z, -z, +y, -y, +x, -x;
/// each face's 4 corners go counter-clockwise seen from outside (the MDN/lightgl layout:
/// the +z face is (-1,-1,1), (1,-1,1), (1,1,1), (-1,1,1)).
inline constexpr std::array<vec3, 24> CubePositions = detail::cubePositions();
/// The face normal of each vertex (flat shading).
inline constexpr std::array<vec3, 24> CubeNormals = detail::cubeNormals();
/// 2 triangles per face, (0,1,2) and (0,2,3) of its 4 vertices: counter-clockwise from outside.
inline constexpr std::array<uint16_t, 36> CubeIndices = detail::cubeIndices();

// ---- Sphere --------------------------------------------------------------------------------

inline constexpr int NumPhiBands = 30;    ///< longitude steps, j = 0 .. 29 (seam not repeated)
inline constexpr int NumThetaBands = 15;  ///< latitude steps, rows i = 0 .. 15
inline constexpr int SphereVertexCount = (NumThetaBands + 1) * NumPhiBands;   // 480
inline constexpr int SphereLineIndexCount = NumThetaBands * NumPhiBands * 4;  // 1800
inline constexpr int SphereTriIndexCount = NumThetaBands * NumPhiBands * 6;   // 2700

/// Index of sphere vertex (i, j): row i in [0, NumThetaBands], column j taken mod NumPhiBands.
constexpr int sphereVertexIndex(int i, int j) {
    return i * NumPhiBands + ((j % NumPhiBands) + NumPhiBands) % NumPhiBands;
}

/// Sphere vertex (i, j) on the unit sphere. theta = pi i / NumThetaBands is the colatitude
/// from +y (row 0 is the north pole (0, 1, 0), row 15 the south pole (0, -1, 0)), and
/// phi = 2 pi j / NumPhiBands is the longitude from +x towards +z:
///   (sin theta cos phi, cos theta, sin theta sin phi).
/// With this parameterisation SphereTriIndices are counter-clockwise seen from outside. The
/// pole rows are exact (each holds NumPhiBands coincident vertices, as in sphere.js).
vec3 sphereVertex(int i, int j);

/// The 480 vertices, row by row: index sphereVertexIndex(i, j).
std::span<const vec3> spherePositions();
/// Unit normals; equal to the positions (radius 1).
std::span<const vec3> sphereNormals();
/// 900 line segments for Lines: per cell (i, j), i < 15, (i,j)-(i,j+1) then (i+1,j)-(i,j).
std::span<const uint16_t> sphereIndices();
/// 900 triangles: per cell (i,j),(i,j+1),(i+1,j+1) and (i,j),(i+1,j+1),(i+1,j). The 60
/// triangles with two corners on a pole row are degenerate (zero area), as in sphere.js.
std::span<const uint16_t> sphereTriIndices();
/// Task 1's sphere: spherePositions() moved to z = +13 (positions only, SphereIndices lines).
std::span<const vec3> task1SpherePositions();

// ---- As Mesh -------------------------------------------------------------------------------

/// The solid cube as a Mesh (positions, normals, 12 triangles).
Mesh cubeMesh();
/// The sphere as a Mesh (positions, normals, 900 triangles, degenerate ones included).
Mesh sphereMesh();

}  // namespace sgl::a3
