// SPDX-License-Identifier: MIT
#include "util/simd_target.h"

#include <atomic>
#include <cstdlib>
#include <cstring>

namespace sgl {

namespace {

constexpr SimdTarget AllTargets[] = {SimdTarget::Scalar, SimdTarget::Vector, SimdTarget::Avx2,
                                     SimdTarget::Avx512};

SimdTarget bestTarget() {
    for (int i = int(std::size(AllTargets)) - 1; i > 0; --i)
        if (simdTargetSupported(AllTargets[i])) return AllTargets[i];
    return SimdTarget::Vector;
}

SimdTarget initialTarget() {
    const char* env = std::getenv("SOFTGL_SIMD");
    if (env && *env) {
        for (SimdTarget t : AllTargets)
            if (std::strcmp(env, simdTargetName(t)) == 0 && simdTargetSupported(t)) return t;
        // An unknown or unsupported name falls back to the best build (documented).
    }
    return bestTarget();
}

std::atomic<int>& currentTarget() {
    static std::atomic<int> t{int(initialTarget())};
    return t;
}

}  // namespace

const char* simdTargetName(SimdTarget t) {
    switch (t) {
        case SimdTarget::Scalar:
            return "scalar";
        case SimdTarget::Vector:
            return "vector";
        case SimdTarget::Avx2:
            return "avx2";
        case SimdTarget::Avx512:
            return "avx512";
    }
    return "?";
}

bool simdTargetSupported(SimdTarget t) {
    switch (t) {
        case SimdTarget::Scalar:
        case SimdTarget::Vector:
            return true;
        case SimdTarget::Avx2:
#if SGL_HAVE_X86_BUILDS
            return __builtin_cpu_supports("avx2");
#else
            return false;
#endif
        case SimdTarget::Avx512:
#if SGL_HAVE_X86_BUILDS
            return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("avx512f") &&
                   __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq");
#else
            return false;
#endif
    }
    return false;
}

SimdTarget simdTarget() { return SimdTarget(currentTarget().load(std::memory_order_relaxed)); }

bool setSimdTarget(SimdTarget t) {
    if (!simdTargetSupported(t)) return false;
    currentTarget().store(int(t), std::memory_order_relaxed);
    return true;
}

}  // namespace sgl
