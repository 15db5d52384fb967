// SPDX-License-Identifier: MIT
// Both readers work line by line: a line is split into blank-separated tokens that remember
// their column, so that every error can say file:line:col. Counts read from a file are never
// trusted for allocation (a corrupt header must not exhaust memory).
#include "io/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include "util/string_printf.h"

namespace sgl {
namespace {

struct Token {
    std::string_view text;
    int column = 0;  ///< 1-based byte column
};

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

/// Splits one line (without its '\n') into tokens, dropping a '#' comment.
void tokenize(std::string_view line, std::vector<Token>& tokens) {
    tokens.clear();
    size_t end = line.find('#');
    if (end != std::string_view::npos) line = line.substr(0, end);
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isBlank(line[i])) ++i;
        size_t start = i;
        while (i < line.size() && !isBlank(line[i])) ++i;
        if (i > start) tokens.push_back(Token{line.substr(start, i - start), int(start) + 1});
    }
}

/// Yields the lines of a text with 1-based numbers; a UTF-8 byte order mark is skipped.
class LineReader {
  public:
    explicit LineReader(std::string_view text) : text_(text) {
        if (text_.substr(0, 3) == "\xEF\xBB\xBF") text_.remove_prefix(3);
    }
    bool next(std::string_view& line) {
        if (pos_ >= text_.size()) return false;
        size_t end = text_.find('\n', pos_);
        if (end == std::string_view::npos) end = text_.size();
        line = text_.substr(pos_, end - pos_);
        pos_ = end + 1;
        ++number_;
        return true;
    }
    int number() const { return number_; }

  private:
    std::string_view text_;
    size_t pos_ = 0;
    int number_ = 0;
};

