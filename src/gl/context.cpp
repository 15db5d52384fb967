// SPDX-License-Identifier: MIT
#include "gl/context.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <type_traits>

#include "gl/attrib_stack.h"
#include "gl/enums.h"
#include "gl/fixed_function.h"
#include "math/transform.h"
#include "shader/builtin_programs.h"
#include "util/thread_pool.h"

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

/// What a CompactVertex gives a draw; the colour and texture coordinates are current values.
constexpr RecordedArrays CompactAttribs{false, true, false, true};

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

/// Clamps to [0, 1]; NaN gives 0 (std::clamp would pass NaN through into the state).
double clamp01(double v) { return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0; }
float clamp01f(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

}  // namespace

// initial-exec (context.h): every gl* call reads this, and in a shared library the default
// (general-dynamic) model makes each read a call to __tls_get_addr. One pointer fits the
// static TLS surplus glibc keeps for libraries loaded with dlopen, so libsoftgl.so still loads
// either way (Mesa's libGL does the same for its current context).
constinit __attribute__((tls_model("initial-exec"))) thread_local Context* tlsCurrent = nullptr;

void setCurrentContext(Context* ctx) { tlsCurrent = ctx; }

Context::Context() {
    // Capabilities softgl accepts but does not implement, with their initial values.
    for (GLenum cap : {GL_DITHER}) inertCaps_[cap] = true;
    for (GLenum cap : {GL_LINE_SMOOTH,     GL_POINT_SMOOTH,         GL_POLYGON_SMOOTH,
                       GL_LINE_STIPPLE,    GL_POLYGON_STIPPLE,      GL_STENCIL_TEST,
                       GL_COLOR_LOGIC_OP,  GL_INDEX_LOGIC_OP,       GL_TEXTURE_1D,
                       GL_TEXTURE_GEN_S,   GL_TEXTURE_GEN_T,        GL_TEXTURE_GEN_R,
                       GL_TEXTURE_GEN_Q,   GL_CLIP_PLANE0,          GL_CLIP_PLANE1,
                       GL_CLIP_PLANE2,     GL_CLIP_PLANE3,          GL_CLIP_PLANE4,
                       GL_CLIP_PLANE5,     GL_AUTO_NORMAL,          GL_MAP1_VERTEX_3,
                       GL_MAP1_VERTEX_4,   GL_MAP2_VERTEX_3,        GL_MAP2_VERTEX_4,
                       GL_MAP1_COLOR_4,    GL_MAP2_COLOR_4,         GL_MAP1_NORMAL,
                       GL_MAP2_NORMAL,     GL_MAP1_TEXTURE_COORD_2, GL_MAP2_TEXTURE_COORD_2,
                       GL_COLOR_SUM,       GL_MULTISAMPLE,          GL_SAMPLE_ALPHA_TO_COVERAGE,
                       GL_SAMPLE_COVERAGE, GL_TEXTURE_3D,           GL_TEXTURE_CUBE_MAP,
                       GL_FOG_COORD_SRC})
        inertCaps_[cap] = false;
    inertCaps_.erase(GL_FOG_COORD_SRC);  // not a capability
    for (GLenum h : {GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT,
                     GL_POLYGON_SMOOTH_HINT, GL_FOG_HINT, GL_GENERATE_MIPMAP_HINT,
                     GL_TEXTURE_COMPRESSION_HINT})
        hints_[h] = GL_DONT_CARE;
}

Context::~Context() = default;

void Context::bindFramebuffer(Framebuffer&& fb) {
    resolveClears();
    fb_.emplace(std::move(fb));
    if (!viewportSet_) {
        state_.viewport.x = state_.viewport.y = 0;
        state_.viewport.width = fb_->width();
        state_.viewport.height = fb_->height();
        state_.scissor = {0, 0, fb_->width(), fb_->height()};
        viewportSet_ = true;
    }
}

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
    // Deferred (issue #5's fast clears): the next draw clears each tile as it rasterizes it,
    // and framebuffer(), glFlush and glFinish apply what is left.
    if (mask & GL_COLOR_BUFFER_BIT) fb_->deferClearColor(clearColor_, sc, state_.colorWrite);
    if ((mask & GL_DEPTH_BUFFER_BIT) && state_.depthWrite) fb_->deferClearDepth(clearDepth_, sc);
    // softgl has no stencil or accumulation buffer (docs/GL.md): those bits clear nothing.
}

