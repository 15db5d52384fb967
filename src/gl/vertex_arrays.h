// SPDX-License-Identifier: MIT
// Client vertex arrays and buffer objects (GL 1.5 §2.8, §2.9): the state behind
// glVertexPointer & co., glEnableClientState, glBindBuffer and glBufferData. The Context
// methods that set it and draw from it are in vertex_arrays.cpp.
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstdint>
#include <vector>

namespace sgl::gl {

/// One client array (GL 1.5 table 6.6-6.8 defaults: size 4, GL_FLOAT, stride 0, null).
struct ClientArray {
    bool enabled = false;
    GLint size = 4;
    GLenum type = GL_FLOAT;
    GLsizei stride = 0;  ///< bytes; 0 means tightly packed
    /// A client address, or an offset into `buffer` when buffer != 0.
    const void* pointer = nullptr;
    GLuint buffer = 0;  ///< GL_ARRAY_BUFFER_BINDING when the pointer was specified
    /// The buffer the pointer was relative to was deleted: the array has no storage left,
    /// so it is treated as disabled (GL leaves its use undefined; softgl never reads it).
    bool orphaned = false;
};

/// A buffer object's data store and state (GL 1.5 table 6.9).
struct BufferObject {
    std::vector<uint8_t> data;
    GLenum usage = GL_STATIC_DRAW;
    GLenum access = GL_READ_WRITE;
    bool mapped = false;
};

/// The client arrays of the fixed-function pipeline.
struct ClientArrays {
    ClientArray vertex, normal, color, texCoord, edgeFlag;

    std::array<ClientArray*, 5> all() { return {&vertex, &normal, &color, &texCoord, &edgeFlag}; }
};

}  // namespace sgl::gl
