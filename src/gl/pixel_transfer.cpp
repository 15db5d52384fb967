// SPDX-License-Identifier: MIT
// Pixel storage modes, unpacking and packing of client images (GL 1.5 §3.6.4, §4.3.2).
#include "gl/pixel_transfer.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace sgl::gl {

namespace {

/// A packed pixel type: bytes per group, whether the first component sits in the low bits
/// (the _REV types), and each component's bit width in component order.
struct PackedType {
    int bytes = 0;
    bool rev = false;
    int count = 0;
    int widths[4] = {};
};

bool packedType(GLenum type, PackedType* p) {
    switch (type) {
        case GL_UNSIGNED_BYTE_3_3_2:
            *p = {1, false, 3, {3, 3, 2}};
            return true;
        case GL_UNSIGNED_BYTE_2_3_3_REV:
            *p = {1, true, 3, {3, 3, 2}};
            return true;
        case GL_UNSIGNED_SHORT_5_6_5:
            *p = {2, false, 3, {5, 6, 5}};
            return true;
        case GL_UNSIGNED_SHORT_5_6_5_REV:
            *p = {2, true, 3, {5, 6, 5}};
            return true;
        case GL_UNSIGNED_SHORT_4_4_4_4:
            *p = {2, false, 4, {4, 4, 4, 4}};
            return true;
        case GL_UNSIGNED_SHORT_4_4_4_4_REV:
            *p = {2, true, 4, {4, 4, 4, 4}};
            return true;
        case GL_UNSIGNED_SHORT_5_5_5_1:
            *p = {2, false, 4, {5, 5, 5, 1}};
            return true;
        case GL_UNSIGNED_SHORT_1_5_5_5_REV:
            *p = {2, true, 4, {5, 5, 5, 1}};
            return true;
        case GL_UNSIGNED_INT_8_8_8_8:
            *p = {4, false, 4, {8, 8, 8, 8}};
            return true;
        case GL_UNSIGNED_INT_8_8_8_8_REV:
            *p = {4, true, 4, {8, 8, 8, 8}};
            return true;
        case GL_UNSIGNED_INT_10_10_10_2:
            *p = {4, false, 4, {10, 10, 10, 2}};
            return true;
        case GL_UNSIGNED_INT_2_10_10_10_REV:
            *p = {4, true, 4, {10, 10, 10, 2}};
            return true;
        default:
            return false;
    }
}

/// Bytes of one element of a non-packed type, 0 if not one.
int elementBytes(GLenum type) {
    switch (type) {
        case GL_UNSIGNED_BYTE:
        case GL_BYTE:
            return 1;
        case GL_UNSIGNED_SHORT:
        case GL_SHORT:
            return 2;
        case GL_UNSIGNED_INT:
        case GL_INT:
        case GL_FLOAT:
            return 4;
        default:
            return 0;
    }
}

/// The components of a format as RGBA indices (0 R, 1 G, 2 B, 3 A, 4 luminance, 5 depth).
constexpr int L = 4, Z = 5;
int formatComponents(GLenum format, int comp[4]) {
    auto set = [&](std::initializer_list<int> c) {
        int n = 0;
        for (int v : c) comp[n++] = v;
        return n;
    };
    switch (format) {
        case GL_RGBA:
            return set({0, 1, 2, 3});
        case GL_RGB:
            return set({0, 1, 2});
        case GL_BGRA:
            return set({2, 1, 0, 3});
        case GL_BGR:
            return set({2, 1, 0});
        case GL_RED:
            return set({0});
        case GL_GREEN:
            return set({1});
        case GL_BLUE:
            return set({2});
        case GL_ALPHA:
            return set({3});
        case GL_LUMINANCE:
            return set({L});
        case GL_LUMINANCE_ALPHA:
            return set({L, 3});
        case GL_DEPTH_COMPONENT:
            return set({Z});
        default:
            return 0;
    }
}

/// Bytes per group and the per-element size used by the alignment rule.
void groupLayout(GLenum format, GLenum type, int* groupBytes, int* elemBytes) {
    PackedType p;
    if (packedType(type, &p)) {
        *groupBytes = *elemBytes = p.bytes;
        return;
    }
    int comp[4];
    const int n = formatComponents(format, comp);
    *elemBytes = elementBytes(type);
    *groupBytes = n * *elemBytes;
}

/// Row stride in bytes (GL 1.5 eq. 3.10: k = n l when s >= a, else (a / s) ceil(s n l / a)).
size_t rowStride(const PixelStoreModes& m, int width, int groupBytes, int elemBytes) {
    const size_t l = size_t(m.rowLength > 0 ? m.rowLength : width);
    const size_t a = size_t(m.alignment);
    const size_t bytes = l * size_t(groupBytes);
    if (size_t(elemBytes) >= a) return bytes;
    return (bytes + a - 1) / a * a;
}

uint32_t readElement(const uint8_t* p, int bytes, bool swap) {
    uint8_t b[4] = {};
    std::memcpy(b, p, size_t(bytes));
    if (swap) std::reverse(b, b + bytes);
    if (bytes == 1) return b[0];
    if (bytes == 2) {
        uint16_t v;
        std::memcpy(&v, b, 2);
        return v;
    }
    uint32_t v;
    std::memcpy(&v, b, 4);
    return v;
}

void writeElement(uint8_t* p, int bytes, bool swap, uint32_t v) {
    uint8_t b[4];
    if (bytes == 1) {
        b[0] = uint8_t(v);
    } else if (bytes == 2) {
        const uint16_t s = uint16_t(v);
        std::memcpy(b, &s, 2);
    } else {
        std::memcpy(b, &v, 4);
    }
    if (swap) std::reverse(b, b + bytes);
    std::memcpy(p, b, size_t(bytes));
}

/// Element bits to float (GL 1.5 table 2.9 for unsigned types; signed ones as c / (2^(b-1)-1)
/// clamped to -1, the GL 4.x rule Mesa's format conversion uses).
float elementToFloat(GLenum type, uint32_t v) {
    switch (type) {
        case GL_UNSIGNED_BYTE:
            return float(v) / 255.0f;
        case GL_BYTE:
            return std::max(float(int8_t(v)) / 127.0f, -1.0f);
        case GL_UNSIGNED_SHORT:
            return float(v) / 65535.0f;
        case GL_SHORT:
            return std::max(float(int16_t(v)) / 32767.0f, -1.0f);
        case GL_UNSIGNED_INT:
            return float(double(v) / 4294967295.0);
        case GL_INT:
            return float(std::max(double(int32_t(v)) / 2147483647.0, -1.0));
        case GL_FLOAT: {
            float f;
            std::memcpy(&f, &v, 4);
            return f;
        }
        default:
            return 0.0f;
    }
}

inline double clamp01(double c) { return c > 0.0 ? (c < 1.0 ? c : 1.0) : 0.0; }  // NaN -> 0
inline double clampSigned(double c) { return c > -1.0 ? (c < 1.0 ? c : 1.0) : -1.0; }

uint32_t floatToElement(GLenum type, float c) {
    switch (type) {
        case GL_UNSIGNED_BYTE:
            return uint32_t(std::nearbyint(clamp01(c) * 255.0));
        case GL_BYTE:
            return uint32_t(uint8_t(int8_t(std::nearbyint(clampSigned(c) * 127.0))));
        case GL_UNSIGNED_SHORT:
            return uint32_t(std::nearbyint(clamp01(c) * 65535.0));
        case GL_SHORT:
            return uint32_t(uint16_t(int16_t(std::nearbyint(clampSigned(c) * 32767.0))));
        case GL_UNSIGNED_INT:
            return uint32_t(std::nearbyint(clamp01(c) * 4294967295.0));
        case GL_INT:
            return uint32_t(int32_t(std::nearbyint(clampSigned(c) * 2147483647.0)));
        case GL_FLOAT: {
            uint32_t v;
            std::memcpy(&v, &c, 4);
            return v;
        }
        default:
            return 0;
    }
}

}  // namespace

