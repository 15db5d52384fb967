// SPDX-License-Identifier: MIT
// The GL 1.x state machine behind the C entry points (api*.cpp): current vertex attributes,
// matrix stacks, fixed-function state, lighting, textures, display lists, client arrays and
// buffer objects, the error flag and immediate mode (glBegin/glEnd). Entry points fetch the
// current Context through gl/dispatch.h, and each method validates, records a GL error and
// leaves state unchanged on bad input; nothing is thrown. Drawing goes through raster/,
// which sees only PipelineState and a Program (gl/fixed_function.h), never GL types.
//
// One file per area implements the methods: context.cpp (core state, matrices, immediate
// mode, the draw), lighting.cpp, display_list.cpp, vertex_arrays.cpp, queries.cpp, and the
// texture helper classes in texture.cpp / pixel_transfer.cpp.
#pragma once

#include <GL/gl.h>

#include <cstddef>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "gl/lighting.h"
#include "gl/pixel_transfer.h"
#include "gl/texture.h"
#include "gl/vertex_arrays.h"
#include "math/mat.h"
#include "math/vec.h"
#include "raster/framebuffer.h"
#include "raster/limits.h"
#include "raster/pipeline.h"
#include "raster/state.h"

namespace sgl::gl {

/// One matrix stack (glMatrixMode's MODELVIEW / PROJECTION / TEXTURE). The top is back().
class MatrixStack {
  public:
    explicit MatrixStack(int maxDepth) : maxDepth_(maxDepth), stack_(1) {}
    mat4& top() { return stack_.back(); }
    const mat4& top() const { return stack_.back(); }
    int depth() const { return int(stack_.size()); }
    int maxDepth() const { return maxDepth_; }
    bool push();  ///< false (and no change) when the stack is full
    bool pop();   ///< false (and no change) when only one matrix is left

  private:
    int maxDepth_;
    std::vector<mat4> stack_;
};

/// Maximum stack depths (GL 1.5 table 6.36 minimums: 32 / 2 / 2; we give 32 / 4 / 4).
constexpr int MaxModelviewStackDepth = 32;
constexpr int MaxProjectionStackDepth = 4;
constexpr int MaxTextureStackDepth = 4;
/// Vertices after which a glBegin/glEnd of independent primitives or strips is drawn in
/// part (a multiple of 2, 3 and 4; 16 MiB of full records, 8 of compact ones). Each part is
/// deduplicated on its own, so a larger part finds more of a mesh's repeats: the 75K-triangle bunny
/// sent corner by corner shades 143K vertices a frame in parts of 12,288 and its 37.7K distinct
/// ones in one part of this size (1080p: 42 -> 33 ms a frame on one thread).
constexpr size_t ImmediateBatchVertices = 262140;
/// GL_MAX_LIST_NESTING (GL 1.5 minimum 64).
constexpr int MaxListNesting = 64;
/// GL_MAX_ATTRIB_STACK_DEPTH and GL_MAX_CLIENT_ATTRIB_STACK_DEPTH (GL 1.5 minimums: 16).
constexpr int MaxAttribStackDepth = 16;

/// A vertex of immediate mode (and of arrays compiled into display lists): its object
/// position and the current attributes at glVertex. 16 floats, the layout the draw reads.
struct ImmediateVertex {
    vec4 position;
    vec4 color;
    vec3 normal;
    float edgeFlag = 1.0f;
    vec4 texCoord;
};

/// A vertex of a glBegin/glEnd that has set no colour or texture coordinates since glBegin:
/// the parts of ImmediateVertex that can differ between its vertices (the rest is the current
/// colour and texture coordinates, the same for all). Half the bytes to write, hash, compare
/// and keep as a distinct vertex: a mesh sent with glNormal/glVertex is memory-bound there.
struct CompactVertex {
    vec4 position;
    vec3 normal;
    float edgeFlag = 1.0f;
};

class Context;
/// One command compiled into a display list: run with the executing context (gl/dispatch.h).
using ListCommand = std::function<void(Context&)>;

/// Which attributes a recorded vertex array carries; the others come from the current
/// values when the list executes (GL 1.5 §2.8: DrawArrays compiles as ArrayElement calls).
struct RecordedArrays {
    bool color = false, normal = false, texCoord = false, edgeFlag = false;
};

class Context {
  public:
    Context();
    ~Context();

