// SPDX-License-Identifier: MIT
// Client vertex arrays, glDrawArrays / glDrawElements / glDrawRangeElements / glArrayElement,
// glInterleavedArrays and buffer objects (GL 1.5 §2.8, §2.9). An array draw reads the
// arrays in place (no copy) through raster's AttribArray; arrays that live in buffer objects
// are bounded by the buffer's size, so a draw never reads past a data store. Compiled into a
// display list, an array draw is dereferenced at compile time (§5.4).
#include <algorithm>
#include <cstring>
#include <limits>
#include <new>
#include <vector>

#include "gl/context.h"
#include "gl/enums.h"
#include "shader/builtin_programs.h"
#include "util/thread_pool.h"

namespace sgl::gl {

namespace {

std::optional<AttribType> toAttribType(GLenum t) {
    switch (t) {
        case GL_BYTE:
            return AttribType::Int8;
        case GL_UNSIGNED_BYTE:
            return AttribType::UInt8;
        case GL_SHORT:
            return AttribType::Int16;
        case GL_UNSIGNED_SHORT:
            return AttribType::UInt16;
        case GL_INT:
            return AttribType::Int32;
        case GL_UNSIGNED_INT:
            return AttribType::UInt32;
        case GL_FLOAT:
            return AttribType::Float;
        case GL_DOUBLE:
            return AttribType::Double;
        default:
            return std::nullopt;
    }
}

int typeBytes(GLenum t) {
    switch (t) {
        case GL_BYTE:
        case GL_UNSIGNED_BYTE:
            return 1;
        case GL_SHORT:
        case GL_UNSIGNED_SHORT:
            return 2;
        case GL_DOUBLE:
            return 8;
        default:
            return 4;
    }
}

/// The bytes between elements of an array (its stride, or the element size when 0).
size_t strideOf(const ClientArray& a) {
    return a.stride ? size_t(a.stride) : size_t(a.size) * size_t(typeBytes(a.type));
}

}  // namespace

// ---- Array specification -------------------------------------------------------------------

void Context::arrayPointer(GLenum array, GLint size, GLenum type, GLsizei stride, const void* ptr) {
    // GL 1.5 §2.6.3: only the commands it lists may run between glBegin and glEnd; the
    // client-state ones are not among them (INVALID_OPERATION, state unchanged).
    if (!outside()) return;
    ClientArray* a = nullptr;
    bool sizeOk = false, typeOk = false;
    // GL 1.5 table 2.4: sizes and types each array accepts.
    switch (array) {
        case GL_VERTEX_ARRAY:
            a = &arrays_.vertex;
            sizeOk = size >= 2 && size <= 4;
            typeOk = type == GL_SHORT || type == GL_INT || type == GL_FLOAT || type == GL_DOUBLE;
            break;
        case GL_NORMAL_ARRAY:
            a = &arrays_.normal;
            sizeOk = size == 3;
            typeOk = type == GL_BYTE || type == GL_SHORT || type == GL_INT || type == GL_FLOAT ||
                     type == GL_DOUBLE;
            break;
        case GL_COLOR_ARRAY:
            a = &arrays_.color;
            sizeOk = size == 3 || size == 4;
            typeOk = toAttribType(type).has_value();
            break;
        case GL_TEXTURE_COORD_ARRAY:
            a = &arrays_.texCoord;
            sizeOk = size >= 1 && size <= 4;
            typeOk = type == GL_SHORT || type == GL_INT || type == GL_FLOAT || type == GL_DOUBLE;
            break;
        case GL_EDGE_FLAG_ARRAY:
            a = &arrays_.edgeFlag;
            sizeOk = size == 1;
            typeOk = type == GL_UNSIGNED_BYTE;  // GLboolean
            break;
        default:
            return setError(GL_INVALID_ENUM);
    }
    if (!sizeOk || stride < 0) return setError(GL_INVALID_VALUE);
    if (!typeOk) return setError(GL_INVALID_ENUM);
    a->size = size;
    a->type = type;
    a->stride = stride;
    a->pointer = ptr;
    a->buffer = arrayBuffer_;
    a->orphaned = false;
}

void Context::clientState(GLenum array, bool on) {
    if (!outside()) return;  // §2.6.3
    switch (array) {
        case GL_VERTEX_ARRAY:
            arrays_.vertex.enabled = on;
            return;
        case GL_NORMAL_ARRAY:
            arrays_.normal.enabled = on;
            return;
        case GL_COLOR_ARRAY:
            arrays_.color.enabled = on;
            return;
        case GL_TEXTURE_COORD_ARRAY:
            arrays_.texCoord.enabled = on;
            return;
        case GL_EDGE_FLAG_ARRAY:
            arrays_.edgeFlag.enabled = on;
            return;
        case GL_INDEX_ARRAY:
            return;  // colour-index mode only
        default:
            return setError(GL_INVALID_ENUM);
    }
}

void Context::interleavedArrays(GLenum format, GLsizei stride, const void* pointer) {
    // GL 1.5 §2.8 table 2.5: enables, sizes and offsets (f = sizeof(float), c = 4 ubytes).
    struct Layout {
        GLenum format;
        int st, sc, sv;  ///< texcoord, colour, vertex sizes (0 = array disabled)
        bool en;
        GLenum tc;
        int pc, pn, pv, s;  ///< byte offsets and the default stride
    };
    constexpr int F = 4, C = 4;
    static constexpr Layout layouts[] = {
        {GL_V2F, 0, 0, 2, false, 0, 0, 0, 0, 2 * F},
        {GL_V3F, 0, 0, 3, false, 0, 0, 0, 0, 3 * F},
        {GL_C4UB_V2F, 0, 4, 2, false, GL_UNSIGNED_BYTE, 0, 0, C, C + 2 * F},
        {GL_C4UB_V3F, 0, 4, 3, false, GL_UNSIGNED_BYTE, 0, 0, C, C + 3 * F},
        {GL_C3F_V3F, 0, 3, 3, false, GL_FLOAT, 0, 0, 3 * F, 6 * F},
        {GL_N3F_V3F, 0, 0, 3, true, 0, 0, 0, 3 * F, 6 * F},
        {GL_C4F_N3F_V3F, 0, 4, 3, true, GL_FLOAT, 0, 4 * F, 7 * F, 10 * F},
        {GL_T2F_V3F, 2, 0, 3, false, 0, 0, 0, 2 * F, 5 * F},
        {GL_T4F_V4F, 4, 0, 4, false, 0, 0, 0, 4 * F, 8 * F},
        {GL_T2F_C4UB_V3F, 2, 4, 3, false, GL_UNSIGNED_BYTE, 2 * F, 0, C + 2 * F, C + 5 * F},
        {GL_T2F_C3F_V3F, 2, 3, 3, false, GL_FLOAT, 2 * F, 0, 5 * F, 8 * F},
        {GL_T2F_N3F_V3F, 2, 0, 3, true, 0, 0, 2 * F, 5 * F, 8 * F},
        {GL_T2F_C4F_N3F_V3F, 2, 4, 3, true, GL_FLOAT, 2 * F, 6 * F, 9 * F, 12 * F},
        {GL_T4F_C4F_N3F_V4F, 4, 4, 4, true, GL_FLOAT, 4 * F, 8 * F, 11 * F, 15 * F},
    };
    if (!outside()) return;  // §2.6.3
    const Layout* l = nullptr;
    for (const Layout& x : layouts)
        if (x.format == format) l = &x;
    if (!l) return setError(GL_INVALID_ENUM);
    if (stride < 0) return setError(GL_INVALID_VALUE);
    const GLsizei s = stride ? stride : l->s;
    const auto* base = static_cast<const unsigned char*>(pointer);
    arrays_.edgeFlag.enabled = false;
    arrays_.texCoord.enabled = l->st > 0;
    if (l->st) arrayPointer(GL_TEXTURE_COORD_ARRAY, l->st, GL_FLOAT, s, base);
    arrays_.color.enabled = l->sc > 0;
    if (l->sc) arrayPointer(GL_COLOR_ARRAY, l->sc, l->tc, s, base + l->pc);
    arrays_.normal.enabled = l->en;
    if (l->en) arrayPointer(GL_NORMAL_ARRAY, 3, GL_FLOAT, s, base + l->pn);
    arrays_.vertex.enabled = true;
    arrayPointer(GL_VERTEX_ARRAY, l->sv, GL_FLOAT, s, base + l->pv);
}

// ---- Drawing from arrays -------------------------------------------------------------------

const void* Context::resolvePointer(const ClientArray& a) const {
    if (a.orphaned) return nullptr;
    if (a.buffer == 0) return a.pointer;
    const auto it = buffers_.find(a.buffer);
    if (it == buffers_.end()) return nullptr;
    const uintptr_t offset = reinterpret_cast<uintptr_t>(a.pointer);
    if (offset >= it->second.data.size()) return nullptr;
    return it->second.data.data() + offset;
}

bool Context::arraysAttribs(VertexAttribs& attribs, uint32_t vertexCount, bool requireVertex) {
    // GL 1.5 §2.8: without the vertex array enabled a draw generates no geometry.
    if (requireVertex && (!arrays_.vertex.enabled || arrays_.vertex.orphaned)) return false;
    struct Use {
        const ClientArray* array;
        AttribArray* out;
        bool normalized;
    };
    const Use uses[] = {
        {&arrays_.vertex, &attribs.attrib[attrib::Position], false},
        {&arrays_.normal, &attribs.attrib[attrib::Normal], true},
        {&arrays_.color, &attribs.attrib[attrib::Color], true},
        {&arrays_.texCoord, &attribs.attrib[attrib::TexCoord], false},
        {&arrays_.edgeFlag, &attribs.edgeFlag, false},
    };
    uint64_t count = vertexCount;
    for (const Use& u : uses) {
        const ClientArray& a = *u.array;
        if (!a.enabled || a.orphaned) continue;
        if (a.buffer) {
            const auto it = buffers_.find(a.buffer);
            if (it == buffers_.end()) continue;
            if (it->second.mapped) {
                setError(GL_INVALID_OPERATION);  // GL 3.0's rule for a mapped source
                return false;
            }
            // Vertices whose element lies wholly inside the data store.
            const uint64_t size = it->second.data.size();
            const uint64_t offset = reinterpret_cast<uintptr_t>(a.pointer);
            const uint64_t elem = uint64_t(a.size) * uint64_t(typeBytes(a.type));
            const uint64_t fit =
                size >= offset + elem ? (size - offset - elem) / strideOf(a) + 1 : 0;
            count = std::min(count, fit);
        }
        const void* p = resolvePointer(a);
        if (!p) continue;
        AttribArray& out = *u.out;
        out.data = p;
        out.type = *toAttribType(a.type);
        out.size = a.size;
        out.stride = a.stride;
        out.normalized = u.normalized && a.type != GL_FLOAT && a.type != GL_DOUBLE;
    }
    attribs.vertexCount = uint32_t(count);
    return true;
}

ImmediateVertex Context::fetchArrayElement(const VertexAttribs& a, uint32_t i,
                                           RecordedArrays& has) const {
    ImmediateVertex v = current_;
    v.position = {0, 0, 0, 1};
    has = {};
    if (i >= a.vertexCount) return v;
    if (arrays_.vertex.enabled && a.attrib[attrib::Position].data)
        v.position = a.attrib[attrib::Position].fetch(i);
    if ((has.color = a.attrib[attrib::Color].data != nullptr))
        v.color = a.attrib[attrib::Color].fetch(i);
    if ((has.normal = a.attrib[attrib::Normal].data != nullptr))
        v.normal = vec3(a.attrib[attrib::Normal].fetch(i));
    if ((has.texCoord = a.attrib[attrib::TexCoord].data != nullptr))
        v.texCoord = a.attrib[attrib::TexCoord].fetch(i);
    if ((has.edgeFlag = a.edgeFlag.data != nullptr))
        v.edgeFlag = a.edgeFlag.fetch(i).x != 0.0f ? 1.0f : 0.0f;
    return v;
}

void Context::arrayElement(GLint i) {
    if (i < 0) return setError(GL_INVALID_VALUE);
    RecordedArrays has;
    // The other arrays apply even without the vertex array (ArrayElement sets current values).
    VertexAttribs a;
    if (!arraysAttribs(a, std::numeric_limits<uint32_t>::max(), false))
        return;  // a mapped source buffer: INVALID_OPERATION is set, nothing is issued
    const ImmediateVertex v = fetchArrayElement(a, uint32_t(i), has);
    const bool vertex = arrays_.vertex.enabled && !arrays_.vertex.orphaned;
    // GL 1.5 §2.8: the enabled arrays' values become current, then the vertex is issued.
    auto apply = [v, has, vertex](Context& c) {
        if (has.color) c.color(v.color.x, v.color.y, v.color.z, v.color.w);
        if (has.normal) c.normal(v.normal.x, v.normal.y, v.normal.z);
        if (has.texCoord) c.texCoord(v.texCoord.x, v.texCoord.y, v.texCoord.z, v.texCoord.w);
        if (has.edgeFlag) c.edgeFlag(v.edgeFlag != 0.0f);
        if (vertex) c.vertex(v.position.x, v.position.y, v.position.z, v.position.w);
    };
    if (compilingList()) {
        recordCommand(apply);
        if (!compileAndExecute_) return;
    }
    apply(*this);
}

bool Context::checkArrayDraw(GLenum mode, GLsizei count) {
    if (!outside()) return false;
    if (!isPrimitiveMode(mode)) {
        setError(GL_INVALID_ENUM);
        return false;
    }
    if (count < 0) {
        setError(GL_INVALID_VALUE);
        return false;
    }
    return true;
}

namespace {

/// Index `i` of an index array of `type` (GL_UNSIGNED_BYTE / SHORT / INT).
uint32_t readIndex(GLenum type, const unsigned char* p, size_t i) {
    switch (type) {
        case GL_UNSIGNED_BYTE:
            return p[i];
        case GL_UNSIGNED_SHORT: {
            uint16_t v;
            std::memcpy(&v, p + 2 * i, 2);
            return v;
        }
        default: {
            uint32_t v;
            std::memcpy(&v, p + 4 * i, 4);
            return v;
        }
    }
}

/// The largest of indices[0 .. count) of `type`: one loop per type, which the compiler
/// vectorises (a switch per index cost 10 instructions each: 15M a frame for the 3M indices of
/// the 1M-triangle sphere).
template <class T>
uint32_t maxIndexOf(const unsigned char* p, size_t count) {
    uint32_t m = 0;
    for (size_t i = 0; i < count; ++i) {
        T v;
        std::memcpy(&v, p + sizeof(T) * i, sizeof(T));
        m = std::max(m, uint32_t(v));
    }
    return m;
}
uint32_t maxIndexSerial(GLenum type, const unsigned char* p, size_t count) {
    switch (type) {
        case GL_UNSIGNED_BYTE:
            return maxIndexOf<uint8_t>(p, count);
        case GL_UNSIGNED_SHORT:
            return maxIndexOf<uint16_t>(p, count);
        default:
            return maxIndexOf<uint32_t>(p, count);
    }
}
int indexBytes(GLenum type) {
    return type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : 4;
}
/// maxIndexSerial, on the renderer's threads in runs of 64K indices for a large draw (the 3M
/// indices of the 1M-triangle sphere were ~2% of its GL frame on two threads, done on one).
/// The largest is the same whatever the split.
uint32_t maxIndex(GLenum type, const unsigned char* p, size_t count) {
    constexpr size_t Run = size_t(1) << 16;
    if (count <= 2 * Run) return maxIndexSerial(type, p, count);
    const size_t bytes = size_t(indexBytes(type));
    const uint32_t runs = uint32_t((count + Run - 1) / Run);
    std::vector<uint32_t> largest(runs);
    ThreadPool::shared().parallelFor(runs, [&](uint32_t r) {
        const size_t first = size_t(r) * Run;
        largest[r] = maxIndexSerial(type, p + first * bytes, std::min(Run, count - first));
    });
    return *std::max_element(largest.begin(), largest.end());
}

}  // namespace

void Context::drawArrays(GLenum mode, GLint first, GLsizei count) {
    if (!checkArrayDraw(mode, count)) return;
    if (first < 0) return setError(GL_INVALID_VALUE);
    const uint64_t end = uint64_t(first) + uint64_t(count);
    if (compilingList()) {
        // Dereferenced now (GL 1.5 §5.4); the attributes without arrays stay current values.
        VertexAttribs a;
        if (!arraysAttribs(a, uint32_t(std::min<uint64_t>(end, 0xffffffffu)))) return;
        std::vector<ImmediateVertex> v;
        RecordedArrays has;
        for (uint64_t i = uint64_t(first); i < end && i < a.vertexCount; ++i)
            v.push_back(fetchArrayElement(a, uint32_t(i), has));
        recordCommand([mode, v = std::move(v), has](Context& c) { c.drawRecorded(mode, v, has); });
        if (!compileAndExecute_) return;
    }
    VertexAttribs attribs;
    if (!arraysAttribs(attribs, uint32_t(std::min<uint64_t>(end, 0xffffffffu)))) return;
    DrawCall call;
    call.first = uint32_t(first);
    call.count = uint32_t(count);
    draw(mode, attribs, call);
}

void Context::drawElements(GLenum mode, GLsizei count, GLenum type, const void* indices) {
    if (!checkArrayDraw(mode, count)) return;
    if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT)
        return setError(GL_INVALID_ENUM);
    // The index array: client memory, or an offset into the element array buffer.
    const unsigned char* p = static_cast<const unsigned char*>(indices);
    if (elementArrayBuffer_) {
        BufferObject* b = boundBuffer(GL_ELEMENT_ARRAY_BUFFER);
        if (!b) return;
        if (b->mapped) return setError(GL_INVALID_OPERATION);
        const uint64_t offset = reinterpret_cast<uintptr_t>(indices);
        const uint64_t bytes = uint64_t(count) * uint64_t(indexBytes(type));
        if (offset + bytes > b->data.size()) return;  // past the data store: nothing drawn
        p = b->data.data() + offset;
    }
    if (count == 0 || !p) return;
    const uint32_t largest = maxIndex(type, p, size_t(count));
    const uint32_t vertexCount = largest == 0xffffffffu ? largest : largest + 1;
    if (compilingList()) {
        VertexAttribs a;
        if (!arraysAttribs(a, vertexCount)) return;
        std::vector<ImmediateVertex> v;
        RecordedArrays has;
        for (GLsizei i = 0; i < count; ++i) {
            const uint32_t index = readIndex(type, p, size_t(i));
            if (index < a.vertexCount) v.push_back(fetchArrayElement(a, index, has));
        }
        recordCommand([mode, v = std::move(v), has](Context& c) { c.drawRecorded(mode, v, has); });
        if (!compileAndExecute_) return;
    }
    VertexAttribs attribs;
    if (!arraysAttribs(attribs, vertexCount)) return;
    DrawCall call;
    call.count = uint32_t(count);
    call.indexType = type == GL_UNSIGNED_BYTE    ? IndexType::UInt8
                     : type == GL_UNSIGNED_SHORT ? IndexType::UInt16
                                                 : IndexType::UInt32;
    call.indices = p;
    draw(mode, attribs, call);
}

