// SPDX-License-Identifier: MIT
// Texture objects, images, parameters, completeness and the texture environment
// (GL 1.5 §3.8). See texture.h for the storage rules.
#include "gl/texture.h"

#include <algorithm>
#include <cmath>

#include "raster/framebuffer.h"  // floatToUnorm8: Mesa's round(c * 255), ties to even

namespace sgl::gl {

namespace {

inline float clamp01(float c) { return c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f; }
inline vec4 clamp01(vec4 c) { return {clamp01(c.x), clamp01(c.y), clamp01(c.z), clamp01(c.w)}; }

/// Bits per R, G, B, A channel that Mesa's format choice keeps for the few sized internal
/// formats it stores below 8 bits (B4G4R4A4, B5G5R5A1, B5G6R5, B2G3R3); 8 otherwise.
void channelBits(GLint internalFormat, int bits[4]) {
    auto set = [&](int r, int g, int b, int a) {
        bits[0] = r, bits[1] = g, bits[2] = b, bits[3] = a;
    };
    switch (internalFormat) {
        case GL_RGBA2:
        case GL_RGBA4:
            set(4, 4, 4, 4);
            break;
        case GL_RGB5_A1:
            set(5, 5, 5, 1);
            break;
        case GL_RGB4:
        case GL_RGB5:
            set(5, 6, 5, 8);
            break;
        case GL_R3_G3_B2:
            set(3, 3, 2, 8);
            break;
        default:
            set(8, 8, 8, 8);
            break;
    }
}

/// A float component to the stored unorm8 value of a `bits`-bit channel.
inline uint8_t quantize(float c, int bits) {
    if (bits >= 8) return floatToUnorm8(c);
    const float maxv = float((1 << bits) - 1);
    const float v = std::nearbyint(clamp01(c) * maxv);
    return uint8_t(std::nearbyint(v * 255.0f / maxv));
}

/// One RGBA value (GL 1.5 table 3.15: R for L and I) as the RGBA8 texel of `base`.
void storeTexel(const vec4& c, GLenum base, const int bits[4], uint8_t out[4]) {
    switch (base) {
        case GL_ALPHA:
            out[0] = out[1] = out[2] = 0, out[3] = quantize(c.w, bits[3]);
            return;
        case GL_LUMINANCE:
            out[0] = out[1] = out[2] = quantize(c.x, bits[0]), out[3] = 255;
            return;
        case GL_LUMINANCE_ALPHA:
            out[0] = out[1] = out[2] = quantize(c.x, bits[0]), out[3] = quantize(c.w, bits[3]);
            return;
        case GL_INTENSITY:
            out[0] = out[1] = out[2] = out[3] = quantize(c.x, bits[0]);
            return;
        case GL_RGB:
            for (int k = 0; k < 3; ++k) out[k] = quantize(c[k], bits[k]);
            out[3] = 255;
            return;
        default:
            for (int k = 0; k < 4; ++k) out[k] = quantize(c[k], bits[k]);
            return;
    }
}

/// The border colour as a texel of the base format (Mesa's st_translate_color).
vec4 borderForFormat(vec4 c, GLenum base) {
    switch (base) {
        case GL_ALPHA:
            return {0, 0, 0, c.w};
        case GL_LUMINANCE:
            return {c.x, c.x, c.x, 1};
        case GL_LUMINANCE_ALPHA:
            return {c.x, c.x, c.x, c.w};
        case GL_INTENSITY:
            return {c.x, c.x, c.x, c.x};
        case GL_RGB:
            return {c.x, c.y, c.z, 1};
        default:
            return c;
    }
}

TexFilter toFilter(GLenum f) {
    switch (f) {
        case GL_NEAREST:
            return TexFilter::Nearest;
        case GL_LINEAR:
            return TexFilter::Linear;
        case GL_NEAREST_MIPMAP_NEAREST:
            return TexFilter::NearestMipmapNearest;
        case GL_LINEAR_MIPMAP_NEAREST:
            return TexFilter::LinearMipmapNearest;
        case GL_NEAREST_MIPMAP_LINEAR:
            return TexFilter::NearestMipmapLinear;
        default:
            return TexFilter::LinearMipmapLinear;
    }
}
TexWrap toWrap(GLenum w) {
    switch (w) {
        case GL_CLAMP:
            return TexWrap::Clamp;
        case GL_CLAMP_TO_EDGE:
            return TexWrap::ClampToEdge;
        case GL_CLAMP_TO_BORDER:
            return TexWrap::ClampToBorder;
        case GL_MIRRORED_REPEAT:
            return TexWrap::MirroredRepeat;
        default:
            return TexWrap::Repeat;
    }
}
bool isMinFilter(double v) {
    return v == GL_NEAREST || v == GL_LINEAR || v == GL_NEAREST_MIPMAP_NEAREST ||
           v == GL_LINEAR_MIPMAP_NEAREST || v == GL_NEAREST_MIPMAP_LINEAR ||
           v == GL_LINEAR_MIPMAP_LINEAR;
}
bool isWrap(double v) {
    return v == GL_REPEAT || v == GL_CLAMP || v == GL_CLAMP_TO_EDGE || v == GL_CLAMP_TO_BORDER ||
           v == GL_MIRRORED_REPEAT;
}
bool isMipmapGl(GLenum f) { return f != GL_NEAREST && f != GL_LINEAR; }

int floorLog2(int v) {
    int r = 0;
    while (v > 1) v >>= 1, ++r;
    return r;
}

/// Whether the base format `base` has the channel a *_SIZE pname asks for.
bool hasChannel(GLenum base, GLenum pname) {
    switch (pname) {
        case GL_TEXTURE_RED_SIZE:
        case GL_TEXTURE_GREEN_SIZE:
        case GL_TEXTURE_BLUE_SIZE:
            return base == GL_RGB || base == GL_RGBA;
        case GL_TEXTURE_ALPHA_SIZE:
            return base == GL_RGBA || base == GL_ALPHA || base == GL_LUMINANCE_ALPHA;
        case GL_TEXTURE_LUMINANCE_SIZE:
            return base == GL_LUMINANCE || base == GL_LUMINANCE_ALPHA;
        case GL_TEXTURE_INTENSITY_SIZE:
            return base == GL_INTENSITY;
        default:
            return false;
    }
}

}  // namespace

GLenum baseInternalFormat(GLint f) {
    switch (f) {
        case 1:
        case GL_LUMINANCE:
        case GL_LUMINANCE4:
        case GL_LUMINANCE8:
        case GL_LUMINANCE12:
        case GL_LUMINANCE16:
            return GL_LUMINANCE;
        case 2:
        case GL_LUMINANCE_ALPHA:
        case GL_LUMINANCE4_ALPHA4:
        case GL_LUMINANCE6_ALPHA2:
        case GL_LUMINANCE8_ALPHA8:
        case GL_LUMINANCE12_ALPHA4:
        case GL_LUMINANCE12_ALPHA12:
        case GL_LUMINANCE16_ALPHA16:
            return GL_LUMINANCE_ALPHA;
        case GL_ALPHA:
        case GL_ALPHA4:
        case GL_ALPHA8:
        case GL_ALPHA12:
        case GL_ALPHA16:
            return GL_ALPHA;
        case GL_INTENSITY:
        case GL_INTENSITY4:
        case GL_INTENSITY8:
        case GL_INTENSITY12:
        case GL_INTENSITY16:
            return GL_INTENSITY;
        case 3:
        case GL_RGB:
        case GL_R3_G3_B2:
        case GL_RGB4:
        case GL_RGB5:
        case GL_RGB8:
        case GL_RGB10:
        case GL_RGB12:
        case GL_RGB16:
            return GL_RGB;
        case 4:
        case GL_RGBA:
        case GL_RGBA2:
        case GL_RGBA4:
        case GL_RGB5_A1:
        case GL_RGBA8:
        case GL_RGB10_A2:
        case GL_RGBA12:
        case GL_RGBA16:
            return GL_RGBA;
        default:
            return 0;
    }
}

vec4 applyTexEnv(const TexEnvState& env, GLenum base, vec4 cf, vec4 ct) {
    const vec3 Cf = cf.xyz(), Ct = ct.xyz(), Cc = env.color.xyz();
    const float Af = cf.w, At = ct.w, Ac = env.color.w;
    const bool hasRgb = base != GL_ALPHA;
    const bool hasA = base == GL_ALPHA || base == GL_LUMINANCE_ALPHA || base == GL_RGBA;
    vec3 c = Cf;
    float a = Af;
    switch (env.mode) {
        case GL_REPLACE:
            if (hasRgb) c = Ct;
            if (hasA || base == GL_INTENSITY) a = At;
            break;
        case GL_MODULATE:
            if (hasRgb) c = Cf * Ct;
            if (hasA || base == GL_INTENSITY) a = Af * At;
            break;
        case GL_DECAL:
            if (base == GL_RGB) c = Ct;
            if (base == GL_RGBA) c = Cf * (1.0f - At) + Ct * At;
            break;
        case GL_BLEND:
            if (hasRgb) c = Cf * (vec3(1.0f) - Ct) + Cc * Ct;
            if (hasA) a = Af * At;
            if (base == GL_INTENSITY) a = Af * (1.0f - At) + Ac * At;
            break;
        case GL_ADD:
            if (hasRgb) c = Cf + Ct;
            if (hasA) a = Af * At;
            if (base == GL_INTENSITY) a = Af + At;
            break;
        default:
            break;
    }
    return clamp01(vec4(c, a));
}

TextureManager::TextureManager() { default2D_.target = GL_TEXTURE_2D; }

TextureObject* TextureManager::findObject(GLuint name) {
    if (name == 0) return &default2D_;
    auto it = objects_.find(name);
    return it == objects_.end() ? nullptr : it->second.get();
}
const TextureObject* TextureManager::findObject(GLuint name) const {
    return const_cast<TextureManager*>(this)->findObject(name);
}

std::optional<SampledTexture> TextureManager::bound2D() const {
    const TextureObject& t = bound();
    if (t.cacheValid) return t.cached;
    t.cacheValid = true;
    t.cached.reset();
    const int base = t.baseLevel;
    if (base > MaxTextureLevel || base > t.maxLevel) return std::nullopt;
    const TexLevelInfo& b = t.levels[base];
    const TexLevel& bl = t.image.level(base);
    if (!b.defined || bl.empty()) return std::nullopt;
    if (isMipmapGl(t.minFilter)) {
        const int q = std::min(base + floorLog2(std::max(bl.width, bl.height)), t.maxLevel);
        for (int i = base + 1; i <= q; ++i) {
            if (i > MaxTextureLevel) return std::nullopt;
            const TexLevelInfo& li = t.levels[i];
            const TexLevel& l = t.image.level(i);
            if (!li.defined || li.internalFormat != b.internalFormat || li.border != b.border ||
                l.width != std::max(1, bl.width >> (i - base)) ||
                l.height != std::max(1, bl.height >> (i - base)))
                return std::nullopt;
        }
    }
    SampledTexture s;
    s.image = &t.image;
    s.baseFormat = b.baseFormat;
    s.sampler.minFilter = toFilter(t.minFilter);
    s.sampler.magFilter = toFilter(t.magFilter);
    s.sampler.wrapS = toWrap(t.wrapS);
    s.sampler.wrapT = toWrap(t.wrapT);
    s.sampler.borderColor = borderForFormat(clamp01(t.borderColor), b.baseFormat);
    s.sampler.minLod = t.minLod;
    s.sampler.maxLod = t.maxLod;
    s.sampler.baseLevel = t.baseLevel;
    s.sampler.maxLevel = t.maxLevel;
    t.cached = s;
    return t.cached;
}

GLenum TextureManager::genTextures(GLsizei n, GLuint* names) {
    if (n < 0) return GL_INVALID_VALUE;
    if (!names) return GL_NO_ERROR;
    for (GLsizei i = 0; i < n; ++i) {
        while (nextName_ == 0 || objects_.count(nextName_)) ++nextName_;
        auto obj = std::make_unique<TextureObject>();
        obj->name = nextName_;
        objects_.emplace(nextName_, std::move(obj));
        names[i] = nextName_++;
    }
    return GL_NO_ERROR;
}

GLenum TextureManager::deleteTextures(GLsizei n, const GLuint* names) {
    if (n < 0) return GL_INVALID_VALUE;
    if (!names) return GL_NO_ERROR;
    for (GLsizei i = 0; i < n; ++i) {
        if (names[i] == 0) continue;  // silently ignored
        if (names[i] == boundName_) boundName_ = 0;
        objects_.erase(names[i]);
    }
    return GL_NO_ERROR;
}

bool TextureManager::isTexture(GLuint name) const {
    if (name == 0) return false;
    const TextureObject* t = findObject(name);
    return t && t->target != 0;
}

GLenum TextureManager::bindTexture(GLenum target, GLuint name) {
    if (target != GL_TEXTURE_2D) return GL_INVALID_ENUM;
    TextureObject* t = findObject(name);
    if (!t) {
        auto obj = std::make_unique<TextureObject>();
        obj->name = name;
        t = obj.get();
        objects_.emplace(name, std::move(obj));
    }
    if (t->target != 0 && t->target != target) return GL_INVALID_OPERATION;
    t->target = target;
    boundName_ = name;
    return GL_NO_ERROR;
}

GLenum TextureManager::prioritizeTextures(GLsizei n, const GLuint* names,
                                          const GLclampf* priorities) {
    if (n < 0) return GL_INVALID_VALUE;
    if (!names || !priorities) return GL_NO_ERROR;
    for (GLsizei i = 0; i < n; ++i) {
        if (names[i] == 0) continue;
        if (TextureObject* t = findObject(names[i])) t->priority = clamp01(priorities[i]);
    }
    return GL_NO_ERROR;
}

GLenum TextureManager::areTexturesResident(GLsizei n, const GLuint* names, GLboolean*,
                                           bool* allResident) const {
    *allResident = false;
    if (n < 0) return GL_INVALID_VALUE;
    if (!names) return GL_NO_ERROR;
    for (GLsizei i = 0; i < n; ++i)
        if (names[i] == 0 || !findObject(names[i])) return GL_INVALID_VALUE;
    *allResident = true;  // all resident: `residences` is left alone (GL 1.5 §3.8.13)
    return GL_NO_ERROR;
}

GLenum TextureManager::checkTexImage2D(GLenum target, GLint level, GLint internalFormat,
                                       GLsizei width, GLsizei height, GLint border) const {
    if (target != GL_TEXTURE_2D && target != GL_PROXY_TEXTURE_2D) return GL_INVALID_ENUM;
    if (level < 0 || level > MaxTextureLevel) return GL_INVALID_VALUE;
    if (baseInternalFormat(internalFormat) == 0) return GL_INVALID_VALUE;
    if (border != 0 && border != 1) return GL_INVALID_VALUE;
    if (width < 2 * border || height < 2 * border) return GL_INVALID_VALUE;
    const int maxSize = (MaxTextureSize >> level) + 2 * border;
    if (width > maxSize || height > maxSize)
        return target == GL_PROXY_TEXTURE_2D ? GL_NO_ERROR : GL_INVALID_VALUE;
    return GL_NO_ERROR;
}

GLenum TextureManager::texImage2D(GLenum target, GLint level, GLint internalFormat, GLsizei width,
                                  GLsizei height, GLint border, const vec4* rgba) {
    if (GLenum e = checkTexImage2D(target, level, internalFormat, width, height, border)) return e;
    TexLevelInfo info;
    info.defined = true;
    info.internalFormat = internalFormat;
    info.baseFormat = baseInternalFormat(internalFormat);
    info.width = width, info.height = height, info.border = border;
    if (target == GL_PROXY_TEXTURE_2D) {
        const int maxSize = (MaxTextureSize >> level) + 2 * border;
        proxy_[level] = (width > maxSize || height > maxSize) ? TexLevelInfo{} : info;
        return GL_NO_ERROR;
    }
    TextureObject& t = bound();
    const int w = width - 2 * border, h = height - 2 * border;
    int bits[4];
    channelBits(internalFormat, bits);
    std::vector<uint8_t> texels(size_t(w) * size_t(h) * 4, 0);
    if (rgba) {
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i)
                storeTexel(rgba[size_t(j + border) * size_t(width) + size_t(i + border)],
                           info.baseFormat, bits, &texels[(size_t(j) * size_t(w) + size_t(i)) * 4]);
    } else {
        storeTexel(vec4(0, 0, 0, 0), info.baseFormat, bits, texels.data());
        for (size_t k = 4; k < texels.size(); ++k) texels[k] = texels[k % 4];
    }
    t.levels[level] = info;
    t.image.setLevel(level, w, h, std::move(texels));
    if (t.generateMipmap && level == t.baseLevel) generateMipmaps(t);
    invalidate(t);
    return GL_NO_ERROR;
}

