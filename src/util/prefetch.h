// SPDX-License-Identifier: MIT
// Cache prefetch hints (issue #5).
#pragma once

#include <cstddef>
#include <cstdint>

namespace sgl {

/// Bytes of a cache line on the CPUs softgl targets (x86-64, AArch64).
constexpr size_t CacheLine = 64;

/// Requests the cache line holding `p` in a state that can be written (x86 PREFETCHW), so a
/// later store does not wait for other cores to give up their copies. GCC's
/// __builtin_prefetch(p, 1) is a read prefetch unless the whole build enables PRFCHW; the
/// instruction exists on every x86-64 CPU softgl runs on (AMD since K8, Intel since
/// Broadwell; older Intel cores execute it as a no-op), so it is issued directly.
inline void prefetchForWrite(const void* p) {
#if defined(__x86_64__) || defined(__i386__)
    asm volatile("prefetchw %0" : : "m"(*static_cast<const char*>(p)));
#else
    __builtin_prefetch(p, 1);
#endif
}

/// prefetchForWrite of the line `bytes` past `p`, which may lie past the end of the buffer (a
/// prefetch never faults), so the address is formed as an integer.
inline void prefetchForWrite(const void* p, size_t bytes) {
    prefetchForWrite(reinterpret_cast<const void*>(reinterpret_cast<uintptr_t>(p) + bytes));
}

/// Requests for reading every cache line that *p occupies (a record need not start a line:
/// a 152-byte one spans three or four).
template <typename T>
inline void prefetchObject(const T* p) {
    const uintptr_t first = reinterpret_cast<uintptr_t>(p) & ~uintptr_t(CacheLine - 1);
    const uintptr_t last = reinterpret_cast<uintptr_t>(p) + sizeof(T) - 1;
    for (uintptr_t a = first; a <= last; a += CacheLine)
        __builtin_prefetch(reinterpret_cast<const void*>(a));
}

}  // namespace sgl
