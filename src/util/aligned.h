// SPDX-License-Identifier: MIT
// Cache-line-aligned storage (issue #5). Buffers that threads write side by side, such as a
// framebuffer whose 64x64 tiles are rasterized by different threads, must start on a cache
// line: with malloc's 16-byte alignment the line at each tile's left and right edge holds
// pixels of two tiles, and two threads writing it take it from each other on every row (a
// cache line between the two cores of the development machine takes ~250 ns each way).
#pragma once
#include <cstddef>
#include <new>
#include <vector>

#include "util/prefetch.h"

namespace sgl {

/// A std::allocator that aligns every block to a cache line.
template <typename T>
struct CacheLineAllocator {
    using value_type = T;
    CacheLineAllocator() = default;
    template <typename U>
    CacheLineAllocator(const CacheLineAllocator<U>&) {}
    T* allocate(size_t n) {
        return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(CacheLine)));
    }
    void deallocate(T* p, size_t) { ::operator delete(p, std::align_val_t(CacheLine)); }
    template <typename U>
    bool operator==(const CacheLineAllocator<U>&) const {
        return true;
    }
};

/// A vector whose elements start on a cache line.
template <typename T>
using AlignedVector = std::vector<T, CacheLineAllocator<T>>;

}  // namespace sgl
