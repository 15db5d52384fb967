// SPDX-License-Identifier: MIT
// Determinism across thread counts (issue #5): the same draws give bit-identical colour and
// depth buffers and the same statistics with 1, 2, 3 and 8 rasterizer threads. The scene
// has what could expose a race or an order dependence: overlapping blended triangles (order
// matters), depth-tested interpenetrating triangles, wide lines and points crossing tile
// borders, and primitives larger than many tiles.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

#include "raster/pipeline.h"
#include "reference_raster.h"

namespace sgl {
namespace {

struct Rendered {
    std::vector<uint8_t> color;
    std::vector<uint32_t> depth;
    DrawStats stats;
};

Rendered render(ThreadPool& pool) {
    constexpr int W = 333, H = 257;  // not a multiple of the tile size
    Framebuffer fb = std::move(Framebuffer::create(W, H, DepthFormat::D24S8).value());
    fb.clearColor(vec4(0, 0, 0, 1));
    fb.clearDepth(1.0);
    Renderer r;
    r.setThreadPool(&pool);
    PipelineState st = harness::fullViewport(fb);
    harness::ClipSpaceProgram prog;
    prog.varyingCount = 4;
    std::mt19937 rng(77);
    std::uniform_real_distribution<float> u(-1.2f, 1.2f), c(0.0f, 1.0f);
    Rendered out;
    for (int pass = 0; pass < 4; ++pass) {
        std::vector<vec4> pos, col;
        for (int i = 0; i < 600; ++i) {
            pos.push_back(vec4(u(rng), u(rng), u(rng) * 0.9f, 1.0f));
            col.push_back(vec4(c(rng), c(rng), c(rng), c(rng)));
        }
        st.depthTest = pass % 2 == 0;
        st.blend.enabled = pass >= 1;
        st.blend.srcRgb = st.blend.srcAlpha = BlendFactor::SrcAlpha;
        st.blend.dstRgb = st.blend.dstAlpha = BlendFactor::OneMinusSrcAlpha;
        st.lineWidth = 3.0f;
        st.pointSize = 5.0f;
        DrawCall dc;
        dc.topology = pass == 2   ? Topology::Lines
                      : pass == 3 ? Topology::Points
                                  : Topology::Triangles;
        dc.count = uint32_t(pos.size());
        const Result<DrawStats> s = r.draw(fb, st, prog, harness::makeAttribs(pos, &col), dc);
        EXPECT_TRUE(s.ok());
        if (s.ok()) {
            out.stats.primitives += s->primitives;
            out.stats.fragments += s->fragments;
            out.stats.culled += s->culled;
            out.stats.clippedAway += s->clippedAway;
        }
    }
    // An indexed draw over more vertices than one shading work item (vertex_processor.cpp),
    // so vertex shading itself is split between the threads.
    {
        std::vector<vec4> pos, col;
        for (int i = 0; i < 9000; ++i) {
            pos.push_back(vec4(u(rng), u(rng), u(rng) * 0.9f, 1.0f));
            col.push_back(vec4(c(rng), c(rng), c(rng), 0.5f));
        }
        std::uniform_int_distribution<uint32_t> pick(0, 8999);
        std::vector<uint32_t> idx;
        for (int i = 0; i < 3 * 4000; ++i) idx.push_back(pick(rng));
        st.depthTest = true;
        DrawCall dc;
        dc.count = uint32_t(idx.size());
        dc.indexType = IndexType::UInt32;
        dc.indices = idx.data();
        const Result<DrawStats> s = r.draw(fb, st, prog, harness::makeAttribs(pos, &col), dc);
        EXPECT_TRUE(s.ok());
        if (s.ok()) out.stats.fragments += s->fragments;
    }
    harness::readPixels(fb, out.color, out.depth);
    return out;
}

TEST(Threads, ImagesAreIdenticalForEveryThreadCount) {
    ThreadPool one(1);
    const Rendered ref = render(one);
    EXPECT_GT(ref.stats.fragments, 100000u);
    for (int threads : {2, 3, 8}) {
        ThreadPool pool(threads);
        ASSERT_EQ(pool.threads(), threads);
        const Rendered r = render(pool);
        EXPECT_EQ(r.color, ref.color) << threads << " threads";
        EXPECT_EQ(r.depth, ref.depth) << threads << " threads";
        EXPECT_EQ(r.stats.fragments, ref.stats.fragments) << threads << " threads";
        EXPECT_EQ(r.stats.primitives, ref.stats.primitives);
    }
}

// A draw hands out its tiles in tileOrder: every tile once, for any grid and thread count;
// thread o's indices (o, o + threads, ...) get the tiles of the rows r with r % threads == o
// while it has any left, in row-major order. The 1080p grid (30 x 17) is
// uneven over 2, 4 and 8 threads; 1 x 1 and a grid with fewer rows than threads are edges.
TEST(Threads, TileOrderGivesEachThreadWholeRowsOfTiles) {
    struct Grid {
        int x, y;
    };
    for (const Grid g : {Grid{30, 17}, Grid{1, 1}, Grid{6, 2}, Grid{5, 7}, Grid{16, 16}})
        for (int threads : {1, 2, 3, 4, 8}) {
            SCOPED_TRACE(::testing::Message()
                         << g.x << " x " << g.y << " tiles, " << threads << " threads");
            const std::vector<uint32_t> order = tileOrder(g.x, g.y, threads);
            const size_t n = size_t(g.x) * size_t(g.y);
            ASSERT_EQ(order.size(), n);
            std::vector<int> seen(n, 0);
            for (uint32_t t : order) {
                ASSERT_LT(t, n);
                ++seen[t];
            }
            EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), std::ptrdiff_t(n));
            if (threads == 1) {
                for (size_t i = 0; i < n; ++i) EXPECT_EQ(order[i], i);  // row-major
                continue;
            }
            // Index i's tile is a tile of thread i % threads while that thread has any left,
            // and each thread's tiles are handed out in row-major order.
            std::vector<size_t> own(size_t(threads), 0), given(size_t(threads), 0);
            for (int ty = 0; ty < g.y; ++ty) own[size_t(ty % threads)] += size_t(g.x);
            std::vector<uint32_t> last(size_t(threads), 0);
            std::vector<bool> started(size_t(threads), false);
            for (size_t i = 0; i < n; ++i) {
                const size_t o = i % size_t(threads);
                const size_t owner = size_t(order[i] / uint32_t(g.x)) % size_t(threads);
                if (owner != o) {
                    EXPECT_EQ(given[o], own[o]) << "index " << i;
                }
                if (started[owner]) {
                    EXPECT_GT(order[i], last[owner]) << "index " << i;
                }
                started[owner] = true;
                last[owner] = order[i];
                ++given[owner];
            }
        }
}

