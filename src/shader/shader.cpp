// SPDX-License-Identifier: MIT
#include "shader/shader.h"

#include <algorithm>
#include <cstring>

namespace sgl {

void Program::vertices(const VertexAttribs& in, const uint32_t* indices, int count,
                       VertexOut* out) const {
    for (int k = 0; k < count; ++k) vertex(in, indices[k], out[k]);
}

void Program::fragmentQuads(FragmentQuad* quads, int count) const {
    for (int i = 0; i < count; ++i) fragment(quads[i]);
}

bool Program::fragmentQuadsRgba8(FragmentQuad* quads, int count, uint32_t (*rgba)[4]) const {
    (void)rgba;
    fragmentQuads(quads, count);
    return false;
}

void Program::fragmentLanesRgba8(const FragmentLanes& lanes, uint32_t* rgba) const {
    // Lanes 4q .. 4q + 3 as quad q: the program reads nothing that ties a quad's lanes.
    FragmentQuad quads[MaxLaneBatch / 4];
    const int count = std::clamp(lanes.count, 0, MaxLaneBatch);
    const int n = (count + 3) / 4;
    const int varyings = std::clamp(layout().count, 0, MaxVaryings);
    for (int q = 0; q < n; ++q) {
        FragmentQuad& quad = quads[q];
        for (int c = 0; c < varyings; ++c)
            for (int i = 0; i < 4; ++i) quad.varyings[c][i] = lanes.varyings[c][4 * q + i];
        for (int i = 0; i < 4; ++i) quad.gl_FragColor[i] = vec4(0.0f);
        quad.mask = 0xfu;
    }
    uint32_t bytes[MaxLaneBatch / 4][4];
    const bool direct = n > 0 && fragmentQuadsRgba8(quads, n, bytes);
    for (int i = 0; i < count; ++i) {
        if (direct) {
            rgba[i] = bytes[i / 4][i % 4];
            continue;
        }
        rgba[i] = floatToRgba8(quads[i / 4].gl_FragColor[i % 4]);
    }
}

namespace {

int typeSize(AttribType t) {
    switch (t) {
        case AttribType::Float: return 4;
        case AttribType::Double: return 8;
        case AttribType::Int8:
        case AttribType::UInt8: return 1;
        case AttribType::Int16:
        case AttribType::UInt16: return 2;
        case AttribType::Int32:
        case AttribType::UInt32: return 4;
    }
    return 4;
}

template <typename T>
T load(const unsigned char* p) {
    T v;
    std::memcpy(&v, p, sizeof(T));  // attribute arrays need not be aligned
    return v;
}

// One component, converted as GL 2.1 table 2.9 says for normalized integers: unsigned c maps
// to c / (2^b - 1) and signed c to (2c + 1) / (2^b - 1).
float component(AttribType t, bool normalized, const unsigned char* p) {
    switch (t) {
        case AttribType::Float: return load<float>(p);
        case AttribType::Double: return float(load<double>(p));
        case AttribType::Int8: {
            const float c = float(load<int8_t>(p));
            return normalized ? (2.0f * c + 1.0f) / 255.0f : c;
        }
        case AttribType::UInt8: {
            const float c = float(load<uint8_t>(p));
            return normalized ? c / 255.0f : c;
        }
        case AttribType::Int16: {
            const float c = float(load<int16_t>(p));
            return normalized ? (2.0f * c + 1.0f) / 65535.0f : c;
        }
        case AttribType::UInt16: {
            const float c = float(load<uint16_t>(p));
            return normalized ? c / 65535.0f : c;
        }
        case AttribType::Int32: {
            const double c = double(load<int32_t>(p));
            return normalized ? float((2.0 * c + 1.0) / 4294967295.0) : float(c);
        }
        case AttribType::UInt32: {
            const double c = double(load<uint32_t>(p));
            return normalized ? float(c / 4294967295.0) : float(c);
        }
    }
    return 0.0f;
}

}  // namespace

int AttribArray::byteStride() const { return stride != 0 ? stride : size * typeSize(type); }

vec4 AttribArray::fetchConverted(uint32_t index) const {
    const auto* p =
        static_cast<const unsigned char*>(data) + size_t(index) * size_t(byteStride());
    vec4 r(0.0f, 0.0f, 0.0f, 1.0f);
    const int step = typeSize(type);
    for (int i = 0; i < size && i < 4; ++i) r[i] = component(type, normalized, p + i * step);
    return r;
}

}  // namespace sgl
