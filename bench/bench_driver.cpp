// SPDX-License-Identifier: MIT
// The driver of the issue #5 benchmark: runs every peer (cpp_bench: softgl's C++ API,
// gl_bench_softgl: softgl's GL API, gl_bench_mesa: Mesa's llvmpipe through OSMesa) in its own
// process for every size, mesh, mode and thread count, with the environment of issue #5
// (GLIBC_TUNABLES, LP_NUM_THREADS, SOFTGL_THREADS), compares the last frames pixel by pixel,
// saves them as PNGs and writes the table (markdown) that scripts/bench.sh puts into
// docs/PERFORMANCE.md.
//
//   bench_driver --bin DIR --out DIR [--table FILE] [--size WxH]... [--threads 1,2]
//                [--mesh NAME SPEC WARMUP FRAMES RUNS]... [--clear WARMUP FRAMES RUNS]
//                [--modes black,lambert,...]
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "util/image.h"
#include "util/string_printf.h"

namespace {

namespace fs = std::filesystem;

enum Peer { Cpp, Gl, Mesa, PeerCount };
const char* const kPeerExe[PeerCount] = {"cpp_bench", "gl_bench_softgl", "gl_bench_mesa"};
const char* const kPeerName[PeerCount] = {"softgl-cpp", "softgl-gl", "llvmpipe"};

struct MeshSpec {
    std::string name, spec;
    int warmup = 2, frames = 5, runs = 3;
};

struct Options {
    fs::path bin, out, table;
    std::vector<std::pair<int, int>> sizes;
    std::vector<int> threads;
    std::vector<MeshSpec> meshes;
    MeshSpec clear{"-", "-", 10, 50, 5};
    std::vector<std::string> modes{"black", "lambert", "phong", "immediate", "wire"};
    /// Processes per peer and row, run interleaved (peer A, B, C, A, B, C, ...); the row
    /// reports the one with the median time. A shared machine's slow spells then hit every
    /// peer alike instead of one peer's only process.
    int processes = 1;
};

// Which peers run a mode: the C++ API has no immediate mode, the GL API no GLSL.
bool peerRuns(Peer p, const std::string& mode) {
    if (p == Cpp) return mode != "immediate";
    if (p == Gl) return mode != "phong";
    return true;
}

struct Run {
    bool ok = false;
    std::string error;  ///< why not ok
    double ms = 0;
    std::string runs;
    long rssKb = 0;
    std::string info;
    std::vector<uint8_t> image;  ///< last frame, row 0 at the bottom
};

std::string shellQuote(const std::string& s) {
    std::string r = "'";
    for (char c : s) r += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return r + "'";
}

Run runPeer(const Options& o, Peer peer, const MeshSpec& mesh, const std::string& mode, int w,
            int h, int threads) {
    Run r;
    const fs::path raw = o.out / sgl::stringPrintf("last_%s.rgba", kPeerExe[peer]);
    fs::remove(raw);
    const std::string cmd = sgl::stringPrintf(
        "GLIBC_TUNABLES=glibc.malloc.trim_threshold=268435456 LP_NUM_THREADS=%d "
        "SOFTGL_THREADS=%d %s --mesh %s --mode %s --size %dx%d --warmup %d --frames %d "
        "--runs %d --image %s",
        threads, threads, shellQuote((o.bin / kPeerExe[peer]).string()).c_str(),
        shellQuote(mesh.spec).c_str(), mode.c_str(), w, h, mesh.warmup, mesh.frames, mesh.runs,
        shellQuote(raw.string()).c_str());
    std::fflush(stdout);
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) {
        r.error = "popen failed";
        return r;
    }
    std::string outText;
    char buf[4096];
    while (size_t n = fread(buf, 1, sizeof buf, p)) outText.append(buf, n);
    const int status = pclose(p);
    if (WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) > 128)) {
        const int sig = WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status) - 128;
        r.error = sgl::stringPrintf("crashed (signal %d): %s", sig, cmd.c_str());
        return r;
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        r.error = sgl::stringPrintf("exit %d: %s", WEXITSTATUS(status), cmd.c_str());
        return r;
    }
    const size_t at = outText.find("RESULT ");
    if (at == std::string::npos) {
        r.error = "no RESULT line: " + cmd;
        return r;
    }
    std::istringstream line(outText.substr(at + 7));
    std::string tok;
    while (line >> tok) {
        if (tok.rfind("ms=", 0) == 0)
            r.ms = std::atof(tok.c_str() + 3);
        else if (tok.rfind("runs=", 0) == 0)
            r.runs = tok.substr(5);
        else if (tok.rfind("rss_kb=", 0) == 0)
            r.rssKb = std::atol(tok.c_str() + 7);
        else if (tok.rfind("info=", 0) == 0) {
            std::string rest;
            std::getline(line, rest);
            r.info = tok.substr(5) + rest;
            break;
        }
    }
    std::ifstream in(raw, std::ios::binary);
    r.image.assign(std::istreambuf_iterator<char>(in), {});
    if (r.image.size() != size_t(w) * size_t(h) * 4) {
        r.error = "no image: " + cmd;
        return r;
    }
    fs::remove(raw);
    r.ok = true;
    return r;
}

