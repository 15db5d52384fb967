// SPDX-License-Identifier: MIT
// Stage 1, vertex processing: runs Program::vertex once per unique vertex a draw uses and
// stores the results (clip position, point size, varyings) in a flat array.
#pragma once

#include <cstdint>
#include <vector>

#include "raster/state.h"
#include "shader/shader.h"
#include "util/thread_pool.h"

namespace sgl {

/// Shaded vertices, `stride` floats each: clip x, y, z, w, point size, then the varyings.
struct ShadedVertices {
    static constexpr int PositionOffset = 0;
    static constexpr int PointSizeOffset = 4;
    static constexpr int VaryingOffset = 5;

    int stride = VaryingOffset;
    std::vector<float> data;
    std::vector<uint8_t> valid;  ///< per slot: 1 when the vertex wrote a finite gl_Position
    /// Per slot edge flag (VertexAttribs::edgeFlag); empty when every flag is set.
    std::vector<uint8_t> edge;
    /// Working memory of shadeIndexStream, kept between draws so that a large draw does
    /// not allocate (and page-fault) its tables again every frame.
    /// Dense numbering: per thread of the pool (ThreadPool::currentThread), usedStride bytes
    /// from usedStride * thread, 1 at the slots that thread's elements named; a slot is used
    /// when any thread's mark is set.
    std::vector<uint8_t> used;
    size_t usedStride = 0;
    int usedCopies = 0;
    std::vector<uint32_t> vertexOfSlot;  ///< hash-map numbering: the vertex of each slot

    const float* at(uint32_t slot) const { return data.data() + size_t(slot) * size_t(stride); }
    float* at(uint32_t slot) { return data.data() + size_t(slot) * size_t(stride); }
};

/// Shades vertices [first, first + count) into slots 0..count-1, on the pool's threads
/// (Program::vertex is const and thread-safe by contract). Returns the number of
/// vertices that left gl_Position unwritten (they are marked invalid).
uint32_t shadeVertexRange(const Program& program, const VertexAttribs& in, uint32_t first,
                          uint32_t count, int varyingCount, ShadedVertices& out,
                          ThreadPool& pool);

/// The slot shadeIndexStream gives an element whose index is not below VertexAttribs::vertexCount.
constexpr uint32_t OutOfRangeSlot = 0xffffffffu;

/// Shades the vertices named by elements [first, first + count) of the index array `indices`
/// of `type` (None reads 32-bit indices), each unique vertex once, on the pool's threads;
/// slots[i] is element i's slot, or OutOfRangeSlot when its index is out of range. When the
/// in-range indices span at most 4 * count + 1024 vertices (always when the arrays are that
/// small), a vertex's slot is its index minus the smallest index of that span (0 when the
/// arrays are that small), so numbering is parallel too and slots no element names are left
/// invalid and unshaded; otherwise slots are numbered in order of first use (one sequential
/// pass through a hash map), so memory stays proportional to the draw.
uint32_t shadeIndexStream(const Program& program, const VertexAttribs& in, IndexType type,
                          const void* indices, size_t first, uint32_t count, int varyingCount,
                          std::vector<uint32_t>& slots, ShadedVertices& out, ThreadPool& pool);

}  // namespace sgl
