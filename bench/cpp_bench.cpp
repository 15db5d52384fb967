// SPDX-License-Identifier: MIT
// The C++ API peer of the issue #5 benchmark: the scene of bench_scene.h drawn through
// sgl::Renderer with the built-in programs (ConstantColor, GouraudLambert, BlinnPhong), the
// mesh drawn indexed, into a framebuffer that wraps the caller's buffer (so the draw returns
// when the image is there: softgl's glFinish). No immediate mode in this API.
#include <cstdio>
#include <cstring>
#include <vector>

#include "bench_scene.h"
#include "math/mat.h"
#include "raster/pipeline.h"
#include "raster/tile_rasterizer.h"
#include "shader/builtin_programs.h"

namespace {

sgl::mat4 toMat4(const float m[16]) {
    sgl::mat4 r;
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) r[c][k] = m[4 * c + k];
    return r;
}

struct Scene {
    const BenchArgs* args;
    const BenchMesh* mesh;
    sgl::Framebuffer* fb;
    sgl::Renderer renderer;
    sgl::PipelineState state;
    sgl::VertexAttribs attribs;
    sgl::mat4 clipFromEye;
    sgl::ConstantColorProgram constant;
    sgl::GouraudLambertProgram lambert;
    sgl::BlinnPhongProgram phong;
    bool failed = false;
};

void frame(int index, void* user) {
    Scene& s = *static_cast<Scene*>(user);
    // Fast clears: applied by the draw's tiles, or (clear mode) by resolveColorClears, the
    // frame's glFinish (the GL peer's glFinish does the same: the image is complete, and the
    // depth clear stays deferred where no draw touched the buffer).
    s.fb->deferClearColor(
        sgl::vec4(bench_clear[0], bench_clear[1], bench_clear[2], bench_clear[3]));
    s.fb->deferClearDepth(1.0);
    if (s.args->mode == MODE_CLEAR) {
        s.renderer.resolveColorClears(*s.fb);
        return;
    }
    float mv[16];
    bench_modelview(index, mv);
    const sgl::Transforms xf = sgl::Transforms::from(s.clipFromEye, toMat4(mv));
    sgl::DrawCall call;
    call.indexType = sgl::IndexType::UInt32;
    call.topology = sgl::Topology::Triangles;
    call.count = 3 * s.mesh->triangle_count;
    call.indices = s.mesh->triangles;
    const sgl::Program* program = &s.constant;
    switch (s.args->mode) {
        case MODE_LAMBERT:
            s.lambert.xf = xf;
            program = &s.lambert;
            break;
        case MODE_PHONG:
            s.phong.xf = xf;
            program = &s.phong;
            break;
        case MODE_WIRE:
            call.topology = sgl::Topology::Lines;
            call.count = 2 * s.mesh->edge_count;
            call.indices = s.mesh->edges;
            [[fallthrough]];
        default:
            s.constant.xf = xf;
            break;
    }
    auto r = s.renderer.draw(*s.fb, s.state, *program, s.attribs, call);
    if (!r) {
        std::fprintf(stderr, "draw failed: %s\n", r.error().message.c_str());
        s.failed = true;
    }
}

}  // namespace

int main(int argc, char** argv) {
    BenchArgs args;
    if (!bench_parse_args(argc, argv, &args)) return 2;
    if (args.mode == MODE_IMMEDIATE) {
        std::fprintf(stderr, "immediate: the C++ API has no immediate mode; use gl_bench\n");
        return 2;
    }
    BenchMesh mesh{};
    if (args.mode != MODE_CLEAR && !bench_mesh_load(args.mesh, &mesh)) return 1;

    std::vector<uint8_t> pixels(size_t(args.width) * size_t(args.height) * 4);
    auto fb = sgl::Framebuffer::wrap(pixels.data(), args.width, args.height, args.width * 4,
                                     /*yUp=*/true, sgl::DepthFormat::D24S8);
    if (!fb) {
        std::fprintf(stderr, "framebuffer: %s\n", fb.error().message.c_str());
        return 1;
    }
    Scene s;
    s.args = &args;
    s.mesh = &mesh;
    s.fb = &*fb;
    s.state.viewport = {0, 0, args.width, args.height};
    s.state.depthTest = true;
    s.state.depthFunc = sgl::CompareFunc::Less;
    s.state.cull = sgl::CullMode::None;
    float proj[16];
    bench_projection(args.width, args.height, proj);
    s.clipFromEye = toMat4(proj);

    s.attribs.vertexCount = mesh.vertex_count;
    s.attribs.attrib[sgl::attrib::Position] = {mesh.positions, sgl::AttribType::Float, 3};
    s.attribs.attrib[sgl::attrib::Normal] = {mesh.normals, sgl::AttribType::Float, 3};

    const sgl::vec3 albedo(bench_albedo[0], bench_albedo[1], bench_albedo[2]);
    const sgl::PointLight light{
        sgl::vec3(bench_light_eye[0], bench_light_eye[1], bench_light_eye[2]),
        BENCH_LIGHT_INTENSITY};
    const bool wire = args.mode == MODE_WIRE;
    const float* c = wire ? bench_wire : bench_black;
    s.constant.color = sgl::vec4(c[0], c[1], c[2], c[3]);
    s.lambert.ka = albedo * BENCH_AMBIENT;
    s.lambert.kd = albedo;
    s.lambert.light = light;
    s.phong.ka = albedo * BENCH_AMBIENT;
    s.phong.kd = albedo;
    s.phong.ks = sgl::vec3(bench_specular[0], bench_specular[1], bench_specular[2]);
    s.phong.shininess = BENCH_SHININESS;
    s.phong.light = light;

    char info[96];
    std::snprintf(info, sizeof info, "softgl-cpp threads=%d simd=%s",
                  sgl::ThreadPool::defaultThreads(), sgl::simdTargetName(sgl::simdTarget()));
    const int ok = bench_run(&args, frame, &s, pixels.data(), info);
    bench_mesh_free(&mesh);
    return ok && !s.failed ? 0 : 1;
}
