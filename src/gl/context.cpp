// SPDX-License-Identifier: MIT
#include "gl/context.h"

#include <algorithm>
#include <cmath>

#include "math/transform.h"
#include "shader/builtin_programs.h"

namespace sgl::gl {

bool MatrixStack::push() {
    if (depth() >= maxDepth_) return false;
    stack_.push_back(stack_.back());
    return true;
}

bool MatrixStack::pop() {
    if (depth() <= 1) return false;
    stack_.pop_back();
    return true;
}

namespace {

thread_local Context* tlsCurrent = nullptr;

/// The fixed-function vertex stage of this first step: gl_Position = projection * modelview *
/// position, the primary colour as varyings 0..3 (smooth or flat). TODO(#4): lighting, fog and
/// texturing join here as more varyings and fragment terms.
class FixedFunctionProgram final : public Program {
  public:
    mat4 clipFromObject;
    bool flat = false;

    VaryingLayout layout() const override {
        VaryingLayout l;
        l.count = 4;
        l.set(0, 4, flat ? Interpolation::Flat : Interpolation::Smooth);
        return l;
    }
    void vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const override {
        out.gl_Position = clipFromObject * in.attrib[attrib::Position].fetch(index);
        const vec4 c = in.attrib[attrib::Color].fetch(index);
        for (int k = 0; k < 4; ++k) out.varyings[k] = c[k];
    }
    void fragment(FragmentQuad& quad) const override {
        for (int i = 0; i < 4; ++i) quad.gl_FragColor[i] = quad.varying4(0, i);
    }
};

std::optional<CompareFunc> toCompareFunc(GLenum f) {
    switch (f) {
        case GL_NEVER:
            return CompareFunc::Never;
        case GL_LESS:
            return CompareFunc::Less;
        case GL_EQUAL:
            return CompareFunc::Equal;
        case GL_LEQUAL:
            return CompareFunc::LessEqual;
        case GL_GREATER:
            return CompareFunc::Greater;
        case GL_NOTEQUAL:
            return CompareFunc::NotEqual;
        case GL_GEQUAL:
            return CompareFunc::GreaterEqual;
        case GL_ALWAYS:
            return CompareFunc::Always;
        default:
            return std::nullopt;
    }
}

std::optional<BlendFactor> toBlendFactor(GLenum f) {
    switch (f) {
        case GL_ZERO:
            return BlendFactor::Zero;
        case GL_ONE:
            return BlendFactor::One;
        case GL_SRC_COLOR:
            return BlendFactor::SrcColor;
        case GL_ONE_MINUS_SRC_COLOR:
            return BlendFactor::OneMinusSrcColor;
        case GL_DST_COLOR:
            return BlendFactor::DstColor;
        case GL_ONE_MINUS_DST_COLOR:
            return BlendFactor::OneMinusDstColor;
        case GL_SRC_ALPHA:
            return BlendFactor::SrcAlpha;
        case GL_ONE_MINUS_SRC_ALPHA:
            return BlendFactor::OneMinusSrcAlpha;
        case GL_DST_ALPHA:
            return BlendFactor::DstAlpha;
        case GL_ONE_MINUS_DST_ALPHA:
            return BlendFactor::OneMinusDstAlpha;
        case GL_CONSTANT_COLOR:
            return BlendFactor::ConstantColor;
        case GL_ONE_MINUS_CONSTANT_COLOR:
            return BlendFactor::OneMinusConstantColor;
        case GL_CONSTANT_ALPHA:
            return BlendFactor::ConstantAlpha;
        case GL_ONE_MINUS_CONSTANT_ALPHA:
            return BlendFactor::OneMinusConstantAlpha;
        case GL_SRC_ALPHA_SATURATE:
            return BlendFactor::SrcAlphaSaturate;
        default:
            return std::nullopt;
    }
}

std::optional<BlendEquation> toBlendEquation(GLenum e) {
    switch (e) {
        case GL_FUNC_ADD:
            return BlendEquation::Add;
        case GL_FUNC_SUBTRACT:
            return BlendEquation::Subtract;
        case GL_FUNC_REVERSE_SUBTRACT:
            return BlendEquation::ReverseSubtract;
        case GL_MIN:
            return BlendEquation::Min;
        case GL_MAX:
            return BlendEquation::Max;
        default:
            return std::nullopt;
    }
}

std::optional<PolygonMode> toPolygonMode(GLenum m) {
    switch (m) {
        case GL_FILL:
            return PolygonMode::Fill;
        case GL_LINE:
            return PolygonMode::Line;
        case GL_POINT:
            return PolygonMode::Point;
        default:
            return std::nullopt;
    }
}

bool isFace(GLenum f) { return f == GL_FRONT || f == GL_BACK || f == GL_FRONT_AND_BACK; }

bool isPrimitive(GLenum m) { return m <= GL_POLYGON; }  // GL_POINTS (0) .. GL_POLYGON (9)

double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

}  // namespace

Context* currentContext() { return tlsCurrent; }
void setCurrentContext(Context* ctx) { tlsCurrent = ctx; }

Context::Context() = default;

void Context::bindFramebuffer(Framebuffer&& fb) {
    fb_.emplace(std::move(fb));
    if (!viewportSet_) {
        state_.viewport.x = state_.viewport.y = 0;
        state_.viewport.width = fb_->width();
        state_.viewport.height = fb_->height();
        state_.scissor = {0, 0, fb_->width(), fb_->height()};
        viewportSet_ = true;
    }
}

void Context::recordCommand(ListCommand cmd) { listBeingCompiled_.push_back(std::move(cmd)); }

void Context::setError(GLenum error) {
    if (error_ == GL_NO_ERROR) error_ = error;
}

GLenum Context::getError() {
    if (!outside()) return GL_NO_ERROR;
    const GLenum e = error_;
    error_ = GL_NO_ERROR;
    return e;
}

bool Context::outside() {
    if (!primitive_) return true;
    setError(GL_INVALID_OPERATION);
    return false;
}

void Context::clear(GLbitfield mask) {
    if (!outside()) return;
    constexpr GLbitfield Known =
        GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
    if (mask & ~Known) return setError(GL_INVALID_VALUE);
    if (!fb_) return;
    const Rect* sc = state_.scissorTest ? &state_.scissor : nullptr;
    if (mask & GL_COLOR_BUFFER_BIT) fb_->clearColor(clearColor_, sc, state_.colorWrite);
    if ((mask & GL_DEPTH_BUFFER_BIT) && state_.depthWrite) fb_->clearDepth(clearDepth_, sc);
    // TODO(#4): stencil and accumulation buffers.
}

void Context::clearColor(float r, float g, float b, float a) {
    if (!outside()) return;
    // GL 1.5 clamps clear values to [0, 1].
    clearColor_ = {std::clamp(r, 0.0f, 1.0f), std::clamp(g, 0.0f, 1.0f), std::clamp(b, 0.0f, 1.0f),
                   std::clamp(a, 0.0f, 1.0f)};
}

void Context::clearDepth(double depth) {
    if (!outside()) return;
    clearDepth_ = clamp01(depth);
}

void Context::viewport(GLint x, GLint y, GLsizei width, GLsizei height) {
    if (!outside()) return;
    if (width < 0 || height < 0) return setError(GL_INVALID_VALUE);
    state_.viewport.x = x;
    state_.viewport.y = y;
    state_.viewport.width = width;
    state_.viewport.height = height;
    viewportSet_ = true;
}

void Context::depthRange(double zNear, double zFar) {
    if (!outside()) return;
    state_.viewport.depthNear = float(clamp01(zNear));
    state_.viewport.depthFar = float(clamp01(zFar));
}

void Context::scissor(GLint x, GLint y, GLsizei width, GLsizei height) {
    if (!outside()) return;
    if (width < 0 || height < 0) return setError(GL_INVALID_VALUE);
    state_.scissor = {x, y, width, height};
}

void Context::enable(GLenum cap, bool on) {
    if (!outside()) return;
    switch (cap) {
        case GL_DEPTH_TEST:
            state_.depthTest = on;
            break;
        case GL_CULL_FACE:
            cullEnabled_ = on;
            break;
        case GL_BLEND:
            state_.blend.enabled = on;
            break;
        case GL_SCISSOR_TEST:
            state_.scissorTest = on;
            break;
        case GL_POLYGON_OFFSET_FILL:
            state_.polygonOffset.fill = on;
            break;
        case GL_POLYGON_OFFSET_LINE:
            state_.polygonOffset.line = on;
            break;
        case GL_POLYGON_OFFSET_POINT:
            state_.polygonOffset.point = on;
            break;
        default:
            setError(GL_INVALID_ENUM);  // TODO(#4): lighting, texture, fog, normalize
    }
}

bool Context::isEnabled(GLenum cap) {
    if (!outside()) return false;
    switch (cap) {
        case GL_DEPTH_TEST:
            return state_.depthTest;
        case GL_CULL_FACE:
            return cullEnabled_;
        case GL_BLEND:
            return state_.blend.enabled;
        case GL_SCISSOR_TEST:
            return state_.scissorTest;
        case GL_POLYGON_OFFSET_FILL:
            return state_.polygonOffset.fill;
        case GL_POLYGON_OFFSET_LINE:
            return state_.polygonOffset.line;
        case GL_POLYGON_OFFSET_POINT:
            return state_.polygonOffset.point;
        default:
            setError(GL_INVALID_ENUM);
            return false;
    }
}

void Context::depthFunc(GLenum func) {
    if (!outside()) return;
    const auto f = toCompareFunc(func);
    if (!f) return setError(GL_INVALID_ENUM);
    depthFunc_ = func;
    state_.depthFunc = *f;
}

void Context::depthMask(bool write) {
    if (!outside()) return;
    state_.depthWrite = write;
}

void Context::colorMask(bool r, bool g, bool b, bool a) {
    if (!outside()) return;
    state_.colorWrite[0] = r;
    state_.colorWrite[1] = g;
    state_.colorWrite[2] = b;
    state_.colorWrite[3] = a;
}

void Context::blendFunc(GLenum src, GLenum dst) {
    if (!outside()) return;
    const auto s = toBlendFactor(src), d = toBlendFactor(dst);
    // GL 1.5 §4.1.8: SRC_ALPHA_SATURATE is a source factor only.
    if (!s || !d || dst == GL_SRC_ALPHA_SATURATE) return setError(GL_INVALID_ENUM);
    blendSrc_ = src;
    blendDst_ = dst;
    state_.blend.srcRgb = state_.blend.srcAlpha = *s;
    state_.blend.dstRgb = state_.blend.dstAlpha = *d;
}

void Context::blendEquation(GLenum mode) {
    if (!outside()) return;
    const auto e = toBlendEquation(mode);
    if (!e) return setError(GL_INVALID_ENUM);
    blendEq_ = mode;
    state_.blend.eqRgb = state_.blend.eqAlpha = *e;
}

void Context::cullFace(GLenum mode) {
    if (!outside()) return;
    if (!isFace(mode)) return setError(GL_INVALID_ENUM);
    cullFace_ = mode;
}

void Context::frontFace(GLenum mode) {
    if (!outside()) return;
    if (mode != GL_CW && mode != GL_CCW) return setError(GL_INVALID_ENUM);
    frontFace_ = mode;
}

void Context::shadeModel(GLenum mode) {
    if (!outside()) return;
    if (mode != GL_FLAT && mode != GL_SMOOTH) return setError(GL_INVALID_ENUM);
    shadeModel_ = mode;
}

void Context::lineWidth(float width) {
    if (!outside()) return;
    if (!(width > 0.0f)) return setError(GL_INVALID_VALUE);
    state_.lineWidth = std::min(width, MaxLineWidth);
}

void Context::pointSize(float size) {
    if (!outside()) return;
    if (!(size > 0.0f)) return setError(GL_INVALID_VALUE);
    state_.pointSize = std::min(size, MaxPointSize);
}

void Context::polygonMode(GLenum face, GLenum mode) {
    if (!outside()) return;
    const auto m = toPolygonMode(mode);
    if (!isFace(face) || !m) return setError(GL_INVALID_ENUM);
    if (face != GL_BACK) {
        polygonModeFront_ = mode;
        state_.polygonModeFront = *m;
    }
    if (face != GL_FRONT) {
        polygonModeBack_ = mode;
        state_.polygonModeBack = *m;
    }
}

void Context::polygonOffset(float factor, float units) {
    if (!outside()) return;
    state_.polygonOffset.factor = factor;
    state_.polygonOffset.units = units;
}

// ---- Matrices ----------------------------------------------------------------------------

MatrixStack& Context::currentStack() {
    switch (matrixMode_) {
        case GL_PROJECTION:
            return projection_;
        case GL_TEXTURE:
            return texture_;
        default:
            return modelview_;
    }
}

const MatrixStack& Context::stack(GLenum mode) const {
    switch (mode) {
        case GL_PROJECTION:
            return projection_;
        case GL_TEXTURE:
            return texture_;
        default:
            return modelview_;
    }
}

void Context::matrixMode(GLenum mode) {
    if (!outside()) return;
    if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE)
        return setError(GL_INVALID_ENUM);
    matrixMode_ = mode;
}