    /// Binds the render target; the first binding sets viewport and scissor to its size, as a
    /// first MakeCurrent does. Replaces any earlier target, after applying its deferred
    /// clears (its colour may be the caller's memory).
    void bindFramebuffer(Framebuffer&& fb);
    /// The render target, with every deferred clear applied: glClear only records the clear
    /// (a fast clear, applied by the next draw's tiles), so every reader and writer of pixels
    /// other than a draw goes through here.
    Framebuffer* framebuffer() {
        resolveClears();
        return fb_ ? &*fb_ : nullptr;
    }

    // Errors. @see GL 1.5 §2.5
    /// Records `error` unless an earlier one is still pending (the first error is kept).
    void setError(GLenum error);
    /// glGetError: returns the pending error and clears it.
    GLenum getError();
    /// True outside glBegin/glEnd; inside records INVALID_OPERATION and returns false.
    bool outside();

    // Clearing. @see GL 1.5 §4.2.3
    void clear(GLbitfield mask);
    void clearColor(float r, float g, float b, float a);
    void clearDepth(double depth);

    // Window transform and scissor. @see GL 1.5 §2.11.1, §4.1.2
    void viewport(GLint x, GLint y, GLsizei width, GLsizei height);
    void depthRange(double zNear, double zFar);
    void scissor(GLint x, GLint y, GLsizei width, GLsizei height);

    // Capabilities and per-fragment / rasterization state. @see GL 1.5 §3, §4.1
    void enable(GLenum cap, bool on);
    bool isEnabled(GLenum cap);
    void depthFunc(GLenum func);
    void depthMask(bool write);
    void colorMask(bool r, bool g, bool b, bool a);
    void blendFunc(GLenum src, GLenum dst);
    void blendFuncSeparate(GLenum srcRgb, GLenum dstRgb, GLenum srcAlpha, GLenum dstAlpha);
    void blendEquation(GLenum mode);
    void blendColor(float r, float g, float b, float a);
    void alphaFunc(GLenum func, float ref);
    void cullFace(GLenum mode);
    void frontFace(GLenum mode);
    void shadeModel(GLenum mode);
    void lineWidth(float width);
    void pointSize(float size);
    void polygonMode(GLenum face, GLenum mode);
    void polygonOffset(float factor, float units);
    void hint(GLenum target, GLenum mode);

    // Matrices. All take effect on the stack that glMatrixMode selects. @see GL 1.5 §2.11.2
    void matrixMode(GLenum mode);
    void loadIdentity();
    void loadMatrix(const mat4& m);
    void multMatrix(const mat4& m);
    void pushMatrix();
    void popMatrix();
    void translate(float x, float y, float z);
    void rotate(float angleDegrees, float x, float y, float z);
    void scale(float x, float y, float z);
    void frustum(double l, double r, double b, double t, double n, double f);
    void ortho(double l, double r, double b, double t, double n, double f);

    // Immediate mode and current attributes. @see GL 1.5 §2.6, §2.7
    void begin(GLenum mode);
    void end();
    /// glVertex: a copy of the current attributes with this position, appended to the open
    /// primitive (outside glBegin/glEnd a vertex has no effect: GL 1.5 §2.6.3 leaves it
    /// undefined). Inline, the rare cases out of line: a mesh sent vertex by vertex makes
    /// millions of these calls a frame.
    void vertex(float x, float y, float z, float w) {
        if (!primitive_) return;
        if (compact_) {
            if (compactVertices_.size() + 1 >= immediatePartVertices_ ||
                compactVertices_.size() == compactVertices_.capacity()) [[unlikely]]
                return vertexAndDrawPart(x, y, z, w);
            appendCompact(x, y, z, w);
            return;
        }
        if (vertices_.size() + 1 >= immediatePartVertices_ ||
            vertices_.size() == vertices_.capacity()) [[unlikely]]
            return vertexAndDrawPart(x, y, z, w);
        ImmediateVertex& v = vertices_.emplace_back(current_);
        v.position = {x, y, z, w};
    }
    void color(float r, float g, float b, float a);
    /// The normal and the edge flag after it are one 16-byte piece of the current record (see
    /// setCurrentPiece).
    void normal(float x, float y, float z) {
        static_assert(offsetof(ImmediateVertex, edgeFlag) ==
                      offsetof(ImmediateVertex, normal) + 12);
        setCurrentPiece(offsetof(ImmediateVertex, normal), x, y, z, current_.edgeFlag);
    }
    void texCoord(float s, float t, float r, float q) {
        if (compact_) [[unlikely]]
            expandCompact();
        setCurrentPiece(offsetof(ImmediateVertex, texCoord), s, t, r, q);
    }
    void edgeFlag(bool flag);
    void rect(float x1, float y1, float x2, float y2);

