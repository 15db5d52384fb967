// SPDX-License-Identifier: MIT
#include "raster/setup.h"

#include <algorithm>
#include <cmath>

#include "raster/limits.h"

namespace sgl {

WindowTransform WindowTransform::from(const Viewport& vp, ClipDepth depth) {
    WindowTransform t;
    // GL 4.6 §13.8.1: xw = (px / 2) xd + ox with px = width, ox = x + width / 2.
    t.scaleX = vp.width * 0.5;
    t.offsetX = vp.x + vp.width * 0.5;
    t.scaleY = vp.height * 0.5;
    t.offsetY = vp.y + vp.height * 0.5;
    const double n = vp.depthNear, f = vp.depthFar;
    if (depth == ClipDepth::NegativeOneToOne) {
        t.scaleZ = (f - n) * 0.5;  // zw = (f - n) / 2 * zd + (n + f) / 2
        t.offsetZ = (n + f) * 0.5;
    } else {
        t.scaleZ = f - n;  // zw = (f - n) zd + n
        t.offsetZ = n;
    }
    return t;
}

WindowVertex WindowTransform::apply(const float* clip) const {
    const double invW = 1.0 / double(clip[3]);
    return {double(clip[0]) * invW * scaleX + offsetX, double(clip[1]) * invW * scaleY + offsetY,
            double(clip[2]) * invW * scaleZ + offsetZ, float(invW)};
}

namespace {

// Window coordinate to sub-pixel units, rounding to nearest with ties to even (as llvmpipe
// does; the default floating-point rounding mode is assumed). This is std::nearbyint for
// |v * S| < 2^51 (snappable() guarantees < 2^25): adding 1.5 * 2^52 leaves no fraction bits,
// so the addition rounds, and subtracting it back is exact. Inline, unlike the libm call.
int64_t snap(double v) {
    constexpr double Big = 6755399441055744.0;  // 1.5 * 2^52
    return int64_t((v * double(SubPixelScale) + Big) - Big);
}

// Clipping keeps window x, y inside the guard band, so snapped values fit in 24 bits. Only
// the round-off of clipping extreme input (a vertex at 1e38, w ~ 0 where it is cut) can
// leave it, and snapping a huge or non-finite value is undefined: such primitives are dropped.
bool snappable(const WindowVertex& v) {
    return std::abs(v.x) <= 2.0 * GuardBandPixels && std::abs(v.y) <= 2.0 * GuardBandPixels;
}

PixelRect centresIn(int64_t xLo, int64_t xHi, int64_t yLo, int64_t yHi) {
    // Pixel i has its centre at i * S + S/2: covered range is ceil((lo - S/2) / S) ..
    // floor((hi - S/2) / S). S is a power of two, so floor(v / S) is the arithmetic shift
    // v >> log2(S) (C++20 defines >> of a negative value as floor division by 2^n), and
    // ceil(v / S) = -floor(-v / S).
    static_assert((SubPixelScale & (SubPixelScale - 1)) == 0);
    constexpr int Shift = __builtin_ctzll(uint64_t(SubPixelScale));
    const int64_t h = SubPixelScale / 2;
    PixelRect r;
    r.x0 = int(-((h - xLo) >> Shift));
    r.x1 = int((xHi - h) >> Shift);
    r.y0 = int(-((h - yLo) >> Shift));
    r.y1 = int((yHi - h) >> Shift);
    return r;
}

}  // namespace

// Snapped coordinates are below 2 * GuardBandPixels * SubPixelScale in magnitude (snappable),
// so edge coefficients, their differences, fit TriangleSetup's 32-bit a and b.
static_assert(2.0 * (2.0 * GuardBandPixels * double(SubPixelScale)) < 2147483648.0);

bool setupTriangle(const WindowVertex* const (&w)[3], const float* const (&vertex)[3],
                   const float* provoking, const PixelRect& clip, TriangleSetup& t, bool& ccw,
                   SetupFor purpose, bool inGuardBand) {
    const bool raster = purpose == SetupFor::Raster;
    // A vertex with outcode 0 has x / w and y / w between the guard band planes (NaN and
    // infinities count as outside there), so its window x and y lie within GuardBandPixels up
    // to the rounding of the transform: well inside snappable's 2 * GuardBandPixels.
    if (!inGuardBand)
        for (const WindowVertex* v : w)
            if (!snappable(*v)) return false;
    int64_t X[3], Y[3];
    for (int i = 0; i < 3; ++i) {
        X[i] = snap(w[i]->x);
        Y[i] = snap(w[i]->y);
    }
    // Twice the signed area; coordinates < 2^24 so the products fit in 49 bits.
    int64_t area2 = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
    if (area2 == 0) return false;
    ccw = area2 > 0;
    int order[3] = {0, 1, 2};
    if (!ccw) {
        std::swap(order[1], order[2]);
        area2 = -area2;
    }
    // The pixels whose centres may be covered, first: a small triangle often covers no
    // centre (most of a million-triangle mesh at 640x480), and then nothing else is needed.
    const int64_t xLo = std::min({X[0], X[1], X[2]}), xHi = std::max({X[0], X[1], X[2]});
    const int64_t yLo = std::min({Y[0], Y[1], Y[2]}), yHi = std::max({Y[0], Y[1], Y[2]});
    t.bounds = intersect(centresIn(xLo, xHi, yLo, yHi), clip);
    if (raster && t.bounds.empty()) return false;
    int64_t x[3], y[3];
    for (int i = 0; i < 3; ++i) {
        x[i] = X[order[i]];
        y[i] = Y[order[i]];
        t.z[i] = w[order[i]]->z;
        t.invW[i] = w[order[i]]->invW;
        t.vertex[i] = vertex[order[i]];
    }
    // Unrolled, so that j and k are constants (a loop computes the two remainders per edge).
#pragma GCC unroll 3
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;  // edge i runs j -> k
        const int64_t a = y[j] - y[k], b = x[k] - x[j];
        t.a[i] = int32_t(a);
        t.b[i] = int32_t(b);
        t.c[i] = -(a * x[j] + b * y[j]);
        t.bias[i] = edgeIncludesCentres(x[k] - x[j], y[k] - y[j]) ? 0 : -1;
    }
    // A triangle with one or two candidate centres often covers neither (on the bench's 1M
    // sphere, 54% of them at 640x480 and 15% at 1920x1080). Those centres get the kernel's
    // exact test here (E_i + bias_i >= 0 in integers), so that a triangle that covers nothing
    // is dropped before it is stored, binned and rasterized; the image is the same, since the
    // kernel would find no coverage within these bounds either. Measured in instructions per
    // frame (cachegrind): -9% at 640x480, +0.4% at 1920x1080; testing up to four centres cost
    // more than it saved at 1920x1080 (+0.9%).
    const int nx = t.bounds.x1 - t.bounds.x0 + 1, ny = t.bounds.y1 - t.bounds.y0 + 1;
    if (raster && nx * ny <= 2) {
        // E_i >= 0 for every i exactly when (E_0 | E_1 | E_2) >= 0. The second centre, if
        // any, is one pixel right (nx == 2) or up (ny == 2).
        const int64_t cx = int64_t(t.bounds.x0) * SubPixelScale + SubPixelScale / 2;
        const int64_t cy = int64_t(t.bounds.y0) * SubPixelScale + SubPixelScale / 2;
        int64_t first = 0, second = 0;
        for (int i = 0; i < 3; ++i) {
            const int64_t e = int64_t(t.a[i]) * cx + int64_t(t.b[i]) * cy + t.c[i] + t.bias[i];
            const int64_t step = (nx == 2 ? int64_t(t.a[i]) : int64_t(t.b[i])) * SubPixelScale;
            first |= e;
            second |= e + step;
        }
        if (first < 0 && (nx * ny == 1 || second < 0)) return false;
    }
    t.invArea2 = 1.0 / double(area2);
    t.provoking = provoking;
    t.depthOffset = 0.0;
    t.frontFacing = true;
    return true;
}