void Context::loadIdentity() {
    if (!outside()) return;
    currentStack().top() = mat4();
}

void Context::loadMatrix(const mat4& m) {
    if (!outside()) return;
    currentStack().top() = m;
}

void Context::multMatrix(const mat4& m) {
    if (!outside()) return;
    currentStack().top() *= m;  // GL post-multiplies: C = C * M
}

void Context::pushMatrix() {
    if (!outside()) return;
    if (!currentStack().push()) setError(GL_STACK_OVERFLOW);
}

void Context::popMatrix() {
    if (!outside()) return;
    if (!currentStack().pop()) setError(GL_STACK_UNDERFLOW);
}

void Context::translate(float x, float y, float z) { multMatrix(sgl::translate({x, y, z})); }

void Context::rotate(float angleDegrees, float x, float y, float z) {
    multMatrix(rotateDegrees(angleDegrees, {x, y, z}));
}

void Context::scale(float x, float y, float z) { multMatrix(sgl::scale({x, y, z})); }

void Context::frustum(double l, double r, double b, double t, double n, double f) {
    if (!outside()) return;
    // GL 1.5 §2.11.2: INVALID_VALUE when n or f is not positive, or l = r, b = t, n = f.
    if (!(n > 0.0) || !(f > 0.0) || l == r || b == t || n == f) return setError(GL_INVALID_VALUE);
    multMatrix(sgl::frustum(float(l), float(r), float(b), float(t), float(n), float(f)));
}

