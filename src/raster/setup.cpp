// SPDX-License-Identifier: MIT
#include "raster/setup.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "raster/limits.h"
#include "util/simd_target.h"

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

bool setupTriangle(const WindowVertex* const (&w)[3], const float* const (&vertex)[3],
                   const float* provoking, const PixelRect& clip, TriangleSetup& t, bool& ccw,
                   SetupFor purpose, bool inGuardBand) {
    return setupTriangleInline(w, vertex, provoking, clip, t, ccw, purpose, inGuardBand);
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
    using setup_detail::snap, setup_detail::snappable, setup_detail::centresIn;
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

// ---- The batch set-up's builds (setup_simd.inc) and the choice between them, as for the
// triangle kernel (tile_rasterizer.cpp).

namespace simd_scalar {
int setupTriangleBatch(const TriangleBatch&, const PixelRect&, CullMode, FrontFace, TriangleSetup*,
                       uint64_t&);
}
namespace simd_vector {
int setupTriangleBatch(const TriangleBatch&, const PixelRect&, CullMode, FrontFace, TriangleSetup*,
                       uint64_t&);
}
#if SGL_HAVE_AVX2_BUILD
namespace simd_avx2 {
int setupTriangleBatch(const TriangleBatch&, const PixelRect&, CullMode, FrontFace, TriangleSetup*,
                       uint64_t&);
}
#endif

namespace {
std::atomic<bool> setupBatches{true};
}  // namespace

void setTriangleSetupBatches(bool enabled) { setupBatches.store(enabled); }

TriangleBatchSetup selectTriangleBatchSetup() {
    if (!setupBatches.load(std::memory_order_relaxed)) return nullptr;
    switch (simdTarget()) {
        case SimdTarget::Scalar:
            return simd_scalar::setupTriangleBatch;
        case SimdTarget::Vector:
            return simd_vector::setupTriangleBatch;
        case SimdTarget::Avx2:
        case SimdTarget::Avx512:
#if SGL_HAVE_AVX2_BUILD
            return simd_avx2::setupTriangleBatch;
#else
            break;
#endif
    }
    return simd_scalar::setupTriangleBatch;
}

}  // namespace sgl
