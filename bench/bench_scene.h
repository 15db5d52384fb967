/* SPDX-License-Identifier: MIT */
/* The benchmark scene of issue #5, shared by every peer so that all of them draw the same
 * numbers: the mesh (an OFF file or the generated geodesic sphere, fitted into the unit
 * sphere, with area-weighted vertex normals and its unique edges), the camera and light,
 * the per-frame matrices, the command line, the clock and peak RSS. Plain C11, so that the
 * GL program (gl_bench.c) and the C++ one (cpp_bench.cpp) compile the same code. */
#ifndef SOFTGL_BENCH_SCENE_H
#define SOFTGL_BENCH_SCENE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The scene's constants (issue #5). */
#define BENCH_FOVY_DEG 45.0
#define BENCH_NEAR 0.1
#define BENCH_FAR 100.0
#define BENCH_TILT_DEG 15.0         /* about x */
#define BENCH_TURN_DEG 0.5          /* about y, per frame */
#define BENCH_LIGHT_INTENSITY 11.0f /* radiance intensity / d^2 */
#define BENCH_AMBIENT 0.15f
#define BENCH_SHININESS 32.0f

extern const float bench_light_eye[3]; /* point light, eye space */
extern const float bench_clear[4];     /* clear colour */
extern const float bench_albedo[3];    /* kd; ka = BENCH_AMBIENT * kd */
extern const float bench_specular[3];  /* ks (phong only) */
extern const float bench_wire[4];      /* colour of the wire mode's lines */
extern const float bench_black[4];     /* colour of the black mode */

typedef struct {
    uint32_t vertex_count, triangle_count, edge_count;
    float* positions;    /* 3 per vertex, fitted: centre at 0, bounding radius 1 */
    float* normals;      /* 3 per vertex, unit */
    uint32_t* triangles; /* 3 per triangle */
    uint32_t* edges;     /* 2 per unique undirected edge, smaller index first, sorted */
} BenchMesh;

/* Reads an OFF file (faces fan-triangulated) or, for "sphere" / "sphere:N", makes the
 * geodesic sphere with each icosahedron face split N x N (default 224: 1,003,520 triangles).
 * Returns 0 and prints why on failure. */
int bench_mesh_load(const char* spec, BenchMesh* mesh);
void bench_mesh_free(BenchMesh* mesh);

/* Column-major 4x4 matrices (OpenGL's layout). */
void bench_projection(int width, int height, float out[16]);
/* Eye from object at frame `frame`: T(0, 0, -d) Rx(15 deg) Ry(0.5 deg * frame), with d such
 * that the unit bounding sphere touches the top and bottom planes of the frustum. */
void bench_modelview(int frame, float out[16]);

typedef enum {
    MODE_CLEAR,
    MODE_BLACK,
    MODE_LAMBERT,
    MODE_PHONG,
    MODE_IMMEDIATE,
    MODE_WIRE
} BenchMode;
/* "clear", "black", ...; -1 when unknown. */
int bench_mode_parse(const char* name);
const char* bench_mode_name(int mode);

/* Command line of every peer:
 *   --mesh SPEC --mode MODE --size WxH --warmup N --frames N --runs N [--image OUT.rgba]
 * (clear ignores --mesh). */
typedef struct {
    const char* mesh;
    int mode;
    int width, height;
    int warmup, frames, runs;
    const char* image;
} BenchArgs;
int bench_parse_args(int argc, char** argv, BenchArgs* args);

double bench_now_ms(void);
/* Peak resident set size of this process in KiB (VmHWM). */
long bench_peak_rss_kb(void);

/* Runs the benchmark loop: warmup frames, then `runs` times `frames` frames, each a call of
 * frame_fn(frame index, user), timing each run. Prints the result line the driver reads:
 *   RESULT ms=<median ms per frame> runs=<ms,ms,...> rss_kb=<peak> info=<info>
 * and writes the last frame (rgba, row 0 at the bottom) to args->image when set. */
typedef void (*BenchFrameFn)(int frame, void* user);
int bench_run(const BenchArgs* args, BenchFrameFn frame_fn, void* user, const uint8_t* rgba,
              const char* info);

#ifdef __cplusplus
}
#endif

#endif