void Context::ortho(double l, double r, double b, double t, double n, double f) {
    if (!outside()) return;
    if (l == r || b == t || n == f) return setError(GL_INVALID_VALUE);
    multMatrix(sgl::ortho(float(l), float(r), float(b), float(t), float(n), float(f)));
}

// ---- Immediate mode ----------------------------------------------------------------------

void Context::begin(GLenum mode) {
    if (!outside()) return;
    if (!isPrimitive(mode)) return setError(GL_INVALID_ENUM);
    primitive_ = mode;
    vertices_.clear();
}

void Context::end() {
    if (!primitive_) return setError(GL_INVALID_OPERATION);
    const GLenum mode = *primitive_;
    primitive_.reset();
    drawImmediate(mode);
    vertices_.clear();
}

void Context::vertex(float x, float y, float z, float w) {
    // Outside glBegin/glEnd a vertex has no effect (GL 1.5 §2.6.3: undefined; we ignore it).
    if (!primitive_) return;
    vertices_.push_back({{x, y, z, w}, color_});
}

void Context::color(float r, float g, float b, float a) { color_ = {r, g, b, a}; }

PipelineState Context::pipelineState() const {
    PipelineState s = state_;
    s.cull = !cullEnabled_           ? CullMode::None
             : cullFace_ == GL_FRONT ? CullMode::Front
             : cullFace_ == GL_BACK  ? CullMode::Back
                                     : CullMode::FrontAndBack;
    s.frontFace = frontFace_ == GL_CW ? FrontFace::CW : FrontFace::CCW;
    s.provokingVertex = ProvokingVertex::Last;  // flat colours are resolved in drawImmediate
    return s;
}