void Context::drawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                const void* indices) {
    if (end < start) {
        if (outside()) setError(GL_INVALID_VALUE);
        return;
    }
    // Indices outside [start, end] are GL's undefined case; softgl draws them as
    // glDrawElements does (the range is only a hint).
    drawElements(mode, count, type, indices);
}

// ---- Buffer objects ------------------------------------------------------------------------

BufferObject* Context::boundBuffer(GLenum target) {
    GLuint name = 0;
    if (target == GL_ARRAY_BUFFER)
        name = arrayBuffer_;
    else if (target == GL_ELEMENT_ARRAY_BUFFER)
        name = elementArrayBuffer_;
    else
        return nullptr;
    const auto it = buffers_.find(name);
    return name && it != buffers_.end() ? &it->second : nullptr;
}

namespace {

bool isBufferTarget(GLenum t) { return t == GL_ARRAY_BUFFER || t == GL_ELEMENT_ARRAY_BUFFER; }

bool isUsage(GLenum u) {
    switch (u) {
        case GL_STREAM_DRAW:
        case GL_STREAM_READ:
        case GL_STREAM_COPY:
        case GL_STATIC_DRAW:
        case GL_STATIC_READ:
        case GL_STATIC_COPY:
        case GL_DYNAMIC_DRAW:
        case GL_DYNAMIC_READ:
        case GL_DYNAMIC_COPY:
            return true;
        default:
            return false;
    }
}

}  // namespace

