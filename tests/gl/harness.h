/* SPDX-License-Identifier: MIT */
/* The harness of the GL differential suite (gl_diff_test.cpp): each tests/gl/programs/NAME.c
 * defines `config` and draw(); harness.c supplies main(), which renders draw() into an OSMesa
 * buffer and writes the raw RGBA bytes. The same sources are linked once against Mesa
 * (libOSMesa + libGLU) and once against softgl (libsoftgl), so they may use only standard
 * GL 1.x/1.5, GLU and OSMesa calls. */
#ifndef SOFTGL_TESTS_GL_HARNESS_H
#define SOFTGL_TESTS_GL_HARNESS_H

#include <GL/gl.h>
#include <math.h>

/* What a program declares about the context it wants. */
struct program_config {
    int width; /* 16..256; images stay small so the whole suite runs in seconds */
    int height;
    int depth_bits;    /* OSMesaCreateContextExt's depthBits: 0, 16, 24 or 32 */
    int expect_errors; /* nonzero: draw() provokes GL errors on purpose (the harness skips
                          its glGetError() == GL_NO_ERROR check) */
};

extern const struct program_config config;
void draw(void);

/* Helpers for programs (plain GL calls, nothing that a program could not write itself). */

/* glViewport to the whole buffer, then glClearColor(r, g, b, 1) and glClear of colour and,
 * when the context has one, depth. */
void harness_clear(float r, float g, float b);
/* Projection glOrtho(0, width, 0, height, -1, 1) and an identity modelview: one unit per
 * pixel, pixel (i, j) has its centre at (i + 0.5, j + 0.5). */
void harness_pixel_ortho(void);

/* A sphere of radius r at the origin as GL_QUAD_STRIPs, stacks from -z to +z, with unit
 * normals (glNormal3f) at every vertex. Static inline: a program that does not call it does
 * not reference glNormal3f. */
static inline void harness_sphere(float r, int slices, int stacks) {
    for (int j = 0; j < stacks; ++j) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; ++i) {
            const float a = 6.2831853f * (float)i / (float)slices;
            for (int k = 1; k >= 0; --k) {
                const float b = 3.1415927f * ((float)(j + k) / (float)stacks - 0.5f);
                const float nx = cosf(b) * cosf(a), ny = cosf(b) * sinf(a), nz = sinf(b);
                glNormal3f(nx, ny, nz);
                glVertex3f(r * nx, r * ny, r * nz);
            }
        }
        glEnd();
    }
}

/* Projection for lit scenes: glFrustum with near 1, far 20, the aspect of the buffer, and a
 * modelview that moves the scene to z = -6. */
static inline void harness_lit_view(void) {
    const double a = 0.3 * (double)config.width / (double)config.height;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-a, a, -0.3, 0.3, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -6);
}

/* A GL_QUADS rectangle (x0, y0)-(x1, y1) at z = 0 with texture coordinates (s0, t0)-(s1, t1). */
static inline void harness_tex_quad(float x0, float y0, float x1, float y1, float s0, float t0,
                                    float s1, float t1) {
    glBegin(GL_QUADS);
    glTexCoord2f(s0, t0);
    glVertex2f(x0, y0);
    glTexCoord2f(s1, t0);
    glVertex2f(x1, y0);
    glTexCoord2f(s1, t1);
    glVertex2f(x1, y1);
    glTexCoord2f(s0, t1);
    glVertex2f(x0, y1);
    glEnd();
}

/* Fills an RGBA8 n x n image with a pattern that shows orientation and filtering: a 2-texel
 * checker tinted by position, a red first row (t = 0) and a green first column (s = 0). */
static inline void harness_pattern(GLubyte* rgba, int n) {
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            GLubyte* p = rgba + 4 * (y * n + x);
            const int on = ((x / 2) + (y / 2)) % 2;
            p[0] = (GLubyte)(on ? 230 : 30 + 180 * x / n);
            p[1] = (GLubyte)(on ? 220 : 40 + 150 * y / n);
            p[2] = (GLubyte)(on ? 60 : 200);
            p[3] = (GLubyte)(255 - 100 * ((x + y) % 3 == 0));
            if (y == 0) p[0] = 255, p[1] = 0, p[2] = 0;
            if (x == 0) p[0] = 0, p[1] = 255, p[2] = 0;
        }
}

/* The depth-precision scene of depth_precision_{16,24,32}.c: a narrow perspective view
 * (near 0.1, far 1000) over two ground planes that cross at a shallow angle 40 units away (red
 * y = -5, blue y = -5 + 0.0003 (z + 40): below red in front of the crossing, above it behind);
 * with too few depth bits the two fight in a band around the crossing. Above the horizon, a
 * row of yellow quads each 0.05 units in front of a grey wall, at distances 2 to 512. */
static inline void harness_depth_precision_scene(void) {
    harness_clear(0.1f, 0.1f, 0.12f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.03, 0.03, -0.0225, 0.0225, 0.1, 1000.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.2f, 0.1f);
    glVertex3f(-200, -5, -10);
    glVertex3f(200, -5, -10);
    glVertex3f(200, -5, -900);
    glVertex3f(-200, -5, -900);
    glColor3f(0.1f, 0.4f, 0.9f);
    glVertex3f(-200, -5.009f, -10);
    glVertex3f(200, -5.009f, -10);
    glVertex3f(200, -4.742f, -900);
    glVertex3f(-200, -4.742f, -900);
    glEnd();
    for (int i = 0; i < 5; ++i) {
        const float d = 2.0f * (float)(1 << (2 * i)), x = (-0.24f + 0.12f * (float)i) * d;
        const float y = 0.15f * d, s = 0.05f * d;
        glBegin(GL_QUADS);
        glColor3f(0.6f, 0.6f, 0.6f);
        glVertex3f(x - s, y - s, -d);
        glVertex3f(x + s, y - s, -d);
        glVertex3f(x + s, y + s, -d);
        glVertex3f(x - s, y + s, -d);
        glColor3f(1.0f, 0.9f, 0.1f);
        glVertex3f(x - 0.5f * s, y - 0.5f * s, 0.05f - d);
        glVertex3f(x + 0.5f * s, y - 0.5f * s, 0.05f - d);
        glVertex3f(x + 0.5f * s, y + 0.5f * s, 0.05f - d);
        glVertex3f(x - 0.5f * s, y + 0.5f * s, 0.05f - d);
        glEnd();
    }
}

#endif
