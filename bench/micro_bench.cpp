// SPDX-License-Identifier: MIT
// Per-stage microbenchmarks of the pipeline (issue #5), so that a regression shows where it
// happens. The mesh is the generated geodesic sphere of bench_scene.h split 64 x 64 per face
// (81,920 triangles, 40,962 vertices: no asset needed), in the camera and light.
// How each stage is isolated:
//   Transform  shadeIndexStream (raster/vertex_processor.h) directly: GouraudLambert.
//   Clip       clipTriangle (raster/clipper.h) directly, on the triangles of the sphere that
//              cross the near plane when it is moved to enclose the eye (counter `clipped`).
//   Setup      WindowTransform::apply + setupTriangle (raster/setup.h) directly.
//   Binning    Binner::bin (raster/binner.h) directly, on the set-up triangles' bounds.
//   Raster     rasterizeTriangle (raster/tile_rasterizer.h) directly, tile by tile as the
//              pipeline does, with ConstantColor and the depth test off: coverage, quads and
//              colour writes with the cheapest shader.
//   Shade      BlinnPhongProgram::fragment on prepared quads directly (the shader alone).
//   Clear      Framebuffer::clearColor + clearDepth.
//   Draw*      whole Renderer::draw calls (every stage, the bench's scene) for reference.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench_scene.h"
#include "raster/binner.h"
#include "raster/clipper.h"
#include "raster/fragment_ops.h"
#include "raster/pipeline.h"
#include "raster/setup.h"
#include "raster/tile_rasterizer.h"
#include "raster/vertex_processor.h"
#include "shader/builtin_programs.h"
#include "util/arena.h"

namespace {

/// Stage benchmarks measure one thread (whole-draw benchmarks use the shared pool).
sgl::ThreadPool& singleThread() {
    static sgl::ThreadPool pool(1);
    return pool;
}

using namespace sgl;

mat4 toMat4(const float m[16]) {
    mat4 r;
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) r[c][k] = m[4 * c + k];
    return r;
}

const BenchMesh& sphere() {
    static BenchMesh m = [] {
        BenchMesh mesh{};
        if (!bench_mesh_load("sphere:64", &mesh)) std::abort();
        return mesh;
    }();
    return m;
}

VertexAttribs attribsOf(const BenchMesh& m) {
    VertexAttribs va;
    va.vertexCount = m.vertex_count;
    va.attrib[attrib::Position] = {m.positions, AttribType::Float, 3};
    va.attrib[attrib::Normal] = {m.normals, AttribType::Float, 3};
    return va;
}

Transforms transformsFor(int w, int h, float eyeZ = 0.0f) {
    float p[16], mv[16];
    bench_projection(w, h, p);
    bench_modelview(0, mv);
    if (eyeZ != 0.0f) mv[14] = eyeZ;
    return Transforms::from(toMat4(p), toMat4(mv));
}

template <class P>
void setLight(P& prog) {
    const vec3 albedo(bench_albedo[0], bench_albedo[1], bench_albedo[2]);
    prog.ka = albedo * BENCH_AMBIENT;
    prog.kd = albedo;
    prog.light = {vec3(bench_light_eye[0], bench_light_eye[1], bench_light_eye[2]),
                  BENCH_LIGHT_INTENSITY};
}

/// The front end of one frame, kept for the later stages: shaded vertices and triangles.
struct FrontEnd {
    ShadedVertices shaded;
    std::vector<uint32_t> slots;  ///< 3 per triangle
    std::vector<TriangleSetup> tris;
    PixelRect clip;

    FrontEnd(const Program& prog, int w, int h) : clip{0, 0, w - 1, h - 1} {
        const BenchMesh& m = sphere();
        shadeIndexStream(prog, attribsOf(m), IndexType::UInt32, m.triangles, 0,
                         3 * m.triangle_count, prog.layout().count, slots, shaded, singleThread());
        const WindowTransform wt = WindowTransform::from({0, 0, w, h}, ClipDepth::NegativeOneToOne);
        for (size_t t = 0; t < slots.size(); t += 3) {
            const float* const v[3] = {shaded.at(slots[t]), shaded.at(slots[t + 1]),
                                       shaded.at(slots[t + 2])};
            const WindowVertex wv[3] = {wt.apply(v[0]), wt.apply(v[1]), wt.apply(v[2])};
            const WindowVertex* const wvp[3] = {&wv[0], &wv[1], &wv[2]};
            TriangleSetup s;
            bool ccw;
            if (setupTriangle(wvp, v, v[2], clip, s, ccw)) tris.push_back(s);
        }
    }
};