void Context::drawImmediate(GLenum mode) {
    if (!fb_) return;
    const std::vector<ImmediateVertex>& v = vertices_;
    const size_t n = v.size();
    // Step 1: decompose the GL primitive into independent points, lines or triangles,
    // remembering each one's provoking vertex: GL 1.5 table 2.2 (flat shading) takes the
    // last vertex of each primitive, except GL_POLYGON which takes the first.
    // TODO(#4): polygon mode LINE must draw only the original edges of quads and polygons
    // (GL edge flags), not the diagonals this decomposition adds.
    std::vector<ImmediateVertex> out;
    Topology topology = Topology::Triangles;
    int perPrim = 3;
    auto emit = [&](std::initializer_list<size_t> idx, size_t provoking) {
        for (size_t i : idx) {
            ImmediateVertex x = v[i];
            if (shadeModel_ == GL_FLAT) x.color = v[provoking].color;
            out.push_back(x);
        }
    };
    switch (mode) {
        case GL_POINTS:
            topology = Topology::Points, perPrim = 1;
            for (size_t i = 0; i < n; ++i) emit({i}, i);
            break;
        case GL_LINES:
            topology = Topology::Lines, perPrim = 2;
            for (size_t i = 0; i + 1 < n; i += 2) emit({i, i + 1}, i + 1);
            break;
        case GL_LINE_STRIP:
        case GL_LINE_LOOP:
            topology = Topology::Lines, perPrim = 2;
            for (size_t i = 0; i + 1 < n; ++i) emit({i, i + 1}, i + 1);
            if (mode == GL_LINE_LOOP && n >= 2) emit({n - 1, 0}, 0);
            break;
        case GL_TRIANGLES:
            for (size_t i = 0; i + 2 < n; i += 3) emit({i, i + 1, i + 2}, i + 2);
            break;
        case GL_TRIANGLE_STRIP:
            // Odd triangles swap their first two vertices to keep the strip's orientation.
            for (size_t i = 0; i + 2 < n; ++i) {
                if (i % 2 == 0)
                    emit({i, i + 1, i + 2}, i + 2);
                else
                    emit({i + 1, i, i + 2}, i + 2);
            }
            break;
        case GL_TRIANGLE_FAN:
            for (size_t i = 1; i + 1 < n; ++i) emit({0, i, i + 1}, i + 1);
            break;
        case GL_QUADS:
            for (size_t i = 0; i + 3 < n; i += 4) {
                emit({i, i + 1, i + 2}, i + 3);
                emit({i, i + 2, i + 3}, i + 3);
            }
            break;
        case GL_QUAD_STRIP:
            // Quad k has the polygon order v(2k), v(2k+1), v(2k+3), v(2k+2) (GL 1.5 §2.6.1).
            for (size_t i = 0; i + 3 < n; i += 2) {
                emit({i, i + 1, i + 3}, i + 3);
                emit({i, i + 3, i + 2}, i + 3);
            }
            break;
        case GL_POLYGON:
            for (size_t i = 1; i + 1 < n; ++i) emit({0, i, i + 1}, 0);
            break;
        default:
            return;
    }
    if (out.empty()) return;
    // Step 2: draw them with the fixed-function program.
    VertexAttribs attribs;
    attribs.vertexCount = uint32_t(out.size());
    AttribArray& pos = attribs.attrib[attrib::Position];
    pos.data = &out[0].position;
    pos.size = 4;
    pos.stride = int(sizeof(ImmediateVertex));
    AttribArray& col = attribs.attrib[attrib::Color];
    col.data = &out[0].color;
    col.size = 4;
    col.stride = int(sizeof(ImmediateVertex));
    FixedFunctionProgram program;
    program.clipFromObject = projection_.top() * modelview_.top();
    program.flat = shadeModel_ == GL_FLAT;
    DrawCall call;
    call.topology = topology;
    call.count = uint32_t(out.size() / size_t(perPrim)) * uint32_t(perPrim);
    // Inputs here are always valid, so the draw cannot fail; a failure would be a bug in gl/.
    (void)renderer_.draw(*fb_, pipelineState(), program, attribs, call);
}

