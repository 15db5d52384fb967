// SPDX-License-Identifier: MIT
// softgl against Mesa's OSMesa (llvmpipe): the same scenes rendered through both
// (osmesa_renderer.h, softgl_renderer.h) and compared pixel by pixel. Each test's tolerance
// and its reason come from tests/mesa/expectations.txt; the llvmpipe rules softgl follows,
// and the three it deliberately does not (polygon-offset unit, 8-bit integer blending, a
// 32-bit depth request giving 24 bits), are named there. On failure the first failing scene
// is written to mesa_diff/<test>_{mesa,softgl,diff}.png under the working directory.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "math/transform.h"
#include "osmesa_renderer.h"
#include "softgl_renderer.h"
#include "util/image.h"
#include "util/string_printf.h"

namespace sgl::mesatest {
namespace {

// ---------------------------------------------------------------------------------------
// Expectations file

struct Expectation {
    double tolerance = 0.0;
    std::string unit;  ///< what the tolerance counts: pixels, channel, depth, lines
    std::string reason;
};

std::string sourceDir() {
    if (const char* env = std::getenv("SOFTGL_SOURCE_DIR"); env && *env) return env;
    return SOFTGL_SOURCE_DIR;
}

// Parses "name tolerance unit reason..." lines; '#' starts a comment line.
const std::map<std::string, Expectation>& expectations() {
    static const std::map<std::string, Expectation> table = [] {
        std::map<std::string, Expectation> t;
        const std::string path = sourceDir() + "/tests/mesa/expectations.txt";
        std::ifstream in(path);
        EXPECT_TRUE(in.good()) << "cannot open " << path;
        std::string line;
        int lineNo = 0;
        while (std::getline(in, line)) {
            ++lineNo;
            const size_t first = line.find_first_not_of(" \t");
            if (first == std::string::npos || line[first] == '#') continue;
            std::istringstream s(line);
            std::string name;
            Expectation e;
            s >> name >> e.tolerance >> e.unit;
            std::getline(s, e.reason);
            e.reason.erase(0, std::min(e.reason.find_first_not_of(" \t"), e.reason.size()));
            EXPECT_FALSE(s.fail() || e.unit.empty() || e.reason.empty())
                << path << ":" << lineNo << ": want 'name tolerance unit reason'";
            EXPECT_EQ(t.count(name), 0u) << path << ":" << lineNo << ": duplicate " << name;
            t[name] = e;
        }
        return t;
    }();
    return table;
}

// The expectation `name`, which must count `unit`.
Expectation expectation(const std::string& name, const std::string& unit) {
    const auto& t = expectations();
    auto it = t.find(name);
    if (it == t.end()) {
        ADD_FAILURE() << "tests/mesa/expectations.txt has no line for " << name;
        return {0.0, unit, "(missing)"};
    }
    EXPECT_EQ(it->second.unit, unit) << "expectation " << name << " has the wrong unit";
    std::printf("[expect] %s: tolerance %g %s (%s)\n", name.c_str(), it->second.tolerance,
                unit.c_str(), it->second.reason.c_str());
    return it->second;
}

// ---------------------------------------------------------------------------------------
// Rendering both ways

OsMesaRenderer& mesa() {
    static OsMesaRenderer r;
    return r;
}
SoftglRenderer& softgl() {
    static SoftglRenderer r;
    return r;
}

struct Rendered {
    RenderResult mesa, softgl;
};

// Renders `scene` through both; false (after recording a failure) when either fails.
bool renderBoth(const Scene& scene, Rendered& out) {
    Result<RenderResult> m = mesa().render(scene);
    if (!m) {
        ADD_FAILURE() << "OSMesa: " << m.error().toString();
        return false;
    }
    Result<RenderResult> s = softgl().render(scene);
    if (!s) {
        ADD_FAILURE() << "softgl: " << s.error().toString();
        return false;
    }
    out.mesa = std::move(*m);
    out.softgl = std::move(*s);
    return true;
}

// Window position (pixels, window depth in [0, 1]) to clip coordinates with w = 1, for an
// identity-matrix draw into a w x h framebuffer. For power-of-two sizes and positions on the
// 1/256 grid this is exact in float, and so is the viewport transform back (in Mesa's float
// arithmetic and softgl's double), so both renderers snap the very same fixed-point values.
vec4 clipFromWindow(double x, double y, double z, int w, int h) {
    return vec4(float(x * 2.0 / w - 1.0), float(y * 2.0 / h - 1.0), float(z * 2.0 - 1.0), 1.0f);
}

struct WinVertex {
    double x, y, z = 0.5;
    vec4 color{1, 1, 1, 1};
};

SceneDraw drawOf(Topology topology, const std::vector<WinVertex>& v, int w, int h) {
    SceneDraw d;
    d.topology = topology;
    for (const WinVertex& p : v)
        d.vertices.push_back({clipFromWindow(p.x, p.y, p.z, w, h), p.color});
    return d;
}

// ---------------------------------------------------------------------------------------
// Comparison

/// Per-pixel verdict of a comparison: the largest channel difference, and whether the
/// pixel is excused (a documented ambiguity, e.g. a depth tie).
struct PixelDiff {
    int x, y;
    int maxChannel;
};

struct Comparison {
    int pixelsOver = 0;       ///< pixels with a channel difference above the tolerance, not excused
    int pixelsExcused = 0;    ///< pixels above the tolerance but excused
    int pixelsDiffering = 0;  ///< pixels with any difference at all
    int maxChannel = 0;       ///< largest channel difference over non-excused pixels
    std::vector<PixelDiff> over;  ///< the first few of pixelsOver
};

using ExcuseFn = std::function<bool(int x, int y)>;

Comparison compare(const RenderResult& a, const RenderResult& b, int channelTol,
                   const ExcuseFn& excused = {}) {
    Comparison c;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            int m = 0;
            for (int k = 0; k < 4; ++k)
                m = std::max(m, std::abs(int(a.pixel(x, y)[k]) - int(b.pixel(x, y)[k])));
            if (m == 0) continue;
            ++c.pixelsDiffering;
            const bool isExcused = m > channelTol && excused && excused(x, y);
            if (isExcused) {
                ++c.pixelsExcused;
                continue;
            }
            c.maxChannel = std::max(c.maxChannel, m);
            if (m > channelTol) {
                ++c.pixelsOver;
                if (c.over.size() < 8) c.over.push_back({x, y, m});
            }
        }
    }
    return c;
}

std::string rgbaString(const uint8_t* p) {
    return stringPrintf("(%d,%d,%d,%d)", p[0], p[1], p[2], p[3]);
}

std::string describeScene(const Scene& s) {
    std::string out = stringPrintf("scene %dx%d depth%d:", s.width, s.height, s.depthBits);
    for (const SceneDraw& d : s.draws) {
        out += stringPrintf("\n  draw topology=%d lineWidth=%g pointSize=%g:", int(d.topology),
                            d.lineWidth, d.pointSize);
        for (size_t i = 0; i < d.vertices.size(); ++i) {
            if (i == 9) {
                out += stringPrintf(" ... (%zu vertices)", d.vertices.size());
                break;
            }
            const SceneVertex& v = d.vertices[i];
            // Back to window coordinates for reading (exact for identity-matrix draws).
            const float wx = (v.position.x / v.position.w + 1.0f) * 0.5f * float(s.width);
            const float wy = (v.position.y / v.position.w + 1.0f) * 0.5f * float(s.height);
            out += stringPrintf(" [clip %.6g %.6g %.6g %.6g | win %.6f %.6f]", v.position.x,
                                v.position.y, v.position.z, v.position.w, wx, wy);
        }
    }
    return out;
}