GLenum TextureManager::checkTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                          GLsizei width, GLsizei height) const {
    if (target != GL_TEXTURE_2D) return GL_INVALID_ENUM;
    if (level < 0 || level > MaxTextureLevel) return GL_INVALID_VALUE;
    if (width < 0 || height < 0) return GL_INVALID_VALUE;
    const TexLevelInfo& info = bound().levels[level];
    if (!info.defined) return GL_INVALID_OPERATION;
    const int b = info.border;
    if (xoffset < -b || yoffset < -b || int64_t(xoffset) + width > info.width - b ||
        int64_t(yoffset) + height > info.height - b)
        return GL_INVALID_VALUE;
    return GL_NO_ERROR;
}

GLenum TextureManager::texSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                     GLsizei width, GLsizei height, const vec4* rgba) {
    if (GLenum e = checkTexSubImage2D(target, level, xoffset, yoffset, width, height)) return e;
    TextureObject& t = bound();
    const TexLevelInfo& info = t.levels[level];
    TexLevel* lv = t.image.mutableLevel(level);
    if (!rgba || !lv || lv->empty()) return GL_NO_ERROR;
    int bits[4];
    channelBits(info.internalFormat, bits);
    for (int j = 0; j < height; ++j) {
        const int y = yoffset + j;
        if (y < 0 || y >= lv->height) continue;  // border rows are not stored
        for (int i = 0; i < width; ++i) {
            const int x = xoffset + i;
            if (x < 0 || x >= lv->width) continue;
            storeTexel(rgba[size_t(j) * size_t(width) + size_t(i)], info.baseFormat, bits,
                       &lv->rgba[(size_t(y) * size_t(lv->width) + size_t(x)) * 4]);
        }
    }
    if (t.generateMipmap && level == t.baseLevel) generateMipmaps(t);
    invalidate(t);
    return GL_NO_ERROR;
}

