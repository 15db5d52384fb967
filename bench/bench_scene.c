/* SPDX-License-Identifier: MIT */
#define _POSIX_C_SOURCE 200809L
#include "bench_scene.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

const float bench_light_eye[3] = {1.5f, 2.0f, 0.5f};
const float bench_clear[4] = {0.25f, 0.28f, 0.33f, 1.0f};
const float bench_albedo[3] = {0.85f, 0.72f, 0.55f};
const float bench_specular[3] = {0.5f, 0.5f, 0.5f};
const float bench_wire[4] = {0.95f, 0.9f, 0.8f, 1.0f};
const float bench_black[4] = {0.0f, 0.0f, 0.0f, 1.0f};

static const double kPi = 3.14159265358979323846;

/* ---- OFF reader ------------------------------------------------------------------------ */

/* Next blank-separated token, skipping '#' comments; 0 at the end of the file. */
static int next_token(FILE* f, char* buf, size_t size) {
    int c;
    for (;;) {
        c = fgetc(f);
        if (c == EOF) return 0;
        if (c == '#') {
            while (c != '\n' && c != EOF) c = fgetc(f);
        } else if (c > ' ') {
            break;
        }
    }
    size_t n = 0;
    while (c != EOF && c > ' ' && c != '#') {
        if (n + 1 < size) buf[n++] = (char)c;
        c = fgetc(f);
    }
    if (c != EOF) ungetc(c, f);  // a newline ends a face line (skip_line)
    buf[n] = 0;
    return 1;
}

static int next_long(FILE* f, long* v) {
    char buf[64], *end;
    if (!next_token(f, buf, sizeof buf)) return 0;
    *v = strtol(buf, &end, 10);
    return *end == 0;
}

static int next_float(FILE* f, float* v) {
    char buf[64], *end;
    if (!next_token(f, buf, sizeof buf)) return 0;
    *v = strtof(buf, &end);
    return *end == 0;
}

/* Skips the rest of a line (a face colour). */
static void skip_line(FILE* f) {
    int c;
    while ((c = fgetc(f)) != '\n' && c != EOF) {
    }
}

static int load_off(const char* path, BenchMesh* m) {
    FILE* f = fopen(path, "r");
    if (!f) {
        perror(path);
        return 0;
    }
    char buf[64];
    long nv, nf, ne;
    int ok = next_token(f, buf, sizeof buf) && strcmp(buf, "OFF") == 0 && next_long(f, &nv) &&
             next_long(f, &nf) && next_long(f, &ne) && nv > 0 && nf > 0;
    if (ok) {
        m->vertex_count = (uint32_t)nv;
        m->positions = malloc(sizeof(float) * 3 * (size_t)nv);
        for (long i = 0; ok && i < 3 * nv; ++i) ok = next_float(f, &m->positions[i]);
    }
    size_t cap = (size_t)nf * 3, n = 0;
    m->triangles = ok ? malloc(sizeof(uint32_t) * 3 * cap) : NULL;
    for (long i = 0; ok && i < nf; ++i) {
        long k, c[3];
        ok = next_long(f, &k) && k >= 3 && next_long(f, &c[0]) && next_long(f, &c[1]);
        for (long j = 2; ok && j < k; ++j) {
            ok = next_long(f, &c[2]) && c[0] >= 0 && c[0] < nv && c[1] >= 0 && c[1] < nv &&
                 c[2] >= 0 && c[2] < nv;
            if (!ok) break;
            if (n == cap) {
                cap *= 2;
                m->triangles = realloc(m->triangles, sizeof(uint32_t) * 3 * cap);
            }
            for (int t = 0; t < 3; ++t) m->triangles[3 * n + (size_t)t] = (uint32_t)c[t];
            ++n;
            c[1] = c[2];
        }
        if (ok) skip_line(f);
    }
    fclose(f);
    if (!ok) {
        fprintf(stderr, "%s: not a readable OFF mesh\n", path);
        return 0;
    }
    m->triangle_count = (uint32_t)n;
    return 1;
}

