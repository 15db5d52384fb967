// SPDX-License-Identifier: MIT
// GLU image scaling and mipmap building (GLU 1.3 §3.1-3.2): gluScaleImage,
// gluBuild2DMipmaps and gluBuild2DMipmapLevels, with the results of Mesa's libGLU 9.0 as
// far as observed (written from its behaviour, not its code):
//  - gluBuild2DMipmaps rounds each dimension to a power of two by its two leading bits
//    (binary 11... rounds up, 10... down: 3 -> 4, 5 -> 4, 6 -> 8), halving both while level 0
//    exceeds GL_MAX_TEXTURE_SIZE, then scales the image to that size by an area-weighted box
//    filter whose result is truncated, and builds each next level by 2x2 averaging with
//    rounding ((a + b + c + d + 2) / 4; a 1-texel-wide level averages pairs, truncated);
//  - gluScaleImage works on 16-bit components (a byte v as v * 257), box-filters with
//    rounding (+0.5) and returns bytes as the high 8 bits.
// Integer work applies to GL_UNSIGNED_BYTE images; other types are filtered in float.
// Images go to GL through glTexImage2D as GL_RGBA (unpack modes reset meanwhile, as libGLU
// does), so display lists and GL errors behave as for the application's own calls.
#include <GL/gl.h>
#include <GL/glu.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "gl/context.h"
#include "gl/pixel_transfer.h"
#include "gl/texture.h"

using sgl::vec4;
using sgl::gl::Context;

