// SPDX-License-Identifier: MIT
// Stage 6's triangle kernel, compiled once per instruction-set build (tile_rasterizer_scalar,
// _vector and _avx2.cpp define SGL_SIMD_NS and include this file; tile_rasterizer.cpp picks
// one at run time). One lane of util/simd.h per fragment of a 2x2 quad.
//
// Every value is computed with the same IEEE operations in the same order as a plain loop over
// the four fragments would, so all builds give the same pixels (tests/raster/simd_test):
// - edge values are integers below 2^50 in magnitude (limits.h: snapped coordinates in 24
//   bits), so doubles hold them, their steps and their sums exactly, and the coverage test
//   E + bias >= 0 is the exact integer test;
// - barycentrics, depth and the perspective weights are the double expressions of
//   docs/ARCHITECTURE.md ("Interpolation"), rounded to float only where stored.
#include <cstring>

#include "raster/limits.h"
#include "raster/tile_rasterizer.h"
#include "raster/vertex_processor.h"
#include "util/simd.h"

namespace sgl::SGL_SIMD_NS {

namespace {

constexpr int64_t S = SubPixelScale;
constexpr int64_t Half = SubPixelScale / 2;

// The per-lane depth test: compare(f, incoming, stored) of raster/state.h for each lane.
SGL_SIMD_INLINE uint32_t depthPass(CompareFunc f, U4 key, U4 stored) {
    switch (f) {
        case CompareFunc::Never: return 0;
        case CompareFunc::Less: return movemask(key < stored);
        case CompareFunc::Equal: return movemask(key == stored);
        case CompareFunc::LessEqual: return movemask(key <= stored);
        case CompareFunc::Greater: return movemask(key > stored);
        case CompareFunc::NotEqual: return movemask(key != stored);
        case CompareFunc::GreaterEqual: return movemask(key >= stored);
        case CompareFunc::Always: return 0xf;
    }
    return 0;
}

// depthToKey (depth_format.h) of window depths already clamped to [0, 1].
SGL_SIMD_INLINE U4 depthKeys(DepthFormat fmt, D4 z) {
    // n = nearbyint(z * (2^N - 1)) < 2^32: z * (2^N - 1) + 2^52 rounds to n + 2^52 (ties to
    // even, as nearbyint), whose bit pattern is 0x4330'0000'0000'0000 + n.
    switch (fmt) {
        case DepthFormat::D16:
            return lowHalves(bitcast<uint64_t>(z * D4::splat(65535.0) +
                                               D4::splat(4503599627370496.0)));
        case DepthFormat::D24S8:
            return lowHalves(bitcast<uint64_t>(z * D4::splat(16777215.0) +
                                               D4::splat(4503599627370496.0)));
        case DepthFormat::D32F: return bitcast<uint32_t>(convert<float>(z));
        case DepthFormat::None: break;
    }
    return U4::splat(0);
}

// floatToUnorm8 (framebuffer.h) of the four lanes' RGBA colours: lane i's r, g, b, a at bytes
// 4i .. 4i + 3 of `out`. After clamping and rounding every value is an integer in [0, 255], so
// the saturating packs are exact.
SGL_SIMD_INLINE void packUnorm8(const vec4 (&c)[4], uint8_t (&out)[16]) {
    static_assert(sizeof(vec4) == 4 * sizeof(float));
    I4 u[4];
    for (int i = 0; i < 4; ++i) {
        F4 v;
        std::memcpy(&v.v, &c[i], sizeof v.v);
        u[i] = convert<int32_t>(roundNonNegative(clamp01(v) * F4::splat(255.0f)));
    }
#if !SGL_SIMD_SCALAR && defined(__SSE2__)
    const __m128i lo = _mm_packs_epi32((__m128i)u[0].v, (__m128i)u[1].v);
    const __m128i hi = _mm_packs_epi32((__m128i)u[2].v, (__m128i)u[3].v);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm_packus_epi16(lo, hi));
#else
    for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 4; ++k) out[4 * i + k] = uint8_t(u[i][k]);
#endif
}

// floatToUnorm8 of four lanes per channel (r, g, b, a), packed per lane as bytes r, g, b, a.
SGL_SIMD_INLINE U4 packChannels(const F4 (&ch)[4]) {
#if !SGL_SIMD_SCALAR && defined(__AVX2__)
    // Two channels per register, the same operations (clamp01's MAXPS then MINPS,
    // roundNonNegative's two additions, truncation), then each half shifted to its byte.
    const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f),
                 scale = _mm256_set1_ps(255.0f), big = _mm256_set1_ps(8388608.0f);
    auto bytes = [&](F4 lo, F4 hi) SGL_SIMD_INLINE_LAMBDA {
        __m256 x = _mm256_insertf128_ps(_mm256_castps128_ps256((__m128)lo.v), (__m128)hi.v, 1);
        x = _mm256_mul_ps(_mm256_min_ps(_mm256_max_ps(x, zero), one), scale);
        return _mm256_cvttps_epi32(_mm256_sub_ps(_mm256_add_ps(x, big), big));
    };
    const __m256i u = _mm256_or_si256(
        _mm256_sllv_epi32(bytes(ch[0], ch[1]), _mm256_setr_epi32(0, 0, 0, 0, 8, 8, 8, 8)),
        _mm256_sllv_epi32(bytes(ch[2], ch[3]),
                          _mm256_setr_epi32(16, 16, 16, 16, 24, 24, 24, 24)));
    U4 r;
    r.v = (U4::Raw)_mm_or_si128(_mm256_castsi256_si128(u), _mm256_extracti128_si256(u, 1));
    return r;