bool TextureManager::readLevel(GLint level, int* width, int* height,
                               std::vector<vec4>* rgba) const {
    if (level < 0 || level > MaxTextureLevel) return false;
    const TextureObject& t = bound();
    if (!t.levels[level].defined) return false;
    const TexLevel& lv = t.image.level(level);
    *width = lv.width, *height = lv.height;
    rgba->resize(size_t(lv.width) * size_t(lv.height));
    const GLenum base = t.levels[level].baseFormat;
    for (size_t k = 0; k < rgba->size(); ++k) {
        const uint8_t* p = &lv.rgba[k * 4];
        vec4 c(p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, p[3] / 255.0f);
        // Components the base format lacks read as 0 (colour) / 1 (alpha), GL 1.5 §6.1.4.
        if (base == GL_ALPHA) c = vec4(0, 0, 0, c.w);
        if (base == GL_LUMINANCE || base == GL_LUMINANCE_ALPHA || base == GL_INTENSITY)
            c = vec4(c.x, 0, 0, base == GL_LUMINANCE ? 1.0f : c.w);
        (*rgba)[k] = c;
    }
    return true;
}

void TextureManager::generateMipmaps(TextureObject& t) {
    // As Mesa's util_gen_mipmap blit: each texel of level i + 1 samples level i at its centre
    // with LINEAR filtering and CLAMP_TO_EDGE (8-bit fixed point for these formats).
    const int base = t.baseLevel;
    if (base > MaxTextureLevel || !t.levels[base].defined) return;
    SamplerState sm;
    sm.minFilter = sm.magFilter = TexFilter::Linear;
    sm.wrapS = sm.wrapT = TexWrap::ClampToEdge;
    for (int i = base; i < MaxTextureLevel; ++i) {
        const TexLevel src = t.image.level(i);
        if (src.empty() || (src.width == 1 && src.height == 1)) break;
        const int w = std::max(1, src.width / 2), h = std::max(1, src.height / 2);
        Texture2D one;
        one.setLevel(0, src.width, src.height, src.rgba);
        std::vector<uint8_t> texels(size_t(w) * size_t(h) * 4);
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                const float s = (float(x) + 0.5f) / float(w), tt = (float(y) + 0.5f) / float(h);
                const float ss[4] = {s, s, s, s}, ts[4] = {tt, tt, tt, tt};
                vec4 out[4];
                one.sampleQuad(sm, ss, ts, out);
                for (int k = 0; k < 4; ++k)
                    texels[(size_t(y) * size_t(w) + size_t(x)) * 4 + size_t(k)] =
                        floatToUnorm8(out[0][k]);
            }
        }
        TexLevelInfo info = t.levels[base];
        info.width = w, info.height = h, info.border = 0;
        t.levels[i + 1] = info;
        t.image.setLevel(i + 1, w, h, std::move(texels));
    }
}