void Context::genBuffers(GLsizei n, GLuint* names) {
    if (!outside()) return;
    if (n < 0) return setError(GL_INVALID_VALUE);
    for (GLsizei i = 0; i < n; ++i) {
        while (buffers_.count(nextBuffer_) || nextBuffer_ == 0) ++nextBuffer_;
        names[i] = nextBuffer_;
        // GL 1.5 §2.9: the name is reserved, but it names a buffer object (glIsBuffer) only
        // once it is first bound; usage 0 marks "reserved, never bound" (see bindBuffer).
        BufferObject reserved;
        reserved.usage = 0;
        buffers_.emplace(nextBuffer_, reserved);
        ++nextBuffer_;
    }
}

void Context::deleteBuffers(GLsizei n, const GLuint* names) {
    if (!outside()) return;
    if (n < 0) return setError(GL_INVALID_VALUE);
    for (GLsizei i = 0; i < n; ++i) {
        const GLuint name = names[i];
        if (name == 0 || !buffers_.erase(name)) continue;
        // §2.9: bindings to a deleted buffer revert to zero; arrays that pointed into it
        // have no storage left and are treated as disabled (ClientArray::orphaned).
        if (arrayBuffer_ == name) arrayBuffer_ = 0;
        if (elementArrayBuffer_ == name) elementArrayBuffer_ = 0;
        for (ClientArray* a : arrays_.all())
            if (a->buffer == name) {
                a->buffer = 0;
                a->orphaned = true;
            }
    }
}

