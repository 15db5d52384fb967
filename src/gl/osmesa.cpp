// SPDX-License-Identifier: MIT
// The OSMesa-compatible context API (<GL/osmesa.h>): create a context, make it current on a
// caller's RGBA8 buffer, destroy it. Only OSMESA_RGBA with GL_UNSIGNED_BYTE and the default
// OSMESA_Y_UP (row 0 at the bottom) are supported so far. TODO(#4): OSMesaPixelStore,
// OSMesaCreateContextAttribs, OSMesaGetIntegerv, OSMesaGetDepthBuffer/ColorBuffer,
// OSMesaGetProcAddress, share lists.
#include <GL/osmesa.h>

#include <new>

#include "gl/context.h"

/// The opaque OSMesaContext of <GL/osmesa.h>.
struct osmesa_context {
    sgl::gl::Context gl;
    sgl::DepthFormat depth = sgl::DepthFormat::None;
};

namespace {

/// depthBits as OSMesaCreateContextExt takes them: 0 none, <= 16 D16, <= 24 D24S8, else D32F.
sgl::DepthFormat depthFormatFor(GLint depthBits) {
    if (depthBits <= 0) return sgl::DepthFormat::None;
    if (depthBits <= 16) return sgl::DepthFormat::D16;
    if (depthBits <= 24) return sgl::DepthFormat::D24S8;
    return sgl::DepthFormat::D32F;
}

/// The OSMesa context made current on this thread (its Context is gl::currentContext()).
thread_local OSMesaContext currentOsmesa = nullptr;

}  // namespace

extern "C" {

OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits,
                                                GLint /*stencilBits*/, GLint /*accumBits*/,
                                                OSMesaContext /*sharelist*/) {
    if (format != OSMESA_RGBA || depthBits < 0 || depthBits > 32) return nullptr;
    auto* ctx = new (std::nothrow) osmesa_context;
    if (ctx) ctx->depth = depthFormatFor(depthBits);
    return ctx;
}

OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext sharelist) {
    // Mesa's default: a 16-bit depth buffer (DEFAULT_SOFTWARE_DEPTH_BITS).
    return OSMesaCreateContextExt(format, 16, 8, 0, sharelist);
}

void GLAPIENTRY OSMesaDestroyContext(OSMesaContext ctx) {
    if (!ctx) return;
    if (sgl::gl::currentContext() == &ctx->gl) sgl::gl::setCurrentContext(nullptr);
    if (currentOsmesa == ctx) currentOsmesa = nullptr;
    delete ctx;
}

GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext ctx, void* buffer, GLenum type, GLsizei width,
                                       GLsizei height) {
    if (!ctx && !buffer) {  // release the current context, as Mesa allows
        sgl::gl::setCurrentContext(nullptr);
        currentOsmesa = nullptr;
        return GL_TRUE;
    }
    if (!ctx || !buffer || type != GL_UNSIGNED_BYTE || width < 1 || height < 1) return GL_FALSE;
    auto fb = sgl::Framebuffer::wrap(static_cast<uint8_t*>(buffer), width, height, width * 4,
                                     /*yUp=*/true, ctx->depth);
    if (!fb.ok()) return GL_FALSE;
    ctx->gl.bindFramebuffer(std::move(fb).value());
    sgl::gl::setCurrentContext(&ctx->gl);
    currentOsmesa = ctx;
    return GL_TRUE;
}

OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void) {
    // Another API may have made a different Context current since (none does yet).
    return currentOsmesa && sgl::gl::currentContext() == &currentOsmesa->gl ? currentOsmesa
                                                                              : nullptr;
}

}  // extern "C"
