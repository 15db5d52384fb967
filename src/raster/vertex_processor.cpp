// SPDX-License-Identifier: MIT
#include "raster/vertex_processor.h"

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

uint32_t shadeVertexRange(const Program& program, const VertexAttribs& in, uint32_t first,
                          uint32_t count, int varyingCount, ShadedVertices& out) {
    out.stride = ShadedVertices::VaryingOffset + varyingCount;
    out.data.resize(size_t(count) * size_t(out.stride));
    out.valid.assign(count, 0);
    uint32_t bad = 0;
    for (uint32_t i = 0; i < count; ++i) {
        const Shaded r = shadeOne(program, in, first + i, varyingCount, out.at(i));
        out.valid[i] = r == Shaded::Ok ? 1 : 0;
        bad += r == Shaded::Unwritten ? 1 : 0;
    }
    out.edge.clear();
    if (hasEdgeFlags(in)) {
        out.edge.resize(count);
        for (uint32_t i = 0; i < count; ++i) out.edge[i] = edgeFlagOf(in, first + i);
    }
    return bad;
}

uint32_t shadeIndexedVertices(const Program& program, const VertexAttribs& in,
                              std::vector<uint32_t>& indices, int varyingCount,
                              ShadedVertices& out) {
    out.stride = ShadedVertices::VaryingOffset + varyingCount;
    out.data.clear();
    out.valid.clear();
    out.edge.clear();
    const bool edges = hasEdgeFlags(in);
    uint32_t lo = std::numeric_limits<uint32_t>::max(), hi = 0;
    for (uint32_t i : indices) {
        lo = std::min(lo, i);
        hi = std::max(hi, i);
    }
    if (indices.empty()) return 0;
    // Map index -> slot. A dense table when the index range is compact (the usual case),
    // a hash map otherwise, so sparse indices cost memory proportional to the draw.
    const uint64_t range = uint64_t(hi) - lo + 1;
    const bool dense = range <= 4 * uint64_t(indices.size()) + 1024;
    constexpr uint32_t Unset = std::numeric_limits<uint32_t>::max();
    std::vector<uint32_t> table;
    std::unordered_map<uint32_t, uint32_t> map;
    if (dense) table.assign(size_t(range), Unset);
    uint32_t bad = 0, slots = 0;
    for (uint32_t& index : indices) {
        uint32_t* slot;
        if (dense) {
            slot = &table[index - lo];
        } else {
            auto [it, inserted] = map.try_emplace(index, Unset);
            slot = &it->second;
        }
        if (*slot == Unset) {
            *slot = slots++;
            out.data.resize(size_t(slots) * size_t(out.stride));
            const Shaded r = shadeOne(program, in, index, varyingCount, out.at(*slot));
            out.valid.push_back(r == Shaded::Ok ? 1 : 0);
            if (edges) out.edge.push_back(edgeFlagOf(in, index));
            bad += r == Shaded::Unwritten ? 1 : 0;
        }
        index = *slot;
    }
    return bad;
}

}  // namespace sgl