GLenum TextureManager::texParameter(GLenum target, GLenum pname, const double* v, int count) {
    if (target != GL_TEXTURE_2D) return GL_INVALID_ENUM;
    TextureObject& t = bound();
    const double x = v[0];
    switch (pname) {
        case GL_TEXTURE_MIN_FILTER:
            if (!isMinFilter(x)) return GL_INVALID_ENUM;
            t.minFilter = GLenum(x);
            break;
        case GL_TEXTURE_MAG_FILTER:
            if (x != GL_NEAREST && x != GL_LINEAR) return GL_INVALID_ENUM;
            t.magFilter = GLenum(x);
            break;
        case GL_TEXTURE_WRAP_S:
        case GL_TEXTURE_WRAP_T:
        case GL_TEXTURE_WRAP_R:
            if (!isWrap(x)) return GL_INVALID_ENUM;
            (pname == GL_TEXTURE_WRAP_S   ? t.wrapS
             : pname == GL_TEXTURE_WRAP_T ? t.wrapT
                                          : t.wrapR) = GLenum(x);
            break;
        case GL_TEXTURE_BORDER_COLOR:
            if (count < 4) return GL_INVALID_ENUM;
            t.borderColor = clamp01(vec4(float(v[0]), float(v[1]), float(v[2]), float(v[3])));
            break;
        case GL_TEXTURE_PRIORITY:
            t.priority = clamp01(float(x));
            break;
        case GL_TEXTURE_MIN_LOD:
            t.minLod = float(x);
            break;
        case GL_TEXTURE_MAX_LOD:
            t.maxLod = float(x);
            break;
        case GL_TEXTURE_BASE_LEVEL:
        case GL_TEXTURE_MAX_LEVEL: {
            if (x < 0.0) return GL_INVALID_VALUE;
            const int level = x > 1e9 ? 1000000000 : int(x);
            (pname == GL_TEXTURE_BASE_LEVEL ? t.baseLevel : t.maxLevel) = level;
            break;
        }
        case GL_GENERATE_MIPMAP:
            t.generateMipmap = x != 0.0;
            if (t.generateMipmap) generateMipmaps(t);
            break;
        default:
            return GL_INVALID_ENUM;
    }
    invalidate(t);
    return GL_NO_ERROR;
}