bool Context::isBuffer(GLuint name) {
    if (!outside()) return false;
    const auto it = buffers_.find(name);
    return name != 0 && it != buffers_.end() && it->second.usage != 0;  // bound once (§2.9)
}

void Context::bindBuffer(GLenum target, GLuint name) {
    if (!outside()) return;
    if (!isBufferTarget(target)) return setError(GL_INVALID_ENUM);
    if (name != 0) {
        // Binding an unused or only reserved name creates the object (table 6.9 defaults).
        BufferObject& b = buffers_[name];
        if (b.usage == 0) b.usage = GL_STATIC_DRAW;
    }
    (target == GL_ARRAY_BUFFER ? arrayBuffer_ : elementArrayBuffer_) = name;
}

void Context::bufferData(GLenum target, GLsizeiptr size, const void* data, GLenum usage) {
    if (!outside()) return;
    if (!isBufferTarget(target) || !isUsage(usage)) return setError(GL_INVALID_ENUM);
    if (size < 0) return setError(GL_INVALID_VALUE);
    BufferObject* b = boundBuffer(target);
    if (!b) return setError(GL_INVALID_OPERATION);
    std::vector<uint8_t> store;
    try {
        store.resize(size_t(size));
    } catch (const std::bad_alloc&) {
        return setError(GL_OUT_OF_MEMORY);
    } catch (const std::length_error&) {
        return setError(GL_OUT_OF_MEMORY);
    }
    if (data && size > 0) std::memcpy(store.data(), data, size_t(size));
    b->data = std::move(store);
    b->usage = usage;
    b->mapped = false;  // §2.9: BufferData unmaps
}