// ---- Queries -----------------------------------------------------------------------------

void Context::getFloatv(GLenum pname, GLfloat* out) {
    if (!outside()) return;
    const PipelineState& s = state_;
    switch (pname) {
        case GL_VIEWPORT:
            out[0] = float(s.viewport.x), out[1] = float(s.viewport.y);
            out[2] = float(s.viewport.width), out[3] = float(s.viewport.height);
            return;
        case GL_DEPTH_RANGE:
            out[0] = s.viewport.depthNear, out[1] = s.viewport.depthFar;
            return;
        case GL_MATRIX_MODE:
            out[0] = float(matrixMode_);
            return;
        case GL_MODELVIEW_MATRIX:
        case GL_PROJECTION_MATRIX:
        case GL_TEXTURE_MATRIX: {
            const GLenum mode = pname == GL_MODELVIEW_MATRIX    ? GL_MODELVIEW
                                : pname == GL_PROJECTION_MATRIX ? GL_PROJECTION
                                                                : GL_TEXTURE;
            const float* m = stack(mode).top().data();
            std::copy(m, m + 16, out);
            return;
        }
        case GL_MODELVIEW_STACK_DEPTH:
            out[0] = float(modelview_.depth());
            return;
        case GL_PROJECTION_STACK_DEPTH:
            out[0] = float(projection_.depth());
            return;
        case GL_TEXTURE_STACK_DEPTH:
            out[0] = float(texture_.depth());
            return;
        case GL_MAX_MODELVIEW_STACK_DEPTH:
            out[0] = float(MaxModelviewStackDepth);
            return;
        case GL_MAX_PROJECTION_STACK_DEPTH:
            out[0] = float(MaxProjectionStackDepth);
            return;
        case GL_DEPTH_BITS:
            out[0] = fb_ ? float(depthBits(fb_->depthFormat())) : 0.0f;
            return;
        case GL_COLOR_CLEAR_VALUE:
            for (int k = 0; k < 4; ++k) out[k] = clearColor_[k];
            return;
        case GL_CURRENT_COLOR:
            for (int k = 0; k < 4; ++k) out[k] = color_[k];
            return;
        case GL_LINE_WIDTH:
            out[0] = s.lineWidth;
            return;
        case GL_POINT_SIZE:
            out[0] = s.pointSize;
            return;
        case GL_DEPTH_FUNC:
            out[0] = float(depthFunc_);
            return;
        case GL_SHADE_MODEL:
            out[0] = float(shadeModel_);
            return;
        default:
            setError(GL_INVALID_ENUM);
    }
}