    // Lighting and fog (lighting.cpp). `count` is how many values `params` holds (1 for the
    // scalar forms, which take only scalar parameters). @see GL 1.5 §2.14, §3.10
    void light(GLenum light, GLenum pname, const float* params, int count);
    void material(GLenum face, GLenum pname, const float* params, int count);
    void lightModel(GLenum pname, const float* params, int count);
    void colorMaterial(GLenum face, GLenum mode);
    void fog(GLenum pname, const float* params, int count);
    bool getLight(GLenum light, GLenum pname, float* out);
    bool getMaterial(GLenum face, GLenum pname, float* out);

    /// Vertices after which a long glBegin/glEnd is drawn in part (ImmediateBatchVertices by
    /// default; a multiple of 12 of at least 12). For tests, which need several parts of a
    /// primitive without sending millions of vertices.
    void setImmediatePartVertices(size_t n) { immediatePartVertices_ = n; }
    /// Whether the open glBegin/glEnd keeps compact records (CompactVertex), for tests.
    bool compactImmediate() const { return compact_; }

    // Display lists (display_list.cpp). @see GL 1.5 §5.4
    bool compilingList() const { return compiling_ != 0; }
    bool executingWhileCompiling() const { return compileAndExecute_; }
    void recordCommand(ListCommand cmd);
    GLuint genLists(GLsizei range);
    void newList(GLuint list, GLenum mode);
    void endList();
    void callList(GLuint list);
    void callLists(GLsizei n, GLenum type, const void* lists);
    void deleteLists(GLuint list, GLsizei range);
    bool isList(GLuint list);
    void listBase(GLuint base);

