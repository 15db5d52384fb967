// SPDX-License-Identifier: MIT
// Shared helpers of the GL API tests (gl_errors_test, gl_semantics_test, gl_stress_test): an
// OSMesa context on a test-owned RGBA8 buffer, and a snapshot of every piece of GL state the
// library lets a client read back (glGet*, glIsEnabled, glGetLight, glGetMaterial, glIsList,
// glIsBuffer, glIsTexture, buffer parameters and contents, glGetPointerv, the pixels), so an
// invalid call can be checked to change nothing.
#pragma once

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace sgl::gltest {

/// An OSMesa RGBA context with a 24-bit depth buffer, current on `pixels` while alive.
class ScopedContext {
  public:
    ScopedContext(int width, int height)
        : width_(width), height_(height), pixels_(size_t(width) * size_t(height) * 4, 0) {
        ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
        ok_ = ctx_ && OSMesaMakeCurrent(ctx_, pixels_.data(), GL_UNSIGNED_BYTE, width, height);
    }
    ~ScopedContext() {
        if (ctx_) OSMesaDestroyContext(ctx_);
    }
    ScopedContext(const ScopedContext&) = delete;
    ScopedContext& operator=(const ScopedContext&) = delete;

    bool ok() const { return ok_; }
    OSMesaContext get() const { return ctx_; }
    /// Gives up ownership (the caller destroys the context).
    OSMesaContext release() {
        OSMesaContext c = ctx_;
        ctx_ = nullptr;
        return c;
    }
    bool makeCurrent() {
        return OSMesaMakeCurrent(ctx_, pixels_.data(), GL_UNSIGNED_BYTE, width_, height_);
    }
    int width() const { return width_; }
    int height() const { return height_; }
    std::vector<unsigned char>& pixels() { return pixels_; }
    /// RGBA of pixel (x, y), y = 0 the bottom row (OSMESA_Y_UP).
    const unsigned char* px(int x, int y) const {
        return &pixels_[(size_t(y) * size_t(width_) + size_t(x)) * 4];
    }

  private:
    int width_, height_;
    std::vector<unsigned char> pixels_;
    OSMesaContext ctx_ = nullptr;
    bool ok_ = false;
};

/// A fixture with a current W x H context (16 x 16 unless a test says otherwise).
class GlTest : public ::testing::Test {
  protected:
    void SetUp() override { init(16, 16); }
    void init(int w, int h) {
        ctx_.reset();
        ctx_ = std::make_unique<ScopedContext>(w, h);
        ASSERT_TRUE(ctx_->ok());
    }
    ScopedContext& ctx() { return *ctx_; }
    std::unique_ptr<ScopedContext> ctx_;
};

inline std::string errorName(GLenum e) {
    switch (e) {
        case GL_NO_ERROR:
            return "GL_NO_ERROR";
        case GL_INVALID_ENUM:
            return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE:
            return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION:
            return "GL_INVALID_OPERATION";
        case GL_STACK_OVERFLOW:
            return "GL_STACK_OVERFLOW";
        case GL_STACK_UNDERFLOW:
            return "GL_STACK_UNDERFLOW";
        case GL_OUT_OF_MEMORY:
            return "GL_OUT_OF_MEMORY";
        default: {
            char b[16];
            std::snprintf(b, sizeof b, "0x%04x", e);
            return b;
        }
    }
}

/// What the snapshot's query buffers hold before a query writes them.
constexpr double Sentinel = -12345.625;

/// Doubles compared bit-for-bit-ish: equal, or both NaN.
inline bool sameValue(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

/// Every readable piece of state, by name. Taking it must itself raise no error (`error`).
struct StateSnapshot {
    std::vector<std::pair<std::string, std::vector<double>>> values;
    std::vector<unsigned char> pixels;
    GLenum error = GL_NO_ERROR;

    /// The names whose values differ from `o` (empty when the snapshots agree).
    std::string diff(const StateSnapshot& o) const {
        std::string out;
        if (values.size() != o.values.size()) return "snapshot layouts differ";
        for (size_t i = 0; i < values.size(); ++i) {
            const auto& a = values[i].second;
            const auto& b = o.values[i].second;
            bool same = a.size() == b.size();
            for (size_t k = 0; same && k < a.size(); ++k) same = sameValue(a[k], b[k]);
            if (!same) {
                // Trailing sentinels (values a query did not write) are left out.
                auto print = [&](const std::vector<double>& v) {
                    size_t n = v.size();
                    while (n > 1 && v[n - 1] == Sentinel) --n;
                    for (size_t k = 0; k < n; ++k) out += std::to_string(v[k]) + " ";
                };
                out += values[i].first + ": ";
                print(a);
                out += "-> ";
                print(b);
                out += "\n";
            }
        }
        if (pixels != o.pixels) out += "pixels\n";
        return out;
    }
};

#define SGL_P(x) \
    { x, #x }
struct NamedEnum {
    GLenum e;
    const char* name;
};

/// The glGet names (GL 1.5 tables 6.5-6.31) softgl answers; each is read with glGetDoublev
/// into 16 sentinel-filled doubles, so the count need not be known.
inline const std::vector<NamedEnum>& snapshotPnames() {
    static const std::vector<NamedEnum> v = {
        SGL_P(GL_VIEWPORT),
        SGL_P(GL_DEPTH_RANGE),
        SGL_P(GL_MATRIX_MODE),
        SGL_P(GL_MODELVIEW_MATRIX),
        SGL_P(GL_PROJECTION_MATRIX),
        SGL_P(GL_TEXTURE_MATRIX),
        SGL_P(GL_MODELVIEW_STACK_DEPTH),
        SGL_P(GL_PROJECTION_STACK_DEPTH),
        SGL_P(GL_TEXTURE_STACK_DEPTH),
        SGL_P(GL_NORMALIZE),
        SGL_P(GL_RESCALE_NORMAL),
        SGL_P(GL_CURRENT_COLOR),
        SGL_P(GL_CURRENT_NORMAL),
        SGL_P(GL_CURRENT_TEXTURE_COORDS),
        SGL_P(GL_EDGE_FLAG),
        SGL_P(GL_SHADE_MODEL),
        SGL_P(GL_LIGHTING),
        SGL_P(GL_COLOR_MATERIAL),
        SGL_P(GL_COLOR_MATERIAL_FACE),
        SGL_P(GL_COLOR_MATERIAL_PARAMETER),
        SGL_P(GL_LIGHT_MODEL_AMBIENT),
        SGL_P(GL_LIGHT_MODEL_LOCAL_VIEWER),
        SGL_P(GL_LIGHT_MODEL_TWO_SIDE),
        SGL_P(GL_LIGHT_MODEL_COLOR_CONTROL),
        SGL_P(GL_FOG),
        SGL_P(GL_FOG_MODE),
        SGL_P(GL_FOG_DENSITY),
        SGL_P(GL_FOG_START),
        SGL_P(GL_FOG_END),
        SGL_P(GL_FOG_COLOR),
        SGL_P(GL_POINT_SIZE),
        SGL_P(GL_LINE_WIDTH),
        SGL_P(GL_CULL_FACE),
        SGL_P(GL_CULL_FACE_MODE),
        SGL_P(GL_FRONT_FACE),
        SGL_P(GL_POLYGON_MODE),
        SGL_P(GL_POLYGON_OFFSET_FACTOR),
        SGL_P(GL_POLYGON_OFFSET_UNITS),
        SGL_P(GL_POLYGON_OFFSET_FILL),
        SGL_P(GL_POLYGON_OFFSET_LINE),
        SGL_P(GL_POLYGON_OFFSET_POINT),
        SGL_P(GL_TEXTURE_2D),
        SGL_P(GL_TEXTURE_BINDING_2D),
        SGL_P(GL_SCISSOR_TEST),
        SGL_P(GL_SCISSOR_BOX),
        SGL_P(GL_ALPHA_TEST),
        SGL_P(GL_ALPHA_TEST_FUNC),
        SGL_P(GL_ALPHA_TEST_REF),
        SGL_P(GL_DEPTH_TEST),
        SGL_P(GL_DEPTH_FUNC),
        SGL_P(GL_BLEND),
        SGL_P(GL_BLEND_SRC_RGB),
        SGL_P(GL_BLEND_DST_RGB),
        SGL_P(GL_BLEND_SRC_ALPHA),
        SGL_P(GL_BLEND_DST_ALPHA),
        SGL_P(GL_BLEND_EQUATION),
        SGL_P(GL_BLEND_COLOR),
        SGL_P(GL_DITHER),
        SGL_P(GL_COLOR_WRITEMASK),
        SGL_P(GL_DEPTH_WRITEMASK),
        SGL_P(GL_COLOR_CLEAR_VALUE),
        SGL_P(GL_DEPTH_CLEAR_VALUE),
        SGL_P(GL_LIST_BASE),
        SGL_P(GL_LIST_INDEX),
        SGL_P(GL_LIST_MODE),
        SGL_P(GL_VERTEX_ARRAY),
        SGL_P(GL_VERTEX_ARRAY_SIZE),
        SGL_P(GL_VERTEX_ARRAY_TYPE),
        SGL_P(GL_VERTEX_ARRAY_STRIDE),
        SGL_P(GL_VERTEX_ARRAY_BUFFER_BINDING),
        SGL_P(GL_NORMAL_ARRAY),
        SGL_P(GL_NORMAL_ARRAY_TYPE),
        SGL_P(GL_NORMAL_ARRAY_STRIDE),
        SGL_P(GL_NORMAL_ARRAY_BUFFER_BINDING),
        SGL_P(GL_COLOR_ARRAY),
        SGL_P(GL_COLOR_ARRAY_SIZE),
        SGL_P(GL_COLOR_ARRAY_TYPE),
        SGL_P(GL_COLOR_ARRAY_STRIDE),
        SGL_P(GL_COLOR_ARRAY_BUFFER_BINDING),
        SGL_P(GL_TEXTURE_COORD_ARRAY),
        SGL_P(GL_TEXTURE_COORD_ARRAY_SIZE),
        SGL_P(GL_TEXTURE_COORD_ARRAY_TYPE),
        SGL_P(GL_TEXTURE_COORD_ARRAY_STRIDE),
        SGL_P(GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING),
        SGL_P(GL_EDGE_FLAG_ARRAY),
        SGL_P(GL_EDGE_FLAG_ARRAY_STRIDE),
        SGL_P(GL_EDGE_FLAG_ARRAY_BUFFER_BINDING),
        SGL_P(GL_ARRAY_BUFFER_BINDING),
        SGL_P(GL_ELEMENT_ARRAY_BUFFER_BINDING),
        SGL_P(GL_PERSPECTIVE_CORRECTION_HINT),
        SGL_P(GL_FOG_HINT),
        SGL_P(GL_UNPACK_ALIGNMENT),
        SGL_P(GL_PACK_ALIGNMENT),
        SGL_P(GL_UNPACK_ROW_LENGTH),
        SGL_P(GL_PACK_ROW_LENGTH),
    };
    return v;
}

/// Capabilities read with glIsEnabled (GL 1.5 table 6.x "Enable" rows and client arrays).
inline const std::vector<NamedEnum>& snapshotCaps() {
    static const std::vector<NamedEnum> v = {
        SGL_P(GL_DEPTH_TEST),
        SGL_P(GL_CULL_FACE),
        SGL_P(GL_BLEND),
        SGL_P(GL_SCISSOR_TEST),
        SGL_P(GL_POLYGON_OFFSET_FILL),
        SGL_P(GL_ALPHA_TEST),
        SGL_P(GL_LIGHTING),
        SGL_P(GL_COLOR_MATERIAL),
        SGL_P(GL_NORMALIZE),
        SGL_P(GL_RESCALE_NORMAL),
        SGL_P(GL_FOG),
        SGL_P(GL_TEXTURE_2D),
        SGL_P(GL_DITHER),
        SGL_P(GL_LINE_SMOOTH),
        SGL_P(GL_LIGHT0),
        SGL_P(GL_LIGHT1),
        SGL_P(GL_LIGHT2),
        SGL_P(GL_LIGHT3),
        SGL_P(GL_LIGHT4),
        SGL_P(GL_LIGHT5),
        SGL_P(GL_LIGHT6),
        SGL_P(GL_LIGHT7),
        SGL_P(GL_VERTEX_ARRAY),
        SGL_P(GL_NORMAL_ARRAY),
        SGL_P(GL_COLOR_ARRAY),
        SGL_P(GL_TEXTURE_COORD_ARRAY),
        SGL_P(GL_EDGE_FLAG_ARRAY),
    };
    return v;
}
#undef SGL_P

/// Names probed with glIsList / glIsBuffer / glIsTexture.
constexpr GLuint ProbedNames = 16;

inline StateSnapshot takeSnapshot(const std::vector<unsigned char>* pixels = nullptr) {
    StateSnapshot s;
    auto add = [&](std::string name, std::vector<double> v) {
        s.values.emplace_back(std::move(name), std::move(v));
    };
    for (const NamedEnum& p : snapshotPnames()) {
        std::vector<double> v(16, Sentinel);
        glGetDoublev(p.e, v.data());
        add(p.name, std::move(v));
    }
    for (const NamedEnum& c : snapshotCaps())
        add(std::string("IsEnabled ") + c.name, {double(glIsEnabled(c.e))});
    static const NamedEnum lightPnames[] = {
        {GL_AMBIENT, "AMBIENT"},
        {GL_DIFFUSE, "DIFFUSE"},
        {GL_SPECULAR, "SPECULAR"},
        {GL_POSITION, "POSITION"},
        {GL_SPOT_DIRECTION, "SPOT_DIRECTION"},
        {GL_SPOT_EXPONENT, "SPOT_EXPONENT"},
        {GL_SPOT_CUTOFF, "SPOT_CUTOFF"},
        {GL_CONSTANT_ATTENUATION, "CONSTANT_ATTENUATION"},
        {GL_LINEAR_ATTENUATION, "LINEAR_ATTENUATION"},
        {GL_QUADRATIC_ATTENUATION, "QUADRATIC_ATTENUATION"},
    };
    for (int l = 0; l < 8; ++l)
        for (const NamedEnum& p : lightPnames) {
            GLfloat v[4] = {float(Sentinel), float(Sentinel), float(Sentinel), float(Sentinel)};
            glGetLightfv(GLenum(GL_LIGHT0 + l), p.e, v);
            add("Light" + std::to_string(l) + " " + p.name, {v[0], v[1], v[2], v[3]});
        }
    static const NamedEnum materialPnames[] = {
        {GL_AMBIENT, "AMBIENT"},   {GL_DIFFUSE, "DIFFUSE"},     {GL_SPECULAR, "SPECULAR"},
        {GL_EMISSION, "EMISSION"}, {GL_SHININESS, "SHININESS"},
    };
    for (GLenum face : {GLenum(GL_FRONT), GLenum(GL_BACK)})
        for (const NamedEnum& p : materialPnames) {
            GLfloat v[4] = {float(Sentinel), float(Sentinel), float(Sentinel), float(Sentinel)};
            glGetMaterialfv(face, p.e, v);
            add(std::string(face == GL_FRONT ? "Front " : "Back ") + p.name,
                {v[0], v[1], v[2], v[3]});
        }
    for (GLuint n = 1; n <= ProbedNames; ++n) {
        add("IsList " + std::to_string(n), {double(glIsList(n))});
        add("IsBuffer " + std::to_string(n), {double(glIsBuffer(n))});
        add("IsTexture " + std::to_string(n), {double(glIsTexture(n))});
    }
    for (GLenum target : {GLenum(GL_ARRAY_BUFFER), GLenum(GL_ELEMENT_ARRAY_BUFFER)}) {
        const std::string t = target == GL_ARRAY_BUFFER ? "ARRAY_BUFFER " : "ELEMENT_ARRAY_BUFFER ";
        GLint binding = 0;
        glGetIntegerv(
            target == GL_ARRAY_BUFFER ? GL_ARRAY_BUFFER_BINDING : GL_ELEMENT_ARRAY_BUFFER_BINDING,
            &binding);
        if (binding == 0) continue;
        GLint size = 0, usage = 0, access = 0, mapped = 0;
        glGetBufferParameteriv(target, GL_BUFFER_SIZE, &size);
        glGetBufferParameteriv(target, GL_BUFFER_USAGE, &usage);
        glGetBufferParameteriv(target, GL_BUFFER_ACCESS, &access);
        glGetBufferParameteriv(target, GL_BUFFER_MAPPED, &mapped);
        add(t + "params", {double(size), double(usage), double(access), double(mapped)});
        void* mapPointer = &size;
        glGetBufferPointerv(target, GL_BUFFER_MAP_POINTER, &mapPointer);
        add(t + "map pointer", {double(reinterpret_cast<uintptr_t>(mapPointer))});
        if (!mapped && size > 0) {
            std::vector<unsigned char> bytes(size_t(std::min(size, 1 << 16)));
            glGetBufferSubData(target, 0, GLsizeiptr(bytes.size()), bytes.data());
            add(t + "contents", std::vector<double>(bytes.begin(), bytes.end()));
        }
    }
    static const NamedEnum pointers[] = {
        {GL_VERTEX_ARRAY_POINTER, "VERTEX_ARRAY_POINTER"},
        {GL_NORMAL_ARRAY_POINTER, "NORMAL_ARRAY_POINTER"},
        {GL_COLOR_ARRAY_POINTER, "COLOR_ARRAY_POINTER"},
        {GL_TEXTURE_COORD_ARRAY_POINTER, "TEXTURE_COORD_ARRAY_POINTER"},
        {GL_EDGE_FLAG_ARRAY_POINTER, "EDGE_FLAG_ARRAY_POINTER"},
    };
    for (const NamedEnum& p : pointers) {
        void* v = &s;
        glGetPointerv(p.e, &v);
        add(p.name, {double(reinterpret_cast<uintptr_t>(v))});
    }
    if (pixels) s.pixels = *pixels;
    s.error = glGetError();
    return s;
}

/// A column-major 4x4 matrix read with glGetDoublev.
inline std::vector<double> getMatrix(GLenum pname) {
    std::vector<double> m(16);
    glGetDoublev(pname, m.data());
    return m;
}

}  // namespace sgl::gltest