void Context::clearColor(float r, float g, float b, float a) {
    if (!outside()) return;
    // GL 1.5 clamps clear values to [0, 1].
    clearColor_ = {clamp01f(r), clamp01f(g), clamp01f(b), clamp01f(a)};
}

void Context::clearDepth(double depth) {
    if (!outside()) return;
    clearDepth_ = clamp01(depth);
}

void Context::viewport(GLint x, GLint y, GLsizei width, GLsizei height) {
    if (!outside()) return;
    if (width < 0 || height < 0) return setError(GL_INVALID_VALUE);
    // §2.11.1: width and height are clamped to GL_MAX_VIEWPORT_DIMS when specified.
    state_.viewport.x = x;
    state_.viewport.y = y;
    state_.viewport.width = std::min(width, MaxViewportDim);
    state_.viewport.height = std::min(height, MaxViewportDim);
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
            return;
        case GL_CULL_FACE:
            cullEnabled_ = on;
            return;
        case GL_BLEND:
            state_.blend.enabled = on;
            return;
        case GL_SCISSOR_TEST:
            state_.scissorTest = on;
            return;
        case GL_POLYGON_OFFSET_FILL:
            state_.polygonOffset.fill = on;
            return;
        case GL_POLYGON_OFFSET_LINE:
            state_.polygonOffset.line = on;
            return;
        case GL_POLYGON_OFFSET_POINT:
            state_.polygonOffset.point = on;
            return;
        case GL_ALPHA_TEST:
            alphaTest_ = on;
            return;
        case GL_LIGHTING:
            lighting_.enabled = on;
            return;
        case GL_COLOR_MATERIAL:
            lighting_.colorMaterial = on;
            trackColorMaterial();
            return;
        case GL_NORMALIZE:
            lighting_.normalize = on;
            return;
        case GL_RESCALE_NORMAL:
            lighting_.rescaleNormal = on;
            return;
        case GL_FOG:
            fog_.enabled = on;
            return;
        case GL_TEXTURE_2D:
            texture2D_ = on;
            return;
        default:
            break;
    }
    if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + MaxLights) {
        lighting_.lights[cap - GL_LIGHT0].enabled = on;
        return;
    }
    auto it = inertCaps_.find(cap);
    if (it == inertCaps_.end()) return setError(GL_INVALID_ENUM);
    it->second = on;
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
        case GL_ALPHA_TEST:
            return alphaTest_;
        case GL_LIGHTING:
            return lighting_.enabled;
        case GL_COLOR_MATERIAL:
            return lighting_.colorMaterial;
        case GL_NORMALIZE:
            return lighting_.normalize;
        case GL_RESCALE_NORMAL:
            return lighting_.rescaleNormal;
        case GL_FOG:
            return fog_.enabled;
        case GL_TEXTURE_2D:
            return texture2D_;
        // Client state (GL 1.5 §2.8) is queried with glIsEnabled too.
        case GL_VERTEX_ARRAY:
            return arrays_.vertex.enabled;
        case GL_NORMAL_ARRAY:
            return arrays_.normal.enabled;
        case GL_COLOR_ARRAY:
            return arrays_.color.enabled;
        case GL_TEXTURE_COORD_ARRAY:
            return arrays_.texCoord.enabled;
        case GL_EDGE_FLAG_ARRAY:
            return arrays_.edgeFlag.enabled;
        case GL_INDEX_ARRAY:
            return false;  // colour-index mode only: never enabled
        default:
            break;
    }
    if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + MaxLights)
        return lighting_.lights[cap - GL_LIGHT0].enabled;
    auto it = inertCaps_.find(cap);
    if (it == inertCaps_.end()) {
        setError(GL_INVALID_ENUM);
        return false;
    }
    return it->second;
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

void Context::blendFunc(GLenum src, GLenum dst) { blendFuncSeparate(src, dst, src, dst); }