// Writes mesa_diff/<name>_{mesa,softgl,diff}.png: the diff is red where a pixel is over the
// tolerance, yellow where excused, and a dimmed copy of Mesa's image elsewhere.
void saveImages(const std::string& name, const Rendered& r, int channelTol,
                const ExcuseFn& excused) {
    std::filesystem::create_directories("mesa_diff");
    const std::string base = "mesa_diff/" + name;
    Image diff = r.mesa.toImage();
    for (int y = 0; y < r.mesa.height; ++y) {
        for (int x = 0; x < r.mesa.width; ++x) {
            int m = 0;
            for (int k = 0; k < 4; ++k)
                m = std::max(m,
                             std::abs(int(r.mesa.pixel(x, y)[k]) - int(r.softgl.pixel(x, y)[k])));
            uint8_t* p = diff.pixel(x, r.mesa.height - 1 - y);
            if (m > channelTol) {
                const bool ex = excused && excused(x, y);
                p[0] = 255;
                p[1] = ex ? 255 : 0;
                p[2] = 0;
            } else {
                for (int k = 0; k < 3; ++k) p[k] = uint8_t(p[k] / 4);
            }
            p[3] = 255;
        }
    }
    for (auto [suffix, img] : {std::pair<const char*, Image>{"_mesa.png", r.mesa.toImage()},
                               {"_softgl.png", r.softgl.toImage()},
                               {"_diff.png", diff}}) {
        Status st = writePng(base + suffix, img);
        if (!st) ADD_FAILURE() << st.error().toString();
    }
    std::printf("[images] %s_{mesa,softgl,diff}.png written under %s\n", base.c_str(),
                std::filesystem::current_path().c_str());
}

/// Running totals over the scenes of one test, keeping the first failing scene's details.
struct Tally {
    std::string name;
    int channelTol = 0;
    int scenes = 0;
    int scenesFailing = 0;
    long pixelsOver = 0, pixelsExcused = 0, pixelsDiffering = 0;
    int maxChannel = 0;
    bool saved = false;

    Tally(std::string n, int tol) : name(std::move(n)), channelTol(tol) {}

    /// Adds one scene; on its first failure prints the scene and mismatches and saves images.
    void add(const Scene& scene, const Rendered& r, const ExcuseFn& excused = {}) {
        const Comparison c = compare(r.mesa, r.softgl, channelTol, excused);
        ++scenes;
        pixelsOver += c.pixelsOver;
        pixelsExcused += c.pixelsExcused;
        pixelsDiffering += c.pixelsDiffering;
        maxChannel = std::max(maxChannel, c.maxChannel);
        if (c.pixelsOver == 0) return;
        ++scenesFailing;
        if (scenesFailing <= 3) {
            std::string msg =
                stringPrintf("%s: scene %d: %d pixels over tolerance %d\n%s\n", name.c_str(),
                             scenes - 1, c.pixelsOver, channelTol, describeScene(scene).c_str());
            for (const PixelDiff& d : c.over)
                msg += stringPrintf("  pixel (%d,%d): mesa %s softgl %s\n", d.x, d.y,
                                    rgbaString(r.mesa.pixel(d.x, d.y)).c_str(),
                                    rgbaString(r.softgl.pixel(d.x, d.y)).c_str());
            std::printf("%s", msg.c_str());
        }
        if (!saved) {
            saveImages(name, r, channelTol, excused);
            saved = true;
        }
    }

    void print() const {
        std::printf(
            "[result] %s: %d scenes, %d failing; pixels over tolerance %ld, excused %ld, "
            "differing at all %ld; max channel difference (not excused) %d\n",
            name.c_str(), scenes, scenesFailing, pixelsOver, pixelsExcused, pixelsDiffering,
            maxChannel);
    }
};

// ---------------------------------------------------------------------------------------
// Where a documented difference may change a pixel

double distanceToSegment(double px, double py, double ax, double ay, double bx, double by) {
    const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
    double t = len2 > 0.0 ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    return std::hypot(px - (ax + t * dx), py - (ay + t * dy));
}

/// The vertex triples a triangle topology assembles (GL 4.6 §10.1.8-10.1.10).
std::vector<std::array<size_t, 3>> triangleIndices(Topology t, size_t n) {
    std::vector<std::array<size_t, 3>> out;
    if (t == Topology::Triangles)
        for (size_t i = 0; i + 2 < n; i += 3) out.push_back({i, i + 1, i + 2});
    if (t == Topology::TriangleStrip)
        for (size_t i = 0; i + 2 < n; ++i)
            out.push_back(i % 2 ? std::array<size_t, 3>{i + 1, i, i + 2}
                                : std::array<size_t, 3>{i, i + 1, i + 2});
    if (t == Topology::TriangleFan)
        for (size_t i = 1; i + 1 < n; ++i) out.push_back({0, i, i + 1});
    return out;
}

/// Clip-space position of a scene vertex, in double.
dvec4 clipPosition(const SceneDraw& d, const SceneVertex& v) {
    const dvec4 p(v.position);
    auto apply = [](const mat4& m, const dvec4& q) {
        dvec4 r(0.0);
        for (int c = 0; c < 4; ++c)
            for (int k = 0; k < 4; ++k) r[k] += double(m[c][k]) * q[c];
        return r;
    };
    return apply(d.clipFromEye, apply(d.eyeFromObject, p));
}

/// Pixels whose centre lies within `delta` pixels of a filled triangle's edge that Mesa may
/// have moved: one with an end outside the viewport (llvmpipe clips x and y at the viewport
/// in float, without a guard band, so the new vertices are off the 1/256 grid, while softgl's
/// guard band keeps the original edge) or one made by near-plane clipping. With `allEdges`,
/// every edge counts (for draws whose vertices go through a float projection in Mesa).
std::vector<uint8_t> nearMovedEdges(const Scene& s, double delta, bool allEdges) {
    std::vector<uint8_t> mask(size_t(s.width) * size_t(s.height), 0);
    struct P {
        dvec4 c;
        bool made;  ///< created by clipping
    };
    for (const SceneDraw& d : s.draws) {
        for (const auto& tri : triangleIndices(d.topology, d.vertices.size())) {
            // Clip against the near plane z >= -w (GL 4.6 §13.7), in double.
            std::vector<P> poly, out;
            for (size_t i : tri) poly.push_back({clipPosition(d, d.vertices[i]), false});
            for (size_t i = 0; i < poly.size(); ++i) {
                const P& a = poly[i];
                const P& b = poly[(i + 1) % poly.size()];
                const double da = a.c.z + a.c.w, db = b.c.z + b.c.w;
                if (da >= 0) out.push_back(a);
                if ((da >= 0) != (db >= 0)) {
                    const double t = da / (da - db);
                    out.push_back({a.c + (b.c - a.c) * t, true});
                }
            }
            std::vector<dvec2> w;
            for (const P& q : out)
                w.push_back({(q.c.x / q.c.w + 1.0) * 0.5 * s.width,
                             (q.c.y / q.c.w + 1.0) * 0.5 * s.height});
            auto outside = [&](const dvec2& v) {
                return v.x < 0 || v.x > s.width || v.y < 0 || v.y > s.height;
            };
            for (size_t i = 0; i < w.size(); ++i) {
                const size_t j = (i + 1) % w.size();
                const bool moved =
                    allEdges || out[i].made || out[j].made || outside(w[i]) || outside(w[j]);
                if (!moved) continue;
                const int x0 = std::max(0, int(std::floor(std::min(w[i].x, w[j].x) - delta - 1)));
                const int x1 =
                    std::min(s.width - 1, int(std::ceil(std::max(w[i].x, w[j].x) + delta + 1)));
                const int y0 = std::max(0, int(std::floor(std::min(w[i].y, w[j].y) - delta - 1)));
                const int y1 =
                    std::min(s.height - 1, int(std::ceil(std::max(w[i].y, w[j].y) + delta + 1)));
                for (int y = y0; y <= y1; ++y)
                    for (int x = x0; x <= x1; ++x)
                        if (distanceToSegment(x + 0.5, y + 0.5, w[i].x, w[i].y, w[j].x, w[j].y) <=
                            delta)
                            mask[size_t(y) * size_t(s.width) + size_t(x)] = 1;
            }
        }
    }
    return mask;
}

ExcuseFn maskExcuse(const std::vector<uint8_t>& mask, int width) {
    return
        [&mask, width](int x, int y) { return mask[size_t(y) * size_t(width) + size_t(x)] != 0; };
}

/// How far Mesa's clipped vertices can move an edge: the new vertex is snapped to 1/256 in
/// each axis, and float intersection error is far below that.
constexpr double ClippedEdgeSlack = 2.0 / 256.0;

