// SPDX-License-Identifier: MIT
// The texture and pixel-transfer C entry points (exact <GL/gl.h> signatures): texture
// objects, images, parameters, the texture environment, glPixelStore, glReadPixels and
// glGetTexImage. Commands that display lists compile (GL 1.5 §5.4) go through command(); a
// client image is unpacked with the unpack modes current at call time and the unpacked copy
// is what a list records. Queries, names and pixel store go through immediate().
#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "gl/dispatch.h"
#include "gl/pixel_transfer.h"
#include "gl/texture.h"

using sgl::vec4;
using sgl::gl::Context;
using sgl::gl::PixelUse;

namespace {

using Image = std::shared_ptr<const std::vector<vec4>>;

void report(Context& c, GLenum e) {
    if (e != GL_NO_ERROR) c.setError(e);
}
/// GL 1.5 §2.6.3: these commands are INVALID_OPERATION between glBegin and glEnd.
bool outside(Context& c) {
    if (!c.insideBeginEnd()) return true;
    c.setError(GL_INVALID_OPERATION);
    return false;
}

/// Unpacks a client image now (nullptr for a null pointer, an empty image or a bad
/// format/type, whose errors the command reports when it executes). Callers validate the
/// other arguments first: a rejected call must not read the client's memory.
Image unpackNow(GLsizei width, GLsizei height, GLenum format, GLenum type, const void* pixels) {
    Context* c = sgl::gl::currentContext();
    if (!c || !pixels || width <= 0 || height <= 0) return nullptr;
    if (sgl::gl::checkFormatType(format, type, PixelUse::TexImage) != GL_NO_ERROR) return nullptr;
    auto img = std::make_shared<std::vector<vec4>>(size_t(width) * size_t(height));
    sgl::gl::unpackRGBA(c->pixelStore().unpack, width, height, format, type, pixels, img->data());
    return img;
}

/// glTexImage2D's image: unpacked only when the (state-independent) arguments are valid.
Image unpackTexImage(GLenum target, GLint level, GLint internalFormat, GLsizei width,
                     GLsizei height, GLint border, GLenum format, GLenum type, const void* pixels) {
    Context* c = sgl::gl::currentContext();
    if (!c || target == GL_PROXY_TEXTURE_2D ||
        c->textures().checkTexImage2D(target, level, internalFormat, width, height, border))
        return nullptr;
    return unpackNow(width, height, format, type, pixels);
}

/// glTexSubImage2D's image: outside list compilation the region is checked against the
/// bound texture first; while compiling, the level may not exist yet, so the w x h image the
/// caller declared is read.
Image unpackSubImage(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                     GLsizei height, GLenum format, GLenum type, const void* pixels) {
    Context* c = sgl::gl::currentContext();
    if (!c) return nullptr;
    if (!c->compilingList() &&
        c->textures().checkTexSubImage2D(target, level, xoffset, yoffset, width, height))
        return nullptr;
    return unpackNow(width, height, format, type, pixels);
}

/// Framebuffer pixels (x, y) .. (x + w, y + h) as RGBA; outside the buffer reads 0.
std::shared_ptr<std::vector<vec4>> readFramebuffer(Context& c, GLint x, GLint y, GLsizei w,
                                                   GLsizei h) {
    auto img = std::make_shared<std::vector<vec4>>(size_t(w) * size_t(h), vec4(0, 0, 0, 0));
    const sgl::Framebuffer* fb = c.framebuffer();
    if (!fb) return img;
    for (int j = 0; j < h; ++j) {
        const int64_t py = int64_t(y) + j;
        if (py < 0 || py >= fb->height()) continue;
        for (int i = 0; i < w; ++i) {
            const int64_t px = int64_t(x) + i;
            if (px < 0 || px >= fb->width()) continue;
            const uint8_t* p = fb->color(int(px), int(py));
            (*img)[size_t(j) * size_t(w) + size_t(i)] =
                vec4(p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, p[3] / 255.0f);
        }
    }
    return img;
}

/// GL 1.5 table 2.9: a signed integer colour component to float.
double intToColor(GLint v) { return (2.0 * double(v) + 1.0) / 4294967295.0; }
GLint colorToInt(double c) {
    return GLint(std::clamp(std::nearbyint(c * 2147483647.0), -2147483648.0, 2147483647.0));
}
GLint roundToInt(double v) {
    if (!(v == v)) return 0;
    return GLint(std::clamp(std::nearbyint(v), -2147483648.0, 2147483647.0));
}

int texParamCount(GLenum pname) { return pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1; }
int texEnvCount(GLenum pname) { return pname == GL_TEXTURE_ENV_COLOR ? 4 : 1; }

void texParameter(GLenum target, GLenum pname, const double* v, int count) {
    const double c[4] = {v[0], count > 1 ? v[1] : 0, count > 2 ? v[2] : 0, count > 3 ? v[3] : 0};
    sgl::gl::command([=](Context& ctx) {
        if (outside(ctx)) report(ctx, ctx.textures().texParameter(target, pname, c, count));
    });
}
void texEnv(GLenum target, GLenum pname, const double* v, int count) {
    const double c[4] = {v[0], count > 1 ? v[1] : 0, count > 2 ? v[2] : 0, count > 3 ? v[3] : 0};
    sgl::gl::command([=](Context& ctx) {
        if (outside(ctx)) report(ctx, ctx.textures().texEnv(target, pname, c, count));
    });
}

/// The (x, y) depth at a pixel as 32-bit unsigned (high bits replicated like Mesa's Z16/Z24
/// unpack) and as [0, 1].
uint32_t depthAsUint(const sgl::Framebuffer& fb, int x, int y) {
    const uint32_t key = fb.depthKey(x, y);
    switch (fb.depthFormat()) {
        case sgl::DepthFormat::D16:
            return (key << 16) | key;
        case sgl::DepthFormat::D24S8:
            return (key << 8) | (key >> 16);
        case sgl::DepthFormat::D32F:
            return uint32_t(std::nearbyint(std::clamp(fb.depth(x, y), 0.0, 1.0) * 4294967295.0));
        case sgl::DepthFormat::None:
            return 0;
    }
    return 0;
}

}  // namespace

