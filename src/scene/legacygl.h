// SPDX-License-Identifier: MIT
// legacygl.js in C++: glBegin/glEnd-style immediate drawing over raster/. One LegacyGL is
// bound to one shader (a C++ LegacyShader standing in for the GLSL pair), keeps named
// uniforms with per-uniform push/pop stacks (the only "matrix stack"), registered vertex
// attributes with current values, QUADS and AUTO_NORMAL emulation and string-keyed display
// lists. It does not parse GLSL, emulate glMatrixMode or keep a GL context: raw fixed-function
// state is a raster PipelineState the caller edits. Used by the lecture demos (app/lecture_*).
// @see shared/reference/seed-systems.md §1.2, §4 items 2-6
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "math/mat.h"
#include "math/vec.h"
#include "raster/framebuffer.h"
#include "raster/pipeline.h"
#include "raster/state.h"
#include "shader/shader.h"
#include "util/error.h"

namespace sgl {

/// add_uniform's types "1f" "2f" "3f" "4f" "1i" "2i" "3i" "4i" "Matrix2f" "Matrix3f"
/// "Matrix4f", in the order of UniformValue's alternatives.
enum class UniformType : uint8_t { Float, Vec2, Vec3, Vec4, Int, IVec2, IVec3, IVec4, Mat2, Mat3, Mat4 };

/// A uniform's value; the alternative's index is its UniformType.
using UniformValue = std::variant<float, vec2, vec3, vec4, int, ivec2, ivec3, ivec4, mat2, mat3, mat4>;

/// The initial value of a uniform of `type`: 0, a zero vector or an identity matrix.
UniformValue defaultUniformValue(UniformType type);
/// "1f", "Matrix4f", ... (legacygl's spelling).
std::string_view uniformTypeName(UniformType type);

/// One registered uniform: its value (edit it in place, as the demos edit
/// `legacygl.uniforms.modelview.value`) and its own push/pop stack of deep copies.
class Uniform {
public:
    explicit Uniform(UniformType type) : value(defaultUniformValue(type)), type_(type) {}

    UniformValue value;

    UniformType type() const { return type_; }
    /// The value as T; asking for another type than the uniform's is a logic error (CHECK).
    template <typename T>
    T& as() {
        CHECK(std::holds_alternative<T>(value));
        return std::get<T>(value);
    }
    template <typename T>
    const T& as() const {
        CHECK(std::holds_alternative<T>(value));
        return std::get<T>(value);
    }

    /// Saves a copy of the value (glPushMatrix for any uniform).
    void push() { stack_.push_back(value); }
    /// Restores the last pushed value and drops it; false (value unchanged) when the stack is
    /// empty, which LegacyGL::popUniform reports as an error.
    bool pop();
    std::size_t stackDepth() const { return stack_.size(); }

private:
    UniformType type_;
    std::vector<UniformValue> stack_;
};

/// The uniform values a shader sees: those in effect at begin() or callList().
class UniformBlock {
public:
    /// The value named `name`, or null when no such uniform is registered.
    const UniformValue* find(std::string_view name) const;
    /// The value as T, or `fallback` when it is missing or of another type (a GLSL uniform
    /// the program does not register keeps its default, like an upload to location -1).
    template <typename T>
    T get(std::string_view name, T fallback) const {
        const UniformValue* v = find(name);
        return v && std::holds_alternative<T>(*v) ? std::get<T>(*v) : fallback;
    }
    /// The elements of a uniform array, empty when there is none of that name.
    std::span<const UniformValue> array(std::string_view name) const;

    std::map<std::string, UniformValue, std::less<>> values;
    std::map<std::string, std::vector<UniformValue>, std::less<>> arrays;
};

/// Which VertexAttribs slot holds each registered attribute: slot 0 is "vertex", then the
/// attributes in the order they were registered.
struct AttributeSlots {
    std::vector<std::string> names;
    /// The slot of `name`, or -1 when the program did not register it (the shader then reads
    /// GL's generic attribute value (0, 0, 0, 1)).
    int find(std::string_view name) const;
};

/// The C++ stand-in for get_legacygl's (vertex shader, fragment shader) pair: a raster Program
/// that also receives the uniforms, as set_uniforms() uploads them. Subclass it for a custom
/// shader (the demos' depth view and matcap are examples).
class LegacyShader : public Program {
public:
    /// Called at begin() and callList(), before the draws that use these values. Read the
    /// uniforms you declare by name and look up your attributes' slots.
    virtual void bind(const UniformBlock& uniforms, const AttributeSlots& slots) = 0;
};

/// The demos' shader: gl_Position = u_projection * u_modelview * vec4(a_vertex, 1),
/// v_color = a_color, gl_FragColor = vec4(v_color, 1); gl_PointSize = pointSize (the demos
/// that draw points write 5). Uniforms "projection" and "modelview" (Matrix4f; identity
/// when missing), attribute "color" (3; black when not registered).
class LegacyColorShader : public LegacyShader {
public:
    float pointSize = 5.0f;  ///< pixels

