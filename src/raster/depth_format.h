// SPDX-License-Identifier: MIT
// Depth buffer formats and the mapping between window z in [0, 1] and stored values.
// Stored values are "keys" whose unsigned order is the depth order, so the depth test compares
// integers for every format (D32F stores float bits: non-negative IEEE floats sort as
// unsigned integers).
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace sgl {

enum class DepthFormat : uint8_t { None, D16, D24S8, D32F };

/// Bits of depth precision (0 for None); D32F reports 32 as GL_DEPTH_BITS does.
constexpr int depthBits(DepthFormat f) {
    switch (f) {
        case DepthFormat::None: return 0;
        case DepthFormat::D16: return 16;
        case DepthFormat::D24S8: return 24;
        case DepthFormat::D32F: return 32;
    }
    return 0;
}

/// std::nearbyint (to nearest, ties to even, in the default rounding mode) of 0 <= x < 2^52:
/// x + 2^52 has no fraction bits, so the addition itself rounds, and subtracting 2^52 back is
/// exact. (Inline where the baseline ISA has no rounding instruction for the library call.)
inline double nearbyintNonNegative(double x) { return (x + 0x1p52) - 0x1p52; }

/// Window z (clamped to [0, 1]) to the stored key. Fixed-point formats round to nearest
/// (GL 4.6 §13.8.1 / 2.1 §2.11.1, z_stored = round(z * (2^N - 1))), ties to even as Mesa does.
inline uint32_t depthToKey(DepthFormat f, double z) {
    if (!(z > 0.0)) z = 0.0;  // also maps NaN and -0 to +0
    if (z > 1.0) z = 1.0;
    switch (f) {
        case DepthFormat::D16:
            return uint32_t(nearbyintNonNegative(z * 65535.0));
        case DepthFormat::D24S8:
            return uint32_t(nearbyintNonNegative(z * 16777215.0));
        case DepthFormat::D32F: return std::bit_cast<uint32_t>(float(z));
        case DepthFormat::None: return 0;
    }
    return 0;
}

/// Stored key back to window z in [0, 1].
inline double keyToDepth(DepthFormat f, uint32_t key) {
    switch (f) {
        case DepthFormat::D16: return double(key) / 65535.0;
        case DepthFormat::D24S8: return double(key) / 16777215.0;
        case DepthFormat::D32F: return double(std::bit_cast<float>(key));
        case DepthFormat::None: return 0.0;
    }
    return 0.0;
}

/// The minimum resolvable difference r of glPolygonOffset's `units` (GL 2.1 §3.5.5): one step
/// of a fixed-point format, 1 / (2^N - 1); for D32F, 2^(e - 23) where e is the exponent of the
/// largest window z of the primitive (GL 4.6 §14.6.5).
inline double minResolvableDepth(DepthFormat f, double maxZ) {
    switch (f) {
        case DepthFormat::D16: return 1.0 / 65535.0;
        case DepthFormat::D24S8: return 1.0 / 16777215.0;
        case DepthFormat::D32F: {
            if (!(maxZ > 0.0)) return std::ldexp(1.0, -126 - 23);
            int e = 0;
            std::frexp(maxZ, &e);  // maxZ = m * 2^e with m in [0.5, 1): IEEE exponent is e - 1
            return std::ldexp(1.0, (e - 1) - 23);
        }
        case DepthFormat::None: return 0.0;
    }
    return 0.0;
}

}  // namespace sgl