void Context::blendFuncSeparate(GLenum srcRgb, GLenum dstRgb, GLenum srcAlpha, GLenum dstAlpha) {
    if (!outside()) return;
    const auto sr = toBlendFactor(srcRgb), dr = toBlendFactor(dstRgb);
    const auto sa = toBlendFactor(srcAlpha), da = toBlendFactor(dstAlpha);
    // GL 1.5 §4.1.8: SRC_ALPHA_SATURATE is a source factor only.
    if (!sr || !dr || !sa || !da || dstRgb == GL_SRC_ALPHA_SATURATE ||
        dstAlpha == GL_SRC_ALPHA_SATURATE)
        return setError(GL_INVALID_ENUM);
    blendSrcRgb_ = srcRgb, blendDstRgb_ = dstRgb;
    blendSrcAlpha_ = srcAlpha, blendDstAlpha_ = dstAlpha;
    state_.blend.srcRgb = *sr, state_.blend.dstRgb = *dr;
    state_.blend.srcAlpha = *sa, state_.blend.dstAlpha = *da;
}

void Context::blendColor(float r, float g, float b, float a) {
    if (!outside()) return;
    state_.blend.constant = vec4(clamp01f(r), clamp01f(g), clamp01f(b), clamp01f(a));
}

void Context::alphaFunc(GLenum func, float ref) {
    if (!outside()) return;
    if (!toCompareFunc(func)) return setError(GL_INVALID_ENUM);
    alphaFunc_ = func;
    alphaRef_ = clamp01f(ref);
}

void Context::hint(GLenum target, GLenum mode) {
    if (!outside()) return;
    if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE)
        return setError(GL_INVALID_ENUM);
    auto it = hints_.find(target);
    if (it == hints_.end()) return setError(GL_INVALID_ENUM);
    it->second = mode;  // hints change nothing in softgl: every path is exact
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
    if (!isFaceEnum(mode)) return setError(GL_INVALID_ENUM);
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
    lineWidth_ = width;  // queries return the value as given; drawing clamps (as Mesa does)
    state_.lineWidth = std::min(width, MaxLineWidth);
}

void Context::pointSize(float size) {
    if (!outside()) return;
    if (!(size > 0.0f)) return setError(GL_INVALID_VALUE);
    pointSize_ = size;
    state_.pointSize = std::min(size, MaxPointSize);
}

void Context::polygonMode(GLenum face, GLenum mode) {
    if (!outside()) return;
    const auto m = toPolygonMode(mode);
    if (!isFaceEnum(face) || !m) return setError(GL_INVALID_ENUM);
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
    if (!isPrimitiveMode(mode)) return setError(GL_INVALID_ENUM);
    primitive_ = mode;
    vertices_.clear();
    compactVertices_.clear();
    compact_ = true;
}

void Context::vertexAndDrawPart(float x, float y, float z, float w) {
    if (compact_) {
        appendCompact(x, y, z, w);
        if (compactVertices_.size() >= immediatePartVertices_) drawImmediatePart();
        return;
    }
    ImmediateVertex& v = vertices_.emplace_back(current_);
    v.position = {x, y, z, w};
    if (vertices_.size() >= immediatePartVertices_) drawImmediatePart();
}

void Context::expandCompact() {
    // compact_ is set only between glBegin and glEnd, where vertices_ is empty.
    compact_ = false;
    vertices_.reserve(compactVertices_.size());
    for (const CompactVertex& c : compactVertices_) {
        ImmediateVertex& v = vertices_.emplace_back(current_);
        v.position = c.position;
        v.normal = c.normal;
        v.edgeFlag = c.edgeFlag;
    }
    compactVertices_.clear();
}

void Context::drawImmediatePart() {
    // A long glBegin/glEnd is drawn in parts, so memory stays bounded and the vertices are
    // still in cache when drawn. A part ends on a primitive boundary and strips carry their
    // last vertices over (with an even count of triangles drawn, so the winding parity of the
    // strip is unchanged): the image is that of one draw. Loops, fans and polygons need their
    // first vertex to the end and are drawn whole at glEnd.
    const GLenum mode = *primitive_;
    size_t draw = 0, keep = 0;
    const size_t n = compact_ ? compactVertices_.size() : vertices_.size();
    switch (mode) {
        case GL_POINTS:
            draw = n;
            break;
        case GL_LINES:
            draw = n - n % 2;
            break;
        case GL_TRIANGLES:
            draw = n - n % 3;
            break;
        case GL_QUADS:
            draw = n - n % 4;
            break;
        case GL_LINE_STRIP:
            draw = n, keep = 1;
            break;
        case GL_TRIANGLE_STRIP:
        case GL_QUAD_STRIP:
            if (n % 2 != 0) return;  // wait for the next vertex to keep the parity
            draw = n, keep = 2;
            break;
        default:
            return;
    }
    if (compact_) {
        drawVertices(mode, compactVertices_, draw, CompactAttribs);
        compactVertices_.erase(compactVertices_.begin(),
                               compactVertices_.begin() + long(draw - keep));
        return;
    }
    drawVertices(mode, vertices_, draw, {true, true, true, true});
    vertices_.erase(vertices_.begin(), vertices_.begin() + long(draw - keep));
}

