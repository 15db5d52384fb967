// SPDX-License-Identifier: MIT
// Stage 1 over index streams (raster/vertex_processor.h): every element gets the slot of its
// vertex, slots are numbered densely (index minus the range's start) or, for indices spread
// across a huge array, in order of first use; each unique vertex is shaded once, and
// indices past the arrays get OutOfRangeSlot. Covers 8/16/32-bit and unaligned indices, and
// the three ways slots are found: a table over the whole array, a table over the range the
// indices use in a far larger array, and a hash map for indices spread across such an array.
#include "raster/vertex_processor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <map>
#include <vector>

namespace sgl {
namespace {

// Writes the vertex index into gl_Position.x and varying 0 (no attribute is read, so the
// arrays may be declared huge) and counts its calls.
class IndexProgram final : public Program {
  public:
    mutable std::atomic<int> calls{0};
    VaryingLayout layout() const override {
        VaryingLayout l;
        l.count = 1;
        return l;
    }
    void vertex(const VertexAttribs&, uint32_t index, VertexOut& out) const override {
        ++calls;
        out.gl_Position = vec4(float(index), 0.0f, 0.0f, 1.0f);
        out.varyings[0] = float(index);
    }
    void fragment(FragmentQuad&) const override {}
};

// The expected slots, computed the obvious way from the documented numbering: dense (index
// minus the smallest in-range index, or minus 0 when the arrays are at most 4 * count + 1024
// vertices) when the in-range indices span at most that many vertices, else in order of first
// use. `slotCount` is the number of slots; `vertexOf` maps each named slot to its vertex.
std::vector<uint32_t> expectedSlots(const std::vector<uint32_t>& idx, uint32_t vertexCount,
                                    uint32_t& slotCount, std::map<uint32_t, uint32_t>& vertexOf) {
    const uint64_t limit = 4 * uint64_t(idx.size()) + 1024;
    uint32_t lo = 0, hi = vertexCount ? vertexCount - 1 : 0;
    if (vertexCount > limit) {
        lo = UINT32_MAX;
        hi = 0;
        for (uint32_t i : idx)
            if (i < vertexCount) lo = std::min(lo, i), hi = std::max(hi, i);
        if (lo > hi) lo = hi = 0;
    }
    const bool dense = uint64_t(hi) - lo + 1 <= limit;
    std::map<uint32_t, uint32_t> firstUse;
    std::vector<uint32_t> slots;
    for (uint32_t i : idx) {
        if (i >= vertexCount) {
            slots.push_back(OutOfRangeSlot);
            continue;
        }
        const uint32_t slot =
            dense ? i - lo : firstUse.try_emplace(i, uint32_t(firstUse.size())).first->second;
        slots.push_back(slot);
        vertexOf[slot] = i;
    }
    slotCount = dense ? (vertexCount ? hi - lo + 1 : 0) : uint32_t(firstUse.size());
    return slots;
}

template <typename T>
void check(const std::vector<uint32_t>& idx, uint32_t vertexCount, IndexType type,
           size_t first = 0) {
    SCOPED_TRACE(testing::Message() << "vertexCount " << vertexCount << ", " << sizeof(T) * 8
                                    << "-bit, first " << first);
    // The indices after `first` elements of padding, one byte off alignment.
    std::vector<uint8_t> bytes(1 + (first + idx.size()) * sizeof(T), 0xee);
    for (size_t i = 0; i < idx.size(); ++i) {
        const T v = T(idx[i]);
        ASSERT_EQ(uint32_t(v), idx[i]) << "index does not fit the type";
        std::memcpy(bytes.data() + 1 + (first + i) * sizeof(T), &v, sizeof v);
    }
    for (int threads : {1, 2, 3}) {
        SCOPED_TRACE(testing::Message() << threads << " threads");
        IndexProgram prog;
        VertexAttribs attribs;
        attribs.vertexCount = vertexCount;
        ShadedVertices out;
        std::vector<uint32_t> slots;
        ThreadPool pool(threads);
        const uint32_t bad = shadeIndexStream(prog, attribs, type, bytes.data() + 1, first,
                                              uint32_t(idx.size()), 1, slots, out, pool);
        uint32_t slotCount = 0;
        std::map<uint32_t, uint32_t> vertexOf;
        EXPECT_EQ(slots, expectedSlots(idx, vertexCount, slotCount, vertexOf));
        EXPECT_EQ(bad, 0u);
        EXPECT_EQ(prog.calls.load(), int(vertexOf.size())) << "each unique vertex shaded once";
        ASSERT_EQ(out.valid.size(), slotCount);
        for (uint32_t s = 0; s < slotCount; ++s) {
            const auto it = vertexOf.find(s);
            if (it == vertexOf.end()) {
                EXPECT_EQ(out.valid[s], 0) << "slot " << s << " is named by no element";
                continue;
            }
            EXPECT_EQ(out.at(s)[0], float(it->second)) << "slot " << s;
            EXPECT_EQ(out.at(s)[ShadedVertices::VaryingOffset], float(it->second));
            EXPECT_EQ(out.valid[s], 1);
        }
    }
}

TEST(VertexProcessor, DenseSlotsOverTheWholeArray) {
    const std::vector<uint32_t> idx = {3, 1, 3, 2, 9, 0, 1, 9};
    check<uint32_t>(idx, 10, IndexType::UInt32);
    check<uint16_t>(idx, 10, IndexType::UInt16, 3);
    check<uint8_t>(idx, 10, IndexType::UInt8, 5);
}

TEST(VertexProcessor, LongStreamOverSeveralWorkItems) {
    // 100,000 elements (several parallel work items of the dense numbering) naming 30,000 of
    // 40,000 vertices in a scattered order, with some past the arrays; also 16-bit.
    std::vector<uint32_t> idx;
    uint32_t x = 12345;
    for (int i = 0; i < 100000; ++i) {
        x = x * 1103515245u + 12345u;
        idx.push_back(i % 997 == 0 ? 40000 + (x >> 20) : (x >> 8) % 30000);
    }
    check<uint32_t>(idx, 40000, IndexType::UInt32);
    for (uint32_t& i : idx) i %= 65536;
    check<uint16_t>(idx, 40000, IndexType::UInt16, 1);
}

TEST(VertexProcessor, OutOfRangeIndicesGetNoSlot) {
    check<uint32_t>({1, 10, 99, 1, 0xffffffffu, 4}, 10, IndexType::UInt32);
    check<uint8_t>({255, 7, 200}, 8, IndexType::UInt8);
    check<uint32_t>({0, 1, 2}, 0, IndexType::UInt32);  // no vertices: nothing is in range
}

TEST(VertexProcessor, CompactRangeInAHugeArray) {
    // 2^30 vertices declared: the table covers only the indices' range, not the array.
    std::vector<uint32_t> idx;
    for (uint32_t i = 0; i < 300; ++i) idx.push_back(1000000 + (i * 7) % 97);
    idx.push_back(1u << 31);  // out of range
    check<uint32_t>(idx, 1u << 30, IndexType::UInt32);
}

TEST(VertexProcessor, SpreadIndicesInAHugeArray) {
    // Indices far apart in a huge array: slots come from a hash map, same result.
    std::vector<uint32_t> idx;
    for (uint32_t i = 0; i < 200; ++i) idx.push_back((i % 50) * 20000003u % (1u << 30));
    idx.push_back(0xfffffff0u);
    check<uint32_t>(idx, 1u << 30, IndexType::UInt32, 2);
}

}  // namespace
}  // namespace sgl
