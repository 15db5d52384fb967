// SPDX-License-Identifier: MIT
// Stage 1 over index streams (raster/vertex_processor.h): every element gets the slot of its
// vertex, slots are numbered in order of first use, each unique vertex is shaded once, and
// indices past the arrays get OutOfRangeSlot. Covers 8/16/32-bit and unaligned indices, and
// the three ways slots are found: a table over the whole array, a table over the range the
// indices use in a far larger array, and a hash map for indices spread across such an array.
#include "raster/vertex_processor.h"

#include <gtest/gtest.h>

#include <atomic>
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

// The expected slots, computed the obvious way: a map from index to first-use order.
std::vector<uint32_t> expectedSlots(const std::vector<uint32_t>& idx, uint32_t vertexCount,
                                    std::vector<uint32_t>& order) {
    std::map<uint32_t, uint32_t> seen;
    std::vector<uint32_t> slots;
    for (uint32_t i : idx) {
        if (i >= vertexCount) {
            slots.push_back(OutOfRangeSlot);
            continue;
        }
        auto [it, inserted] = seen.try_emplace(i, uint32_t(order.size()));
        if (inserted) order.push_back(i);
        slots.push_back(it->second);
    }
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
    IndexProgram prog;
    VertexAttribs attribs;
    attribs.vertexCount = vertexCount;
    ShadedVertices out;
    std::vector<uint32_t> slots;
    ThreadPool pool(2);
    const uint32_t bad = shadeIndexStream(prog, attribs, type, bytes.data() + 1, first,
                                          uint32_t(idx.size()), 1, slots, out, pool);
    std::vector<uint32_t> order;
    EXPECT_EQ(slots, expectedSlots(idx, vertexCount, order));
    EXPECT_EQ(bad, 0u);
    EXPECT_EQ(prog.calls.load(), int(order.size())) << "each unique vertex shaded once";
    ASSERT_EQ(out.valid.size(), order.size());
    for (size_t s = 0; s < order.size(); ++s) {
        EXPECT_EQ(out.at(uint32_t(s))[0], float(order[s])) << "slot " << s;
        EXPECT_EQ(out.at(uint32_t(s))[ShadedVertices::VaryingOffset], float(order[s]));
        EXPECT_EQ(out.valid[s], 1);
    }
}

TEST(VertexProcessor, SlotsInOrderOfFirstUseOverTheWholeArray) {
    const std::vector<uint32_t> idx = {3, 1, 3, 2, 9, 0, 1, 9};
    check<uint32_t>(idx, 10, IndexType::UInt32);
    check<uint16_t>(idx, 10, IndexType::UInt16, 3);
    check<uint8_t>(idx, 10, IndexType::UInt8, 5);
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