double polygonOffset(const TriangleSetup& t, const PolygonOffset& po, DepthFormat format) {
    // The depth plane z = z0 + dzdx (x - x0) + dzdy (y - y0) in pixels, from the edge
    // coefficients: a_i / area2 = d(lambda_i)/dPx, so dz/dx = sum z_i a_i / area2 * S.
    double dzdx = 0.0, dzdy = 0.0;
    for (int i = 0; i < 3; ++i) {
        dzdx += t.z[i] * double(t.a[i]);
        dzdy += t.z[i] * double(t.b[i]);
    }
    dzdx *= t.invArea2 * double(SubPixelScale);
    dzdy *= t.invArea2 * double(SubPixelScale);
    const double m = std::max(std::abs(dzdx), std::abs(dzdy));
    const double maxZ = std::max({t.z[0], t.z[1], t.z[2]});
    return double(po.factor) * m + double(po.units) * minResolvableDepth(format, maxZ);
}

bool setupLine(const WindowVertex (&w)[2], const float* const (&vertex)[2], const float* provoking,
               float width, const PixelRect& clip, LineSetup& l) {
    if (!snappable(w[0]) || !snappable(w[1])) return false;
    for (int i = 0; i < 2; ++i) {
        l.x[i] = snap(w[i].x);
        l.y[i] = snap(w[i].y);
        l.z[i] = w[i].z;
        l.invW[i] = w[i].invW;
        l.vertex[i] = vertex[i];
    }
    if (l.x[0] == l.x[1] && l.y[0] == l.y[1]) return false;  // no direction: no fragments
    // Not std::clamp: it passes NaN through, and a NaN width makes the bounds below undefined.
    l.width = width >= 1.0f ? std::min(width, MaxLineWidth) : 1.0f;
    l.provoking = provoking;
    l.depthOffset = 0.0;
    l.frontFacing = true;
    const int64_t pad = int64_t(std::ceil(l.width * 0.5f + 1.0f)) * SubPixelScale;
    l.bounds = intersect(centresIn(std::min(l.x[0], l.x[1]) - pad, std::max(l.x[0], l.x[1]) + pad,
                                   std::min(l.y[0], l.y[1]) - pad, std::max(l.y[0], l.y[1]) + pad),
                         clip);
    return !l.bounds.empty();
}

bool setupPoint(const WindowVertex& w, const float* vertex, float size, const PixelRect& clip,
                PointSetup& p) {
    p.x = w.x;
    p.y = w.y;
    p.z = w.z;
    p.invW = w.invW;
    p.vertex = vertex;
    p.size = std::clamp(size, 1.0f, MaxPointSize);
    p.depthOffset = 0.0;
    p.frontFacing = true;
    const double half = std::ceil(p.size * 0.5) + 1.0;
    p.bounds = intersect(PixelRect{int(std::floor(p.x - half)), int(std::floor(p.y - half)),
                                   int(std::ceil(p.x + half)), int(std::ceil(p.y + half))},
                         clip);
    return !p.bounds.empty();
}

}  // namespace sgl
