// SPDX-License-Identifier: MIT
// The OSMesa API of libsoftgl (src/gl/osmesa.cpp) through its C entry points, linked statically:
// buffer addressing (OSMESA_ROW_LENGTH, OSMESA_Y_UP), OSMesaGetIntegerv, OSMesaGetDepthBuffer
// and OSMesaGetColorBuffer, context creation from attributes, bad input, several contexts on
// one thread and one current context per thread. Expected values are Mesa's (measured with
// osmesa_probe.c) where softgl follows it, else the documented softgl choice.
#define GL_GLEXT_PROTOTYPES
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <latch>
#include <thread>
#include <vector>

namespace {

constexpr uint32_t Red = 0xff0000ffu, Blue = 0x0000ffffu, Green = 0x00ff00ffu;
constexpr uint32_t White = 0xffffffffu, Yellow = 0xffff00ffu, Fill = 0xccccccccu;

/// The 4 bytes at `p` as 0xRRGGBBAA.
uint32_t rgba(const uint8_t* p) {
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3];
}

/// Bottom half red at window z 0.25, top half blue at 0.75 (identity matrices), window pixel
/// (1, 0) white and (0, h-1) yellow, by scissored clears.
void drawHalves(int h) {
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
    glScissor(0, h - 1, 1, 1);
    glClearColor(1, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glFinish();
}

/// drawHalves' colour at window (x, y) of a w x h buffer.
uint32_t expectedHalves(int x, int y, int h) {
    if (x == 1 && y == 0) return White;
    if (x == 0 && y == h - 1) return Yellow;
    return y < h / 2 ? Red : Blue;
}

/// A context made current on its own buffer; destroyed (and released) at scope exit.
struct Bound {
    OSMesaContext ctx = nullptr;
    std::vector<uint8_t> buf;
    Bound(int w, int h, GLint depthBits, GLint stencilBits = 0, size_t bytes = 0)
        : buf(bytes ? bytes : size_t(w) * size_t(h) * 4, 0xcc) {
        ctx = OSMesaCreateContextExt(OSMESA_RGBA, depthBits, stencilBits, 0, nullptr);
        EXPECT_NE(ctx, nullptr);
        EXPECT_EQ(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, w, h), GL_TRUE);
    }
    ~Bound() { OSMesaDestroyContext(ctx); }
    Bound(const Bound&) = delete;
    Bound& operator=(const Bound&) = delete;
};

GLint osmesaInt(GLint pname) {
    GLint v = -12345;
    OSMesaGetIntegerv(pname, &v);
    return v;
}

TEST(OSMesaPixelStore, RowLengthAndYUpAddressTheBuffer) {
    constexpr int W = 5, H = 4, Row = 7;
    for (int yUp = 0; yUp < 2; ++yUp) {
        SCOPED_TRACE(yUp);
        Bound b(W, H, 16, 0, size_t(Row) * H * 4);
        OSMesaPixelStore(OSMESA_ROW_LENGTH, Row);
        OSMesaPixelStore(OSMESA_Y_UP, yUp);
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
        drawHalves(H);
        for (int row = 0; row < H; ++row) {
            const int y = yUp ? row : H - 1 - row;  // Y_UP=0: row 0 is the top
            for (int x = 0; x < Row; ++x) {
                const uint32_t want = x < W ? expectedHalves(x, y, H) : Fill;  // padding kept
                EXPECT_EQ(rgba(&b.buf[(size_t(row) * Row + x) * 4]), want) << x << "," << row;
            }
        }
    }
}

TEST(OSMesaPixelStore, RebindKeepsViewportAndDepth) {
    constexpr int W = 4, H = 4;
    Bound b(W, H, 24);
    drawHalves(H);
    glViewport(1, 1, 2, 2);
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    GLint vp[4] = {};
    glGetIntegerv(GL_VIEWPORT, vp);
    EXPECT_EQ((std::array<GLint, 4>{vp[0], vp[1], vp[2], vp[3]}),
              (std::array<GLint, 4>{1, 1, 2, 2}));
    GLint w, h, bpv;
    void* p = nullptr;
    ASSERT_EQ(OSMesaGetDepthBuffer(b.ctx, &w, &h, &bpv, &p), GL_TRUE);
    EXPECT_EQ(static_cast<const uint32_t*>(p)[0], 4194304u);  // round(0.25 (2^24 - 1))
    EXPECT_EQ(static_cast<const uint32_t*>(p)[W * H - 1], 12582911u);
    // Later rendering uses the new row order: window row 0 is now the last buffer row.
    glViewport(0, 0, W, H);
    glScissor(0, 0, W, 1);
    glEnable(GL_SCISSOR_TEST);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    EXPECT_EQ(rgba(&b.buf[size_t(H - 1) * W * 4]), White);
}

