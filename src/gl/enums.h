// SPDX-License-Identifier: MIT
// Small predicates on GL enums shared by the context's areas.
#pragma once

#include <GL/gl.h>

namespace sgl::gl {

/// GL_FRONT, GL_BACK or GL_FRONT_AND_BACK (glCullFace, glPolygonMode, glMaterial, ...).
inline bool isFaceEnum(GLenum f) { return f == GL_FRONT || f == GL_BACK || f == GL_FRONT_AND_BACK; }

/// A primitive mode of glBegin and the array draws: GL_POINTS (0) .. GL_POLYGON (9).
inline bool isPrimitiveMode(GLenum m) { return m <= GL_POLYGON; }

}  // namespace sgl::gl