void BM_Transform(benchmark::State& st) {
    const BenchMesh& m = sphere();
    GouraudLambertProgram prog;
    prog.xf = transformsFor(640, 480);
    setLight(prog);
    const VertexAttribs va = attribsOf(m);
    std::vector<uint32_t> slots;
    ShadedVertices out;
    for (auto _ : st) {
        shadeIndexStream(prog, va, IndexType::UInt32, m.triangles, 0, 3 * m.triangle_count,
                         prog.layout().count, slots, out, singleThread());
        benchmark::DoNotOptimize(out.data.data());
    }
    st.counters["vertices/s"] = benchmark::Counter(double(m.vertex_count) * double(st.iterations()),
                                                   benchmark::Counter::kIsRate);
}

void BM_Clip(benchmark::State& st) {
    // The sphere's centre 0.5 in front of the eye: the near plane cuts it. Only the triangles
    // that need clipping (not trivially accepted or rejected by their outcodes) are timed.
    const int w = 640, h = 480;
    ConstantColorProgram prog;
    prog.xf = transformsFor(w, h, -0.5f);
    const BenchMesh& m = sphere();
    std::vector<uint32_t> slots;
    ShadedVertices shaded;
    shadeIndexStream(prog, attribsOf(m), IndexType::UInt32, m.triangles, 0, 3 * m.triangle_count, 0,
                     slots, shaded, singleThread());
    const ClipPlanes planes = ClipPlanes::forViewport({0, 0, w, h}, ClipDepth::NegativeOneToOne);
    struct Crossing {
        const float* v[3];
        uint32_t outcodes;
    };
    std::vector<Crossing> crossing;
    for (size_t t = 0; t < slots.size(); t += 3) {
        const Crossing c{{shaded.at(slots[t]), shaded.at(slots[t + 1]), shaded.at(slots[t + 2])},
                         0};
        const uint32_t ca = planes.outcode(c.v[0]), cb = planes.outcode(c.v[1]),
                       cc = planes.outcode(c.v[2]);
        if ((ca & cb & cc) == 0 && (ca | cb | cc) != 0)
            crossing.push_back({{c.v[0], c.v[1], c.v[2]}, ca | cb | cc});
    }
    Arena arena;
    for (auto _ : st) {
        arena.reset();
        int vertices = 0;
        for (const Crossing& c : crossing) {
            ClippedPolygon poly;
            clipTriangle(planes, c.v[0], c.v[1], c.v[2], c.outcodes, 0, arena, poly);
            vertices += poly.count;
        }
        benchmark::DoNotOptimize(vertices);
    }
    st.counters["clipped"] = double(crossing.size());
    st.counters["tris/s"] = benchmark::Counter(double(crossing.size()) * double(st.iterations()),
                                               benchmark::Counter::kIsRate);
}

void BM_Setup(benchmark::State& st) {
    const int w = int(st.range(0)), h = int(st.range(1));
    ConstantColorProgram prog;
    prog.xf = transformsFor(w, h);
    FrontEnd fe(prog, w, h);
    const WindowTransform wt = WindowTransform::from({0, 0, w, h}, ClipDepth::NegativeOneToOne);
    std::vector<TriangleSetup> out(fe.slots.size() / 3);
    for (auto _ : st) {
        size_t n = 0;
        for (size_t t = 0; t < fe.slots.size(); t += 3) {
            const float* const v[3] = {fe.shaded.at(fe.slots[t]), fe.shaded.at(fe.slots[t + 1]),
                                       fe.shaded.at(fe.slots[t + 2])};
            const WindowVertex wv[3] = {wt.apply(v[0]), wt.apply(v[1]), wt.apply(v[2])};
            const WindowVertex* const wvp[3] = {&wv[0], &wv[1], &wv[2]};
            bool ccw;
            n += setupTriangle(wvp, v, v[2], fe.clip, out[n], ccw);
        }
        benchmark::DoNotOptimize(n);
    }
    st.counters["tris/s"] = benchmark::Counter(
        double(fe.slots.size() / 3) * double(st.iterations()), benchmark::Counter::kIsRate);
}