namespace {

GLint gluError(GLenum glError) {
    if (glError == GL_INVALID_ENUM) return GLU_INVALID_ENUM;
    if (glError == GL_INVALID_OPERATION) return GLU_INVALID_OPERATION;
    return glError == GL_NO_ERROR ? 0 : GLU_INVALID_VALUE;
}

/// libGLU's power of two for a size: the two leading bits decide (11 rounds up).
int nearestPower(int v) {
    int p = 1;
    while (v > 1) {
        if (v == 3) return p * 4;
        v >>= 1, p *= 2;
    }
    return p;
}

int floorLog2(int v) {
    int r = 0;
    while (v > 1) v >>= 1, ++r;
    return r;
}

/// An image of RGBA components in some integer or float domain.
struct Img {
    int w = 0, h = 0;
    std::vector<float> v;  ///< 4 per pixel, row 0 first
    float* at(int x, int y) { return &v[(size_t(y) * size_t(w) + size_t(x)) * 4]; }
    const float* at(int x, int y) const { return &v[(size_t(y) * size_t(w) + size_t(x)) * 4]; }
};

Img makeImg(int w, int h) {
    Img r;
    r.w = w, r.h = h;
    r.v.assign(size_t(w) * size_t(h) * 4, 0.0f);
    return r;
}

/// 2x2 (or 2x1 for a one-wide image) averaging. Integer domains round 2x2 and truncate 2x1.
Img halve(const Img& in, bool integer) {
    const int w = std::max(1, in.w / 2), h = std::max(1, in.h / 2);
    Img out = makeImg(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = 0; k < 4; ++k) {
                float r;
                if (in.w == 1 || in.h == 1) {
                    const int x0 = in.w == 1 ? 0 : 2 * x, y0 = in.h == 1 ? 0 : 2 * y;
                    const int x1 = in.w == 1 ? 0 : 2 * x + 1, y1 = in.h == 1 ? 0 : 2 * y + 1;
                    const float s = in.at(x0, y0)[k] + in.at(x1, y1)[k];
                    r = integer ? std::floor(s / 2.0f) : s * 0.5f;
                } else {
                    const float s = in.at(2 * x, 2 * y)[k] + in.at(2 * x + 1, 2 * y)[k] +
                                    in.at(2 * x, 2 * y + 1)[k] + in.at(2 * x + 1, 2 * y + 1)[k];
                    r = integer ? std::floor((s + 2.0f) / 4.0f) : s * 0.25f;
                }
                out.at(x, y)[k] = r;
            }
    return out;
}

/// gluBuild2DMipmaps' scaling: each output texel averages the input over its box (of
/// convx x convy input texels, edges accumulated in float as the library does), truncated
/// in the integer domain.
Img scaleForMipmaps(const Img& in, int w, int h, bool integer) {
    if (in.w == 2 * w && in.h == 2 * h) return halve(in, integer);
    Img out = makeImg(w, h);
    const float convy = float(in.h) / float(h), convx = float(in.w) / float(w);
    const int cyi = int(std::floor(convy)), cxi = int(std::floor(convx));
    const float cyf = convy - float(cyi), cxf = convx - float(cxi);
    const float area = convx * convy;
    int lowYi = 0, highYi = cyi;
    float lowYf = 0.0f, highYf = cyf;
    for (int i = 0; i < h; ++i) {
        highYi = std::min(highYi, in.h - 1);
        int lowXi = 0, highXi = cxi;
        float lowXf = 0.0f, highXf = cxf;
        for (int j = 0; j < w; ++j) {
            const int hx = std::min(highXi, in.w - 1);
            float total[4] = {0, 0, 0, 0};
            for (int r = lowYi; r <= highYi; ++r) {
                float yw = 1.0f;
                if (r == lowYi && r == highYi) {
                    yw = highYf - lowYf;
                } else if (r == lowYi) {
                    yw = 1.0f - lowYf;
                } else if (r == highYi) {
                    yw = highYf;
                }
                for (int c = lowXi; c <= hx; ++c) {
                    float xw = 1.0f;
                    if (c == lowXi && c == hx) {
                        xw = highXf - lowXf;
                    } else if (c == lowXi) {
                        xw = 1.0f - lowXf;
                    } else if (c == hx) {
                        xw = highXf;
                    }
                    const float p = xw * yw;
                    if (p == 0.0f) continue;
                    const float* t = in.at(c, r);
                    for (int k = 0; k < 4; ++k) total[k] += t[k] * p;
                }
            }
            for (int k = 0; k < 4; ++k) {
                const float v = total[k] / area;
                out.at(j, i)[k] = integer ? std::floor(v) : v;
            }
            lowXi = highXi, lowXf = highXf;
            highXi += cxi, highXf += cxf;
            if (highXf > 1.0f) highXf -= 1.0f, ++highXi;
        }
        lowYi = highYi, lowYf = highYf;
        highYi += cyi, highYf += cyf;
        if (highYf > 1.0f) highYf -= 1.0f, ++highYi;
    }
    return out;
}

/// gluScaleImage's box filter (16-bit domain, rounded): output texel centres mapped onto
/// the input, boxes of the output texel's size when shrinking and of one input texel when
/// enlarging; input indices wrap around.
Img scaleImage(const Img& in, int w, int h) {
    if (in.w == 2 * w && in.h == 2 * h) return halve(in, true);
    Img out = makeImg(w, h);
    const float convy = float(in.h) / float(h), convx = float(in.w) / float(w);
    for (int i = 0; i < h; ++i) {
        const float y = convy * (float(i) + 0.5f);
        const float hy = in.h > h ? convy * 0.5f : 0.5f;
        const float lowy = y - hy, highy = y + hy;
        for (int j = 0; j < w; ++j) {
            const float x = convx * (float(j) + 0.5f);
            const float hx = in.w > w ? convx * 0.5f : 0.5f;
            const float lowx = x - hx, highx = x + hx;
            float total[4] = {0, 0, 0, 0}, area = 0.0f;
            for (float yy = lowy; yy < highy;) {
                const int yi = int(std::floor(yy));
                const float yp = std::min(highy, float(yi + 1)) - yy;
                const int yIndex = ((yi % in.h) + in.h) % in.h;
                for (float xx = lowx; xx < highx;) {
                    const int xi = int(std::floor(xx));
                    const float xp = std::min(highx, float(xi + 1)) - xx;
                    const int xIndex = ((xi % in.w) + in.w) % in.w;
                    const float p = xp * yp;
                    area += p;
                    const float* t = in.at(xIndex, yIndex);
                    for (int k = 0; k < 4; ++k) total[k] += t[k] * p;
                    xx = float(xi + 1);
                }
                yy = float(yi + 1);
            }
            for (int k = 0; k < 4; ++k)
                out.at(j, i)[k] = std::min(65535.0f, std::floor((total[k] + 0.5f) / area));
        }
    }
    return out;
}

/// Unpacks the client image with the current unpack modes into RGBA floats in [0, 1].
std::vector<vec4> unpack(Context& c, int w, int h, GLenum format, GLenum type, const void* data) {
    std::vector<vec4> rgba(size_t(w) * size_t(h));
    sgl::gl::unpackRGBA(c.pixelStore().unpack, w, h, format, type, data, rgba.data());
    return rgba;
}

/// Uploads one level through the GL entry point, as GL_RGBA of bytes (integer domain) or
/// floats, with default unpack modes.
void upload(Context& c, GLenum target, GLint level, GLint internalFormat, const Img& img,
            bool integer) {
    const sgl::gl::PixelStoreModes saved = c.pixelStore().unpack;
    c.pixelStore().unpack = sgl::gl::PixelStoreModes{};
    if (integer) {
        std::vector<GLubyte> bytes(img.v.size());
        for (size_t k = 0; k < bytes.size(); ++k)
            bytes[k] = GLubyte(std::clamp(img.v[k], 0.0f, 255.0f));
        glTexImage2D(target, level, internalFormat, img.w, img.h, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     bytes.data());
    } else {
        glTexImage2D(target, level, internalFormat, img.w, img.h, 0, GL_RGBA, GL_FLOAT,
                     img.v.data());
    }
    c.pixelStore().unpack = saved;
}

GLint build2D(GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLenum format,
              GLenum type, GLint userLevel, GLint baseLevel, GLint maxLevel, const void* data,
              bool checkLevels) {
    Context* c = sgl::gl::currentContext();
    if (!c) return GLU_INVALID_OPERATION;
    if (GLint e = gluError(sgl::gl::checkFormatType(format, type, sgl::gl::PixelUse::TexImage)))
        return e;
    if (width < 1 || height < 1) return GLU_INVALID_VALUE;
    int w2 = nearestPower(width), h2 = nearestPower(height);
    while (w2 > sgl::gl::MaxTextureSize || h2 > sgl::gl::MaxTextureSize)
        w2 = std::max(1, w2 / 2), h2 = std::max(1, h2 / 2);
    const int levels = floorLog2(std::max(w2, h2));
    if (checkLevels && (userLevel < 0 || baseLevel < userLevel || maxLevel < baseLevel ||
                        maxLevel > userLevel + levels))
        return GLU_INVALID_VALUE;
    if (!checkLevels) userLevel = baseLevel = 0, maxLevel = levels;

    const bool integer = type == GL_UNSIGNED_BYTE;
    const std::vector<vec4> rgba = unpack(*c, width, height, format, type, data);
    Img img = makeImg(width, height);
    for (size_t k = 0; k < rgba.size(); ++k)
        for (int ch = 0; ch < 4; ++ch)
            img.v[k * 4 + size_t(ch)] =
                integer ? std::nearbyint(rgba[k][ch] * 255.0f) : rgba[k][ch];
    if (width != w2 || height != h2) img = scaleForMipmaps(img, w2, h2, integer);
    for (int level = userLevel; level <= userLevel + levels; ++level) {
        if (level >= baseLevel && level <= maxLevel)
            upload(*c, target, level, internalFormat, img, integer);
        if (img.w == 1 && img.h == 1) break;
        img = halve(img, integer);
    }
    return 0;
}

}  // namespace