void Context::bufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const void* data) {
    if (!outside()) return;
    if (!isBufferTarget(target)) return setError(GL_INVALID_ENUM);
    BufferObject* b = boundBuffer(target);
    if (!b) return setError(GL_INVALID_OPERATION);
    if (offset < 0 || size < 0 || uint64_t(offset) + uint64_t(size) > b->data.size())
        return setError(GL_INVALID_VALUE);
    if (b->mapped) return setError(GL_INVALID_OPERATION);
    if (data && size > 0) std::memcpy(b->data.data() + offset, data, size_t(size));
}

void Context::getBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, void* data) {
    if (!outside()) return;
    if (!isBufferTarget(target)) return setError(GL_INVALID_ENUM);
    BufferObject* b = boundBuffer(target);
    if (!b) return setError(GL_INVALID_OPERATION);
    if (offset < 0 || size < 0 || uint64_t(offset) + uint64_t(size) > b->data.size())
        return setError(GL_INVALID_VALUE);
    if (b->mapped) return setError(GL_INVALID_OPERATION);
    if (data && size > 0) std::memcpy(data, b->data.data() + offset, size_t(size));
}

void* Context::mapBuffer(GLenum target, GLenum access) {
    if (!outside()) return nullptr;
    if (!isBufferTarget(target) ||
        (access != GL_READ_ONLY && access != GL_WRITE_ONLY && access != GL_READ_WRITE)) {
        setError(GL_INVALID_ENUM);
        return nullptr;
    }
    BufferObject* b = boundBuffer(target);
    if (!b || b->mapped) {
        setError(GL_INVALID_OPERATION);
        return nullptr;
    }
    b->mapped = true;
    b->access = access;
    // A zero-size store maps to a valid, empty pointer.
    return b->data.empty() ? static_cast<void*>(b) : b->data.data();
}

