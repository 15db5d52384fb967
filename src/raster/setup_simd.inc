// SPDX-License-Identifier: MIT
// Stage 4's batch set-up, compiled once per instruction-set build (setup_scalar, _vector and
// _avx2.cpp define SGL_SIMD_NS and include this file; setup.cpp picks one at run time): four
// unclipped triangles drawn filled, one per lane of util/simd.h (issue #5: SIMD set-up).
//
// The records are those of the front end's one-triangle path (Renderer::emitUnclippedFill:
// facingKept, then setupTriangleInline of setup.h) bit for bit, in every build:
// - the facing area is signedArea2's double expression, the same operations in the same order;
// - snapping is snap()'s two additions;
// - everything after is integer arithmetic, held exactly here in doubles or 32-bit lanes: the
//   snapped coordinates of vertices inside the guard band are below 2^24 in magnitude
//   (limits.h), so edge coefficients are below 2^25, twice the area and each product a x or
//   b y below 2^50, c below 2^51, and the centre tests' terms below 2^52. Every double sum,
//   difference and product of them is exact, so it is the integer that setupTriangleInline
//   computes in int64.
#include <cstddef>
#include <utility>

#include "raster/limits.h"
#include "raster/setup.h"
#include "util/simd.h"

namespace sgl::SGL_SIMD_NS {

namespace {

// Lanes holding integers below 2^51 in magnitude, as int64 (exactly): adding 1.5 * 2^52 puts
// each in the binade [2^52, 2^53), whose spacing is 1, where the value's offset from
// 1.5 * 2^52 is the difference of the two bit patterns.
SGL_SIMD_INLINE L4 toInt64(D4 x) {
    constexpr double Magic = 6755399441055744.0;
    int64_t magicBits;
    std::memcpy(&magicBits, &Magic, sizeof magicBits);
    return bitcast<int64_t>(x + D4::splat(Magic)) - L4::splat(magicBits);
}

}  // namespace

__attribute__((flatten)) int setupTriangleBatch(const TriangleBatch& in, const PixelRect& clip,
                                                CullMode cull, FrontFace front,
                                                TriangleSetup* out, uint64_t& culled) {
    D4 x[3], y[3];
    for (int v = 0; v < 3; ++v) {
        x[v] = D4::of(in.w[0][v]->x, in.w[1][v]->x, in.w[2][v]->x, in.w[3][v]->x);
        y[v] = D4::of(in.w[0][v]->y, in.w[1][v]->y, in.w[2][v]->y, in.w[3][v]->y);
    }
    // Facing and culling, as facingKept (pipeline.cpp): zero area counts as culled.
    const D4 zero = D4::splat(0.0);
    D4 area = zero;
    area = area + (x[0] * y[1] - x[1] * y[0]);
    area = area + (x[1] * y[2] - x[2] * y[1]);
    area = area + (x[2] * y[0] - x[0] * y[2]);
    const uint32_t positive = movemask(area > zero);
    const uint32_t frontLanes = (front == FrontFace::CCW ? positive : ~positive) & 0xfu;
    uint32_t drop = movemask(area == zero);
    if (cull == CullMode::FrontAndBack)
        drop = 0xfu;
    else if (cull == CullMode::Front)
        drop |= frontLanes;
    else if (cull == CullMode::Back)
        drop |= ~frontLanes & 0xfu;
    culled += uint64_t(__builtin_popcount(drop));
    uint32_t live = ~drop & 0xfu;
    if (!live) return 0;

    // Snapped to sub-pixel units (setup_detail::snap), and twice the snapped signed area.
    const D4 scale = D4::splat(double(SubPixelScale)), big = D4::splat(6755399441055744.0);
    D4 X[3], Y[3];
    for (int v = 0; v < 3; ++v) {
        X[v] = (x[v] * scale + big) - big;
        Y[v] = (y[v] * scale + big) - big;
    }
    D4 area2 = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
    live &= ~movemask(area2 == zero);
    if (!live) return 0;
    const L4 ccw = area2 > zero;
    const uint32_t ccwLanes = movemask(ccw);
    area2 = select<double>(ccw, area2, -area2);

    // The pixels whose centres may be covered (setup_detail::centresIn), within `clip`.
    I4 Xi[3], Yi[3];
    for (int v = 0; v < 3; ++v) {
        Xi[v] = convert<int32_t>(X[v]);
        Yi[v] = convert<int32_t>(Y[v]);
    }
    const I4 h = I4::splat(int32_t(SubPixelScale / 2));
    const I4 xLo = min(min(Xi[0], Xi[1]), Xi[2]), xHi = max(max(Xi[0], Xi[1]), Xi[2]);
    const I4 yLo = min(min(Yi[0], Yi[1]), Yi[2]), yHi = max(max(Yi[0], Yi[1]), Yi[2]);
    const I4 x0 = max(-((h - xLo) >> SubPixelBits), I4::splat(clip.x0));
    const I4 x1 = min((xHi - h) >> SubPixelBits, I4::splat(clip.x1));
    const I4 y0 = max(-((h - yLo) >> SubPixelBits), I4::splat(clip.y0));
    const I4 y1 = min((yHi - h) >> SubPixelBits, I4::splat(clip.y1));
    live &= ~movemask((x1 < x0) | (y1 < y0));
    if (!live) return 0;

    // Edge i opposite vertex i of the counter-clockwise order (1 and 2 swapped where the
    // snapped triangle is clockwise) runs j -> k; the fill rule's edgeIncludesCentres(dx, dy)
    // with dx = x_k - x_j = b and dy = y_k - y_j = -a.
    const D4 px[3] = {X[0], select<double>(ccw, X[1], X[2]), select<double>(ccw, X[2], X[1])};
    const D4 py[3] = {Y[0], select<double>(ccw, Y[1], Y[2]), select<double>(ccw, Y[2], Y[1])};
    D4 ea[3], eb[3], ec[3];
    I4 ai[3], bi[3], bias[3];
    const I4 izero = I4::splat(0), none = I4::splat(-1);
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        ea[i] = py[j] - py[k];
        eb[i] = px[k] - px[j];
        ec[i] = -(ea[i] * px[j] + eb[i] * py[j]);
        ai[i] = convert<int32_t>(ea[i]);
        bi[i] = convert<int32_t>(eb[i]);
        const I4 included = (ai[i] > izero) | ((ai[i] == izero) & (bi[i] > izero));
        bias[i] = included ^ none;  // 0 where included, -1 where not
    }

