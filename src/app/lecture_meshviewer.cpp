// SPDX-License-Identifier: MIT
// meshviewer.html: an OBJ/OFF mesh with flat colour or a matcap ("material") image looked up
// by the view-space normal, per-vertex / per-face / AUTO_NORMAL normals, edges (boundary
// edges red), normal lines, the bounding box and the vertex/face/edge counts. The default
// mesh is the closed Stanford bunny from scripts/fetch_assets.sh; metal1.png is not
// available, so the default matcap is a procedural metal.
// Where the original only displays triangle meshes correctly (it draws each face's corners as
// one TRIANGLES triple), polygons are fan-triangulated here, each triangle keeping the face's
// normal. Face-normal lines start at the true centroid (the 2020 copy's centroid is NaN).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "app/lecture_common.h"
#include "app/lecture_demos.h"
#include "app/lecture_text.h"
#include "io/mesh_io.h"
#include "math/transform.h"
#include "scene/bounding_box.h"
#include "util/image.h"
#include "util/string_printf.h"

namespace sgl::lecture {

namespace {

namespace fs = std::filesystem;

const vec4 White{1.0f, 1.0f, 1.0f, 1.0f};
const char* BuiltinTorus = "builtin:torus";

/// A torus (major radius 1, minor 0.4, 32 x 16 quads split into triangles) standing in for a
/// missing bunny: closed, genus 1 (V - E + F = 0). Its axis is tilted 60 degrees from +y
/// towards +z, so that the default camera (on +z) sees the hole.
Mesh builtinTorus() {
    Mesh m;
    const int nu = 32, nv = 16;
    const double tilt = PiD / 3.0;
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            const double u = 2.0 * PiD * i / nu, v = 2.0 * PiD * j / nv;
            const double r = 1.0 + 0.4 * std::cos(v);
            const double x = r * std::cos(u), y = 0.4 * std::sin(v), z = -r * std::sin(u);
            // Rotate about x by `tilt`.
            m.positions.push_back(vec3(float(x), float(y * std::cos(tilt) - z * std::sin(tilt)),
                                       float(y * std::sin(tilt) + z * std::cos(tilt))));
        }
    auto at = [&](int i, int j) { return uint32_t((i % nu) * nv + (j % nv)); };
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            m.addFace({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            m.addFace({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return m;
}

/// The file `path` names: as given (relative to the working directory), else under
/// $SOFTGL_ASSETS_DIR (with a leading "assets/" dropped). nullopt when neither exists.
std::optional<fs::path> resolveAsset(const std::string& path) {
    std::error_code ec;
    const fs::path p(path);
    if (fs::is_regular_file(p, ec)) return p;
    const char* dir = std::getenv("SOFTGL_ASSETS_DIR");
    if (!p.is_relative() || !dir || !*dir) return std::nullopt;
    fs::path rest;
    auto it = p.begin();
    if (it != p.end() && *it == "assets") ++it;
    for (; it != p.end(); ++it) rest /= *it;
    for (const fs::path& candidate : {fs::path(dir) / rest, fs::path(dir) / p})
        if (fs::is_regular_file(candidate, ec)) return candidate;
    return std::nullopt;
}

// ---------------------------------------------------------------------------------------
// The matcap

/// A procedural chrome-like matcap, 256 x 256, top row first (normal up = top of the image):
/// a bright sky and a dark ground reflected about a sharp horizon, a highlight from the upper
/// left and darker rims. Pixels outside the unit disc repeat its edge.
const Image& proceduralMatcap() {
    static const Image image = [] {
        const int n = 256;
        Image img(n, n);
        const vec3 light = normalize(vec3(-0.5f, 0.65f, 0.6f));
        for (int row = 0; row < n; ++row)
            for (int col = 0; col < n; ++col) {
                float u = (float(col) + 0.5f) / float(n) * 2.0f - 1.0f;
                float v = 1.0f - (float(row) + 0.5f) / float(n) * 2.0f;
                const float r = std::sqrt(u * u + v * v);
                if (r > 0.999f) {
                    u *= 0.999f / r;
                    v *= 0.999f / r;
                }
                const vec3 nrm(u, v, std::sqrt(std::max(0.0f, 1.0f - u * u - v * v)));
                // Mirror direction of the view ray (0, 0, -1) about the normal.
                const vec3 refl = reflect(vec3(0.0f, 0.0f, -1.0f), nrm);
                const float y = refl.y;
                float g;
                if (y > -0.05f)
                    g = 0.55f + 0.40f * std::min(1.0f, (y + 0.05f) / 0.7f);  // sky
                else
                    g = 0.30f - 0.22f * std::min(1.0f, (-0.05f - y) / 0.6f);  // ground
                const float spec = std::pow(std::max(0.0f, dot(refl, light)), 60.0f);
                const float rim = 1.0f - 0.45f * (1.0f - nrm.z) * (1.0f - nrm.z);
                const vec3 c = vec3(0.90f, 0.93f, 1.0f) * (g * rim) + vec3(spec * 0.9f);
                uint8_t* p = img.pixel(col, row);
                p[0] = floatToUnorm8(c.x);
                p[1] = floatToUnorm8(c.y);
                p[2] = floatToUnorm8(c.z);
                p[3] = 255;
            }
        return img;
    }();
    return image;
}

/// texture2D with LINEAR filtering and CLAMP_TO_EDGE; t = 0 is the image's first (top) row,
/// as WebGL uploads an image without UNPACK_FLIP_Y.
vec4 sampleBilinear(const Image& img, float s, float t) {
    const float x = s * float(img.width) - 0.5f, y = t * float(img.height) - 0.5f;
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    const float fx = x - float(x0), fy = y - float(y0);
    auto texel = [&](int xi, int yi) {
        xi = std::clamp(xi, 0, img.width - 1);
        yi = std::clamp(yi, 0, img.height - 1);
        const uint8_t* p = img.pixel(xi, yi);
        return vec4(float(p[0]), float(p[1]), float(p[2]), float(p[3])) / 255.0f;
    };
    const vec4 top = texel(x0, y0) * (1.0f - fx) + texel(x0 + 1, y0) * fx;
    const vec4 bottom = texel(x0, y0 + 1) * (1.0f - fx) + texel(x0 + 1, y0 + 1) * fx;
    return top * (1.0f - fy) + bottom * fy;
}

/// meshviewer.html's shader: v_normal = u_normalMatrix * a_normal; with u_use_material == 1,
/// n = normalize(v_normal), n.y *= -1, colour = texture2D(u_texture, n.xy * 0.45 + 0.5);
/// otherwise the vertex colour. The texture is the image bound to unit 0.
class MatcapShader final : public LegacyShader {
  public:
    const Image* texture = nullptr;  ///< unit 0; the caller keeps it alive

    void bind(const UniformBlock& u, const AttributeSlots& slots) override {
        clipFromObject_ = u.get("projectionMatrix", mat4()) * u.get("modelviewMatrix", mat4());
        eyeNormalFromObject_ = u.get("normalMatrix", mat3());
        useMaterial_ = u.get("use_material", 0) == 1;
        colorSlot_ = slots.find("color");
        normalSlot_ = slots.find("normal");
    }
    VaryingLayout layout() const override {
        VaryingLayout l;
        l.count = 6;
        return l;
    }
    void vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const override {
        vec4 p = in.attrib[0].fetch(index);
        p.w = 1.0f;
        out.gl_Position = clipFromObject_ * p;
        out.gl_PointSize = 5.0f;
        const vec4 c =
            colorSlot_ >= 0 ? in.attrib[size_t(colorSlot_)].fetch(index) : vec4(0, 0, 0, 1);
        const vec3 n =
            normalSlot_ >= 0 ? vec3(in.attrib[size_t(normalSlot_)].fetch(index)) : vec3(0.0f);
        const vec3 nEye = eyeNormalFromObject_ * n;
        for (int k = 0; k < 3; ++k) {
            out.varyings[k] = c[k];
            out.varyings[3 + k] = nEye[k];
        }
    }
    void fragment(FragmentQuad& quad) const override {
        for (int i = 0; i < 4; ++i) {
            if (!useMaterial_) {
                quad.gl_FragColor[i] = vec4(quad.varying3(0, i), 1.0f);
                continue;
            }
            vec3 n = quad.varying3(3, i);
            const float len = length(n);
            n = len > 0.0f ? n / len : vec3(0, 0, 1);
            n.y *= -1.0f;
            const vec2 tc = n.xy() * 0.45f + vec2(0.5f, 0.5f);
            quad.gl_FragColor[i] = texture ? sampleBilinear(*texture, tc.x, tc.y) : vec4(1.0f);
        }
    }

  private:
    mat4 clipFromObject_;
    mat3 eyeNormalFromObject_;
    bool useMaterial_ = false;
    int colorSlot_ = -1, normalSlot_ = -1;
};

Status renderMeshViewer(Framebuffer& fb, const Params& params) {
    Result<MeshViewerModel> model = loadMeshViewerModel(params.getText("mesh"));
    if (!model) return model.error();
    const HalfedgeMesh& mesh = model->mesh;
    const std::string& normals = params.getText("normals");

    // The material image.
    Image loaded;
    const Image* matcap = &proceduralMatcap();
    if (const std::string& path = params.getText("matcap"); !path.empty()) {
        Result<Image> img = readPng(path);
        if (!img) return img.error();
        if (img->width <= 0 || img->height <= 0) return Error(path + ": empty image");
        loaded = std::move(*img);
        matcap = &loaded;
    }

    // Camera: centred on the bounding box, 2 diagonals away along +z; near 1% of the
    // distance, far 10^4 near. yaw/pitch stand in for the trackball.
    BoundingBox box;
    for (const HalfedgeMesh::Vertex& v : mesh.vertices()) box.extend(v.point);
    const vec3 center = box.center();
    const float diag = box.diagonalNorm() > 0.0f ? box.diagonalNorm() : 1.0f;
    const mat4 turn = rotateDegrees(float(params.getFloat("yaw")), vec3(0, 1, 0)) *
                      rotateDegrees(-float(params.getFloat("pitch")), vec3(1, 0, 0));
    const float distance = float(params.getFloat("zoom")) * diag;
    const vec3 eye = center + vec3(turn * vec4(0.0f, 0.0f, distance, 0.0f));
    const vec3 up = vec3(turn * vec4(0.0f, 1.0f, 0.0f, 0.0f));
    const float zNear = 0.01f * distance, zFar = zNear * 1e4f;

    auto shaderOwner = std::make_unique<MatcapShader>();
    shaderOwner->texture = matcap;
    LegacyGL gl(fb, std::move(shaderOwner));
    Uniform& mv = gl.addUniform("modelviewMatrix", UniformType::Mat4);
    gl.addUniform("projectionMatrix", UniformType::Mat4).as<mat4>() =
        perspectiveRadians(DemoFovyRadians, float(fb.width()) / float(fb.height()), zNear, zFar);
    gl.addUniform("normalMatrix", UniformType::Mat3);
    gl.addUniform("texture", UniformType::Int);
    Uniform& useMaterial = gl.addUniform("use_material", UniformType::Int);
    gl.addVertexAttribute("color", 3);
    gl.addVertexAttribute("normal", 3);
    DisplistWrapper facesList = gl.displistWrapper("faces");
    DisplistWrapper edgesList = gl.displistWrapper("edges");
    DisplistWrapper normalsList = gl.displistWrapper("normals");
    gl.enable(LegacyGL::Cap::DepthTest);
    gl.enable(LegacyGL::Cap::PolygonOffsetFill);
    gl.polygonOffset(1.0f, 1.0f);
    gl.clearColor(White);
    gl.clear(true, true);

    mv.as<mat4>() = lookAt(eye, center, up);
    const std::optional<mat3> nm = normalMatrix(mv.as<mat4>());
    gl.uniform("normalMatrix").as<mat3>() = nm ? *nm : mat3();

    // Bounding box: the unit wire cube scaled to the box.
    mv.push();
    mv.as<mat4>() = mv.as<mat4>() * translate(center) * scale(box.diagonal());
    gl.color(0.5f, 0.5f, 0.5f);
    drawGeometry(gl, drawutil::cube(drawutil::DrawMode::Line, 1.0f));
    gl.popUniform("modelviewMatrix");

    // Faces.
    useMaterial.push();
    useMaterial.as<int>() = params.getBool("flat") ? 0 : 1;
    facesList.draw([&] {
        gl.color(DemoBlue);
        if (normals == "auto") gl.enable(LegacyGL::Cap::AutoNormal);
        gl.begin(LegacyGL::Mode::Triangles);
        for (int f = 0; f < mesh.numFaces(); ++f) {
            gl.normal(mesh.face(f).normal);
            const std::vector<int> corners = mesh.faceVertices(f);
            for (std::size_t k = 1; k + 1 < corners.size(); ++k)
                for (int v : {corners[0], corners[k], corners[k + 1]}) {
                    if (normals == "vertex") gl.normal(mesh.vertex(v).normal);
                    gl.vertex(mesh.vertex(v).point);
                }
        }
        gl.end();
        gl.disable(LegacyGL::Cap::AutoNormal);
    });
    gl.popUniform("use_material");

    // Edges: boundary red, others dark blue.
    if (params.getBool("edges")) {
        edgesList.draw([&] {
            gl.begin(LegacyGL::Mode::Lines);
            for (int e = 0; e < mesh.numEdges(); ++e) {
                if (mesh.isBoundaryEdge(e))
                    gl.color(1, 0, 0);
                else
                    gl.color(0, 0.2f, 0.5f);
                const auto [a, b] = mesh.edgeVertices(e);
                gl.vertex(mesh.vertex(a).point);
                gl.vertex(mesh.vertex(b).point);
            }
            gl.end();
        });
    }

    // Normals: vertex normals brown, face normals green, 1% of the diagonal long.
    if (params.getBool("show-normals")) {
        normalsList.draw([&] {
            const float s = diag * 0.01f;
            gl.begin(LegacyGL::Mode::Lines);
            gl.color(0.6f, 0.3f, 0.0f);
            for (const HalfedgeMesh::Vertex& v : mesh.vertices()) {
                gl.vertex(v.point);
                gl.vertex(v.point + v.normal * s);
            }
            gl.color(0.0f, 0.6f, 0.3f);
            for (int f = 0; f < mesh.numFaces(); ++f) {
                const vec3 p = mesh.centroid(f);
                gl.vertex(p);
                gl.vertex(p + mesh.face(f).normal * s);
            }
            gl.end();
        });
    }
    if (Status st = gl.status(); !st) return st;

    // Statistics, as the page lists them next to the canvas.
    const int ts = textScaleFor(fb.height());
    std::string text = stringPrintf("%s\n%d VERTICES\n%d FACES\n%d EDGES",
                                    fs::path(model->source).filename().string().c_str(),
                                    mesh.numVertices(), mesh.numFaces(), mesh.numEdges());
    if (model->droppedFaces > 0) text += stringPrintf("\n%d FACES DROPPED", model->droppedFaces);
    drawText(fb, 4 * ts, 4 * ts, text, vec3(0.0f), ts);
    if (!model->note.empty())
        drawText(fb, 4 * ts, fb.height() - 12 * ts, model->note, vec3(0.8f, 0.0f, 0.0f), ts);
    return Ok{};
}

}  // namespace

Result<MeshViewerModel> loadMeshViewerModel(const std::string& path) {
    MeshViewerModel model;
    Mesh mesh;
    if (path == BuiltinTorus) {
        mesh = builtinTorus();
        model.source = "built-in torus";
    } else if (const std::optional<fs::path> file = resolveAsset(path)) {
        Result<Mesh> read = readMesh(*file);
        if (!read) return read.error();
        mesh = std::move(*read);
        model.source = file->string();
    } else if (path == DefaultMeshPath) {
        static bool warned = false;  // once per process
        if (!warned) {
            std::fprintf(stderr,
                         "meshviewer: %s not found (run scripts/fetch_assets.sh, or set "
                         "SOFTGL_ASSETS_DIR); showing the built-in torus\n",
                         DefaultMeshPath);
            warned = true;
        }
        mesh = builtinTorus();
        model.source = "built-in torus";
        model.note = "BUNNY NOT FOUND: RUN SCRIPTS/FETCH_ASSETS.SH";
    } else {
        return Error(FileLoc{path, 0, 0},
                     "no such mesh file (relative paths are tried in the "
                     "working directory and in $SOFTGL_ASSETS_DIR)");
    }
    if (mesh.faceCount() == 0) return Error(FileLoc{model.source, 0, 0}, "the mesh has no faces");
    model.mesh = HalfedgeMesh::fromMesh(mesh, true);
    model.droppedFaces = int(model.mesh.warnings().size());
    return model;
}

CatalogEntry meshViewerEntry() {
    CatalogEntry e =
        lectureEntry("meshviewer", "Mesh viewer",
                     "An OBJ/OFF mesh (default: the closed Stanford bunny) shaded by a metal "
                     "matcap looked up with the view-space normal, with its edges, bounding box "
                     "and vertex/face/edge counts.");
    e.goldenSettings = {{"mesh", "builtin:torus"}};  // the bunny is a fetched asset
    e.params.push_back(textParam("mesh",
                                 "OBJ or OFF file (relative: working directory, then "
                                 "$SOFTGL_ASSETS_DIR); builtin:torus for the built-in mesh",
                                 DefaultMeshPath));
    e.params.push_back(choiceParam("normals",
                                   "per-vertex, per-face, or per-face computed by "
                                   "AUTO_NORMAL",
                                   "face", {"vertex", "face", "auto"}));
    e.params.push_back(
        textParam("matcap", "PNG used as the matcap; empty: a procedural metal", ""));
    e.params.push_back(
        boolParam("flat", "'Use Flat Shading': the flat colour instead of the matcap", false));
    e.params.push_back(
        boolParam("edges", "'Show Edges': boundary edges red, others dark blue", true));
    e.params.push_back(boolParam("show-normals",
                                 "'Show Normals': vertex normals brown, face "
                                 "normals green, 1% of the box diagonal",
                                 false));
    e.params.push_back(floatParam("yaw",
                                  "camera turned about the vertical through the box "
                                  "centre, degrees (the trackball)",
                                  0.0, -360.0, 360.0));
    e.params.push_back(
        floatParam("pitch", "camera raised above the box centre, degrees", 0.0, -89.0, 89.0));
    e.params.push_back(floatParam("zoom", "camera distance in box diagonals", 2.0, 0.05, 100.0));
    e.render = renderMeshViewer;
    return e;
}

}  // namespace sgl::lecture