struct Diff {
    long pixels = 0, large = 0;  ///< differing pixels; of those, more than 16 levels apart
};

Diff compare(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    Diff d;
    for (size_t i = 0; i + 3 < a.size(); i += 4) {
        int m = 0;
        for (int k = 0; k < 4; ++k) m = std::max(m, std::abs(int(a[i + k]) - int(b[i + k])));
        d.pixels += m > 0;
        d.large += m > 16;
    }
    return d;
}

// Bottom-up RGBA to a top-down Image.
sgl::Image toImage(const std::vector<uint8_t>& rgba, int w, int h) {
    sgl::Image img(w, h);
    for (int y = 0; y < h; ++y)
        std::memcpy(img.pixel(0, h - 1 - y), &rgba[size_t(y) * size_t(w) * 4], size_t(w) * 4);
    return img;
}

// The differing pixels in red over a dimmed copy of `a`.
sgl::Image diffImage(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, int w, int h) {
    std::vector<uint8_t> d(a.size());
    for (size_t i = 0; i + 3 < a.size(); i += 4) {
        const bool same = std::memcmp(&a[i], &b[i], 4) == 0;
        for (int k = 0; k < 3; ++k) d[i + k] = same ? uint8_t(a[i + k] / 4) : (k == 0 ? 255 : 0);
        d[i + 3] = 255;
    }
    return toImage(d, w, h);
}

void savePng(const fs::path& path, const sgl::Image& img) {
    if (auto st = sgl::writePng(path.string(), img); !st)
        std::fprintf(stderr, "bench_driver: %s\n", st.error().message.c_str());
}

std::string fmtMs(const Run& r) { return r.ok ? sgl::stringPrintf("%.2f", r.ms) : "fail"; }
std::string fmtRatio(const Run& softgl, const Run& mesa) {
    if (!softgl.ok || !mesa.ok || softgl.ms <= 0) return "–";
    return sgl::stringPrintf("%.2f×", mesa.ms / softgl.ms);
}
std::string fmtRss(const Run& r) {
    return r.ok ? sgl::stringPrintf("%.0f", double(r.rssKb) / 1024.0) : "–";
}

/// One row of the table, kept for the targets section.
struct RowResult {
    std::string size, mesh, mode;
    int threads = 0;
    Run run[PeerCount];
};

/// The targets of issue #5, checked against this run's rows: for every row a target covers,
/// every softgl peer that ran it must reach the fps ratio (llvmpipe ms / softgl ms), and no
/// softgl peer may use more peak memory than llvmpipe.
std::string targetsSection(const std::vector<RowResult>& rows) {
    struct Target {
        const char* what;
        double ratio;  ///< 0: the memory target
        bool (*covers)(const RowResult&);
    };
    const Target targets[] = {
        {"every bunny 1920x1080 mode at least 4x llvmpipe's fps", 4.0,
         [](const RowResult& r) {
             return r.size == "1920x1080" && r.mesh == "bunny" && r.mode != "clear";
         }},
        {"the 1M sphere at least 3x", 3.0,
         [](const RowResult& r) { return r.mesh == "sphere-1M"; }},
        {"the fill-bound small-bunny phong at least 1.5x", 1.5,
         [](const RowResult& r) { return r.mesh == "bunny-npm" && r.mode == "phong"; }},
        {"peak memory no higher than llvmpipe's", 0.0, [](const RowResult&) { return true; }},
    };
    std::ostringstream out;
    out << "## Targets (issue #5), checked on this run\n\n"
           "| target | rows | met | worst (row: softgl peer) |\n|---|--:|--:|---|\n";
    for (const Target& t : targets) {
        int n = 0, met = 0;
        double worst = 1e300;
        std::string worstRow = "–";
        for (const RowResult& r : rows) {
            if (!t.covers(r) || !r.run[Mesa].ok) continue;
            bool ok = true, any = false;
            for (int p = Cpp; p <= Gl; ++p) {
                if (!peerRuns(Peer(p), r.mode) || !r.run[p].ok) continue;
                any = true;
                const double v = t.ratio > 0 ? r.run[Mesa].ms / r.run[p].ms
                                             : double(r.run[Mesa].rssKb) / double(r.run[p].rssKb);
                const double need = t.ratio > 0 ? t.ratio : 1.0;
                ok = ok && v >= need;
                if (v < worst) {
                    worst = v;
                    worstRow = sgl::stringPrintf("%s %s %s %d thr: %s %.2f×%s", r.size.c_str(),
                                                 r.mesh.c_str(), r.mode.c_str(), r.threads,
                                                 kPeerName[p], v, t.ratio > 0 ? "" : " (memory)");
                }
            }
            if (!any) continue;
            ++n;
            met += ok ? 1 : 0;
        }
        out << "| " << t.what << " | " << n << " | " << met << " | " << worstRow << " |\n";
    }
    out << "\nA row meets a speed target when every softgl peer that ran it reaches the ratio "
           "at that thread count; the memory target compares peak RSS (llvmpipe / softgl).\n\n";
    return out.str();
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, sep))
        if (!item.empty()) out.push_back(item);
    return out;
}

