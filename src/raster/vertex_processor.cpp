// SPDX-License-Identifier: MIT
#include "raster/vertex_processor.h"

#include <cmath>
#include <limits>
#include <unordered_map>

namespace sgl {

namespace {

// Runs the shader for one vertex into `dst`; returns false if it wrote no finite position.
bool shadeOne(const Program& program, const VertexAttribs& in, uint32_t index, int varyingCount,
              float* dst) {
    VertexOut out;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    out.gl_Position = vec4(nan);  // sentinel: a shader that never writes it leaves NaN
    for (int i = 0; i < varyingCount; ++i) out.varyings[i] = 0.0f;
    program.vertex(in, index, out);
    dst[0] = out.gl_Position.x;
    dst[1] = out.gl_Position.y;
    dst[2] = out.gl_Position.z;
    dst[3] = out.gl_Position.w;
    dst[ShadedVertices::PointSizeOffset] = out.gl_PointSize;
    for (int i = 0; i < varyingCount; ++i) dst[ShadedVertices::VaryingOffset + i] = out.varyings[i];
    return std::isfinite(dst[0]) && std::isfinite(dst[1]) && std::isfinite(dst[2]) &&
           std::isfinite(dst[3]);
}

}  // namespace

uint32_t shadeVertexRange(const Program& program, const VertexAttribs& in, uint32_t first,
                          uint32_t count, int varyingCount, ShadedVertices& out) {
    out.stride = ShadedVertices::VaryingOffset + varyingCount;
    out.data.resize(size_t(count) * size_t(out.stride));
    out.valid.assign(count, 0);
    uint32_t bad = 0;
    for (uint32_t i = 0; i < count; ++i) {
        out.valid[i] = shadeOne(program, in, first + i, varyingCount, out.at(i)) ? 1 : 0;
        bad += out.valid[i] ? 0 : 1;
    }
    return bad;
}

uint32_t shadeIndexedVertices(const Program& program, const VertexAttribs& in,
                              std::vector<uint32_t>& indices, int varyingCount,
                              ShadedVertices& out) {
    out.stride = ShadedVertices::VaryingOffset + varyingCount;
    out.data.clear();
    out.valid.clear();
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
            const bool ok = shadeOne(program, in, index, varyingCount, out.at(*slot));
            out.valid.push_back(ok ? 1 : 0);
            bad += ok ? 0 : 1;
        }
        index = *slot;
    }
    return bad;
}

}  // namespace sgl