extern "C" {

// ---- Texture objects ---------------------------------------------------------------------

void GLAPIENTRY glGenTextures(GLsizei n, GLuint* textures) {
    sgl::gl::immediate([&](Context& c) {
        if (outside(c)) report(c, c.textures().genTextures(n, textures));
    });
}
void GLAPIENTRY glDeleteTextures(GLsizei n, const GLuint* textures) {
    sgl::gl::immediate([&](Context& c) {
        if (outside(c)) report(c, c.textures().deleteTextures(n, textures));
    });
}
GLboolean GLAPIENTRY glIsTexture(GLuint texture) {
    return sgl::gl::immediate(
        [&](Context& c) -> GLboolean {
            if (!outside(c)) return GL_FALSE;
            return c.textures().isTexture(texture) ? GL_TRUE : GL_FALSE;
        },
        GLboolean(GL_FALSE));
}
void GLAPIENTRY glBindTexture(GLenum target, GLuint texture) {
    sgl::gl::command([=](Context& c) {
        if (outside(c)) report(c, c.textures().bindTexture(target, texture));
    });
}
void GLAPIENTRY glPrioritizeTextures(GLsizei n, const GLuint* textures,
                                     const GLclampf* priorities) {
    if (n < 0 || !textures || !priorities) {
        sgl::gl::command([=](Context& c) {
            if (outside(c) && n < 0) c.setError(GL_INVALID_VALUE);
        });
        return;
    }
    const std::vector<GLuint> names(textures, textures + n);
    const std::vector<GLclampf> prio(priorities, priorities + n);
    sgl::gl::command([=](Context& c) {
        if (outside(c))
            report(c, c.textures().prioritizeTextures(GLsizei(names.size()), names.data(),
                                                      prio.data()));
    });
}
GLboolean GLAPIENTRY glAreTexturesResident(GLsizei n, const GLuint* textures,
                                           GLboolean* residences) {
    return sgl::gl::immediate(
        [&](Context& c) -> GLboolean {
            if (!outside(c)) return GL_FALSE;
            bool all = false;
            report(c, c.textures().areTexturesResident(n, textures, residences, &all));
            return all ? GL_TRUE : GL_FALSE;
        },
        GLboolean(GL_FALSE));
}

// ---- Images ------------------------------------------------------------------------------

void GLAPIENTRY glTexImage2D(GLenum target, GLint level, GLint internalFormat, GLsizei width,
                             GLsizei height, GLint border, GLenum format, GLenum type,
                             const GLvoid* pixels) {
    const Image img =
        unpackTexImage(target, level, internalFormat, width, height, border, format, type, pixels);
    sgl::gl::command([=](Context& c) {
        if (!outside(c)) return;
        sgl::gl::TextureManager& t = c.textures();
        const GLenum e = t.checkTexImage2D(target, level, internalFormat, width, height, border);
        if (e == GL_INVALID_ENUM) return c.setError(e);  // the target first
        if (GLenum f = sgl::gl::checkFormatType(format, type, PixelUse::TexImage))
            return c.setError(f);
        if (e != GL_NO_ERROR) return c.setError(e);
        report(c, t.texImage2D(target, level, internalFormat, width, height, border,
                               img ? img->data() : nullptr));
    });
}

void GLAPIENTRY glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                GLsizei width, GLsizei height, GLenum format, GLenum type,
                                const GLvoid* pixels) {
    const Image img =
        unpackSubImage(target, level, xoffset, yoffset, width, height, format, type, pixels);
    sgl::gl::command([=](Context& c) {
        if (!outside(c)) return;
        sgl::gl::TextureManager& t = c.textures();
        if (target != GL_TEXTURE_2D) return c.setError(GL_INVALID_ENUM);
        if (GLenum f = sgl::gl::checkFormatType(format, type, PixelUse::TexImage))
            return c.setError(f);
        report(c, t.texSubImage2D(target, level, xoffset, yoffset, width, height,
                                  img ? img->data() : nullptr));
    });
}