    void bind(const UniformBlock& uniforms, const AttributeSlots& slots) override;
    VaryingLayout layout() const override;
    void vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const override;
    void fragment(FragmentQuad& quad) const override;

protected:
    mat4 clipFromObject_;  ///< projection * modelview
    int colorSlot_ = -1;
};

class DisplistWrapper;

/// legacygl.js's `legacygl` object. Draws into a Framebuffer with its LegacyShader.
///
/// Errors never abort: a misuse (end() without begin(), an unregistered attribute setter, a
/// pop of an empty stack, a failed draw) is recorded, the call does nothing, and status()
/// returns the first error until clearError(), like glGetError.
class LegacyGL {
public:
    /// legacygl's draw modes: the raw GL primitives plus the emulated QUADS.
    enum class Mode : uint8_t {
        Points, Lines, LineStrip, LineLoop, Triangles, TriangleStrip, TriangleFan, Quads,
    };
    /// enable()/disable() switches. AutoNormal is legacygl's own flag (legacygl.enable); the
    /// others are raw GL state (gl.enable) and edit state().
    enum class Cap : uint8_t {
        AutoNormal, DepthTest, PolygonOffsetFill, PolygonOffsetLine, PolygonOffsetPoint,
        Blend, CullFace, ScissorTest,
    };

    /// get_legacygl with `shader` (the demos' colour shader when null). Registers the
    /// built-in attribute "vertex" (3 floats). The viewport covers `target`, the clear colour
    /// is (0, 0, 0, 0) and all switches are off, as in a fresh WebGL context.
    explicit LegacyGL(Framebuffer& target, std::unique_ptr<LegacyShader> shader = nullptr);
    ~LegacyGL();
    LegacyGL(const LegacyGL&) = delete;
    LegacyGL& operator=(const LegacyGL&) = delete;

    /// Draw into another framebuffer from now on (uniforms, lists and state are kept; the
    /// viewport is not changed).
    void setTarget(Framebuffer& target) { fb_ = &target; }
    Framebuffer& target() { return *fb_; }
    LegacyShader& shader() { return *shader_; }

    // ---- Uniforms ----
    /// add_uniform: registers (or re-registers, resetting) `name` with its default value.
    Uniform& addUniform(const std::string& name, UniformType type);
    /// add_uniform_array: `size` elements of `type`, all default; no push/pop.
    std::vector<UniformValue>& addUniformArray(const std::string& name, UniformType type, int size);
    /// legacygl.uniforms[name]; an unknown name is a logic error (CHECK).
    Uniform& uniform(std::string_view name);
    Uniform* findUniform(std::string_view name);
    std::vector<UniformValue>& uniformArray(std::string_view name);
    /// Shorthands for uniform(name).push()/pop(); popping an empty stack is recorded as an
    /// error (GL_STACK_UNDERFLOW) and leaves the value.
    void pushUniform(std::string_view name) { uniform(name).push(); }
    void popUniform(std::string_view name);
    /// The current values as a shader would receive them now.
    UniformBlock snapshot() const;

    // ---- Vertex attributes ----
    /// add_vertex_attribute: registers `name` with `size` (1..4) floats, current value 0.
    /// "vertex", a repeated name or more than MaxAttributes attributes are logic errors.
    void addVertexAttribute(const std::string& name, int size);
    bool hasAttribute(std::string_view name) const { return slots_.find(name) >= 0; }
    const AttributeSlots& attributeSlots() const { return slots_; }
    /// Sets the current value of a registered attribute (legacygl[name](...)); components
    /// past its size are ignored, missing ones are 0. Unregistered: recorded as an error.
    void attribute(std::string_view name, std::span<const float> values);
    void attribute(std::string_view name, float x, float y = 0.0f, float z = 0.0f, float w = 0.0f);
    /// legacygl.color / normal / texcoord: exist only when registered.
    void color(float r, float g, float b) { attribute("color", r, g, b); }
    void color(const vec3& c) { attribute("color", c.x, c.y, c.z); }
    void normal(float x, float y, float z) { attribute("normal", x, y, z); }
    void normal(const vec3& n) { attribute("normal", n.x, n.y, n.z); }
    void texcoord(float u, float v) { attribute("texcoord", u, v); }
    /// The current value of a registered attribute (zeros past its size).
    vec4 currentAttribute(std::string_view name) const;