/// BM_Setup's triangles through the batch set-up of the current SIMD build, four at a time
/// (the front end's path for unclipped filled triangles; the sphere's are all unclipped).
void BM_SetupBatch(benchmark::State& st) {
    const int w = int(st.range(0)), h = int(st.range(1));
    ConstantColorProgram prog;
    prog.xf = transformsFor(w, h);
    FrontEnd fe(prog, w, h);
    const WindowTransform wt = WindowTransform::from({0, 0, w, h}, ClipDepth::NegativeOneToOne);
    const TriangleBatchSetup batch = selectTriangleBatchSetup();
    std::vector<TriangleSetup> out(fe.slots.size() / 3 + 4);
    for (auto _ : st) {
        size_t n = 0;
        uint64_t culled = 0;
        for (size_t t = 0; t + 12 <= fe.slots.size(); t += 12) {
            WindowVertex wv[4][3];
            TriangleBatch in;
            for (int l = 0; l < 4; ++l) {
                for (int k = 0; k < 3; ++k) {
                    const float* v = fe.shaded.at(fe.slots[t + size_t(3 * l + k)]);
                    wv[l][k] = wt.apply(v);
                    in.w[l][k] = &wv[l][k];
                    in.vertex[l][k] = v;
                }
                in.provoking[l] = in.vertex[l][2];
            }
            n += size_t(batch(in, fe.clip, CullMode::None, FrontFace::CCW, &out[n], culled));
        }
        benchmark::DoNotOptimize(n);
    }
    st.counters["tris/s"] = benchmark::Counter(
        double(fe.slots.size() / 12 * 4) * double(st.iterations()), benchmark::Counter::kIsRate);
}

void BM_Binning(benchmark::State& st) {
    const int w = int(st.range(0)), h = int(st.range(1));
    ConstantColorProgram prog;
    prog.xf = transformsFor(w, h);
    FrontEnd fe(prog, w, h);
    Binner binner;
    binner.resize(w, h);
    for (auto _ : st) {
        for (uint32_t i = 0; i < fe.tris.size(); ++i)
            binner.bin(makeCommand(CommandKind::Triangle, i), fe.tris[i].bounds);
        binner.clear();
    }
    st.counters["tris/s"] = benchmark::Counter(double(fe.tris.size()) * double(st.iterations()),
                                               benchmark::Counter::kIsRate);
}

void BM_Raster(benchmark::State& st) {
    const int w = int(st.range(0)), h = int(st.range(1));
    ConstantColorProgram prog;
    prog.xf = transformsFor(w, h);
    FrontEnd fe(prog, w, h);
    auto fb = Framebuffer::create(w, h, DepthFormat::D24S8);
    PipelineState state;
    state.viewport = {0, 0, w, h};
    const FragmentContext ctx = FragmentContext::make(state, prog, *fb);
    Binner binner;
    binner.resize(w, h);
    for (uint32_t i = 0; i < fe.tris.size(); ++i)
        binner.bin(makeCommand(CommandKind::Triangle, i), fe.tris[i].bounds);
    int64_t fragments = 0;
    for (auto _ : st) {
        for (int ty = 0; ty < binner.tilesY(); ++ty)
            for (int tx = 0; tx < binner.tilesX(); ++tx) {
                const PixelRect rect = binner.tileRect(tx, ty);
                KernelScratch scratch;  // one per tile visit, as the pipeline's tile loop
                for (uint32_t c : binner.tile(tx, ty))
                    fragments += rasterizeTriangle(ctx, fe.tris[commandIndex(c)], rect, scratch);
                finishTileVisit(ctx, scratch);
            }
    }
    st.counters["fragments/s"] = benchmark::Counter(double(fragments), benchmark::Counter::kIsRate);
}

void BM_Shade(benchmark::State& st) {
    BlinnPhongProgram prog;
    setLight(prog);
    prog.ks = vec3(bench_specular[0], bench_specular[1], bench_specular[2]);
    prog.shininess = BENCH_SHININESS;
    // 1024 quads with eye positions and normals spread over a lit hemisphere.
    std::vector<FragmentQuad> quads(1024);
    for (size_t q = 0; q < quads.size(); ++q)
        for (int lane = 0; lane < 4; ++lane) {
            const float u = float(q * 4 + size_t(lane)) / 4096.0f;
            const vec3 n = normalize(vec3(u - 0.5f, 0.5f - u * 0.3f, 0.8f));
            for (int k = 0; k < 3; ++k) {
                quads[q].varyings[k][lane] = n[k] + (k == 2 ? -2.6f : 0.0f);
                quads[q].varyings[3 + k][lane] = n[k];
            }
            quads[q].mask = 15;
        }
    // In batches of MaxQuadBatch, as the rasterizer calls it.
    for (auto _ : st) {
        for (size_t q = 0; q < quads.size(); q += MaxQuadBatch)
            prog.fragmentQuads(&quads[q], MaxQuadBatch);
        benchmark::DoNotOptimize(quads.data());
    }
    st.counters["fragments/s"] = benchmark::Counter(
        4.0 * double(quads.size()) * double(st.iterations()), benchmark::Counter::kIsRate);
}