#else
    I4 px = I4::splat(0);
    for (int c = 0; c < 4; ++c)
        px = px | (convert<int32_t>(roundNonNegative(clamp01(ch[c]) * F4::splat(255.0f))) << (8 * c));
    return bitcast<uint32_t>(px);
#endif
}

// A quad's four 32-bit values from two rows of two (lanes 0, 1 at r0; 2, 3 at r1), and back.
SGL_SIMD_INLINE U4 loadRows(const void* r0, const void* r1) {
    uint32_t v[4];
    std::memcpy(v, r0, 8);
    std::memcpy(v + 2, r1, 8);
    return U4::load(v);
}
SGL_SIMD_INLINE void storeRows(U4 x, void* r0, void* r1) {
    uint32_t v[4];
    x.store(v);
    std::memcpy(r0, v, 8);
    std::memcpy(r1, v + 2, 8);
}

// The small-triangle block of rasterizeTriangleCase: 8x8 pixels, 4x4 quads, one bit per pixel
// at 4q + i for lane i of quad q = 4 * (quad row) + (quad column).
constexpr int blockBit(int dx, int dy) {
    return 4 * (4 * (dy >> 1) + (dx >> 1)) + 2 * (dy & 1) + (dx & 1);
}
struct BlockMasks {
    uint64_t columns[8][8];  ///< [lo][hi]: the pixels with lo <= dx <= hi
    uint64_t rows[8][8];     ///< [lo][hi]: the pixels with lo <= dy <= hi
};
constexpr BlockMasks makeBlockMasks() {
    BlockMasks m{};
    for (int lo = 0; lo < 8; ++lo)
        for (int hi = lo; hi < 8; ++hi)
            for (int i = lo; i <= hi; ++i)
                for (int j = 0; j < 8; ++j) {
                    m.columns[lo][hi] |= uint64_t(1) << blockBit(i, j);
                    m.rows[lo][hi] |= uint64_t(1) << blockBit(j, i);
                }
    return m;
}
constexpr BlockMasks blockMasks = makeBlockMasks();

// True when the 32-bit block path may evaluate the triangle's edges: -2^13 <= a, b < 2^13 and
// -2^29 <= the edge values at the block's first pixel centre < 2^29. (x + 2^n, unsigned, is
// below 2^(n + 1) exactly for those x, and an OR of such values keeps every bit above n clear.)
SGL_SIMD_INLINE bool smallEnough(const TriangleSetup& t, const int64_t (&origin)[3]) {
    constexpr uint32_t A = 1u << 13;
    constexpr uint64_t E = uint64_t(1) << 29;
    uint32_t ab = 0;
    uint64_t o = 0;
    for (int k = 0; k < 3; ++k) {
        ab |= (uint32_t(t.a[k]) + A) | (uint32_t(t.b[k]) + A);
        o |= uint64_t(origin[k]) + E;
    }
    return (ab >> 14) == 0 && (o >> 30) == 0;
}

// Varyings [0, n) of triangle t as v0, v1 - v0 and v2 - v0, each in all four lanes (the
// operands of value()'s Smooth expression, read once per triangle).
SGL_SIMD_INLINE void smoothLanes(const TriangleSetup& t, int n, F4* base, F4* d1, F4* d2) {
    const float *v0 = t.vertex[0] + ShadedVertices::VaryingOffset,
                *v1 = t.vertex[1] + ShadedVertices::VaryingOffset,
                *v2 = t.vertex[2] + ShadedVertices::VaryingOffset;
    for (int v = 0; v < n; ++v) {
        const float a = v0[v];
        base[v] = F4::splat(a);
        d1[v] = F4::splat(v1[v] - a);
        d2[v] = F4::splat(v2[v] - a);
    }
}

// How each varying of a triangle is interpolated: v0 + w1 (v1 - v0) + w2 (v2 - v0) with
// perspective (Smooth) or screen-space (NoPerspective) weights, or the provoking vertex's value.
// The vertex values are read (prepare) at the first quad that passes the depth test: a
// triangle hidden in this tile, or covering nothing in it, never touches its vertex records.
struct VaryingPlan {
    int count = 0;
    bool ready = false;
    bool allSmooth = true;  ///< every varying Smooth: apply runs without a branch per varying
    const Interpolation* mode = nullptr;  ///< the layout's, per varying
    float base[MaxVaryings], d1[MaxVaryings], d2[MaxVaryings];
    /// The same values in all four lanes, for apply (`lanes`: filled instead of the floats),
    /// so that its products take them from memory without a broadcast each.
    F4 base4[MaxVaryings], d14[MaxVaryings], d24[MaxVaryings];
    bool lanes = false;

    // `forApply`: apply, not value, reads the plan.
    SGL_SIMD_INLINE void prepareOnce(const FragmentContext& ctx, const TriangleSetup& t,
                                     bool forApply) {
        if (ready) return;
        ready = true;
        const VaryingLayout& layout = ctx.layout;
        count = layout.count;
        mode = layout.interpolation.data();
        if (ctx.allSmooth) {  // the loop below without its per-varying choices
            if (forApply) {
                lanes = true;
                smoothLanes(t, count, base4, d14, d24);
                return;
            }
            const float *v0 = t.vertex[0] + ShadedVertices::VaryingOffset,
                        *v1 = t.vertex[1] + ShadedVertices::VaryingOffset,
                        *v2 = t.vertex[2] + ShadedVertices::VaryingOffset;
            for (int v = 0; v < count; ++v) {
                base[v] = v0[v];
                d1[v] = v1[v] - v0[v];
                d2[v] = v2[v] - v0[v];
            }
            return;
        }
        for (int v = 0; v < count; ++v) {
            const int k = ShadedVertices::VaryingOffset + v;
            allSmooth = allSmooth && mode[v] == Interpolation::Smooth;
            if (mode[v] == Interpolation::Flat) {
                base[v] = t.provoking[k];
                d1[v] = d2[v] = 0.0f;
                continue;
            }
            base[v] = t.vertex[0][k];
            d1[v] = t.vertex[1][k] - t.vertex[0][k];
            d2[v] = t.vertex[2][k] - t.vertex[0][k];
        }
    }