/// One line segment in window coordinates and its width, pixels.
struct Segment {
    double x0, y0, x1, y1;
    float width;
};

/// Why a pixel's coverage by a set of lines may differ between Mesa and softgl.
enum class LineCase {
    End,       ///< in the first or last major-axis column (row) of a segment: diamond exit
    ExactTie,  ///< a band edge (line +- width/2 along the minor axis) passes exactly
               ///< through the pixel centre
    NearTie,   ///< ... within 1/256 pixel of it (Mesa moves and re-snaps the endpoints)
    Unexplained,
};

LineCase explainLinePixel(const std::vector<Segment>& segs, int x, int y) {
    LineCase best = LineCase::Unexplained;
    for (const Segment& s : segs) {
        const bool xMajor = std::abs(s.x1 - s.x0) >= std::abs(s.y1 - s.y0);
        const double m0 = xMajor ? s.x0 : s.y0, m1 = xMajor ? s.x1 : s.y1;
        const double n0 = xMajor ? s.y0 : s.x0, n1 = xMajor ? s.y1 : s.x1;
        if (m0 == m1) continue;
        const int i = xMajor ? x : y, j = xMajor ? y : x;
        const int iLo = int(std::floor(std::min(m0, m1))), iHi = int(std::floor(std::max(m0, m1)));
        if (i < iLo - 1 || i > iHi + 1) continue;
        // Minor coordinate of the segment's line at this column's centre, and the band.
        const double n = n0 + (i + 0.5 - m0) * (n1 - n0) / (m1 - m0);
        const double halfW = std::max(1.0, std::floor(double(s.width) + 0.5)) * 0.5;
        const double centre = j + 0.5;
        if (std::abs(centre - n) > halfW + 1.0) continue;  // not near this segment at all
        if (i - iLo <= 1 || iHi - i <= 1) return LineCase::End;
        const double d = std::min(std::abs(centre - (n - halfW)), std::abs(centre - (n + halfW)));
        if (d < 1e-9)
            best = LineCase::ExactTie;
        else if (d <= 1.0 / 256.0 + 1e-9 && best != LineCase::ExactTie)
            best = LineCase::NearTie;
    }
    return best;
}

// ---------------------------------------------------------------------------------------
// Random scene pieces

class Rng {
public:
    explicit Rng(uint32_t seed) : g_(seed) {}
    /// Uniform integer in [lo, hi].
    int uniformInt(int lo, int hi) { return lo + int(g_() % uint32_t(hi - lo + 1)); }
    /// Uniform double in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * (double(g_()) / 4294967296.0); }
    /// A value on the 1/256 sub-pixel grid in [lo, hi).
    double grid(double lo, double hi) { return std::floor(uniform(lo, hi) * 256.0) / 256.0; }
    vec4 color(float alpha = 1.0f) {
        return vec4(float(uniformInt(0, 255)) / 255.0f, float(uniformInt(0, 255)) / 255.0f,
                    float(uniformInt(0, 255)) / 255.0f, alpha);
    }

private:
    std::mt19937 g_;
};