TEST(OSMesaPixelStore, ErrorsAndNoContext) {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 8);  // no context: no-op, no crash
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    Bound b(4, 4, 0);
    EXPECT_EQ(osmesaInt(OSMESA_ROW_LENGTH), 0);
    EXPECT_EQ(osmesaInt(OSMESA_Y_UP), 1);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, -1);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 3);  // shorter than the width: rows would overlap
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    OSMesaPixelStore(0x99, 1);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    EXPECT_EQ(osmesaInt(OSMESA_ROW_LENGTH), 0);
    OSMesaPixelStore(OSMESA_Y_UP, 7);  // any non-zero value means y up
    EXPECT_EQ(osmesaInt(OSMESA_Y_UP), 1);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 4);
    EXPECT_EQ(osmesaInt(OSMESA_ROW_LENGTH), 4);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    // A later, wider buffer than the row length cannot be addressed.
    std::vector<uint8_t> wide(8 * 4 * 4);
    EXPECT_EQ(OSMesaMakeCurrent(b.ctx, wide.data(), GL_UNSIGNED_BYTE, 8, 4), GL_FALSE);
    EXPECT_EQ(osmesaInt(OSMESA_WIDTH), 4);  // the old binding stays
}

TEST(OSMesaGetIntegerv, Values) {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    EXPECT_EQ(osmesaInt(OSMESA_WIDTH), 0);
    EXPECT_EQ(osmesaInt(OSMESA_HEIGHT), 0);
    EXPECT_EQ(osmesaInt(OSMESA_FORMAT), -12345);  // no context: untouched
    EXPECT_EQ(osmesaInt(OSMESA_MAX_WIDTH), 16384);
    OSMesaGetIntegerv(OSMESA_WIDTH, nullptr);  // no crash
    Bound b(7, 3, 16);
    EXPECT_EQ(osmesaInt(OSMESA_WIDTH), 7);
    EXPECT_EQ(osmesaInt(OSMESA_HEIGHT), 3);
    EXPECT_EQ(osmesaInt(OSMESA_FORMAT), OSMESA_RGBA);
    EXPECT_EQ(osmesaInt(OSMESA_TYPE), GL_UNSIGNED_BYTE);
    EXPECT_EQ(osmesaInt(OSMESA_ROW_LENGTH), 0);
    EXPECT_EQ(osmesaInt(OSMESA_Y_UP), 1);
    EXPECT_EQ(osmesaInt(OSMESA_MAX_WIDTH), 16384);
    EXPECT_EQ(osmesaInt(OSMESA_MAX_HEIGHT), 16384);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(osmesaInt(0x99), -12345);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST(OSMesaGetDepthBuffer, ValuesAndRowOrder) {
    struct Case {
        GLint depth, stencil, bytes;
        uint32_t bottom, top;  // window z 0.25 and 0.75 in the format
    };
    const Case cases[] = {{16, 0, 2, 16384, 49151},
                          {24, 0, 4, 4194304, 12582911},
                          {16, 8, 4, 4194304, 12582911},          // stencil asked: Z24S8, as Mesa
                          {32, 0, 4, 1073741824u, 3221225471u}};  // D32F as 32-bit unorm
    constexpr int W = 3, H = 4;
    for (const Case& c : cases) {
        for (int yUp = 0; yUp < 2; ++yUp) {
            SCOPED_TRACE(testing::Message() << c.depth << "/" << c.stencil << " y up " << yUp);
            Bound b(W, H, c.depth, c.stencil);
            OSMesaPixelStore(OSMESA_Y_UP, yUp);
            GLint bits = 0;
            glGetIntegerv(GL_DEPTH_BITS, &bits);
            EXPECT_EQ(bits, c.stencil ? 24 : c.depth);
            drawHalves(H);
            GLint w = 0, h = 0, bpv = 0;
            void* p = nullptr;
            ASSERT_EQ(OSMesaGetDepthBuffer(b.ctx, &w, &h, &bpv, &p), GL_TRUE);
            EXPECT_EQ(w, W);
            EXPECT_EQ(h, H);
            ASSERT_EQ(bpv, c.bytes);
            ASSERT_NE(p, nullptr);
            for (int y = 0; y < H; ++y) {  // row 0 at the bottom whatever Y_UP says
                for (int x = 0; x < W; ++x) {
                    const size_t i = size_t(y) * W + x;
                    const uint32_t v = bpv == 2 ? static_cast<const uint16_t*>(p)[i]
                                                : static_cast<const uint32_t*>(p)[i];
                    EXPECT_EQ(v, y < H / 2 ? c.bottom : c.top) << x << "," << y;
                }
            }
        }
    }
}

/// A frame that only clears depth to 1.0.
void clearDepthFrame() {
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glFinish();
}

/// A frame of a w x h buffer (several tiles): colour and depth cleared (depth to 0.5), then
/// a depth-tested quad over window pixels [0, 10) x [0, 10) at window z 0.25, then glFinish.
/// The depth of the tiles the quad misses is left to the deferred clear.
void drawCorner(int w, int h) {
    glClearDepth(0.5);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    const float x1 = -1.0f + 20.0f / float(w), y1 = -1.0f + 20.0f / float(h);
    glBegin(GL_QUADS);
    glVertex3f(-1, -1, -0.5f), glVertex3f(x1, -1, -0.5f), glVertex3f(x1, y1, -0.5f);
    glVertex3f(-1, y1, -0.5f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    glFinish();
}

TEST(OSMesaGetDepthBuffer, StaysLiveThroughLaterFrames) {
    // The pointer is taken before a frame whose draw touches one tile: after glFinish every
    // key in it is that frame's, including those of tiles only the clear reached.
    constexpr int W = 200, H = 80;
    Bound b(W, H, 24);
    clearDepthFrame();
    GLint w, h, bpv;
    void* p = nullptr;
    ASSERT_EQ(OSMesaGetDepthBuffer(b.ctx, &w, &h, &bpv, &p), GL_TRUE);
    drawCorner(W, H);
    const uint32_t quarter = 4194304u, half = uint32_t(std::nearbyint(0.5 * 16777215.0));
    const auto* keys = static_cast<const uint32_t*>(p);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            ASSERT_EQ(keys[size_t(y) * W + size_t(x)], x < 10 && y < 10 ? quarter : half)
                << x << "," << y;
}

TEST(OSMesaGetDepthBuffer, ReadPixelsSeesTheClearOfTilesNoDrawTouched) {
    constexpr int W = 200, H = 80;
    Bound b(W, H, 24);
    clearDepthFrame();
    drawCorner(W, H);
    std::vector<GLfloat> z(size_t(W) * H, -1.0f);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, z.data());
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            ASSERT_NEAR(z[size_t(y) * W + size_t(x)], x < 10 && y < 10 ? 0.25 : 0.5, 1e-7)
                << x << "," << y;
}

TEST(OSMesaGetDepthBuffer, NoDepthBufferOrBadInput) {
    GLint w = 9, h = 9, bpv = 9;
    void* p = &w;
    EXPECT_EQ(OSMesaGetDepthBuffer(nullptr, &w, &h, &bpv, &p), GL_FALSE);
    EXPECT_EQ(p, nullptr);
    {
        Bound b(4, 4, 0);
        p = &w;
        EXPECT_EQ(OSMesaGetDepthBuffer(b.ctx, &w, &h, &bpv, &p), GL_FALSE);
        EXPECT_EQ(w, 0);
        EXPECT_EQ(bpv, 0);
        EXPECT_EQ(p, nullptr);
    }
    OSMesaContext unbound = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
    ASSERT_NE(unbound, nullptr);
    EXPECT_EQ(OSMesaGetDepthBuffer(unbound, &w, &h, &bpv, &p), GL_FALSE);
    EXPECT_EQ(OSMesaGetColorBuffer(unbound, &w, &h, &bpv, &p), GL_FALSE);
    OSMesaDestroyContext(unbound);
    Bound b(4, 4, 16);
    EXPECT_EQ(OSMesaGetDepthBuffer(b.ctx, nullptr, nullptr, nullptr, nullptr), GL_TRUE);
}

TEST(OSMesaGetDepthBuffer, TwentyFourBitsIsLive) {
    Bound b(4, 4, 24);
    GLint w, h, bpv;
    void* p = nullptr;
    ASSERT_EQ(OSMesaGetDepthBuffer(b.ctx, &w, &h, &bpv, &p), GL_TRUE);
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    glFinish();  // the clear is deferred until then (or the next draw)
    EXPECT_EQ(static_cast<const uint32_t*>(p)[5], 8388608u);  // round(0.5 (2^24 - 1))
}

TEST(OSMesaGetColorBuffer, ReturnsTheCallersBuffer) {
    Bound b(6, 2, 0);
    GLint w = 0, h = 0, format = 0;
    void* p = nullptr;
    ASSERT_EQ(OSMesaGetColorBuffer(b.ctx, &w, &h, &format, &p), GL_TRUE);
    EXPECT_EQ(w, 6);
    EXPECT_EQ(h, 2);
    EXPECT_EQ(format, OSMESA_RGBA);
    EXPECT_EQ(p, b.buf.data());
    EXPECT_EQ(OSMesaGetColorBuffer(nullptr, &w, &h, &format, &p), GL_FALSE);
    EXPECT_EQ(p, nullptr);
}

TEST(OSMesaCreateContext, FormatsAndAttributes) {
    for (GLenum f :
         {GLenum(OSMESA_BGRA), GLenum(OSMESA_ARGB), GLenum(OSMESA_RGB), GLenum(OSMESA_BGR),
          GLenum(OSMESA_RGB_565), GLenum(OSMESA_COLOR_INDEX), GLenum(0x1234)})
        EXPECT_EQ(OSMesaCreateContext(f, nullptr), nullptr) << f;
    EXPECT_EQ(OSMesaCreateContextExt(OSMESA_RGBA, -1, 0, 0, nullptr), nullptr);
    EXPECT_EQ(OSMesaCreateContextExt(OSMESA_RGBA, 16, -1, 0, nullptr), nullptr);
    EXPECT_EQ(OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, -1, nullptr), nullptr);
    OSMesaContext share = OSMesaCreateContext(OSMESA_RGBA, nullptr);
    ASSERT_NE(share, nullptr);
    EXPECT_EQ(OSMesaCreateContext(OSMESA_RGBA, share), nullptr);  // sharing unsupported
    OSMesaDestroyContext(share);

    const int core[] = {OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0};
    const int gl20[] = {OSMESA_CONTEXT_MAJOR_VERSION, 2, 0};
    const int gl16[] = {OSMESA_CONTEXT_MAJOR_VERSION, 1, OSMESA_CONTEXT_MINOR_VERSION, 6, 0};
    const int unknown[] = {0x99, 1, 0};
    const int badFormat[] = {OSMESA_FORMAT, OSMESA_BGRA, 0};
    for (const int* a : {core, gl20, gl16, unknown, badFormat})
        EXPECT_EQ(OSMesaCreateContextAttribs(a, nullptr), nullptr);
    const int gl15[] = {OSMESA_FORMAT,
                        OSMESA_RGBA,
                        OSMESA_DEPTH_BITS,
                        24,
                        OSMESA_PROFILE,
                        OSMESA_COMPAT_PROFILE,
                        OSMESA_CONTEXT_MAJOR_VERSION,
                        1,
                        OSMESA_CONTEXT_MINOR_VERSION,
                        5,
                        OSMESA_STENCIL_BITS,
                        8,
                        OSMESA_ACCUM_BITS,
                        16,
                        0};
    for (const int* a : {gl15, static_cast<const int*>(nullptr)}) {
        OSMesaContext c = OSMesaCreateContextAttribs(a, nullptr);
        ASSERT_NE(c, nullptr);
        uint8_t px[4];
        ASSERT_EQ(OSMesaMakeCurrent(c, px, GL_UNSIGNED_BYTE, 1, 1), GL_TRUE);
        GLint bits = -1;
        glGetIntegerv(GL_DEPTH_BITS, &bits);
        EXPECT_EQ(bits, a ? 24 : 0);  // the defaults: no depth buffer
        OSMesaDestroyContext(c);
    }
    // OSMesaCreateContext: Mesa's 24 depth bits (and 8 stencil).
    OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, nullptr);
    uint8_t px[4];
    ASSERT_EQ(OSMesaMakeCurrent(c, px, GL_UNSIGNED_BYTE, 1, 1), GL_TRUE);
    GLint bits = -1;
    glGetIntegerv(GL_DEPTH_BITS, &bits);
    EXPECT_EQ(bits, 24);
    OSMesaDestroyContext(c);
}