/// A finite float, the whole token ("+1.5", "2.", "1e-3"); nullopt otherwise.
std::optional<float> parseFloat(std::string_view s) {
    if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
    float v = 0.0f;
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

/// An integer, the whole token; nullopt otherwise (including overflow of int64).
std::optional<int64_t> parseInt(std::string_view s) {
    if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
    int64_t v = 0;
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
    return v;
}

/// Quotes a token for a message, shortened so that binary garbage stays readable.
std::string quoted(std::string_view s) {
    std::string out = "'";
    for (char c : s.substr(0, 32)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
    if (s.size() > 32) out += "...";
    return out + "'";
}

/// The most vertices or faces we accept from a count or an index (indices are uint32, and
/// half-edge indices are int).
constexpr int64_t MaxElements = std::numeric_limits<int32_t>::max() / 2;

// ---- OBJ -----------------------------------------------------------------------------------

bool isIgnoredObjStatement(std::string_view k) {
    static constexpr std::string_view Ignored[] = {
        "vt", "vn", "vp", "o", "g", "s", "usemtl", "mtllib", "l", "p",
        // Free-form geometry and rendering attributes (OBJ spec, sections B1-B3).
        "cstype", "deg", "bmat", "step", "curv", "curv2", "surf", "parm", "trim", "hole", "scrv",
        "sp", "end", "con", "mg", "bevel", "c_interp", "d_interp", "lod", "shadow_obj", "trace_obj",
        "ctech", "stech", "maplib", "usemap"};
    return std::find(std::begin(Ignored), std::end(Ignored), k) != std::end(Ignored);
}

}  // namespace

Result<Mesh> parseObj(std::string_view text, const std::string& name) {
    Mesh mesh;
    std::vector<Token> tok;
    std::vector<uint32_t> corners;
    // Positive indices past the vertices read so far: checked once the whole file is read.
    struct Pending {
        size_t corner;  ///< position in mesh.faceIndices
        FileLoc loc;
        int64_t index;  ///< as written (1-based)
    };
    std::vector<Pending> pending;
    bool anyColor = false;
    std::vector<vec4> colors;  // one per vertex, white unless given

    LineReader lines(text);
    std::string_view line;
    while (lines.next(line)) {
        tokenize(line, tok);
        if (tok.empty()) continue;
        auto at = [&](const Token& t) { return FileLoc{name, lines.number(), t.column}; };
        std::string_view keyword = tok[0].text;

        if (keyword == "v") {
            // v x y z [w] | v x y z r g b
            if (tok.size() != 4 && tok.size() != 5 && tok.size() != 7)
                return Error(at(tok[0]),
                             stringPrintf("a vertex needs 3 coordinates (x y z [w]) or 6 "
                                          "(x y z r g b), found %zu",
                                          tok.size() - 1));
            float v[6] = {};
            for (size_t k = 1; k < tok.size(); ++k) {
                std::optional<float> f = parseFloat(tok[k].text);
                if (!f) return Error(at(tok[k]), "expected a number, found " + quoted(tok[k].text));
                if (k <= 6) v[k - 1] = *f;
            }
            if (mesh.positions.size() >= size_t(MaxElements))
                return Error(at(tok[0]), "too many vertices");
            mesh.positions.push_back(vec3(v[0], v[1], v[2]));
            if (tok.size() == 7) {
                anyColor = true;
                colors.push_back(vec4(v[3], v[4], v[5], 1.0f));
            } else {
                colors.push_back(vec4(1.0f));
            }
        } else if (keyword == "f") {
            if (tok.size() < 4)
                return Error(at(tok[0]), stringPrintf("a face needs at least 3 vertices, found %zu",
                                                      tok.size() - 1));
            corners.clear();
            for (size_t k = 1; k < tok.size(); ++k) {
                // i, i/j, i/j/k or i//k: the position index is before the first slash.
                std::string_view s = tok[k].text.substr(0, tok[k].text.find('/'));
                std::optional<int64_t> idx = parseInt(s);
                if (!idx)
                    return Error(at(tok[k]),
                                 "expected a vertex index, found " + quoted(tok[k].text));
                const int64_t count = int64_t(mesh.positions.size());
                if (*idx == 0)
                    return Error(at(tok[k]), "vertex index 0 is invalid (OBJ indices start at 1)");
                if (*idx < 0) {
                    // Relative: -1 is the last vertex read so far.
                    if (count + *idx < 0)
                        return Error(at(tok[k]), stringPrintf("relative vertex index %lld is out "
                                                              "of range (%lld vertices so far)",
                                                              (long long)*idx, (long long)count));
                    corners.push_back(uint32_t(count + *idx));
                } else {
                    if (*idx > MaxElements)
                        return Error(at(tok[k]), stringPrintf("vertex index %lld is out of range",
                                                              (long long)*idx));
                    if (*idx > count)
                        pending.push_back(
                            Pending{mesh.faceIndices.size() + corners.size(), at(tok[k]), *idx});
                    corners.push_back(uint32_t(*idx - 1));
                }
            }
            if (mesh.faceIndices.size() + corners.size() >= size_t(MaxElements))
                return Error(at(tok[0]), "too many face corners");
            mesh.addFace(corners);
        } else if (!isIgnoredObjStatement(keyword)) {
            return Error(at(tok[0]), "unknown OBJ statement " + quoted(keyword));
        }
    }
    for (const Pending& p : pending)
        if (p.index > int64_t(mesh.positions.size()))
            return Error(p.loc, stringPrintf("vertex index %lld is out of range (the file has "
                                             "%zu vertices)",
                                             (long long)p.index, mesh.positions.size()));
    if (anyColor) mesh.colors = std::move(colors);
    return mesh;
}

namespace {

// ---- OFF -----------------------------------------------------------------------------------

/// Which optional per-vertex data an OFF variant carries.
struct OffLayout {
    bool texcoords = false, colors = false, normals = false;
};

/// Parses the header keyword: [ST][C][N]OFF. nullopt and a message if it isn't one.
std::optional<OffLayout> parseOffKeyword(std::string_view k, std::string& why) {
    OffLayout layout;
    std::string_view s = k;
    if (s.size() < 3 || s.substr(s.size() - 3) != "OFF") {
        why = "missing OFF header: the file must start with OFF (or COFF, NOFF, ...), found " +
              quoted(k);
        return std::nullopt;
    }
    s.remove_suffix(3);
    if (s.substr(0, 2) == "ST") {
        layout.texcoords = true;
        s.remove_prefix(2);
    }
    if (!s.empty() && s[0] == 'C') {
        layout.colors = true;
        s.remove_prefix(1);
    }
    if (!s.empty() && s[0] == 'N') {
        layout.normals = true;
        s.remove_prefix(1);
    }
    if (!s.empty()) {
        why = "unsupported OFF variant " + quoted(k) +
              " (supported: OFF with the optional prefixes ST, C, N; not 4 or n)";
        return std::nullopt;
    }
    return layout;
}

}  // namespace

Result<Mesh> parseOff(std::string_view text, const std::string& name) {
    Mesh mesh;
    std::vector<Token> tok;
    LineReader lines(text);
    std::string_view line;
    auto at = [&](const Token& t) { return FileLoc{name, lines.number(), t.column}; };
    auto atLine = [&] { return FileLoc{name, lines.number(), 0}; };
    // The next line with tokens, or false at the end of the text.
    auto nextTokens = [&]() {
        while (lines.next(line)) {
            tokenize(line, tok);
            if (!tok.empty()) return true;
        }
        return false;
    };

    // Header keyword.
    if (!nextTokens())
        return Error(FileLoc{name, std::max(1, lines.number()), 0},
                     "missing OFF header: the file is empty");
    std::string why;
    std::optional<OffLayout> layout = parseOffKeyword(tok[0].text, why);
    if (!layout) return Error(at(tok[0]), why);
    if (tok.size() > 1 && tok[1].text == "BINARY")
        return Error(at(tok[1]), "binary OFF is not supported");

    // Counts "nv nf [ne]", on the keyword's line or the next one.
    std::vector<Token> counts(tok.begin() + 1, tok.end());
    if (counts.empty()) {
        if (!nextTokens())
            return Error(FileLoc{name, lines.number() + 1, 0},
                         "unexpected end of file: expected the counts 'nv nf ne'");
        counts = tok;
    }
    if (counts.size() < 2 || counts.size() > 3)
        return Error(at(counts[0]), stringPrintf("expected the counts 'nv nf ne', found %zu "
                                                 "numbers",
                                                 counts.size()));
    int64_t n[2] = {};
    for (int k = 0; k < 2; ++k) {
        std::optional<int64_t> c = parseInt(counts[size_t(k)].text);
        if (!c || *c < 0 || *c > MaxElements)
            return Error(at(counts[size_t(k)]),
                         "expected a non-negative count, found " + quoted(counts[size_t(k)].text));
        n[k] = *c;
    }
    if (counts.size() == 3 && !parseInt(counts[2].text))
        return Error(at(counts[2]), "expected the edge count, found " + quoted(counts[2].text));
    const int64_t nv = n[0], nf = n[1];

    // Vertices: x y z [nx ny nz] [colour] [s t].
    const size_t fixed = 3 + (layout->normals ? 3 : 0);
    const size_t tail = layout->texcoords ? 2 : 0;
    mesh.positions.reserve(size_t(std::min<int64_t>(nv, int64_t(text.size() / 6 + 1))));
    for (int64_t v = 0; v < nv; ++v) {
        if (!nextTokens())
            return Error(FileLoc{name, lines.number() + 1, 0},
                         stringPrintf("unexpected end of file: the header announced %lld "
                                      "vertices, found %lld",
                                      (long long)nv, (long long)v));
        if (tok.size() < fixed + tail)
            return Error(atLine(), stringPrintf("vertex %lld needs %zu numbers, found %zu",
                                                (long long)v, fixed + tail, tok.size()));
        float x[16] = {};
        size_t used = layout->colors || layout->texcoords ? tok.size() : fixed;
        if (used > 16)
            return Error(at(tok[16]),
                         stringPrintf("vertex %lld has too many numbers", (long long)v));
        for (size_t k = 0; k < used; ++k) {
            std::optional<float> f = parseFloat(tok[k].text);
            if (!f) return Error(at(tok[k]), "expected a number, found " + quoted(tok[k].text));
            x[k] = *f;
        }
        mesh.positions.push_back(vec3(x[0], x[1], x[2]));
        if (layout->normals) mesh.normals.push_back(vec3(x[3], x[4], x[5]));
        if (layout->colors) {
            // 3 or 4 components; a colormap index (1) or nothing gives white.
            size_t nc = tok.size() - fixed - tail;
            vec4 c(1.0f);
            if (nc == 3 || nc == 4) {
                c = vec4(x[fixed], x[fixed + 1], x[fixed + 2], nc == 4 ? x[fixed + 3] : 1.0f);
                // Integer colours are 0..255; a missing alpha stays opaque.
                if (c.x > 1.0f || c.y > 1.0f || c.z > 1.0f || c.w > 1.0f) {
                    c = c / 255.0f;
                    if (nc == 3) c.w = 1.0f;
                }
            } else if (nc > 1) {
                return Error(at(tok[fixed]),
                             stringPrintf("vertex %lld: expected 3 or 4 colour components, "
                                          "found %zu",
                                          (long long)v, nc));
            }
            mesh.colors.push_back(c);
        }
    }

    // Faces: n i0 .. i(n-1) [colour].
    std::vector<uint32_t> corners;
    for (int64_t f = 0; f < nf; ++f) {
        if (!nextTokens())
            return Error(FileLoc{name, lines.number() + 1, 0},
                         stringPrintf("unexpected end of file: the header announced %lld "
                                      "faces, found %lld",
                                      (long long)nf, (long long)f));
        std::optional<int64_t> size = parseInt(tok[0].text);
        if (!size)
            return Error(at(tok[0]),
                         "expected the face's vertex count, found " + quoted(tok[0].text));
        if (*size < 3)
            return Error(at(tok[0]), stringPrintf("face %lld has %lld vertices (at least 3 needed)",
                                                  (long long)f, (long long)*size));
        if (int64_t(tok.size()) - 1 < *size)
            return Error(atLine(), stringPrintf("face %lld announces %lld vertices but lists %zu",
                                                (long long)f, (long long)*size, tok.size() - 1));
        corners.clear();
        for (int64_t k = 1; k <= *size; ++k) {
            const Token& t = tok[size_t(k)];
            std::optional<int64_t> idx = parseInt(t.text);
            if (!idx) return Error(at(t), "expected a vertex index, found " + quoted(t.text));
            if (*idx < 0 || *idx >= nv)
                return Error(at(t), stringPrintf("vertex index %lld is out of range (%lld "
                                                 "vertices)",
                                                 (long long)*idx, (long long)nv));
            corners.push_back(uint32_t(*idx));
        }
        mesh.addFace(corners);
    }

    // Nothing but comments may follow.
    if (nextTokens())
        return Error(at(tok[0]), stringPrintf("unexpected data after the %lld vertices and %lld "
                                              "faces the header announced",
                                              (long long)nv, (long long)nf));
    return mesh;
}

namespace {

Result<std::string> readText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return Error(FileLoc{path.string()}, std::string("cannot open: ") + std::strerror(errno));
    std::ostringstream s;
    s << in.rdbuf();
    if (in.bad()) return Error(FileLoc{path.string()}, "read error");
    return s.str();
}

Status writeText(const std::string& text, const std::filesystem::path& path) {
    std::ofstream out(path, std::ios::binary);
    if (!out)
        return Error(FileLoc{path.string()}, std::string("cannot create: ") + std::strerror(errno));
    out << text;
    out.close();
    if (!out) return Error(FileLoc{path.string()}, "write error");
    return Ok{};
}

std::string lowerExtension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

/// %.9g: enough digits for any float to read back exactly.
void appendFloats(std::string& out, std::initializer_list<float> values) {
    char buf[32];
    for (float v : values) {
        std::snprintf(buf, sizeof buf, " %.9g", double(v));
        out += buf;
    }
}

}  // namespace

