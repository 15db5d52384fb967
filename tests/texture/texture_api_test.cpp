// SPDX-License-Identifier: MIT
// Texturing and pixel transfer through softgl's C API (static softgl_gl, softgl's OSMesa
// context): texture object semantics, table-driven error cases (right error, state
// unchanged), unpack/pack round trips with alignment, row length, skips, swap bytes and
// packed types, glReadPixels of colour and depth, completeness, the texture environment,
// display-list capture of images, and gluBuild2DMipmaps / GENERATE_MIPMAP level chains.
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <array>
#include <functional>
#include <vector>

#include "gl/context.h"
#include "gl/texture.h"

namespace {

constexpr int W = 8, H = 6;

class TexApi : public ::testing::Test {
  protected:
    void SetUp() override {
        ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
        ASSERT_NE(ctx_, nullptr);
        ASSERT_TRUE(OSMesaMakeCurrent(ctx_, pixels_.data(), GL_UNSIGNED_BYTE, W, H));
    }
    void TearDown() override { OSMesaDestroyContext(ctx_); }
    static sgl::gl::Context& ctx() { return *sgl::gl::currentContext(); }

    OSMesaContext ctx_ = nullptr;
    std::vector<unsigned char> pixels_ = std::vector<unsigned char>(W * H * 4, 0);
};

GLint levelParam(GLint level, GLenum pname) {
    GLint v = -1;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, level, pname, &v);
    return v;
}
GLint texParam(GLenum pname) {
    GLint v = -1;
    glGetTexParameteriv(GL_TEXTURE_2D, pname, &v);
    return v;
}

// ---- Texture objects ---------------------------------------------------------------------

TEST_F(TexApi, GenBindDeleteSemantics) {
    GLuint names[3] = {};
    glGenTextures(3, names);
    EXPECT_NE(names[0], 0u);
    EXPECT_NE(names[0], names[1]);
    EXPECT_NE(names[1], names[2]);
    EXPECT_FALSE(glIsTexture(names[0]));  // a name, not yet an object
    glBindTexture(GL_TEXTURE_2D, names[1]);
    EXPECT_TRUE(glIsTexture(names[1]));
    EXPECT_EQ(ctx().textures().binding2D(), names[1]);
    glDeleteTextures(1, &names[1]);  // deleting the bound texture rebinds 0
    EXPECT_EQ(ctx().textures().binding2D(), 0u);
    EXPECT_FALSE(glIsTexture(names[1]));
    EXPECT_FALSE(glIsTexture(0));
    glBindTexture(GL_TEXTURE_2D, 777);  // any unused name may be bound
    EXPECT_TRUE(glIsTexture(777));
    GLuint more[2] = {};
    glGenTextures(2, more);
    EXPECT_NE(more[0], 777u);
    EXPECT_NE(more[0], names[0]);
    GLboolean res[2] = {GL_FALSE, GL_FALSE};
    const GLuint bound[1] = {777};
    EXPECT_EQ(glAreTexturesResident(1, bound, res), GL_TRUE);
    EXPECT_EQ(res[0], GL_FALSE);  // untouched when all are resident
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    const GLuint bad[2] = {777, 4242};
    EXPECT_EQ(glAreTexturesResident(2, bad, res), GL_FALSE);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    const GLclampf prio[1] = {2.0f};
    glPrioritizeTextures(1, bound, prio);
    GLfloat p = 0;
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, &p);
    EXPECT_EQ(p, 1.0f);  // clamped
    GLfloat maxSize = 0;
    EXPECT_TRUE(ctx().textures().get(GL_MAX_TEXTURE_SIZE, &maxSize));
    EXPECT_EQ(maxSize, float(sgl::gl::MaxTextureSize));
}

// ---- Error cases: right error, state unchanged -------------------------------------------

struct TexState {
    GLint width, height, format, minFilter, magFilter, wrapS, baseLevel, envMode;
    GLint unpackAlign, packRowLength;
    bool operator==(const TexState&) const = default;
    static TexState take() {
        GLint env = 0;
        glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &env);
        const auto& ps = sgl::gl::currentContext()->pixelStore();
        return {levelParam(0, GL_TEXTURE_WIDTH),
                levelParam(0, GL_TEXTURE_HEIGHT),
                levelParam(0, GL_TEXTURE_INTERNAL_FORMAT),
                texParam(GL_TEXTURE_MIN_FILTER),
                texParam(GL_TEXTURE_MAG_FILTER),
                texParam(GL_TEXTURE_WRAP_S),
                texParam(GL_TEXTURE_BASE_LEVEL),
                env,
                ps.unpack.alignment,
                ps.pack.rowLength};
    }
};

