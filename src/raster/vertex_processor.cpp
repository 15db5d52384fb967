// SPDX-License-Identifier: MIT
#include "raster/vertex_processor.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>

#include "util/prefetch.h"

namespace sgl {

namespace {

// A NaN with a payload that arithmetic does not produce: gl_Position is preset to it, so a
// shader that never writes gl_Position is told apart from one that writes NaN or infinity
// (pipeline.h: the first is an Error, the second drops the primitive and counts it).
constexpr uint32_t UnwrittenBits = 0x7fc0beefu;

enum class Shaded { Ok, NonFinite, Unwritten };

// A vertex's output as the vertex stage hands it to the program: gl_Position preset to the
// unwritten marker, the varyings it declares zero.
void presetOutput(VertexOut& out, int varyingCount) {
    out.gl_Position = vec4(std::bit_cast<float>(UnwrittenBits));
    out.gl_PointSize = 1.0f;
    for (int i = 0; i < varyingCount; ++i) out.varyings[i] = 0.0f;
}

// Copies a shaded vertex into its record `dst` and classifies its gl_Position.
Shaded storeOutput(const VertexOut& out, int varyingCount, float* dst) {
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
/// How many slots ahead of the one being shaded its output is requested for writing.
constexpr uint32_t ShadeAhead = 8;

/// Whether any of the `copies` mark arrays of `stride` bytes at `used` marks `slot`.
inline bool markedIn(const uint8_t* used, size_t stride, int copies, uint32_t slot) {
    uint8_t m = 0;
    for (int k = 0; k < copies; ++k) m |= used[size_t(k) * stride + slot];
    return m != 0;
}

/// Shades slots [0, count) from vertex indices index(slot) on the pool's threads; with `used`,
/// only the slots marked in one of its `copies` arrays of `markStride` bytes (the others are left
/// invalid and unwritten). Each slot is written by one thread only, so the result does not
/// depend on the thread count.
template <typename IndexOf>
uint32_t shadeSlots(const Program& program, const VertexAttribs& in, uint32_t count,
                    int varyingCount, ShadedVertices& out, ThreadPool& pool, IndexOf index,
                    const uint8_t* used = nullptr, size_t markStride = 0, int copies = 0) {
    std::atomic<uint32_t> bad{0};
    const uint32_t chunks = (count + ShadeChunk - 1) / ShadeChunk;
    pool.parallelFor(chunks, [&](uint32_t c) {
        uint32_t unwritten = 0;
        const uint32_t end = std::min(count, (c + 1) * ShadeChunk);
        // In locals: the byte stores to `valid` may alias anything, so what is read through
        // `out` would be read again for every slot.
        float* const records = out.data.data();
        const size_t stride = size_t(out.stride);
        uint8_t* const valid = out.valid.data();
        // The chunk's slots to shade, MaxVertexBatch at a time through Program::vertices.
        uint32_t batchSlots[MaxVertexBatch], batchIndices[MaxVertexBatch];
        VertexOut outs[MaxVertexBatch];
        int pending = 0;
        auto flush = [&] {
            if (pending == 0) return;
            for (int k = 0; k < pending; ++k) presetOutput(outs[k], varyingCount);
            program.vertices(in, batchIndices, pending, outs);
            for (int k = 0; k < pending; ++k) {
                const uint32_t slot = batchSlots[k];
                const Shaded r = storeOutput(outs[k], varyingCount, records + slot * stride);
                valid[slot] = r == Shaded::Ok ? 1 : 0;
                unwritten += r == Shaded::Unwritten ? 1 : 0;
            }
            pending = 0;
        };
        for (uint32_t slot = c * ShadeChunk; slot < end; ++slot) {
            // Other threads read these records last frame: requested for writing ahead, the
            // stores do not wait for those cores to give up their copies.
            if (slot + ShadeAhead < end) {
                const float* next = records + (slot + ShadeAhead) * stride;
                prefetchForWrite(next);
                prefetchForWrite(next + stride - 1);
            }
            if (used && !markedIn(used, markStride, copies, slot)) {
                valid[slot] = 0;
                continue;
            }
            batchSlots[pending] = slot;
            batchIndices[pending] = index(slot);
            if (++pending == MaxVertexBatch) flush();
        }
        flush();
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

namespace {

/// Index i of an index array of type T (possibly unaligned).
template <typename T>
uint32_t indexAt(const void* p, size_t i) {
    T v;
    std::memcpy(&v, static_cast<const uint8_t*>(p) + i * sizeof(T), sizeof(T));
    return uint32_t(v);
}

/// Element indices per parallel work item of the dense numbering.
constexpr uint32_t ElementChunk = 1 << 14;

/// The dense numbering, in parallel: slots[i] = index - lo (OutOfRangeSlot past the arrays),
/// and a mark at every slot some element names, in the marks of the thread that runs the
/// element's chunk (`marks`, `stride` bytes per thread of the pool, zeroed). Marks shared by
/// the threads cost more than they saved wherever a mesh's elements name vertices all over
/// it: two cores storing into the same lines take them from each other. On the 2-vCPU Zen 5
/// of 2026-12-25 (cores ~200 ns apart) the bunny's shared marks cost its 1080p black frame
/// 0.36 ms of 5.66 on two threads (against no marks at all). (Earlier the same day, on a Zen
/// 5 with cores nearer each other, shared marks had cost nothing.) The mark is stored whether
/// or not the slot holds one already: a mesh names each vertex about six times, so a test
/// first is a branch taken at random about one time in six (without it the bunny's black frame
/// took 8.95 -> 8.51 ms on one thread, 7 interleaved runs, 2026-12-25).
template <typename T>
void markDense(const void* indices, size_t first, uint32_t count, uint32_t vertexCount, uint32_t lo,
               std::vector<uint32_t>& slots, uint8_t* marksOfThreads, size_t stride,
               ThreadPool& pool) {
    pool.parallelFor((count + ElementChunk - 1) / ElementChunk, [&](uint32_t c) {
        // In locals: the byte stores below may alias anything, so values read through the
        // captured references would be read again for every element (20 instructions an
        // element where 8 do).
        const uint8_t* const in = static_cast<const uint8_t*>(indices) + first * sizeof(T);
        uint32_t* const out = slots.data();
        uint8_t* const marks = marksOfThreads + size_t(ThreadPool::currentThread()) * stride;
        const uint32_t n = vertexCount, base = lo;
        const uint32_t end = std::min(count, (c + 1) * ElementChunk);
        for (uint32_t i = c * ElementChunk; i < end; ++i) {
            const uint32_t index = indexAt<T>(in, i);
            if (index >= n) {
                out[i] = OutOfRangeSlot;
                continue;
            }
            const uint32_t slot = index - base;
            out[i] = slot;
            marks[slot] = 1;
        }
    });
}

/// Numbers the vertices the stream names and shades them (see shadeIndexStream).
template <typename T>
uint32_t shadeStream(const Program& program, const VertexAttribs& in, const void* indices,
                     size_t first, uint32_t count, int varyingCount, std::vector<uint32_t>& slots,
                     ShadedVertices& out, ThreadPool& pool) {
    // Dense numbering over the index range when it is compact (the usual case: the whole
    // vertex array, or a part of it found by a first pass); otherwise slots in order of first
    // use from a hash map, so sparse indices into a large array cost memory proportional to
    // the draw.
    const uint32_t vertexCount = in.vertexCount;
    const uint64_t limit = 4 * uint64_t(count) + 1024;
    uint32_t lo = 0, hi = vertexCount ? vertexCount - 1 : 0;
    if (vertexCount > limit) {
        lo = std::numeric_limits<uint32_t>::max();
        hi = 0;
        for (uint32_t i = 0; i < count; ++i) {
            const uint32_t index = indexAt<T>(indices, first + i);
            if (index >= vertexCount) continue;
            lo = std::min(lo, index);
            hi = std::max(hi, index);
        }
        if (lo > hi) lo = hi = 0;  // no index in range
    }
    uint32_t n = 0;
    const uint8_t* used = nullptr;
    if (uint64_t(hi) - lo + 1 <= limit) {
        n = vertexCount ? hi - lo + 1 : 0;
        // A multiple of 128 bytes per thread: no line (nor prefetched pair) holds two
        // threads' marks. A draw of one chunk is marked on the caller alone (thread 0), so a
        // small draw zeroes and reads one copy, not one per thread of the pool.
        out.usedStride = (size_t(n) + 127) & ~size_t(127);
        out.usedCopies = count <= ElementChunk ? 1 : pool.threads();
        out.used.assign(out.usedStride * size_t(out.usedCopies), 0);
        markDense<T>(indices, first, count, vertexCount, lo, slots, out.used.data(), out.usedStride,
                     pool);
        used = out.used.data();
    } else {
        out.vertexOfSlot.clear();
        std::unordered_map<uint32_t, uint32_t> map;
        for (uint32_t i = 0; i < count; ++i) {
            const uint32_t index = indexAt<T>(indices, first + i);
            if (index >= vertexCount) {
                slots[i] = OutOfRangeSlot;
                continue;
            }
            auto [it, inserted] = map.try_emplace(index, uint32_t(out.vertexOfSlot.size()));
            if (inserted) out.vertexOfSlot.push_back(index);
            slots[i] = it->second;
        }
        n = uint32_t(out.vertexOfSlot.size());
        lo = 0;
    }
    // Slots not named by any element are neither shaded nor read, so their records are not
    // cleared either.
    out.data.resize(size_t(n) * size_t(out.stride));
    out.valid.resize(n);
    const std::vector<uint32_t>& vertexOfSlot = out.vertexOfSlot;
    auto indexOf = [&](uint32_t slot) { return used ? lo + slot : vertexOfSlot[slot]; };
    const uint32_t bad = shadeSlots(program, in, n, varyingCount, out, pool, indexOf, used,
                                    out.usedStride, out.usedCopies);
    if (hasEdgeFlags(in)) {
        out.edge.resize(n);
        for (uint32_t s = 0; s < n; ++s) out.edge[s] = edgeFlagOf(in, indexOf(s));
    }
    return bad;
}

}  // namespace

uint32_t shadeIndexStream(const Program& program, const VertexAttribs& in, IndexType type,
                          const void* indices, size_t first, uint32_t count, int varyingCount,
                          std::vector<uint32_t>& slots, ShadedVertices& out, ThreadPool& pool) {
    out.stride = ShadedVertices::VaryingOffset + varyingCount;
    out.edge.clear();
    slots.resize(count);
    switch (type) {
        case IndexType::UInt8:
            return shadeStream<uint8_t>(program, in, indices, first, count, varyingCount, slots,
                                        out, pool);
        case IndexType::UInt16:
            return shadeStream<uint16_t>(program, in, indices, first, count, varyingCount, slots,
                                         out, pool);
        case IndexType::UInt32:
        case IndexType::None:
            break;
    }
    return shadeStream<uint32_t>(program, in, indices, first, count, varyingCount, slots, out,
                                 pool);
}

}  // namespace sgl