GLenum PixelStore::set(GLenum pname, double value) {
    const bool isPack = pname == GL_PACK_SWAP_BYTES || pname == GL_PACK_LSB_FIRST ||
                        pname == GL_PACK_ROW_LENGTH || pname == GL_PACK_SKIP_ROWS ||
                        pname == GL_PACK_SKIP_PIXELS || pname == GL_PACK_ALIGNMENT ||
                        pname == GL_PACK_IMAGE_HEIGHT || pname == GL_PACK_SKIP_IMAGES;
    PixelStoreModes& m = isPack ? pack : unpack;
    const double r = std::isnan(value) ? 0.0 : std::nearbyint(value);
    const GLint i = r > 2147483647.0 ? 2147483647 : (r < -2147483648.0 ? INT32_MIN : GLint(r));
    switch (pname) {
        case GL_PACK_SWAP_BYTES:
        case GL_UNPACK_SWAP_BYTES:
            m.swapBytes = value != 0.0;
            return GL_NO_ERROR;
        case GL_PACK_LSB_FIRST:
        case GL_UNPACK_LSB_FIRST:
            m.lsbFirst = value != 0.0;
            return GL_NO_ERROR;
        case GL_PACK_ALIGNMENT:
        case GL_UNPACK_ALIGNMENT:
            if (i != 1 && i != 2 && i != 4 && i != 8) return GL_INVALID_VALUE;
            m.alignment = i;
            return GL_NO_ERROR;
        default:
            break;
    }
    GLint* field = nullptr;
    switch (pname) {
        case GL_PACK_ROW_LENGTH:
        case GL_UNPACK_ROW_LENGTH:
            field = &m.rowLength;
            break;
        case GL_PACK_SKIP_ROWS:
        case GL_UNPACK_SKIP_ROWS:
            field = &m.skipRows;
            break;
        case GL_PACK_SKIP_PIXELS:
        case GL_UNPACK_SKIP_PIXELS:
            field = &m.skipPixels;
            break;
        case GL_PACK_IMAGE_HEIGHT:
        case GL_UNPACK_IMAGE_HEIGHT:
            field = &m.imageHeight;
            break;
        case GL_PACK_SKIP_IMAGES:
        case GL_UNPACK_SKIP_IMAGES:
            field = &m.skipImages;
            break;
        default:
            return GL_INVALID_ENUM;
    }
    if (i < 0) return GL_INVALID_VALUE;
    *field = i;
    return GL_NO_ERROR;
}