    // Client arrays and buffer objects (vertex_arrays.cpp). @see GL 1.5 §2.8, §2.9
    void arrayPointer(GLenum array, GLint size, GLenum type, GLsizei stride, const void* ptr);
    void clientState(GLenum array, bool on);
    void interleavedArrays(GLenum format, GLsizei stride, const void* pointer);
    void arrayElement(GLint i);
    void drawArrays(GLenum mode, GLint first, GLsizei count);
    void drawElements(GLenum mode, GLsizei count, GLenum type, const void* indices);
    void drawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                           const void* indices);
    /// Draws vertices recorded in a display list (arrays dereferenced at compile time).
    void drawRecorded(GLenum mode, const std::vector<ImmediateVertex>& v, RecordedArrays has);
    void genBuffers(GLsizei n, GLuint* names);
    void deleteBuffers(GLsizei n, const GLuint* names);
    bool isBuffer(GLuint name);
    void bindBuffer(GLenum target, GLuint name);
    void bufferData(GLenum target, GLsizeiptr size, const void* data, GLenum usage);
    void bufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const void* data);
    void getBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, void* data);
    void* mapBuffer(GLenum target, GLenum access);
    bool unmapBuffer(GLenum target);
    void getBufferParameteriv(GLenum target, GLenum pname, GLint* out);
    void getBufferPointerv(GLenum target, GLenum pname, void** out);
    void getPointerv(GLenum pname, void** out);

    // Attribute stacks (attrib_stack.cpp). @see GL 1.5 §6.1.14
    void pushAttrib(GLbitfield mask);
    void popAttrib();
    void pushClientAttrib(GLbitfield mask);
    void popClientAttrib();

    /// The image is complete in the target's memory after either (a colour clear not
    /// followed by a draw is applied here). A deferred depth clear stays deferred where no
    /// draw touched it: every reader of depth goes through framebuffer(), which applies it,
    /// unless the depth buffer's memory was handed out (exposeDepth), when it is applied too.
    void flush() { depthExposed_ ? resolveClears() : resolveColorClears(); }
    void finish() { flush(); }
    /// The caller holds a pointer into the depth keys (OSMesaGetDepthBuffer): from now on
    /// glFlush and glFinish leave no depth clear deferred.
    void exposeDepth() { depthExposed_ = true; }
    void resolveClears() {
        if (fb_) renderer_.resolveClears(*fb_);
    }
    void resolveColorClears() {
        if (fb_) renderer_.resolveColorClears(*fb_);
    }

    // Queries (queries.cpp). @see GL 1.5 §6.1
    void getBooleanv(GLenum pname, GLboolean* out);
    void getIntegerv(GLenum pname, GLint* out);
    void getFloatv(GLenum pname, GLfloat* out);
    void getDoublev(GLenum pname, GLdouble* out);
    const GLubyte* getString(GLenum name);

    // Texture and pixel-transfer state (gl/texture.*, gl/pixel_transfer.*).
    TextureManager& textures() { return textures_; }
    const TextureManager& textures() const { return textures_; }
    PixelStore& pixelStore() { return pixelStore_; }
    bool texture2DEnabled() const { return texture2D_; }

    // State read by tests and by the draw.
    GLenum matrixModeValue() const { return matrixMode_; }
    const MatrixStack& stack(GLenum mode) const;
    bool insideBeginEnd() const { return primitive_.has_value(); }
    const vec4& currentColor() const { return current_.color; }
    const LightingState& lighting() const { return lighting_; }
    /// The fixed-function state of raster/ that the current GL state gives.
    PipelineState pipelineState() const;

  private:
    /// A value of glGet: up to 16 numbers and how GL converts them (GL 1.5 §6.1.2).
    struct StateValue;
    std::optional<StateValue> queryState(GLenum pname);
    /// The server and client attribute groups glPushAttrib / glPushClientAttrib save.
    struct AttribFrame;
    struct ClientAttribFrame;

    MatrixStack& currentStack();
    void trackColorMaterial();
    /// Draws `call` over `attribs` (attributes at the builtin locations) with the
    /// fixed-function program of the current state.
    void draw(GLenum mode, VertexAttribs& attribs, const DrawCall& call);
    /// Draws the first `count` records of `v`, ImmediateVertex or CompactVertex (drawRecorded
    /// without the glBegin/glEnd check); `has`: the attributes the records give, the others
    /// are current values (a CompactVertex gives normals and edge flags).
    template <typename Record>
    void drawVertices(GLenum mode, const std::vector<Record>& v, size_t count, RecordedArrays has);
    /// Draws the complete primitives of a long glBegin/glEnd so far (context.cpp).
    void drawImmediatePart();
    /// Finds the distinct records among v[0, count) (`unique`, with dedupeIndices_ naming
    /// each vertex's record); true when an indexed draw over them is worth it.
    template <typename Record>
    bool dedupeVertices(const std::vector<Record>& v, size_t count, std::vector<Record>& unique);
    std::vector<ImmediateVertex> uniqueVertices_;
    std::vector<CompactVertex> uniqueCompact_;
    std::vector<uint32_t> dedupeIndices_, dedupeTable_;
    std::vector<uint32_t> dedupeHashes_;  ///< per record, its first slot in dedupeTable_
    /// Fills `attribs` from the enabled client arrays; false when nothing can be drawn (no
    /// vertex array, unless !requireVertex, or a mapped source buffer). `vertexCount` bounds
    /// the indices the draw may use; buffer-backed arrays lower it to what their store holds.
    bool arraysAttribs(VertexAttribs& attribs, uint32_t vertexCount, bool requireVertex = true);
    /// Vertex i of arrays `a` (from arraysAttribs) as an ImmediateVertex, the current values
    /// for the attributes without an array (ArrayElement, and array draws compiled into lists).
    ImmediateVertex fetchArrayElement(const VertexAttribs& a, uint32_t i,
                                      RecordedArrays& has) const;
    /// Checks mode/count/type of an array draw; sets the error and returns false when bad.
    bool checkArrayDraw(GLenum mode, GLsizei count);
    const void* resolvePointer(const ClientArray& a) const;
    BufferObject* boundBuffer(GLenum target);
    void executeList(GLuint list);

    std::optional<Framebuffer> fb_;
    bool depthExposed_ = false;  ///< exposeDepth()
    Renderer renderer_;
    GLenum error_ = GL_NO_ERROR;

    // Current attributes (GL 1.5 table 6.5), kept as the record glVertex stores (its position
    // unused; the edge flag 1 or 0), so that a vertex is a copy of it with the position set.
    ImmediateVertex current_{{0, 0, 0, 1}, {1, 1, 1, 1}, {0, 0, 1}, 1.0f, {0, 0, 0, 1}};

    GLenum matrixMode_ = GL_MODELVIEW;
    MatrixStack modelview_{MaxModelviewStackDepth};
    MatrixStack projection_{MaxProjectionStackDepth};
    MatrixStack texture_{MaxTextureStackDepth};

    vec4 clearColor_{0, 0, 0, 0};
    double clearDepth_ = 1.0;
    bool viewportSet_ = false;  ///< the first bound framebuffer sizes the viewport

    // The GL enums kept as given, so queries return them; pipelineState() translates.
    PipelineState state_;
    bool cullEnabled_ = false;
    GLenum cullFace_ = GL_BACK;
    GLenum frontFace_ = GL_CCW;
    GLenum depthFunc_ = GL_LESS;
    GLenum blendSrcRgb_ = GL_ONE, blendDstRgb_ = GL_ZERO;
    GLenum blendSrcAlpha_ = GL_ONE, blendDstAlpha_ = GL_ZERO;
    GLenum blendEq_ = GL_FUNC_ADD;
    GLenum polygonModeFront_ = GL_FILL, polygonModeBack_ = GL_FILL;
    GLenum shadeModel_ = GL_SMOOTH;
    float lineWidth_ = 1.0f, pointSize_ = 1.0f;  ///< as specified (state_ holds them clamped)
    bool alphaTest_ = false;
    GLenum alphaFunc_ = GL_ALWAYS;
    float alphaRef_ = 0.0f;
    /// Capabilities GL defines that softgl accepts and reports but does not implement
    /// (docs/GL.md lists them), e.g. GL_DITHER (on by default, a no-op for RGBA8).
    std::map<GLenum, bool> inertCaps_;
    std::map<GLenum, GLenum> hints_;

    LightingState lighting_;
    FogState fog_;

    TextureManager textures_;
    PixelStore pixelStore_;
    bool texture2D_ = false;  ///< glEnable(GL_TEXTURE_2D)

    // Display lists.
    GLuint compiling_ = 0;  ///< the list being compiled by glNewList, 0 when none
    bool compileAndExecute_ = false;
    std::vector<ListCommand> listBeingCompiled_;
    std::unordered_map<GLuint, std::shared_ptr<const std::vector<ListCommand>>> lists_;
    GLuint listBase_ = 0;
    int listDepth_ = 0;  ///< glCallList nesting while executing

    // Client arrays and buffer objects.
    ClientArrays arrays_;
    std::unordered_map<GLuint, BufferObject> buffers_;
    GLuint nextBuffer_ = 1;
    GLuint arrayBuffer_ = 0, elementArrayBuffer_ = 0;

    std::vector<AttribFrame> attribStack_;
    std::vector<ClientAttribFrame> clientAttribStack_;

    std::optional<GLenum> primitive_;  ///< set between glBegin and glEnd
    /// Writes the 16 bytes at `offset` of the current record (a vec4, or the normal and the
    /// edge flag) with one store. glVertex copies the record in 16-byte loads, and a load
    /// cannot be forwarded from the narrower stores that wrote its bytes just before: with the
    /// normal stored as three floats, each glNormal/glVertex pair waited on that (measured:
    /// three quarters of glVertex3fv's time on a 1M-triangle mesh).
    void setCurrentPiece(size_t offset, float a, float b, float c, float d) {
        using Piece = float __attribute__((vector_size(16)));
        const Piece p = {a, b, c, d};
        std::memcpy(reinterpret_cast<char*>(&current_) + offset, &p, sizeof p);
    }
    /// vertex() when the vertices need more room or make a part to draw.
    void vertexAndDrawPart(float x, float y, float z, float w);
    /// A CompactVertex of this position and the current normal and edge flag (one 16-byte
    /// copy: the piece setCurrentPiece wrote).
    void appendCompact(float x, float y, float z, float w) {
        static_assert(sizeof(CompactVertex) == 32 && offsetof(CompactVertex, normal) == 16 &&
                      offsetof(ImmediateVertex, normal) == 32);
        CompactVertex& v = compactVertices_.emplace_back();
        v.position = {x, y, z, w};
        std::memcpy(reinterpret_cast<char*>(&v) + 16, reinterpret_cast<const char*>(&current_) + 32,
                    16);
    }
    /// Ends the open primitive's compact records (a colour or texture coordinates are about
    /// to change): each becomes an ImmediateVertex with the current colour and texture
    /// coordinates, which held for all of them, and the primitive goes on in full records.
    void expandCompact();
    std::vector<ImmediateVertex> vertices_;
    /// The open primitive's vertices while compact_ (from glBegin until a glColor or
    /// glTexCoord inside it): then vertices_ is empty.
    std::vector<CompactVertex> compactVertices_;
    bool compact_ = false;
    size_t immediatePartVertices_ = ImmediateBatchVertices;
};

/// The calling thread's current context, or null (entry points are then no-ops); read inline
/// by every gl* entry point (constinit: no per-access check for a dynamic initialiser).
extern constinit __attribute__((tls_model("initial-exec"))) thread_local Context* tlsCurrent;
inline Context* currentContext() { return tlsCurrent; }
void setCurrentContext(Context* ctx);

}  // namespace sgl::gl