struct ErrorCase {
    const char* name;
    std::function<void()> call;
    GLenum expected;
};

const unsigned char kTexels[64 * 4] = {};

const std::vector<ErrorCase>& errorCases() {
    auto img = [](GLenum target, GLint level, GLint ifmt, GLsizei w, GLsizei h, GLint b, GLenum f,
                  GLenum t) {
        return [=] { glTexImage2D(target, level, ifmt, w, h, b, f, t, kTexels); };
    };
    static const std::vector<ErrorCase> cases = {
        {"TexImageBadTarget", img(GL_TEXTURE_1D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE),
         GL_INVALID_ENUM},
        {"TexImageNegativeLevel",
         img(GL_TEXTURE_2D, -1, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE), GL_INVALID_VALUE},
        {"TexImageLevelTooHigh",
         img(GL_TEXTURE_2D, 13, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE), GL_INVALID_VALUE},
        {"TexImageBadInternalFormat", img(GL_TEXTURE_2D, 0, 5, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE),
         GL_INVALID_VALUE},
        {"TexImageBorder2", img(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE),
         GL_INVALID_VALUE},
        {"TexImageNegativeWidth",
         img(GL_TEXTURE_2D, 0, GL_RGBA, -1, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE), GL_INVALID_VALUE},
        {"TexImageTooWide", img(GL_TEXTURE_2D, 0, GL_RGBA, 4097, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE),
         GL_INVALID_VALUE},
        {"TexImageTooWideAtLevel",
         img(GL_TEXTURE_2D, 3, GL_RGBA, 1024, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE), GL_INVALID_VALUE},
        {"TexImageBadFormat", img(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA8, GL_UNSIGNED_BYTE),
         GL_INVALID_ENUM},
        {"TexImageDepthFormat",
         img(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT), GL_INVALID_ENUM},
        {"TexImageBadType", img(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_DOUBLE),
         GL_INVALID_ENUM},
        {"TexImageBitmapType", img(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_BITMAP),
         GL_INVALID_ENUM},
        {"TexImagePackedMismatch",
         img(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5),
         GL_INVALID_OPERATION},
        {"TexImagePacked4WithRgb",
         img(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4),
         GL_INVALID_OPERATION},
        {"TexImageInBeginEnd",
         [] {
             glBegin(GL_TRIANGLES);
             glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, kTexels);
             glEnd();
         },
         GL_INVALID_OPERATION},
        {"SubImageUndefinedLevel",
         [] { glTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, kTexels); },
         GL_INVALID_OPERATION},
        {"SubImageOutside",
         [] { glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, kTexels); },
         GL_INVALID_VALUE},
        {"SubImageNegativeOffset",
         [] { glTexSubImage2D(GL_TEXTURE_2D, 0, -1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, kTexels); },
         GL_INVALID_VALUE},
        {"SubImageBadType",
         [] {
             glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5,
                             kTexels);
         },
         GL_INVALID_OPERATION},
        {"ParamBadPname", [] { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_LINEAR); },
         GL_INVALID_ENUM},
        {"ParamBadTarget",
         [] { glTexParameteri(GL_TEXTURE_ENV, GL_TEXTURE_MIN_FILTER, GL_LINEAR); },
         GL_INVALID_ENUM},
        {"ParamBadMinFilter",
         [] { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT); }, GL_INVALID_ENUM},
        {"ParamMipmapMagFilter",
         [] { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR); },
         GL_INVALID_ENUM},
        {"ParamBadWrap", [] { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_LINEAR); },
         GL_INVALID_ENUM},
        {"ParamFractionalEnum",
         [] { glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR + 0.5f); },
         GL_INVALID_ENUM},
        {"ParamNegativeBaseLevel",
         [] { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1); }, GL_INVALID_VALUE},
        {"ParamScalarBorderColor",
         [] { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 0); }, GL_INVALID_ENUM},
        {"GetParamBadPname",
         [] {
             GLint v;
             glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WIDTH, &v);
         },
         GL_INVALID_ENUM},
        {"LevelParamBadLevel",
         [] {
             GLint v;
             glGetTexLevelParameteriv(GL_TEXTURE_2D, -1, GL_TEXTURE_WIDTH, &v);
         },
         GL_INVALID_VALUE},
        {"LevelParamBadPname",
         [] {
             GLint v;
             glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_MIN_FILTER, &v);
         },
         GL_INVALID_ENUM},
        {"EnvBadMode", [] { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR); },
         GL_INVALID_ENUM},
        {"EnvBadTarget", [] { glTexEnvi(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_DECAL); },
         GL_INVALID_ENUM},
        {"EnvScalarColor", [] { glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 0.5f); },
         GL_INVALID_ENUM},
        {"PixelStoreBadAlignment", [] { glPixelStorei(GL_UNPACK_ALIGNMENT, 3); }, GL_INVALID_VALUE},
        {"PixelStoreNegativeRowLength", [] { glPixelStorei(GL_PACK_ROW_LENGTH, -1); },
         GL_INVALID_VALUE},
        {"PixelStoreBadPname", [] { glPixelStorei(GL_TEXTURE_2D, 1); }, GL_INVALID_ENUM},
        {"PixelStoreInBeginEnd",
         [] {
             glBegin(GL_POINTS);
             glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
             glEnd();
         },
         GL_INVALID_OPERATION},
        {"BindBadTarget", [] { glBindTexture(GL_TEXTURE_3D, 1); }, GL_INVALID_ENUM},
        {"GenNegative",
         [] {
             GLuint n[1];
             glGenTextures(-1, n);
         },
         GL_INVALID_VALUE},
        {"DeleteNegative",
         [] {
             GLuint n[1] = {1};
             glDeleteTextures(-1, n);
         },
         GL_INVALID_VALUE},
        {"ReadPixelsNegative",
         [] {
             unsigned char b[4];
             glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, b);
         },
         GL_INVALID_VALUE},
        {"ReadPixelsBadFormat",
         [] {
             unsigned char b[4];
             glReadPixels(0, 0, 1, 1, GL_INTENSITY, GL_UNSIGNED_BYTE, b);
         },
         GL_INVALID_ENUM},
        {"ReadPixelsPackedMismatch",
         [] {
             unsigned char b[4];
             glReadPixels(0, 0, 1, 1, GL_LUMINANCE, GL_UNSIGNED_SHORT_5_6_5, b);
         },
         GL_INVALID_OPERATION},
        {"GetTexImageBadLevel",
         [] {
             unsigned char b[4];
             glGetTexImage(GL_TEXTURE_2D, -1, GL_RGBA, GL_UNSIGNED_BYTE, b);
         },
         GL_INVALID_VALUE},
    };
    return cases;
}