TEST(OSMesaMakeCurrent, BadInputKeepsTheCurrentBinding) {
    Bound b(4, 4, 16);
    std::vector<uint8_t> other(16384 * 4);
    EXPECT_EQ(OSMesaMakeCurrent(nullptr, other.data(), GL_UNSIGNED_BYTE, 4, 4), GL_FALSE);
    EXPECT_EQ(OSMesaMakeCurrent(b.ctx, nullptr, GL_UNSIGNED_BYTE, 4, 4), GL_FALSE);
    EXPECT_EQ(OSMesaMakeCurrent(b.ctx, other.data(), GL_FLOAT, 4, 4), GL_FALSE);
    EXPECT_EQ(OSMesaMakeCurrent(b.ctx, other.data(), GL_UNSIGNED_SHORT, 4, 4), GL_FALSE);
    EXPECT_EQ(OSMesaMakeCurrent(b.ctx, other.data(), GL_UNSIGNED_BYTE, 0, 4), GL_FALSE);
    EXPECT_EQ(OSMesaMakeCurrent(b.ctx, other.data(), GL_UNSIGNED_BYTE, 4, -1), GL_FALSE);
    EXPECT_EQ(OSMesaMakeCurrent(b.ctx, other.data(), GL_UNSIGNED_BYTE, 16385, 1), GL_FALSE);
    EXPECT_EQ(OSMesaGetCurrentContext(), b.ctx);
    EXPECT_EQ(osmesaInt(OSMESA_WIDTH), 4);
    EXPECT_EQ(OSMesaMakeCurrent(b.ctx, other.data(), GL_UNSIGNED_BYTE, 16384, 1), GL_TRUE);
    EXPECT_EQ(osmesaInt(OSMESA_WIDTH), 16384);
    OSMesaDestroyContext(nullptr);  // no crash
    EXPECT_EQ(OSMesaGetProcAddress(nullptr), nullptr);
    OSMesaColorClamp(GL_TRUE);  // documented no-ops
    OSMesaPostprocess(b.ctx, "pp_jimenezmlaa", 8);
    EXPECT_EQ(OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0), GL_TRUE);  // release
    EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
    glClear(GL_COLOR_BUFFER_BIT);  // no context: a no-op
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(OSMesaMakeCurrent, ViewportIsSetOnFirstBindOnly) {
    Bound b(4, 4, 16);
    glViewport(1, 1, 2, 2);
    std::vector<uint8_t> big(8 * 8 * 4);
    ASSERT_EQ(OSMesaMakeCurrent(b.ctx, big.data(), GL_UNSIGNED_BYTE, 8, 8), GL_TRUE);
    GLint vp[4] = {};
    glGetIntegerv(GL_VIEWPORT, vp);
    EXPECT_EQ((std::array<GLint, 4>{vp[0], vp[1], vp[2], vp[3]}),
              (std::array<GLint, 4>{1, 1, 2, 2}));
    Bound fresh(8, 6, 0);
    glGetIntegerv(GL_VIEWPORT, vp);
    EXPECT_EQ((std::array<GLint, 4>{vp[0], vp[1], vp[2], vp[3]}),
              (std::array<GLint, 4>{0, 0, 8, 6}));
}

