// SPDX-License-Identifier: MIT
// The OSMesa API (<GL/osmesa.h>, Mesa 11.2+): contexts that render into a caller's buffer.
// Semantics follow the header's documentation and, where it is silent, what Debian 12's
// libOSMesa (Mesa 22.3, gallium) does, measured by tests/osmesa/osmesa_probe.c. Differences
// (all in docs/GL.md):
// - Colour: only OSMESA_RGBA with GL_UNSIGNED_BYTE. softgl renders straight into the buffer
//   as RGBA8; the other formats and types would need a convert at glFlush/glFinish (where
//   Mesa copies its own render target into the buffer), and softgl has no such hook, so
//   creating a context of another format returns NULL and MakeCurrent with another type fails.
//   The buffer therefore holds the image after every draw, not only after glFinish. A
//   glClear is deferred (a fast clear): the next draw clears each tile as it rasterizes it,
//   and glFlush, glFinish, glReadPixels, OSMesaGetDepthBuffer and a MakeCurrent onto another
//   buffer apply one that no draw followed. (Mesa writes the buffer at glFlush/glFinish only.)
// - Depth: depthBits 1..16 without stencil give D16, up to 24 (or 1..24 with stencil) D24,
//   more D32F, 0 none; Mesa gives none below 16 and 24 bits for 32. Stencil and accumulation
//   bits are accepted but softgl has neither buffer. OSMesaGetDepthBuffer gives Mesa's layout
//   (unsigned z, row 0 at the bottom): D24 live, D16 and D32F (as 32-bit unorm) copied.
// - OSMesaMakeCurrent: the buffer is checked against OSMESA_MAX_WIDTH/HEIGHT (16384), which
//   Mesa 22 does not enforce.
// - Share lists: display lists and textures cannot be shared, so a non-null sharelist makes
//   context creation return NULL rather than silently render without the shared objects.
// - OSMesaPixelStore changes how later rendering addresses the buffer; pixels already there
//   are not moved (Mesa applies it at its next copy into the buffer). A row length shorter
//   than the width is GL_INVALID_VALUE (the rows would overlap); Mesa does not check.
// - OSMesaColorClamp and OSMesaPostprocess are no-ops.
#define GL_GLEXT_PROTOTYPES  // the GL 1.2-1.5 prototypes of <GL/glext.h>, for the proc table
#include <GL/glu.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <new>
#include <string_view>
#include <vector>

#include "gl/context.h"
#include "raster/limits.h"

/// The opaque OSMesaContext of <GL/osmesa.h>.
struct osmesa_context {
    sgl::gl::Context gl;
    GLenum format = OSMESA_RGBA;
    sgl::DepthFormat depth = sgl::DepthFormat::None;

    // The buffer of the last successful OSMesaMakeCurrent (null before the first one).
    void* buffer = nullptr;
    GLenum type = 0;  ///< OSMESA_TYPE: 0 until a buffer is bound, as in Mesa
    GLsizei width = 0, height = 0;
    // OSMesaPixelStore: row length in pixels (0 = the width) and the row order.
    GLint rowLength = 0;
    bool yUp = true;

    // OSMesaGetDepthBuffer's copies in Mesa's layout, for the formats whose keys differ.
    std::vector<uint16_t> depth16;  ///< D16: unsigned 16-bit z
    std::vector<uint32_t> depth32;  ///< D32F: unsigned 32-bit normalised z
};

