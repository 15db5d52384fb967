// SPDX-License-Identifier: MIT
// Small classic OpenGL 1.x programs for the differential test (gl_diff_test.cpp). This one
// source is built twice: gl_program_mesa links Mesa's libOSMesa, gl_program_softgl links
// softgl's library; both export glBegin & co., so they cannot share one binary. Uses only
// <GL/gl.h> and <GL/osmesa.h>.
// Usage: gl_program NAME OUT.rgba  -- renders program NAME into a Width x Height RGBA8 buffer
// (row 0 at the bottom) and writes the raw bytes to OUT.rgba. Exit status 0 on success.
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cstdio>
#include <cstring>
#include <vector>

namespace {

constexpr int Width = 64, Height = 48;

// The lecture's viewing pipeline: a perspective camera looking at RGB coordinate axes.
void axes() {
    glViewport(0, 0, Width, Height);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.4, 0.4, -0.3, 0.3, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.1f, -0.2f, -5.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-40.0f, 0.0f, 1.0f, 0.0f);
    glBegin(GL_LINES);
    glColor3f(1, 0, 0);
    glVertex3f(0, 0, 0);
    glVertex3f(1.5f, 0, 0);
    glColor3f(0, 1, 0);
    glVertex3f(0, 0, 0);
    glVertex3f(0, 1.5f, 0);
    glColor3f(0, 0, 1);
    glVertex3f(0, 0, 0);
    glVertex3f(0, 0, 1.5f);
    glEnd();
}

// A smooth-shaded triangle under glOrtho.
void smoothTriangle() {
    glViewport(0, 0, Width, Height);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(-0.9f, -0.8f);
    glColor3f(0, 1, 0);
    glVertex2f(0.85f, -0.6f);
    glColor3f(0, 0, 1);
    glVertex2f(-0.1f, 0.9f);
    glEnd();
}

// A cube of six flat-coloured GL_QUADS faces, perspective, depth-tested, back faces culled.
void cube() {
    glViewport(0, 0, Width, Height);
    glClearColor(0.2f, 0.2f, 0.3f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.375, 0.375, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(35.0f, 0.0f, 1.0f, 0.0f);
    glPushMatrix();
    glScalef(0.8f, 0.8f, 0.8f);
    static const GLfloat v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                    {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const int faces[6][4] = {{4, 5, 6, 7}, {1, 0, 3, 2}, {5, 1, 2, 6},
                                    {0, 4, 7, 3}, {7, 6, 2, 3}, {0, 1, 5, 4}};
    static const GLubyte colors[6][3] = {{255, 0, 0},   {0, 255, 0},   {0, 0, 255},
                                         {255, 255, 0}, {0, 255, 255}, {255, 0, 255}};
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; ++f) {
        glColor3ubv(colors[f]);
        for (int k = 0; k < 4; ++k) glVertex3fv(v[faces[f][k]]);
    }
    glEnd();
    glPopMatrix();
    // A second, interpenetrating quad to exercise the depth test across draws.
    glBegin(GL_QUADS);
    glColor3f(1, 1, 1);
    glVertex3f(-1.5f, -0.2f, -1.5f);
    glVertex3f(1.5f, -0.2f, -1.5f);
    glVertex3f(1.5f, -0.2f, 1.5f);
    glVertex3f(-1.5f, -0.2f, 1.5f);
    glEnd();
}

// Flat shading: GL_QUAD_STRIP takes each quad's last vertex colour, GL_POLYGON its first.
void flatShading() {
    glViewport(0, 0, Width, Height);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, Width, 0.0, Height, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 4; ++i) {
        glColor3f(float(i) / 4.0f, 0.5f, 1.0f - float(i) / 4.0f);
        glVertex2i(4 + 7 * i, 4);
        glColor3f(0.3f, float(i) / 4.0f, 0.2f);
        glVertex2i(4 + 7 * i, 20);
    }
    glEnd();
    glBegin(GL_POLYGON);
    glColor3f(1, 1, 0);
    glVertex2f(44.5f, 6.25f);
    glColor3f(1, 0, 0);
    glVertex2f(60.0f, 12.0f);
    glColor3f(0, 1, 0);
    glVertex2f(58.0f, 30.0f);
    glColor3f(0, 0, 1);
    glVertex2f(46.0f, 40.0f);
    glColor3f(1, 0, 1);
    glVertex2f(38.0f, 24.0f);
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(0, 1, 1);
    glVertex2f(18, 34);
    glColor3f(1, 0, 0);
    glVertex2f(30, 30);
    glColor3f(0, 1, 0);
    glVertex2f(28, 44);
    glColor3f(0, 0, 1);
    glVertex2f(10, 45);
    glEnd();
}

struct Entry {
    const char* name;
    void (*run)();
};
const Entry programs[] = {
    {"axes", axes},
    {"smooth_triangle", smoothTriangle},
    {"cube", cube},
    {"flat_shading", flatShading},
};

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s NAME OUT.rgba\n", argv[0]);
        return 2;
    }
    const Entry* entry = nullptr;
    for (const Entry& e : programs)
        if (std::strcmp(e.name, argv[1]) == 0) entry = &e;
    if (!entry) {
        std::fprintf(stderr, "unknown program %s\n", argv[1]);
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!ctx) return 1;
    std::vector<unsigned char> pixels(size_t(Width) * Height * 4, 0);
    if (!OSMesaMakeCurrent(ctx, pixels.data(), GL_UNSIGNED_BYTE, Width, Height)) return 1;
    entry->run();
    glFinish();
    const GLenum err = glGetError();
    OSMesaDestroyContext(ctx);
    if (err != GL_NO_ERROR) {
        std::fprintf(stderr, "GL error 0x%x\n", err);
        return 1;
    }
    FILE* f = std::fopen(argv[2], "wb");
    if (!f) return 1;
    const bool ok = std::fwrite(pixels.data(), 1, pixels.size(), f) == pixels.size();
    return std::fclose(f) == 0 && ok ? 0 : 1;
}