void Context::color(float r, float g, float b, float a) {
    if (compact_) [[unlikely]]
        expandCompact();
    setCurrentPiece(offsetof(ImmediateVertex, color), r, g, b, a);
    trackColorMaterial();
}

void Context::edgeFlag(bool flag) { current_.edgeFlag = flag ? 1.0f : 0.0f; }

void Context::rect(float x1, float y1, float x2, float y2) {
    // GL 1.5 §2.10: exactly Begin(POLYGON) with the four corners counter-clockwise from
    // (x1, y1) when x1 < x2 and y1 < y2, then End.
    if (!outside()) return;
    begin(GL_POLYGON);
    vertex(x1, y1, 0, 1);
    vertex(x2, y1, 0, 1);
    vertex(x2, y2, 0, 1);
    vertex(x1, y2, 0, 1);
    end();
}

PipelineState Context::pipelineState() const {
    PipelineState s = state_;
    s.cull = !cullEnabled_           ? CullMode::None
             : cullFace_ == GL_FRONT ? CullMode::Front
             : cullFace_ == GL_BACK  ? CullMode::Back
                                     : CullMode::FrontAndBack;
    s.frontFace = frontFace_ == GL_CW ? FrontFace::CW : FrontFace::CCW;
    s.provokingVertex = ProvokingVertex::Last;  // GL 1.5 table 2.2
    return s;
}

namespace {

std::optional<Topology> toTopology(GLenum mode) {
    switch (mode) {
        case GL_POINTS:
            return Topology::Points;
        case GL_LINES:
            return Topology::Lines;
        case GL_LINE_STRIP:
            return Topology::LineStrip;
        case GL_LINE_LOOP:
            return Topology::LineLoop;
        case GL_TRIANGLES:
            return Topology::Triangles;
        case GL_TRIANGLE_STRIP:
            return Topology::TriangleStrip;
        case GL_TRIANGLE_FAN:
            return Topology::TriangleFan;
        case GL_QUADS:
            return Topology::Quads;
        case GL_QUAD_STRIP:
            return Topology::QuadStrip;
        case GL_POLYGON:
            return Topology::Polygon;
        default:
            return std::nullopt;
    }
}

/// Points `a` at member `offset` of an array of records (ImmediateVertex or CompactVertex).
template <typename Record>
void immediateAttrib(AttribArray& a, const std::vector<Record>& v, size_t offset, int size) {
    a.data = reinterpret_cast<const unsigned char*>(v.data()) + offset;
    a.type = AttribType::Float;
    a.size = size;
    a.stride = int(sizeof(Record));
}

}  // namespace

void Context::draw(GLenum mode, VertexAttribs& attribs, const DrawCall& callIn) {
    if (!fb_) return;
    const auto topology = toTopology(mode);
    if (!topology) return;
    DrawCall call = callIn;
    call.topology = *topology;
    FixedFunctionState f;
    f.eyeFromObject = modelview_.top();
    f.clipFromObject = projection_.top() * modelview_.top();
    f.texFromObject = texture_.top();
    f.flat = shadeModel_ == GL_FLAT;
    f.lighting = lighting_;
    if (texture2D_) {
        if (const auto t = textures_.bound2D()) {
            f.texturing = true;
            f.texture = *t;
            f.texEnv = textures_.env();
        }
    }
    f.fog = fog_;
    f.alphaTest = alphaTest_;
    f.alphaFunc = toCompareFunc(alphaFunc_).value_or(CompareFunc::Always);
    f.alphaRef = alphaRef_;
    // Current values for attributes without arrays (GL 1.5 §2.8).
    attribs.attrib[attrib::Color].constant = current_.color;
    if (!attribs.attrib[attrib::Color].data) f.constantColor = current_.color;
    attribs.attrib[attrib::Normal].constant = vec4(current_.normal, 0.0f);
    attribs.attrib[attrib::TexCoord].constant = current_.texCoord;
    attribs.edgeFlag.constant = vec4(current_.edgeFlag, 0, 0, 1);
    const FixedFunctionProgram program(f);
    // Inputs here are always valid, so the draw cannot fail; a failure would be a bug in gl/.
    (void)renderer_.draw(*fb_, pipelineState(), program, attribs, call);
}

