// SPDX-License-Identifier: MIT
// glGetBooleanv / glGetIntegerv / glGetFloatv / glGetDoublev and glGetString (GL 1.5 §6.1).
// Every state value is produced once, by queryState, as numbers plus the kind of value they
// are; the four entry points convert per §6.1.2: booleans are 0 / 1, floats read as integers
// round to nearest, colours and normals read as integers map [-1, 1] linearly onto the full
// integer range, and enums are returned as they are.
#include <algorithm>
#include <cmath>
#include <limits>

#include "gl/attrib_stack.h"
#include "gl/context.h"
#include "raster/limits.h"

namespace sgl::gl {

struct Context::StateValue {
    enum class Kind { Bool, Int, Float, Color };
    Kind kind = Kind::Int;
    int n = 1;
    double v[16] = {};

    static StateValue of(Kind k, std::initializer_list<double> values) {
        StateValue s;
        s.kind = k;
        s.n = int(values.size());
        std::copy(values.begin(), values.end(), s.v);
        return s;
    }
    static StateValue boolean(bool b) { return of(Kind::Bool, {b ? 1.0 : 0.0}); }
    static StateValue integer(double i) { return of(Kind::Int, {i}); }
    static StateValue real(double f) { return of(Kind::Float, {f}); }
    static StateValue color(const vec4& c) { return of(Kind::Color, {c.x, c.y, c.z, c.w}); }
    static StateValue matrix(const mat4& m) {
        StateValue s;
        s.kind = Kind::Float;
        s.n = 16;
        std::copy(m.data(), m.data() + 16, s.v);
        return s;
    }
};

std::optional<Context::StateValue> Context::queryState(GLenum pname) {
    using K = StateValue::Kind;
    const PipelineState& s = state_;
    const auto array = [&](const ClientArray& a, GLenum which) -> std::optional<StateValue> {
        switch (which) {
            case 0:
                return StateValue::integer(a.size);
            case 1:
                return StateValue::integer(a.type);
            case 2:
                return StateValue::integer(a.stride);
            case 3:
                return StateValue::integer(a.buffer);
            default:
                return std::nullopt;
        }
    };
    switch (pname) {
        // Transformation state (table 6.7).
        case GL_VIEWPORT:
            return StateValue::of(K::Int, {double(s.viewport.x), double(s.viewport.y),
                                           double(s.viewport.width), double(s.viewport.height)});
        case GL_DEPTH_RANGE:
            return StateValue::of(K::Color, {s.viewport.depthNear, s.viewport.depthFar});
        case GL_MATRIX_MODE:
            return StateValue::integer(matrixMode_);
        case GL_MODELVIEW_MATRIX:
            return StateValue::matrix(modelview_.top());
        case GL_PROJECTION_MATRIX:
            return StateValue::matrix(projection_.top());
        case GL_TEXTURE_MATRIX:
            return StateValue::matrix(texture_.top());
        case GL_MODELVIEW_STACK_DEPTH:
            return StateValue::integer(modelview_.depth());
        case GL_PROJECTION_STACK_DEPTH:
            return StateValue::integer(projection_.depth());
        case GL_TEXTURE_STACK_DEPTH:
            return StateValue::integer(texture_.depth());
        case GL_NORMALIZE:
            return StateValue::boolean(lighting_.normalize);
        case GL_RESCALE_NORMAL:
            return StateValue::boolean(lighting_.rescaleNormal);
        // Current values (table 6.5).
        case GL_CURRENT_COLOR:
            return StateValue::color(current_.color);
        case GL_CURRENT_NORMAL:
            return StateValue::of(K::Color,
                                  {current_.normal.x, current_.normal.y, current_.normal.z});
        case GL_CURRENT_TEXTURE_COORDS:
            return StateValue::of(K::Float, {current_.texCoord.x, current_.texCoord.y,
                                             current_.texCoord.z, current_.texCoord.w});
        case GL_EDGE_FLAG:
            return StateValue::boolean(current_.edgeFlag != 0.0f);
        // Colouring and lighting (tables 6.9-6.11).
        case GL_SHADE_MODEL:
            return StateValue::integer(shadeModel_);
        case GL_LIGHTING:
            return StateValue::boolean(lighting_.enabled);
        case GL_COLOR_MATERIAL:
            return StateValue::boolean(lighting_.colorMaterial);
        case GL_COLOR_MATERIAL_FACE:
            return StateValue::integer(lighting_.colorMaterialFace);
        case GL_COLOR_MATERIAL_PARAMETER:
            return StateValue::integer(lighting_.colorMaterialMode);
        case GL_LIGHT_MODEL_AMBIENT:
            return StateValue::color(lighting_.modelAmbient);
        case GL_LIGHT_MODEL_LOCAL_VIEWER:
            return StateValue::boolean(lighting_.localViewer);
        case GL_LIGHT_MODEL_TWO_SIDE:
            return StateValue::boolean(lighting_.twoSide);
        case GL_LIGHT_MODEL_COLOR_CONTROL:
            return StateValue::integer(lighting_.separateSpecular ? GL_SEPARATE_SPECULAR_COLOR
                                                                  : GL_SINGLE_COLOR);
        case GL_FOG:
            return StateValue::boolean(fog_.enabled);
        case GL_FOG_MODE:
            return StateValue::integer(fog_.mode);
        case GL_FOG_DENSITY:
            return StateValue::real(fog_.density);
        case GL_FOG_START:
            return StateValue::real(fog_.start);
        case GL_FOG_END:
            return StateValue::real(fog_.end);
        case GL_FOG_COLOR:
            return StateValue::color(fog_.color);
        // Rasterization (table 6.12).
        case GL_POINT_SIZE:
            return StateValue::real(pointSize_);
        case GL_LINE_WIDTH:
            return StateValue::real(lineWidth_);
        case GL_CULL_FACE:
            return StateValue::boolean(cullEnabled_);
        case GL_CULL_FACE_MODE:
            return StateValue::integer(cullFace_);
        case GL_FRONT_FACE:
            return StateValue::integer(frontFace_);
        case GL_POLYGON_MODE:
            return StateValue::of(K::Int, {double(polygonModeFront_), double(polygonModeBack_)});
        case GL_POLYGON_OFFSET_FACTOR:
            return StateValue::real(s.polygonOffset.factor);
        case GL_POLYGON_OFFSET_UNITS:
            return StateValue::real(s.polygonOffset.units);
        case GL_POLYGON_OFFSET_FILL:
            return StateValue::boolean(s.polygonOffset.fill);
        case GL_POLYGON_OFFSET_LINE:
            return StateValue::boolean(s.polygonOffset.line);
        case GL_POLYGON_OFFSET_POINT:
            return StateValue::boolean(s.polygonOffset.point);
        // Texturing (tables 6.15-6.19): the enable here, the rest in TextureManager.
        case GL_TEXTURE_2D:
            return StateValue::boolean(texture2D_);
        // Pixel operations (table 6.21).
        case GL_SCISSOR_TEST:
            return StateValue::boolean(s.scissorTest);
        case GL_SCISSOR_BOX:
            return StateValue::of(K::Int, {double(s.scissor.x), double(s.scissor.y),
                                           double(s.scissor.width), double(s.scissor.height)});
        case GL_ALPHA_TEST:
            return StateValue::boolean(alphaTest_);
        case GL_ALPHA_TEST_FUNC:
            return StateValue::integer(alphaFunc_);
        case GL_ALPHA_TEST_REF:
            return StateValue::of(K::Color, {alphaRef_});
        case GL_DEPTH_TEST:
            return StateValue::boolean(s.depthTest);
        case GL_DEPTH_FUNC:
            return StateValue::integer(depthFunc_);
        case GL_BLEND:
            return StateValue::boolean(s.blend.enabled);
        case GL_BLEND_SRC:  // == GL_BLEND_SRC_RGB's old name
        case GL_BLEND_SRC_RGB:
            return StateValue::integer(blendSrcRgb_);
        case GL_BLEND_DST:
        case GL_BLEND_DST_RGB:
            return StateValue::integer(blendDstRgb_);
        case GL_BLEND_SRC_ALPHA:
            return StateValue::integer(blendSrcAlpha_);
        case GL_BLEND_DST_ALPHA:
            return StateValue::integer(blendDstAlpha_);
        case GL_BLEND_EQUATION:
            return StateValue::integer(blendEq_);
        case GL_BLEND_COLOR:
            return StateValue::color(s.blend.constant);
        // Framebuffer control (table 6.22).
        case GL_COLOR_WRITEMASK:
            return StateValue::of(K::Bool, {double(s.colorWrite[0]), double(s.colorWrite[1]),
                                            double(s.colorWrite[2]), double(s.colorWrite[3])});
        case GL_DEPTH_WRITEMASK:
            return StateValue::boolean(s.depthWrite);
        case GL_COLOR_CLEAR_VALUE:
            return StateValue::color(clearColor_);
        case GL_DEPTH_CLEAR_VALUE:
            return StateValue::of(K::Color, {clearDepth_});
        // Display lists (table 6.32).
        case GL_LIST_BASE:
            return StateValue::integer(listBase_);
        case GL_LIST_INDEX:
            return StateValue::integer(compiling_);
        case GL_LIST_MODE:
            return StateValue::integer(compiling_ == 0      ? 0
                                       : compileAndExecute_ ? GL_COMPILE_AND_EXECUTE
                                                            : GL_COMPILE);
        // Vertex arrays and buffer objects (tables 6.6-6.9).
        case GL_VERTEX_ARRAY:
            return StateValue::boolean(arrays_.vertex.enabled);
        case GL_VERTEX_ARRAY_SIZE:
            return array(arrays_.vertex, 0);
        case GL_VERTEX_ARRAY_TYPE:
            return array(arrays_.vertex, 1);
        case GL_VERTEX_ARRAY_STRIDE:
            return array(arrays_.vertex, 2);
        case GL_VERTEX_ARRAY_BUFFER_BINDING:
            return array(arrays_.vertex, 3);
        case GL_NORMAL_ARRAY:
            return StateValue::boolean(arrays_.normal.enabled);
        case GL_NORMAL_ARRAY_TYPE:
            return array(arrays_.normal, 1);
        case GL_NORMAL_ARRAY_STRIDE:
            return array(arrays_.normal, 2);
        case GL_NORMAL_ARRAY_BUFFER_BINDING:
            return array(arrays_.normal, 3);
        case GL_COLOR_ARRAY:
            return StateValue::boolean(arrays_.color.enabled);
        case GL_COLOR_ARRAY_SIZE:
            return array(arrays_.color, 0);
        case GL_COLOR_ARRAY_TYPE:
            return array(arrays_.color, 1);
        case GL_COLOR_ARRAY_STRIDE:
            return array(arrays_.color, 2);
        case GL_COLOR_ARRAY_BUFFER_BINDING:
            return array(arrays_.color, 3);
        case GL_TEXTURE_COORD_ARRAY:
            return StateValue::boolean(arrays_.texCoord.enabled);
        case GL_TEXTURE_COORD_ARRAY_SIZE:
            return array(arrays_.texCoord, 0);
        case GL_TEXTURE_COORD_ARRAY_TYPE:
            return array(arrays_.texCoord, 1);
        case GL_TEXTURE_COORD_ARRAY_STRIDE:
            return array(arrays_.texCoord, 2);
        case GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING:
            return array(arrays_.texCoord, 3);
        case GL_EDGE_FLAG_ARRAY:
            return StateValue::boolean(arrays_.edgeFlag.enabled);
        case GL_EDGE_FLAG_ARRAY_STRIDE:
            return array(arrays_.edgeFlag, 2);
        case GL_EDGE_FLAG_ARRAY_BUFFER_BINDING:
            return array(arrays_.edgeFlag, 3);
        case GL_ARRAY_BUFFER_BINDING:
            return StateValue::integer(arrayBuffer_);
        case GL_ELEMENT_ARRAY_BUFFER_BINDING:
            return StateValue::integer(elementArrayBuffer_);
        // Implementation limits (tables 6.28-6.31).
        case GL_MAX_LIGHTS:
            return StateValue::integer(MaxLights);
        case GL_MAX_MODELVIEW_STACK_DEPTH:
            return StateValue::integer(MaxModelviewStackDepth);
        case GL_MAX_PROJECTION_STACK_DEPTH:
            return StateValue::integer(MaxProjectionStackDepth);
        case GL_MAX_TEXTURE_STACK_DEPTH:
            return StateValue::integer(MaxTextureStackDepth);
        case GL_MAX_LIST_NESTING:
            return StateValue::integer(MaxListNesting);
        case GL_MAX_ATTRIB_STACK_DEPTH:
        case GL_MAX_CLIENT_ATTRIB_STACK_DEPTH:
            return StateValue::integer(MaxAttribStackDepth);
        case GL_ATTRIB_STACK_DEPTH:
            return StateValue::integer(double(attribStack_.size()));
        case GL_CLIENT_ATTRIB_STACK_DEPTH:
            return StateValue::integer(double(clientAttribStack_.size()));
        case GL_MAX_VIEWPORT_DIMS:
            return StateValue::of(K::Int, {double(MaxViewportDim), double(MaxViewportDim)});
        case GL_SUBPIXEL_BITS:
            return StateValue::integer(SubPixelBits);
        case GL_MAX_ELEMENTS_VERTICES:
        case GL_MAX_ELEMENTS_INDICES:
            return StateValue::integer(1 << 30);
        case GL_POINT_SIZE_RANGE:
        case GL_ALIASED_POINT_SIZE_RANGE:
            return StateValue::of(K::Float, {1.0, MaxPointSize});
        case GL_POINT_SIZE_GRANULARITY:
        case GL_LINE_WIDTH_GRANULARITY:
            return StateValue::real(1.0);
        case GL_LINE_WIDTH_RANGE:
        case GL_ALIASED_LINE_WIDTH_RANGE:
            return StateValue::of(K::Float, {1.0, MaxLineWidth});
        case GL_RED_BITS:
        case GL_GREEN_BITS:
        case GL_BLUE_BITS:
        case GL_ALPHA_BITS:
            return StateValue::integer(8);
        case GL_DEPTH_BITS:
            return StateValue::integer(fb_ ? depthBits(fb_->depthFormat()) : 0);
        case GL_STENCIL_BITS:
        case GL_ACCUM_RED_BITS:
        case GL_ACCUM_GREEN_BITS:
        case GL_ACCUM_BLUE_BITS:
        case GL_ACCUM_ALPHA_BITS:
        case GL_AUX_BUFFERS:
            return StateValue::integer(0);
        case GL_RGBA_MODE:
        case GL_DOUBLEBUFFER:
            return StateValue::boolean(pname == GL_RGBA_MODE);
        case GL_STEREO:
        case GL_INDEX_MODE:
            return StateValue::boolean(false);
        default:
            break;
    }
    if (pname >= GL_LIGHT0 && pname < GL_LIGHT0 + MaxLights)
        return StateValue::boolean(lighting_.lights[pname - GL_LIGHT0].enabled);
    if (auto it = hints_.find(pname); it != hints_.end()) return StateValue::integer(it->second);
    if (auto it = inertCaps_.find(pname); it != inertCaps_.end())
        return StateValue::boolean(it->second);
    // Texture state (GL_TEXTURE_BINDING_2D, GL_MAX_TEXTURE_SIZE) and the pixel store modes
    // (table 6.20) answer for themselves; one value each.
    if (GLfloat f; textures_.get(pname, &f) || pixelStore_.get(pname, &f)) {
        const bool boolean = pname == GL_PACK_SWAP_BYTES || pname == GL_PACK_LSB_FIRST ||
                             pname == GL_UNPACK_SWAP_BYTES || pname == GL_UNPACK_LSB_FIRST;
        return boolean ? StateValue::boolean(f != 0.0f) : StateValue::integer(f);
    }
    return std::nullopt;
}

void Context::getBooleanv(GLenum pname, GLboolean* out) {
    if (!outside()) return;
    const auto v = queryState(pname);
    if (!v) return setError(GL_INVALID_ENUM);
    for (int i = 0; i < v->n; ++i) out[i] = v->v[i] != 0.0 ? GL_TRUE : GL_FALSE;
}

void Context::getIntegerv(GLenum pname, GLint* out) {
    if (!outside()) return;
    const auto v = queryState(pname);
    if (!v) return setError(GL_INVALID_ENUM);
    for (int i = 0; i < v->n; ++i) {
        double x = v->v[i];
        // §6.1.2: colours (and normals, depth values) map [-1, 1] onto [-2^31, 2^31 - 1].
        if (v->kind == StateValue::Kind::Color) x = (4294967295.0 * x - 1.0) / 2.0;
        // NaN (e.g. a matrix after glTranslatef(NaN)) has no integer: 0, not an undefined cast.
        if (std::isnan(x)) x = 0.0;
        x = std::round(x);
        out[i] = GLint(std::clamp(x, double(std::numeric_limits<GLint>::min()),
                                  double(std::numeric_limits<GLint>::max())));
    }
}

void Context::getFloatv(GLenum pname, GLfloat* out) {
    if (!outside()) return;
    const auto v = queryState(pname);
    if (!v) return setError(GL_INVALID_ENUM);
    for (int i = 0; i < v->n; ++i) out[i] = GLfloat(v->v[i]);
}

void Context::getDoublev(GLenum pname, GLdouble* out) {
    if (!outside()) return;
    const auto v = queryState(pname);
    if (!v) return setError(GL_INVALID_ENUM);
    for (int i = 0; i < v->n; ++i) out[i] = v->v[i];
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
            s = "GL_ARB_vertex_buffer_object GL_EXT_blend_color GL_EXT_blend_minmax "
                "GL_EXT_blend_subtract GL_EXT_blend_func_separate";
            break;
        default:
            setError(GL_INVALID_ENUM);
            return nullptr;
    }
    return reinterpret_cast<const GLubyte*>(s);
}

}  // namespace sgl::gl