    SGL_SIMD_INLINE F4 value(int v, F4 p1, F4 p2, F4 s1, F4 s2) const {
        F4 r = F4::splat(base[v]);
        if (allSmooth || mode[v] == Interpolation::Smooth)
            r = r + p1 * F4::splat(d1[v]) + p2 * F4::splat(d2[v]);
        else if (mode[v] == Interpolation::NoPerspective)
            r = r + s1 * F4::splat(d1[v]) + s2 * F4::splat(d2[v]);
        return r;
    }
    // `smooth`: the plan is known to hold lanes (a context whose varyings are all Smooth).
    SGL_SIMD_INLINE void apply(F4 p1, F4 p2, F4 s1, F4 s2, FragmentQuad& quad,
                               bool smooth) const {
        if (smooth || lanes) {  // value()'s Smooth expression
            for (int v = 0; v < count; ++v)
                (base4[v] + p1 * d14[v] + p2 * d24[v]).store(quad.varyings[v]);
            return;
        }
        if (allSmooth) {
            for (int v = 0; v < count; ++v)
                (F4::splat(base[v]) + p1 * F4::splat(d1[v]) + p2 * F4::splat(d2[v]))
                    .store(quad.varyings[v]);
            return;
        }
        for (int v = 0; v < count; ++v) value(v, p1, p2, s1, s2).store(quad.varyings[v]);
    }
};

// What a build of the kernel body knows before it runs. The general build (Known = false)
// reads every choice from the context; the others are the common state of a depth-tested draw
// (the test and depth writes on, the fast path below, depth func and format fixed), so that
// the compiler drops the branches and switches of the other cases from the per-quad code.
// Each gives the pixels of the general build: they differ only in what is a constant.
// Direct (known only if Known): 0, a program with fragment(); 1, a DirectColor of constants
// only (no varying is read, so no interpolation weights either); 2, a DirectColor that copies
// varyings; 3 or 4, one whose red, green, blue (and alpha) are varyings 0 .. Direct - 1, all
// Smooth (a Gouraud colour: GouraudLambertProgram, lit fixed function, glColor arrays), whose
// vertex values are held in registers with no branch per channel; 5, a program with
// fragment() whose varyings are all Smooth and which reads no gl_FragCoord; 6, such a program
// whose fragments are independent lanes (Program::shadesLanes: BlinnPhongProgram), shaded
// deferred (finishTileVisit in tile_rasterizer.h).
template <bool Known, CompareFunc Func = CompareFunc::Less, DepthFormat Fmt = DepthFormat::D24S8,
          int Direct = 0>
struct KernelCase {
    static constexpr bool known = Known;
    static constexpr CompareFunc func = Func;
    static constexpr DepthFormat fmt = Fmt;
    static constexpr bool direct = Direct >= 1 && Direct <= 4;
    static constexpr bool directConstant = Direct == 1;
    static constexpr int smoothChannels = Direct == 3 || Direct == 4 ? Direct : 0;
    /// A program with fragment() whose varyings (one or more) are all Smooth and which reads
    /// no gl_FragCoord.
    static constexpr bool smoothProgram = Direct == 5 || Direct == 6;
    /// Fragments that pass the depth test write their depth and their varyings (the tile's
    /// deferred storage); finishTileVisit shades what each pixel keeps.
    static constexpr bool deferred = Direct == 6;
};

