// SPDX-License-Identifier: MIT
#include "raster/pipeline.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>

#include "raster/clipper.h"
#include "raster/fragment_ops.h"
#include "raster/limits.h"
#include "raster/tile_rasterizer.h"
#include "util/prefetch.h"
#include "util/string_printf.h"

namespace sgl {

namespace {

/// How far ahead of its setup a primitive's vertex records are requested (a few hundred
/// nanoseconds of setup work: about one miss to memory).
constexpr size_t PostAhead = 8;
/// Assembled primitives per front-end work item: 8 per batch, enough to balance 2-8 threads
/// (against 1K: -0.5% of the bunny's instructions and -0.9% of the sphere's, from fewer
/// chunk bins for every tile to look through).
constexpr size_t ChunkPrimitives = 1 << 12;
/// How far ahead of the next write a chunk's set-up triangles (and the shaded slots' post
/// records) are requested for writing, in records.
constexpr size_t WriteAhead = 16;

/// Twice the signed area of triangle (a, b, c) in window coordinates (y up: CCW positive).
double signedArea2(const WindowVertex& a, const WindowVertex& b, const WindowVertex& c) {
    double area = 0.0;
    area += a.x * b.y - b.x * a.y;
    area += b.x * c.y - c.x * b.y;
    area += c.x * a.y - a.x * c.y;
    return area;
}

/// Facing from a polygon's signed area (GL 4.6 §14.6.1 (14.8)) into `front`; false, counted
/// as culled, when the polygon has no area or its face is culled.
bool facingKept(double area, const PipelineState& st, DrawStats& stats, bool& front) {
    if (area == 0.0) {
        ++stats.culled;
        return false;
    }
    front = (st.frontFace == FrontFace::CCW) == (area > 0.0);
    if (st.cull == CullMode::FrontAndBack || (st.cull == CullMode::Front && front) ||
        (st.cull == CullMode::Back && !front)) {
        ++stats.culled;
        return false;
    }
    return true;
}

}  // namespace

/// No depth bound known for a tile (a real bound is a key; keys are below 2^32 - 1, the
/// largest D32F key for depth 1 being 0x3f800000).
constexpr uint32_t NoDepthBound = UINT32_MAX;

struct Renderer::Batch {
    const PipelineState* state;
    FragmentContext frag;
    /// Coarse depth rejection: a triangle whose nearest possible depth key fails the LESS or
    /// LEQUAL test against every key its tile holds is skipped in that tile.
    bool depthReject;
    ClipPlanes planes;
    WindowTransform window;
    PixelRect clip;
    int varyings;
    bool deferAll;  ///< painter's mode: keep everything until the end of the draw
    float lineWidth;
    /// The batch set-up for four unclipped triangles at once, when every triangle of the draw
    /// that is unclipped and kept is drawn filled without offset (emitUnclippedFill's case).
    TriangleBatchSetup setupBatch;
};

Result<DrawStats> Renderer::draw(Framebuffer& fb, const PipelineState& state,
                                 const Program& program, const VertexAttribs& attribs,
                                 const DrawCall& call) {
    Result<DrawStats> r = drawPrimitives(fb, state, program, attribs, call);
    // A draw that rasterized applied the colour clear with its first batch's tiles; one that
    // returned before (nothing to draw, or an Error) applies it here. The depth clear of
    // tiles it did not rasterize stays deferred (Framebuffer::deferClearDepth).
    resolveColorClears(fb);
    return r;
}

void Renderer::resolveClears(Framebuffer& fb, bool depthToo) {
    if (depthToo ? !fb.clearPending() : !fb.colorClearPending()) return;
    ThreadPool& pool = pool_ ? *pool_ : ThreadPool::shared();
    const uint32_t bands = uint32_t((fb.height() + TileSize - 1) / TileSize);
    pool.parallelFor(bands, [&](uint32_t i) {
        const int y = int(i) * TileSize;  // whole tile rows: each tile applied by one thread
        const Rect band{0, y, fb.width(), std::min(TileSize, fb.height() - y)};
        if (depthToo)
            fb.applyPendingClears(band);
        else
            fb.applyPendingColorClear(band);
    });
    if (depthToo)
        fb.pendingClearsApplied();
    else
        fb.pendingColorApplied();
}

Result<DrawStats> Renderer::drawPrimitives(Framebuffer& fb, const PipelineState& state,
                                           const Program& program, const VertexAttribs& attribs,
                                           const DrawCall& call) {
    DrawStats stats;
    const VaryingLayout layout = program.layout();
    if (layout.count < 0 || layout.count > MaxVaryings)
        return Error(stringPrintf("program declares %d varyings; at most %d are supported",
                                  layout.count, MaxVaryings));
    if (call.indexType != IndexType::None && !call.indices && call.count > 0)
        return Error("indexed draw without an index array");
    if (call.count == 0) return stats;

    // The clip rectangle: framebuffer, viewport and scissor. Clipping against x/y happens only
    // at the guard band, so the viewport bound is applied here, per pixel, instead. (GL would
    // let wide lines and points whose vertices are inside spill past the viewport; softgl
    // cuts them at it, as llvmpipe's viewport scissoring does.)
    Viewport vp = state.viewport;
    vp.width = std::clamp(vp.width, 0, MaxViewportDim);
    vp.height = std::clamp(vp.height, 0, MaxViewportDim);
    vp.depthNear = std::clamp(vp.depthNear, 0.0f, 1.0f);
    vp.depthFar = std::clamp(vp.depthFar, 0.0f, 1.0f);
    if (vp.width == 0 || vp.height == 0) return stats;
    // x + width - 1 in 64 bits: a viewport or scissor near INT_MAX must not overflow int.
    auto rectOf = [](int x, int y, int width, int height) {
        auto last = [](int o, int n) {
            return int(std::clamp<int64_t>(int64_t(o) + n - 1, std::numeric_limits<int>::min(),
                                           std::numeric_limits<int>::max()));
        };
        return PixelRect{x, y, last(x, width), last(y, height)};
    };
    PixelRect clip{0, 0, fb.width() - 1, fb.height() - 1};
    clip = intersect(clip, rectOf(vp.x, vp.y, vp.width, vp.height));
    if (state.scissorTest)
        clip = intersect(clip, rectOf(state.scissor.x, state.scissor.y, state.scissor.width,
                                      state.scissor.height));
    if (clip.empty()) return stats;

    ThreadPool& pool = pool_ ? *pool_ : ThreadPool::shared();
    // Vertex processing: each element's slot in shaded_, OutOfRangeSlot when out of range.
    uint32_t unwritten = 0;
    Topology topology = call.topology;
    uint64_t missing = 0;  // primitives that use vertices past the arrays (non-indexed)
    if (call.indexType == IndexType::None) {
        // Only vertices inside the arrays are shaded and assembled; the primitives the rest
        // would have formed are dropped and counted, without allocating per missing element
        // (a count of 2^32 - 1 costs nothing). A loop cut short is not closed.
        const uint64_t end = uint64_t(call.first) + call.count;
        const uint32_t valid =
            uint32_t(std::min<uint64_t>(end, attribs.vertexCount) -
                     std::min<uint64_t>(call.first, std::min<uint64_t>(end, attribs.vertexCount)));
        missing = primitiveCount(topology, call.count) - primitiveCount(topology, valid);
        if (valid < call.count && topology == Topology::LineLoop) {
            topology = Topology::LineStrip;
            missing = primitiveCount(Topology::LineLoop, call.count) -
                      primitiveCount(Topology::LineStrip, valid);
        }
        unwritten = shadeVertexRange(program, attribs, call.first, valid, layout.count, shaded_, pool);
        elements_.resize(valid);
        for (uint32_t i = 0; i < valid; ++i) elements_[i] = i;
    } else {
        // One pass over the indices gives each element its slot (OutOfRangeSlot past the
        // arrays); then the unique vertices are shaded in parallel.
        unwritten = shadeIndexStream(program, attribs, call.indexType, call.indices, call.first,
                                     call.count, layout.count, elements_, shaded_, pool);
    }

    // Primitive assembly: invalid slots are mapped to a vertex past the end and dropped below.
    // Independent triangles and lines are formed from the slots as the front end reaches them.
    const bool slotTriangles = topology == Topology::Triangles;
    const bool slotLines = topology == Topology::Lines;
    const bool lastProvoking = state.provokingVertex == ProvokingVertex::Last;
    if (slotTriangles || slotLines)
        primitives_.clear();
    else
        assemblePrimitives(topology, state.provokingVertex, elements_, primitives_);
    auto primitiveAt = [&](size_t i) {
        return slotTriangles ? assembledTriangle(elements_.data(), i, lastProvoking)
               : slotLines   ? assembledLine(elements_.data(), i, lastProvoking)
                             : primitives_[i];
    };
    const size_t primitiveTotal = slotTriangles ? elements_.size() / 3
                                  : slotLines   ? elements_.size() / 2
                                                : primitives_.size();
    stats.primitives = primitiveTotal + missing;
    stats.invalid = missing;

    Batch b;
    b.state = &state;
    b.frag = FragmentContext::make(state, program, fb);
    b.planes = ClipPlanes::forViewport(vp, state.clipDepth);
    b.window = WindowTransform::from(vp, state.clipDepth);
    b.clip = clip;
    b.varyings = layout.count;
    b.deferAll = state.painterSort;
    b.lineWidth = state.lineWidth;
    b.setupBatch = state.polygonModeFront == PolygonMode::Fill &&
                           state.polygonModeBack == PolygonMode::Fill && !state.polygonOffset.fill
                       ? selectTriangleBatchSetup()
                       : nullptr;
    // The fragments' depth is the rasterizer's (no gl_FragDepth) and a failed test has no
    // other effect, so a triangle whose every fragment fails may be skipped.
    b.depthReject =
        b.frag.depthTest && !b.frag.writesDepth &&
        (state.depthFunc == CompareFunc::Less || state.depthFunc == CompareFunc::LessEqual);

    // Clip outcodes and window coordinates once per shaded vertex, not once per primitive
    // that uses it (a mesh vertex is shared by about six triangles); the window coordinates
    // of a vertex inside the clip volume are what emitTriangle would compute for it.
    const uint32_t slots = uint32_t(shaded_.valid.size());
    post_.resize(slots);
    constexpr uint32_t SlotChunk = 4096;
    pool.parallelFor((slots + SlotChunk - 1) / SlotChunk, [&](uint32_t c) {
        const uint32_t end = std::min(slots, (c + 1) * SlotChunk);
        // In locals, so that the stores to the records do not make them be read again.
        PostVertex* const records = post_.data();
        const uint8_t* const valid = shaded_.valid.data();
        const float* const shaded = shaded_.data.data();
        const size_t stride = size_t(shaded_.stride);
        for (uint32_t i = c * SlotChunk; i < end; ++i) {
            // The front end's threads read these records last frame: requested for writing
            // ahead, the store does not wait for their copies to be given up (~250 ns).
            prefetchForWrite(records + i, WriteAhead * sizeof(PostVertex));
            const float* v = shaded + i * stride;
            PostVertex& p = records[i];
            p.code = valid[i] ? b.planes.outcode(v) : PostVertex::InvalidVertex;
            if (p.code == 0) {
                const WindowVertex w = b.window.apply(v);
                p.x = w.x;
                p.y = w.y;
                p.z = w.z;
                p.invW = w.invW;
            }
        }
    });

    const int nv = verticesPerPrimitive(topology);
    // GL edge flags apply to independent triangles, quads and polygons (GL 1.5 §2.6.2).
    const bool vertexEdgeFlags = !shaded_.edge.empty() &&
                                 (topology == Topology::Triangles || topology == Topology::Quads ||
                                  topology == Topology::Polygon);
    // The front end in batches: each batch's primitives are clipped and set up in parallel
    // chunks, each chunk bins its own commands, then the tiles are rasterized replaying the
    // chunks in order. Painter's mode keeps the whole draw in one chunk, sorted.
    const size_t n = primitiveTotal;
    for (size_t begin = 0; begin < n;) {
        const size_t end = b.deferAll ? n : std::min(n, begin + BatchPrimitives);
        const uint32_t count =
            b.deferAll ? 1u : uint32_t((end - begin + ChunkPrimitives - 1) / ChunkPrimitives);
        while (chunks_.size() < count) chunks_.push_back(std::make_unique<Chunk>());
        pool.parallelFor(count, [&](uint32_t c) {
            Chunk& k = *chunks_[c];
            k.triangles.clear();
            k.lines.clear();
            k.points.clear();
            k.order.clear();
            k.arena.reset();
            k.stats = DrawStats{};
            k.binner.resize(fb.width(), fb.height());
            const size_t first = b.deferAll ? begin : begin + size_t(c) * ChunkPrimitives;
            const size_t last = b.deferAll ? end : std::min(end, first + ChunkPrimitives);
            // Requests what primitive i + PostAhead and the record after the next WriteAhead
            // will need: the vertex records of the primitive PostAhead places on (a mesh's
            // indices jump about, and their misses would otherwise stall each primitive's
            // setup), and the set-up record's lines for writing. Those are read by every
            // thread that rasterizes their tiles and written over in the next batch (without
            // PREFETCHW the other core's copies cost each thread about half its front-end
            // speed on two cores).
            auto prefetchFor = [&]<int NV>(size_t i, size_t records) {
                if (i + PostAhead < last) {
                    const AssembledPrimitive ahead = primitiveAt(i + PostAhead);
                    for (int j = 0; j < NV; ++j)
                        if (ahead.v[j] < slots) __builtin_prefetch(&post_[ahead.v[j]]);
                }
                if constexpr (NV == 2) {  // a line's record (setupLine writes it in place)
                    const LineSetup* out = k.lines.data() + k.lines.size();
                    for (size_t o = 0; o < sizeof(LineSetup); o += CacheLine)
                        prefetchForWrite(out, WriteAhead * sizeof(LineSetup) + o);
                } else {
                    const TriangleSetup* out = k.triangles.data() + records;
                    for (size_t o = 0; o < sizeof(TriangleSetup); o += CacheLine)
                        prefetchForWrite(out, WriteAhead * sizeof(TriangleSetup) + o);
                }
            };
            // Triangles i .. i + 3 through the batch set-up when all four are in range and
            // unclipped (vertex outcodes 0), which is emitUnclippedFill's work for each;
            // false, having done nothing, otherwise.
            auto setupFour = [&](size_t i) {
                AssembledPrimitive p[4];
                bool inRange = true;
                for (int j = 0; j < 4; ++j) {
                    p[j] = primitiveAt(i + size_t(j));
                    for (int v = 0; v < 3; ++v) inRange &= p[j].v[v] != OutOfRangeSlot;
                }
                if (!inRange) return false;
                uint32_t codes = 0;
                for (int j = 0; j < 4; ++j)
                    for (int v = 0; v < 3; ++v) codes |= post_[p[j].v[v]].code;
                if (codes) return false;
                for (int j = 0; j < 4; ++j)
                    prefetchFor.template operator()<3>(i + size_t(j),
                                                       k.triangles.size() + size_t(j));
                TriangleBatch in;
                for (int j = 0; j < 4; ++j) {
                    for (int v = 0; v < 3; ++v) {
                        in.w[j][v] = &post_[p[j].v[v]];
                        in.vertex[j][v] = shaded_.at(p[j].v[v]);
                    }
                    in.provoking[j] = shaded_.at(p[j].provoking);
                }
                TriangleSetup* const out = k.triangles.next(4);
                const int kept =
                    b.setupBatch(in, b.clip, state.cull, state.frontFace, out, k.stats.culled);
                for (int j = 0; j < kept; ++j) {
                    k.triangles.push();
                    submit(k, makeCommand(CommandKind::Triangle, uint32_t(k.triangles.size() - 1)),
                           out[j].bounds, b.deferAll);
                }
                return true;
            };
            // The loop compiled per vertex count, so that setupPrimitive has no loop or
            // branch on it.
            auto setupAll = [&]<int NV>() {
                for (size_t i = first; i < last;) {
                    if constexpr (NV == 3) {
                        if (b.setupBatch && i + 4 <= last && setupFour(i)) {
                            i += 4;
                            continue;
                        }
                    }
                    prefetchFor.template operator()<NV>(i, k.triangles.size());
                    setupPrimitive<NV>(primitiveAt(i), vertexEdgeFlags, b, k);
                    ++i;
                }
            };
            switch (nv) {
                case 3:
                    setupAll.template operator()<3>();
                    break;
                case 2:
                    setupAll.template operator()<2>();
                    break;
                default:
                    setupAll.template operator()<1>();
                    break;
            }
            if (b.deferAll) binChunk(k);
        });
        // Depth bounds are kept only for a draw of several batches: the first batch starts
        // from none, and each later one reads what the earlier ones left.
        if (begin == 0 && b.depthReject && end < n) {
            const Binner& bins = chunks_[0]->binner;
            tileDepthBound_.assign(size_t(bins.tilesX()) * size_t(bins.tilesY()), NoDepthBound);
        }
        rasterizeChunks(b, count, stats, b.depthReject && begin > 0, b.depthReject && end < n);
        begin = end;
    }

    if (unwritten > 0)
        return Error(stringPrintf("vertex shader left gl_Position unset for %u "
                                  "vertices; their primitives were dropped",
                                  unwritten));
    return stats;
}

template <int NV>
void Renderer::setupPrimitive(const AssembledPrimitive& p, bool vertexEdgeFlags, Batch& b,
                              Chunk& k) {
    constexpr int nv = NV;
    // Without branches per vertex: every slot in range, then no vertex invalid.
    bool inRange = true;
    for (int i = 0; i < nv; ++i) inRange &= p.v[i] != OutOfRangeSlot;
    uint32_t codes = PostVertex::InvalidVertex;
    if (inRange) {
        codes = 0;
        for (int i = 0; i < nv; ++i) codes |= post_[p.v[i]].code;
    }
    if (codes & PostVertex::InvalidVertex) {
        ++k.stats.invalid;
        return;
    }
    const float* v[3] = {shaded_.at(p.v[0]), nv > 1 ? shaded_.at(p.v[1]) : nullptr,
                         nv > 2 ? shaded_.at(p.v[2]) : nullptr};
    const float* pv = shaded_.at(p.provoking);
    if constexpr (nv == 3) {
        const float* const tri[3] = {v[0], v[1], v[2]};
        uint8_t edges = p.edges;
        if (vertexEdgeFlags)
            for (int i = 0; i < 3; ++i)
                if (!shaded_.edge[p.v[i]]) edges &= uint8_t(~(1u << i));
        const PostVertex* const post[3] = {&post_[p.v[0]], &post_[p.v[1]], &post_[p.v[2]]};
        if (codes == 0 && emitUnclippedFill(tri, post, pv, b, k)) return;
        emitTriangle(tri, post, pv, edges, b, k);
    } else if constexpr (nv == 2) {
        const PostVertex* const post[2] = {&post_[p.v[0]], &post_[p.v[1]]};
        emitLine(v[0], v[1], pv, b.lineWidth, 0.0, true, b, k, post);
    } else {
        emitPoint(v[0], 0.0, true, b, k);
    }
}

bool Renderer::emitUnclippedFill(const float* const (&v)[3], const PostVertex* const (&post)[3],
                                 const float* provoking, Batch& b, Chunk& k) {
    // emitTriangle's steps for this case, with its helpers, without the clipper's
    // polygon (a small frame, no fan loop): -2% of the 1M-triangle sphere's
    // instructions.
    const PipelineState& st = *b.state;
    bool front;
    if (!facingKept(signedArea2(*post[0], *post[1], *post[2]), st, k.stats, front)) return true;
    const PolygonMode mode = front ? st.polygonModeFront : st.polygonModeBack;
    if (mode != PolygonMode::Fill || st.polygonOffset.fill) return false;
    const WindowVertex* const tw[3] = {post[0], post[1], post[2]};
    TriangleSetup& t = k.triangles.next();
    bool triCcw;
    if (!setupTriangleInline(tw, v, provoking, b.clip, t, triCcw, SetupFor::Raster,
                             /*inGuardBand=*/true))
        return true;
    t.frontFacing = front;
    k.triangles.push();
    submit(k, makeCommand(CommandKind::Triangle, uint32_t(k.triangles.size() - 1)), t.bounds,
           b.deferAll);
    return true;
}

void Renderer::emitTriangle(const float* const (&v)[3], const PostVertex* const (&post)[3],
                            const float* provoking, uint8_t edges, Batch& b, Chunk& k) {
    DrawStats& stats = k.stats;
    const PipelineState& st = *b.state;
    // Clip: trivially reject when all three are outside one plane, accept when none is out.
    const uint32_t c0 = post[0]->code, c1 = post[1]->code, c2 = post[2]->code;
    if (c0 & c1 & c2) {
        ++stats.clippedAway;
        return;
    }
    ClippedPolygon poly;
    // The polygon's window vertices: an unclipped triangle's are its vertex records, as they
    // lie; a clipped polygon's are computed into `w`.
    WindowVertex w[MaxClippedVertices];
    const WindowVertex* wp[MaxClippedVertices];
    const bool clipped = (c0 | c1 | c2) != 0;
    if (!clipped) {
        poly.count = 3;
        for (int i = 0; i < 3; ++i) {
            poly.v[i] = v[i];
            wp[i] = post[i];
        }
    } else {
        clipTriangle(b.planes, v[0], v[1], v[2], c0 | c1 | c2, b.varyings, k.arena, poly);
        if (poly.count < 3) {
            ++stats.clippedAway;
            return;
        }
        for (int i = 0; i < poly.count; ++i) {
            w[i] = b.window.apply(poly.v[i]);
            wp[i] = &w[i];
        }
    }

    // Facing from the polygon's signed area in window coordinates (y up: CCW is positive),
    // GL 4.6 §14.6.1 (14.8).
    double area = 0.0;
    if (poly.count == 3) {  // the loop below, unrolled for the common unclipped triangle
        area = signedArea2(*wp[0], *wp[1], *wp[2]);
    } else {
        for (int i = 0; i < poly.count; ++i) {
            const int j = i + 1 < poly.count ? i + 1 : 0;
            area += wp[i]->x * wp[j]->y - wp[j]->x * wp[i]->y;
        }
    }
    bool front;
    if (!facingKept(area, st, stats, front)) return;
    const PolygonMode mode = front ? st.polygonModeFront : st.polygonModeBack;
    const bool offsetOn = (mode == PolygonMode::Fill && st.polygonOffset.fill) ||
                          (mode == PolygonMode::Line && st.polygonOffset.line) ||
                          (mode == PolygonMode::Point && st.polygonOffset.point);

    if (mode == PolygonMode::Fill) {
        // Fan-triangulate the clipped polygon.
        for (int i = 1; i + 1 < poly.count; ++i) {
            const WindowVertex* const tw[3] = {wp[0], wp[i], wp[i + 1]};
            const float* const tv[3] = {poly.v[0], poly.v[i], poly.v[i + 1]};
            TriangleSetup& t = k.triangles.next();
            bool triCcw;
            if (!setupTriangle(tw, tv, provoking, b.clip, t, triCcw, SetupFor::Raster,
                               /*inGuardBand=*/!clipped))
                continue;
            t.frontFacing = front;
            if (offsetOn)
                t.depthOffset = polygonOffset(t, st.polygonOffset, b.frag.framebuffer->depthFormat());
            k.triangles.push();
            submit(k, makeCommand(CommandKind::Triangle, uint32_t(k.triangles.size() - 1)),
                   t.bounds, b.deferAll);
        }
        return;
    }

    // Line and point modes draw the original triangle's boundary edges (`edges`), or the
    // vertices that start them (GL 1.5 §3.5.4); edges made by clipping are not drawn. Both
    // take the polygon's offset and facing.
    if (edges == 0) return;
    double offset = 0.0;
    if (offsetOn) {
        const WindowVertex* const tw[3] = {wp[0], wp[1], wp[2]};
        const float* const tv[3] = {poly.v[0], poly.v[1], poly.v[2]};
        TriangleSetup t;
        bool triCcw;
        // Its edges are drawn even where the triangle covers no pixel centre.
        if (setupTriangle(tw, tv, provoking, b.clip, t, triCcw, SetupFor::Plane))
            offset = polygonOffset(t, st.polygonOffset, b.frag.framebuffer->depthFormat());
    }
    if (mode == PolygonMode::Line) {
        for (int i = 0; i < 3; ++i)
            if (edges & (1u << i))
                emitLine(v[i], v[(i + 1) % 3], provoking, st.lineWidth, offset, front, b, k);
    } else {
        for (int i = 0; i < 3; ++i)
            if (edges & (1u << i)) emitPoint(v[i], offset, front, b, k);
    }
}

void Renderer::emitLine(const float* a, const float* c, const float* provoking, float width,
                        double depthOffset, bool frontFacing, Batch& b, Chunk& k,
                        const PostVertex* const* post) {
    const float* e0 = a;
    const float* e1 = c;
    WindowVertex w[2];
    if (post && (post[0]->code | post[1]->code) == 0) {
        // Both ends inside every plane (the outcodes are clipLine's tests): clipLine would keep
        // the segment whole, and the window coordinates are the ends' records.
        for (int i = 0; i < 2; ++i) w[i] = {post[i]->x, post[i]->y, post[i]->z, post[i]->invW};
    } else {
        // Both outside one plane: clipLine's first test would reject it.
        if ((post && (post[0]->code & post[1]->code)) ||
            !clipLine(b.planes, a, c, b.varyings, k.arena, e0, e1)) {
            ++k.stats.clippedAway;
            return;
        }
        w[0] = b.window.apply(e0);
        w[1] = b.window.apply(e1);
    }
    const float* const ends[2] = {e0, e1};
    LineSetup& l = k.lines.next();
    if (!setupLine(w, ends, provoking, width, b.clip, l)) return;
    l.depthOffset = depthOffset;
    l.frontFacing = frontFacing;
    k.lines.push();
    submit(k, makeCommand(CommandKind::Line, uint32_t(k.lines.size() - 1)), l.bounds, b.deferAll);
}

void Renderer::emitPoint(const float* v, double depthOffset, bool frontFacing, Batch& b,
                         Chunk& k) {
    if (!pointInside(v, b.state->clipDepth)) {
        ++k.stats.clippedAway;
        return;
    }
    const float size =
        b.state->programPointSize ? v[ShadedVertices::PointSizeOffset] : b.state->pointSize;
    if (!(size > 0.0f)) return;  // includes NaN
    PointSetup p;
    if (!setupPoint(b.window.apply(v), v, size, b.clip, p)) return;
    p.depthOffset = depthOffset;
    p.frontFacing = frontFacing;
    k.points.push_back(p);
    submit(k, makeCommand(CommandKind::Point, uint32_t(k.points.size() - 1)), p.bounds, b.deferAll);
}

void Renderer::binChunk(Chunk& k) {
    {
        // Farthest first by mean window depth (the "depth" of a polygon in the painter's
        // algorithm); a stable sort keeps submission order among equal depths.
        auto key = [&](uint32_t c) {
            const uint32_t i = commandIndex(c);
            switch (commandKind(c)) {
                case CommandKind::Triangle: {
                    const TriangleSetup& t = k.triangles[i];
                    return (t.z[0] + t.z[1] + t.z[2]) / 3.0;
                }
                case CommandKind::Line: return (k.lines[i].z[0] + k.lines[i].z[1]) * 0.5;
                case CommandKind::Point: return k.points[i].z;
            }
            return 0.0;
        };
        std::stable_sort(k.order.begin(), k.order.end(),
                         [&](uint32_t x, uint32_t y) { return key(x) > key(y); });
    }
    for (uint32_t c : k.order) {
        const uint32_t i = commandIndex(c);
        switch (commandKind(c)) {
            case CommandKind::Triangle: k.binner.bin(c, k.triangles[i].bounds); break;
            case CommandKind::Line: k.binner.bin(c, k.lines[i].bounds); break;
            case CommandKind::Point: k.binner.bin(c, k.points[i].bounds); break;
        }
    }
}

namespace {

// True when every fragment of `t` fails depth test LESS (LEQUAL when `lessEqual`) against a
// tile whose keys are all at most `bound`. For a covered fragment the kernel's depth
// z0 + l1 (z1 - z0) + l2 (z2 - z0) + offset is a convex combination of the vertex depths plus
// the offset, up to about ten roundings (each at most 2^-52 relative, the weights' included)
// of terms no larger than S = |z0| + |z1| + |z2| + |offset|: within 2^-48 S of the exact
// value. Clamping and depthToKey are monotonic, so no fragment's key is below the key of the
// smallest vertex depth plus offset minus 2^-40 S, 256 times that error (D32F keys included,
// whose steps near 0 are far finer than the fixed-point formats'); one key less still.
bool hiddenBehind(const TriangleSetup& t, uint32_t bound, bool lessEqual, DepthFormat fmt) {
    const double scale =
        std::abs(t.z[0]) + std::abs(t.z[1]) + std::abs(t.z[2]) + std::abs(t.depthOffset);
    if (!std::isfinite(scale)) return false;
    const double margin = scale * 0x1p-40;  // ldexp(scale, -40): both are x 2^-40 rounded once
    const double nearestZ = std::min({t.z[0], t.z[1], t.z[2]}) + t.depthOffset - margin;
    const int64_t nearest = int64_t(depthToKey(fmt, nearestZ)) - 1;
    return lessEqual ? nearest > int64_t(bound) : nearest >= int64_t(bound);
}

// The largest depth key in `r`, or NoDepthBound as soon as a row holds the key of depth 1 (the
// usual clear value, behind which nothing can hide): a tile the mesh does not cover yet is
// given up on at its first such row instead of read whole.
uint32_t depthBound(const Framebuffer& fb, const PixelRect& r) {
    const uint32_t far = depthToKey(fb.depthFormat(), 1.0);
    uint32_t m = 0;
    for (int y = r.y0; y <= r.y1; ++y) {
        const uint32_t* row = fb.depthKeys() + size_t(y) * size_t(fb.width());
        uint32_t rowMax = 0;
        for (int x = r.x0; x <= r.x1; ++x) rowMax = std::max(rowMax, row[x]);
        if (rowMax >= far) return NoDepthBound;
        m = std::max(m, rowMax);
    }
    return m;
}

void prefetchTile(Framebuffer& fb, const PixelRect& r) {
    const bool depth = fb.depthFormat() != DepthFormat::None;
    for (int y = r.y0; y <= r.y1; ++y) {
        const uint8_t* c0 = fb.color(r.x0, y);
        const uint8_t* c1 = fb.color(r.x1, y) + 3;
        for (const uint8_t* p = c0; p <= c1; p += 64) prefetchForWrite(p);
        prefetchForWrite(c1);
        if (depth) {
            const uint32_t* d0 = fb.depthKeys() + size_t(y) * size_t(fb.width()) + size_t(r.x0);
            const uint32_t* d1 = d0 + (r.x1 - r.x0);
            for (const uint32_t* p = d0; p <= d1; p += 16) prefetchForWrite(p);
            prefetchForWrite(d1);
        }
    }
}

}  // namespace

std::vector<uint32_t> tileOrder(int tilesX, int tilesY, int threads) {
    const size_t t = size_t(std::max(threads, 1));
    std::vector<std::vector<uint32_t>> own(t);
    for (int ty = 0; ty < tilesY; ++ty)
        for (int tx = 0; tx < tilesX; ++tx)
            own[size_t(ty) % t].push_back(uint32_t(ty * tilesX + tx));
    const size_t n = size_t(std::max(tilesX, 0)) * size_t(std::max(tilesY, 0));
    std::vector<uint32_t> order(n);
    std::vector<size_t> next(t, 0);
    // Index i to thread i % t's next tile, or to the next thread's with tiles left.
    for (size_t i = 0; i < n; ++i)
        for (size_t k = 0; k < t; ++k) {
            const size_t o = (i + k) % t;
            if (next[o] < own[o].size()) {
                order[i] = own[o][next[o]++];
                break;
            }
        }
    return order;
}

void Renderer::rasterizeChunks(Batch& b, uint32_t n, DrawStats& stats, bool readBounds,
                               bool writeBounds) {
    // Rasterize tile by tile: each tile replays the chunks in order and each chunk's commands
    // in submission order. Tiles never share pixels and the fragment stage only reads shared
    // state, so the tiles run on the pool's threads in any order with the same result as one
    // thread (issue #5); the fragment count is a sum, the same whatever the order.
    const Binner& layout = chunks_[0]->binner;
    const int tilesX = layout.tilesX();
    const uint32_t tiles = uint32_t(tilesX) * uint32_t(layout.tilesY());
    std::atomic<uint64_t> fragments{0}, hiddenInTile{0};
    ThreadPool& pool = pool_ ? *pool_ : ThreadPool::shared();
    Framebuffer& fb = *b.frag.framebuffer;
    const bool clearFirst = fb.clearPending();
    if (tileOrderX_ != tilesX || tileOrderY_ != layout.tilesY() ||
        tileOrderThreads_ != pool.threads()) {
        tileOrder_ = tileOrder(tilesX, layout.tilesY(), pool.threads());
        tileOrderX_ = tilesX;
        tileOrderY_ = layout.tilesY();
        tileOrderThreads_ = pool.threads();
    }
    const uint32_t* const order = tileOrder_.data();
    pool.parallelFor(tiles, [&](uint32_t index) {
        const uint32_t t = order[index];
        const int tx = int(t % uint32_t(tilesX)), ty = int(t / uint32_t(tilesX));
        const PixelRect rect = layout.tileRect(tx, ty);
        bool any = false;
        for (uint32_t ci = 0; ci < n && !any; ++ci) any = !chunks_[ci]->binner.tile(tx, ty).empty();
        // The tile's colour and depth lines are requested at once, so their cache misses
        // overlap instead of stalling the first primitive that touches each (a 64-pixel row of
        // a 1920-pixel buffer is four lines of colour and four of depth, 7.5 KiB apart).
        if (any) prefetchTile(fb, rect);
        // A deferred clear: the tile's pixels are written here, on this thread, and stay in
        // cache for its primitives. The depth of a tile without any stays deferred (the
        // Framebuffer's fast clears); its colour is the caller's image and is written.
        const Rect area{rect.x0, rect.y0, rect.x1 - rect.x0 + 1, rect.y1 - rect.y0 + 1};
        if (clearFirst) {
            if (any)
                fb.applyPendingClears(area);
            else
                fb.applyPendingColorClear(area);
        }
        if (!any) return;
        uint64_t written = 0;
        // Coarse depth rejection (issue #5): the tile's keys were all at most `bound` when its
        // last visit in this draw ended, and only this visit writes them since. On a closed
        // mesh drawn without culling, about half of the triangles lie behind what earlier
        // batches drew.
        const uint32_t bound = readBounds ? tileDepthBound_[t] : NoDepthBound;
        const bool lessEqual = b.state->depthFunc == CompareFunc::LessEqual;
        const DepthFormat fmt = b.frag.framebuffer->depthFormat();
        // The kernel reads a triangle's vertex records for the varyings it interpolates: none
        // for a DirectColor of constants on its fast path (a GL draw with one glColor).
        const bool varyings =
            b.frag.layout.count > 0 && !(b.frag.directFast && b.frag.directColor.count == 0);
        uint64_t hidden = 0;
        KernelScratch scratch;  // this tile visit's fragment quads and deferred fragments
        for (uint32_t ci = 0; ci < n; ++ci) {
            const Chunk& k = *chunks_[ci];
            const std::vector<uint32_t>& cmds = k.binner.tile(tx, ty);
            for (size_t ic = 0; ic < cmds.size(); ++ic) {
                const uint32_t c = cmds[ic];
                const uint32_t i = commandIndex(c);
                // The vertex records of the triangle after next: read at the start of its
                // rasterization (only for their varyings), scattered in memory.
                if (varyings && ic + 2 < cmds.size() &&
                    commandKind(cmds[ic + 2]) == CommandKind::Triangle) {
                    const TriangleSetup& t2 = k.triangles[commandIndex(cmds[ic + 2])];
                    for (const float* v : t2.vertex)
                        __builtin_prefetch(v + ShadedVertices::VaryingOffset);
                }
                // The setup record of the one after that (a triangle's 152 bytes, a line's
                // 128: a wireframe's line records missed the cache at their first read, 9% of
                // rasterizeLine's samples).
                if (ic + 3 < cmds.size()) {
                    const uint32_t c3 = cmds[ic + 3];
                    if (commandKind(c3) == CommandKind::Triangle)
                        prefetchObject(&k.triangles[commandIndex(c3)]);
                    else if (commandKind(c3) == CommandKind::Line)
                        prefetchObject(&k.lines[commandIndex(c3)]);
                }
                switch (commandKind(c)) {
                    case CommandKind::Triangle:
                        if (bound != NoDepthBound &&
                            hiddenBehind(k.triangles[i], bound, lessEqual, fmt)) {
                            ++hidden;
                            break;
                        }
                        written +=
                            uint64_t(rasterizeTriangle(b.frag, k.triangles[i], rect, scratch));
                        break;
                    case CommandKind::Line:
                        finishTileVisit(b.frag, scratch);  // deferred colours first
                        written += uint64_t(rasterizeLine(b.frag, k.lines[i], rect));
                        break;
                    case CommandKind::Point:
                        finishTileVisit(b.frag, scratch);
                        written += uint64_t(rasterizePoint(b.frag, k.points[i], rect));
                        break;
                }
            }
        }
        finishTileVisit(b.frag, scratch);
        // The bound for the next batch, read while the tile is in cache.
        if (writeBounds) tileDepthBound_[t] = depthBound(*b.frag.framebuffer, rect);
        fragments.fetch_add(written, std::memory_order_relaxed);
        if (hidden) hiddenInTile.fetch_add(hidden, std::memory_order_relaxed);
    });
    if (clearFirst) fb.pendingColorApplied();
    stats.fragments += fragments.load();
    stats.hiddenInTile += hiddenInTile.load();
    for (uint32_t ci = 0; ci < n; ++ci) {
        const DrawStats& s = chunks_[ci]->stats;
        stats.invalid += s.invalid;
        stats.culled += s.culled;
        stats.clippedAway += s.clippedAway;
    }
}

}  // namespace sgl