namespace {

using sgl::DepthFormat;

/// The OSMesa context made current on this thread (its Context is gl::currentContext()).
thread_local OSMesaContext currentOsmesa = nullptr;

/// The depth format for OSMesa's depth and stencil bits. Mesa (gallium) picks Z24S8 whenever
/// stencil is asked for, Z16 for 16 bits without stencil and Z24 otherwise (llvmpipe has no
/// Z32); softgl has D32F for more than 24 bits and no stencil-only buffer.
DepthFormat depthFormatFor(GLint depthBits, GLint stencilBits) {
    if (depthBits <= 0) return DepthFormat::None;
    if (depthBits <= 16 && stencilBits <= 0) return DepthFormat::D16;
    if (depthBits <= 24) return DepthFormat::D24S8;
    return DepthFormat::D32F;
}

/// (Re)binds `c` to its buffer with its current row length and row order. The depth buffer's
/// contents survive when the size is unchanged (Mesa keeps its depth buffer then). False,
/// leaving the old binding, when the buffer cannot be addressed or memory runs out.
bool bindBuffer(osmesa_context& c, void* buffer, GLsizei width, GLsizei height) {
    const GLint rowPixels = c.rowLength ? c.rowLength : width;
    if (rowPixels < width || rowPixels > INT_MAX / 4) return false;
    try {
        auto fb = sgl::Framebuffer::wrap(static_cast<uint8_t*>(buffer), width, height,
                                         rowPixels * 4, c.yUp, c.depth);
        if (!fb.ok()) return false;
        const sgl::Framebuffer* old = c.gl.framebuffer();
        if (old && c.depth != DepthFormat::None && old->width() == width &&
            old->height() == height && old->depthFormat() == c.depth)
            std::copy_n(old->depthKeys(), size_t(width) * size_t(height), fb->depthKeys());
        c.gl.bindFramebuffer(std::move(fb).value());
    } catch (const std::bad_alloc&) {
        return false;
    }
    c.buffer = buffer;
    c.width = width;
    c.height = height;
    return true;
}

/// The entry points OSMesaGetProcAddress knows: every gl*, glu* and OSMesa* function
/// libsoftgl exports (tests/osmesa/osmesa_procs_test.cpp checks this against `nm -D`; a new
/// entry point needs its line here). Sorted once on first use.
struct Proc {
    std::string_view name;
    OSMESAproc address;
};
// clang-format off
#define SGL_PROC(name) Proc{#name, reinterpret_cast<OSMESAproc>(&name)}
// clang-format on
const Proc kProcs[] = {
    SGL_PROC(OSMesaColorClamp),
    SGL_PROC(OSMesaCreateContext),
    SGL_PROC(OSMesaCreateContextAttribs),
    SGL_PROC(OSMesaCreateContextExt),
    SGL_PROC(OSMesaDestroyContext),
    SGL_PROC(OSMesaGetColorBuffer),
    SGL_PROC(OSMesaGetCurrentContext),
    SGL_PROC(OSMesaGetDepthBuffer),
    SGL_PROC(OSMesaGetIntegerv),
    SGL_PROC(OSMesaGetProcAddress),
    SGL_PROC(OSMesaMakeCurrent),
    SGL_PROC(OSMesaPixelStore),
    SGL_PROC(OSMesaPostprocess),
    SGL_PROC(glAlphaFunc),
    SGL_PROC(glAreTexturesResident),
    SGL_PROC(glArrayElement),
    SGL_PROC(glBegin),
    SGL_PROC(glBindBuffer),
    SGL_PROC(glBindTexture),
    SGL_PROC(glBlendColor),
    SGL_PROC(glBlendEquation),
    SGL_PROC(glBlendFunc),
    SGL_PROC(glBlendFuncSeparate),
    SGL_PROC(glBufferData),
    SGL_PROC(glBufferSubData),
    SGL_PROC(glCallList),
    SGL_PROC(glCallLists),
    SGL_PROC(glClear),
    SGL_PROC(glClearColor),
    SGL_PROC(glClearDepth),
    SGL_PROC(glColor3b),
    SGL_PROC(glColor3bv),
    SGL_PROC(glColor3d),
    SGL_PROC(glColor3dv),
    SGL_PROC(glColor3f),
    SGL_PROC(glColor3fv),
    SGL_PROC(glColor3i),
    SGL_PROC(glColor3iv),
    SGL_PROC(glColor3s),
    SGL_PROC(glColor3sv),
    SGL_PROC(glColor3ub),
    SGL_PROC(glColor3ubv),
    SGL_PROC(glColor3ui),
    SGL_PROC(glColor3uiv),
    SGL_PROC(glColor3us),
    SGL_PROC(glColor3usv),
    SGL_PROC(glColor4b),
    SGL_PROC(glColor4bv),
    SGL_PROC(glColor4d),
    SGL_PROC(glColor4dv),
    SGL_PROC(glColor4f),
    SGL_PROC(glColor4fv),
    SGL_PROC(glColor4i),
    SGL_PROC(glColor4iv),
    SGL_PROC(glColor4s),
    SGL_PROC(glColor4sv),
    SGL_PROC(glColor4ub),
    SGL_PROC(glColor4ubv),
    SGL_PROC(glColor4ui),
    SGL_PROC(glColor4uiv),
    SGL_PROC(glColor4us),
    SGL_PROC(glColor4usv),
    SGL_PROC(glColorMask),
    SGL_PROC(glColorMaterial),
    SGL_PROC(glColorPointer),
    SGL_PROC(glCopyTexImage2D),
    SGL_PROC(glCopyTexSubImage2D),
    SGL_PROC(glCullFace),
    SGL_PROC(glDeleteBuffers),
    SGL_PROC(glDeleteLists),
    SGL_PROC(glDeleteTextures),
    SGL_PROC(glDepthFunc),
    SGL_PROC(glDepthMask),
    SGL_PROC(glDepthRange),
    SGL_PROC(glDisable),
    SGL_PROC(glDisableClientState),
    SGL_PROC(glDrawArrays),
    SGL_PROC(glDrawElements),
    SGL_PROC(glDrawRangeElements),
    SGL_PROC(glEdgeFlag),
    SGL_PROC(glEdgeFlagPointer),
    SGL_PROC(glEdgeFlagv),
    SGL_PROC(glEnable),
    SGL_PROC(glEnableClientState),
    SGL_PROC(glEnd),
    SGL_PROC(glEndList),
    SGL_PROC(glFinish),
    SGL_PROC(glFlush),
    SGL_PROC(glFogf),
    SGL_PROC(glFogfv),
    SGL_PROC(glFogi),
    SGL_PROC(glFogiv),
    SGL_PROC(glFrontFace),
    SGL_PROC(glFrustum),
    SGL_PROC(glGenBuffers),
    SGL_PROC(glGenLists),
    SGL_PROC(glGenTextures),
    SGL_PROC(glGetBooleanv),
    SGL_PROC(glGetBufferParameteriv),
    SGL_PROC(glGetBufferPointerv),
    SGL_PROC(glGetBufferSubData),
    SGL_PROC(glGetDoublev),
    SGL_PROC(glGetError),
    SGL_PROC(glGetFloatv),
    SGL_PROC(glGetIntegerv),
    SGL_PROC(glGetLightfv),
    SGL_PROC(glGetLightiv),
    SGL_PROC(glGetMaterialfv),
    SGL_PROC(glGetMaterialiv),
    SGL_PROC(glGetPointerv),
    SGL_PROC(glGetString),
    SGL_PROC(glGetTexEnvfv),
    SGL_PROC(glGetTexEnviv),
    SGL_PROC(glGetTexImage),
    SGL_PROC(glGetTexLevelParameterfv),
    SGL_PROC(glGetTexLevelParameteriv),
    SGL_PROC(glGetTexParameterfv),
    SGL_PROC(glGetTexParameteriv),
    SGL_PROC(glHint),
    SGL_PROC(glInterleavedArrays),
    SGL_PROC(glIsBuffer),
    SGL_PROC(glIsEnabled),
    SGL_PROC(glIsList),
    SGL_PROC(glIsTexture),
    SGL_PROC(glLightModelf),
    SGL_PROC(glLightModelfv),
    SGL_PROC(glLightModeli),
    SGL_PROC(glLightModeliv),
    SGL_PROC(glLightf),
    SGL_PROC(glLightfv),
    SGL_PROC(glLighti),
    SGL_PROC(glLightiv),
    SGL_PROC(glLineWidth),
    SGL_PROC(glListBase),
    SGL_PROC(glLoadIdentity),
    SGL_PROC(glLoadMatrixd),
    SGL_PROC(glLoadMatrixf),
    SGL_PROC(glLoadTransposeMatrixd),
    SGL_PROC(glLoadTransposeMatrixf),
    SGL_PROC(glMapBuffer),
    SGL_PROC(glMaterialf),
    SGL_PROC(glMaterialfv),
    SGL_PROC(glMateriali),
    SGL_PROC(glMaterialiv),
    SGL_PROC(glMatrixMode),
    SGL_PROC(glMultMatrixd),
    SGL_PROC(glMultMatrixf),
    SGL_PROC(glMultTransposeMatrixd),
    SGL_PROC(glMultTransposeMatrixf),
    SGL_PROC(glNewList),
    SGL_PROC(glNormal3b),
    SGL_PROC(glNormal3bv),
    SGL_PROC(glNormal3d),
    SGL_PROC(glNormal3dv),
    SGL_PROC(glNormal3f),
    SGL_PROC(glNormal3fv),
    SGL_PROC(glNormal3i),
    SGL_PROC(glNormal3iv),
    SGL_PROC(glNormal3s),
    SGL_PROC(glNormal3sv),
    SGL_PROC(glNormalPointer),
    SGL_PROC(glOrtho),
    SGL_PROC(glPixelStoref),
    SGL_PROC(glPixelStorei),
    SGL_PROC(glPointSize),
    SGL_PROC(glPolygonMode),
    SGL_PROC(glPolygonOffset),
    SGL_PROC(glPopAttrib),
    SGL_PROC(glPopClientAttrib),
    SGL_PROC(glPopMatrix),
    SGL_PROC(glPrioritizeTextures),
    SGL_PROC(glPushAttrib),
    SGL_PROC(glPushClientAttrib),
    SGL_PROC(glPushMatrix),
    SGL_PROC(glReadPixels),
    SGL_PROC(glRectd),
    SGL_PROC(glRectdv),
    SGL_PROC(glRectf),
    SGL_PROC(glRectfv),
    SGL_PROC(glRecti),
    SGL_PROC(glRectiv),
    SGL_PROC(glRects),
    SGL_PROC(glRectsv),
    SGL_PROC(glRotated),
    SGL_PROC(glRotatef),
    SGL_PROC(glScaled),
    SGL_PROC(glScalef),
    SGL_PROC(glScissor),
    SGL_PROC(glShadeModel),
    SGL_PROC(glTexCoord1d),
    SGL_PROC(glTexCoord1dv),
    SGL_PROC(glTexCoord1f),
    SGL_PROC(glTexCoord1fv),
    SGL_PROC(glTexCoord1i),
    SGL_PROC(glTexCoord1iv),
    SGL_PROC(glTexCoord1s),
    SGL_PROC(glTexCoord1sv),
    SGL_PROC(glTexCoord2d),
    SGL_PROC(glTexCoord2dv),
    SGL_PROC(glTexCoord2f),
    SGL_PROC(glTexCoord2fv),
    SGL_PROC(glTexCoord2i),
    SGL_PROC(glTexCoord2iv),
    SGL_PROC(glTexCoord2s),
    SGL_PROC(glTexCoord2sv),
    SGL_PROC(glTexCoord3d),
    SGL_PROC(glTexCoord3dv),
    SGL_PROC(glTexCoord3f),
    SGL_PROC(glTexCoord3fv),
    SGL_PROC(glTexCoord3i),
    SGL_PROC(glTexCoord3iv),
    SGL_PROC(glTexCoord3s),
    SGL_PROC(glTexCoord3sv),
    SGL_PROC(glTexCoord4d),
    SGL_PROC(glTexCoord4dv),
    SGL_PROC(glTexCoord4f),
    SGL_PROC(glTexCoord4fv),
    SGL_PROC(glTexCoord4i),
    SGL_PROC(glTexCoord4iv),
    SGL_PROC(glTexCoord4s),
    SGL_PROC(glTexCoord4sv),
    SGL_PROC(glTexCoordPointer),
    SGL_PROC(glTexEnvf),
    SGL_PROC(glTexEnvfv),
    SGL_PROC(glTexEnvi),
    SGL_PROC(glTexEnviv),
    SGL_PROC(glTexImage2D),
    SGL_PROC(glTexParameterf),
    SGL_PROC(glTexParameterfv),
    SGL_PROC(glTexParameteri),
    SGL_PROC(glTexParameteriv),
    SGL_PROC(glTexSubImage2D),
    SGL_PROC(glTranslated),
    SGL_PROC(glTranslatef),
    SGL_PROC(glUnmapBuffer),
    SGL_PROC(glVertex2d),
    SGL_PROC(glVertex2dv),
    SGL_PROC(glVertex2f),
    SGL_PROC(glVertex2fv),
    SGL_PROC(glVertex2i),
    SGL_PROC(glVertex2iv),
    SGL_PROC(glVertex2s),
    SGL_PROC(glVertex2sv),
    SGL_PROC(glVertex3d),
    SGL_PROC(glVertex3dv),
    SGL_PROC(glVertex3f),
    SGL_PROC(glVertex3fv),
    SGL_PROC(glVertex3i),
    SGL_PROC(glVertex3iv),
    SGL_PROC(glVertex3s),
    SGL_PROC(glVertex3sv),
    SGL_PROC(glVertex4d),
    SGL_PROC(glVertex4dv),
    SGL_PROC(glVertex4f),
    SGL_PROC(glVertex4fv),
    SGL_PROC(glVertex4i),
    SGL_PROC(glVertex4iv),
    SGL_PROC(glVertex4s),
    SGL_PROC(glVertex4sv),
    SGL_PROC(glVertexPointer),
    SGL_PROC(glViewport),
    SGL_PROC(gluBuild2DMipmapLevels),
    SGL_PROC(gluBuild2DMipmaps),
    SGL_PROC(gluCheckExtension),
    SGL_PROC(gluCylinder),
    SGL_PROC(gluDeleteQuadric),
    SGL_PROC(gluDisk),
    SGL_PROC(gluErrorString),
    SGL_PROC(gluGetString),
    SGL_PROC(gluLookAt),
    SGL_PROC(gluNewQuadric),
    SGL_PROC(gluOrtho2D),
    SGL_PROC(gluPartialDisk),
    SGL_PROC(gluPerspective),
    SGL_PROC(gluPickMatrix),
    SGL_PROC(gluProject),
    SGL_PROC(gluQuadricCallback),
    SGL_PROC(gluQuadricDrawStyle),
    SGL_PROC(gluQuadricNormals),
    SGL_PROC(gluQuadricOrientation),
    SGL_PROC(gluQuadricTexture),
    SGL_PROC(gluScaleImage),
    SGL_PROC(gluSphere),
    SGL_PROC(gluUnProject),
    SGL_PROC(gluUnProject4),
};
#undef SGL_PROC

/// The table sorted by name, built on first use (thread-safe static initialisation).
const std::vector<Proc>& procTable() {
    static const std::vector<Proc> table = [] {
        std::vector<Proc> t(std::begin(kProcs), std::end(kProcs));
        std::sort(t.begin(), t.end(), [](const Proc& a, const Proc& b) { return a.name < b.name; });
        return t;
    }();
    return table;
}

/// Writes `value` through `out` when it is not null (OSMesa's outputs are all optional here).
template <typename T, typename V>
void put(T* out, V value) {
    if (out) *out = T(value);
}

// The current context, flushed as it stops being current (as Mesa's _mesa_make_current
// does): its deferred clears reach its buffer.
void flushCurrent() {
    if (OSMesaContext c = OSMesaGetCurrentContext()) c->gl.flush();
}

}  // namespace