class TexErrors : public TexApi, public ::testing::WithParamInterface<ErrorCase> {};

TEST_P(TexErrors, RightErrorAndStateUnchanged) {
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, kTexels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    const TexState before = TexState::take();
    GetParam().call();
    EXPECT_EQ(glGetError(), GetParam().expected);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_TRUE(TexState::take() == before);
    EXPECT_EQ(ctx().textures().binding2D(), name);
}

INSTANTIATE_TEST_SUITE_P(Cases, TexErrors, ::testing::ValuesIn(errorCases()),
                         [](const auto& p) { return std::string(p.param.name); });

// ---- Unpack / pack -----------------------------------------------------------------------

TEST_F(TexApi, UnpackAlignmentRowLengthSkipsRoundTrip) {
    // A 3x2 RGB image inside a 5-pixel-wide client image, skipping 1 row and 2 pixels,
    // rows aligned to 8 bytes (5 * 3 = 15 -> 16).
    std::vector<unsigned char> client(16 * 3, 0xEE);
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 3; ++i)
            for (int k = 0; k < 3; ++k)
                client[size_t((1 + j) * 16 + (2 + i) * 3 + k)] =
                    (unsigned char)(10 * (j * 3 + i) + k);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 5);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 3, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, client.data());
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    // Read back as RGBA with pack alignment 1 and a pack row length of 4 groups.
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 4);
    std::vector<unsigned char> out(4 * 4 * 2, 0x55);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    for (int j = 0; j < 2; ++j) {
        for (int i = 0; i < 3; ++i) {
            const unsigned char* p = &out[size_t((j * 4 + i) * 4)];
            EXPECT_EQ(p[0], 10 * (j * 3 + i));
            EXPECT_EQ(p[1], 10 * (j * 3 + i) + 1);
            EXPECT_EQ(p[2], 10 * (j * 3 + i) + 2);
            EXPECT_EQ(p[3], 255);  // RGB: alpha 1
        }
        EXPECT_EQ(out[size_t((j * 4 + 3) * 4)], 0x55);  // the row-length gap is untouched
    }
}