bool PixelStore::get(GLenum pname, GLfloat* out) const {
    switch (pname) {
        case GL_PACK_SWAP_BYTES:
            *out = pack.swapBytes;
            return true;
        case GL_PACK_LSB_FIRST:
            *out = pack.lsbFirst;
            return true;
        case GL_PACK_ROW_LENGTH:
            *out = float(pack.rowLength);
            return true;
        case GL_PACK_SKIP_ROWS:
            *out = float(pack.skipRows);
            return true;
        case GL_PACK_SKIP_PIXELS:
            *out = float(pack.skipPixels);
            return true;
        case GL_PACK_ALIGNMENT:
            *out = float(pack.alignment);
            return true;
        case GL_PACK_IMAGE_HEIGHT:
            *out = float(pack.imageHeight);
            return true;
        case GL_PACK_SKIP_IMAGES:
            *out = float(pack.skipImages);
            return true;
        case GL_UNPACK_SWAP_BYTES:
            *out = unpack.swapBytes;
            return true;
        case GL_UNPACK_LSB_FIRST:
            *out = unpack.lsbFirst;
            return true;
        case GL_UNPACK_ROW_LENGTH:
            *out = float(unpack.rowLength);
            return true;
        case GL_UNPACK_SKIP_ROWS:
            *out = float(unpack.skipRows);
            return true;
        case GL_UNPACK_SKIP_PIXELS:
            *out = float(unpack.skipPixels);
            return true;
        case GL_UNPACK_ALIGNMENT:
            *out = float(unpack.alignment);
            return true;
        case GL_UNPACK_IMAGE_HEIGHT:
            *out = float(unpack.imageHeight);
            return true;
        case GL_UNPACK_SKIP_IMAGES:
            *out = float(unpack.skipImages);
            return true;
        default:
            return false;
    }
}

GLenum checkFormatType(GLenum format, GLenum type, PixelUse use) {
    int comp[4];
    const int n = formatComponents(format, comp);
    if (n == 0) return GL_INVALID_ENUM;
    if (format == GL_DEPTH_COMPONENT && use != PixelUse::ReadPixels) return GL_INVALID_ENUM;
    PackedType p;
    const bool packed = packedType(type, &p);
    if (!packed && elementBytes(type) == 0) return GL_INVALID_ENUM;  // also GL_BITMAP
    if (packed) {
        if (p.count == 3 && format != GL_RGB) return GL_INVALID_OPERATION;
        if (p.count == 4 && format != GL_RGBA && format != GL_BGRA) return GL_INVALID_OPERATION;
    }
    return GL_NO_ERROR;
}

size_t imageSpan(const PixelStoreModes& m, int width, int height, GLenum format, GLenum type) {
    if (width <= 0 || height <= 0) return 0;
    int gb = 0, eb = 0;
    groupLayout(format, type, &gb, &eb);
    const size_t stride = rowStride(m, width, gb, eb);
    return size_t(m.skipRows + height - 1) * stride + size_t(m.skipPixels + width) * size_t(gb);
}