GLenum TextureManager::getTexParameter(GLenum target, GLenum pname, double* out, int* count,
                                       bool* isColor) const {
    if (target != GL_TEXTURE_2D) return GL_INVALID_ENUM;
    const TextureObject& t = bound();
    *count = 1;
    *isColor = false;
    switch (pname) {
        case GL_TEXTURE_MIN_FILTER:
            out[0] = t.minFilter;
            break;
        case GL_TEXTURE_MAG_FILTER:
            out[0] = t.magFilter;
            break;
        case GL_TEXTURE_WRAP_S:
            out[0] = t.wrapS;
            break;
        case GL_TEXTURE_WRAP_T:
            out[0] = t.wrapT;
            break;
        case GL_TEXTURE_WRAP_R:
            out[0] = t.wrapR;
            break;
        case GL_TEXTURE_BORDER_COLOR:
            for (int k = 0; k < 4; ++k) out[k] = t.borderColor[k];
            *count = 4;
            *isColor = true;
            break;
        case GL_TEXTURE_PRIORITY:
            out[0] = t.priority;
            break;
        case GL_TEXTURE_RESIDENT:
            out[0] = GL_TRUE;
            break;
        case GL_TEXTURE_MIN_LOD:
            out[0] = t.minLod;
            break;
        case GL_TEXTURE_MAX_LOD:
            out[0] = t.maxLod;
            break;
        case GL_TEXTURE_BASE_LEVEL:
            out[0] = t.baseLevel;
            break;
        case GL_TEXTURE_MAX_LEVEL:
            out[0] = t.maxLevel;
            break;
        case GL_GENERATE_MIPMAP:
            out[0] = t.generateMipmap ? 1 : 0;
            break;
        default:
            return GL_INVALID_ENUM;
    }
    return GL_NO_ERROR;
}

