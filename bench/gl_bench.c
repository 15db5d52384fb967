/* SPDX-License-Identifier: MIT */
/* The GL peer of the issue #5 benchmark: one scene and mode per process, through OSMesa.
 * Built twice: gl_bench_mesa (Mesa's libOSMesa, llvmpipe; BENCH_MESA defined, which adds the
 * GLSL Blinn-Phong of the phong mode) and gl_bench_softgl (libsoftgl, which has no GLSL, so
 * phong is refused there and softgl's phong runs through the C++ API in cpp_bench). */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench_scene.h"

typedef struct {
    const BenchArgs* args;
    const BenchMesh* mesh;
} Frame;

static void set_modelview(int frame) {
    float mv[16];
    bench_modelview(frame, mv);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(mv);
}

/* Fixed-function lighting equal to the C++ GouraudLambert: a positional light in eye space
 * with attenuation 1 / (d^2 / 11) = 11 / d^2, diffuse only, ambient 0.15 * albedo through
 * the light model. */
static void setup_lighting(void) {
    const float pos[4] = {bench_light_eye[0], bench_light_eye[1], bench_light_eye[2], 1.0f};
    const float white[4] = {1, 1, 1, 1}, none[4] = {0, 0, 0, 1};
    const float ambient[4] = {BENCH_AMBIENT, BENCH_AMBIENT, BENCH_AMBIENT, 1};
    const float albedo[4] = {bench_albedo[0], bench_albedo[1], bench_albedo[2], 1};
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();  // the position is given in eye space
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_AMBIENT, none);
    glLightfv(GL_LIGHT0, GL_SPECULAR, none);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 1.0f / BENCH_LIGHT_INTENSITY);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, albedo);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, albedo);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, none);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, none);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
}

#ifdef BENCH_MESA
/* Per-pixel Blinn-Phong, the formula of softgl's BlinnPhongProgram (shader/builtin_programs). */
static const char* const kPhongVs =
    "#version 120\n"
    "varying vec3 pEye;\n"
    "varying vec3 nEye;\n"
    "void main() {\n"
    "  pEye = (gl_ModelViewMatrix * gl_Vertex).xyz;\n"
    "  nEye = gl_NormalMatrix * gl_Normal;\n"
    "  gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;\n"
    "}\n";
static const char* const kPhongFs =
    "#version 120\n"
    "uniform vec3 lightPos;\n"
    "uniform float intensity;\n"
    "uniform vec3 ka, kd, ks;\n"
    "uniform float shininess;\n"
    "varying vec3 pEye;\n"
    "varying vec3 nEye;\n"
    "vec3 safeNormalize(vec3 v) {\n"
    "  float l = length(v);\n"
    "  return l > 0.0 ? v / l : vec3(0.0, 0.0, 1.0);\n"
    "}\n"
    "void main() {\n"
    "  vec3 n = safeNormalize(nEye);\n"
    "  vec3 d = lightPos - pEye;\n"
    "  float r2 = max(dot(d, d), 1e-12);\n"
    "  vec3 l = d / sqrt(r2);\n"
    "  float ndl = dot(n, l);\n"
    "  float diffuse = intensity * max(0.0, ndl) / r2;\n"
    "  vec3 h = safeNormalize(l + safeNormalize(-pEye));\n"
    "  float spec = ndl > 0.0 ? intensity * pow(max(0.0, dot(n, h)), shininess) / r2 : 0.0;\n"
    "  gl_FragColor = vec4(ka + kd * diffuse + ks * spec, 1.0);\n"
    "}\n";

static GLuint compile(GLenum type, const char* src) {
    const GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &src, NULL);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(s, sizeof log, NULL, log);
        fprintf(stderr, "shader: %s\n", log);
        exit(1);
    }
    return s;
}