/// Colour and depth cleared at once on this thread (Framebuffer::clearColor, clearDepth).
void BM_Clear(benchmark::State& st) {
    const int w = int(st.range(0)), h = int(st.range(1));
    auto fb = Framebuffer::create(w, h, DepthFormat::D24S8);
    for (auto _ : st) {
        fb->clearColor(vec4(bench_clear[0], bench_clear[1], bench_clear[2], bench_clear[3]));
        fb->clearDepth(1.0);
        benchmark::DoNotOptimize(fb->color(0, 0));
    }
    st.counters["pixels/s"] =
        benchmark::Counter(double(w) * h * double(st.iterations()), benchmark::Counter::kIsRate);
}

/// The same clears deferred (glClear's path), then applied by Renderer::resolveClears in
/// bands of tiles on one thread: a frame cleared and not drawn into.
void BM_ClearDeferred(benchmark::State& st) {
    const int w = int(st.range(0)), h = int(st.range(1));
    auto fb = Framebuffer::create(w, h, DepthFormat::D24S8);
    Renderer renderer;
    renderer.setThreadPool(&singleThread());
    for (auto _ : st) {
        fb->deferClearColor(vec4(bench_clear[0], bench_clear[1], bench_clear[2], bench_clear[3]));
        fb->deferClearDepth(1.0);
        renderer.resolveClears(*fb);
        benchmark::DoNotOptimize(fb->color(0, 0));
    }
    st.counters["pixels/s"] =
        benchmark::Counter(double(w) * h * double(st.iterations()), benchmark::Counter::kIsRate);
}

/// Whole draws of the bench's scene: 0 black, 1 lambert, 2 phong, 3 wire.
void BM_Draw(benchmark::State& st) {
    const int w = int(st.range(0)), h = int(st.range(1)), mode = int(st.range(2));
    const BenchMesh& m = sphere();
    auto fb = Framebuffer::create(w, h, DepthFormat::D24S8);
    PipelineState state;
    state.viewport = {0, 0, w, h};
    state.depthTest = true;
    const VertexAttribs va = attribsOf(m);
    ConstantColorProgram black;
    GouraudLambertProgram lambert;
    BlinnPhongProgram phong;
    black.xf = lambert.xf = phong.xf = transformsFor(w, h);
    setLight(lambert);
    setLight(phong);
    const Program* progs[4] = {&black, &lambert, &phong, &black};
    DrawCall call;
    call.indexType = IndexType::UInt32;
    call.topology = mode == 3 ? Topology::Lines : Topology::Triangles;
    call.count = mode == 3 ? 2 * m.edge_count : 3 * m.triangle_count;
    call.indices = mode == 3 ? m.edges : m.triangles;
    Renderer renderer;
    for (auto _ : st) {
        fb->clearColor(vec4(0, 0, 0, 1));
        fb->clearDepth(1.0);
        auto r = renderer.draw(*fb, state, *progs[mode], va, call);
        if (!r) st.SkipWithError(r.error().message.c_str());
    }
}

void Sizes(benchmark::internal::Benchmark* b) { b->Args({640, 480})->Args({1920, 1080}); }
void DrawArgs(benchmark::internal::Benchmark* b) {
    for (int mode = 0; mode < 4; ++mode) b->Args({640, 480, mode})->Args({1920, 1080, mode});
}

// Transform, clip and shade do not depend on the size; the name carries 640 for the smoke
// test's filter.
BENCHMARK(BM_Transform)->Name("BM_Transform/640")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Clip)->Name("BM_Clip/640")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Setup)->Apply(Sizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SetupBatch)->Apply(Sizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Binning)->Apply(Sizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Raster)->Apply(Sizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Shade)->Name("BM_Shade/640")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Clear)->Apply(Sizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ClearDeferred)->Apply(Sizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Draw)->Apply(DrawArgs)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
