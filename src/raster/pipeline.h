// SPDX-License-Identifier: MIT
// The draw entry point of raster/: vertex processing -> primitive assembly -> clipping ->
// setup (divide, viewport, cull, polygon mode, offset) -> binning -> per-tile rasterization
// -> fragment operations. Start reading here; docs/ARCHITECTURE.md maps each stage to its file.
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

#include "raster/binner.h"
#include "raster/framebuffer.h"
#include "raster/primitive_assembly.h"
#include "raster/setup.h"
#include "raster/state.h"
#include "raster/vertex_processor.h"
#include "shader/shader.h"
#include "util/arena.h"
#include "util/error.h"
#include "util/thread_pool.h"

namespace sgl {

/// One draw: `count` elements starting at element `first` of the vertex arrays
/// (IndexType::None) or of the index array `indices`.
struct DrawCall {
    Topology topology = Topology::Triangles;
    uint32_t first = 0;
    uint32_t count = 0;
    IndexType indexType = IndexType::None;
    const void* indices = nullptr;
};

/// What a draw did, for tests and statistics.
struct DrawStats {
    uint64_t primitives = 0;     ///< assembled
    uint64_t invalid = 0;        ///< dropped: an index out of range or a non-finite position
    uint64_t culled = 0;         ///< by face culling or zero area
    uint64_t clippedAway = 0;    ///< wholly outside the clip volume
    uint64_t fragments = 0;      ///< written (passed every test)
    /// Tiles in which a triangle was skipped whole because it lies behind everything the tile
    /// held (coarse depth rejection; the image is the same as without it).
    uint64_t hiddenInTile = 0;
};

/// The order in which a draw hands the tiles of a tilesX x tilesY grid (row-major tile
/// numbers) to `threads` threads. ThreadPool gives index i first to thread i % threads, so
/// thread o's indices are given the tiles of the tile rows r with r % threads == o, row by
/// row (the rows Renderer::resolveClears gives it), and once those run out the next
/// thread's: each thread owns whole rows of tiles, contiguous in memory. Dealt in row-major
/// order, neighbouring tiles of a row went to different threads, and each core's hardware
/// prefetcher, streaming a tile's 256-byte pieces of rows, pulled in lines of the neighbour's
/// tile, which the other core then had to take back: on the 2-vCPU development machine
/// (cores ~200 ns apart, 2026-12-25) the 1080p bunny's colour and depth clears cost 3 and 6
/// times as much on two threads as on one, and its black frame took 7.51 ms on two threads
/// against 8.37 on one (5.69 ms in this order). A permutation of the tiles for any thread
/// count; the images do not depend on it.
std::vector<uint32_t> tileOrder(int tilesX, int tilesY, int threads);

class Renderer {
public:
  /// Assembled primitives set up before the bins are rasterized and the batch memory reused.
  /// Each batch visits every tile it touches once (requesting its lines, reading its depth
  /// bound), so fewer, larger batches touch the framebuffer less; smaller ones keep the set-up
  /// records (152 bytes each) nearer the core and give coarse depth rejection more batches to
  /// work from. On the 75K-triangle bunny at 1080p on an AMD Zen 3 (2 vCPUs, 512 KiB L2,
  /// 2026-12-21), 32K against 8K: -4.1% instructions a frame, and medians of 9 interleaved runs
  /// 4-20% faster (black and phong, 1 and 2 threads); the 1M sphere -1.0% instructions, 16%
  /// faster at 2 threads. (On a Zen 5 in 2026-12, 8K had measured faster on a quiet machine.)
  /// The records of a batch, 5 MiB at most, are far below the peak memory target's margin.
  static constexpr size_t BatchPrimitives = size_t(1) << 15;

  /// Draws into `fb`. Bad arguments (null indices, a program with too many varyings) give an
  /// Error and draw nothing; primitives with out-of-range indices or without a finite
  /// gl_Position are dropped and counted, and a program that never writes gl_Position
  /// gives an Error after the rest of the draw is done. Clears deferred on `fb`
  /// (Framebuffer::deferClearColor) are applied first, tile by tile as the tiles are
  /// rasterized. When draw returns, whatever it returns, no colour clear is left, so the
  /// image is complete; the depth clear of the tiles the draw did not touch stays deferred
  /// (Framebuffer::depthKey sees it; resolveClears applies it).
  Result<DrawStats> draw(Framebuffer& fb, const PipelineState& state, const Program& program,
                         const VertexAttribs& attribs, const DrawCall& call);

  /// Applies the clears deferred on `fb`, in bands of tiles on the pool's threads; with
  /// `depthToo` false, only the colour clear (softgl's glFinish: the image is complete, and
  /// only a reader of depth needs the rest).
  void resolveClears(Framebuffer& fb, bool depthToo = true);
  void resolveColorClears(Framebuffer& fb) { resolveClears(fb, false); }

  /// The threads that rasterize tiles: `pool`, or ThreadPool::shared() when null (the
  /// default). Images are identical for every pool size.
  void setThreadPool(ThreadPool* pool) { pool_ = pool; }

private:
    struct Batch;
    Result<DrawStats> drawPrimitives(Framebuffer& fb, const PipelineState& state,
                                     const Program& program, const VertexAttribs& attribs,
                                     const DrawCall& call);
    /// Set-up records written where they will stay: next() is the slot past the last (its
    /// contents are whatever it held), push() keeps what was written there. The front end sets
    /// a triangle or a line up in place this way, where building it aside and appending it
    /// copied its 152 or 128 bytes. Capacity is kept from batch to batch.
    template <class T>
    class Records {
      public:
        T& next() {
            if (size_ == capacity_) grow();
            return data_[size_];
        }
        /// The n slots past the last, for records written together and then pushed.
        T* next(size_t n) {
            while (size_ + n > capacity_) grow();
            return data_.get() + size_;
        }
        void push() { ++size_; }
        void clear() { size_ = 0; }
        size_t size() const { return size_; }
        T* data() { return data_.get(); }
        T& operator[](size_t i) { return data_[i]; }
        const T& operator[](size_t i) const { return data_[i]; }

