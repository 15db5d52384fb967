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
    using namespace setup_detail;
    constexpr int64_t S = SubPixelScale, Half = SubPixelScale / 2;
    if (!snappable(w[0]) || !snappable(w[1])) return false;
    int64_t x[2], y[2];
    for (int i = 0; i < 2; ++i) {
        x[i] = snap(w[i].x);
        y[i] = snap(w[i].y);
        l.z[i] = w[i].z;
        l.invW[i] = w[i].invW;
        l.vertex[i] = vertex[i];
    }
    if (x[0] == x[1] && y[0] == y[1]) return false;  // no direction: no fragments
    // Not std::clamp: it passes NaN through, and a NaN width makes the bounds below undefined.
    width = width >= 1.0f ? std::min(width, MaxLineWidth) : 1.0f;
    l.rowsPerColumn = int16_t(width == 1.0f ? 1 : std::max(1, int(std::lround(width))));
    l.provoking = provoking;
    l.depthOffset = 0.0;
    l.frontFacing = true;
    const int64_t pad = int64_t(std::ceil(width * 0.5f + 1.0f)) * SubPixelScale;
    l.bounds = intersect(centresIn(std::min(x[0], x[1]) - pad, std::max(x[0], x[1]) + pad,
                                   std::min(y[0], y[1]) - pad, std::max(y[0], y[1]) + pad),
                         clip);
    if (l.bounds.empty()) return false;

    // GL 4.6 §14.5.1: an x-major line lights one column of `width` fragments for each pixel
    // column whose centre the segment crosses; y-major lines likewise by rows. The centre
    // interval is half-open in the direction of travel (start included, end excluded), the
    // diamond-exit rule for segments whose ends are not on diamond edges.
    const int64_t dx = x[1] - x[0], dy = y[1] - y[0];
    l.xMajor = std::abs(dx) >= std::abs(dy);
    const int64_t m0 = l.xMajor ? x[0] : y[0], n0 = l.xMajor ? y[0] : x[0];
    const int64_t dm = l.xMajor ? dx : dy, dn = l.xMajor ? dy : dx;
    // Major-axis pixel range: centres c with c in [m0, m1) (dm > 0) or (m1, m0] (dm < 0).
    int64_t iLo, iHi;
    if (dm > 0) {
        iLo = ceilDivS(m0 - Half);
        iHi = ceilDivS(m0 + dm - Half) - 1;
    } else {
        iLo = floorDivS(m0 + dm - Half) + 1;
        iHi = floorDivS(m0 - Half);
    }
    // Diamond exit at the ends (GL 4.6 §14.5.1): the pixel whose diamond
    // |x - xc| + |y - yc| < 1/2 holds the start is drawn, since the segment leaves it, and the
    // pixel whose diamond holds the end is not, since the segment stops inside it. Between
    // the ends, crossing a column's centre is crossing that column's diamond, so the centre
    // rule above already is the diamond-exit rule there. (The diamond is symmetric in x and y,
    // so the test reads the same in major/minor coordinates.)
    auto diamondOf = [](int64_t m, int64_t n, int64_t& pm, int64_t& pn) {
        pm = floorDivS(m);
        pn = floorDivS(n);
        return std::abs(m - (pm * S + Half)) + std::abs(n - (pn * S + Half)) < Half;
    };
    int64_t startMaj, startMin, em, en;
    l.startInDiamond = diamondOf(m0, n0, startMaj, startMin);
    if (l.startInDiamond) {
        if (dm > 0)
            iLo = std::min(iLo, startMaj);
        else
            iHi = std::max(iHi, startMaj);
    }
    if (diamondOf(m0 + dm, n0 + dn, em, en)) {
        if (dm > 0 && iHi == em) iHi = em - 1;
        if (dm < 0 && iLo == em) iLo = em + 1;
    }
    if (iLo > iHi) return false;  // no column: no fragments
    // All below 2^31 in magnitude: snapped coordinates are (snappable; see the static_assert
    // after setup_detail), and so are their differences.
    l.m0 = int32_t(m0);
    l.n0 = int32_t(n0);
    l.dm = int32_t(dm);
    l.dn = int32_t(dn);
    l.iLo = int32_t(iLo);
    l.iHi = int32_t(iHi);
    l.startMaj = int32_t(startMaj);
    l.startMin = int32_t(startMin);
    const CeilDivSteps rows = lineRows(l, iLo);
    l.rowQ = int32_t(rows.q);
    l.rowR = rows.r;
    return true;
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