template <class K>
SGL_SIMD_INLINE int rasterizeTriangleCase(const FragmentContext& ctx, const TriangleSetup& t,
                                          const PixelRect& rect, KernelScratch& scratch) {
    const PixelRect r = intersect(t.bounds, rect);
    if (r.empty()) return 0;
    Framebuffer& fb = *ctx.framebuffer;
    const DepthFormat fmt = K::known ? K::fmt : fb.depthFormat();
    uint32_t* const depthBuf = fmt != DepthFormat::None ? fb.depthKeys() : nullptr;
    const size_t fbw = size_t(fb.width());
    const CompareFunc depthFunc = K::known ? K::func : ctx.state->depthFunc;
    const bool pretest = K::known || (ctx.depthTest && !ctx.writesDepth);
    const bool depthWrite = K::known || ctx.depthWrite;
    // The fragment operations done here rather than in processQuad: replace colour and depth,
    // no blending, all channels written, depth from the rasterizer.
    const bool fast = K::known || (!ctx.blend && ctx.colorWriteAll && !ctx.writesDepth);
    // A program that is a DirectColor (shader.h) is evaluated here, without fragment().
    const bool direct = K::known ? K::direct : fast && ctx.direct;
    const DirectColor& dc = ctx.directColor;
    // Loop-invariant values in locals: the colour and depth stores below may alias any memory
    // (bytes), so a value read through ctx or rect would be read again after every quad.
    const int rectX0 = rect.x0, rectX1 = rect.x1;
    const U4 directPacked = U4::splat(ctx.directPacked);
    const bool readsFragCoord = !K::smoothProgram && ctx.readsFragCoord;
    const int directCount = K::directConstant ? 0 : dc.count;

    // The depth part of writeQuad (below).
    auto writeDepth = [&](bool block, uint32_t mask, U4 keys, U4 stored, bool haveStored, int qx,
                          size_t row0, size_t row1) SGL_SIMD_INLINE_LAMBDA {
        if (!depthWrite) return;
        if (block) [[likely]] {
            const auto lanes = (U4::splat(mask) & U4::of(1, 2, 4, 8)) != U4::splat(0);
            uint32_t* const d0 = depthBuf + row0 + size_t(qx);
            uint32_t* const d1 = depthBuf + row1 + size_t(qx);
            if (!haveStored) stored = loadRows(d0, d1);
            storeRows(select<uint32_t>(lanes, keys, stored), d0, d1);
            return;
        }
        uint32_t k[4];
        keys.store(k);
        for (int i = 0; i < 4; ++i)
            if (mask & (1u << i)) depthBuf[(i >> 1 ? row1 : row0) + size_t(qx + (i & 1))] = k[i];
    };
    // Depth and colour writes of the lanes in `mask`. A quad inside `rect` (`block`: the tile
    // this thread owns, within the framebuffer) is read, merged by lane and written back as two
    // 8-byte rows without a branch per lane; lanes outside the mask keep their values, and
    // pixels of the tile outside the scissor are written with what they hold. `stored` is the
    // quad's depth when the depth test loaded it (`haveStored`). Returns the lanes written.
    auto writeQuad = [&](bool block, uint32_t mask, U4 keys, U4 stored, bool haveStored,
                         U4 packed, int qx, int qy, size_t row0, size_t row1, uint8_t* crow0,
                         uint8_t* crow1) SGL_SIMD_INLINE_LAMBDA {
        writeDepth(block, mask, keys, stored, haveStored, qx, row0, row1);
        if (block) [[likely]] {
            const auto lanes = (U4::splat(mask) & U4::of(1, 2, 4, 8)) != U4::splat(0);
            uint8_t* const c0 = crow0 + 4 * size_t(qx);
            uint8_t* const c1 = crow1 + 4 * size_t(qx);
            storeRows(select<uint32_t>(lanes, packed, loadRows(c0, c1)), c0, c1);
            return popcount4(mask);
        }
        uint32_t px[4];
        packed.store(px);
        for (int i = 0; i < 4; ++i)
            if (mask & (1u << i)) std::memcpy(fb.color(qx + (i & 1), qy + (i >> 1)), px + i, 4);
        return popcount4(mask);
    };

    VaryingPlan plan;
    // The weights a quad needs: perspective (persp) and screen-space (linear) for varyings,
    // and q = sum l_k / w_k for those and for gl_FragCoord.w; a DirectColor reads no
    // gl_FragCoord, and one of constants no varying.
    constexpr int smoothChannels = K::smoothChannels;
    const bool persp =
        smoothChannels > 0 || K::smoothProgram || (!K::directConstant && ctx.smoothVaryings);
    const bool linear = smoothChannels == 0 && !K::smoothProgram && !K::directConstant &&
                        ctx.linearVaryings;
    const bool needQ = persp || (!direct && (readsFragCoord || !fast));
    // Quads for fragment() on the fast path are shaded in batches of up to MaxQuadBatch
    // (Program::fragmentQuads): they are of one triangle, so they do not overlap, and writing
    // each after its batch is shaded gives the pixels of shading and writing one at a time.
    // `quads[0]` also serves the processQuad path, one quad at a time. They are the tile
    // visit's (KernelScratch), zeroed at the visit's first quad that needs them (a DirectColor
    // draw never does); at a slot's first use in this call its outputs are zeroed and its
    // facing set, as for a fresh quad. Varyings past the layout's count and gl_FragCoord of a
    // program that does not read it are never written here, so they stay zero.
    // The smooth channels' v0, v1 - v0 and v2 - v0 (VaryingPlan's base, d1 and d2) in lanes,
    // read at the first quad that passes the depth test as VaryingPlan's are.
    F4 colorBase[4], colorD1[4], colorD2[4];
    bool colorReady = false;
    FragmentQuad* const quads = scratch.quads.q;
    int quadsReady = 0;  // quads[0 .. quadsReady) have been set up for this triangle
    struct Pending {
        U4 keys, stored;
        uint32_t mask;
        int qx, qy;
        size_t row0, row1;
        uint8_t *crow0, *crow1;
        bool block;
    } pending[MaxQuadBatch];
    int batched = 0;

    // Deferred shading: the tile's storage, taken at the visit's first deferred triangle.
    KernelScratch::Deferred& deferred = scratch.deferred;
    if constexpr (K::deferred) {
        if (!deferred.active) {
            deferred.active = true;
            deferred.x0 = rect.x0 & ~(TileSize - 1);
            deferred.y0 = rect.y0 & ~(TileSize - 1);
            deferred.varyings = deferredVaryings(ctx.layout.count);
        }
    }

    const D4 invArea2 = D4::splat(t.invArea2);
    const D4 z0 = D4::splat(t.z[0]), dz1 = D4::splat(t.z[1] - t.z[0]),
             dz2 = D4::splat(t.z[2] - t.z[0]), depthOffset = D4::splat(t.depthOffset);
    const D4 w0 = D4::splat(double(t.invW[0])), w1 = D4::splat(double(t.invW[1])),
             w2 = D4::splat(double(t.invW[2]));
    const F4 laneX = F4::of(0.5f, 1.5f, 0.5f, 1.5f), laneY = F4::of(0.5f, 0.5f, 1.5f, 1.5f);

    // Returns the lanes written.
    auto shadeBatch = [&]() SGL_SIMD_INLINE_LAMBDA {
        int n = 0;
        // The program's RGBA8 bytes where it gives them (the same as packUnorm8 of its
        // gl_FragColor), else its colours.
        alignas(16) uint32_t rgba[MaxQuadBatch][4];
        const bool bytes = ctx.program->fragmentQuadsRgba8(quads, batched, rgba);
        for (int b = 0; b < batched; ++b) {
            const Pending& pq = pending[b];
            const uint32_t mask = pq.mask & quads[b].mask;  // a shader may only remove coverage
            if (!mask) continue;
            U4 packed;
            if (bytes) {
                packed = U4::load(rgba[b]);
            } else {
                uint8_t px[16];
                packUnorm8(quads[b].gl_FragColor, px);
                packed = U4::load(reinterpret_cast<const uint32_t*>(px));
            }
            n += writeQuad(pq.block, mask, pq.keys, pq.stored, pretest, packed, pq.qx, pq.qy,
                           pq.row0, pq.row1, pq.crow0, pq.crow1);
        }
        batched = 0;
        return n;
    };

    // What the quads of one quad row (pixel rows qy, qy + 1) share.
    struct QuadRow {
        size_t row0, row1;       // offsets of the two pixel rows in the depth buffer
        uint8_t *crow0, *crow1;  // their colour rows, for quads written as blocks
        bool inRect;             // both rows inside `rect`
    };
    auto quadRow = [&](int qy) SGL_SIMD_INLINE_LAMBDA {
        QuadRow q;
        q.inRect = qy >= rect.y0 && qy + 1 <= rect.y1;
        q.row0 = size_t(qy) * fbw;
        q.row1 = q.row0 + fbw;
        q.crow0 = q.inRect ? fb.colorRow(qy) : nullptr;
        q.crow1 = q.inRect ? fb.colorRow(qy + 1) : nullptr;
        return q;
    };

    // One covered quad at (qx, qy): `mask` its lanes inside the triangle and the rectangle,
    // e0..e2 its edge values (exact integers). Returns the lanes written.
    auto shadeQuad = [&](const QuadRow& row, int qx, int qy, uint32_t mask, D4 e0, D4 e1, D4 e2,
                         bool inBlock) SGL_SIMD_INLINE_LAMBDA {
        // All four pixels in this thread's tile: the quad may be read and written as a
        // block (no pixel is outside the framebuffer or in another thread's tile). `inBlock`:
        // known to be.
        const bool block = inBlock || (row.inRect && qx >= rectX0 && qx + 1 <= rectX1);

        // Screen-space barycentrics and depth, then early depth rejection before the
        // perspective weights, interpolation and shading (the same result: the test sees
        // the same buffer either way). Depth is taken relative to vertex 0, so a plane of
        // constant depth gives that depth exactly (the three weights need not sum to 1).
        const D4 l1 = e1 * invArea2, l2 = e2 * invArea2;
        const D4 depth = clamp01(z0 + l1 * dz1 + l2 * dz2 + depthOffset);
        U4 keys = U4::splat(0), stored = U4::splat(0);
        if (pretest) {
            keys = depthKeys(fmt, depth);
            if (block) [[likely]] {
                stored = loadRows(depthBuf + row.row0 + size_t(qx),
                                  depthBuf + row.row1 + size_t(qx));
            } else {
                uint32_t s[4] = {0, 0, 0, 0};
                for (int i = 0; i < 4; ++i)
                    if (mask & (1u << i))
                        s[i] = depthBuf[(i >> 1 ? row.row1 : row.row0) + size_t(qx + (i & 1))];
                stored = U4::load(s);
            }
            mask &= depthPass(depthFunc, keys, stored);
            // A constant colour costs less to write back unchanged (the lanes' selects keep
            // what the quad holds) than a branch on whether any lane passed, which a closed
            // mesh's hidden back faces make unpredictable (bunny black -4%). So does a Gouraud
            // colour once its vertex values are read (at the triangle's first quad that
            // passes; a triangle hidden in the tile still never reads them): bunny lambert
            // 11.23 -> 10.77 ms a 1080p frame on one thread, the 640x480 sphere 35.5 -> 35.2
            // (5 interleaved runs, 2026-12-25, Zen 5; without the early return at all, the
            // sphere's hidden triangles read their vertices: 35.9).
            if constexpr (K::smoothChannels > 0) {
                if (!colorReady && !mask) return 0;
            } else if (!K::directConstant && !mask) {
                return 0;
            }
        }

        // Perspective-correct weights w_k = l_k / w_clip,k / sum_j l_j / w_clip,j (only
        // those of vertices 1 and 2 are used), gl_FragCoord.w = that sum.
        // (Not needed without smooth varyings or gl_FragCoord: a constant colour.)
        D4 q = D4::splat(0.0);
        if (needQ) q = e0 * invArea2 * w0 + l1 * w1 + l2 * w2;
        if constexpr (smoothChannels > 0) {
            if (!colorReady) {
                colorReady = true;
                smoothLanes(t, smoothChannels, colorBase, colorD1, colorD2);
            }
        } else {
            plan.prepareOnce(ctx, t, /*forApply=*/!direct);
        }
        F4 p1 = F4::splat(0.0f), p2 = p1, s1 = p1, s2 = p1;
        if (persp) {
            p1 = convert<float>(l1 * w1 / q);
            p2 = convert<float>(l2 * w2 / q);
        }
        if constexpr (K::deferred) {
            // The depth now, for the fragments after this one; the varyings (plan.apply's
            // values) into the pixels' deferred storage, lane by lane as the colour would be.
            writeDepth(block, mask, keys, stored, pretest, qx, row.row0, row.row1);
            const auto lanes = (U4::splat(mask) & U4::of(1, 2, 4, 8)) != U4::splat(0);
            // The quad's column and row in the tile (quads start at even coordinates).
            const int x = (qx - deferred.x0) >> 1, y = (qy - deferred.y0) >> 1;
            constexpr int Quads = TileSize / 2;
            float* const g = deferred.varyings + 4 * size_t(y * Quads + x);
            for (int v = 0; v < plan.count; ++v) {
                float* const lanesOf = g + size_t(v) * TileSize * TileSize;
                const F4 value = plan.base4[v] + p1 * plan.d14[v] + p2 * plan.d24[v];
                select<float>(lanes, value, F4::load(lanesOf)).store(lanesOf);
            }
            deferred.written[y][x >> 4] |= uint64_t(mask) << (4 * (x & 15));
            return popcount4(mask);
        }
        if (linear) {
            s1 = convert<float>(l1);
            s2 = convert<float>(l2);
        }
        // The colour of a DirectColor program, computed here; then the same writes as
        // after fragment() below.
        if (direct) {
            U4 packed = directPacked;
            if constexpr (smoothChannels > 0) {
                // VaryingPlan::value's Smooth expression, channel by channel.
                F4 ch[4];
                for (int c = 0; c < 4; ++c)
                    ch[c] = c < smoothChannels ? colorBase[c] + p1 * colorD1[c] + p2 * colorD2[c]
                                               : F4::splat(dc.constant[c]);
                packed = packChannels(ch);
            } else if (directCount > 0) {
                F4 ch[4];
                for (int c = 0; c < 4; ++c)
                    ch[c] = c < directCount ? plan.value(dc.first + c, p1, p2, s1, s2)
                                            : F4::splat(dc.constant[c]);
                packed = packChannels(ch);
            }
            return writeQuad(block, mask, keys, stored, pretest, packed, qx, qy, row.row0,
                             row.row1, row.crow0, row.crow1);
        }
        const int slot = fast ? batched : 0;
        if (slot == quadsReady) {  // the slot's first use in this call
            if (!scratch.ready) {
                for (int k = 0; k < MaxQuadBatch; ++k)
                    quads[k] = FragmentQuad{};  // trivial: starts the lifetime
                scratch.ready = true;
            }
            FragmentQuad& fresh = quads[slot];
            for (int i = 0; i < 4; ++i) fresh.gl_FragColor[i] = vec4(0.0f);
            for (int i = 0; i < 4; ++i) fresh.gl_FragDepth[i] = 0.0f;
            fresh.gl_FrontFacing = t.frontFacing;
            ++quadsReady;
        }
        FragmentQuad& quad = quads[slot];
        plan.apply(p1, p2, s1, s2, quad, K::smoothProgram);
        // gl_FragCoord for programs that read it, and always for processQuad, which
        // presets gl_FragDepth from its z.
        if (readsFragCoord || !fast) {
            const F4 fragX = F4::splat(float(qx)) + laneX, fragY = F4::splat(float(qy)) + laneY;
            const F4 fz = convert<float>(depth), fw = convert<float>(q);
            for (int i = 0; i < 4; ++i)
                quad.gl_FragCoord[i] = vec4(fragX[i], fragY[i], fz[i], fw[i]);
        }
        quad.x = qx;
        quad.y = qy;
        quad.mask = mask;

        if (!fast) {
            double d[4];
            uint32_t k[4];
            for (int i = 0; i < 4; ++i) {
                d[i] = depth[i];
                k[i] = keys[i];
            }
            return processQuad(ctx, quad, d, pretest ? k : nullptr);
        }
        // gl_FragDepth is not preset: the fast path runs only for programs that do not
        // write depth, and an output is never read.
        pending[batched] = {keys,     stored,    mask,      qx,       qy,
                            row.row0, row.row1, row.crow0, row.crow1, block};
        if (++batched == MaxQuadBatch) return shadeBatch();
        return 0;
    };

    const int qx0 = r.x0 & ~1, qy0 = r.y0 & ~1;
    int written = 0;
    // Edge k at the pixel centre of (qx0, qy0), exactly (snapped coordinates below 2^25 and
    // |c| < 2^49: see TriangleSetup).
    int64_t origin[3];
    for (int k = 0; k < 3; ++k)
        origin[k] = t.a[k] * (qx0 * S + Half) + t.b[k] * (qy0 * S + Half) + t.c[k];

    // A small triangle: its pixels in this rectangle lie in the 16x16 pixels at (qx0, qy0),
    // one to four 8x8-pixel blocks (one for about 80% of the kernel calls of the 75K-triangle
    // bunny at 1920x1080, two to four for nearly all the rest, which took the general path
    // below until 2026-12-25: bunny lambert 1080p, 1 thread, -6%, its mispredicted branches
    // -17% in cachegrind's model). The coverage of a whole block is computed at once in
    // 32-bit lanes, then its covered quads are shaded in row order, block after block (quads
    // of one triangle do not overlap, so their order does not change the pixels). The edge
    // values there are E = o + a S dx + b S dy, o a block's origin, with 0 <= dx <= 7 and
    // 0 <= dy <= 8 pixels (the row after the last is stepped to but not used): with
    // |a|, |b| <= 2^13 and |o| <= 2^29 (smallEnough, for every block's origin) every one is
    // below 2^30 in magnitude, so the 32-bit sums are exact and the same integers as the
    // doubles of the general path, which any lane width computes alike.
    // The blocks' quads must all lie in `rect` (r is inside it): rect's edges are quad edges,
    // as a tile's are (64-pixel tiles of a framebuffer of even size, no odd scissor).
    const bool quadAligned = !(rect.x0 & 1) && !(rect.y0 & 1) && (rect.x1 & 1) && (rect.y1 & 1);
    const int lastBlockX = (r.x1 - qx0) >> 3, lastBlockY = (r.y1 - qy0) >> 3;
    int64_t blockOrigin[2][2][3];  // [by][bx][k]
    auto blocksSmall = [&]() SGL_SIMD_INLINE_LAMBDA {
        if (lastBlockX > 1 || lastBlockY > 1 || !quadAligned || !ctx.smallTriangleBlocks)
            return false;
        bool small = true;
        for (int by = 0; by <= lastBlockY; ++by)
            for (int bx = 0; bx <= lastBlockX; ++bx) {
                int64_t (&o)[3] = blockOrigin[by][bx];
                for (int k = 0; k < 3; ++k)
                    o[k] = origin[k] + t.a[k] * (8 * S) * bx + t.b[k] * (8 * S) * by;
                small = small && smallEnough(t, o);
            }
        return small;
    };
    if (blocksSmall()) {
        // Lane i of a vector holds pixel (dx, dy) of two quads side by side: lanes 0..3 the
        // quad at x offset 0, lanes 4..7 the one at 2 (in each, 0 and 1 on the lower row).
        const I8 laneDx = I8::of(0, 1, 0, 1, 2, 3, 2, 3), laneDy = I8::of(0, 0, 1, 1, 0, 0, 1, 1);
        // Quad-major edge values: quad q = 4 * (its row) + (its column) at [4q, 4q + 4).
        // (Named vectors rather than arrays indexed in loops, which GCC keeps in memory.)
        alignas(32) int32_t edge[3][64];
        // Edge k at each lane's pixel relative to the pair's first: a S dx + b S dy.
        const I8 laneE0 = I8::splat(int32_t(t.a[0] * S)) * laneDx +
                          I8::splat(int32_t(t.b[0] * S)) * laneDy,
                 laneE1 = I8::splat(int32_t(t.a[1] * S)) * laneDx +
                          I8::splat(int32_t(t.b[1] * S)) * laneDy,
                 laneE2 = I8::splat(int32_t(t.a[2] * S)) * laneDx +
                          I8::splat(int32_t(t.b[2] * S)) * laneDy;
        // E + bias >= 0  <=>  E > -1 - bias; a quad pair to the right adds 4 a S, a quad row up
        // 2 b S.
        const I8 thr0 = I8::splat(-1 - t.bias[0]), thr1 = I8::splat(-1 - t.bias[1]),
                 thr2 = I8::splat(-1 - t.bias[2]);
        const I8 right0 = I8::splat(int32_t(4 * t.a[0] * S)),
                 right1 = I8::splat(int32_t(4 * t.a[1] * S)),
                 right2 = I8::splat(int32_t(4 * t.a[2] * S));
        const I8 up0 = I8::splat(int32_t(2 * t.b[0] * S)), up1 = I8::splat(int32_t(2 * t.b[1] * S)),
                 up2 = I8::splat(int32_t(2 * t.b[2] * S));
        const ptrdiff_t colorStep = fb.colorRowStep();
        for (int by = 0; by <= lastBlockY; ++by)
            for (int bx = 0; bx <= lastBlockX; ++bx) {
                const int bqx = qx0 + 8 * bx, bqy = qy0 + 8 * by;
                // r in the block's pixel coordinates, 0 .. 7.
                const int x0 = std::max(r.x0 - bqx, 0), x1 = std::min(r.x1 - bqx, 7);
                const int y0 = std::max(r.y0 - bqy, 0), y1 = std::min(r.y1 - bqy, 7);
                const int64_t (&o)[3] = blockOrigin[by][bx];
                I8 row0 = I8::splat(int32_t(o[0])) + laneE0,
                   row1 = I8::splat(int32_t(o[1])) + laneE1,
                   row2 = I8::splat(int32_t(o[2])) + laneE2;
                const int rows = (y1 >> 1) + 1;
                const bool twoPairs = x1 >= 4;
                uint64_t covered = 0;  // bit 4q + i: lane i of quad q
                auto pair = [&](int q, I8 e0, I8 e1, I8 e2) SGL_SIMD_INLINE_LAMBDA {
                    e0.store(&edge[0][4 * q]);
                    e1.store(&edge[1][4 * q]);
                    e2.store(&edge[2][4 * q]);
                    covered |= uint64_t(movemask((e0 > thr0) & (e1 > thr1) & (e2 > thr2)))
                               << (4 * q);
                };
                for (int qr = 0; qr < rows; ++qr) {
                    pair(4 * qr, row0, row1, row2);
                    if (twoPairs) pair(4 * qr + 2, row0 + right0, row1 + right1, row2 + right2);
                    row0 = row0 + up0;
                    row1 = row1 + up1;
                    row2 = row2 + up2;
                }
                // Lanes outside the rectangle (tile, viewport, scissor) are not covered.
                covered &= blockMasks.columns[x0][x1] & blockMasks.rows[y0][y1];
                // The block's first pixel row in the depth and colour buffers.
                const size_t depth0 = size_t(bqy) * fbw;
                uint8_t* const color0 = fb.colorRow(bqy);
                while (covered) {
                    const int bit = __builtin_ctzll(covered) & ~3, q = bit >> 2;
                    const uint32_t mask = uint32_t(covered >> bit) & 0xfu;
                    covered &= ~(uint64_t(0xf) << bit);
                    const int qr = q >> 2;
                    const size_t d = depth0 + size_t(2 * qr) * fbw;
                    uint8_t* const c = color0 + 2 * qr * colorStep;
                    const QuadRow row{d, d + fbw, c, c + colorStep, true};
                    written += shadeQuad(row, bqx + 2 * (q & 3), bqy + 2 * qr, mask,
                                         toDouble(I4::load(&edge[0][bit])),
                                         toDouble(I4::load(&edge[1][bit])),
                                         toDouble(I4::load(&edge[2][bit])), true);
                }
            }
        if (batched) written += shadeBatch();
        return written;
    }

    // Edge k at the four lanes of the quad at (qx, qy): rowE[k] holds them at (qx0, qy), and
    // stepping by a quad adds 2 a S (x) or 2 b S (y) to every lane. The lane values are
    // integers, and so are all their sums and multiples here, so every order of adding them
    // gives the same doubles (see the top of the file).
    D4 thr[3], stepX[3], stepY[3], rowE[3];
    for (int k = 0; k < 3; ++k) {
        const double dx = double(t.a[k] * S), dy = double(t.b[k] * S);
        thr[k] = D4::splat(double(-t.bias[k]));  // E + bias >= 0  <=>  E >= -bias
        stepX[k] = D4::splat(2.0 * dx);
        stepY[k] = D4::splat(2.0 * dy);
        rowE[k] = D4::splat(double(origin[k])) + D4::of(0.0, dx, dy, dx + dy);
    }
    for (int qy = qy0; qy <= r.y1; qy += 2) {
        D4 qe[3] = {rowE[0], rowE[1], rowE[2]};
        for (int k = 0; k < 3; ++k) rowE[k] = rowE[k] + stepY[k];
        // Lanes outside the rectangle (tile, viewport, scissor) are not covered.
        uint32_t rowMask = 0xf;
        if (qy < r.y0) rowMask &= 0b1100;
        if (qy + 1 > r.y1) rowMask &= 0b0011;
        const QuadRow row = quadRow(qy);
        // The row in runs of up to 32 quads: first the coverage of every quad of the run,
        // without a branch per quad (on small triangles such branches are mispredicted about
        // half the time), then the covered quads in order, found by bit scan. A quad's edge
        // values are the run's start plus j steps: integers, so the same doubles as the sums.
        for (int sx = qx0; sx <= r.x1; sx += 64) {
            const int n = std::min(32, ((r.x1 - sx) >> 1) + 1);
            const D4 start[3] = {qe[0], qe[1], qe[2]};
            uint8_t masks[32];
            uint32_t covered = 0;
            for (int j = 0; j < n; ++j) {
                const uint32_t m =
                    movemask((qe[0] >= thr[0]) & (qe[1] >= thr[1]) & (qe[2] >= thr[2])) &
                    rowMask;
                for (int k = 0; k < 3; ++k) qe[k] = qe[k] + stepX[k];
                masks[j] = uint8_t(m);
                covered |= uint32_t(m != 0) << j;
            }
            // Lanes left of r.x0 (only in the first quad of the row) or right of r.x1 (only
            // in the last).
            if (sx < r.x0) {
                masks[0] &= 0b1010;
                if (!masks[0]) covered &= ~1u;
            }
            if (sx + 2 * (n - 1) + 1 > r.x1) {
                masks[n - 1] &= 0b0101;
                if (!masks[n - 1]) covered &= ~(1u << (n - 1));
            }
            while (covered) {
                const int j = __builtin_ctz(covered);
                covered &= covered - 1;
                const D4 dj = D4::splat(double(j));
                written += shadeQuad(row, sx + 2 * j, qy, masks[j], start[0] + dj * stepX[0],
                                     start[1] + dj * stepX[1], start[2] + dj * stepX[2], false);
            }
        }
    }
    if (batched) written += shadeBatch();
    return written;
}

