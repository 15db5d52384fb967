// SPDX-License-Identifier: MIT
#include "util/thread_pool.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>

namespace sgl {

ThreadPool::ThreadPool(int threads) {
    for (int i = 1; i < std::max(threads, 1); ++i) workers_.emplace_back([this] { workerLoop(); });
}

namespace {

/// How long a worker waits for the next job, and the caller for the workers, by spinning
/// before blocking. Measured on the 2-core development machine with 20,000 jobs of 19 items
/// of ~0.6 us: 245 ms on 1 thread; on 2 threads 358 ms when blocking at once, 193 ms spinning.
constexpr auto SpinTime = std::chrono::microseconds(100);

inline void cpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

/// Spins until `ready()` or SpinTime has passed; true when ready.
template <typename Ready>
bool spinFor(Ready ready) {
    const auto until = std::chrono::steady_clock::now() + SpinTime;
    for (;;) {
        for (int i = 0; i < 64; ++i) {
            if (ready()) return true;
            cpuRelax();
        }
        if (std::chrono::steady_clock::now() >= until) return ready();
    }
}

}  // namespace

ThreadPool::~ThreadPool() {
    {
        std::lock_guard<std::mutex> lock(m_);
        stop_.store(true);
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
}

void ThreadPool::runJob() {
    // Indices are handed out one at a time: tiles differ a lot in cost.
    for (uint32_t i = next_.fetch_add(1, std::memory_order_relaxed); i < count_;
         i = next_.fetch_add(1, std::memory_order_relaxed))
        (*job_)(i);
}

void ThreadPool::workerLoop() {
    uint64_t seen = 0;
    for (;;) {
        // The job's fields are read after taking m_, under which parallelFor wrote them.
        spinFor(
            [&] { return stop_.load() || generation_.load(std::memory_order_acquire) != seen; });
        {
            std::unique_lock<std::mutex> lock(m_);
            wake_.wait(lock, [&] { return stop_.load() || generation_.load() != seen; });
            if (stop_.load()) return;
            seen = generation_.load();
        }
        runJob();
        if (running_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
            std::lock_guard<std::mutex> lock(m_);
            done_.notify_one();
        }
    }
}

void ThreadPool::parallelFor(uint32_t n, const std::function<void(uint32_t)>& fn) {
    if (n == 0) return;
    std::unique_lock<std::mutex> busy(busy_, std::try_to_lock);
    if (workers_.empty() || n == 1 || !busy.owns_lock()) {
        for (uint32_t i = 0; i < n; ++i) fn(i);
        return;
    }
    {
        std::lock_guard<std::mutex> lock(m_);
        job_ = &fn;
        count_ = n;
        next_.store(0, std::memory_order_relaxed);
        running_.store(int(workers_.size()));
        generation_.fetch_add(1, std::memory_order_release);
    }
    wake_.notify_all();
    runJob();
    if (!spinFor([&] { return running_.load(std::memory_order_acquire) == 0; })) {
        std::unique_lock<std::mutex> lock(m_);
        done_.wait(lock, [&] { return running_.load() == 0; });
    }
    job_ = nullptr;
}

int ThreadPool::defaultThreads() {
    if (const char* env = std::getenv("SOFTGL_THREADS")) {
        const long v = std::strtol(env, nullptr, 10);
        if (v > 0) return int(std::min(v, 256L));
    }
    return int(std::max(1u, std::thread::hardware_concurrency()));
}

ThreadPool& ThreadPool::shared() {
    static ThreadPool pool(defaultThreads());
    return pool;
}

}  // namespace sgl