Result<Mesh> readObj(const std::filesystem::path& path) {
    Result<std::string> text = readText(path);
    if (!text) return text.error();
    return parseObj(*text, path.string());
}

Result<Mesh> readOff(const std::filesystem::path& path) {
    Result<std::string> text = readText(path);
    if (!text) return text.error();
    return parseOff(*text, path.string());
}

Result<Mesh> readMesh(const std::filesystem::path& path) {
    std::string ext = lowerExtension(path);
    if (ext == ".obj") return readObj(path);
    if (ext == ".off") return readOff(path);
    return Error(FileLoc{path.string()},
                 "unknown mesh format '" + ext + "' (expected .obj or .off)");
}

std::string formatObj(const Mesh& mesh) {
    std::string out =
        stringPrintf("# softgl: %d vertices, %d faces\n", mesh.vertexCount(), mesh.faceCount());
    const bool colors = mesh.colors.size() == mesh.positions.size() && mesh.hasColors();
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        const vec3& p = mesh.positions[v];
        out += "v";
        appendFloats(out, {p.x, p.y, p.z});
        if (colors) appendFloats(out, {mesh.colors[v].x, mesh.colors[v].y, mesh.colors[v].z});
        out += "\n";
    }
    for (int f = 0; f < mesh.faceCount(); ++f) {
        out += "f";
        for (uint32_t v : mesh.face(f)) out += " " + std::to_string(uint64_t(v) + 1);
        out += "\n";
    }
    return out;
}

