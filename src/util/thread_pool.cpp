// SPDX-License-Identifier: MIT
#include "util/thread_pool.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>

namespace sgl {

ThreadPool::ThreadPool(int threads) : cursors_(new Cursor[size_t(std::max(threads, 1))]) {
    for (int i = 1; i < std::max(threads, 1); ++i)
        workers_.emplace_back([this, i] { workerLoop(i); });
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

namespace {
thread_local int currentSelf = 0;  // ThreadPool::currentThread
/// Sets currentSelf for a scope and restores the one it replaced (a job may call another
/// pool's parallelFor).
struct SelfScope {
    int saved;
    explicit SelfScope(int self) : saved(currentSelf) { currentSelf = self; }
    ~SelfScope() { currentSelf = saved; }
    SelfScope(const SelfScope&) = delete;
    SelfScope& operator=(const SelfScope&) = delete;
};
}  // namespace

int ThreadPool::currentThread() { return currentSelf; }

void ThreadPool::runJob(int self) {
    const SelfScope scope(self);
    // Index i belongs to thread i % threads: a thread first runs its own indices in order,
    // then takes what is left of the others' (tiles differ a lot in cost). Each thread's
    // cursor counts the indices of that thread handed out, so each index runs once.
    const uint64_t t = uint64_t(threads());
    for (uint64_t k = 0; k < t; ++k) {
        const uint64_t owner = (uint64_t(self) + k) % t;
        std::atomic<uint32_t>& next = cursors_[owner].next;
        for (;;) {
            const uint64_t i = owner + t * next.fetch_add(1, std::memory_order_relaxed);
            if (i >= count_) break;
            (*job_)(uint32_t(i));
        }
    }
}

void ThreadPool::workerLoop(int self) {
    uint64_t seen = 0;  // the last generation this worker joined
    // A state this worker may join: open, and not the job it last joined.
    const auto joinable = [&](uint64_t s) { return (s & 1) != 0 && (s >> 1) != seen; };
    const auto fresh = [&] { return joinable(state_.load(std::memory_order_acquire)); };
    for (;;) {
        if (!spinFor([&] { return stop_.load(std::memory_order_relaxed) || fresh(); })) {
            std::unique_lock<std::mutex> lock(m_);
            wake_.wait(lock, [&] { return stop_.load() || fresh(); });
        }
        if (stop_.load()) return;
        // Join, then look again: the caller closes the job (a seq_cst store) before it reads
        // inside_ (seq_cst), and this thread raises inside_ before it reads the state, so
        // either the caller waits for this thread or this thread sees the job closed.
        inside_.fetch_add(1, std::memory_order_seq_cst);
        const uint64_t s = state_.load(std::memory_order_seq_cst);
        if (joinable(s)) {
            seen = s >> 1;
            runJob(self);
        }
        if (inside_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
            std::lock_guard<std::mutex> lock(m_);
            done_.notify_one();
        }
    }
}

void ThreadPool::parallelFor(uint32_t n, const std::function<void(uint32_t)>& fn) {
    if (n == 0) return;
    std::unique_lock<std::mutex> busy(busy_, std::try_to_lock);
    if (workers_.empty() || n == 1 || !busy.owns_lock()) {
        const SelfScope scope(0);
        for (uint32_t i = 0; i < n; ++i) fn(i);
        return;
    }
    // The previous job is closed and no worker is inside it, so these writes race with no
    // reader; the open state published below carries them to the workers that join.
    job_ = &fn;
    count_ = n;
    for (int i = 0; i < threads(); ++i) cursors_[i].next.store(0, std::memory_order_relaxed);
    const uint64_t g = ++generation_;
    {
        std::lock_guard<std::mutex> lock(m_);
        state_.store(g << 1 | 1, std::memory_order_seq_cst);
    }
    wake_.notify_all();
    runJob(0);
    // Every index has been handed out: close the job, then wait for the workers inside it
    // (those still running an index, or about to find none left).
    state_.store(g << 1, std::memory_order_seq_cst);
    if (!spinFor([&] { return inside_.load(std::memory_order_seq_cst) == 0; })) {
        std::unique_lock<std::mutex> lock(m_);
        done_.wait(lock, [&] { return inside_.load() == 0; });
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