TEST(OSMesaMakeCurrent, TwoContextsOnOneThread) {
    std::vector<uint8_t> a(4 * 4 * 4), b(8 * 2 * 4);
    OSMesaContext ca = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
    OSMesaContext cb = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    ASSERT_TRUE(ca && cb);
    ASSERT_EQ(OSMesaMakeCurrent(ca, a.data(), GL_UNSIGNED_BYTE, 4, 4), GL_TRUE);
    glClearColor(1, 0, 0, 1);
    ASSERT_EQ(OSMesaMakeCurrent(cb, b.data(), GL_UNSIGNED_BYTE, 8, 2), GL_TRUE);
    EXPECT_EQ(OSMesaGetCurrentContext(), cb);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ASSERT_EQ(OSMesaMakeCurrent(ca, a.data(), GL_UNSIGNED_BYTE, 4, 4), GL_TRUE);
    EXPECT_EQ(OSMesaGetCurrentContext(), ca);
    EXPECT_EQ(osmesaInt(OSMESA_WIDTH), 4);
    glClear(GL_COLOR_BUFFER_BIT);  // ca's own clear colour
    glFinish();
    for (size_t i = 0; i < a.size(); i += 4) EXPECT_EQ(rgba(&a[i]), Red);
    for (size_t i = 0; i < b.size(); i += 4) EXPECT_EQ(rgba(&b[i]), Blue);
    OSMesaDestroyContext(ca);  // the current one: nothing is current afterwards
    EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
    glClear(GL_COLOR_BUFFER_BIT);
    ASSERT_EQ(OSMesaMakeCurrent(cb, b.data(), GL_UNSIGNED_BYTE, 8, 2), GL_TRUE);
    GLfloat cc[4] = {};
    glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
    EXPECT_EQ(cc[2], 1.0f);
    OSMesaDestroyContext(cb);
}