void GLAPIENTRY glCopyTexImage2D(GLenum target, GLint level, GLenum internalFormat, GLint x,
                                 GLint y, GLsizei width, GLsizei height, GLint border) {
    sgl::gl::command([=](Context& c) {
        if (!outside(c)) return;
        if (target == GL_PROXY_TEXTURE_2D) return c.setError(GL_INVALID_ENUM);
        sgl::gl::TextureManager& t = c.textures();
        if (GLenum e =
                t.checkTexImage2D(target, level, GLint(internalFormat), width, height, border))
            return c.setError(e);
        const auto img = readFramebuffer(c, x, y, width, height);
        report(c, t.texImage2D(target, level, GLint(internalFormat), width, height, border,
                               img->data()));
    });
}

void GLAPIENTRY glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                    GLint x, GLint y, GLsizei width, GLsizei height) {
    sgl::gl::command([=](Context& c) {
        if (!outside(c)) return;
        sgl::gl::TextureManager& t = c.textures();
        if (GLenum e = t.checkTexSubImage2D(target, level, xoffset, yoffset, width, height))
            return c.setError(e);
        const auto img = readFramebuffer(c, x, y, width, height);
        report(c, t.texSubImage2D(target, level, xoffset, yoffset, width, height, img->data()));
    });
}