void Context::getIntegerv(GLenum pname, GLint* out) {
    if (!outside()) return;
    switch (pname) {
        // Enum-valued and integer state, exact.
        case GL_VIEWPORT:
            out[0] = state_.viewport.x, out[1] = state_.viewport.y;
            out[2] = state_.viewport.width, out[3] = state_.viewport.height;
            return;
        case GL_MATRIX_MODE:
            out[0] = GLint(matrixMode_);
            return;
        case GL_DEPTH_FUNC:
            out[0] = GLint(depthFunc_);
            return;
        case GL_SHADE_MODEL:
            out[0] = GLint(shadeModel_);
            return;
        case GL_CULL_FACE_MODE:
            out[0] = GLint(cullFace_);
            return;
        case GL_FRONT_FACE:
            out[0] = GLint(frontFace_);
            return;
        case GL_DEPTH_BITS:
            out[0] = fb_ ? depthBits(fb_->depthFormat()) : 0;
            return;
        case GL_MODELVIEW_STACK_DEPTH:
            out[0] = modelview_.depth();
            return;
        case GL_PROJECTION_STACK_DEPTH:
            out[0] = projection_.depth();
            return;
        case GL_TEXTURE_STACK_DEPTH:
            out[0] = texture_.depth();
            return;
        case GL_MAX_MODELVIEW_STACK_DEPTH:
            out[0] = MaxModelviewStackDepth;
            return;
        case GL_MAX_PROJECTION_STACK_DEPTH:
            out[0] = MaxProjectionStackDepth;
            return;
        case GL_MODELVIEW_MATRIX:
        case GL_PROJECTION_MATRIX:
        case GL_TEXTURE_MATRIX: {
            // GL 1.5 §6.1.2: float state read as integers is rounded to nearest.
            GLfloat m[16];
            getFloatv(pname, m);
            for (int k = 0; k < 16; ++k) out[k] = GLint(std::lround(m[k]));
            return;
        }
        default:
            setError(GL_INVALID_ENUM);
    }
}

const GLubyte* Context::getString(GLenum name) {
    if (!outside()) return nullptr;
    const char* s = nullptr;
    switch (name) {
        case GL_VENDOR:
            s = "softgl";
            break;
        case GL_RENDERER:
            s = "softgl software rasterizer";
            break;
        case GL_VERSION:
            s = "1.5 softgl";
            break;
        case GL_EXTENSIONS:
            s = "";
            break;
        default:
            setError(GL_INVALID_ENUM);
            return nullptr;
    }
    return reinterpret_cast<const GLubyte*>(s);
}

}  // namespace sgl::gl
