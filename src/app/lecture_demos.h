// SPDX-License-Identifier: MIT
// The lecture's demos (legacygl.js demo/*.html and the 2015 z-fighting / depth-range pages)
// as catalog entries, one function per entry, plus the pieces their tests check directly.
// lectureEntries() (catalog.h) lists them in gallery order.
// @see shared/reference/seed-systems.md §1.4
#pragma once

#include <filesystem>
#include <string>

#include "app/catalog.h"
#include "scene/halfedge.h"
#include "scene/mesh.h"

namespace sgl::lecture {

CatalogEntry hello2dEntry();
CatalogEntry hello3dEntry();
CatalogEntry displistEntry();
CatalogEntry zBufferEntry();
CatalogEntry zFightingEntry();
CatalogEntry depthRangeEntry();
CatalogEntry depthRangeLectureEntry();
CatalogEntry painterEntry();
CatalogEntry pick2dEntry();
CatalogEntry pick3dEntry();
CatalogEntry meshViewerEntry();
CatalogEntry quaternionEntry();
CatalogEntry quaternionInterpolationEntry();

/// z-buffer.html's depth view: grey c = 1 - 2n / (n + f - nz (f - n)) with nz the window depth
/// (ndc z + 1) / 2 of the fragment, n = zNear and f = zFar. The shader feeds window depth
/// into a formula meant for NDC depth; kept as written (white near, black at the far plane).
float zBufferDemoGrey(float windowDepth, float zNear, float zFar);

/// displist.html's triangle soup after `additions` presses of "Add Triangles": the first
/// batch has 2 (0 + 10) = 20 triangles and each press adds 2 (count + 10).
int displistTriangleCount(int additions);

/// What the meshviewer loaded and shows.
struct MeshViewerModel {
    HalfedgeMesh mesh;
    std::string source;  ///< the file read, or "built-in torus"
    std::string note;    ///< why the built-in mesh is shown, or empty
    int droppedFaces = 0;
};
/// The default mesh parameter: the closed Stanford bunny fetched by scripts/fetch_assets.sh.
constexpr const char* DefaultMeshPath = "assets/meshes/bunny00.off";
/// Loads `path` (OBJ or OFF) for the meshviewer. A relative path is tried against the working
/// directory and then against $SOFTGL_ASSETS_DIR (the folder that holds meshes/; a leading
/// "assets/" is dropped there). "builtin:torus" is the built-in mesh. When `path` is the
/// default and no file is found, the built-in torus is returned with a note; any other
/// missing or bad file is an error naming it.
Result<MeshViewerModel> loadMeshViewerModel(const std::string& path);

}  // namespace sgl::lecture