void GLAPIENTRY glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type,
                              GLvoid* pixels) {
    sgl::gl::immediate([&](Context& c) {
        if (!outside(c)) return;
        if (target != GL_TEXTURE_2D) return c.setError(GL_INVALID_ENUM);
        if (level < 0 || level > sgl::gl::MaxTextureLevel) return c.setError(GL_INVALID_VALUE);
        if (GLenum f = sgl::gl::checkFormatType(format, type, PixelUse::GetTexImage))
            return c.setError(f);
        int w = 0, h = 0;
        std::vector<vec4> rgba;
        if (!c.textures().readLevel(level, &w, &h, &rgba)) return;
        sgl::gl::packRGBA(c.pixelStore().pack, w, h, format, type, rgba.data(),
                          /*luminanceIsSum=*/false, pixels);
    });
}

// ---- Parameters --------------------------------------------------------------------------

void GLAPIENTRY glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
    const double v = param;
    texParameter(target, pname, &v, 1);
}
void GLAPIENTRY glTexParameteri(GLenum target, GLenum pname, GLint param) {
    const double v = param;
    texParameter(target, pname, &v, 1);
}
void GLAPIENTRY glTexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
    if (!params) return;
    double v[4] = {};
    const int n = texParamCount(pname);
    for (int k = 0; k < n; ++k) v[k] = params[k];
    texParameter(target, pname, v, n == 4 ? 4 : 1);
}
void GLAPIENTRY glTexParameteriv(GLenum target, GLenum pname, const GLint* params) {
    if (!params) return;
    double v[4] = {};
    const int n = texParamCount(pname);
    for (int k = 0; k < n; ++k) v[k] = n == 4 ? intToColor(params[k]) : double(params[k]);
    texParameter(target, pname, v, n == 4 ? 4 : 1);
}
void GLAPIENTRY glGetTexParameterfv(GLenum target, GLenum pname, GLfloat* params) {
    sgl::gl::immediate([&](Context& c) {
        if (!outside(c)) return;
        double v[4];
        int n = 0;
        bool color = false;
        if (GLenum e = c.textures().getTexParameter(target, pname, v, &n, &color))
            return c.setError(e);
        for (int k = 0; k < n; ++k) params[k] = GLfloat(v[k]);
    });
}
void GLAPIENTRY glGetTexParameteriv(GLenum target, GLenum pname, GLint* params) {
    sgl::gl::immediate([&](Context& c) {
        if (!outside(c)) return;
        double v[4];
        int n = 0;
        bool color = false;
        if (GLenum e = c.textures().getTexParameter(target, pname, v, &n, &color))
            return c.setError(e);
        for (int k = 0; k < n; ++k) params[k] = color ? colorToInt(v[k]) : roundToInt(v[k]);
    });
}
void GLAPIENTRY glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint* params) {
    sgl::gl::immediate([&](Context& c) {
        if (outside(c)) report(c, c.textures().getTexLevelParameter(target, level, pname, params));
    });
}
void GLAPIENTRY glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname,
                                         GLfloat* params) {
    sgl::gl::immediate([&](Context& c) {
        if (!outside(c)) return;
        GLint v = 0;
        if (GLenum e = c.textures().getTexLevelParameter(target, level, pname, &v))
            return c.setError(e);
        params[0] = GLfloat(v);
    });
}

// ---- Texture environment -----------------------------------------------------------------

void GLAPIENTRY glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
    const double v = param;
    texEnv(target, pname, &v, 1);
}
void GLAPIENTRY glTexEnvi(GLenum target, GLenum pname, GLint param) {
    const double v = param;
    texEnv(target, pname, &v, 1);
}
void GLAPIENTRY glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
    if (!params) return;
    double v[4] = {};
    const int n = texEnvCount(pname);
    for (int k = 0; k < n; ++k) v[k] = params[k];
    texEnv(target, pname, v, n);
}
void GLAPIENTRY glTexEnviv(GLenum target, GLenum pname, const GLint* params) {
    if (!params) return;
    double v[4] = {};
    const int n = texEnvCount(pname);
    for (int k = 0; k < n; ++k) v[k] = n == 4 ? intToColor(params[k]) : double(params[k]);
    texEnv(target, pname, v, n);
}
void GLAPIENTRY glGetTexEnvfv(GLenum target, GLenum pname, GLfloat* params) {
    sgl::gl::immediate([&](Context& c) {
        if (!outside(c)) return;
        double v[4];
        int n = 0;
        bool color = false;
        if (GLenum e = c.textures().getTexEnv(target, pname, v, &n, &color)) return c.setError(e);
        for (int k = 0; k < n; ++k) params[k] = GLfloat(v[k]);
    });
}
void GLAPIENTRY glGetTexEnviv(GLenum target, GLenum pname, GLint* params) {
    sgl::gl::immediate([&](Context& c) {
        if (!outside(c)) return;
        double v[4];
        int n = 0;
        bool color = false;
        if (GLenum e = c.textures().getTexEnv(target, pname, v, &n, &color)) return c.setError(e);
        for (int k = 0; k < n; ++k) params[k] = color ? colorToInt(v[k]) : roundToInt(v[k]);
    });
}