double area2(const WinVertex& a, const WinVertex& b, const WinVertex& c) {
    return (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
}

// A random triangle on the 1/256 grid of a size x size framebuffer, of kind `kind`
// (0 ordinary, 1 tiny, 2 huge, 3 sliver, 4 pixel-centre vertices, 5 axis-aligned edges,
// 6 inside the viewport, 7 snapping ties), in random winding.
std::vector<WinVertex> randomTriangle(Rng& rng, int kind, int size) {
    const double s = size;
    std::vector<WinVertex> v(3);
    switch (kind) {
        case 0:
            for (auto& p : v) p = {rng.grid(-8, s + 8), rng.grid(-8, s + 8)};
            break;
        case 6:
            for (auto& p : v) p = {rng.grid(0, s), rng.grid(0, s)};
            break;
        case 7:
            // Halfway between sub-pixel steps: both snap ties to even.
            for (auto& p : v) p = {rng.grid(0, s) + 0.5 / 256.0, rng.grid(0, s) + 0.5 / 256.0};
            break;
        case 1: {
            const double cx = rng.grid(2, s - 2), cy = rng.grid(2, s - 2);
            for (auto& p : v) p = {cx + rng.grid(-1.5, 1.5), cy + rng.grid(-1.5, 1.5)};
            break;
        }
        case 2:
            for (auto& p : v) p = {rng.grid(-3 * s, 4 * s), rng.grid(-3 * s, 4 * s)};
            break;
        case 3: {
            // Two far vertices and a third a few sub-pixels off the line between them.
            v[0] = {rng.grid(-4, s + 4), rng.grid(-4, s + 4)};
            v[1] = {rng.grid(-4, s + 4), rng.grid(-4, s + 4)};
            const double t = rng.uniform(0.1, 0.9);
            v[2] = {std::round((v[0].x + t * (v[1].x - v[0].x)) * 256.0) / 256.0 +
                        rng.uniformInt(-6, 6) / 256.0,
                    std::round((v[0].y + t * (v[1].y - v[0].y)) * 256.0) / 256.0 +
                        rng.uniformInt(-6, 6) / 256.0};
            break;
        }
        case 4:
            for (auto& p : v)
                p = {rng.uniformInt(-2, size + 1) + 0.5, rng.uniformInt(-2, size + 1) + 0.5};
            break;
        default: {
            // A right angle with axis-aligned legs, corners on centres, corners or the grid.
            const int snapKind = rng.uniformInt(0, 2);
            auto coord = [&](double lo, double hi) {
                return snapKind == 0   ? rng.uniformInt(int(lo), int(hi)) + 0.5
                       : snapKind == 1 ? double(rng.uniformInt(int(lo), int(hi)))
                                       : rng.grid(lo, hi);
            };
            const double x0 = coord(-2, s + 1), y0 = coord(-2, s + 1);
            const double x1 = coord(-2, s + 1), y1 = coord(-2, s + 1);
            v[0] = {x0, y0};
            v[1] = {x1, y0};
            v[2] = {x0, y1};
            break;
        }
    }
    if (rng.uniformInt(0, 1)) std::swap(v[1], v[2]);
    return v;
}

// ---------------------------------------------------------------------------------------
// Triangles: coverage and the fill rule

// Hundreds of single flat triangles, every kind and both windings, vertices on the 1/256
// grid: coverage must be identical except right next to an edge that Mesa clipped.
TEST(MesaDiff, RandomTriangleCoverage) {
    const Expectation e = expectation("triangle_coverage", "pixels");
    constexpr int Size = 64;
    Rng rng(20240611);
    Tally tally("triangle_coverage", 0);
    int degenerate = 0;
    for (int i = 0; i < 480; ++i) {
        const std::vector<WinVertex> v = randomTriangle(rng, i % 8, Size);
        if (area2(v[0], v[1], v[2]) == 0.0) ++degenerate;
        Scene scene;
        scene.width = scene.height = Size;
        scene.draws.push_back(drawOf(Topology::Triangles, v, Size, Size));
        Rendered r;
        if (!renderBoth(scene, r)) return;
        const std::vector<uint8_t> moved = nearMovedEdges(scene, ClippedEdgeSlack, false);
        tally.add(scene, r, maskExcuse(moved, Size));
    }
    tally.print();
    std::printf(
        "[info] %d of the triangles had zero area; excused pixels lie within %g px of an "
        "edge Mesa clipped at the viewport\n",
        degenerate, ClippedEdgeSlack);
    EXPECT_LE(tally.pixelsOver, long(e.tolerance));
}

// Jittered grid meshes, each triangle in its own colour: with the same fill rule every pixel
// on a shared edge goes to the same triangle in both renderers, so the images are identical.
TEST(MesaDiff, SharedEdgeMeshes) {
    const Expectation e = expectation("shared_edges", "pixels");
    constexpr int Size = 64;
    Rng rng(77);
    Tally tally("shared_edges", 0);
    for (int m = 0; m < 12; ++m) {
        // Cell size and vertex placement vary per mesh: 0 = vertices on pixel centres, 1 = on
        // pixel corners, 2 = anywhere on the 1/256 grid, 3 = centres nudged by 1/256.
        const int cell = 4 + (m % 3) * 3;
        const int kind = m % 4;
        const int n = Size / cell + 2;
        std::vector<WinVertex> grid(size_t(n) * size_t(n));
        for (int j = 0; j < n; ++j) {
            for (int i = 0; i < n; ++i) {
                double x = (i - 1) * cell, y = (j - 1) * cell;
                if (kind == 0) x += 0.5, y += 0.5;
                if (kind == 2) x += rng.grid(-1.4, 1.4), y += rng.grid(-1.4, 1.4);
                if (kind == 3) {
                    x += 0.5 + rng.uniformInt(-1, 1) / 256.0;
                    y += 0.5 + rng.uniformInt(-1, 1) / 256.0;
                }
                if (kind != 2 && i % 2 == 1 && j % 3 == 1)
                    x += rng.uniformInt(-2, 2), y += rng.uniformInt(-2, 2);
                grid[size_t(j) * size_t(n) + size_t(i)] = {x, y};
            }
        }
        auto at = [&](int i, int j) { return grid[size_t(j) * size_t(n) + size_t(i)]; };
        std::vector<WinVertex> tris;
        for (int j = 0; j + 1 < n; ++j) {
            for (int i = 0; i + 1 < n; ++i) {
                WinVertex a = at(i, j), b = at(i + 1, j), c = at(i, j + 1), d = at(i + 1, j + 1);
                const bool flip = (i + j + m) % 2;  // alternate the diagonal
                std::vector<WinVertex> t1 =
                    flip ? std::vector<WinVertex>{a, b, d} : std::vector<WinVertex>{a, b, c};
                std::vector<WinVertex> t2 =
                    flip ? std::vector<WinVertex>{a, d, c} : std::vector<WinVertex>{b, d, c};
                const vec4 c1 = rng.color(), c2 = rng.color();
                for (auto& p : t1) p.color = c1;
                for (auto& p : t2) p.color = c2;
                if (m % 2) std::swap(t1[1], t1[2]);  // clockwise half the time
                tris.insert(tris.end(), t1.begin(), t1.end());
                tris.insert(tris.end(), t2.begin(), t2.end());
            }
        }
        Scene scene;
        scene.width = scene.height = Size;
        scene.draws.push_back(drawOf(Topology::Triangles, tris, Size, Size));
        Rendered r;
        if (!renderBoth(scene, r)) return;
        const std::vector<uint8_t> moved = nearMovedEdges(scene, ClippedEdgeSlack, false);
        tally.add(scene, r, maskExcuse(moved, Size));
    }
    // A fan around a pixel centre with spokes through many pixel centres (slopes 0, +-1/2,
    // +-1, +-2, vertical), and a flat-shaded strip along rows of centres.
    {
        Scene scene;
        scene.width = scene.height = Size;
        const WinVertex c{32.5, 32.5};
        const int spokes[][2] = {{20, 0},  {20, 10},   {20, 20},   {10, 20},
                                 {0, 20},  {-10, 20},  {-20, 20},  {-20, 10},
                                 {-20, 0}, {-20, -10}, {-20, -20}, {-10, -20},
                                 {0, -20}, {10, -20},  {20, -20},  {20, -10}};
        std::vector<WinVertex> fan;
        for (int i = 0; i < 16; ++i) {
            const int* p = spokes[i];
            const int* q = spokes[(i + 1) % 16];
            const vec4 col = rng.color();
            fan.push_back({c.x, c.y, 0.5, col});
            fan.push_back({c.x + p[0], c.y + p[1], 0.5, col});
            fan.push_back({c.x + q[0], c.y + q[1], 0.5, col});
        }
        scene.draws.push_back(drawOf(Topology::Triangles, fan, Size, Size));
        std::vector<WinVertex> strip;
        for (int i = 0; i < 12; ++i) {
            strip.push_back({2.5 + 5 * i, 52.5, 0.5, rng.color()});
            strip.push_back({2.5 + 5 * i, 60.5 - (i % 2) * 3, 0.5, rng.color()});
        }
        SceneDraw ds = drawOf(Topology::TriangleStrip, strip, Size, Size);
        ds.flatShading = true;
        scene.draws.push_back(ds);
        Rendered r;
        if (!renderBoth(scene, r)) return;
        tally.add(scene, r);
    }
    tally.print();
    EXPECT_LE(tally.pixelsOver, long(e.tolerance));
}

// Single triangles whose vertices and edges lie exactly on pixel centres: every edge
// direction class of the fill rule, both windings, nothing clipped.
TEST(MesaDiff, PixelCentreFillRule) {
    const Expectation e = expectation("pixel_centre_vertices", "pixels");
    constexpr int Size = 16;
    Tally tally("pixel_centre_vertices", 0);
    const double pts[][2] = {{2.5, 2.5},  {12.5, 2.5}, {12.5, 12.5}, {2.5, 12.5}, {7.5, 2.5},
                             {7.5, 12.5}, {2.5, 7.5},  {12.5, 7.5},  {7.5, 7.5},  {4.5, 10.5}};
    const int n = int(std::size(pts));
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
            for (int k = i + 1; k < n; ++k) {
                if (j == k) continue;  // (i, j, k) and (i, k, j): both windings of each set
                std::vector<WinVertex> v = {
                    {pts[i][0], pts[i][1]}, {pts[j][0], pts[j][1]}, {pts[k][0], pts[k][1]}};
                if (area2(v[0], v[1], v[2]) == 0.0) continue;
                Scene scene;
                scene.width = scene.height = Size;
                scene.draws.push_back(drawOf(Topology::Triangles, v, Size, Size));
                Rendered r;
                if (!renderBoth(scene, r)) return;
                tally.add(scene, r);
            }
    tally.print();
    EXPECT_LE(tally.pixelsOver, long(e.tolerance));
}

// ---------------------------------------------------------------------------------------
// Depth

/// The window-depth plane of a triangle: z = z0 + dzdx * x + dzdy * y (pixels), in double.
struct DepthPlane {
    double z0 = 0, dzdx = 0, dzdy = 0;
    static DepthPlane of(const std::vector<WinVertex>& v) {
        const double a = area2(v[0], v[1], v[2]);
        DepthPlane p;
        p.dzdx =
            ((v[1].z - v[0].z) * (v[2].y - v[0].y) - (v[2].z - v[0].z) * (v[1].y - v[0].y)) / a;
        p.dzdy =
            ((v[1].x - v[0].x) * (v[2].z - v[0].z) - (v[2].x - v[0].x) * (v[1].z - v[0].z)) / a;
        p.z0 = v[0].z - p.dzdx * v[0].x - p.dzdy * v[0].y;
        return p;
    }
    double at(double x, double y) const { return z0 + dzdx * x + dzdy * y; }

    /// How far Mesa's float32 evaluation may stray, in units of an N-bit depth buffer. llvmpipe
    /// evaluates the plane from the window origin, a0 + dzdx * x + dzdy * y, so the float
    /// terms reach M = |z| + |dzdx| W + |dzdy| H and each carries an error of up to one float
    /// ulp of M, 2^(floor(log2 M) - 23). For 24 bits and a steep triangle (M ~ 10) that is
    /// 16 units; for 16 bits it is far below one unit.
    double mesaFloatError(int bits, int w, int h) const {
        const double m = 1.0 + std::abs(dzdx) * w + std::abs(dzdy) * h;
        return std::ldexp(1.0, int(std::floor(std::log2(m))) - 23) * double((1u << bits) - 1);
    }
};

// Two to four interpenetrating triangles per scene (depth test LESS, LEQUAL or GREATER),
// inside the viewport so that Mesa does not clip them.
void depthTest(int bits) {
    const std::string prefix = stringPrintf("depth%d", bits);
    const Expectation eColor = expectation(prefix + "_color", "depth");
    const Expectation eBuffer = expectation(prefix + "_buffer", "depth");
    constexpr int Size = 64;
    const double maxKey = double((1u << bits) - 1);
    Rng rng(uint32_t(1000 + bits));
    Tally tally(prefix + "_color", 0);
    double worstRatio = 0.0;  // largest |mesa - softgl| / allowed
    uint32_t maxBufferDiff = 0;
    long bufferOver = 0, softglOffExact = 0;
    std::vector<long> hist(4, 0);  // |mesa - softgl| depth: 0, 1, 2, more
    for (int s = 0; s < 24; ++s) {
        Scene scene;
        scene.width = scene.height = Size;
        scene.depthBits = bits;
        const bool greater = s % 3 == 2;
        scene.clearDepth = greater ? 0.0 : 1.0;
        const int count = 2 + s % 3;
        const vec4 palette[] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 0, 1}};
        std::vector<DepthPlane> planes;
        for (int t = 0; t < count; ++t) {
            std::vector<WinVertex> v = randomTriangle(rng, 6, Size);
            // Depths on the 2^-16 grid: exact in float through Mesa's z * 0.5 + 0.5.
            for (auto& p : v) {
                p.z = rng.uniformInt(3000, 62000) / 65536.0;
                p.color = palette[t];
            }
            planes.push_back(area2(v[0], v[1], v[2]) != 0.0 ? DepthPlane::of(v) : DepthPlane{});
            SceneDraw d = drawOf(Topology::Triangles, v, Size, Size);
            d.depthTest = true;
            d.depthFunc = greater ? CompareFunc::Greater
                                  : (s % 2 ? CompareFunc::LessEqual : CompareFunc::Less);
            scene.draws.push_back(d);
        }
        Rendered r;
        if (!renderBoth(scene, r)) return;
        // Each triangle alone in softgl (depth test ALWAYS), for the depth it would write;
        // softgl itself must be within one unit of the exact plane.
        std::vector<RenderResult> solo;
        for (size_t t = 0; t < scene.draws.size(); ++t) {
            Scene one = scene;
            one.draws = {scene.draws[t]};
            one.draws[0].depthFunc = CompareFunc::Always;
            Result<RenderResult> sr = softgl().render(one);
            ASSERT_TRUE(sr.ok()) << sr.error().toString();
            for (int y = 0; y < Size; ++y)
                for (int x = 0; x < Size; ++x)
                    if (sr->pixel(x, y)[3]) {
                        const double exact =
                            std::clamp(planes[t].at(x + 0.5, y + 0.5), 0.0, 1.0) * maxKey;
                        softglOffExact += std::abs(double(sr->depthAt(x, y)) - exact) > 1.0;
                    }
            solo.push_back(std::move(*sr));
        }
        // The largest Mesa error among the triangles covering a pixel.
        auto allowed = [&](int x, int y) {
            double a = 0.0;
            for (size_t t = 0; t < solo.size(); ++t)
                if (solo[t].pixel(x, y)[3])
                    a = std::max(a, planes[t].mesaFloatError(bits, Size, Size));
            return a;
        };
        // A pixel's colour may differ where two triangles covering it are closer than the
        // tolerance plus both triangles' float error: there Mesa (float32 plane) and softgl
        // (double) can order them differently.
        auto excused = [&](int x, int y) {
            for (size_t a = 0; a < solo.size(); ++a)
                for (size_t b = a + 1; b < solo.size(); ++b)
                    if (solo[a].pixel(x, y)[3] && solo[b].pixel(x, y)[3]) {
                        const double gap =
                            std::abs(double(solo[a].depthAt(x, y)) - double(solo[b].depthAt(x, y)));
                        if (gap <= eColor.tolerance + planes[a].mesaFloatError(bits, Size, Size) +
                                       planes[b].mesaFloatError(bits, Size, Size))
                            return true;
                    }
            return false;
        };
        tally.add(scene, r, excused);
        for (int y = 0; y < Size; ++y)
            for (int x = 0; x < Size; ++x) {
                const uint32_t a = r.mesa.depthAt(x, y), b = r.softgl.depthAt(x, y);
                const uint32_t d = a > b ? a - b : b - a;
                // At an excused pixel the two may hold different triangles' depths.
                const double limit = eBuffer.tolerance + allowed(x, y) +
                                     (excused(x, y) ? eColor.tolerance + 2 * allowed(x, y) : 0.0);
                maxBufferDiff = std::max(maxBufferDiff, d);
                ++hist[std::min<size_t>(d, 3)];
                worstRatio = std::max(worstRatio, double(d) / limit);
                if (double(d) > limit) ++bufferOver;
            }
    }
    tally.print();
    std::printf(
        "[result] %s_buffer: |mesa - softgl| 0: %ld px, 1: %ld, 2: %ld, more: %ld (max %u); "
        "worst difference / allowed = %.2f; %ld pixels over; softgl off the exact plane by "
        "more than 1 unit at %ld pixels\n",
        prefix.c_str(), hist[0], hist[1], hist[2], hist[3], maxBufferDiff, worstRatio, bufferOver,
        softglOffExact);
    EXPECT_EQ(tally.pixelsOver, 0);
    EXPECT_EQ(bufferOver, 0);
    EXPECT_EQ(softglOffExact, 0);
}