    // One or two candidate centres: the kernel's exact test of them, as setupTriangleInline
    // does, so that a triangle covering neither is dropped here.
    const I4 one = I4::splat(1), two = I4::splat(2);
    const I4 nx = x1 - x0 + one, ny = y1 - y0 + one;
    const uint32_t single = movemask((nx == one) & (ny == one));
    const uint32_t wide = movemask((nx == two) & (ny == one));
    const uint32_t few = (single | wide | movemask((nx == one) & (ny == two))) & live;
    if (few) {
        const D4 half = D4::splat(double(SubPixelScale / 2));
        const D4 cx = toDouble(x0) * scale + half, cy = toDouble(y0) * scale + half;
        const L4 stepsX = maskFromBits<double>(wide);
        uint32_t firstOut = 0, secondOut = 0;
        for (int i = 0; i < 3; ++i) {
            const D4 e = ea[i] * cx + eb[i] * cy + ec[i] + toDouble(bias[i]);
            const D4 step = select<double>(stepsX, ea[i], eb[i]) * scale;
            firstOut |= movemask(e < zero);
            secondOut |= movemask(e + step < zero);
        }
        live &= ~(few & firstOut & (single | secondOut));
        if (!live) return 0;
    }
    const D4 invArea2 = D4::splat(1.0) / area2;

    // The kept lanes' records, in lane order. Per lane, the consecutive 32-bit fields a[0..2],
    // b[0] and b[1..2] and the bounds come from 4x4 transposes of the lanes (so each is one
    // copy), the rest one field at a time.
    static_assert(offsetof(TriangleSetup, b) == offsetof(TriangleSetup, a) + 12);
    static_assert(sizeof(PixelRect) == 16);
    const auto transpose = [](I4 r0, I4 r1, I4 r2, I4 r3, int32_t (&rows)[4][4]) {
        const I4 in4[4] = {r0, r1, r2, r3};
        I4 t4[4];
        transpose4(in4, t4);
        for (int l = 0; l < 4; ++l) t4[l].store(rows[l]);
    };
    alignas(16) int32_t ab[4][4], b12[4][4], bounds[4][4], Bias[3][4];
    transpose(ai[0], ai[1], ai[2], bi[0], ab);
    transpose(bi[1], bi[2], izero, izero, b12);
    transpose(x0, y0, x1, y1, bounds);
    alignas(32) int64_t C[3][4];
    alignas(32) double inv[4];
    for (int i = 0; i < 3; ++i) {
        bias[i].store(Bias[i]);
        toInt64(ec[i]).store(C[i]);
    }
    invArea2.store(inv);
    int n = 0;
    for (uint32_t m = live; m; m &= m - 1) {
        const int l = __builtin_ctz(m);
        TriangleSetup& t = out[n++];
        char* const bytes = reinterpret_cast<char*>(&t);
        std::memcpy(bytes + offsetof(TriangleSetup, a), ab[l], 16);
        std::memcpy(bytes + offsetof(TriangleSetup, b) + 4, b12[l], 8);
        std::memcpy(bytes + offsetof(TriangleSetup, bounds), bounds[l], 16);
        // Vertices 1 and 2 swapped where the snapped triangle is clockwise.
        const WindowVertex* w[3] = {in.w[l][0], in.w[l][1], in.w[l][2]};
        const float* v[3] = {in.vertex[l][0], in.vertex[l][1], in.vertex[l][2]};
        if (!((ccwLanes >> l) & 1u)) {
            std::swap(w[1], w[2]);
            std::swap(v[1], v[2]);
        }
        for (int k = 0; k < 3; ++k) {
            t.c[k] = C[k][l];
            t.bias[k] = int8_t(Bias[k][l]);
            t.z[k] = w[k]->z;
            t.invW[k] = w[k]->invW;
            t.vertex[k] = v[k];
        }
        t.invArea2 = inv[l];
        t.depthOffset = 0.0;
        t.frontFacing = (frontLanes >> l) & 1u;
        t.provoking = in.provoking[l];
    }
    return n;
}

}  // namespace sgl::SGL_SIMD_NS