void Context::drawRecorded(GLenum mode, const std::vector<ImmediateVertex>& v, RecordedArrays has) {
    if (!outside()) return;
    drawVertices(mode, v, v.size(), has);
}

namespace {

// Records are compared and hashed as bytes: there must be no padding in them.
static_assert(sizeof(ImmediateVertex) == 16 * sizeof(float));
static_assert(sizeof(CompactVertex) == 8 * sizeof(float));

/// The byte offset in a record of its normal (with the edge flag after it).
template <typename Record>
constexpr size_t NormalPiece = offsetof(Record, normal);

template <typename Record>
uint64_t hashRecord(const Record& v) {
    // The position and the normal (with the edge flag): the words that tell a mesh's vertices
    // apart. Records equal in them but not in colour or texture coordinates (a texture seam)
    // share a hash and only cost a comparison more: equal records are found by sameRecord, so
    // the numbering does not depend on the hash. Two independent chains, so the multiplies
    // overlap (all eight words cost 40 instructions a record, these four about half).
    static_assert(offsetof(Record, position) == 0 &&
                  offsetof(Record, edgeFlag) == NormalPiece<Record> + 12);
    uint64_t w[4];
    std::memcpy(w, reinterpret_cast<const char*>(&v), 16);
    std::memcpy(w + 2, reinterpret_cast<const char*>(&v) + NormalPiece<Record>, 16);
    const uint64_t h0 =
        ((0x9e3779b97f4a7c15ull ^ w[0]) * 0xff51afd7ed558ccdull ^ w[2]) * 0xc4ceb9fe1a85ec53ull;
    const uint64_t h1 =
        ((0xc2b2ae3d27d4eb4full ^ w[1]) * 0xff51afd7ed558ccdull ^ w[3]) * 0xc4ceb9fe1a85ec53ull;
    const uint64_t h = h0 ^ (h1 * 0x9e3779b97f4a7c15ull);
    return h ^ (h >> 29);
}

// memcmp(&a, &b, sizeof a) == 0, inline: the records' 16-byte pieces XORed and ORed into
// one, which is zero exactly when every byte matches (~13 instructions for an ImmediateVertex,
// where the library call cost more than the rest of a probe and a loop over words was not
// vectorised well).
template <typename Record>
bool sameRecord(const Record& a, const Record& b) {
    using V = uint64_t __attribute__((vector_size(16)));
    constexpr size_t Pieces = sizeof(Record) / 16;
    static_assert(Pieces == 2 || Pieces == 4);
    V x[Pieces], y[Pieces];
    std::memcpy(x, &a, sizeof x);
    std::memcpy(y, &b, sizeof y);
    V d = (x[0] ^ y[0]) | (x[1] ^ y[1]);
    if constexpr (Pieces == 4) d = d | ((x[2] ^ y[2]) | (x[3] ^ y[3]));
    return (d[0] | d[1]) == 0;
}

}  // namespace

