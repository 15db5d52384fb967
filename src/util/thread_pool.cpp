// SPDX-License-Identifier: MIT
#include "util/thread_pool.h"

#include <algorithm>
#include <cstdlib>

namespace sgl {

ThreadPool::ThreadPool(int threads) {
    for (int i = 1; i < std::max(threads, 1); ++i) workers_.emplace_back([this] { workerLoop(); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard<std::mutex> lock(m_);
        stop_ = true;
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
        {
            std::unique_lock<std::mutex> lock(m_);
            wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation_;
        }
        runJob();
        {
            std::lock_guard<std::mutex> lock(m_);
            if (--running_ == 0) done_.notify_one();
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
        running_ = int(workers_.size());
        ++generation_;
    }
    wake_.notify_all();
    runJob();
    std::unique_lock<std::mutex> lock(m_);
    done_.wait(lock, [&] { return running_ == 0; });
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