GLenum TextureManager::getTexLevelParameter(GLenum target, GLint level, GLenum pname,
                                            GLint* out) const {
    if (target != GL_TEXTURE_2D && target != GL_PROXY_TEXTURE_2D) return GL_INVALID_ENUM;
    if (level < 0 || level > MaxTextureLevel) return GL_INVALID_VALUE;
    const TexLevelInfo& info =
        target == GL_PROXY_TEXTURE_2D ? proxy_[level] : bound().levels[level];
    switch (pname) {
        case GL_TEXTURE_WIDTH:
            *out = info.width;
            return GL_NO_ERROR;
        case GL_TEXTURE_HEIGHT:
            *out = info.height;
            return GL_NO_ERROR;
        case GL_TEXTURE_BORDER:
            *out = info.border;
            return GL_NO_ERROR;
        case GL_TEXTURE_INTERNAL_FORMAT:                          // == GL_TEXTURE_COMPONENTS
            *out = info.defined ? info.internalFormat : GL_RGBA;  // Mesa's undefined value
            return GL_NO_ERROR;
        case GL_TEXTURE_COMPRESSED:
        case GL_TEXTURE_DEPTH_SIZE:
            *out = 0;
            return GL_NO_ERROR;
        case GL_TEXTURE_RED_SIZE:
        case GL_TEXTURE_GREEN_SIZE:
        case GL_TEXTURE_BLUE_SIZE:
        case GL_TEXTURE_ALPHA_SIZE:
        case GL_TEXTURE_LUMINANCE_SIZE:
        case GL_TEXTURE_INTENSITY_SIZE: {
            if (!info.defined || !hasChannel(info.baseFormat, pname)) {
                *out = 0;
                return GL_NO_ERROR;
            }
            int bits[4];
            channelBits(info.internalFormat, bits);
            const int k = pname == GL_TEXTURE_GREEN_SIZE   ? 1
                          : pname == GL_TEXTURE_BLUE_SIZE  ? 2
                          : pname == GL_TEXTURE_ALPHA_SIZE ? 3
                                                           : 0;
            *out = bits[k];
            return GL_NO_ERROR;
        }
        default:
            return GL_INVALID_ENUM;
    }
}

