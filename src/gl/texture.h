// SPDX-License-Identifier: MIT
// GL texture state of a context (GL 1.5 §3.8): texture objects and names, the
// GL_TEXTURE_2D binding, glTexImage2D / glTexSubImage2D / glCopyTexImage2D / glTexParameter
// validation and storage, completeness, and the texture environment (glTexEnv) with its
// texture functions. Methods return the GL error they detect (GL_NO_ERROR when none) and
// change nothing on error; api_texture.cpp records it with Context::setError.
//
// Images arrive already unpacked to float RGBA (pixel_transfer.h) and are stored as RGBA8
// texels of the base internal format (shader/texture.h), rounded as Mesa rounds
// (round(c * 255), ties to even). Non-power-of-two sizes are allowed (GL 2.0 /
// ARB_texture_non_power_of_two, which Mesa 22.3 exposes). A border of 1 is accepted and
// stripped, as Mesa's state tracker does (StripTextureBorder): the inner image is stored.
#pragma once

#include <GL/gl.h>

#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "math/vec.h"
#include "shader/texture.h"

namespace sgl::gl {

/// GL_MAX_TEXTURE_SIZE: the largest level-0 width or height (Mesa's llvmpipe reports 16384;
/// 4096 keeps a full RGBA8 level at 64 MiB).
constexpr int MaxTextureSize = 4096;
/// Levels 0..MaxTextureLevel are valid for glTexImage2D (log2(MaxTextureSize)).
constexpr int MaxTextureLevel = 12;

/// What the fixed-function fragment stage samples: a complete texture and its parameters.
struct SampledTexture {
    const Texture2D* image = nullptr;
    SamplerState sampler;
    GLenum baseFormat =
        GL_RGBA;  ///< GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA
};

/// glTexEnv state of GL_TEXTURE_ENV (GL 1.5 table 6.19).
struct TexEnvState {
    GLenum mode = GL_MODULATE;
    vec4 color{0, 0, 0, 0};
};

/// The texture function of GL 1.5 tables 3.22 and 3.23: fragment colour `cf`, texel `ct`
/// of base format `baseFormat` (as the sampler returns it: luminance in r, g and b, intensity
/// in all four), environment colour env.color. DECAL of a format the tables leave undefined
/// (ALPHA, LUMINANCE, LUMINANCE_ALPHA, INTENSITY) gives cf, as Mesa does. Result in [0, 1].
vec4 applyTexEnv(const TexEnvState& env, GLenum baseFormat, vec4 cf, vec4 ct);

/// The base internal format of an internalformat argument of glTexImage2D (1..4, the base
/// and the sized formats of GL 1.5 table 3.16), or 0 when it is not one.
GLenum baseInternalFormat(GLint internalFormat);

/// One level's GL-side description (for glGetTexLevelParameter and completeness).
struct TexLevelInfo {
    bool defined = false;
    GLint internalFormat = 0;  ///< as the application gave it
    GLenum baseFormat = 0;
    int width = 0, height = 0, border = 0;  ///< width/height include the border
};

/// A texture object (GL 1.5 §3.8.12): its images and parameters.
struct TextureObject {
    GLuint name = 0;
    GLenum target = 0;  ///< 0 until first bound
    Texture2D image;
    TexLevelInfo levels[MaxTextureLevel + 1];
    GLenum minFilter = GL_NEAREST_MIPMAP_LINEAR, magFilter = GL_LINEAR;
    GLenum wrapS = GL_REPEAT, wrapT = GL_REPEAT, wrapR = GL_REPEAT;
    vec4 borderColor{0, 0, 0, 0};
    float priority = 1.0f, minLod = -1000.0f, maxLod = 1000.0f;
    int baseLevel = 0, maxLevel = 1000;
    bool generateMipmap = false;

    /// Completeness and the sampler state, recomputed after any change.
    mutable bool cacheValid = false;
    mutable std::optional<SampledTexture> cached;
};

class TextureManager {
  public:
    TextureManager();