void unpackRGBA(const PixelStoreModes& m, int width, int height, GLenum format, GLenum type,
                const void* pixels, vec4* out) {
    const size_t count = size_t(std::max(width, 0)) * size_t(std::max(height, 0));
    if (!pixels) {
        std::fill(out, out + count, vec4(0, 0, 0, 0));
        return;
    }
    int comp[4];
    const int n = formatComponents(format, comp);
    int gb = 0, eb = 0;
    groupLayout(format, type, &gb, &eb);
    PackedType p;
    const bool packed = packedType(type, &p);
    const size_t stride = rowStride(m, width, gb, eb);
    const uint8_t* base = static_cast<const uint8_t*>(pixels) + size_t(m.skipRows) * stride +
                          size_t(m.skipPixels) * size_t(gb);
    for (int j = 0; j < height; ++j) {
        const uint8_t* row = base + size_t(j) * stride;
        for (int i = 0; i < width; ++i) {
            const uint8_t* g = row + size_t(i) * size_t(gb);
            float v[4] = {0, 0, 0, 0};
            if (packed) {
                const uint32_t bits = readElement(g, p.bytes, m.swapBytes);
                int shift = p.rev ? 0 : p.bytes * 8;
                for (int c = 0; c < p.count; ++c) {
                    const int w = p.widths[c];
                    if (!p.rev) shift -= w;
                    const uint32_t mask = (1u << w) - 1u;
                    v[c] = float((bits >> shift) & mask) / float(mask);
                    if (p.rev) shift += w;
                }
            } else {
                for (int c = 0; c < n; ++c)
                    v[c] = elementToFloat(type, readElement(g + c * eb, eb, m.swapBytes));
            }
            vec4 rgba(0, 0, 0, 1);
            for (int c = 0; c < n; ++c) {
                if (comp[c] == L) {
                    rgba.x = rgba.y = rgba.z = v[c];
                } else if (comp[c] < 4) {
                    rgba[comp[c]] = v[c];
                }
            }
            out[size_t(j) * size_t(width) + size_t(i)] = rgba;
        }
    }
}

void packRGBA(const PixelStoreModes& m, int width, int height, GLenum format, GLenum type,
              const vec4* in, bool luminanceIsSum, void* pixels) {
    if (!pixels || width <= 0 || height <= 0) return;
    int comp[4];
    const int n = formatComponents(format, comp);
    int gb = 0, eb = 0;
    groupLayout(format, type, &gb, &eb);
    PackedType p;
    const bool packed = packedType(type, &p);
    const size_t stride = rowStride(m, width, gb, eb);
    uint8_t* base = static_cast<uint8_t*>(pixels) + size_t(m.skipRows) * stride +
                    size_t(m.skipPixels) * size_t(gb);
    for (int j = 0; j < height; ++j) {
        uint8_t* row = base + size_t(j) * stride;
        for (int i = 0; i < width; ++i) {
            const vec4& c = in[size_t(j) * size_t(width) + size_t(i)];
            float v[4];
            for (int k = 0; k < n; ++k) {
                if (comp[k] == L) {
                    v[k] = luminanceIsSum ? float(clamp01(double(c.x) + c.y + c.z)) : c.x;
                } else {
                    v[k] = c[comp[k]];
                }
            }
            uint8_t* g = row + size_t(i) * size_t(gb);
            if (packed) {
                uint32_t bits = 0;
                int shift = p.rev ? 0 : p.bytes * 8;
                for (int k = 0; k < p.count; ++k) {
                    const int w = p.widths[k];
                    if (!p.rev) shift -= w;
                    const double maxv = double((1u << w) - 1u);
                    bits |= uint32_t(std::nearbyint(clamp01(v[k]) * maxv)) << shift;
                    if (p.rev) shift += w;
                }
                writeElement(g, p.bytes, m.swapBytes, bits);
            } else {
                for (int k = 0; k < n; ++k)
                    writeElement(g + k * eb, eb, m.swapBytes, floatToElement(type, v[k]));
            }
        }
    }
}

void packDepth(const PixelStoreModes& m, int width, int height, GLenum type, const double* z,
               const uint32_t* zUint, void* pixels) {
    if (!pixels || width <= 0 || height <= 0) return;
    const int eb = elementBytes(type);
    const size_t stride = rowStride(m, width, eb, eb);
    uint8_t* base = static_cast<uint8_t*>(pixels) + size_t(m.skipRows) * stride +
                    size_t(m.skipPixels) * size_t(eb);
    for (int j = 0; j < height; ++j) {
        uint8_t* row = base + size_t(j) * stride;
        for (int i = 0; i < width; ++i) {
            const size_t k = size_t(j) * size_t(width) + size_t(i);
            uint32_t v = 0;
            switch (type) {
                case GL_UNSIGNED_INT:
                    v = zUint[k];
                    break;
                case GL_UNSIGNED_SHORT:
                    v = zUint[k] >> 16;
                    break;
                case GL_UNSIGNED_BYTE:
                    v = zUint[k] >> 24;
                    break;
                default:
                    v = floatToElement(type, float(z[k]));
                    break;
            }
            writeElement(row + size_t(i) * size_t(eb), eb, m.swapBytes, v);
        }
    }
}

}  // namespace sgl::gl
