// SPDX-License-Identifier: MIT
// Mesh files: Wavefront OBJ and (Geomview) OFF, read into and written from scene/mesh.h's
// Mesh (legacygl's meshio.js, with its crashes fixed). Every read error is an Error with a
// FileLoc (file:line[:col]); nothing here aborts on bad input. Callers: the demos, tests,
// the softgl command.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "scene/halfedge.h"
#include "scene/mesh.h"
#include "util/error.h"

namespace sgl {

/// Parses OBJ text. `name` is the file name used in error locations.
///
/// Reads `v x y z [w]` (w ignored) and `v x y z r g b` (vertex colours, a common extension;
/// vertices without colour get white when others have one), and `f` lines of >= 3 corners in
/// any of the forms i, i/j, i/j/k, i//k (only the position index i is used; negative i counts
/// back from the last vertex read). Tokens may be separated by any blanks; `#` starts a comment.
/// Ignored: vt, vn, vp, o, g, s, usemtl, mtllib, l, p and the free-form curve/surface
/// statements. Any other statement, a non-numeric or non-finite number, an index 0 or out of
/// range, or a face with < 3 corners is an error. Positive indices may refer to vertices
/// defined later in the file; they are checked at the end. Empty input gives an empty Mesh.
Result<Mesh> parseObj(std::string_view text, const std::string& name = "<obj>");

/// Parses OFF text. The header keyword is OFF, optionally prefixed (in this order) by ST
/// (texture coordinates, ignored), C (vertex colours: 3 or 4 components, floats in [0, 1] or
/// integers 0..255) and N (vertex normals), e.g. COFF, NOFF, CNOFF; comments (#) and blank
/// lines may appear anywhere. Then "nv nf [ne]" (ne ignored; may follow the keyword on the
/// same line), nv vertex lines and nf face lines "n i0 .. i(n-1) [colour]" with 0-based
/// indices (a face colour is ignored). Extra numbers after the expected ones on a vertex line
/// of a plain OFF are ignored. Errors: a missing or unsupported header (4OFF, nOFF, binary),
/// non-numeric tokens, negative counts, a file ending before the promised vertices and faces
/// (truncated), data after them (counts that don't match), faces with < 3 corners and
/// indices out of range.
Result<Mesh> parseOff(std::string_view text, const std::string& name = "<off>");

/// Reads a file with parseObj / parseOff; the error names the path.
Result<Mesh> readObj(const std::filesystem::path& path);
Result<Mesh> readOff(const std::filesystem::path& path);
/// Reads by extension (.obj or .off, any case); other extensions are an error.
Result<Mesh> readMesh(const std::filesystem::path& path);

/// OBJ text: "v x y z" (plus " r g b" when the mesh has colours; alpha is not written) and
/// 1-based "f" lines. Normals are not written. Floats use 9 significant digits, so
/// parseObj(formatObj(m)) gives m's positions back bit for bit.
std::string formatObj(const Mesh& mesh);
/// OFF text: the header OFF, COFF (RGBA floats), NOFF or CNOFF, then counts (ne = 0),
/// vertices and faces, 9 significant digits.
std::string formatOff(const Mesh& mesh);
/// Writes formatObj / formatOff to a file.
Status writeObj(const Mesh& mesh, const std::filesystem::path& path);
Status writeOff(const Mesh& mesh, const std::filesystem::path& path);
/// Writes by extension (.obj or .off).
Status writeMesh(const Mesh& mesh, const std::filesystem::path& path);

/// Reads a mesh file and builds its half-edge mesh (HalfedgeMesh::fromMesh): faces that are
/// not manifold or not consistently oriented are dropped and listed in warnings().
Result<HalfedgeMesh> readHalfedgeMesh(const std::filesystem::path& path);

}  // namespace sgl
