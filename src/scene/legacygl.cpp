// SPDX-License-Identifier: MIT
#include "scene/legacygl.h"

#include <algorithm>
#include <cmath>

#include "util/string_printf.h"

namespace sgl {

// ---------------------------------------------------------------------------------------
// Uniforms

UniformValue defaultUniformValue(UniformType type) {
    switch (type) {
        case UniformType::Float: return 0.0f;
        case UniformType::Vec2: return vec2(0.0f);
        case UniformType::Vec3: return vec3(0.0f);
        case UniformType::Vec4: return vec4(0.0f);
        case UniformType::Int: return 0;
        case UniformType::IVec2: return ivec2(0);
        case UniformType::IVec3: return ivec3(0);
        case UniformType::IVec4: return ivec4(0);
        case UniformType::Mat2: return mat2();
        case UniformType::Mat3: return mat3();
        case UniformType::Mat4: return mat4();
    }
    return 0.0f;
}

std::string_view uniformTypeName(UniformType type) {
    switch (type) {
        case UniformType::Float: return "1f";
        case UniformType::Vec2: return "2f";
        case UniformType::Vec3: return "3f";
        case UniformType::Vec4: return "4f";
        case UniformType::Int: return "1i";
        case UniformType::IVec2: return "2i";
        case UniformType::IVec3: return "3i";
        case UniformType::IVec4: return "4i";
        case UniformType::Mat2: return "Matrix2f";
        case UniformType::Mat3: return "Matrix3f";
        case UniformType::Mat4: return "Matrix4f";
    }
    return "?";
}

bool Uniform::pop() {
    if (stack_.empty()) return false;
    value = stack_.back();
    stack_.pop_back();
    return true;
}

const UniformValue* UniformBlock::find(std::string_view name) const {
    const auto it = values.find(name);
    return it == values.end() ? nullptr : &it->second;
}

std::span<const UniformValue> UniformBlock::array(std::string_view name) const {
    const auto it = arrays.find(name);
    if (it == arrays.end()) return {};
    return it->second;
}

int AttributeSlots::find(std::string_view name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return int(i);
    return -1;
}

// ---------------------------------------------------------------------------------------
// The demos' colour shader

void LegacyColorShader::bind(const UniformBlock& uniforms, const AttributeSlots& slots) {
    clipFromObject_ = uniforms.get("projection", mat4()) * uniforms.get("modelview", mat4());
    colorSlot_ = slots.find("color");
}

VaryingLayout LegacyColorShader::layout() const {
    VaryingLayout l;
    l.count = 3;
    return l;
}

void LegacyColorShader::vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const {
    vec4 p = in.attrib[0].fetch(index);
    p.w = 1.0f;  // vec4(a_vertex, 1.0)
    out.gl_Position = clipFromObject_ * p;
    out.gl_PointSize = pointSize;
    const vec4 c = colorSlot_ >= 0 ? in.attrib[size_t(colorSlot_)].fetch(index)
                                   : vec4(0.0f, 0.0f, 0.0f, 1.0f);
    out.varyings[0] = c.x;
    out.varyings[1] = c.y;
    out.varyings[2] = c.z;
}

void LegacyColorShader::fragment(FragmentQuad& quad) const {
    for (int i = 0; i < 4; ++i) quad.gl_FragColor[i] = vec4(quad.varying3(0, i), 1.0f);
}

// ---------------------------------------------------------------------------------------
// LegacyGL

LegacyGL::LegacyGL(Framebuffer& target, std::unique_ptr<LegacyShader> shader)
    : fb_(&target), shader_(std::move(shader)) {
    if (!shader_) shader_ = std::make_unique<LegacyColorShader>();
    Attribute v;
    v.name = "vertex";
    v.size = 3;
    attributes_.push_back(std::move(v));
    slots_.names.push_back("vertex");
    state_.viewport = {0, 0, target.width(), target.height()};
    state_.programPointSize = true;
}

LegacyGL::~LegacyGL() = default;

void LegacyGL::fail(std::string message) {
    if (!error_) error_ = Error("legacygl: " + std::move(message));
}

Status LegacyGL::status() const {
    if (error_) return *error_;
    return Ok{};
}

Uniform& LegacyGL::addUniform(const std::string& name, UniformType type) {
    auto [it, inserted] = uniforms_.insert_or_assign(name, Uniform(type));
    return it->second;
}

std::vector<UniformValue>& LegacyGL::addUniformArray(const std::string& name, UniformType type,
                                                     int size) {
    CHECK_GE(size, 0);
    auto [it, inserted] = uniformArrays_.insert_or_assign(
        name, std::vector<UniformValue>(size_t(size), defaultUniformValue(type)));
    return it->second;
}

Uniform& LegacyGL::uniform(std::string_view name) {
    Uniform* u = findUniform(name);
    if (!u) detail::checkFailed(__FILE__, __LINE__, "no uniform named " + std::string(name));
    return *u;
}

Uniform* LegacyGL::findUniform(std::string_view name) {
    const auto it = uniforms_.find(name);
    return it == uniforms_.end() ? nullptr : &it->second;
}

std::vector<UniformValue>& LegacyGL::uniformArray(std::string_view name) {
    const auto it = uniformArrays_.find(name);
    if (it == uniformArrays_.end())
        detail::checkFailed(__FILE__, __LINE__, "no uniform array named " + std::string(name));
    return it->second;
}

void LegacyGL::popUniform(std::string_view name) {
    if (!uniform(name).pop())
        fail(stringPrintf("pop of uniform '%.*s' with an empty stack", int(name.size()),
                          name.data()));
}

UniformBlock LegacyGL::snapshot() const {
    UniformBlock b;
    for (const auto& [name, u] : uniforms_) b.values.emplace(name, u.value);
    for (const auto& [name, a] : uniformArrays_) b.arrays.emplace(name, a);
    return b;
}

void LegacyGL::bindUniforms() { shader_->bind(snapshot(), slots_); }

void LegacyGL::addVertexAttribute(const std::string& name, int size) {
    CHECK(size >= 1 && size <= 4);
    CHECK(findAttribute(name) < 0);  // "vertex" is registered already
    CHECK_LT(attributes_.size(), size_t(MaxAttributes));
    CHECK(!inBegin_);
    Attribute a;
    a.name = name;
    a.size = size;
    attributes_.push_back(std::move(a));
    slots_.names.push_back(name);
}

int LegacyGL::findAttribute(std::string_view name) const { return slots_.find(name); }

void LegacyGL::attribute(std::string_view name, std::span<const float> values) {
    const int i = findAttribute(name);
    if (i <= 0) {  // slot 0 is the position, which has no current value
        fail(stringPrintf("no vertex attribute '%.*s' is registered (add_vertex_attribute)",
                          int(name.size()), name.data()));
        return;
    }
    Attribute& a = attributes_[size_t(i)];
    for (int k = 0; k < a.size; ++k) a.current[size_t(k)] = k < int(values.size()) ? values[size_t(k)] : 0.0f;
}

void LegacyGL::attribute(std::string_view name, float x, float y, float z, float w) {
    const float v[4] = {x, y, z, w};
    attribute(name, v);
}

vec4 LegacyGL::currentAttribute(std::string_view name) const {
    const int i = findAttribute(name);
    if (i <= 0) return vec4(0.0f);
    const Attribute& a = attributes_[size_t(i)];
    vec4 r(0.0f);
    for (int k = 0; k < a.size; ++k) r[k] = a.current[size_t(k)];
    return r;
}

void LegacyGL::begin(Mode mode) {
    if (inBegin_) {
        fail("begin() inside begin()/end()");
        return;
    }
    bindUniforms();  // set_uniforms(): the values in effect for this batch
    mode_ = mode;
    for (Attribute& a : attributes_) a.data.clear();
    inBegin_ = true;
}

uint32_t LegacyGL::pendingVertices() const { return uint32_t(attributes_[0].data.size() / 3); }

std::span<const float> LegacyGL::vertexData(std::string_view name) const {
    const int i = findAttribute(name);
    if (i < 0) return {};
    return attributes_[size_t(i)].data;
}

void LegacyGL::vertex(float x, float y, float z) {
    if (!inBegin_) {
        fail("vertex() outside begin()/end()");
        return;
    }
    attributes_[0].data.insert(attributes_[0].data.end(), {x, y, z});
    for (std::size_t i = 1; i < attributes_.size(); ++i) {
        Attribute& a = attributes_[i];
        a.data.insert(a.data.end(), a.current.begin(), a.current.begin() + a.size);
    }
    // QUADS: 6 vertices per quad; when the 4th arrives, append copies of quad vertices 0 and 2.
    const uint32_t n = pendingVertices();
    if (mode_ == Mode::Quads && n % 6 == 4) {
        const uint32_t v0 = n - 4;
        for (const uint32_t src : {v0, v0 + 2}) {
            for (Attribute& a : attributes_) {
                const std::size_t at = size_t(src) * size_t(a.size);
                for (int k = 0; k < a.size; ++k) a.data.push_back(a.data[at + size_t(k)]);
            }
        }
    }
}

void LegacyGL::applyAutoNormal() {
    const int ni = findAttribute("normal");
    if (ni <= 0) return;
    Attribute& normal = attributes_[size_t(ni)];
    const std::vector<float>& p = attributes_[0].data;
    const uint32_t triangles = pendingVertices() / 3;
    for (uint32_t t = 0; t < triangles; ++t) {
        const std::size_t b = size_t(t) * 9;
        const vec3 v0(p[b], p[b + 1], p[b + 2]);
        const vec3 v1(p[b + 3], p[b + 4], p[b + 5]);
        const vec3 v2(p[b + 6], p[b + 7], p[b + 8]);
        const vec3 c = cross(v1 - v0, v2 - v0);
        const float len = length(c);
        const vec3 n = len > 0.0f ? c / len : vec3(0.0f);
        for (uint32_t k = 0; k < 3; ++k) {
            const std::size_t at = size_t(3 * t + k) * size_t(normal.size);
            for (int j = 0; j < normal.size && j < 3; ++j) normal.data[at + size_t(j)] = n[j];
        }
    }
}

namespace {

Topology topologyOf(LegacyGL::Mode mode) {
    switch (mode) {
        case LegacyGL::Mode::Points: return Topology::Points;
        case LegacyGL::Mode::Lines: return Topology::Lines;
        case LegacyGL::Mode::LineStrip: return Topology::LineStrip;
        case LegacyGL::Mode::LineLoop: return Topology::LineLoop;
        case LegacyGL::Mode::Triangles: return Topology::Triangles;
        case LegacyGL::Mode::TriangleStrip: return Topology::TriangleStrip;
        case LegacyGL::Mode::TriangleFan: return Topology::TriangleFan;
        case LegacyGL::Mode::Quads: return Topology::Triangles;
    }
    return Topology::Triangles;
}

}  // namespace

void LegacyGL::drawBatch(Mode mode, uint32_t count, const std::vector<const float*>& data,
                         const std::vector<int>& sizes) {
    if (count == 0) return;
    VertexAttribs va;
    va.vertexCount = count;
    for (std::size_t i = 0; i < data.size() && i < va.attrib.size(); ++i) {
        va.attrib[i].data = data[i];
        va.attrib[i].size = sizes[i];
        va.attrib[i].type = AttribType::Float;
    }
    DrawCall call;
    call.topology = topologyOf(mode);
    call.count = count;
    PipelineState st = state_;
    st.programPointSize = true;
    Result<DrawStats> r = renderer_.draw(*fb_, st, *shader_, va, call);
    ++drawCount_;
    if (!r) {
        fail("draw failed: " + r.error().toString());
        return;
    }
    stats_.primitives += r->primitives;
    stats_.invalid += r->invalid;
    stats_.culled += r->culled;
    stats_.clippedAway += r->clippedAway;
    stats_.fragments += r->fragments;
}

void LegacyGL::end() {
    if (!inBegin_) {
        fail("end() without begin()");
        return;
    }
    inBegin_ = false;
    uint32_t count = pendingVertices();
    if (mode_ == Mode::Quads) count -= count % 6;  // a partial quad is not drawn
    if (autoNormal_ && (mode_ == Mode::Triangles || mode_ == Mode::Quads)) applyAutoNormal();

    std::vector<const float*> data;
    std::vector<int> sizes;
    for (const Attribute& a : attributes_) {
        data.push_back(a.data.data());
        sizes.push_back(a.size);
    }
    drawBatch(mode_, count, data, sizes);

    if (recording_) {
        Batch b;
        b.mode = mode_;
        b.vertexCount = count;
        for (const Attribute& a : attributes_) {
            b.data.emplace_back(a.data.begin(), a.data.begin() + ptrdiff_t(count) * a.size);
            b.sizes.push_back(a.size);
        }
        lists_[*recording_].batches.push_back(std::move(b));
    }
}

void LegacyGL::newList(const std::string& name) {
    if (recording_) {
        fail("newList('" + name + "') while recording list '" + *recording_ + "'");
        return;
    }
    if (inBegin_) {
        fail("newList() inside begin()/end()");
        return;
    }
    lists_[name] = List{};
    recording_ = name;
}

void LegacyGL::endList() {
    if (!recording_) {
        fail("endList() without newList()");
        return;
    }
    if (inBegin_) {
        fail("endList() inside begin()/end()");
        return;
    }
    recording_.reset();
}

bool LegacyGL::callList(std::string_view name) {
    if (inBegin_) {
        fail("callList() inside begin()/end()");
        return false;
    }
    const auto it = lists_.find(name);
    if (it == lists_.end()) return false;
    bindUniforms();
    for (const Batch& b : it->second.batches) {
        std::vector<const float*> data;
        for (const std::vector<float>& d : b.data) data.push_back(d.data());
        drawBatch(b.mode, b.vertexCount, data, b.sizes);
    }
    return true;
}

bool LegacyGL::hasList(std::string_view name) const { return lists_.find(name) != lists_.end(); }

std::pair<std::size_t, std::size_t> LegacyGL::listSize(std::string_view name) const {
    const auto it = lists_.find(name);
    if (it == lists_.end()) return {0, 0};
    std::size_t vertices = 0;
    for (const Batch& b : it->second.batches) vertices += b.vertexCount;
    return {it->second.batches.size(), vertices};
}

DisplistWrapper LegacyGL::displistWrapper(std::string name) {
    return DisplistWrapper(*this, std::move(name));
}

void LegacyGL::setEnabled(Cap cap, bool on) {
    switch (cap) {
        case Cap::AutoNormal: autoNormal_ = on; break;
        case Cap::DepthTest: state_.depthTest = on; break;
        case Cap::PolygonOffsetFill: state_.polygonOffset.fill = on; break;
        case Cap::PolygonOffsetLine: state_.polygonOffset.line = on; break;
        case Cap::PolygonOffsetPoint: state_.polygonOffset.point = on; break;
        case Cap::Blend: state_.blend.enabled = on; break;
        case Cap::CullFace: state_.cull = on ? CullMode::Back : CullMode::None; break;
        case Cap::ScissorTest: state_.scissorTest = on; break;
    }
}

bool LegacyGL::isEnabled(Cap cap) const {
    switch (cap) {
        case Cap::AutoNormal: return autoNormal_;
        case Cap::DepthTest: return state_.depthTest;
        case Cap::PolygonOffsetFill: return state_.polygonOffset.fill;
        case Cap::PolygonOffsetLine: return state_.polygonOffset.line;
        case Cap::PolygonOffsetPoint: return state_.polygonOffset.point;
        case Cap::Blend: return state_.blend.enabled;
        case Cap::CullFace: return state_.cull != CullMode::None;
        case Cap::ScissorTest: return state_.scissorTest;
    }
    return false;
}

void LegacyGL::polygonOffset(float factor, float units) {
    state_.polygonOffset.factor = factor;
    state_.polygonOffset.units = units;
}

void LegacyGL::blendFunc(BlendFactor src, BlendFactor dst) {
    state_.blend.srcRgb = state_.blend.srcAlpha = src;
    state_.blend.dstRgb = state_.blend.dstAlpha = dst;
}

void LegacyGL::viewport(int x, int y, int width, int height) {
    state_.viewport.x = x;
    state_.viewport.y = y;
    state_.viewport.width = width;
    state_.viewport.height = height;
}

void LegacyGL::clear(bool color, bool depth) {
    const Rect* scissor = state_.scissorTest ? &state_.scissor : nullptr;
    if (color) fb_->clearColor(clearColor_, scissor, state_.colorWrite);
    if (depth && state_.depthWrite) fb_->clearDepth(1.0, scissor);
}

// ---------------------------------------------------------------------------------------
// DisplistWrapper

void DisplistWrapper::draw(const std::function<void()>& drawFunc) {
    if (valid_) {
        gl_->callList(name_);
        return;
    }
    gl_->newList(name_);
    drawFunc();
    gl_->endList();
    valid_ = true;
}

}  // namespace sgl