GLenum TextureManager::texEnv(GLenum target, GLenum pname, const double* v, int count) {
    if (target != GL_TEXTURE_ENV) return GL_INVALID_ENUM;
    switch (pname) {
        case GL_TEXTURE_ENV_MODE: {
            const double m = v[0];
            if (m != GL_MODULATE && m != GL_REPLACE && m != GL_DECAL && m != GL_BLEND &&
                m != GL_ADD)
                return GL_INVALID_ENUM;
            env_.mode = GLenum(m);
            return GL_NO_ERROR;
        }
        case GL_TEXTURE_ENV_COLOR:
            if (count < 4) return GL_INVALID_ENUM;
            env_.color = clamp01(vec4(float(v[0]), float(v[1]), float(v[2]), float(v[3])));
            return GL_NO_ERROR;
        default:
            return GL_INVALID_ENUM;
    }
}

GLenum TextureManager::getTexEnv(GLenum target, GLenum pname, double* out, int* count,
                                 bool* isColor) const {
    if (target != GL_TEXTURE_ENV) return GL_INVALID_ENUM;
    *isColor = false;
    switch (pname) {
        case GL_TEXTURE_ENV_MODE:
            out[0] = env_.mode;
            *count = 1;
            return GL_NO_ERROR;
        case GL_TEXTURE_ENV_COLOR:
            for (int k = 0; k < 4; ++k) out[k] = env_.color[k];
            *count = 4;
            *isColor = true;
            return GL_NO_ERROR;
        default:
            return GL_INVALID_ENUM;
    }
}

bool TextureManager::get(GLenum pname, GLfloat* out) const {
    switch (pname) {
        case GL_TEXTURE_BINDING_2D:
            *out = float(boundName_);
            return true;
        case GL_MAX_TEXTURE_SIZE:
            *out = float(MaxTextureSize);
            return true;
        default:
            return false;
    }
}

}  // namespace sgl::gl