    // ---- Immediate mode ----
    /// Starts a batch: uploads the uniforms (they are captured now, so changes before end()
    /// do not affect this batch), stores the mode and clears the vertex arrays.
    void begin(Mode mode);
    /// Appends a vertex: (x, y, z) plus the current value of every other attribute. In QUADS
    /// mode, when a fourth vertex completes a quad (v0 v1 v2 v3), copies of v0 and v2 are
    /// appended so that the quad is the triangles (v0, v1, v2) and (v3, v0, v2).
    void vertex(float x, float y, float z);
    void vertex(const vec3& p) { vertex(p.x, p.y, p.z); }
    void vertex2(const vec2& p) { vertex(p.x, p.y, 0.0f); }
    /// Draws the batch (QUADS as TRIANGLES; a trailing partial quad is dropped). With
    /// AutoNormal on, for Triangles and Quads, the "normal" attribute (if registered) of each
    /// triangle is replaced by its unit flat normal normalize((v1 - v0) x (v2 - v0)) (zero for
    /// a degenerate triangle). While a display list is recorded the batch is also kept there.
    void end();
    bool inBegin() const { return inBegin_; }
    /// Vertices appended since begin() (QUADS copies included).
    uint32_t pendingVertices() const;
    /// The array of attribute `name` of the current batch (kept after end() until the next
    /// begin(), AUTO_NORMAL results included); empty for an unknown name.
    std::span<const float> vertexData(std::string_view name) const;

    // ---- Display lists (compile and execute) ----
    /// Starts recording list `name`, replacing a list of that name.
    void newList(const std::string& name);
    void endList();
    /// Uploads the current uniforms and replays the list's batches with the current state.
    /// Only vertex data and modes were recorded: uniform changes made while recording are not
    /// replayed. Returns false (and draws nothing) when there is no such list.
    bool callList(std::string_view name);
    bool hasList(std::string_view name) const;
    /// Batches and vertices recorded in list `name` (0, 0 when none).
    std::pair<std::size_t, std::size_t> listSize(std::string_view name) const;
    bool isRecording() const { return recording_.has_value(); }
    /// displist_wrapper: a lazily recorded list with invalidate().
    DisplistWrapper displistWrapper(std::string name);

    // ---- Raw GL state ----
    void enable(Cap cap) { setEnabled(cap, true); }
    void disable(Cap cap) { setEnabled(cap, false); }
    void setEnabled(Cap cap, bool on);
    bool isEnabled(Cap cap) const;
    /// gl.polygonOffset(factor, units); the switches are PolygonOffset* caps.
    void polygonOffset(float factor, float units);
    void lineWidth(float pixels) { state_.lineWidth = pixels; }
    void blendFunc(BlendFactor src, BlendFactor dst);
    void depthFunc(CompareFunc f) { state_.depthFunc = f; }
    void viewport(int x, int y, int width, int height);
    void clearColor(const vec4& rgba) { clearColor_ = rgba; }
    /// gl.clear: colour (within the scissor when that test is on) and/or depth (to 1).
    void clear(bool color, bool depth);
    /// Everything fixed-function; edit freely (program point size stays on: WebGL always
    /// takes gl_PointSize from the shader).
    PipelineState& state() { return state_; }
    const PipelineState& state() const { return state_; }

    // ---- Errors and statistics ----
    /// Ok, or the first error recorded since construction or clearError().
    Status status() const;
    void clearError() { error_.reset(); }
    /// Draw calls made (end() and each replayed list batch) and their statistics, summed.
    uint64_t drawCount() const { return drawCount_; }
    const DrawStats& drawStats() const { return stats_; }

private:
    struct Attribute {
        std::string name;
        int size = 3;
        std::array<float, 4> current{};
        std::vector<float> data;  ///< size floats per vertex of the batch
    };
    struct Batch {
        Mode mode = Mode::Triangles;
        uint32_t vertexCount = 0;
        std::vector<std::vector<float>> data;  ///< per attribute, in slot order
        std::vector<int> sizes;
    };
    struct List {
        std::vector<Batch> batches;
    };

    void fail(std::string message);
    void bindUniforms();
    void applyAutoNormal();
    void drawBatch(Mode mode, uint32_t count, const std::vector<const float*>& data,
                   const std::vector<int>& sizes);
    int findAttribute(std::string_view name) const;

    Framebuffer* fb_;
    std::unique_ptr<LegacyShader> shader_;
    std::map<std::string, Uniform, std::less<>> uniforms_;
    std::map<std::string, std::vector<UniformValue>, std::less<>> uniformArrays_;
    std::vector<Attribute> attributes_;
    AttributeSlots slots_;
    bool autoNormal_ = false;
    bool inBegin_ = false;
    Mode mode_ = Mode::Triangles;
    std::map<std::string, List, std::less<>> lists_;
    std::optional<std::string> recording_;
    PipelineState state_;
    vec4 clearColor_{0.0f, 0.0f, 0.0f, 0.0f};
    Renderer renderer_;
    std::optional<Error> error_;
    uint64_t drawCount_ = 0;
    DrawStats stats_;
};

/// displist_wrapper(name): the first draw(f) records f's batches into list `name` (drawing
/// them too); later draws replay the list until invalidate(). Holds a reference to its
/// LegacyGL, which must outlive it.
class DisplistWrapper {
public:
    DisplistWrapper(LegacyGL& gl, std::string name) : gl_(&gl), name_(std::move(name)) {}

    bool isValid() const { return valid_; }
    void draw(const std::function<void()>& drawFunc);
    void invalidate() { valid_ = false; }
    const std::string& name() const { return name_; }

private:
    LegacyGL* gl_;
    std::string name_;
    bool valid_ = false;
};

}  // namespace sgl