std::string formatOff(const Mesh& mesh) {
    const bool colors = mesh.colors.size() == mesh.positions.size() && mesh.hasColors();
    const bool normals = mesh.normals.size() == mesh.positions.size() && mesh.hasNormals();
    std::string out = std::string(colors ? "C" : "") + (normals ? "N" : "") + "OFF\n";
    out += stringPrintf("%d %d 0\n", mesh.vertexCount(), mesh.faceCount());
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        const vec3& p = mesh.positions[v];
        std::string line;
        appendFloats(line, {p.x, p.y, p.z});
        if (normals) appendFloats(line, {mesh.normals[v].x, mesh.normals[v].y, mesh.normals[v].z});
        if (colors) {
            const vec4& c = mesh.colors[v];
            appendFloats(line, {c.x, c.y, c.z, c.w});
        }
        out += line.substr(1) + "\n";
    }
    for (int f = 0; f < mesh.faceCount(); ++f) {
        out += std::to_string(mesh.faceSize(f));
        for (uint32_t v : mesh.face(f)) out += " " + std::to_string(v);
        out += "\n";
    }
    return out;
}

Status writeObj(const Mesh& mesh, const std::filesystem::path& path) {
    return writeText(formatObj(mesh), path);
}

Status writeOff(const Mesh& mesh, const std::filesystem::path& path) {
    return writeText(formatOff(mesh), path);
}

Status writeMesh(const Mesh& mesh, const std::filesystem::path& path) {
    std::string ext = lowerExtension(path);
    if (ext == ".obj") return writeObj(mesh, path);
    if (ext == ".off") return writeOff(mesh, path);
    return Error(FileLoc{path.string()},
                 "unknown mesh format '" + ext + "' (expected .obj or .off)");
}

Result<HalfedgeMesh> readHalfedgeMesh(const std::filesystem::path& path) {
    Result<Mesh> mesh = readMesh(path);
    if (!mesh) return mesh.error();
    return HalfedgeMesh::fromMesh(*mesh);
}

}  // namespace sgl
