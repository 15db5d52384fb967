// SPDX-License-Identifier: MIT
#include "raster/tile_rasterizer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <type_traits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "raster/limits.h"
#include "raster/vertex_processor.h"

namespace sgl {

namespace {

constexpr int64_t S = SubPixelScale;
constexpr int64_t Half = SubPixelScale / 2;

using setup_detail::CeilDivSteps, setup_detail::floorDivS, setup_detail::lineRowsFrom;

// Fills quad.varyings from per-vertex weights: `persp` are perspective-correct weights
// (sum 1), `linear` screen-space barycentrics; n is 2 for lines, 3 for triangles.
template <int N>
void interpolate(const VaryingLayout& layout, const float* const* vertex, const float* provoking,
                 const float (&persp)[N][4], const float (&linear)[N][4], FragmentQuad& quad) {
    for (int v = 0; v < layout.count; ++v) {
        const int k = ShadedVertices::VaryingOffset + v;
        switch (layout.interpolation[size_t(v)]) {
            case Interpolation::Flat:
                for (int i = 0; i < 4; ++i) quad.varyings[v][i] = provoking[k];
                break;
            // v0 + sum_j w_j (v_j - v0) rather than sum_j w_j v_j: the weights need not sum to
            // exactly 1 in float, and a value equal at every vertex (a glColor held over a
            // primitive) must come out exactly, as llvmpipe's plane a0 + dadx x + dady y does;
            // 0.9 * 255 = 229.5 would otherwise round to 229 or 230 by pixel.
            case Interpolation::Smooth:
                for (int i = 0; i < 4; ++i) {
                    float s = vertex[0][k];
                    for (int j = 1; j < N; ++j) s += persp[j][i] * (vertex[j][k] - vertex[0][k]);
                    quad.varyings[v][i] = s;
                }
                break;
            case Interpolation::NoPerspective:
                for (int i = 0; i < 4; ++i) {
                    float s = vertex[0][k];
                    for (int j = 1; j < N; ++j) s += linear[j][i] * (vertex[j][k] - vertex[0][k]);
                    quad.varyings[v][i] = s;
                }
                break;
        }
    }
}

// z > 0 ? (z < 1 ? z : 1) : 0, so NaN and -0 give +0. MAXSD is x > y ? x : y and MINSD
// x < y ? x : y, NaN included: the same value without the branches GCC makes of the
// selects (the wireframe loop's depth).
double clampDepth(double z) {
#if defined(__SSE2__)
    const __m128d v = _mm_max_sd(_mm_set_sd(z), _mm_setzero_pd());
    return _mm_cvtsd_f64(_mm_min_sd(v, _mm_set_sd(1.0)));
#else
    return z > 0.0 ? (z < 1.0 ? z : 1.0) : 0.0;
#endif
}

}  // namespace

namespace {

// Shades the single fragment (px, py) of a line or point: the quad containing it gets the
// other lanes as helpers, interpolated with the same parameterisation.
template <typename Param>
int shadeSingle(const FragmentContext& ctx, int px, int py, bool frontFacing,
                const float* const* vertex, const float* provoking, int n, Param param,
                FragmentQuad& quad) {
    const int qx = px & ~1, qy = py & ~1;
    float linear[2][4], persp[2][4];
    double depth[4];
    for (int i = 0; i < 4; ++i) {
        double lin[2], per[2], z, q;
        param(qx + (i & 1), qy + (i >> 1), lin, per, z, q);
        for (int k = 0; k < 2; ++k) {
            linear[k][i] = float(lin[k]);
            persp[k][i] = float(per[k]);
        }
        depth[i] = clampDepth(z);
        quad.gl_FragCoord[i] = vec4(float(qx + (i & 1)) + 0.5f, float(qy + (i >> 1)) + 0.5f,
                                    float(depth[i]), float(q));
    }
    if (n == 2) {
        interpolate<2>(ctx.layout, vertex, provoking, persp, linear, quad);
    } else {
        const float* const one[2] = {vertex[0], vertex[0]};
        interpolate<2>(ctx.layout, one, provoking, persp, linear, quad);
    }
    quad.gl_FrontFacing = frontFacing;
    quad.x = qx;
    quad.y = qy;
    quad.mask = 1u << ((px - qx) + 2 * (py - qy));
    // Lanes of the quad outside the framebuffer are never written (mask has one lane).
    return processQuad(ctx, quad, depth);
}

// shadeSingle for a DirectColor program (shader.h) whose fragment operations are replace
// without blending: only the fragment itself is computed, with the same expressions as
// shadeSingle's lane for it followed by processQuad (no helper lanes: such a program takes no
// derivatives). The line's parameterisation gives the weights.
template <typename Param>
int shadeDirect(const FragmentContext& ctx, int px, int py, const LineSetup& l, Param param) {
    const DirectColor& dc = ctx.directColor;
    // A colour of constants only: no weights, and the bytes are the context's
    // (directPacked: floatToUnorm8 of the constants, as the loop below would give).
    const bool constant = dc.count == 0;
    double lin[2], per[2] = {0.0, 0.0}, z, q = 0.0;
    param(px, py, lin, per, z, q, /*weights=*/!constant);
    const double depth = clampDepth(z);
    Framebuffer& fb = *ctx.framebuffer;
    const DepthFormat fmt = fb.depthFormat();
    uint32_t key = 0;
    uint32_t* stored = nullptr;
    if (ctx.depthTest) {
        key = depthToKey(fmt, depth);
        stored = fb.depthKeys() + size_t(py) * size_t(fb.width()) + size_t(px);
        if (!compare(ctx.state->depthFunc, key, *stored)) return 0;
    }
    if (ctx.depthWrite) *stored = key;
    uint8_t* dst = fb.color(px, py);
    if (constant) {
        std::memcpy(dst, &ctx.directPacked, 4);
        return 1;
    }
    const float p1 = float(per[1]), s1 = float(lin[1]);
    float c[4] = {dc.constant.x, dc.constant.y, dc.constant.z, dc.constant.w};
    for (int k = 0; k < dc.count; ++k) {
        const int v = dc.first + k, o = ShadedVertices::VaryingOffset + v;
        switch (ctx.layout.interpolation[size_t(v)]) {
            case Interpolation::Flat:
                c[k] = l.provoking[o];
                break;
            case Interpolation::Smooth:
                c[k] = l.vertex[0][o] + p1 * (l.vertex[1][o] - l.vertex[0][o]);
                break;
            case Interpolation::NoPerspective:
                c[k] = l.vertex[0][o] + s1 * (l.vertex[1][o] - l.vertex[0][o]);
                break;
        }
    }
    for (int k = 0; k < 4; ++k) dst[k] = floatToUnorm8(c[k]);
    return 1;
}

// rasterizeLineGeneral's pixels for a width-1 line of a constant colour in the common
// depth-tested state (FragmentContext::wireFast: a wireframe), in a function of its own: the
// general one's frame (a FragmentQuad, its lambdas' captures) cost every segment of a
// wireframe ~100 instructions. Its steps for a constant colour of width 1 (one row per
// column, lo.q; see there), with the choices of format, function and colour made. The test's
// outcome is not branched on (a wireframe's hidden edges make it as good as random): the depth
// and colour are both written, with what they held where the test fails.
template <bool LessEqual, bool XMajor>
int wireLine(const FragmentContext& ctx, const LineSetup& l, const PixelRect& rect) {
    const PixelRect r = intersect(l.bounds, rect);
    constexpr bool xMajor = XMajor;
    const int rMajLo = xMajor ? r.x0 : r.y0, rMajHi = xMajor ? r.x1 : r.y1;
    const int64_t rMinLo = xMajor ? r.y0 : r.x0, rMinHi = xMajor ? r.y1 : r.x1;
    const int64_t iLo = std::max<int64_t>(l.iLo, rMajLo), iHi = std::min<int64_t>(l.iHi, rMajHi);
    if (iLo > iHi || rMinLo > rMinHi) return 0;
    const int64_t m0 = l.m0, dm = l.dm;
    CeilDivSteps lo = lineRowsFrom(l, iLo);
    const double zStart = l.z[0], dz = l.z[1] - l.z[0], offset = l.depthOffset, d = double(dm);
    // Pixel (i, j) is at i * major + j * minor in each buffer (elements of depth, bytes of
    // colour).
    Framebuffer& fb = *ctx.framebuffer;
    uint32_t* const keys = fb.depthKeys();
    uint8_t* const color0 = fb.colorRow(0);
    const ptrdiff_t fbw = fb.width(), rowStep = fb.colorRowStep();
    const ptrdiff_t depthMajor = xMajor ? 1 : fbw, depthMinor = xMajor ? fbw : 1;
    const ptrdiff_t colorMajor = xMajor ? 4 : rowStep, colorMinor = xMajor ? rowStep : 4;
    const uint32_t packed = ctx.directPacked;
    int n = 0;
    for (int64_t i = iLo; i <= iHi; ++i, lo.next()) {
        const int64_t j = lo.q;
        if (uint64_t(j - rMinLo) > uint64_t(rMinHi - rMinLo)) continue;  // j outside [lo, hi]
        // rasterizeLineGeneral's tAt and depthAt, then depthToKey of a depth clampDepth has
        // put in [0, 1], whose own clamps change nothing.
        const double t = double(i * S + Half - m0) / d;
        const uint32_t key =
            uint32_t(nearbyintNonNegative(clampDepth(zStart + t * dz + offset) * 16777215.0));
        uint32_t* const stored = keys + (i * depthMajor + j * depthMinor);
        const uint32_t old = *stored;
        const bool pass = LessEqual ? key <= old : key < old;
        *stored = pass ? key : old;
        uint8_t* const dst = color0 + (i * colorMajor + j * colorMinor);
        uint32_t colour;
        std::memcpy(&colour, dst, 4);
        colour = pass ? packed : colour;
        std::memcpy(dst, &colour, 4);
        n += pass;
    }
    return n;
}

}  // namespace

int rasterizeWireLine(const FragmentContext& ctx, const LineSetup& l, const PixelRect& rect) {
    const bool lessEqual = ctx.state->depthFunc == CompareFunc::LessEqual;
    if (l.xMajor)
        return lessEqual ? wireLine<true, true>(ctx, l, rect) : wireLine<false, true>(ctx, l, rect);
    return lessEqual ? wireLine<true, false>(ctx, l, rect) : wireLine<false, false>(ctx, l, rect);
}

int rasterizeLineGeneral(const FragmentContext& ctx, const LineSetup& l, const PixelRect& rect) {
    const PixelRect r = intersect(l.bounds, rect);
    if (r.empty()) return 0;
    // GL 4.6 §14.5.1, in the major/minor form of setupLine: the major-axis pixels it found,
    // [l.iLo, l.iHi] (centres crossed, diamond exit), within the rectangle.
    const bool xMajor = l.xMajor;
    const int64_t m0 = l.m0, dm = l.dm;
    const int rMajLo = xMajor ? r.x0 : r.y0, rMajHi = xMajor ? r.x1 : r.y1;
    const int rMinLo = xMajor ? r.y0 : r.x0, rMinHi = xMajor ? r.y1 : r.x1;
    const int64_t iLo = std::max<int64_t>(l.iLo, rMajLo);
    const int64_t iHi = std::min<int64_t>(l.iHi, rMajHi);
    if (iLo > iHi) return 0;

    // The line parameter t of the centre c = i S + Half of major-axis pixel i, (c - m0) / dm,
    // unclamped. GL 4.6 (14.2) projects the centre onto the segment instead; the two agree on
    // the line and differ off it (by up to width/2 times the slope), and this is what llvmpipe
    // does (measured: tests/gl programs prim_lines, exact), so softgl's lines match Mesa's
    // images. Past the ends t extrapolates, as llvmpipe's plane does. The depth at t is exact
    // for constant z. (In locals, captured by value: the pixel stores may alias the setup
    // record and anything a reference reaches; captured by reference they cost the wireframe
    // loop 10M instructions a frame.)
    const double zStart = l.z[0], dz = l.z[1] - l.z[0], offset = l.depthOffset, d = double(dm);
    auto tAt = [=](int64_t i) { return double(i * S + Half - m0) / d; };
    auto depthAt = [=](double tt) { return zStart + tt * dz + offset; };
    // `weights`: the perspective weights and q are wanted (not for a constant colour).
    auto param = [&](int px, int py, double(&lin)[2], double(&per)[2], double& z, double& q,
                     bool weights = true) {
        const double tt = tAt(xMajor ? px : py);
        lin[0] = 1.0 - tt;
        lin[1] = tt;
        z = depthAt(tt);
        if (!weights) return;
        const double p0 = lin[0] * double(l.invW[0]), p1 = lin[1] * double(l.invW[1]);
        q = p0 + p1;
        per[0] = p0 / q;
        per[1] = p1 / q;
    };

    // Minor coordinate of the segment at centre c = i S + Half: N = n0 + (c - m0) dn / dm,
    // kept as the exact fraction num / den (den = |dm|); the rows j whose centre j S + Half
    // lies in [N - wi S/2, N + wi S/2) run from ceil((num - (wi S/2 + Half) den) / (S den)) to
    // ceil((num + (wi S/2 - Half) den) / (S den)) - 1, which is the first plus wi - 1: the two
    // numerators differ by wi S den, a whole multiple of the divisor. Each step in i adds
    // S dn sgn to num, at most S den in magnitude (|dn| <= |dm| on the major axis)
    // (setup_detail::lineRows).
    const int wi = l.rowsPerColumn;
    CeilDivSteps lo = lineRowsFrom(l, iLo);
    // A DirectColor program with replace-only fragment operations: the one fragment alone.
    const bool direct = ctx.directFast;
    if (direct && ctx.directColor.count == 0 && wi == 1) {
        // A width-1 line of a constant colour on replace-only fragment operations (a
        // wireframe), with one row per column: for width 1 the rows [lo.q, lo.q + wi - 1] below
        // are the one row lo.q, the only centre in a window [N - S/2, N + S/2) of height S. The
        // start pixel needs no case either: a start (m0, n0) in the diamond of pixel (pm, pn)
        // has |m0 - cm| + |n0 - cn| < S/2 about its centre, so at that column's centre cm the
        // segment's N = n0 + (cm - m0) dn / dm (|dn| <= |dm|) is within S/2 of cn, inside row
        // pn: lo.q is startMin there.
        int n = 0;
        for (int64_t i = iLo; i <= iHi; ++i, lo.next()) {
            const int64_t j = lo.q;
            if (j < rMinLo || j > rMinHi) continue;
            n += shadeDirect(ctx, int(xMajor ? i : j), int(xMajor ? j : i), l, param);
        }
        return n;
    }
    int written = 0;
    FragmentQuad quad;
    for (int64_t i = iLo; i <= iHi; ++i, lo.next()) {
        int64_t jLo = lo.q, jHi = lo.q + wi - 1;
        if (l.startInDiamond && i == l.startMaj && wi == 1)
            jLo = jHi = l.startMin;  // the start pixel
        for (int64_t j = std::max<int64_t>(jLo, rMinLo); j <= std::min<int64_t>(jHi, rMinHi); ++j) {
            const int px = int(xMajor ? i : j), py = int(xMajor ? j : i);
            if (direct)
                written += shadeDirect(ctx, px, py, l, param);
            else
                written +=
                    shadeSingle(ctx, px, py, l.frontFacing, l.vertex, l.provoking, 2, param, quad);
        }
    }
    return written;
}

int rasterizePoint(const FragmentContext& ctx, const PointSetup& p, const PixelRect& rect) {
    const PixelRect r = intersect(p.bounds, rect);
    if (r.empty()) return 0;
    // Aliased points (GL 4.6 §14.4.2): a square of integer side n centred on the point. As in
    // llvmpipe, n is the size rounded with halves going down, the centre is snapped to the
    // sub-pixel grid, and pixel i is inside when x - n/2 < i + 1/2 <= x + n/2. For odd n that
    // is the pixel holding the point and its neighbours; for even n the square is centred on
    // the nearest pixel corner, as the spec says. A y exactly halfway between two sub-pixel
    // steps snaps down (llvmpipe rounds half up in its y-down coordinates; measured against
    // OSMesa by tests/mesa); in x either tie rule gives the same pixels.
    const int n = std::max(1, int(std::ceil(double(p.size) - 0.5)));
    const int64_t X = int64_t(std::nearbyint(p.x * double(S)));
    const int64_t Y = int64_t(std::ceil(p.y * double(S) - 0.5));
    const int x0 = int(floorDivS(X - int64_t(n + 1) * Half) + 1);
    const int x1 = int(floorDivS(X + int64_t(n - 1) * Half));
    const int y0 = int(floorDivS(Y - int64_t(n + 1) * Half) + 1);
    const int y1 = int(floorDivS(Y + int64_t(n - 1) * Half));
    auto param = [&](int, int, double(&lin)[2], double(&per)[2], double& z, double& q,
                     bool = true) {
        lin[0] = per[0] = 1.0;
        lin[1] = per[1] = 0.0;
        z = p.z + p.depthOffset;
        q = p.invW;
    };
    const float* const vertex[2] = {p.vertex, p.vertex};
    int written = 0;
    FragmentQuad quad;
    for (int y = std::max(y0, r.y0); y <= std::min(y1, r.y1); ++y)
        for (int x = std::max(x0, r.x0); x <= std::min(x1, r.x1); ++x)
            written += shadeSingle(ctx, x, y, p.frontFacing, vertex, p.vertex, 1, param, quad);
    return written;
}

// ---- The triangle kernel's builds (tile_rasterizer_simd.inc) and the choice between them.

float* deferredVaryings(int components) {
    // Zeroed when grown: four quads are shaded whole, pixels that hold no fragment
    // included (their colours are not written), so every float read is initialised.
    thread_local AlignedVector<float> storage;
    const size_t n = size_t(std::max(components, 1)) * TileSize * TileSize;
    if (storage.size() < n) storage.assign(n, 0.0f);
    return storage.data();
}

void finishTileVisit(const FragmentContext& ctx, KernelScratch& scratch) {
    KernelScratch::Deferred& d = scratch.deferred;
    if (!d.active) return;
    d.active = false;
    Framebuffer& fb = *ctx.framebuffer;
    const int components = ctx.layout.count;
    FragmentLanes lanes;
    alignas(64) uint32_t rgba[MaxLaneBatch];
    // Four quads side by side (8 x 2 pixels) at a time: their 16 lanes are consecutive.
    static_assert(MaxLaneBatch == 16);
    constexpr int Quads = TileSize / 2;
    for (int y = 0; y < Quads; ++y) {
        // The quads' two pixel rows (the upper one only where the framebuffer has it: lanes 2
        // and 3 hold fragments only there).
        const int py = d.y0 + 2 * y;
        uint8_t* const row0 = fb.colorRow(py) + 4 * size_t(d.x0);
        uint8_t* const row1 = py + 1 < fb.height() ? fb.colorRow(py + 1) + 4 * size_t(d.x0) : row0;
        for (int half = 0; half < Quads / 16; ++half) {
            uint64_t bits = d.written[y][half];
            if (!bits) continue;
            d.written[y][half] = 0;
            while (bits) {
                const int bit = __builtin_ctzll(bits) & ~15;
                const uint32_t mask = uint32_t(bits >> bit) & 0xffffu;
                bits &= ~(uint64_t(0xffff) << bit);
                const int x = 16 * half + bit / 4;  // the first of the four quads
                const float* const quads = d.varyings + 4 * size_t(y * Quads + x);
                for (int c = 0; c < components; ++c)
                    lanes.varyings[c] = quads + size_t(c) * TileSize * TileSize;
                lanes.count = 32 - __builtin_clz(mask);  // up to the last lane that holds one
                ctx.program->fragmentLanesRgba8(lanes, rgba);
                for (int q = 0; q < 4; ++q) {
                    const uint32_t m = (mask >> (4 * q)) & 0xfu;
                    if (!m) continue;  // (a quad with a fragment has its first column inside)
                    uint8_t* const p0 = row0 + 8 * size_t(x + q);
                    uint8_t* const p1 = row1 + 8 * size_t(x + q);
                    const uint32_t* const c = rgba + 4 * q;
                    if (m == 0xfu) {  // lanes 0, 1 on the lower row, 2, 3 above
                        std::memcpy(p0, c, 8);
                        std::memcpy(p1, c + 2, 8);
                        continue;
                    }
                    for (int i = 0; i < 4; ++i)
                        if (m & (1u << i)) std::memcpy((i < 2 ? p0 : p1) + 4 * (i & 1), c + i, 4);
                }
            }
        }
    }
}

namespace simd_scalar {
TriangleKernel triangleKernel(const FragmentContext&, bool cases);
}
namespace simd_vector {
TriangleKernel triangleKernel(const FragmentContext&, bool cases);
}
#if SGL_HAVE_AVX2_BUILD
namespace simd_avx2 {
TriangleKernel triangleKernel(const FragmentContext&, bool cases);
}
#endif

namespace {

std::atomic<bool> kernelCases{true}, smallBlocks{true};

}  // namespace

void setTriangleKernelCases(bool enabled) { kernelCases.store(enabled); }
void setSmallTriangleBlocks(bool enabled) { smallBlocks.store(enabled); }
bool smallTriangleBlocksEnabled() { return smallBlocks.load(std::memory_order_relaxed); }

TriangleKernel selectTriangleKernel(const FragmentContext& ctx) {
    const bool cases = kernelCases.load(std::memory_order_relaxed);
    switch (simdTarget()) {
        case SimdTarget::Scalar:
            return simd_scalar::triangleKernel(ctx, cases);
        case SimdTarget::Vector:
            return simd_vector::triangleKernel(ctx, cases);
        // avx512 runs the AVX2 kernel: a quad's four doubles fill one AVX2 register (an
        // AVX-512VL build of the same source measured within 1%).
        case SimdTarget::Avx2:
        case SimdTarget::Avx512:
#if SGL_HAVE_AVX2_BUILD
            return simd_avx2::triangleKernel(ctx, cases);
#else
            break;
#endif
    }
    return simd_scalar::triangleKernel(ctx, cases);
}

}  // namespace sgl