TEST(MesaDiff, DepthInterpenetrating16) { depthTest(16); }
TEST(MesaDiff, DepthInterpenetrating24) { depthTest(24); }

// glPolygonOffset. The slope term (factor * max(|dz/dx|, |dz/dy|)) is the same rule in both;
// the units term deliberately differs: softgl uses GL's r = 1 / (2^N - 1), Mesa 2 / (2^N - 1).
void polygonOffsetTest(int bits) {
    const Expectation eSlope = expectation("polygon_offset_slope", "depth");
    const Expectation eUnits = expectation("polygon_offset_units", "depth");
    constexpr int Size = 32;
    Rng rng(uint32_t(50 + bits));
    long slopeOver = 0, unitsOver = 0;
    int maxSlope = 0, maxUnits = 0;
    for (int s = 0; s < 16; ++s) {
        const bool slope = s % 2 == 0;
        std::vector<WinVertex> v = randomTriangle(rng, 6, Size);
        for (auto& p : v) p.z = slope ? rng.uniformInt(3000, 62000) / 65536.0 : 0.25;
        Scene scene;
        scene.width = scene.height = Size;
        scene.depthBits = bits;
        SceneDraw d = drawOf(Topology::Triangles, v, Size, Size);
        d.depthTest = true;
        d.depthFunc = CompareFunc::Always;
        d.polygonOffset.fill = true;
        const int units = slope ? 0 : rng.uniformInt(-8, 8);
        d.polygonOffset.factor = slope ? float(rng.uniformInt(-4, 4)) : 0.0f;
        d.polygonOffset.units = float(units);
        scene.draws.push_back(d);
        Rendered r;
        if (!renderBoth(scene, r)) return;
        for (int y = 0; y < Size; ++y)
            for (int x = 0; x < Size; ++x) {
                if (!r.mesa.pixel(x, y)[3] || !r.softgl.pixel(x, y)[3]) continue;
                const int diff = int(r.mesa.depthAt(x, y)) - int(r.softgl.depthAt(x, y));
                if (slope) {
                    maxSlope = std::max(maxSlope, std::abs(diff));
                    slopeOver += std::abs(diff) > int(eSlope.tolerance);
                } else {
                    // Mesa adds 2 * units steps, softgl units steps.
                    const int off = std::abs(diff - units);
                    maxUnits = std::max(maxUnits, off);
                    unitsOver += off > int(eUnits.tolerance);
                }
            }
    }
    std::printf(
        "[result] polygon offset, %d bits: slope term max |mesa - softgl| %d units; units "
        "term max |(mesa - softgl) - units| %d units\n",
        bits, maxSlope, maxUnits);
    EXPECT_EQ(slopeOver, 0);
    EXPECT_EQ(unitsOver, 0);
}

TEST(MesaDiff, PolygonOffset16) { polygonOffsetTest(16); }
TEST(MesaDiff, PolygonOffset24) { polygonOffsetTest(24); }

// ---------------------------------------------------------------------------------------
// Colour interpolation and blending