// ---- Pixel store and read-back -----------------------------------------------------------

void GLAPIENTRY glPixelStoref(GLenum pname, GLfloat param) {
    sgl::gl::immediate([&](Context& c) {
        if (outside(c)) report(c, c.pixelStore().set(pname, double(param)));
    });
}
void GLAPIENTRY glPixelStorei(GLenum pname, GLint param) {
    sgl::gl::immediate([&](Context& c) {
        if (outside(c)) report(c, c.pixelStore().set(pname, double(param)));
    });
}

void GLAPIENTRY glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                             GLenum type, GLvoid* pixels) {
    sgl::gl::immediate([&](Context& c) {
        if (!outside(c)) return;
        if (width < 0 || height < 0) return c.setError(GL_INVALID_VALUE);
        if (GLenum f = sgl::gl::checkFormatType(format, type, PixelUse::ReadPixels))
            return c.setError(f);
        const sgl::Framebuffer* fb = c.framebuffer();
        if (!fb) return;
        if (format == GL_DEPTH_COMPONENT && fb->depthFormat() == sgl::DepthFormat::None)
            return c.setError(GL_INVALID_OPERATION);
        // Only pixels inside the framebuffer are written (the rest are undefined in GL;
        // Mesa leaves them untouched): pack the clipped rectangle at its place.
        const int64_t x0 = std::max<int64_t>(x, 0), y0 = std::max<int64_t>(y, 0);
        const int64_t x1 = std::min<int64_t>(int64_t(x) + width, fb->width());
        const int64_t y1 = std::min<int64_t>(int64_t(y) + height, fb->height());
        if (x1 <= x0 || y1 <= y0 || !pixels) return;
        sgl::gl::PixelStoreModes m = c.pixelStore().pack;
        if (m.rowLength == 0) m.rowLength = width;
        m.skipPixels += int(x0 - x);
        m.skipRows += int(y0 - y);
        const int w = int(x1 - x0), h = int(y1 - y0);
        if (format == GL_DEPTH_COMPONENT) {
            std::vector<double> z(size_t(w) * size_t(h));
            std::vector<uint32_t> zu(z.size());
            for (int j = 0; j < h; ++j)
                for (int i = 0; i < w; ++i) {
                    const int px = int(x0) + i, py = int(y0) + j;
                    z[size_t(j) * size_t(w) + size_t(i)] = fb->depth(px, py);
                    zu[size_t(j) * size_t(w) + size_t(i)] = depthAsUint(*fb, px, py);
                }
            sgl::gl::packDepth(m, w, h, type, z.data(), zu.data(), pixels);
            return;
        }
        std::vector<vec4> rgba(size_t(w) * size_t(h));
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
                const uint8_t* p = fb->color(int(x0) + i, int(y0) + j);
                rgba[size_t(j) * size_t(w) + size_t(i)] =
                    vec4(p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, p[3] / 255.0f);
            }
        sgl::gl::packRGBA(m, w, h, format, type, rgba.data(), /*luminanceIsSum=*/true, pixels);
    });
}

}  // extern "C"
