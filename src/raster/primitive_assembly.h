// SPDX-License-Identifier: MIT
// Stage 2, primitive assembly: turns a topology and a sequence of vertex slots into points,
// lines and triangles, each with its provoking vertex (GL 4.6 §10.1, table 10.1/§13.4).
#pragma once

#include <cstdint>
#include <vector>

#include "raster/state.h"

namespace sgl {

/// One assembled primitive: `vertexCount` (1, 2 or 3) slots into ShadedVertices, in the
/// order that defines the winding, plus the slot whose flat varyings the primitive uses.
struct AssembledPrimitive {
    uint32_t v[3] = {0, 0, 0};
    uint32_t provoking = 0;
    /// Triangles: bit i set when edge v[i] -> v[(i + 1) % 3] is an edge of the original
    /// polygon (not a diagonal added by splitting quads and polygons). Polygon modes LINE and
    /// POINT draw only those edges and the vertices that start them.
    uint8_t edges = 7;
};

/// Number of vertices per primitive of a topology (1, 2 or 3).
int verticesPerPrimitive(Topology t);

/// Number of primitives `n` vertices of a topology form (GL 4.6 §10.1).
uint64_t primitiveCount(Topology t, uint64_t n);

/// Triangle i of independent triangles (Topology::Triangles) over `slots`: elements 3i, 3i + 1,
/// 3i + 2, provoking the last or the first. The front end forms these on the fly from the
/// slots rather than reading them from assemblePrimitives' array (a copy of 20 bytes per
/// triangle, written by one thread: 8 ms a frame on a million triangles).
inline AssembledPrimitive assembledTriangle(const uint32_t* slots, size_t i, bool lastProvoking) {
    const uint32_t* s = slots + 3 * i;
    return {{s[0], s[1], s[2]}, lastProvoking ? s[2] : s[0], 7};
}

/// Line i of independent lines (Topology::Lines) over `slots`: elements 2i, 2i + 1, provoking
/// the last or the first; formed on the fly for the same reason (a wireframe of the
/// million-triangle sphere has 1.5M lines).
inline AssembledPrimitive assembledLine(const uint32_t* slots, size_t i, bool lastProvoking) {
    const uint32_t* s = slots + 2 * i;
    return {{s[0], s[1], 0}, lastProvoking ? s[1] : s[0], 7};
}

/// Assembles `slots` (one per element of the draw, in draw order) into primitives.
/// Incomplete trailing primitives are ignored, as GL does.
void assemblePrimitives(Topology topology, ProvokingVertex provoking,
                        const std::vector<uint32_t>& slots, std::vector<AssembledPrimitive>& out);

}  // namespace sgl
