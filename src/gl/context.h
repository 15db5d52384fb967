// SPDX-License-Identifier: MIT
// The GL 1.x state machine behind the C entry points (api.cpp): current vertex attributes,
// matrix stacks, fixed-function state, the error flag and immediate mode (glBegin/glEnd).
// Entry points fetch the current Context, and each method validates, records a GL error and
// leaves state unchanged on bad input; nothing is thrown. Drawing goes through raster/, which
// sees only PipelineState and a Program, never GL types. Lighting, textures, display lists and
// buffer objects come later (TODO(#4)).
#pragma once

#include <GL/gl.h>

#include <functional>
#include <optional>
#include <vector>

#include "math/mat.h"
#include "math/vec.h"
#include "gl/pixel_transfer.h"
#include "gl/texture.h"
#include "raster/framebuffer.h"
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
/// Supported line width and point size ranges (pixels).
constexpr float MaxLineWidth = 255.0f;
constexpr float MaxPointSize = 255.0f;

/// A vertex of immediate mode after glVertex: object-space position and the current colour.
struct ImmediateVertex {
    vec4 position;
    vec4 color;
};

class Context;
/// One command compiled into a display list: run with the executing context (gl/dispatch.h).
using ListCommand = std::function<void(Context&)>;

class Context {
  public:
    Context();

    /// Binds the render target; the first binding sets viewport and scissor to its size, as a
    /// first MakeCurrent does. Replaces any earlier target.
    void bindFramebuffer(Framebuffer&& fb);
    Framebuffer* framebuffer() { return fb_ ? &*fb_ : nullptr; }

    // Errors. @see GL 1.5 §2.5
    /// Records `error` unless an earlier one is still pending (the first error is kept).
    void setError(GLenum error);
    /// glGetError: returns the pending error and clears it.
    GLenum getError();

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
    void blendEquation(GLenum mode);
    void cullFace(GLenum mode);
    void frontFace(GLenum mode);
    void shadeModel(GLenum mode);
    void lineWidth(float width);
    void pointSize(float size);
    void polygonMode(GLenum face, GLenum mode);
    void polygonOffset(float factor, float units);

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

    // Immediate mode. @see GL 1.5 §2.6
    void begin(GLenum mode);
    void end();
    void vertex(float x, float y, float z, float w);
    void color(float r, float g, float b, float a);

    void flush() {}
    void finish() {}

    // Queries. @see GL 1.5 §6.1
    void getFloatv(GLenum pname, GLfloat* out);
    void getIntegerv(GLenum pname, GLint* out);
    const GLubyte* getString(GLenum name);

    // Display lists (gl/display_list.cpp). @see GL 1.5 §5.4
    bool compilingList() const { return compiling_ != 0; }
    bool executingWhileCompiling() const { return compileAndExecute_; }
    void recordCommand(ListCommand cmd);

    // Texture and pixel-transfer state (gl/texture.*, gl/pixel_transfer.*).
    TextureManager& textures() { return textures_; }
    const TextureManager& textures() const { return textures_; }
    PixelStore& pixelStore() { return pixelStore_; }
    bool texture2DEnabled() const { return texture2D_; }

    // State read by tests and by the draw.
    GLenum matrixModeValue() const { return matrixMode_; }
    const MatrixStack& stack(GLenum mode) const;
    bool insideBeginEnd() const { return primitive_.has_value(); }
    const vec4& currentColor() const { return color_; }
    /// The fixed-function state of raster/ that the current GL state gives.
    PipelineState pipelineState() const;

  private:
    /// True outside glBegin/glEnd; inside records INVALID_OPERATION and returns false.
    bool outside();
    MatrixStack& currentStack();
    /// Draws the vertices collected since glBegin as primitive `mode`.
    void drawImmediate(GLenum mode);

    std::optional<Framebuffer> fb_;
    Renderer renderer_;
    GLenum error_ = GL_NO_ERROR;

    // Current attributes (GL 1.5 table 6.5).
    vec4 color_{1, 1, 1, 1};
    vec3 normal_{0, 0, 1};
    vec4 texCoord_{0, 0, 0, 1};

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
    GLenum blendSrc_ = GL_ONE, blendDst_ = GL_ZERO, blendEq_ = GL_FUNC_ADD;
    GLenum polygonModeFront_ = GL_FILL, polygonModeBack_ = GL_FILL;
    GLenum shadeModel_ = GL_SMOOTH;

    TextureManager textures_;
    PixelStore pixelStore_;
    bool texture2D_ = false;  ///< glEnable(GL_TEXTURE_2D)

    GLuint compiling_ = 0;  ///< the list being compiled by glNewList, 0 when none
    bool compileAndExecute_ = false;
    std::vector<ListCommand> listBeingCompiled_;

    std::optional<GLenum> primitive_;  ///< set between glBegin and glEnd
    std::vector<ImmediateVertex> vertices_;
};

/// The calling thread's current context, or null (entry points are then no-ops).
Context* currentContext();
void setCurrentContext(Context* ctx);

}  // namespace sgl::gl