// Each thread owns the indices i with i % threads == its number and takes the others' when
// done: every index still runs once, for ranges shorter than the pool and ragged ones too.
// ThreadPool::currentThread: inside a job, a number in [0, threads) that no other thread
// running the job at the same time has (each index marks its number busy while it runs, with
// a pause so that the threads overlap); 0 outside a job, on a pool of one, and for a range
// run on the caller alone; a job calling another pool sees that pool's numbers, then its own
// again.
TEST(Threads, CurrentThreadIsUniqueAmongTheJobsThreads) {
    EXPECT_EQ(ThreadPool::currentThread(), 0);
    for (int threads : {1, 2, 5}) {
        ThreadPool pool(threads);
        std::vector<std::atomic<int>> busy(static_cast<size_t>(threads));
        std::atomic<int> clashes{0}, outOfRange{0};
        std::vector<int> seen(static_cast<size_t>(threads), 0);
        std::mutex m;
        pool.parallelFor(400, [&](uint32_t) {
            const int self = ThreadPool::currentThread();
            if (self < 0 || self >= threads) {
                outOfRange.fetch_add(1);
                return;
            }
            if (busy[size_t(self)].exchange(1) != 0) clashes.fetch_add(1);
            std::this_thread::sleep_for(std::chrono::microseconds(20));
            busy[size_t(self)].store(0);
            std::lock_guard<std::mutex> lock(m);
            ++seen[size_t(self)];
        });
        EXPECT_EQ(outOfRange.load(), 0) << threads << " threads";
        EXPECT_EQ(clashes.load(), 0) << threads << " threads";
        EXPECT_GT(seen[0], 0) << "the caller runs indices too";
        EXPECT_EQ(ThreadPool::currentThread(), 0);
    }
    // Inner pools of one thread (the caller alone) and of two (busy when two of the outer
    // pool's threads call it at once: the caller alone again).
    ThreadPool outer(3), inner1(1), inner2(2);
    std::atomic<int> wrong{0};
    outer.parallelFor(60, [&](uint32_t i) {
        const int self = ThreadPool::currentThread();
        ThreadPool& inner = i % 2 ? inner1 : inner2;
        inner.parallelFor(4, [&](uint32_t) {
            const int t = ThreadPool::currentThread();
            if (t < 0 || t >= inner.threads()) wrong.fetch_add(1);
            std::this_thread::sleep_for(std::chrono::microseconds(20));
        });
        if (ThreadPool::currentThread() != self) wrong.fetch_add(1);
    });
    EXPECT_EQ(wrong.load(), 0);
}