TEST_F(TexApi, PackedTypesSwapBytesAndFormats) {
    // 5_6_5: pure red, pure green; 4_4_4_4 with swapped bytes.
    const GLushort rgb565[2] = {0xF800, 0x07E0};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 1, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, rgb565);
    unsigned char out[8] = {};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    EXPECT_EQ(std::vector<int>(out, out + 8), (std::vector<int>{255, 0, 0, 255, 0, 255, 0, 255}));

    const GLushort rgba4 = 0x1234;  // r = 1, g = 2, b = 3, a = 4 (of 15)
    const GLushort swapped = GLushort((rgba4 >> 8) | (rgba4 << 8));
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, &swapped);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    EXPECT_EQ(std::vector<int>(out, out + 4), (std::vector<int>{17, 34, 51, 68}));
    // And back out as BGRA 8_8_8_8_REV (bytes B, G, R, A on little endian).
    GLuint packed = 0;
    glGetTexImage(GL_TEXTURE_2D, 0, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, &packed);
    EXPECT_EQ(packed, (68u << 24) | (17u << 16) | (34u << 8) | 51u);

    // Luminance: stored L, read back as R (G = B = 0, A = 1); from floats, rounded.
    const GLfloat lum[2] = {0.5f, 2.0f};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 2, 1, 0, GL_LUMINANCE, GL_FLOAT, lum);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    EXPECT_EQ(std::vector<int>(out, out + 8), (std::vector<int>{128, 0, 0, 255, 255, 0, 0, 255}));
    EXPECT_EQ(levelParam(0, GL_TEXTURE_LUMINANCE_SIZE), 8);
    EXPECT_EQ(levelParam(0, GL_TEXTURE_RED_SIZE), 0);
    EXPECT_EQ(levelParam(0, GL_TEXTURE_INTERNAL_FORMAT), GL_LUMINANCE);
    EXPECT_EQ(levelParam(5, GL_TEXTURE_INTERNAL_FORMAT), GL_RGBA);  // undefined level
    // Alpha from RGBA client data: only A is kept.
    const unsigned char rgba[4] = {10, 20, 30, 40};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    EXPECT_EQ(std::vector<int>(out, out + 4), (std::vector<int>{0, 0, 0, 40}));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(TexApi, SubImageAndBorderStripping) {
    std::vector<unsigned char> img(4 * 4 * 4, 0);
    for (size_t k = 0; k < img.size(); ++k) img[k] = (unsigned char)k;
    // A 4x4 image with a border of 1 stores its 2x2 inside.
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    EXPECT_EQ(levelParam(0, GL_TEXTURE_WIDTH), 4);
    EXPECT_EQ(levelParam(0, GL_TEXTURE_BORDER), 1);
    const auto& lv = ctx().textures().bound2D();
    EXPECT_FALSE(lv.has_value());  // default min filter needs mipmaps
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    auto s = ctx().textures().bound2D();
    ASSERT_TRUE(s.has_value());
    const sgl::TexLevel& l0 = s->image->level(0);
    ASSERT_EQ(l0.width, 2);
    EXPECT_EQ(l0.texel(0, 0)[0], img[(1 * 4 + 1) * 4]);
    const unsigned char px[4] = {1, 2, 3, 4};
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    s = ctx().textures().bound2D();
    EXPECT_EQ(s->image->level(0).texel(1, 0)[3], 4);
}