extern "C" {

OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int* attribList,
                                                    OSMesaContext sharelist) {
    // Defaults of <GL/osmesa.h>: RGBA, no depth, stencil or accumulation, compat profile 1.0.
    GLenum format = OSMESA_RGBA;
    int depthBits = 0, stencilBits = 0, accumBits = 0;
    int profile = OSMESA_COMPAT_PROFILE, major = 1, minor = 0;
    // A null list is read as an empty one. Unknown attributes and out-of-range values give
    // NULL, as in Mesa.
    for (int i = 0; attribList && attribList[i] != 0; i += 2) {
        const int value = attribList[i + 1];
        switch (attribList[i]) {
            case OSMESA_FORMAT:
                format = GLenum(value);
                break;
            case OSMESA_DEPTH_BITS:
                depthBits = value;
                break;
            case OSMESA_STENCIL_BITS:
                stencilBits = value;
                break;
            case OSMESA_ACCUM_BITS:
                accumBits = value;
                break;
            case OSMESA_PROFILE:
                profile = value;
                break;
            case OSMESA_CONTEXT_MAJOR_VERSION:
                major = value;
                break;
            case OSMESA_CONTEXT_MINOR_VERSION:
                minor = value;
                break;
            default:
                return nullptr;
        }
    }
    // Only RGBA (see the top of this file); only the compatibility profile, up to GL 1.5
    // (Mesa returns a context of at least the version asked for, or NULL).
    if (format != OSMESA_RGBA) return nullptr;
    if (depthBits < 0 || stencilBits < 0 || accumBits < 0) return nullptr;
    if (profile != OSMESA_COMPAT_PROFILE) return nullptr;
    if (major < 1 || minor < 0 || major > 1 || minor > 5) return nullptr;
    if (sharelist) return nullptr;  // sharing is not supported (top of this file)
    try {
        auto* ctx = new (std::nothrow) osmesa_context;
        if (ctx) {
            ctx->format = format;
            ctx->depth = depthFormatFor(depthBits, stencilBits);
        }
        return ctx;
    } catch (const std::bad_alloc&) {
        return nullptr;
    }
}

OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits,
                                                GLint accumBits, OSMesaContext sharelist) {
    const int attribs[] = {OSMESA_FORMAT,     int(format),         OSMESA_DEPTH_BITS,
                           depthBits,         OSMESA_STENCIL_BITS, stencilBits,
                           OSMESA_ACCUM_BITS, accumBits,           0};
    return OSMesaCreateContextAttribs(attribs, sharelist);
}

OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext sharelist) {
    // Mesa's (gallium) default: 24 depth bits and 8 stencil bits.
    return OSMesaCreateContextExt(format, 24, 8, 0, sharelist);
}

void GLAPIENTRY OSMesaDestroyContext(OSMesaContext ctx) {
    if (!ctx) return;
    if (sgl::gl::currentContext() == &ctx->gl) {
        flushCurrent();
        sgl::gl::setCurrentContext(nullptr);
    }
    if (currentOsmesa == ctx) currentOsmesa = nullptr;
    delete ctx;
}

GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext ctx, void* buffer, GLenum type, GLsizei width,
                                       GLsizei height) {
    if (!ctx && !buffer) {  // release the current context, as Mesa allows
        flushCurrent();
        sgl::gl::setCurrentContext(nullptr);
        currentOsmesa = nullptr;
        return GL_TRUE;
    }
    // <GL/osmesa.h>: GL_FALSE for a null context or buffer, a type other than
    // GL_UNSIGNED_BYTE (the only one softgl supports), a size below 1 or above the limit.
    if (!ctx || !buffer || type != GL_UNSIGNED_BYTE) return GL_FALSE;
    if (width < 1 || height < 1 || width > sgl::MaxViewportDim || height > sgl::MaxViewportDim)
        return GL_FALSE;
    if (OSMesaGetCurrentContext() != ctx) flushCurrent();
    if (!bindBuffer(*ctx, buffer, width, height)) return GL_FALSE;
    ctx->type = type;
    sgl::gl::setCurrentContext(&ctx->gl);
    currentOsmesa = ctx;
    return GL_TRUE;
}

OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void) {
    // Another API may have made a different Context current since (none does yet).
    return currentOsmesa && sgl::gl::currentContext() == &currentOsmesa->gl ? currentOsmesa
                                                                            : nullptr;
}

void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value) {
    OSMesaContext c = OSMesaGetCurrentContext();
    if (!c) return;  // no current context: nothing to change
    // Errors as Mesa's classic OSMesa records them (gallium's only prints to stderr).
    switch (pname) {
        case OSMESA_ROW_LENGTH:
            if (value < 0 || value > INT_MAX / 4 || (value != 0 && value < c->width)) {
                c->gl.setError(GL_INVALID_VALUE);
                return;
            }
            c->rowLength = value;
            break;
        case OSMESA_Y_UP:
            c->yUp = value != 0;
            break;
        default:
            c->gl.setError(GL_INVALID_ENUM);
            return;
    }
    // Re-address the bound buffer. Only running out of memory can fail here.
    if (c->buffer && !bindBuffer(*c, c->buffer, c->width, c->height))
        c->gl.setError(GL_OUT_OF_MEMORY);
}

void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint* value) {
    if (!value) return;
    if (pname == OSMESA_MAX_WIDTH || pname == OSMESA_MAX_HEIGHT) {
        *value = sgl::MaxViewportDim;  // the framebuffer and viewport limit (raster/limits.h)
        return;
    }
    const OSMesaContext c = OSMesaGetCurrentContext();
    switch (pname) {
        case OSMESA_WIDTH:
            *value = c ? c->width : 0;
            return;
        case OSMESA_HEIGHT:
            *value = c ? c->height : 0;
            return;
    }
    if (!c) return;  // the rest describe the current context
    switch (pname) {
        case OSMESA_FORMAT:
            *value = GLint(c->format);
            return;
        case OSMESA_TYPE:
            *value = GLint(c->type);
            return;
        case OSMESA_ROW_LENGTH:
            *value = c->rowLength;
            return;  // as set: 0 means the width
        case OSMESA_Y_UP:
            *value = c->yUp ? 1 : 0;
            return;
        default:
            c->gl.setError(GL_INVALID_ENUM);
            return;
    }
}

GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext c, GLint* width, GLint* height,
                                          GLint* bytesPerValue, void** buffer) {
    put(width, 0), put(height, 0), put(bytesPerValue, 0), put(buffer, nullptr);
    if (!c || !c->buffer || c->depth == DepthFormat::None) return GL_FALSE;
    sgl::Framebuffer* fb = c->gl.framebuffer();
    if (!fb) return GL_FALSE;
    c->gl.exposeDepth();  // a live pointer: glFinish must leave its keys complete
    // Mesa's layout: unsigned integers, row 0 at the bottom (whatever OSMESA_Y_UP says),
    // `width` values a row. D24's keys are already that (z in the low 24 bits of 32, the
    // stencil bits 0) and are returned live; D16 and D32F are copied at this call, into
    // 16-bit and 32-bit unsigned normalised z, valid until the next call.
    const size_t n = size_t(fb->width()) * size_t(fb->height());
    const uint32_t* keys = fb->depthKeys();
    void* out = nullptr;
    int bytes = 4;
    try {
        switch (c->depth) {
            case DepthFormat::D24S8:
                out = fb->depthKeys();
                break;
            case DepthFormat::D16:
                c->depth16.resize(n);
                for (size_t i = 0; i < n; ++i) c->depth16[i] = uint16_t(keys[i]);
                out = c->depth16.data();
                bytes = 2;
                break;
            case DepthFormat::D32F:
                c->depth32.resize(n);
                for (size_t i = 0; i < n; ++i) {
                    const double z = sgl::keyToDepth(DepthFormat::D32F, keys[i]);
                    c->depth32[i] = uint32_t(std::nearbyint(z * 4294967295.0));
                }
                out = c->depth32.data();
                break;
            case DepthFormat::None:
                return GL_FALSE;
        }
    } catch (const std::bad_alloc&) {
        return GL_FALSE;
    }
    put(width, fb->width()), put(height, fb->height()), put(bytesPerValue, bytes);
    put(buffer, out);
    return GL_TRUE;
}

GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext c, GLint* width, GLint* height,
                                          GLint* format, void** buffer) {
    put(width, 0), put(height, 0), put(format, 0), put(buffer, nullptr);
    if (!c || !c->buffer) return GL_FALSE;
    put(width, c->width), put(height, c->height), put(format, c->format);
    put(buffer, c->buffer);  // the caller's own buffer, which softgl renders into
    return GL_TRUE;
}

OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char* funcName) {
    if (!funcName) return nullptr;
    const std::vector<Proc>& table = procTable();
    const std::string_view name(funcName);
    auto it = std::lower_bound(table.begin(), table.end(), name,
                               [](const Proc& p, std::string_view n) { return p.name < n; });
    return it != table.end() && it->name == name ? it->address : nullptr;
}

void GLAPIENTRY OSMesaColorClamp(GLboolean /*enable*/) {
    // No-op: softgl's colour buffer is RGBA8, so colours are always clamped to [0, 1] when
    // stored (Mesa's switch matters only for its float buffers).
}

void GLAPIENTRY OSMesaPostprocess(OSMesaContext /*osmesa*/, const char* /*filter*/,
                                  unsigned /*enable_value*/) {
    // No-op: softgl has no post-processing filters (Mesa's come from gallium's pp module).
}

}  // extern "C"