/// A lit, depth-tested, rotating scene: enough work per frame that two threads overlap.
void drawScene(int frame, float hue) {
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50, 1, 0.5, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -3);
    glRotatef(float(frame * 7), 0.3f, 1, 0.2f);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 64; ++i) {
        const float a = float(i) * 0.1f;
        glColor3f(hue, float(i) / 64, 1 - hue);
        glVertex3f(-1 + a * 0.2f, -1, a * 0.1f - 0.5f);
        glVertex3f(1, -1 + a * 0.3f, -a * 0.1f);
        glVertex3f(0, 1, 0.5f - a * 0.05f);
    }
    glEnd();
    glFinish();
}

TEST(OSMesaThreads, OneCurrentContextPerThread) {
    constexpr int S = 64, Frames = 20;
    const float hues[2] = {0.2f, 0.9f};
    // The references, rendered one after the other on this thread.
    std::vector<uint8_t> want[2];
    for (int t = 0; t < 2; ++t) {
        Bound b(S, S, 24);
        drawScene(Frames - 1, hues[t]);
        want[t] = b.buf;
    }
    ASSERT_NE(want[0], want[1]);
    std::vector<uint8_t> got[2];
    bool ownCurrent[2] = {false, false};
    std::latch start(2);
    auto work = [&](int t) {
        Bound b(S, S, 24);
        start.arrive_and_wait();  // both contexts current, each on its own thread
        for (int f = 0; f < Frames; ++f) drawScene(f, hues[t]);
        ownCurrent[t] = OSMesaGetCurrentContext() == b.ctx;
        got[t] = b.buf;
    };
    std::thread t0(work, 0), t1(work, 1);
    t0.join();
    t1.join();
    for (int t = 0; t < 2; ++t) {
        EXPECT_TRUE(ownCurrent[t]) << t;
        EXPECT_EQ(got[t], want[t]) << t;
    }
}

TEST(OSMesaGetProcAddress, KnownAndUnknownNames) {
    EXPECT_EQ(OSMesaGetProcAddress("glBegin"), reinterpret_cast<OSMESAproc>(&glBegin));
    EXPECT_EQ(OSMesaGetProcAddress("glBindBuffer"), reinterpret_cast<OSMESAproc>(&glBindBuffer));
    EXPECT_EQ(OSMesaGetProcAddress("gluPerspective"),
              reinterpret_cast<OSMESAproc>(&gluPerspective));
    EXPECT_EQ(OSMesaGetProcAddress("OSMesaGetDepthBuffer"),
              reinterpret_cast<OSMESAproc>(&OSMesaGetDepthBuffer));
    for (const char* name : {"", "glFooBar", "glbegin", "glBegin ", "OSMesa", "malloc"})
        EXPECT_EQ(OSMesaGetProcAddress(name), nullptr) << name;
    Bound b(1, 1, 0);
    auto getError = reinterpret_cast<GLenum (*)(void)>(OSMesaGetProcAddress("glGetError"));
    ASSERT_NE(getError, nullptr);
    glMatrixMode(0x1234);
    EXPECT_EQ(getError(), GLenum(GL_INVALID_ENUM));
}

}  // namespace