TEST_F(TexApi, ReadPixelsColourFormatsAndClipping) {
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    unsigned char rgba[4] = {};
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    EXPECT_EQ(std::vector<int>(rgba, rgba + 4), (std::vector<int>{51, 102, 153, 255}));
    unsigned char lum = 0;
    glReadPixels(1, 1, 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, &lum);
    EXPECT_EQ(lum, 255);  // R + G + B clamped
    GLfloat f[3] = {};
    glReadPixels(0, 0, 1, 1, GL_BGR, GL_FLOAT, f);
    EXPECT_FLOAT_EQ(f[0], 153 / 255.0f);
    EXPECT_FLOAT_EQ(f[2], 51 / 255.0f);
    // 3 RGB pixels per row, default pack alignment 4: rows of 12 bytes; the first column is
    // outside the framebuffer and stays untouched.
    std::vector<unsigned char> buf(12 * 2, 0xAB);
    glReadPixels(-1, 0, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, buf.data());
    EXPECT_EQ(buf[0], 0xAB);
    EXPECT_EQ(buf[3], 51);
    EXPECT_EQ(buf[12 + 3 + 2], 153);
    EXPECT_EQ(buf[9], 0xAB);  // the padding of row 0
    // Depth: 24 bits, cleared to 0.5.
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    GLuint zu = 0;
    glReadPixels(2, 2, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &zu);
    const GLuint key = 8388608u;  // round(0.5 * (2^24 - 1))
    EXPECT_EQ(zu, (key << 8) | (key >> 16));
    GLfloat zf = 0;
    glReadPixels(2, 2, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &zf);
    EXPECT_FLOAT_EQ(zf, float(8388608.0 / 16777215.0));
    GLushort zs = 0;
    glReadPixels(2, 2, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, &zs);
    EXPECT_EQ(zs, 0x8000);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// ---- Completeness, parameters, environment -----------------------------------------------

TEST_F(TexApi, MipmapCompletenessAndQueries) {
    const unsigned char t[16 * 4] = {};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    EXPECT_FALSE(ctx().textures().bound2D().has_value());  // level 2 missing
    glTexImage2D(GL_TEXTURE_2D, 2, GL_RGB, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    EXPECT_FALSE(ctx().textures().bound2D().has_value());  // internal format differs
    glTexImage2D(GL_TEXTURE_2D, 2, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    EXPECT_TRUE(ctx().textures().bound2D().has_value());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1);
    glTexImage2D(GL_TEXTURE_2D, 2, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    EXPECT_TRUE(ctx().textures().bound2D().has_value());  // level 2 beyond MAX_LEVEL
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2);
    EXPECT_FALSE(ctx().textures().bound2D().has_value());  // base > max

    const GLfloat border[4] = {-1.0f, 0.25f, 2.0f, 0.5f};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    GLfloat got[4] = {};
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, got);
    EXPECT_EQ(std::vector<float>(got, got + 4), (std::vector<float>{0.0f, 0.25f, 1.0f, 0.5f}));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT);
    EXPECT_EQ(texParam(GL_TEXTURE_WRAP_T), GL_MIRRORED_REPEAT);
    EXPECT_EQ(texParam(GL_TEXTURE_WRAP_S), GL_REPEAT);
    EXPECT_EQ(texParam(GL_TEXTURE_RESIDENT), GL_TRUE);

    const GLfloat env[4] = {0.5f, 1.5f, -0.5f, 1.0f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
    GLfloat e[4] = {};
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, e);
    EXPECT_EQ(std::vector<float>(e, e + 4), (std::vector<float>{0.5f, 1.0f, 0.0f, 1.0f}));
    EXPECT_EQ(ctx().textures().env().mode, GLenum(GL_BLEND));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(TexEnvFunction, Tables322And323) {
    using sgl::vec4;
    using sgl::gl::applyTexEnv;
    sgl::gl::TexEnvState env;
    const vec4 cf(0.5f, 0.25f, 1.0f, 0.5f);
    env.mode = GL_MODULATE;
    EXPECT_TRUE(applyTexEnv(env, GL_RGBA, cf, vec4(0.5f, 1, 0, 0.5f)) ==
                vec4(0.25f, 0.25f, 0, 0.25f));
    EXPECT_TRUE(applyTexEnv(env, GL_RGB, cf, vec4(0.5f, 1, 0, 1)) == vec4(0.25f, 0.25f, 0, 0.5f));
    EXPECT_TRUE(applyTexEnv(env, GL_ALPHA, cf, vec4(0, 0, 0, 0.5f)) == vec4(0.5f, 0.25f, 1, 0.25f));
    EXPECT_TRUE(applyTexEnv(env, GL_INTENSITY, cf, vec4(0.5f)) == vec4(0.25f, 0.125f, 0.5f, 0.25f));
    env.mode = GL_REPLACE;
    EXPECT_TRUE(applyTexEnv(env, GL_LUMINANCE, cf, vec4(0.75f, 0.75f, 0.75f, 1)) ==
                vec4(0.75f, 0.75f, 0.75f, 0.5f));
    EXPECT_TRUE(applyTexEnv(env, GL_LUMINANCE_ALPHA, cf, vec4(0.75f, 0.75f, 0.75f, 0.25f)) ==
                vec4(0.75f, 0.75f, 0.75f, 0.25f));
    env.mode = GL_DECAL;
    EXPECT_TRUE(applyTexEnv(env, GL_RGBA, cf, vec4(0, 0, 0, 0.25f)) ==
                vec4(0.375f, 0.1875f, 0.75f, 0.5f));
    EXPECT_TRUE(applyTexEnv(env, GL_LUMINANCE, cf, vec4(0.1f)) == cf);  // undefined: cf (Mesa)
    env.mode = GL_BLEND;
    env.color = vec4(1, 1, 1, 1);
    EXPECT_TRUE(applyTexEnv(env, GL_INTENSITY, cf, vec4(0.5f)) == vec4(0.75f, 0.625f, 1.0f, 0.75f));
    env.mode = GL_ADD;
    EXPECT_TRUE(applyTexEnv(env, GL_RGBA, cf, vec4(0.75f, 0.25f, 0.5f, 0.5f)) ==
                vec4(1.0f, 0.5f, 1.0f, 0.25f));
}

// ---- Display lists and mipmap generation -------------------------------------------------

TEST_F(TexApi, DisplayListRecordsTheImageNotThePointer) {
    unsigned char px[4] = {9, 8, 7, 6};
    glNewList(1, GL_COMPILE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glEndList();
    EXPECT_EQ(levelParam(0, GL_TEXTURE_WIDTH), 0);  // compiled, not executed
    px[0] = 99;
    glCallList(1);
    unsigned char out[4] = {};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    EXPECT_EQ(out[0], 9);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(TexApi, GluBuild2DMipmapsChainAndGenerateMipmap) {
    std::vector<unsigned char> img(6 * 5 * 3, 200);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of 18 bytes
    EXPECT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 6, 5, GL_RGB, GL_UNSIGNED_BYTE, img.data()),
              0);
    EXPECT_EQ(levelParam(0, GL_TEXTURE_WIDTH), 8);  // 6 -> 8, 5 -> 4
    EXPECT_EQ(levelParam(0, GL_TEXTURE_HEIGHT), 4);
    EXPECT_EQ(levelParam(3, GL_TEXTURE_WIDTH), 1);
    EXPECT_EQ(levelParam(3, GL_TEXTURE_HEIGHT), 1);
    EXPECT_TRUE(ctx().textures().bound2D().has_value());
    unsigned char out[4] = {};
    glGetTexImage(GL_TEXTURE_2D, 3, GL_RGBA, GL_UNSIGNED_BYTE, out);
    EXPECT_EQ(out[1], 200);  // a uniform image stays uniform
    EXPECT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 0, 5, GL_RGB, GL_UNSIGNED_BYTE, img.data()),
              GLU_INVALID_VALUE);
    EXPECT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 2, 2, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4,
                                img.data()),
              GLU_INVALID_OPERATION);

    // gluScaleImage (values checked against Mesa's libGLU 9.0): enlarging boxes one input
    // texel wide around each output centre, wrapping around at the edges; halving averages
    // with rounding.
    const unsigned char ramp[2] = {0, 255};
    unsigned char up[4] = {};
    EXPECT_EQ(gluScaleImage(GL_LUMINANCE, 2, 1, GL_UNSIGNED_BYTE, ramp, 4, 1, GL_UNSIGNED_BYTE, up),
              0);
    EXPECT_EQ(up[0], 64);  // 0.75 * 0 + 0.25 * 255 (the wrapped neighbour)
    EXPECT_EQ(up[3], 191);
    const unsigned char four[4] = {10, 11, 20, 21};
    unsigned char one = 0;
    EXPECT_EQ(
        gluScaleImage(GL_LUMINANCE, 2, 2, GL_UNSIGNED_BYTE, four, 1, 1, GL_UNSIGNED_BYTE, &one), 0);
    EXPECT_EQ(one, 15);  // (10 + 11 + 20 + 21) * 257 / 4 rounded, >> 8

    GLuint t2 = 0;
    glGenTextures(1, &t2);
    glBindTexture(GL_TEXTURE_2D, t2);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    std::vector<unsigned char> rgba(4 * 4 * 4, 60);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    EXPECT_EQ(levelParam(2, GL_TEXTURE_WIDTH), 1);
    EXPECT_TRUE(ctx().textures().bound2D().has_value());
    glGetTexImage(GL_TEXTURE_2D, 2, GL_RGBA, GL_UNSIGNED_BYTE, out);
    EXPECT_EQ(out[0], 60);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