TEST(MesaDiff, GouraudTriangles) {
    const Expectation e = expectation("gouraud", "channel");
    constexpr int Size = 64;
    Rng rng(4242);
    Tally tally("gouraud", int(e.tolerance));
    for (int i = 0; i < 60; ++i) {
        std::vector<WinVertex> v = randomTriangle(rng, i % 3 == 0 ? 2 : 0, Size);
        for (auto& p : v) p.color = rng.color(float(rng.uniformInt(0, 255)) / 255.0f);
        Scene scene;
        scene.width = scene.height = Size;
        scene.clearColor = vec4(0, 0, 0, 0);
        scene.draws.push_back(drawOf(Topology::Triangles, v, Size, Size));
        Rendered r;
        if (!renderBoth(scene, r)) return;
        // Coverage next to an edge Mesa clipped is excused, as in RandomTriangleCoverage.
        const std::vector<uint8_t> moved = nearMovedEdges(scene, ClippedEdgeSlack, false);
        tally.add(scene, r, maskExcuse(moved, Size));
    }
    tally.print();
    EXPECT_EQ(tally.pixelsOver, 0);
}

// GL_QUADS, GL_QUAD_STRIP and GL_POLYGON with a random colour per vertex (non-planar in
// colour, so the interpolation shows which diagonal each quad is split along) and flat
// shading (which vertex provokes), inside the viewport. Polygon vertices lie on a circle, so
// each polygon is convex; quads are convex too (a jittered rectangle).
TEST(MesaDiff, ClassicPolygons) {
    const Expectation e = expectation("classic_polygons", "channel");
    constexpr int Size = 64;
    Rng rng(1729);
    Tally tally("classic_polygons", int(e.tolerance));
    for (int i = 0; i < 45; ++i) {
        const Topology t = i % 3 == 0 ? Topology::Quads
                           : i % 3 == 1 ? Topology::QuadStrip
                                        : Topology::Polygon;
        std::vector<WinVertex> v;
        if (t == Topology::Polygon) {
            const int n = rng.uniformInt(3, 9);
            const double cx = rng.grid(24, 40), cy = rng.grid(24, 40), r = rng.uniform(8, 22);
            const double phase = rng.uniform(0, 6.28);
            for (int k = 0; k < n; ++k) {
                const double a = phase + 6.283185307179586 * k / n;  // counter-clockwise
                v.push_back({std::floor((cx + r * std::cos(a)) * 256) / 256,
                             std::floor((cy + r * std::sin(a)) * 256) / 256});
            }
        } else if (t == Topology::Quads) {
            for (int q = 0; q < 3; ++q) {
                const double x0 = rng.grid(2, 30), y0 = rng.grid(2, 30);
                const double x1 = x0 + rng.grid(8, 30), y1 = y0 + rng.grid(8, 30);
                const double j = 3.0;
                v.push_back({x0 + rng.grid(0, j), y0 + rng.grid(0, j)});
                v.push_back({x1 - rng.grid(0, j), y0 + rng.grid(0, j)});
                v.push_back({x1 - rng.grid(0, j), y1 - rng.grid(0, j)});
                v.push_back({x0 + rng.grid(0, j), y1 - rng.grid(0, j)});
            }
        } else {
            const int quads = rng.uniformInt(1, 5);
            for (int k = 0; k <= quads; ++k) {
                const double x = 4 + k * 56.0 / quads + rng.grid(-2, 2);
                v.push_back({x, rng.grid(4, 20)});
                v.push_back({x, rng.grid(40, 60)});
            }
        }
        for (auto& p : v) p.color = rng.color();
        if (i % 2 == 1) std::reverse(v.begin(), v.end());  // both windings
        Scene scene;
        scene.width = scene.height = Size;
        SceneDraw d = drawOf(t, v, Size, Size);
        d.flatShading = i % 4 == 3;
        scene.draws.push_back(d);
        Rendered r;
        if (!renderBoth(scene, r)) return;
        tally.add(scene, r);
    }
    tally.print();
    EXPECT_EQ(tally.pixelsOver, 0);
}

// glFrustum projection, smooth colours, some triangles crossing the near plane.
TEST(MesaDiff, PerspectiveTriangles) {
    const Expectation eColor = expectation("perspective_color", "channel");
    const Expectation eCover = expectation("perspective_coverage", "pixels");
    constexpr int Size = 64;
    Rng rng(9001);
    Tally tally("perspective_color", int(eColor.tolerance));
    long coverageFar = 0, coverageNear = 0;
    const mat4 proj = frustum(-1, 1, -1, 1, 1, 100);
    for (int i = 0; i < 40; ++i) {
        SceneDraw d;
        d.clipFromEye = proj;
        for (int k = 0; k < 3; ++k) {
            const float z = -float(rng.uniform(1.2, 30.0));
            const float x = float(rng.uniform(-1.3, 1.3)) * -z,
                        y = float(rng.uniform(-1.3, 1.3)) * -z;
            d.vertices.push_back({vec4(x, y, z, 1.0f), rng.color()});
        }
        if (i % 5 == 4)
            d.vertices[0].position = vec4(0.3f, -0.2f, -0.5f, 1.0f);  // before the near plane
        Scene scene;
        scene.width = scene.height = Size;
        scene.draws.push_back(d);
        Rendered r;
        if (!renderBoth(scene, r)) return;
        // Mesa projects in float32, softgl divides in double, and the vertices are off the
        // sub-pixel grid: a window coordinate within float rounding of a snapping tie may
        // snap one step apart, moving an edge by 1/256 pixel. Coverage may differ only there.
        const std::vector<uint8_t> nearEdge = nearMovedEdges(scene, ClippedEdgeSlack, true);
        for (int y = 0; y < Size; ++y)
            for (int x = 0; x < Size; ++x)
                if ((r.mesa.pixel(x, y)[3] != 0) != (r.softgl.pixel(x, y)[3] != 0))
                    (nearEdge[size_t(y) * Size + size_t(x)] ? coverageNear : coverageFar)++;
        tally.add(scene, r, maskExcuse(nearEdge, Size));
    }
    tally.print();
    std::printf(
        "[result] perspective_coverage: %ld pixels covered by one renderer only within %g px "
        "of an edge, %ld elsewhere\n",
        coverageNear, ClippedEdgeSlack, coverageFar);
    EXPECT_LE(coverageFar, long(eCover.tolerance));
    EXPECT_EQ(tally.pixelsOver, 0);  // colour, where both cover the pixel
}

// One translucent flat triangle (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) over an opaque background of
// flat cells, so that both the source and the destination are exact 8-bit values and only
// the blend arithmetic differs.
TEST(MesaDiff, AlphaBlending) {
    const Expectation e = expectation("blend", "channel");
    constexpr int Size = 64, Cell = 8;
    Rng rng(31337);
    Tally tally("blend", int(e.tolerance));
    std::vector<int> hist(3, 0);  // max channel difference per blended pixel: 0, 1, more
    for (int i = 0; i < 40; ++i) {
        Scene scene;
        scene.width = scene.height = Size;
        std::vector<WinVertex> bg;
        for (int cy = 0; cy < Size / Cell; ++cy)
            for (int cx = 0; cx < Size / Cell; ++cx) {
                const vec4 col = rng.color();
                const double x0 = cx * Cell, y0 = cy * Cell, x1 = x0 + Cell, y1 = y0 + Cell;
                for (const auto& [x, y] :
                     {std::pair{x0, y0}, {x1, y0}, {x1, y1}, {x0, y0}, {x1, y1}, {x0, y1}})
                    bg.push_back({x, y, 0.5, col});
            }
        scene.draws.push_back(drawOf(Topology::Triangles, bg, Size, Size));
        std::vector<WinVertex> v = randomTriangle(rng, 6, Size);
        const vec4 col = rng.color(float(rng.uniformInt(0, 255)) / 255.0f);
        for (auto& p : v) p.color = col;
        SceneDraw d = drawOf(Topology::Triangles, v, Size, Size);
        d.blend.enabled = true;
        d.blend.srcRgb = d.blend.srcAlpha = BlendFactor::SrcAlpha;
        d.blend.dstRgb = d.blend.dstAlpha = BlendFactor::OneMinusSrcAlpha;
        scene.draws.push_back(d);
        Rendered r;
        if (!renderBoth(scene, r)) return;
        for (int y = 0; y < Size; ++y)
            for (int x = 0; x < Size; ++x) {
                int m = 0;
                for (int k = 0; k < 4; ++k)
                    m = std::max(
                        m, std::abs(int(r.mesa.pixel(x, y)[k]) - int(r.softgl.pixel(x, y)[k])));
                if (m) ++hist[size_t(std::min(m, 2))];
            }
        tally.add(scene, r);
    }
    tally.print();
    std::printf("[result] blend: pixels differing by 1: %d, by more: %d\n", hist[1], hist[2]);
    EXPECT_EQ(tally.pixelsOver, 0);
}