template <class K>
__attribute__((flatten, noinline)) int rasterizeTriangleBuild(const FragmentContext& ctx,
                                                              const TriangleSetup& t,
                                                              const PixelRect& rect,
                                                              KernelScratch& scratch) {
    return rasterizeTriangleCase<K>(ctx, t, rect, scratch);
}

// The case of a depth-tested D24S8 draw with depth function F: Direct as KernelCase's.
template <CompareFunc F>
TriangleKernel commonCase(int direct) {
    constexpr DepthFormat D24 = DepthFormat::D24S8;
    switch (direct) {
        case 1: return rasterizeTriangleBuild<KernelCase<true, F, D24, 1>>;
        case 2: return rasterizeTriangleBuild<KernelCase<true, F, D24, 2>>;
        case 3: return rasterizeTriangleBuild<KernelCase<true, F, D24, 3>>;
        case 4: return rasterizeTriangleBuild<KernelCase<true, F, D24, 4>>;
        case 5: return rasterizeTriangleBuild<KernelCase<true, F, D24, 5>>;
        case 6: return rasterizeTriangleBuild<KernelCase<true, F, D24, 6>>;
        default: return rasterizeTriangleBuild<KernelCase<true, F, D24, 0>>;
    }
}

}  // namespace

TriangleKernel triangleKernel(const FragmentContext& ctx, bool cases) {
    const bool common = cases && ctx.depthTest && ctx.depthWrite && !ctx.writesDepth &&
                        !ctx.blend && ctx.colorWriteAll &&
                        ctx.framebuffer->depthFormat() == DepthFormat::D24S8;
    if (common) {
        const DirectColor& dc = ctx.directColor;
        int direct = !ctx.direct ? 0 : dc.count == 0 ? 1 : 2;
        if (direct == 2 && dc.first == 0 && dc.count >= 3) {
            bool smooth = true;
            for (int v = 0; v < dc.count; ++v)
                smooth = smooth && ctx.layout.interpolation[size_t(v)] == Interpolation::Smooth;
            if (smooth) direct = dc.count;
        }
        if (direct == 0 && ctx.allSmooth && ctx.layout.count > 0 && !ctx.readsFragCoord)
            direct = ctx.shadesLanes ? 6 : 5;
        switch (ctx.state->depthFunc) {
            case CompareFunc::Less: return commonCase<CompareFunc::Less>(direct);
            case CompareFunc::LessEqual: return commonCase<CompareFunc::LessEqual>(direct);
            default: break;
        }
    }
    return rasterizeTriangleBuild<KernelCase<false>>;
}

}  // namespace sgl::SGL_SIMD_NS