template <typename Record>
bool Context::dedupeVertices(const std::vector<Record>& v, size_t count,
                             std::vector<Record>& uniqueRecords) {
    // A mesh sent vertex by vertex repeats each vertex about six times (once per triangle
    // using it); drawn indexed over its distinct records, each is shaded once. Records are
    // compared byte for byte, so merged vertices have identical inputs and, the vertex stage
    // being a function of its inputs, identical outputs: the image is the same.
    if (count < 96) return false;
    // Worth an indexed draw only when a good share repeats: at most 3/4 of the records
    // distinct. The scan stops as soon as more are (a stream with no repeats costs half).
    const size_t limit = count * 3 / 4;
    // At least 2 x count slots, so the table is never more than 3/8 full and needs no growing.
    size_t cap = 256;
    while (cap < 2 * count) cap *= 2;
    dedupeTable_.assign(cap, UINT32_MAX);
    uniqueRecords.clear();
    uniqueRecords.reserve(limit + 1);
    dedupeIndices_.resize(count);
    // The hashes first (independent, so they overlap), then the probes. Each vertex's slot
    // is requested Ahead vertices early, and the record it holds half that early (at 16 the
    // load of that slot still waited on memory: 64 is ~3% faster on a 262,140-vertex part).
    // Arrays in locals: the stores below would otherwise make every member be read again.
    dedupeHashes_.resize(count);
    const Record* const in = v.data();
    uint32_t* const hashes = dedupeHashes_.data();
    uint32_t* const table = dedupeTable_.data();
    uint32_t* const indices = dedupeIndices_.data();
    const uint32_t mask = uint32_t(cap - 1);
    // The hashes on the draw's threads (a third of the work; the probes stay in order, so the
    // records are numbered as one thread numbers them).
    constexpr size_t HashChunk = 16384;
    ThreadPool::shared().parallelFor(
        uint32_t((count + HashChunk - 1) / HashChunk), [&](uint32_t c) {
            const size_t end = std::min(count, (size_t(c) + 1) * HashChunk);
            for (size_t i = size_t(c) * HashChunk; i < end; ++i)
                hashes[i] = uint32_t(hashRecord(in[i])) & mask;
        });
    constexpr size_t Ahead = 64;
    // Never reallocated (reserved above), so read through a local pointer.
    const Record* const unique = uniqueRecords.data();
    uint32_t distinct = 0;  // uniqueVertices_.size()
    // Returns false when the records are too few repeats to be worth it.
    auto probe = [&](size_t i) __attribute__((always_inline)) {
        const Record& r = in[i];
        uint32_t at = hashes[i], u;
        while ((u = table[at]) != UINT32_MAX && !sameRecord(unique[u], r)) at = (at + 1) & mask;
        if (u == UINT32_MAX) {  // a new record
            if (distinct == limit) return false;
            table[at] = u = distinct++;
            uniqueRecords.push_back(r);
        }
        indices[i] = u;
        return true;
    };
    size_t i = 0;
    for (; i + Ahead < count; ++i) {  // with both prefetches, then without them
        __builtin_prefetch(&table[hashes[i + Ahead]]);
        const uint32_t u = table[hashes[i + Ahead / 2]];
        if (u != UINT32_MAX) __builtin_prefetch(&unique[u]);
        if (!probe(i)) return false;
    }
    for (; i < count; ++i)
        if (!probe(i)) return false;
    return true;
}

template <typename Record>
void Context::drawVertices(GLenum mode, const std::vector<Record>& vIn, size_t count,
                           RecordedArrays has) {
    if (count == 0) return;
    constexpr bool full = std::is_same_v<Record, ImmediateVertex>;
    std::vector<Record>& unique = [&]() -> std::vector<Record>& {
        if constexpr (full)
            return uniqueVertices_;
        else
            return uniqueCompact_;
    }();
    const bool indexed = dedupeVertices(vIn, count, unique);
    const std::vector<Record>& v = indexed ? unique : vIn;
    VertexAttribs attribs;
    attribs.vertexCount = uint32_t(indexed ? v.size() : count);
    immediateAttrib(attribs.attrib[attrib::Position], v, offsetof(Record, position), 4);
    if constexpr (full) {
        if (has.color)
            immediateAttrib(attribs.attrib[attrib::Color], v, offsetof(Record, color), 4);
        if (has.texCoord)
            immediateAttrib(attribs.attrib[attrib::TexCoord], v, offsetof(Record, texCoord), 4);
    }
    if (has.normal) immediateAttrib(attribs.attrib[attrib::Normal], v, offsetof(Record, normal), 3);
    if (has.edgeFlag) immediateAttrib(attribs.edgeFlag, v, offsetof(Record, edgeFlag), 1);
    DrawCall call;
    call.count = uint32_t(count);
    if (indexed) {
        call.indexType = IndexType::UInt32;
        call.indices = dedupeIndices_.data();
    }
    draw(mode, attribs, call);
}

void Context::end() {
    if (!primitive_) return setError(GL_INVALID_OPERATION);
    const GLenum mode = *primitive_;
    primitive_.reset();
    // Every vertex carries all current attributes, so all come from the vertex array; a
    // compact record all but the colour and texture coordinates, which are current.
    if (compact_)
        drawVertices(mode, compactVertices_, compactVertices_.size(), CompactAttribs);
    else
        drawVertices(mode, vertices_, vertices_.size(), {true, true, true, true});
    vertices_.clear();
    compactVertices_.clear();
    compact_ = false;
}

}  // namespace sgl::gl
