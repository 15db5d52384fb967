// SPDX-License-Identifier: MIT
// A small fixed-size thread pool for the rasterizer's per-tile work (issue #5). parallelFor
// runs a job for every index of a range on the calling thread plus the workers and returns
// when all are done. The same code path serves 1 and N threads: with one thread the caller
// runs every index itself, in order. Jobs write disjoint data (tiles never share pixels), so
// results do not depend on the thread count or on which thread ran which index. Index i
// belongs to thread i % threads(), which runs its own first and then helps the others: the
// same tile or front-end chunk goes to the same core from one job to the next, so its memory
// does not move between caches (a line takes ~250 ns between the development machine's cores).
//
// A draw calls parallelFor a few dozen times (per batch: set-up, then tiles), so waking a
// sleeping worker (a futex, then the scheduler: tens of microseconds on a VM) would cost more
// than the parallel work gains on a small frame. Workers and the caller therefore spin for a
// short while (SpinMicros) before they block.
//
// The caller never waits for a worker that has not started: on a shared machine a worker's
// core can be away for milliseconds (another process, or the hypervisor running another
// guest). The caller runs every index nobody has taken, then closes the job, and waits only
// for the workers that joined it before it closed. A worker that arrives later finds the job
// closed and touches none of its fields.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace sgl {

class ThreadPool {
  public:
    /// `threads` in total, the caller included (at least 1; 1 starts no workers).
    explicit ThreadPool(int threads);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int threads() const { return int(workers_.size()) + 1; }

    /// Runs fn(i) once for each i in [0, n) and returns when all have finished. Safe to call
    /// from several threads at once: a call that finds the pool busy runs its range alone.
    void parallelFor(uint32_t n, const std::function<void(uint32_t)>& fn);

    /// Inside a job of parallelFor: the number of the thread running it, in [0, threads()) of
    /// the pool that runs the job (0 the caller, also when the range runs on the caller
    /// alone), so a job may keep per-thread data that no other thread writes. Outside a job, 0.
    static int currentThread();

    /// The process-wide pool: SOFTGL_THREADS threads when that environment variable holds a
    /// positive number, else std::thread::hardware_concurrency() (at least 1).
    static ThreadPool& shared();
    /// The thread count shared() uses.
    static int defaultThreads();

  private:
    void workerLoop(int self);
    void runJob(int self);

    std::vector<std::thread> workers_;
    std::mutex busy_;  ///< held by the caller of parallelFor while the workers run its job
    std::mutex m_;
    std::condition_variable wake_, done_;
    const std::function<void(uint32_t)>* job_ = nullptr;
    uint32_t count_ = 0;
    uint64_t generation_ = 0;  ///< jobs published so far (written by the caller under busy_)
    /// Per thread (the caller is 0): how many of its own indices (self, self + threads, ...)
    /// have been handed out. One cache line each, so handing out does not move a line that
    /// another thread is using.
    struct alignas(64) Cursor {
        std::atomic<uint32_t> next{0};
    };
    std::unique_ptr<Cursor[]> cursors_;
    /// (generation << 1) | open. A worker joins generation g once, and only while it is open;
    /// job_, count_ and the cursors are written while the job is closed and no worker is inside.
    std::atomic<uint64_t> state_{0};
    std::atomic<int> inside_{0};  ///< workers that have joined the current job and not left it
    std::atomic<bool> stop_{false};
};

}  // namespace sgl
