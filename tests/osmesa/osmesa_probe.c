/* SPDX-License-Identifier: MIT */
/* The OSMesa API as a Mesa program uses it, built twice (against Mesa's libOSMesa and against
 * libsoftgl) and run by the test osmesa_probe_matches_mesa, which wants identical output:
 * OSMesaGetIntegerv, OSMESA_ROW_LENGTH / OSMESA_Y_UP addressing, OSMesaGetDepthBuffer's
 * values and row order for 16 and 24 bits, OSMesaGetColorBuffer, the depth buffer kept when a
 * context is made current on another buffer of the same size. Only what softgl implements as
 * Mesa does is printed (docs/GL.md lists the differences). Buffers are read after glFinish,
 * when Mesa has copied its image into them. */
#include <GL/osmesa.h>
#include <stdio.h>
#include <string.h>

enum { W = 4, H = 4, ROW = 6 };

/* Bottom half red at window z 0.25, top half blue at 0.75, pixel (1, 0) white, pixel (0, H-1)
 * yellow (scissored clears), over a green clear. */
static void draw_halves(void) {
    glClearColor(0, 1, 0, 1);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0);
    glVertex3f(-1, -1, -0.5f), glVertex3f(1, -1, -0.5f), glVertex3f(1, 0, -0.5f);
    glVertex3f(-1, 0, -0.5f);
    glColor3f(0, 0, 1);
    glVertex3f(-1, 0, 0.5f), glVertex3f(1, 0, 0.5f), glVertex3f(1, 1, 0.5f);
    glVertex3f(-1, 1, 0.5f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_SCISSOR_TEST);
    glScissor(1, 0, 1, 1);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(0, H - 1, 1, 1);
    glClearColor(1, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
}

static void print_rows(const unsigned char* buf, int rows, int row_pixels) {
    for (int r = 0; r < rows; ++r) {
        printf("  row %d:", r);
        for (int i = 0; i < row_pixels * 4; ++i)
            printf("%s%02x", i % 4 ? "" : " ", buf[r * row_pixels * 4 + i]);
        printf("\n");
    }
}

static void print_depth(OSMesaContext c) {
    GLint w = -1, h = -1, bpv = -1;
    void* p = NULL;
    const GLboolean ok = OSMesaGetDepthBuffer(c, &w, &h, &bpv, &p);
    printf("  depth buffer: ok %d %dx%d, %d bytes per value:", ok, w, h, bpv);
    for (int i = 0; ok && i < w * h; ++i)
        printf(" %u", bpv == 2 ? ((const unsigned short*)p)[i] : ((const unsigned*)p)[i]);
    printf("\n");
}

static void print_integers(void) {
    static const struct {
        GLint pname;
        const char* name;
    } q[] = {{OSMESA_WIDTH, "WIDTH"},           {OSMESA_HEIGHT, "HEIGHT"},
             {OSMESA_FORMAT, "FORMAT"},         {OSMESA_TYPE, "TYPE"},
             {OSMESA_ROW_LENGTH, "ROW_LENGTH"}, {OSMESA_Y_UP, "Y_UP"},
             {OSMESA_MAX_WIDTH, "MAX_WIDTH"},   {OSMESA_MAX_HEIGHT, "MAX_HEIGHT"}};
    printf("  integers:");
    for (size_t i = 0; i < sizeof q / sizeof q[0]; ++i) {
        GLint v = -1;
        OSMesaGetIntegerv(q[i].pname, &v);
        printf(" %s=%d", q[i].name, v);
    }
    printf("\n");
}

int main(void) {
    /* Depth formats: bits asked (depth, stencil) -> GL_DEPTH_BITS and OSMesaGetDepthBuffer. */
    static const int asks[][2] = {{0, 0}, {16, 0}, {24, 0}, {16, 8}, {24, 8}};
    for (size_t i = 0; i < sizeof asks / sizeof asks[0]; ++i) {
        OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, asks[i][0], asks[i][1], 0, NULL);
        unsigned char buf[W * H * 4];
        memset(buf, 0xcc, sizeof buf);
        if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H)) return 1;
        GLint bits = -1;
        glGetIntegerv(GL_DEPTH_BITS, &bits);
        draw_halves();
        glFinish();
        printf("depth %d stencil %d: GL_DEPTH_BITS %d\n", asks[i][0], asks[i][1], bits);
        print_depth(c);
        print_rows(buf, H, W);
        OSMesaDestroyContext(c);
    }
    {
        OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, NULL);
        unsigned char buf[W * H * 4];
        if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H)) return 1;
        GLint bits = -1;
        glGetIntegerv(GL_DEPTH_BITS, &bits);
        printf("OSMesaCreateContext: GL_DEPTH_BITS %d\n", bits);
        print_integers();
        GLint w = -1, h = -1, format = -1;
        void* p = NULL;
        const GLboolean ok = OSMesaGetColorBuffer(c, &w, &h, &format, &p);
        printf("  color buffer: ok %d %dx%d format 0x%x is the buffer %d\n", ok, w, h, format,
               p == buf);
        OSMesaDestroyContext(c);
    }
    /* Row length and row order, set after MakeCurrent and before drawing. */
    for (int yup = 0; yup < 2; ++yup) {
        OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
        unsigned char buf[ROW * H * 4];
        memset(buf, 0xcc, sizeof buf);
        if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H)) return 1;
        OSMesaPixelStore(OSMESA_ROW_LENGTH, ROW);
        OSMesaPixelStore(OSMESA_Y_UP, yup);
        draw_halves();
        glFinish();
        printf("ROW_LENGTH %d Y_UP %d:\n", ROW, yup);
        print_integers();
        print_rows(buf, H, ROW);
        print_depth(c);
        OSMesaDestroyContext(c);
    }
    /* The same context on a second buffer of the same size keeps its depth buffer: a quad at
     * window z 0.5 tested GL_LESS against it covers only the top half. */
    {
        OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
        unsigned char a[W * H * 4], b[W * H * 4];
        if (!c || !OSMesaMakeCurrent(c, a, GL_UNSIGNED_BYTE, W, H)) return 1;
        draw_halves();
        glFinish();
        if (!OSMesaMakeCurrent(c, b, GL_UNSIGNED_BYTE, W, H)) return 1;
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glColor3f(1, 1, 1);
        glRectf(-1, -1, 1, 1);
        glFinish();
        printf("second buffer of the same size:\n");
        print_depth(c);
        print_rows(b, H, W);
        OSMesaDestroyContext(c);
    }
    return 0;
}
