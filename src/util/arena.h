// SPDX-License-Identifier: MIT
// A bump allocator for per-batch data: allocations never move (so pointers into the arena
// stay valid until reset()), and reset() keeps the memory for the next batch.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace sgl {

class Arena {
public:
    explicit Arena(size_t chunkBytes = size_t(1) << 20) : chunkBytes_(chunkBytes) {}

    /// `n` objects of trivially copyable T, uninitialised, aligned for T.
    template <typename T>
    T* alloc(size_t n) {
        return static_cast<T*>(allocBytes(n * sizeof(T), alignof(T)));
    }
    void* allocBytes(size_t bytes, size_t align);
    /// Frees everything allocated so far; keeps the chunks.
    void reset() {
        current_ = 0;
        offset_ = 0;
    }
    size_t bytesReserved() const;

private:
    struct Chunk {
        std::unique_ptr<std::byte[]> data;
        size_t size;
    };
    size_t chunkBytes_;
    std::vector<Chunk> chunks_;
    size_t current_ = 0;  ///< chunk being filled
    size_t offset_ = 0;   ///< bytes used in it
};

inline void* Arena::allocBytes(size_t bytes, size_t align) {
    while (current_ < chunks_.size()) {
        Chunk& c = chunks_[current_];
        const size_t start = (offset_ + align - 1) & ~(align - 1);
        if (start + bytes <= c.size) {
            offset_ = start + bytes;
            return c.data.get() + start;
        }
        ++current_;
        offset_ = 0;
    }
    const size_t size = bytes + align > chunkBytes_ ? bytes + align : chunkBytes_;
    chunks_.push_back({std::make_unique<std::byte[]>(size), size});
    current_ = chunks_.size() - 1;
    // operator new[] aligns to alignof(max_align_t); round up for larger alignments.
    auto base = reinterpret_cast<uintptr_t>(chunks_.back().data.get());
    const size_t start = ((base + align - 1) & ~(uintptr_t(align) - 1)) - base;
    offset_ = start + bytes;
    return chunks_.back().data.get() + start;
}

inline size_t Arena::bytesReserved() const {
    size_t n = 0;
    for (const Chunk& c : chunks_) n += c.size;
    return n;
}

}  // namespace sgl