    /// The texture bound to GL_TEXTURE_2D when it is complete for its sampler state, else
    /// nullopt (GL 1.5 §3.8.10: texturing then behaves as if disabled). Cached per object.
    std::optional<SampledTexture> bound2D() const;
    const TexEnvState& env() const { return env_; }

    // Names and binding. @see GL 1.5 §3.8.12
    GLenum genTextures(GLsizei n, GLuint* names);
    GLenum deleteTextures(GLsizei n, const GLuint* names);
    bool isTexture(GLuint name) const;
    GLenum bindTexture(GLenum target, GLuint name);
    GLuint binding2D() const { return boundName_; }
    GLenum prioritizeTextures(GLsizei n, const GLuint* names, const GLclampf* priorities);
    /// glAreTexturesResident: every texture is resident; INVALID_VALUE for n < 0 or a name
    /// that is not a texture (then `residences` is untouched).
    GLenum areTexturesResident(GLsizei n, const GLuint* names, GLboolean* residences,
                               bool* allResident) const;

    // Images. @see GL 1.5 §3.8.1-3.8.3
    /// The checks of glTexImage2D except format/type (checkFormatType) and begin/end.
    GLenum checkTexImage2D(GLenum target, GLint level, GLint internalFormat, GLsizei width,
                           GLsizei height, GLint border) const;
    /// glTexImage2D with the image unpacked to RGBA (width x height incl. border, row 0 at
    /// t = 0), or null for undefined contents. Runs checkTexImage2D.
    GLenum texImage2D(GLenum target, GLint level, GLint internalFormat, GLsizei width,
                      GLsizei height, GLint border, const vec4* rgba);
    GLenum checkTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                              GLsizei width, GLsizei height) const;
    GLenum texSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                         GLsizei height, const vec4* rgba);
    /// The bound level `level` as RGBA (for glGetTexImage); false when undefined.
    bool readLevel(GLint level, int* width, int* height, std::vector<vec4>* rgba) const;

    // Parameters. @see GL 1.5 §3.8.4, §6.1.3
    /// glTexParameter: `v` holds `count` values (1 for the scalar calls, 4 for the vector
    /// calls); enum values as numbers, BORDER_COLOR already as floats.
    GLenum texParameter(GLenum target, GLenum pname, const double* v, int count);
    /// glGetTexParameter: writes `*count` values to `out`; `isColor` tells the integer query
    /// to convert as a normalized colour.
    GLenum getTexParameter(GLenum target, GLenum pname, double* out, int* count,
                           bool* isColor) const;
    GLenum getTexLevelParameter(GLenum target, GLint level, GLenum pname, GLint* out) const;

    // Environment. @see GL 1.5 §3.8.13
    GLenum texEnv(GLenum target, GLenum pname, const double* v, int count);
    GLenum getTexEnv(GLenum target, GLenum pname, double* out, int* count, bool* isColor) const;

    /// glGet state owned here: GL_TEXTURE_BINDING_2D, GL_MAX_TEXTURE_SIZE. False for any
    /// other pname.
    bool get(GLenum pname, GLfloat* out) const;

  private:
    TextureObject* findObject(GLuint name);
    const TextureObject* findObject(GLuint name) const;
    TextureObject& bound() { return *findObject(boundName_); }
    const TextureObject& bound() const { return *findObject(boundName_); }
    void invalidate(TextureObject& t) { t.cacheValid = false; }
    /// GL 1.4 GENERATE_MIPMAP: rebuilds the levels above the base level by 2x2 box filter.
    void generateMipmaps(TextureObject& t);

    TextureObject default2D_;  ///< name 0
    std::unordered_map<GLuint, std::unique_ptr<TextureObject>> objects_;
    GLuint boundName_ = 0;  ///< GL_TEXTURE_BINDING_2D (by name: the manager stays movable)
    GLuint nextName_ = 1;
    TexEnvState env_;
    /// GL_PROXY_TEXTURE_2D level state (glGetTexLevelParameter of the proxy target).
    TexLevelInfo proxy_[MaxTextureLevel + 1];
};

}  // namespace sgl::gl