// ---------------------------------------------------------------------------------------
// Points and lines

TEST(MesaDiff, Points) {
    const Expectation e = expectation("points", "pixels");
    // 16 x 16 cells of 8 pixels, one point per cell, at most 4 pixels wide and within 1.5
    // pixels of the cell centre: points never overlap.
    constexpr int Size = 128, Cell = 8;
    Rng rng(555);
    Tally tally("points", 0);
    const float sizes[] = {1.0f, 1.2f, 1.5f, 1.7f,  2.0f, 2.5f,
                           2.7f, 3.0f, 3.5f, 3.99f, 4.0f, -1.0f};
    for (float size : sizes) {
        for (int pass = 0; pass < 2; ++pass) {
            Scene scene;
            scene.width = scene.height = Size;
            std::vector<WinVertex> pts;
            for (int cy = 0; cy < Size / Cell; ++cy)
                for (int cx = 0; cx < Size / Cell; ++cx) {
                    const double ox = cx * Cell + Cell / 2, oy = cy * Cell + Cell / 2;
                    // On a centre, a corner, the 1/256 grid, or halfway between grid steps
                    // (a snapping tie).
                    const int kind = rng.uniformInt(0, 3);
                    double dx, dy;
                    if (kind == 0) {
                        dx = rng.uniformInt(-1, 1) + 0.5, dy = rng.uniformInt(-1, 1) + 0.5;
                    } else if (kind == 1) {
                        dx = rng.uniformInt(-1, 1), dy = rng.uniformInt(-1, 1);
                    } else if (kind == 2) {
                        dx = rng.grid(-1.5, 1.5), dy = rng.grid(-1.5, 1.5);
                    } else {
                        dx = rng.grid(-1.5, 1.5) + 0.5 / 256.0,
                        dy = rng.grid(-1.5, 1.5) + 0.5 / 256.0;
                    }
                    pts.push_back({ox + dx, oy + dy, 0.5, rng.color()});
                }
            SceneDraw d = drawOf(Topology::Points, pts, Size, Size);
            d.pointSize = size > 0 ? size : float(rng.uniform(1.0, 4.0));
            scene.draws.push_back(d);
            Rendered r;
            if (!renderBoth(scene, r)) return;
            tally.add(scene, r);
            // Name the points behind the first few differing pixels (each cell holds one).
            const Comparison c = compare(r.mesa, r.softgl, 0);
            for (const PixelDiff& pd : c.over) {
                const WinVertex& p = pts[size_t(pd.y / Cell) * (Size / Cell) + size_t(pd.x / Cell)];
                std::printf(
                    "  pixel (%d,%d) belongs to the point at (%.6f, %.6f) size %g: mesa %s "
                    "softgl %s\n",
                    pd.x, pd.y, p.x, p.y, d.pointSize, rgbaString(r.mesa.pixel(pd.x, pd.y)).c_str(),
                    rgbaString(r.softgl.pixel(pd.x, pd.y)).c_str());
            }
        }
    }
    tally.print();
    EXPECT_LE(tally.pixelsOver, long(e.tolerance));
}

/// Counts of line pixels that differ, by the reason explainLinePixel gives.
struct LineDiffs {
    long byCase[4] = {0, 0, 0, 0};
    long mesaOnly = 0, softglOnly = 0;
    long unexplained() const { return byCase[int(LineCase::Unexplained)]; }
    long total() const { return byCase[0] + byCase[1] + byCase[2] + byCase[3]; }
    std::string summary() const {
        return stringPrintf(
            "%ld px (%ld Mesa only, %ld softgl only): end %ld, exact tie %ld, "
            "near tie %ld, unexplained %ld",
            total(), mesaOnly, softglOnly, byCase[0], byCase[1], byCase[2], byCase[3]);
    }
};

// Classifies every pixel whose coverage differs; returns the number of such pixels.
long diffLines(const Rendered& r, const std::vector<Segment>& segs, LineDiffs& out) {
    long n = 0;
    for (int y = 0; y < r.mesa.height; ++y)
        for (int x = 0; x < r.mesa.width; ++x) {
            const bool m = r.mesa.pixel(x, y)[3] != 0, s = r.softgl.pixel(x, y)[3] != 0;
            if (m == s) continue;
            ++n;
            (m ? out.mesaOnly : out.softglOnly)++;
            out.byCase[int(explainLinePixel(segs, x, y))]++;
        }
    return n;
}

// ASCII picture of the two coverages: M = Mesa only, S = softgl only, # = both.
std::string linePicture(const Rendered& r) {
    int x0 = r.mesa.width, x1 = -1, y0 = r.mesa.height, y1 = -1;
    for (int y = 0; y < r.mesa.height; ++y)
        for (int x = 0; x < r.mesa.width; ++x)
            if (r.mesa.pixel(x, y)[3] || r.softgl.pixel(x, y)[3])
                x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y),
                y1 = std::max(y1, y);
    std::string pic;
    for (int y = y1; y >= y0; --y) {
        pic += stringPrintf("  %2d ", y);
        for (int x = x0; x <= x1; ++x) {
            const bool m = r.mesa.pixel(x, y)[3] != 0, s = r.softgl.pixel(x, y)[3] != 0;
            pic += m && s ? '#' : m ? 'M' : s ? 'S' : '.';
        }
        pic += '\n';
    }
    return pic + stringPrintf("     x from %d\n", x0);
}

void lineTest(float width, const std::string& name) {
    const Expectation e = expectation(name, "lines");
    constexpr int Size = 32;
    Rng rng(uint32_t(600 + width * 10));
    LineDiffs diffs;
    int lines = 0, differing = 0, withTies = 0, shown = 0;
    bool saved = false;
    for (int i = 0; i < 300; ++i) {
        // Endpoints at pixel centres, pixel corners or on the 1/256 grid; some horizontal,
        // vertical or exactly diagonal.
        double a[4];
        for (double& c : a) {
            const int kind = rng.uniformInt(0, 2);
            const int base = rng.uniformInt(4, 27);
            c = kind == 0   ? base + 0.5
                : kind == 1 ? double(base)
                            : base + rng.uniformInt(0, 255) / 256.0;
        }
        if (i % 10 == 0) a[3] = a[1];
        if (i % 10 == 1) a[2] = a[0];
        if (i % 17 == 0) {
            a[2] = a[0] + rng.uniformInt(-4, 4);
            a[3] = a[1] + (a[2] - a[0]) * (rng.uniformInt(0, 1) ? 1 : -1);
        }
        if (a[0] == a[2] && a[1] == a[3]) a[2] += 3;
        Scene scene;
        scene.width = scene.height = Size;
        SceneDraw d = drawOf(Topology::Lines, {{a[0], a[1]}, {a[2], a[3]}}, Size, Size);
        d.lineWidth = width;
        scene.draws.push_back(d);
        Rendered r;
        if (!renderBoth(scene, r)) return;
        ++lines;
        LineDiffs one;
        const std::vector<Segment> segs = {{a[0], a[1], a[2], a[3], width}};
        if (diffLines(r, segs, one) == 0) continue;
        ++differing;
        withTies += one.byCase[int(LineCase::ExactTie)] + one.byCase[int(LineCase::NearTie)] > 0;
        for (int k = 0; k < 4; ++k) diffs.byCase[k] += one.byCase[k];
        diffs.mesaOnly += one.mesaOnly;
        diffs.softglOnly += one.softglOnly;
        if (shown < 6 || (one.unexplained() && shown < 12)) {
            ++shown;
            std::printf("%s: line (%.6f,%.6f)->(%.6f,%.6f) width %g: %s\n%s", name.c_str(), a[0],
                        a[1], a[2], a[3], width, one.summary().c_str(), linePicture(r).c_str());
        }
        if (one.unexplained() && !saved) {
            saveImages(name, r, 0, {});
            saved = true;
        }
    }
    std::printf("[result] %s: %d of %d lines differ from Mesa (%d with a minor-axis tie); %s\n",
                name.c_str(), differing, lines, withTies, diffs.summary().c_str());
    EXPECT_EQ(diffs.unexplained(), 0) << "pixels that neither the end rule nor a tie explains";
    EXPECT_LE(differing, int(e.tolerance));
}