bool Context::unmapBuffer(GLenum target) {
    if (!outside()) return false;
    if (!isBufferTarget(target)) {
        setError(GL_INVALID_ENUM);
        return false;
    }
    BufferObject* b = boundBuffer(target);
    if (!b || !b->mapped) {
        setError(GL_INVALID_OPERATION);
        return false;
    }
    b->mapped = false;
    return true;  // the store is never corrupted in softgl
}

void Context::getBufferParameteriv(GLenum target, GLenum pname, GLint* out) {
    if (!outside()) return;
    if (!isBufferTarget(target)) return setError(GL_INVALID_ENUM);
    BufferObject* b = boundBuffer(target);
    if (!b) return setError(GL_INVALID_OPERATION);
    switch (pname) {
        case GL_BUFFER_SIZE:
            *out = GLint(std::min<size_t>(b->data.size(), 0x7fffffff));
            return;
        case GL_BUFFER_USAGE:
            *out = GLint(b->usage);
            return;
        case GL_BUFFER_ACCESS:
            *out = GLint(b->access);
            return;
        case GL_BUFFER_MAPPED:
            *out = b->mapped ? GL_TRUE : GL_FALSE;
            return;
        default:
            return setError(GL_INVALID_ENUM);
    }
}

void Context::getBufferPointerv(GLenum target, GLenum pname, void** out) {
    if (!outside()) return;
    if (!isBufferTarget(target) || pname != GL_BUFFER_MAP_POINTER) return setError(GL_INVALID_ENUM);
    BufferObject* b = boundBuffer(target);
    if (!b) return setError(GL_INVALID_OPERATION);
    *out = b->mapped ? (b->data.empty() ? static_cast<void*>(b) : b->data.data()) : nullptr;
}

void Context::getPointerv(GLenum pname, void** out) {
    if (!outside()) return;  // §2.6.3: a query, not allowed between glBegin and glEnd
    switch (pname) {
        case GL_VERTEX_ARRAY_POINTER:
            *out = const_cast<void*>(arrays_.vertex.pointer);
            return;
        case GL_NORMAL_ARRAY_POINTER:
            *out = const_cast<void*>(arrays_.normal.pointer);
            return;
        case GL_COLOR_ARRAY_POINTER:
            *out = const_cast<void*>(arrays_.color.pointer);
            return;
        case GL_TEXTURE_COORD_ARRAY_POINTER:
            *out = const_cast<void*>(arrays_.texCoord.pointer);
            return;
        case GL_EDGE_FLAG_ARRAY_POINTER:
            *out = const_cast<void*>(arrays_.edgeFlag.pointer);
            return;
        default:
            return setError(GL_INVALID_ENUM);
    }
}

}  // namespace sgl::gl