/* ---- geodesic sphere --------------------------------------------------------------------- */

static const double kIcoVertices[12][3] = {
    {-1, 1.618033988749895, 0},  {1, 1.618033988749895, 0},   {-1, -1.618033988749895, 0},
    {1, -1.618033988749895, 0},  {0, -1, 1.618033988749895},  {0, 1, 1.618033988749895},
    {0, -1, -1.618033988749895}, {0, 1, -1.618033988749895},  {1.618033988749895, 0, -1},
    {1.618033988749895, 0, 1},   {-1.618033988749895, 0, -1}, {-1.618033988749895, 0, 1}};
static const int kIcoFaces[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                     {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                     {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                     {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};

typedef struct {
    int n;
    int edge_id[12][12];
    float* positions;
} Sphere;

/* The vertex with integer barycentric weights w (sum n) on the corners c of face f. Shared
 * vertices (on icosahedron edges and corners) get one id from their nonzero weights alone;
 * the position is summed in corner-index order so it never depends on the face. */
static uint32_t sphere_vertex(Sphere* s, int f, const int c[3], const int w[3]) {
    const int n = s->n;
    int nz = 0, k0 = -1, k1 = -1;
    for (int k = 0; k < 3; ++k)
        if (w[k] != 0) {
            if (nz == 0)
                k0 = k;
            else
                k1 = k;
            ++nz;
        }
    uint32_t id;
    if (nz == 1) {
        id = (uint32_t)c[k0];
    } else if (nz == 2) {
        int x = c[k0], y = c[k1], wy = w[k1];
        if (x > y) {
            x = c[k1];
            y = c[k0];
            wy = w[k0];
        }
        id = 12u + (uint32_t)s->edge_id[x][y] * (uint32_t)(n - 1) + (uint32_t)(wy - 1);
    } else {
        const int i = w[1], j = w[2];
        const int offset = (i - 1) * (n - 1) - (i - 1) * i / 2;
        id = 12u + 30u * (uint32_t)(n - 1) + (uint32_t)f * (uint32_t)((n - 1) * (n - 2) / 2) +
             (uint32_t)(offset + j - 1);
    }
    int order[3] = {0, 1, 2};  // corners by index
    for (int a = 0; a < 3; ++a)
        for (int b = a + 1; b < 3; ++b)
            if (c[order[b]] < c[order[a]]) {
                const int t = order[a];
                order[a] = order[b];
                order[b] = t;
            }
    double p[3] = {0, 0, 0};
    for (int a = 0; a < 3; ++a) {
        const int k = order[a];
        for (int d = 0; d < 3; ++d) p[d] += (double)w[k] * kIcoVertices[c[k]][d];
    }
    const double len = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (int d = 0; d < 3; ++d) s->positions[3 * id + (uint32_t)d] = (float)(p[d] / len);
    return id;
}

static int make_sphere(int n, BenchMesh* m) {
    if (n < 1 || n > 1000) {
        fprintf(stderr, "sphere: subdivision %d out of range\n", n);
        return 0;
    }
    Sphere s;
    s.n = n;
    memset(s.edge_id, -1, sizeof s.edge_id);
    int edges = 0;
    for (int f = 0; f < 20; ++f)
        for (int k = 0; k < 3; ++k) {
            int a = kIcoFaces[f][k], b = kIcoFaces[f][(k + 1) % 3];
            if (a > b) {
                const int t = a;
                a = b;
                b = t;
            }
            if (s.edge_id[a][b] < 0) s.edge_id[a][b] = edges++;
        }
    m->vertex_count = (uint32_t)(10 * n * n + 2);
    m->triangle_count = (uint32_t)(20 * n * n);
    m->positions = malloc(sizeof(float) * 3 * m->vertex_count);
    m->triangles = malloc(sizeof(uint32_t) * 3 * m->triangle_count);
    s.positions = m->positions;
    size_t t = 0;
    for (int f = 0; f < 20; ++f) {
        int c[3] = {kIcoFaces[f][0], kIcoFaces[f][1], kIcoFaces[f][2]};
        /* Outward, counter-clockwise: the normal points away from the centre. */
        const double* A = kIcoVertices[c[0]];
        const double* B = kIcoVertices[c[1]];
        const double* C = kIcoVertices[c[2]];
        const double u[3] = {B[0] - A[0], B[1] - A[1], B[2] - A[2]};
        const double v[3] = {C[0] - A[0], C[1] - A[1], C[2] - A[2]};
        const double nx = u[1] * v[2] - u[2] * v[1], ny = u[2] * v[0] - u[0] * v[2],
                     nz = u[0] * v[1] - u[1] * v[0];
        if (nx * A[0] + ny * A[1] + nz * A[2] < 0) {
            const int tmp = c[1];
            c[1] = c[2];
            c[2] = tmp;
        }
        /* Grid point (i, j): weights (n - i - j, i, j) on (c0, c1, c2). */
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n - i; ++j) {
                const int w00[3] = {n - i - j, i, j}, w10[3] = {n - i - j - 1, i + 1, j},
                          w01[3] = {n - i - j - 1, i, j + 1};
                const uint32_t v00 = sphere_vertex(&s, f, c, w00);
                const uint32_t v10 = sphere_vertex(&s, f, c, w10);
                const uint32_t v01 = sphere_vertex(&s, f, c, w01);
                uint32_t* tri = &m->triangles[3 * t++];
                tri[0] = v00, tri[1] = v10, tri[2] = v01;
                if (i + j < n - 1) {
                    const int w11[3] = {n - i - j - 2, i + 1, j + 1};
                    const uint32_t v11 = sphere_vertex(&s, f, c, w11);
                    tri = &m->triangles[3 * t++];
                    tri[0] = v10, tri[1] = v11, tri[2] = v01;
                }
            }
    }
    return t == m->triangle_count;
}

/* ---- fitting, normals, edges ------------------------------------------------------------- */

static void fit_unit_sphere(BenchMesh* m) {
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (uint32_t v = 0; v < m->vertex_count; ++v)
        for (int d = 0; d < 3; ++d) {
            const double x = m->positions[3 * v + (uint32_t)d];
            lo[d] = x < lo[d] ? x : lo[d];
            hi[d] = x > hi[d] ? x : hi[d];
        }
    double c[3], r2 = 0;
    for (int d = 0; d < 3; ++d) c[d] = 0.5 * (lo[d] + hi[d]);
    for (uint32_t v = 0; v < m->vertex_count; ++v) {
        double s = 0;
        for (int d = 0; d < 3; ++d) {
            const double x = m->positions[3 * v + (uint32_t)d] - c[d];
            s += x * x;
        }
        r2 = s > r2 ? s : r2;
    }
    const double inv = r2 > 0 ? 1.0 / sqrt(r2) : 1.0;
    for (uint32_t v = 0; v < m->vertex_count; ++v)
        for (int d = 0; d < 3; ++d) {
            float* x = &m->positions[3 * v + (uint32_t)d];
            *x = (float)((*x - c[d]) * inv);
        }
}

/* Area-weighted vertex normals (the sum of the faces' cross products, normalised). */
static void compute_normals(BenchMesh* m) {
    double* acc = calloc((size_t)m->vertex_count * 3, sizeof(double));
    for (uint32_t t = 0; t < m->triangle_count; ++t) {
        const uint32_t* tri = &m->triangles[3 * t];
        const float* a = &m->positions[3 * tri[0]];
        const float* b = &m->positions[3 * tri[1]];
        const float* c = &m->positions[3 * tri[2]];
        const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                             u[0] * v[1] - u[1] * v[0]};
        for (int k = 0; k < 3; ++k)
            for (int d = 0; d < 3; ++d) acc[3 * tri[k] + (uint32_t)d] += n[d];
    }
    m->normals = malloc(sizeof(float) * 3 * m->vertex_count);
    for (uint32_t v = 0; v < m->vertex_count; ++v) {
        const double* n = &acc[3 * v];
        const double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (int d = 0; d < 3; ++d)
            m->normals[3 * v + (uint32_t)d] =
                len > 0 ? (float)(n[d] / len) : (d == 2 ? 1.0f : 0.0f);
    }
    free(acc);
}

static int compare_u64(const void* a, const void* b) {
    const uint64_t x = *(const uint64_t*)a, y = *(const uint64_t*)b;
    return x < y ? -1 : x > y;
}

static void compute_edges(BenchMesh* m) {
    const size_t n = (size_t)m->triangle_count * 3;
    uint64_t* keys = malloc(sizeof(uint64_t) * n);
    for (size_t i = 0; i < n; ++i) {
        const size_t t = i / 3, k = i % 3;
        uint64_t a = m->triangles[3 * t + k], b = m->triangles[3 * t + (k + 1) % 3];
        if (a > b) {
            const uint64_t tmp = a;
            a = b;
            b = tmp;
        }
        keys[i] = a << 32 | b;
    }
    qsort(keys, n, sizeof(uint64_t), compare_u64);
    size_t unique = 0;
    for (size_t i = 0; i < n; ++i)
        if (i == 0 || keys[i] != keys[i - 1]) keys[unique++] = keys[i];
    m->edge_count = (uint32_t)unique;
    m->edges = malloc(sizeof(uint32_t) * 2 * (unique ? unique : 1));
    for (size_t i = 0; i < unique; ++i) {
        m->edges[2 * i] = (uint32_t)(keys[i] >> 32);
        m->edges[2 * i + 1] = (uint32_t)keys[i];
    }
    free(keys);
}

int bench_mesh_load(const char* spec, BenchMesh* m) {
    memset(m, 0, sizeof *m);
    int ok;
    if (strncmp(spec, "sphere", 6) == 0 && (spec[6] == 0 || spec[6] == ':')) {
        ok = make_sphere(spec[6] == ':' ? atoi(spec + 7) : 224, m);
        if (ok) {
            /* The exact normal of the unit sphere. */
            m->normals = malloc(sizeof(float) * 3 * m->vertex_count);
            memcpy(m->normals, m->positions, sizeof(float) * 3 * m->vertex_count);
        }
    } else {
        ok = load_off(spec, m);
        if (ok) {
            fit_unit_sphere(m);
            compute_normals(m);
        }
    }
    if (!ok) {
        bench_mesh_free(m);
        return 0;
    }
    compute_edges(m);
    return 1;
}

void bench_mesh_free(BenchMesh* m) {
    free(m->positions);
    free(m->normals);
    free(m->triangles);
    free(m->edges);
    memset(m, 0, sizeof *m);
}

/* ---- camera ------------------------------------------------------------------------------ */

void bench_projection(int width, int height, float out[16]) {
    const double f = 1.0 / tan(BENCH_FOVY_DEG * kPi / 360.0);
    const double aspect = (double)width / (double)height, n = BENCH_NEAR, fa = BENCH_FAR;
    memset(out, 0, sizeof(float) * 16);
    out[0] = (float)(f / aspect);
    out[5] = (float)f;
    out[10] = (float)((fa + n) / (n - fa));
    out[11] = -1.0f;
    out[14] = (float)(2.0 * fa * n / (n - fa));
}

void bench_modelview(int frame, float out[16]) {
    const double d = 1.0 / sin(BENCH_FOVY_DEG * kPi / 360.0);
    const double ax = BENCH_TILT_DEG * kPi / 180.0, ay = BENCH_TURN_DEG * frame * kPi / 180.0;
    const double cx = cos(ax), sx = sin(ax), cy = cos(ay), sy = sin(ay);
    /* Rx * Ry, column-major; then the translation. */
    const double m[16] = {cy, sx * sy,  -cx * sy, 0, 0, cx, sx, 0,
                          sy, -sx * cy, cx * cy,  0, 0, 0,  -d, 1};
    for (int i = 0; i < 16; ++i) out[i] = (float)m[i];
}

static const char* const kModeNames[] = {"clear", "black", "lambert", "phong", "immediate", "wire"};

int bench_mode_parse(const char* name) {
    for (int i = 0; i < 6; ++i)
        if (strcmp(name, kModeNames[i]) == 0) return i;
    return -1;
}

const char* bench_mode_name(int mode) { return mode >= 0 && mode < 6 ? kModeNames[mode] : "?"; }

int bench_parse_args(int argc, char** argv, BenchArgs* a) {
    a->mesh = "sphere:8";
    a->mode = MODE_BLACK;
    a->width = 640;
    a->height = 480;
    a->warmup = 2;
    a->frames = 5;
    a->runs = 3;
    a->image = NULL;
    for (int i = 1; i < argc; ++i) {
        const char* key = argv[i];
        const char* val = i + 1 < argc ? argv[i + 1] : NULL;
        if (!val) goto bad;
        ++i;
        if (strcmp(key, "--mesh") == 0) {
            a->mesh = val;
        } else if (strcmp(key, "--mode") == 0) {
            if ((a->mode = bench_mode_parse(val)) < 0) goto bad;
        } else if (strcmp(key, "--size") == 0) {
            if (sscanf(val, "%dx%d", &a->width, &a->height) != 2) goto bad;
        } else if (strcmp(key, "--warmup") == 0) {
            a->warmup = atoi(val);
        } else if (strcmp(key, "--frames") == 0) {
            a->frames = atoi(val);
        } else if (strcmp(key, "--runs") == 0) {
            a->runs = atoi(val);
        } else if (strcmp(key, "--image") == 0) {
            a->image = val;
        } else {
            goto bad;
        }
    }
    if (a->width < 1 || a->height < 1 || a->width > 8192 || a->height > 8192 || a->warmup < 0 ||
        a->frames < 1 || a->runs < 1 || a->runs > 100)
        goto bad;
    return 1;
bad:
    fprintf(stderr,
            "usage: %s --mesh OFF|sphere[:N] --mode clear|black|lambert|phong|immediate|wire "
            "--size WxH --warmup N --frames N --runs N [--image OUT.rgba]\n",
            argv[0]);
    return 0;
}

double bench_now_ms(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

long bench_peak_rss_kb(void) {
    FILE* f = fopen("/proc/self/status", "r");
    if (!f) return -1;
    char line[256];
    long kb = -1;
    while (fgets(line, sizeof line, f))
        if (strncmp(line, "VmHWM:", 6) == 0) kb = strtol(line + 6, NULL, 10);
    fclose(f);
    return kb;
}

static int compare_double(const void* a, const void* b) {
    const double x = *(const double*)a, y = *(const double*)b;
    return x < y ? -1 : x > y;
}

int bench_run(const BenchArgs* a, BenchFrameFn frame_fn, void* user, const uint8_t* rgba,
              const char* info) {
    int frame = 0;
    for (int i = 0; i < a->warmup; ++i) frame_fn(frame++, user);
    double ms[100], sorted[100];
    for (int r = 0; r < a->runs; ++r) {
        const double t0 = bench_now_ms();
        for (int i = 0; i < a->frames; ++i) frame_fn(frame++, user);
        ms[r] = (bench_now_ms() - t0) / a->frames;
    }
    memcpy(sorted, ms, sizeof(double) * (size_t)a->runs);
    qsort(sorted, (size_t)a->runs, sizeof(double), compare_double);
    const double median =
        a->runs % 2 ? sorted[a->runs / 2] : 0.5 * (sorted[a->runs / 2 - 1] + sorted[a->runs / 2]);
    printf("RESULT ms=%.4f runs=", median);
    for (int r = 0; r < a->runs; ++r) printf("%s%.3f", r ? "," : "", ms[r]);
    printf(" rss_kb=%ld info=%s\n", bench_peak_rss_kb(), info ? info : "-");
    fflush(stdout);
    if (a->image) {
        FILE* f = fopen(a->image, "wb");
        const size_t size = (size_t)a->width * (size_t)a->height * 4;
        if (!f || fwrite(rgba, 1, size, f) != size || fclose(f) != 0) {
            perror(a->image);
            return 0;
        }
    }
    return 1;
}