TEST(MesaDiff, LinesWidth1) { lineTest(1.0f, "lines_width1"); }
TEST(MesaDiff, LinesWidth3) { lineTest(3.0f, "lines_width3"); }

// ---------------------------------------------------------------------------------------
// Culling, scissor, polygon mode

TEST(MesaDiff, CullAndFrontFace) {
    const Expectation e = expectation("cull_front_face", "pixels");
    constexpr int Size = 64;
    Rng rng(8080);
    Tally tally("cull_front_face", 0);
    const CullMode culls[] = {CullMode::None, CullMode::Front, CullMode::Back,
                              CullMode::FrontAndBack};
    for (CullMode cull : culls)
        for (FrontFace ff : {FrontFace::CCW, FrontFace::CW}) {
            Scene scene;
            scene.width = scene.height = Size;
            std::vector<WinVertex> tris;
            for (int t = 0; t < 30; ++t) {
                std::vector<WinVertex> v = randomTriangle(rng, t % 6 == 2 ? 0 : t % 6, Size);
                const vec4 col = rng.color();
                for (auto& p : v) p.color = col;
                tris.insert(tris.end(), v.begin(), v.end());
            }
            SceneDraw d = drawOf(Topology::Triangles, tris, Size, Size);
            d.cull = cull;
            d.frontFace = ff;
            scene.draws.push_back(d);
            Rendered r;
            if (!renderBoth(scene, r)) return;
            const std::vector<uint8_t> moved = nearMovedEdges(scene, ClippedEdgeSlack, false);
            tally.add(scene, r, maskExcuse(moved, Size));
        }
    tally.print();
    EXPECT_LE(tally.pixelsOver, long(e.tolerance));
}

TEST(MesaDiff, Scissor) {
    const Expectation e = expectation("scissor", "pixels");
    constexpr int Size = 64;
    Rng rng(1234);
    Tally tally("scissor", 0);
    for (int s = 0; s < 16; ++s) {
        Scene scene;
        scene.width = scene.height = Size;
        std::vector<WinVertex> tris;
        for (int t = 0; t < 10; ++t) {
            std::vector<WinVertex> v = randomTriangle(rng, t % 3 == 0 ? 2 : 0, Size);
            for (auto& p : v) p.color = rng.color();
            tris.insert(tris.end(), v.begin(), v.end());
        }
        SceneDraw d = drawOf(Topology::Triangles, tris, Size, Size);
        d.scissorTest = true;
        // Includes rectangles reaching past the framebuffer and an empty one.
        const int x = rng.uniformInt(-8, 50), y = rng.uniformInt(-8, 50);
        d.scissor = Rect{x, y, s == 5 ? 0 : rng.uniformInt(1, 40), rng.uniformInt(1, 80)};
        scene.draws.push_back(d);
        // Points on top, scissored in every other scene.
        std::vector<WinVertex> pts;
        for (int p = 0; p < 20; ++p)
            pts.push_back({rng.grid(0, Size), rng.grid(0, Size), 0.5, rng.color()});
        SceneDraw dp = drawOf(Topology::Points, pts, Size, Size);
        dp.pointSize = 3.0f;
        dp.scissorTest = s % 2 == 0;
        dp.scissor = d.scissor;
        scene.draws.push_back(dp);
        Rendered r;
        if (!renderBoth(scene, r)) return;
        const std::vector<uint8_t> moved = nearMovedEdges(scene, ClippedEdgeSlack, false);
        tally.add(scene, r, maskExcuse(moved, Size));
    }
    tally.print();
    EXPECT_LE(tally.pixelsOver, long(e.tolerance));
}

// glPolygonMode(GL_LINE) for front faces and GL_LINE or GL_POINT for back faces. Each
// renderer must draw exactly what it draws for the triangle's edges as GL_LINES (v0v1, v1v2,
// v2v0) or its vertices as GL_POINTS, so polygon mode itself matches; Mesa and softgl then
// differ only by the documented line rules (vertex pixels, minor-axis ties).
TEST(MesaDiff, PolygonModeLine) {
    const Expectation eSelf = expectation("polygon_mode_line_self", "pixels");
    const Expectation eCross = expectation("polygon_mode_line", "pixels");
    constexpr int Size = 32;
    Rng rng(2718);
    LineDiffs cross;
    long mesaSelf = 0, softglSelf = 0;
    int scenes = 0;
    bool saved = false;
    for (int i = 0; i < 80; ++i) {
        const bool centres = i % 2 == 0;
        std::vector<WinVertex> v(3);
        for (auto& p : v)
            p = centres ? WinVertex{rng.uniformInt(3, 28) + 0.5, rng.uniformInt(3, 28) + 0.5}
                        : WinVertex{rng.grid(3, 29), rng.grid(3, 29)};
        if (area2(v[0], v[1], v[2]) == 0.0) continue;
        const bool front = area2(v[0], v[1], v[2]) > 0.0;  // CCW is front
        const bool backPoints = i % 3 == 0;
        Scene scene;
        scene.width = scene.height = Size;
        SceneDraw d = drawOf(Topology::Triangles, v, Size, Size);
        d.polygonModeFront = PolygonMode::Line;
        d.polygonModeBack = backPoints ? PolygonMode::Point : PolygonMode::Line;
        scene.draws.push_back(d);
        // The same edges or vertices drawn directly.
        Scene direct = scene;
        if (!front && backPoints) {
            direct.draws[0] = drawOf(Topology::Points, v, Size, Size);
        } else {
            direct.draws[0] =
                drawOf(Topology::Lines, {v[0], v[1], v[1], v[2], v[2], v[0]}, Size, Size);
        }
        Rendered r, rd;
        if (!renderBoth(scene, r) || !renderBoth(direct, rd)) return;
        ++scenes;
        mesaSelf += compare(r.mesa, rd.mesa, 0).pixelsOver;
        softglSelf += compare(r.softgl, rd.softgl, 0).pixelsOver;
        std::vector<Segment> segs;
        for (int k = 0; k < 3; ++k)
            segs.push_back({v[size_t(k)].x, v[size_t(k)].y, v[size_t((k + 1) % 3)].x,
                            v[size_t((k + 1) % 3)].y, 1.0f});
        if (!front && backPoints) segs.clear();  // points must match exactly
        LineDiffs one;
        diffLines(r, segs, one);
        for (int k = 0; k < 4; ++k) cross.byCase[k] += one.byCase[k];
        cross.mesaOnly += one.mesaOnly;
        cross.softglOnly += one.softglOnly;
        if (one.unexplained() && !saved) {
            std::printf("polygon_mode_line: unexplained difference\n%s\n%s",
                        describeScene(scene).c_str(), linePicture(r).c_str());
            saveImages("polygon_mode_line", r, 0, {});
            saved = true;
        }
    }
    std::printf(
        "[result] polygon_mode_line: %d scenes; polygon mode vs the same edges as GL_LINES: "
        "Mesa %ld px differ, softgl %ld px; Mesa vs softgl: %s\n",
        scenes, mesaSelf, softglSelf, cross.summary().c_str());
    EXPECT_LE(mesaSelf, long(eSelf.tolerance));
    EXPECT_LE(softglSelf, long(eSelf.tolerance));
    EXPECT_EQ(cross.unexplained(), 0);
    EXPECT_LE(cross.total(), long(eCross.tolerance));
}

TEST(MesaDiff, Renderer) {
    Result<std::string> name = mesa().rendererName(0);
    ASSERT_TRUE(name.ok()) << name.error().toString();
    std::printf("[info] Mesa renderer: %s\n", name->c_str());
    // The measured rules are llvmpipe's; softpipe (GALLIUM_DRIVER=softpipe) has 4 sub-pixel
    // bits and other line rules.
    EXPECT_NE(name->find("llvmpipe"), std::string::npos);
}

}  // namespace
}  // namespace sgl::mesatest
