// SPDX-License-Identifier: MIT
#include "raster/vertex_processor.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace sgl {

namespace {

// A NaN with a payload that arithmetic does not produce: gl_Position is preset to it, so a
// shader that never writes gl_Position is told apart from one that writes NaN or infinity
// (pipeline.h: the first is an Error, the second drops the primitive and counts it).
constexpr uint32_t UnwrittenBits = 0x7fc0beefu;

enum class Shaded { Ok, NonFinite, Unwritten };

// Runs the shader for one vertex into `dst`.
Shaded shadeOne(const Program& program, const VertexAttribs& in, uint32_t index, int varyingCount,
                float* dst) {
    VertexOut out;
    out.gl_Position = vec4(std::bit_cast<float>(UnwrittenBits));
    for (int i = 0; i < varyingCount; ++i) out.varyings[i] = 0.0f;
    program.vertex(in, index, out);
    dst[0] = out.gl_Position.x;
    dst[1] = out.gl_Position.y;
    dst[2] = out.gl_Position.z;
    dst[3] = out.gl_Position.w;
    dst[ShadedVertices::PointSizeOffset] = out.gl_PointSize;
    for (int i = 0; i < varyingCount; ++i) dst[ShadedVertices::VaryingOffset + i] = out.varyings[i];
    bool finite = true;
    for (int k = 0; k < 4; ++k) {
        if (std::bit_cast<uint32_t>(dst[k]) == UnwrittenBits) return Shaded::Unwritten;
        finite = finite && std::isfinite(dst[k]);
    }
    return finite ? Shaded::Ok : Shaded::NonFinite;
}

/// True when some edge flag may be clear, so ShadedVertices::edge must be filled.
bool hasEdgeFlags(const VertexAttribs& in) {
    return in.edgeFlag.data != nullptr || in.edgeFlag.constant.x == 0.0f;
}

uint8_t edgeFlagOf(const VertexAttribs& in, uint32_t index) {
    return in.edgeFlag.fetch(index).x != 0.0f ? 1 : 0;
}

}  // namespace

namespace {

/// Vertices per parallel work item: large enough that scheduling costs nothing next to the
/// shading, small enough to balance two to eight threads on a draw of a few thousand.
constexpr uint32_t ShadeChunk = 2048;

/// Shades slots [0, count) from vertex indices index(slot) on the pool's threads. Each slot
/// is written by one thread only, so the result does not depend on the thread count.
template <typename IndexOf>
uint32_t shadeSlots(const Program& program, const VertexAttribs& in, uint32_t count,
                    int varyingCount, ShadedVertices& out, ThreadPool& pool, IndexOf index) {
    std::atomic<uint32_t> bad{0};
    const uint32_t chunks = (count + ShadeChunk - 1) / ShadeChunk;
    pool.parallelFor(chunks, [&](uint32_t c) {
        uint32_t unwritten = 0;
        const uint32_t end = std::min(count, (c + 1) * ShadeChunk);
        for (uint32_t slot = c * ShadeChunk; slot < end; ++slot) {
            const Shaded r = shadeOne(program, in, index(slot), varyingCount, out.at(slot));
            out.valid[slot] = r == Shaded::Ok ? 1 : 0;
            unwritten += r == Shaded::Unwritten ? 1 : 0;
        }
        bad.fetch_add(unwritten, std::memory_order_relaxed);
    });
    return bad.load();
}

}  // namespace

uint32_t shadeVertexRange(const Program& program, const VertexAttribs& in, uint32_t first,
                          uint32_t count, int varyingCount, ShadedVertices& out,
                          ThreadPool& pool) {
    out.stride = ShadedVertices::VaryingOffset + varyingCount;
    out.data.resize(size_t(count) * size_t(out.stride));
    out.valid.assign(count, 0);
    const uint32_t bad = shadeSlots(program, in, count, varyingCount, out, pool,
                                    [first](uint32_t slot) { return first + slot; });
    out.edge.clear();
    if (hasEdgeFlags(in)) {
        out.edge.resize(count);
        for (uint32_t i = 0; i < count; ++i) out.edge[i] = edgeFlagOf(in, first + i);
    }
    return bad;
}

uint32_t shadeIndexedVertices(const Program& program, const VertexAttribs& in,
                              std::vector<uint32_t>& indices, int varyingCount,
                              ShadedVertices& out, ThreadPool& pool) {
    out.stride = ShadedVertices::VaryingOffset + varyingCount;
    out.data.clear();
    out.valid.clear();
    out.edge.clear();
    if (indices.empty()) return 0;
    uint32_t lo = std::numeric_limits<uint32_t>::max(), hi = 0;
    for (uint32_t i : indices) {
        lo = std::min(lo, i);
        hi = std::max(hi, i);
    }
    // Pass 1 (sequential): give each unique index a slot in order of first use and rewrite
    // the indices to slots. A dense table when the index range is compact (the usual case),
    // a hash map otherwise, so sparse indices cost memory proportional to the draw.
    const uint64_t range = uint64_t(hi) - lo + 1;
    const bool dense = range <= 4 * uint64_t(indices.size()) + 1024;
    constexpr uint32_t Unset = std::numeric_limits<uint32_t>::max();
    std::vector<uint32_t>& table = out.slotTable;
    std::unordered_map<uint32_t, uint32_t> map;
    if (dense) table.assign(size_t(range), Unset);
    std::vector<uint32_t>& vertexOfSlot = out.vertexOfSlot;
    vertexOfSlot.clear();
    for (uint32_t& index : indices) {
        uint32_t* slot;
        if (dense) {
            slot = &table[index - lo];
        } else {
            auto [it, inserted] = map.try_emplace(index, Unset);
            slot = &it->second;
        }
        if (*slot == Unset) {
            *slot = uint32_t(vertexOfSlot.size());
            vertexOfSlot.push_back(index);
        }
        index = *slot;
    }
    // Pass 2 (parallel): shade the unique vertices.
    const uint32_t slots = uint32_t(vertexOfSlot.size());
    out.data.resize(size_t(slots) * size_t(out.stride));
    out.valid.assign(slots, 0);
    const uint32_t bad = shadeSlots(program, in, slots, varyingCount, out, pool,
                                    [&](uint32_t slot) { return vertexOfSlot[slot]; });
    if (hasEdgeFlags(in)) {
        out.edge.resize(slots);
        for (uint32_t s = 0; s < slots; ++s) out.edge[s] = edgeFlagOf(in, vertexOfSlot[s]);
    }
    return bad;
}

}  // namespace sgl