int usage() {
    std::fprintf(stderr,
                 "usage: bench_driver --bin DIR --out DIR [--table FILE] [--size WxH]... "
                 "[--threads 1,2] [--mesh NAME SPEC WARMUP FRAMES RUNS]... "
                 "[--clear WARMUP FRAMES RUNS] [--modes black,lambert,phong,immediate,wire]\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto need = [&](int n) { return i + n < argc; };
        if (a == "--bin" && need(1))
            o.bin = argv[++i];
        else if (a == "--out" && need(1))
            o.out = argv[++i];
        else if (a == "--table" && need(1))
            o.table = argv[++i];
        else if (a == "--size" && need(1)) {
            int w = 0, h = 0;
            if (std::sscanf(argv[++i], "%dx%d", &w, &h) != 2) return usage();
            o.sizes.emplace_back(w, h);
        } else if (a == "--threads" && need(1)) {
            for (const auto& t : split(argv[++i], ',')) o.threads.push_back(std::atoi(t.c_str()));
        } else if (a == "--processes" && need(1)) {
            o.processes = std::max(1, std::atoi(argv[++i]));
        } else if (a == "--modes" && need(1)) {
            o.modes = split(argv[++i], ',');
        } else if (a == "--mesh" && need(5)) {
            MeshSpec m{argv[i + 1], argv[i + 2], std::atoi(argv[i + 3]), std::atoi(argv[i + 4]),
                       std::atoi(argv[i + 5])};
            o.meshes.push_back(m);
            i += 5;
        } else if (a == "--clear" && need(3)) {
            o.clear = {"-", "-", std::atoi(argv[i + 1]), std::atoi(argv[i + 2]),
                       std::atoi(argv[i + 3])};
            i += 3;
        } else {
            return usage();
        }
    }
    if (o.bin.empty() || o.out.empty()) return usage();
    if (o.sizes.empty()) o.sizes = {{640, 480}};
    if (o.threads.empty()) o.threads = {1, 2};
    fs::create_directories(o.out);

    std::ostringstream table;
    std::vector<std::string> problems;
    std::string mesaVersion, softglInfo;
    std::vector<RowResult> rows;
    table << "| size | mesh | mode | thr | softgl C++ ms | softgl GL ms | llvmpipe ms | "
             "fps ratio C++ | fps ratio GL | peak RSS MiB C++ / GL / llvmpipe | "
             "differing px C++ / GL (>16 levels) |\n"
          << "|---|---|---|--:|--:|--:|--:|--:|--:|--:|--:|\n";
    std::FILE* csv = std::fopen((o.out / "results.csv").string().c_str(), "w");
    if (csv) std::fprintf(csv, "size,mesh,mode,threads,peer,ms,runs,rss_kb,ok\n");

    for (const auto& [w, h] : o.sizes) {
        // The clear mode once per size, then every mesh in every mode.
        std::vector<std::pair<MeshSpec, std::string>> jobs{{o.clear, "clear"}};
        for (const MeshSpec& m : o.meshes)
            for (const std::string& mode : o.modes) jobs.emplace_back(m, mode);
        for (const auto& [mesh, mode] : jobs) {
            std::map<int, std::vector<uint8_t>> softglByThreads[PeerCount];
            for (int threads : o.threads) {
                Run r[PeerCount];
                std::vector<Run> tries[PeerCount];
                for (int rep = 0; rep < o.processes; ++rep)
                    for (int p = 0; p < PeerCount; ++p)
                        if (peerRuns(Peer(p), mode))
                            tries[p].push_back(runPeer(o, Peer(p), mesh, mode, w, h, threads));
                for (int p = 0; p < PeerCount; ++p) {
                    if (!peerRuns(Peer(p), mode)) continue;
                    // The median process by time (any failure is reported and wins, so a
                    // problem is never hidden by the other processes); peak RSS the largest.
                    std::vector<Run>& t = tries[p];
                    std::sort(t.begin(), t.end(), [](const Run& a, const Run& b) {
                        return a.ok != b.ok ? !a.ok : a.ms < b.ms;
                    });
                    r[p] = t[t.front().ok ? t.size() / 2 : 0];
                    for (const Run& x : t) r[p].rssKb = std::max(r[p].rssKb, x.rssKb);
                    if (t.size() > 1) {
                        std::string all;
                        for (const Run& x : t) all += (all.empty() ? "" : "|") + x.runs;
                        r[p].runs = all;
                    }
                    if (!r[p].ok) problems.push_back(r[p].error);
                    if (p == Mesa && r[p].ok) mesaVersion = r[p].info;
                    if (p == Cpp && r[p].ok) softglInfo = r[p].info;
                    if (csv)
                        std::fprintf(csv, "%dx%d,%s,%s,%d,%s,%.4f,%s,%ld,%d\n", w, h,
                                     mesh.name.c_str(), mode.c_str(), threads, kPeerName[p],
                                     r[p].ms, r[p].runs.c_str(), r[p].rssKb, int(r[p].ok));
                }
                // Images: each softgl peer against llvmpipe; PNGs of the last thread count.
                std::string diffs[2] = {"–", "–"};
                const std::string stem =
                    sgl::stringPrintf("%dx%d_%s_%s", w, h, mesh.name.c_str(), mode.c_str());
                for (int p = Cpp; p <= Gl; ++p) {
                    if (!r[p].ok) continue;
                    auto& prev = softglByThreads[p];
                    for (const auto& [t, img] : prev)
                        if (img != r[p].image)
                            problems.push_back(sgl::stringPrintf(
                                "%s %s %s: %s image differs between %d and %d threads",
                                stem.c_str(), kPeerName[p], mode.c_str(), kPeerName[p], t,
                                threads));
                    prev[threads] = r[p].image;
                    if (!r[Mesa].ok) continue;
                    const Diff d = compare(r[p].image, r[Mesa].image);
                    diffs[p] = sgl::stringPrintf("%ld (%ld)", d.pixels, d.large);
                    if (threads == o.threads.back() && d.pixels > 0)
                        savePng(o.out / (stem + "_diff_" + kPeerName[p] + ".png"),
                                diffImage(r[p].image, r[Mesa].image, w, h));
                }
                if (threads == o.threads.back())
                    for (int p = 0; p < PeerCount; ++p)
                        if (r[p].ok)
                            savePng(o.out / (stem + "_" + kPeerName[p] + ".png"),
                                    toImage(r[p].image, w, h));
                const std::string row = sgl::stringPrintf(
                    "| %dx%d | %s | %s | %d | %s | %s | %s | %s | %s | %s / %s / %s | %s / %s |", w,
                    h, mesh.name.c_str(), mode.c_str(), threads,
                    peerRuns(Cpp, mode) ? fmtMs(r[Cpp]).c_str() : "–",
                    peerRuns(Gl, mode) ? fmtMs(r[Gl]).c_str() : "–", fmtMs(r[Mesa]).c_str(),
                    fmtRatio(r[Cpp], r[Mesa]).c_str(), fmtRatio(r[Gl], r[Mesa]).c_str(),
                    fmtRss(r[Cpp]).c_str(), fmtRss(r[Gl]).c_str(), fmtRss(r[Mesa]).c_str(),
                    diffs[0].c_str(), diffs[1].c_str());
                table << row << "\n";
                RowResult rr;
                rr.size = sgl::stringPrintf("%dx%d", w, h);
                rr.mesh = mesh.name;
                rr.mode = mode;
                rr.threads = threads;
                for (int p = 0; p < PeerCount; ++p) rr.run[p] = r[p];
                rr.run[Cpp].image.clear();
                rr.run[Gl].image.clear();
                rr.run[Mesa].image.clear();
                rows.push_back(std::move(rr));
                std::printf("%s\n", row.c_str());
                std::fflush(stdout);
            }
        }
    }
    if (csv) std::fclose(csv);

    std::ostringstream doc;
    doc << table.str() << "\n";
    doc << targetsSection(rows);
    if (!mesaVersion.empty()) doc << "llvmpipe: `" << mesaVersion << "`.\n\n";
    if (!softglInfo.empty())
        doc << "softgl (last C++ peer run; the triangle kernel build is the CPU's best unless "
               "SOFTGL_SIMD names one): `"
            << softglInfo << "`.\n\n";
    if (problems.empty()) {
        doc << "Every peer ran every scene; softgl's images are identical across thread "
               "counts.\n";
    } else {
        doc << "Problems:\n\n";
        for (const std::string& p : problems) doc << "- " << p << "\n";
    }
    if (!o.table.empty()) {
        std::ofstream t(o.table);
        t << doc.str();
    }
    if (!problems.empty()) {
        std::fprintf(stderr, "bench_driver: %zu problem(s):\n", problems.size());
        for (const std::string& p : problems) std::fprintf(stderr, "  %s\n", p.c_str());
        return 1;
    }
    return 0;
}
