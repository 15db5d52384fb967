// SPDX-License-Identifier: MIT
// Pixel transfer (GL 1.5 §3.6, §4.3): glPixelStore modes, unpacking client images for
// glTexImage2D / glTexSubImage2D and packing framebuffer pixels for glReadPixels (and texture
// images for glGetTexImage). Images are rows of `width` groups; row 0 is the first row in
// client memory (window row y0 for glReadPixels, texel row t = 0 for textures).
#pragma once

#include <GL/gl.h>

#include <cstddef>
#include <cstdint>

#include "math/vec.h"

namespace sgl::gl {

/// glPixelStore state of one direction (GL 1.5 table 6.20 defaults).
struct PixelStoreModes {
    GLint rowLength = 0, skipRows = 0, skipPixels = 0, alignment = 4;
    GLint imageHeight = 0, skipImages = 0;  ///< stored for queries; only 3D images use them
    bool swapBytes = false, lsbFirst = false;
};

struct PixelStore {
    PixelStoreModes pack, unpack;

    /// glPixelStore{i,f}: sets `pname` to `value` (booleans: value != 0; integers rounded to
    /// nearest). Returns the GL error (INVALID_ENUM, INVALID_VALUE) and changes nothing on
    /// error, else GL_NO_ERROR.
    GLenum set(GLenum pname, double value);
    /// glGet of a GL_PACK_* / GL_UNPACK_* pname; false when `pname` is not one of them.
    bool get(GLenum pname, GLfloat* out) const;
};

/// What a transfer is for: which formats are allowed.
enum class PixelUse { TexImage, ReadPixels, GetTexImage };

/// The GL error of a format/type pair (GL 1.5 §3.6.4 tables 3.5, 3.6, 3.8): INVALID_ENUM for
/// an unknown or unsupported format or type, INVALID_OPERATION for a packed type with a
/// format of the wrong number of components, else GL_NO_ERROR.
GLenum checkFormatType(GLenum format, GLenum type, PixelUse use);

/// Bytes from the client pointer to the end of the last group of a width x height image
/// (skips included), for copying or bounds reasoning. format/type must be valid.
size_t imageSpan(const PixelStoreModes& m, int width, int height, GLenum format, GLenum type);

/// Unpacks a client image to RGBA (GL 1.5 §3.6.4: components converted to float, integers
/// normalized, then "conversion to RGBA": missing R, G, B are 0, A is 1, luminance goes to
/// R, G and B). `out` holds width * height values; a null `pixels` gives (0, 0, 0, 0).
void unpackRGBA(const PixelStoreModes& m, int width, int height, GLenum format, GLenum type,
                const void* pixels, vec4* out);

/// Packs RGBA values (components in [0, 1] expected; clamped for normalized types) into
/// client memory in `format`/`type`. `luminanceIsSum`: L = clamp(R + G + B) as glReadPixels
/// does (GL 1.5 §4.3.2); otherwise L = R (glGetTexImage, §6.1.4).
void packRGBA(const PixelStoreModes& m, int width, int height, GLenum format, GLenum type,
              const vec4* in, bool luminanceIsSum, void* pixels);

/// Packs depth values for glReadPixels(GL_DEPTH_COMPONENT): `z` in [0, 1] for GL_FLOAT and
/// the signed types, `zUint` (the buffer's value scaled to 32 bits with its high bits
/// replicated, as Mesa unpacks Z16/Z24) for the unsigned integer types.
void packDepth(const PixelStoreModes& m, int width, int height, GLenum type, const double* z,
               const uint32_t* zUint, void* pixels);

}  // namespace sgl::gl
