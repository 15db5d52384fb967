// SPDX-License-Identifier: MIT
// Pixel transfer (GL 1.5 §3.6, §4.3): glPixelStore modes, unpacking client images for
// glTexImage2D / glTexSubImage2D and packing framebuffer pixels for glReadPixels.
// SKELETON (issue #4): being written.
#pragma once

#include <GL/gl.h>

namespace sgl::gl {

/// glPixelStore state of one direction (GL 1.5 table 6.20 defaults).
struct PixelStoreModes {
    GLint rowLength = 0, skipRows = 0, skipPixels = 0, alignment = 4;
    bool swapBytes = false, lsbFirst = false;
};

struct PixelStore {
    PixelStoreModes pack, unpack;
};

}  // namespace sgl::gl