extern "C" {

GLint GLAPIENTRY gluScaleImage(GLenum format, GLsizei wIn, GLsizei hIn, GLenum typeIn,
                               const void* dataIn, GLsizei wOut, GLsizei hOut, GLenum typeOut,
                               GLvoid* dataOut) {
    Context* c = sgl::gl::currentContext();
    if (!c) return GLU_INVALID_OPERATION;
    if (wIn < 0 || hIn < 0 || wOut < 0 || hOut < 0) return GLU_INVALID_VALUE;
    using sgl::gl::PixelUse;
    if (GLint e = gluError(sgl::gl::checkFormatType(format, typeIn, PixelUse::TexImage))) return e;
    if (GLint e = gluError(sgl::gl::checkFormatType(format, typeOut, PixelUse::TexImage))) return e;
    if (wIn == 0 || hIn == 0 || wOut == 0 || hOut == 0 || !dataIn || !dataOut) return 0;
    const std::vector<vec4> rgba = unpack(*c, wIn, hIn, format, typeIn, dataIn);
    Img in = makeImg(wIn, hIn);
    for (size_t k = 0; k < rgba.size(); ++k)
        for (int ch = 0; ch < 4; ++ch)
            in.v[k * 4 + size_t(ch)] =
                std::nearbyint(std::clamp(rgba[k][ch], 0.0f, 1.0f) * 65535.0f);
    const Img out = scaleImage(in, wOut, hOut);
    const bool bytes = typeOut == GL_UNSIGNED_BYTE || typeOut == GL_BYTE;
    std::vector<vec4> res(size_t(wOut) * size_t(hOut));
    for (size_t k = 0; k < res.size(); ++k)
        for (int ch = 0; ch < 4; ++ch) {
            const float v = out.v[k * 4 + size_t(ch)];
            res[k][ch] = bytes ? float(int(v) >> 8) / 255.0f : v / 65535.0f;
        }
    sgl::gl::packRGBA(c->pixelStore().pack, wOut, hOut, format, typeOut, res.data(),
                      /*luminanceIsSum=*/false, dataOut);
    return 0;
}

GLint GLAPIENTRY gluBuild2DMipmaps(GLenum target, GLint internalFormat, GLsizei width,
                                   GLsizei height, GLenum format, GLenum type, const void* data) {
    return build2D(target, internalFormat, width, height, format, type, 0, 0, 0, data, false);
}

GLint GLAPIENTRY gluBuild2DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width,
                                        GLsizei height, GLenum format, GLenum type, GLint level,
                                        GLint base, GLint max, const void* data) {
    return build2D(target, internalFormat, width, height, format, type, level, base, max, data,
                   true);
}

}  // extern "C"