TEST(Threads, ParallelForRunsEachIndexOnce) {
    for (int threads : {1, 2, 5}) {
        ThreadPool pool(threads);
        for (uint32_t n : {2u, 3u, 7u, 1000u}) {
            std::vector<std::atomic<int>> hits(n);
            for (int round = 0; round < 20; ++round)
                pool.parallelFor(n, [&](uint32_t i) {
                    ASSERT_LT(i, n);
                    hits[i].fetch_add(1);
                });
            for (const auto& h : hits) EXPECT_EQ(h.load(), 20) << threads << " threads, n " << n;
        }
        pool.parallelFor(0, [&](uint32_t) { ADD_FAILURE() << "no index in an empty range"; });
    }
}

// Many short jobs, each ending before a worker that slept through it wakes: the caller runs
// every index nobody has taken and returns without that worker, which must then find the job
// closed and touch nothing of it. Each job's state lives on the heap and dies when
// parallelFor returns, so a late worker running it shows up under ASan, and as a count.
TEST(Threads, LateWorkersNeverRunAFinishedJob) {
    for (int threads : {2, 3}) {
        ThreadPool pool(threads);
        for (int job = 0; job < 4000; ++job) {
            const uint32_t n = 2 + uint32_t(job % 3);
            auto hits = std::make_unique<std::vector<std::atomic<int>>>(n);
            pool.parallelFor(n, [&, h = hits.get()](uint32_t i) { (*h)[i].fetch_add(1); });
            for (uint32_t i = 0; i < n; ++i)
                ASSERT_EQ((*hits)[i].load(), 1) << threads << " threads, job " << job;
            hits.reset();
            // A gap longer than the workers' spin now and then, so they block and come late.
            if (job % 500 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    }
}

// Two threads sharing one pool at once: a caller that finds it busy runs its range alone.
TEST(Threads, ConcurrentCallersShareAPool) {
    ThreadPool pool(3);
    std::atomic<uint64_t> sum{0};
    auto work = [&] {
        for (int k = 0; k < 50; ++k) pool.parallelFor(200, [&](uint32_t i) { sum.fetch_add(i); });
    };
    std::thread a(work), b(work);
    a.join();
    b.join();
    EXPECT_EQ(sum.load(), uint64_t(2 * 50) * (199 * 200 / 2));
}

}  // namespace
}  // namespace sgl