      private:
        void grow() {
            const size_t capacity = capacity_ ? 2 * capacity_ : 1024;
            std::unique_ptr<T[]> grown(new T[capacity]);
            std::copy(data_.get(), data_.get() + size_, grown.get());
            data_ = std::move(grown);
            capacity_ = capacity;
        }
        std::unique_ptr<T[]> data_;
        size_t size_ = 0, capacity_ = 0;
    };
    /// One work item of the parallel front end: the set-up primitives of a run of
    /// consecutive assembled primitives, their commands in submission order, the clipped
    /// vertices they point into, their own tile bins and statistics. Chunks are replayed in
    /// order within each tile, so the result is that of one sequential pass. Chunks run on
    /// different threads and their vectors' ends change per primitive, so no two share a cache
    /// line (128: the pair of lines that x86 cores prefetch together).
    struct alignas(128) Chunk {
        Records<TriangleSetup> triangles;
        Records<LineSetup> lines;
        std::vector<PointSetup> points;
        std::vector<uint32_t> order;  ///< painter's mode: the commands, to be sorted
        Arena arena;
        Binner binner;
        DrawStats stats;
    };
    /// What the front end reads of a shaded vertex, in one 32-byte record (one cache line
    /// at most) rather than three arrays: the clip outcode (WindowVertex::code), or
    /// InvalidVertex when the vertex has no finite gl_Position; and for outcode 0 its window
    /// coordinates.
    struct alignas(32) PostVertex : WindowVertex {
        static constexpr uint32_t InvalidVertex = 1u << 31;
    };
    static_assert(sizeof(PostVertex) == 32);
    /// Clips, sets up and stores one primitive of NV vertices (1, 2 or 3). Inline into the
    /// front end's primitive loop (pipeline.cpp), as emitUnclippedFill is into it: -1.5% of
    /// the bunny's instructions.
    template <int NV>
    [[gnu::always_inline]] inline void setupPrimitive(const AssembledPrimitive& p,
                                                      bool vertexEdgeFlags, Batch& b, Chunk& k);
    void emitTriangle(const float* const (&v)[3], const PostVertex* const (&post)[3],
                      const float* provoking, uint8_t edges, Batch& b, Chunk& k);
    /// emitTriangle for a triangle whose vertices are all inside (outcodes 0), when it is
    /// culled or drawn filled without offset; returns false, having changed nothing, for any
    /// other, which emitTriangle then takes. Inline into setupPrimitive, its one caller (both
    /// in pipeline.cpp): the call's register saves were 2% of the bunny's instructions.
    [[gnu::always_inline]] inline bool emitUnclippedFill(const float* const (&v)[3],
                                                         const PostVertex* const (&post)[3],
                                                         const float* provoking, Batch& b,
                                                         Chunk& k);
    /// `post`: the ends' records when a and b are shaded vertices (not clipped or made).
    void emitLine(const float* a, const float* b, const float* provoking, float width,
                  double depthOffset, bool frontFacing, Batch& batch, Chunk& k,
                  const PostVertex* const* post = nullptr);
    void emitPoint(const float* v, double depthOffset, bool frontFacing, Batch& batch, Chunk& k);
    /// A set-up command, in submission order: binned at once, or in painter's mode kept in
    /// the chunk's order for binChunk.
    static void submit(Chunk& k, uint32_t command, const PixelRect& bounds, bool painterSort) {
        if (painterSort)
            k.order.push_back(command);
        else
            k.binner.bin(command, bounds);
    }
    /// Painter's mode: sorts a chunk's commands farthest first, then bins them.
    void binChunk(Chunk& k);
    /// Rasterizes chunks [0, n) tile by tile on the pool, then sums their statistics. With
    /// `readBounds` a triangle behind its tile's depth bound is skipped there; with
    /// `writeBounds` each visited tile's bound is updated for the draw's next batch. Clears
    /// deferred on the framebuffer are applied to each tile before its primitives (every
    /// tile, with primitives or not), and are then over.
    void rasterizeChunks(Batch& b, uint32_t n, DrawStats& stats, bool readBounds, bool writeBounds);

    ThreadPool* pool_ = nullptr;
    ShadedVertices shaded_;
    std::vector<PostVertex> post_;  ///< per shaded slot
    std::vector<uint32_t> elements_;
    std::vector<AssembledPrimitive> primitives_;
    std::vector<std::unique_ptr<Chunk>> chunks_;
    /// Per tile, during one draw: the largest depth key the tile held at the end of its last
    /// visit, or NoDepthBound (coarse depth rejection, pipeline.cpp).
    std::vector<uint32_t> tileDepthBound_;
    /// tileOrder for the grid and thread count it was made for (rasterizeChunks).
    std::vector<uint32_t> tileOrder_;
    int tileOrderX_ = 0, tileOrderY_ = 0, tileOrderThreads_ = 0;
};

}  // namespace sgl