static void setup_phong(void) {
    const GLuint p = glCreateProgram();
    glAttachShader(p, compile(GL_VERTEX_SHADER, kPhongVs));
    glAttachShader(p, compile(GL_FRAGMENT_SHADER, kPhongFs));
    glLinkProgram(p);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        fprintf(stderr, "shader: link failed\n");
        exit(1);
    }
    glUseProgram(p);
    glUniform3fv(glGetUniformLocation(p, "lightPos"), 1, bench_light_eye);
    glUniform1f(glGetUniformLocation(p, "intensity"), BENCH_LIGHT_INTENSITY);
    const float ka[3] = {BENCH_AMBIENT * bench_albedo[0], BENCH_AMBIENT * bench_albedo[1],
                         BENCH_AMBIENT * bench_albedo[2]};
    glUniform3fv(glGetUniformLocation(p, "ka"), 1, ka);
    glUniform3fv(glGetUniformLocation(p, "kd"), 1, bench_albedo);
    glUniform3fv(glGetUniformLocation(p, "ks"), 1, bench_specular);
    glUniform1f(glGetUniformLocation(p, "shininess"), BENCH_SHININESS);
}
#endif

static void frame(int index, void* user) {
    const Frame* f = user;
    const BenchMesh* m = f->mesh;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    set_modelview(index);
    switch (f->args->mode) {
        case MODE_CLEAR:
            break;
        case MODE_BLACK:
        case MODE_LAMBERT:
        case MODE_PHONG:
            glDrawElements(GL_TRIANGLES, (GLsizei)(3 * m->triangle_count), GL_UNSIGNED_INT,
                           m->triangles);
            break;
        case MODE_WIRE:
            glDrawElements(GL_LINES, (GLsizei)(2 * m->edge_count), GL_UNSIGNED_INT, m->edges);
            break;
        case MODE_IMMEDIATE:
            glBegin(GL_TRIANGLES);
            for (uint32_t i = 0; i < 3 * m->triangle_count; ++i) {
                const uint32_t v = m->triangles[i];
                glNormal3fv(&m->normals[3 * v]);
                glVertex3fv(&m->positions[3 * v]);
            }
            glEnd();
            break;
    }
    glFinish();
}

int main(int argc, char** argv) {
    BenchArgs args;
    if (!bench_parse_args(argc, argv, &args)) return 2;
#ifndef BENCH_MESA
    if (args.mode == MODE_PHONG) {
        fprintf(stderr, "phong: softgl's GL API has no GLSL; use cpp_bench\n");
        return 2;
    }
#endif
    BenchMesh mesh = {0};
    if (args.mode != MODE_CLEAR && !bench_mesh_load(args.mesh, &mesh)) return 1;

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx) {
        fprintf(stderr, "OSMesaCreateContextExt failed\n");
        return 1;
    }
    uint8_t* pixels = calloc((size_t)args.width * (size_t)args.height, 4);
    if (!pixels || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, args.width, args.height)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        return 1;
    }
    glViewport(0, 0, args.width, args.height);
    glClearColor(bench_clear[0], bench_clear[1], bench_clear[2], bench_clear[3]);
    glClearDepth(1.0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    float proj[16];
    bench_projection(args.width, args.height, proj);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(proj);

    if (args.mode != MODE_CLEAR && args.mode != MODE_IMMEDIATE) {
        glEnableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, mesh.positions);
    }
    switch (args.mode) {
        case MODE_BLACK:
            glColor4fv(bench_black);
            break;
        case MODE_WIRE:
            glColor4fv(bench_wire);
            break;
        case MODE_LAMBERT:
        case MODE_IMMEDIATE:
        case MODE_PHONG:
            if (args.mode != MODE_IMMEDIATE) {
                glEnableClientState(GL_NORMAL_ARRAY);
                glNormalPointer(GL_FLOAT, 0, mesh.normals);
            }
#ifdef BENCH_MESA
            if (args.mode == MODE_PHONG) {
                setup_phong();
                break;
            }
#endif
            setup_lighting();
            break;
        default:
            break;
    }

    Frame f = {&args, &mesh};
    const int ok = bench_run(&args, frame, &f, pixels, (const char*)glGetString(GL_VERSION));
    const GLenum err = glGetError();
    OSMesaDestroyContext(ctx);
    free(pixels);
    bench_mesh_free(&mesh);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "GL error 0x%x\n", err);
        return 1;
    }
    return ok ? 0 : 1;
}
