// SPDX-License-Identifier: MIT
#include "app/cli.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "app/catalog.h"
#include "util/gif_writer.h"
#include "util/image.h"
#include "util/string_printf.h"

namespace sgl {

Result<ImageSize> parseImageSize(std::string_view text) {
    const std::string shown(text);
    const auto notASize = [&] {
        return Error(stringPrintf("'%s' is not WxH (for example 256x256)", shown.c_str()));
    };
    const size_t sep = text.find_first_of("xX");
    if (sep == std::string_view::npos) return notASize();
    // Parses one side: decimal digits only (from_chars alone would accept a leading '-').
    const auto side = [](std::string_view s, int& v) {
        if (s.empty() || s.find_first_not_of("0123456789") != std::string_view::npos) return false;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec == std::errc::result_out_of_range) {
            v = MaxImageSide + 1;  // reported as too large below
            return true;
        }
        return ec == std::errc() && end == s.data() + s.size();
    };
    ImageSize size;
    if (!side(text.substr(0, sep), size.width) || !side(text.substr(sep + 1), size.height))
        return notASize();
    if (size.width < 1 || size.height < 1 || size.width > MaxImageSide ||
        size.height > MaxImageSide)
        return Error(
            stringPrintf("'%s' has a side outside 1..%d pixels", shown.c_str(), MaxImageSide));
    return size;
}

namespace {

/// A finite decimal number, all of `text` (strtod alone would skip leading spaces and
/// accept "inf", "nan", hex floats and overflow to infinity).
bool parseFinite(const std::string& text, double& value) {
    if (text.empty() || text.find_first_of(" \t\n\rxXnN") != std::string::npos) return false;
    char* end = nullptr;
    value = std::strtod(text.c_str(), &end);
    return end == text.c_str() + text.size() && std::isfinite(value);
}

}  // namespace

Result<vec2> parsePoint(std::string_view text) {
    const std::string shown(text);
    const size_t comma = text.find(',');
    double x = 0.0, y = 0.0;
    if (comma == std::string_view::npos || !parseFinite(std::string(text.substr(0, comma)), x) ||
        !parseFinite(std::string(text.substr(comma + 1)), y))
        return Error(stringPrintf("'%s' is not X,Y (for example 120,64)", shown.c_str()));
    return vec2(float(x), float(y));
}

ImageSize gallerySizeOfAnimation(ImageSize still) {
    return {std::max(1, still.width / 2), std::max(1, still.height / 2)};
}

namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------
// Text shared by list and gallery.

/// The sections in gallery order, with their headings.
struct Section {
    const char* name;
    const char* heading;
};
constexpr Section Sections[] = {
    {"core", "Core scenes"},
    {"assignment", "Assignment tasks"},
    {"lecture", "Lecture demos"},
};

std::vector<const CatalogEntry*> entriesOf(std::string_view section) {
    std::vector<const CatalogEntry*> r;
    for (const CatalogEntry& e : catalog())
        if (e.section == section) r.push_back(&e);
    return r;
}

const char* kindName(ParamSpec::Kind kind) {
    switch (kind) {
        case ParamSpec::Kind::Float:
            return "float";
        case ParamSpec::Kind::Int:
            return "int";
        case ParamSpec::Kind::Bool:
            return "bool";
        case ParamSpec::Kind::Choice:
            return "choice";
        case ParamSpec::Kind::Text:
            return "text";
    }
    UNREACHABLE();
}

/// The values a parameter takes: "0..10", "a|b|c", "true|false" or "any text". Ranges
/// apply when min < max, as Params::make checks them.
std::string valuesOf(const ParamSpec& p) {
    switch (p.kind) {
        case ParamSpec::Kind::Float:
        case ParamSpec::Kind::Int:
            if (!(p.min < p.max)) return "any";
            return p.kind == ParamSpec::Kind::Int
                       ? stringPrintf("%lld..%lld", (long long)p.min, (long long)p.max)
                       : stringPrintf("%g..%g", p.min, p.max);
        case ParamSpec::Kind::Bool:
            return "true|false";
        case ParamSpec::Kind::Choice: {
            std::string s;
            for (const std::string& c : p.choices) s += (s.empty() ? "" : "|") + c;
            return s;
        }
        case ParamSpec::Kind::Text:
            return "any text";
    }
    UNREACHABLE();
}

/// Escapes text for HTML element content and attribute values.
std::string htmlEscape(std::string_view s) {
    std::string r;
    for (char c : s) {
        switch (c) {
            case '&':
                r += "&amp;";
                break;
            case '<':
                r += "&lt;";
                break;
            case '>':
                r += "&gt;";
                break;
            case '"':
                r += "&quot;";
                break;
            default:
                r += c;
        }
    }
    return r;
}

std::string sizeText(ImageSize s) { return stringPrintf("%dx%d", s.width, s.height); }

// ---------------------------------------------------------------------------------------
// Progress on the error stream: a bar redrawn in place on a terminal, otherwise a line at
// every tenth of the work (so logs stay short).

class Progress {
  public:
    Progress(std::ostream& err, bool terminal, bool quiet, std::string label, int total)
        : err_(err),
          terminal_(terminal),
          quiet_(quiet),
          label_(std::move(label)),
          total_(std::max(total, 1)) {}

    void update(int done, std::string_view detail = {}) {
        if (quiet_) return;
        if (terminal_) {
            constexpr int Width = 30;
            const int filled = int(int64_t(done) * Width / total_);
            std::string line = "\r" + label_ + " [" + std::string(size_t(filled), '#') +
                               std::string(size_t(Width - filled), '.') + "] " +
                               std::to_string(done) + "/" + std::to_string(total_);
            if (!detail.empty()) line += " " + std::string(detail);
            // Pad over a longer previous line.
            const size_t shown = line.size();
            if (shown < lastWidth_) line += std::string(lastWidth_ - shown, ' ');
            lastWidth_ = shown;
            err_ << line << std::flush;
            return;
        }
        const int tenth = int(int64_t(done) * 10 / total_);
        if (tenth > lastTenth_ || done == total_) {
            if (done == lastDone_) return;
            lastTenth_ = tenth;
            lastDone_ = done;
            err_ << label_ << ": " << done << "/" << total_;
            if (!detail.empty()) err_ << " " << detail;
            err_ << '\n';
        }
    }
    /// Ends the bar's line.
    void finish() {
        if (!quiet_ && terminal_) err_ << '\n';
    }

  private:
    std::ostream& err_;
    bool terminal_, quiet_;
    std::string label_;
    int total_;
    int lastTenth_ = 0, lastDone_ = -1;
    size_t lastWidth_ = 0;
};

/// What a command may use while it runs.
struct Streams {
    std::ostream& out;
    std::ostream& err;
    bool errIsTerminal;
};

// ---------------------------------------------------------------------------------------
// Validators: bad values are usage errors reported by the parser, before any work starts.

CLI::Validator finiteValidator(std::string what, double min, double max, bool minOpen) {
    return CLI::Validator(
        [=](std::string& s) {
            double v = 0.0;
            if (!parseFinite(s, v)) return "'" + s + "' is not a finite number of " + what;
            if (v < min || v > max || (minOpen && v == min))
                return stringPrintf("'%s' must be %s %g and at most %g %s", s.c_str(),
                                    minOpen ? "more than" : "at least", min, max, what.c_str());
            return std::string();
        },
        "NUMBER");
}

CLI::Validator existingFileValidator() {
    return CLI::Validator(
        [](std::string& s) {
            std::error_code ec;
            if (!fs::exists(s, ec)) return "'" + s + "': no such file";
            if (fs::is_directory(s, ec)) return "'" + s + "' is a folder, not a file";
            return std::string();
        },
        "FILE");
}

// ---------------------------------------------------------------------------------------
// The options shared by the subcommands that render an entry: NAME, --time, --size, --set.

struct EntryOptions {
    std::string name;
    double time = 0.0;
    CLI::Option* timeOption = nullptr;
    std::string sizeText;
    std::vector<std::string> sets;

    // Filled by resolve().
    const CatalogEntry* entry = nullptr;
    ImageSize size;
    Params params;

    void addName(CLI::App& cmd) {
        cmd.add_option("NAME", name, "Task, demo or scene name (see 'softgl list')")
            ->required()
            ->check(CLI::Validator(
                [](std::string& s) {
                    return findEntry(s) ? std::string()
                                        : "no task, demo or scene called '" + s +
                                              "' ('softgl list' shows the names)";
                },
                "NAME"));
    }
    void addTime(CLI::App& cmd, const char* help) {
        timeOption = cmd.add_option("--time,-t", time, help)
                         ->check(finiteValidator("seconds", -1e9, 1e9, false));
    }
    void addSize(CLI::App& cmd, const char* help =
                                    "Image size in pixels, WxH (default: the "
                                    "entry's own canvas size)") {
        cmd.add_option("--size", sizeText, help)
            ->check(CLI::Validator(
                [](std::string& s) {
                    Result<ImageSize> r = parseImageSize(s);
                    return r ? std::string() : r.error().message;
                },
                "WxH"));
    }
    void addSet(CLI::App& cmd) {
        cmd.add_option("--set", sets,
                       "Parameters as key=value (several may follow one --set); 'softgl list' "
                       "shows each entry's keys")
            ->check(CLI::Validator(
                [](std::string& s) {
                    Result<std::pair<std::string, std::string>> r = parseSetting(s);
                    return r ? std::string() : r.error().message;
                },
                "KEY=VALUE"));
    }

    /// Looks up `entryName`, the size (--size or the entry's) and the parameters (`extra`
    /// settings first, then --set; the time is --time or `defaultTime`). Errors are usage
    /// errors and name the entry.
    Status resolve(const std::string& entryName, double defaultTime,
                   std::vector<std::pair<std::string, std::string>> extra = {}) {
        entry = findEntry(entryName);
        if (!entry) return Error("no task, demo or scene called '" + entryName + "'");
        size = {entry->defaultWidth, entry->defaultHeight};
        if (!sizeText.empty()) {
            Result<ImageSize> s = parseImageSize(sizeText);
            if (!s) return Error("--size: " + s.error().message);
            size = *s;
        }
        for (const std::string& text : sets) {
            Result<std::pair<std::string, std::string>> kv = parseSetting(text);
            if (!kv) return Error("--set: " + kv.error().message);
            extra.push_back(std::move(*kv));
        }
        const double t = timeOption && timeOption->count() ? time : defaultTime;
        Result<Params> p = Params::make(entry->params, extra, t);
        if (!p) return Error(entry->name + ": " + p.error().message);
        params = std::move(*p);
        return Ok{};
    }
};

// ---------------------------------------------------------------------------------------
// Subcommands.

/// One subcommand. add() registers it and its options; when it was chosen, prepare()
/// checks what the parser could not (errors are usage errors, exit status 2) and run()
/// does the work (errors exit with status 1).
class Command {
  public:
    virtual ~Command() = default;
    virtual CLI::App* add(CLI::App& app) = 0;
    virtual Status prepare() { return Ok{}; }
    virtual Status run(const Streams& io) = 0;
};

class ListCommand final : public Command {
  public:
    CLI::App* add(CLI::App& app) override {
        CLI::App* cmd = app.add_subcommand(
            "list", "List every task, demo and scene by section, with its parameters");
        cmd->add_flag("--verbose,-v", verbose_, "Also print each entry's explanation");
        cmd->add_flag("--names", namesOnly_, "Print only the names, one per line");
        return cmd;
    }
    Status run(const Streams& io) override {
        if (namesOnly_) {
            for (const CatalogEntry& e : catalog()) io.out << e.name << '\n';
            return Ok{};
        }
        size_t width = 0;
        for (const CatalogEntry& e : catalog()) width = std::max(width, e.name.size());
        bool first = true;
        for (const Section& section : Sections) {
            const std::vector<const CatalogEntry*> entries = entriesOf(section.name);
            io.out << (first ? "" : "\n") << section.heading << " (" << section.name << "):\n";
            first = false;
            if (entries.empty()) io.out << "  (none)\n";
            for (const CatalogEntry* e : entries) {
                io.out << "  " << e->name << std::string(width + 2 - e->name.size(), ' ')
                       << e->title << "  [" << e->defaultWidth << "x" << e->defaultHeight
                       << (e->animated ? ", animated" : "") << (e->pick ? ", pick" : "") << "]\n";
                if (verbose_) io.out << "      " << e->explanation << '\n';
                for (const ParamSpec& p : e->params) {
                    const std::string set = p.name + "=" + p.defaultValue;
                    io.out << "      --set " << set
                           << std::string(set.size() < 24 ? 24 - set.size() : 1, ' ')
                           << kindName(p.kind) << " " << valuesOf(p) << ": " << p.description
                           << '\n';
                }
            }
        }
        return Ok{};
    }

  private:
    bool verbose_ = false;
    bool namesOnly_ = false;
};

class RenderCommand final : public Command {
  public:
    CLI::App* add(CLI::App& app) override {
        CLI::App* cmd = app.add_subcommand("render", "Render one task, demo or scene to a PNG");
        opts_.addName(*cmd);
        opts_.addTime(*cmd, "Time in seconds (default: the entry's gallery still time)");
        opts_.addSize(*cmd);
        opts_.addSet(*cmd);
        cmd->add_option("-o,--output", output_, "Output PNG file (default: NAME.png)");
        return cmd;
    }
    Status prepare() override {
        const CatalogEntry* e = findEntry(opts_.name);
        return opts_.resolve(opts_.name, e ? e->stillTime : 0.0);
    }
    Status run(const Streams& io) override {
        const CatalogEntry& e = *opts_.entry;
        const std::string path = output_.empty() ? e.name + ".png" : output_;
        Result<Image> image = renderEntry(e, opts_.size.width, opts_.size.height, opts_.params);
        if (!image) return Error(e.name + ": " + image.error().toString());
        if (Status s = writePng(path, *image); !s) return s;
        io.out << "wrote " << path << " (" << sizeText(opts_.size)
               << ", t = " << opts_.params.timeSeconds << " s)\n";
        return Ok{};
    }

  private:
    EntryOptions opts_;
    std::string output_;
};

/// The frames of an animation: count and per-frame delays in 1/100 s that add up to the
/// length (so 30 fps alternates 3 and 4).
struct FrameTiming {
    int count = 0;
    std::vector<int> delaysCs;
};

FrameTiming frameTiming(double seconds, double fps) {
    FrameTiming t;
    t.count = std::max(1, int(std::lround(seconds * fps)));
    t.delaysCs.resize(size_t(t.count));
    for (int i = 0; i < t.count; ++i)
        t.delaysCs[size_t(i)] =
            int(std::lround((i + 1) * 100.0 / fps) - std::lround(i * 100.0 / fps));
    return t;
}

/// Renders `seconds` of `entry` at `fps` from `params.timeSeconds` on, into a GIF at `path`
/// or, when `frameDir` is set, numbered PNGs NAME-0000.png ... in that folder. Calls
/// `onFrame(n)` after the n-th frame.
Status writeAnimation(const CatalogEntry& entry, ImageSize size, const Params& params,
                      double seconds, double fps, const std::string& path, bool frameDir,
                      const std::function<void(int)>& onFrame) {
    const FrameTiming timing = frameTiming(seconds, fps);
    std::optional<GifWriter> gif;
    if (!frameDir) {
        Result<GifWriter> w = GifWriter::create(path, size.width, size.height);
        if (!w) return w.error();
        gif.emplace(std::move(*w));
    }
    Params frameParams = params;
    for (int i = 0; i < timing.count; ++i) {
        frameParams.timeSeconds = params.timeSeconds + double(i) / fps;
        Result<Image> image = renderEntry(entry, size.width, size.height, frameParams);
        if (!image)
            return Error(stringPrintf("%s at t = %g s: %s", entry.name.c_str(),
                                      frameParams.timeSeconds, image.error().toString().c_str()));
        if (gif) {
            if (Status s = gif->addFrame(*image, timing.delaysCs[size_t(i)]); !s) return s;
        } else {
            const std::string file =
                (fs::path(path) / stringPrintf("%s-%04d.png", entry.name.c_str(), i)).string();
            if (Status s = writePng(file, *image); !s) return s;
        }
        onFrame(i + 1);
    }
    if (gif) return gif->close();
    return Ok{};
}

bool endsWithGif(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".gif";
}

/// GIF delays are whole 1/100 s, and viewers stretch delays under 2/100 s.
constexpr double MaxGifFps = 50.0;
constexpr double MaxFps = 120.0;
constexpr double MaxAnimationSeconds = 3600.0;

class AnimateCommand final : public Command {
  public:
    CLI::App* add(CLI::App& app) override {
        CLI::App* cmd = app.add_subcommand(
            "animate", "Render an animation to a GIF, or to a folder of numbered PNGs");
        opts_.addName(*cmd);
        secondsOption_ = cmd->add_option("--seconds,-s", seconds_,
                                         "Length in seconds (default: the entry's gallery "
                                         "animation length)")
                             ->check(finiteValidator("seconds", 0.0, MaxAnimationSeconds, true));
        cmd->add_option("--fps", fps_, "Frames per second (at most 50 for a GIF)")
            ->default_val(10.0)
            ->check(finiteValidator("frames per second", 0.0, MaxFps, true));
        opts_.addTime(*cmd, "Time of the first frame in seconds (default 0)");
        opts_.addSize(*cmd);
        opts_.addSet(*cmd);
        cmd->add_option("-o,--output", output_,
                        "Output .gif file, or a folder (ending in '/' or existing) for "
                        "NAME-0000.png ... (default: NAME.gif)");
        cmd->add_flag("--quiet,-q", quiet_, "No progress output");
        return cmd;
    }
    Status prepare() override {
        if (Status s = opts_.resolve(opts_.name, 0.0); !s) return s;
        const CatalogEntry& e = *opts_.entry;
        if (!secondsOption_->count()) {
            if (e.animationSeconds <= 0.0)
                return Error(e.name + " has no animation length of its own; give --seconds");
            seconds_ = e.animationSeconds;
        }
        if (output_.empty()) output_ = e.name + ".gif";
        std::error_code ec;
        frameDir_ = output_.back() == '/' || fs::is_directory(output_, ec);
        if (!frameDir_ && !endsWithGif(output_))
            return Error("-o " + output_ + ": give a .gif file or a folder ending in '/'");
        if (!frameDir_ && fps_ > MaxGifFps)
            return Error(
                stringPrintf("--fps %g: a GIF takes at most %g (frames last whole "
                             "1/100 s); a frame folder takes up to %g",
                             fps_, MaxGifFps, MaxFps));
        return Ok{};
    }
    Status run(const Streams& io) override {
        const CatalogEntry& e = *opts_.entry;
        if (frameDir_) {
            std::error_code ec;
            fs::create_directories(output_, ec);
            if (ec) return Error(output_ + ": cannot create folder: " + ec.message());
        }
        if (!e.animated)
            io.err << "softgl: warning: " << e.name
                   << " is not animated; every frame is the same\n";
        const FrameTiming timing = frameTiming(seconds_, fps_);
        Progress progress(io.err, io.errIsTerminal, quiet_, "animate " + e.name, timing.count);
        const Status written =
            writeAnimation(e, opts_.size, opts_.params, seconds_, fps_, output_, frameDir_,
                           [&](int frames) { progress.update(frames); });
        progress.finish();
        if (!written) return written;
        io.out << "wrote " << timing.count << " frames to " << output_ << " ("
               << sizeText(opts_.size) << ", " << fps_ << " fps)\n";
        return Ok{};
    }

  private:
    EntryOptions opts_;
    CLI::Option* secondsOption_ = nullptr;
    double seconds_ = 0.0;
    double fps_ = 10.0;
    std::string output_;
    bool frameDir_ = false;
    bool quiet_ = false;
};

/// `softgl view MESH`: the lecture's meshviewer demo with the mesh (and its options) set.
class ViewCommand final : public Command {
  public:
    static constexpr const char* EntryName = "meshviewer";

    CLI::App* add(CLI::App& app) override {
        CLI::App* cmd = app.add_subcommand(
            "view", "Render a mesh file (OBJ or OFF) with the lecture's meshviewer");
        cmd->add_option("MESH", mesh_, "Mesh file, .obj or .off")
            ->required()
            ->check(existingFileValidator());
        cmd->add_option("--normals", normals_, "Normals: per vertex, per face, or auto")
            ->check(CLI::IsMember({"vertex", "face", "auto"}));
        cmd->add_option("--matcap", matcap_, "Matcap texture image (PNG) to shade with")
            ->check(existingFileValidator());
        opts_.addTime(*cmd, "Time in seconds (default: the meshviewer's still time)");
        opts_.addSize(*cmd);
        opts_.addSet(*cmd);
        cmd->add_option("-o,--output", output_, "Output PNG file (default: MESH's name.png)");
        return cmd;
    }
    Status prepare() override {
        const CatalogEntry* e = findEntry(EntryName);
        if (!e) return Ok{};  // reported by run(): the arguments are fine, the demo is missing
        std::vector<std::pair<std::string, std::string>> sets = {{"mesh", mesh_}};
        if (!normals_.empty()) sets.emplace_back("normals", normals_);
        if (!matcap_.empty()) sets.emplace_back("matcap", matcap_);
        return opts_.resolve(EntryName, e->stillTime, std::move(sets));
    }
    Status run(const Streams& io) override {
        if (!opts_.entry)
            return Error(std::string(EntryName) +
                         " not available: this build's lecture demos do not include it");
        const std::string path =
            output_.empty() ? fs::path(mesh_).stem().string() + ".png" : output_;
        Result<Image> image =
            renderEntry(*opts_.entry, opts_.size.width, opts_.size.height, opts_.params);
        if (!image) return Error(mesh_ + ": " + image.error().toString());
        if (Status s = writePng(path, *image); !s) return s;
        io.out << "wrote " << path << " (" << sizeText(opts_.size) << ")\n";
        return Ok{};
    }

  private:
    EntryOptions opts_;
    std::string mesh_, normals_, matcap_, output_;
};

class PickCommand final : public Command {
  public:
    CLI::App* add(CLI::App& app) override {
        CLI::App* cmd =
            app.add_subcommand("pick", "Print which object an entry's picking selects at a pixel");
        opts_.addName(*cmd);
        cmd->add_option("--at", at_,
                        "Window pixel X,Y: origin at the bottom-left as in GL (y up), unless "
                        "--y-down")
            ->required()
            ->check(CLI::Validator(
                [](std::string& s) {
                    Result<vec2> r = parsePoint(s);
                    return r ? std::string() : r.error().message;
                },
                "X,Y"));
        cmd->add_flag("--y-down", yDown_,
                      "Y counts rows from the top, as image viewers show a PNG");
        opts_.addTime(*cmd, "Time in seconds (default: the entry's gallery still time)");
        opts_.addSize(*cmd,
                      "Size in pixels of the image the pixel is in, WxH (default: the "
                      "entry's own canvas size)");
        opts_.addSet(*cmd);
        return cmd;
    }
    Status prepare() override {
        const CatalogEntry* e = findEntry(opts_.name);
        if (Status s = opts_.resolve(opts_.name, e ? e->stillTime : 0.0); !s) return s;
        if (!opts_.entry->pick) {
            std::string with;
            for (const CatalogEntry& c : catalog())
                if (c.pick) with += (with.empty() ? "" : ", ") + c.name;
            return Error(opts_.name + " has no picking (entries with picking: " +
                         (with.empty() ? "none" : with) + ")");
        }
        point_ = *parsePoint(at_);
        if (yDown_) point_.y = float(opts_.size.height) - point_.y;
        if (!(point_.x >= 0.0f && point_.y >= 0.0f && point_.x < float(opts_.size.width) &&
              point_.y < float(opts_.size.height)))
            return Error("--at " + at_ + " is outside the " + sizeText(opts_.size) + " image");
        return Ok{};
    }
    Status run(const Streams& io) override {
        const CatalogEntry& e = *opts_.entry;
        Result<PickResult> r = e.pick(opts_.size.width, opts_.size.height, point_, opts_.params);
        if (!r) return Error(e.name + ": " + r.error().toString());
        io.out << "picked " << r->label << " (index " << r->index << ")\n";
        return Ok{};
    }

  private:
    EntryOptions opts_;
    std::string at_;
    bool yDown_ = false;
    vec2 point_;
};

/// `softgl gallery`: every entry's still (and animation) and an index.html that shows them
/// by section.
class GalleryCommand final : public Command {
  public:
    static constexpr double AnimationFps = 10.0;

    CLI::App* add(CLI::App& app) override {
        CLI::App* cmd = app.add_subcommand(
            "gallery",
            "Render every task, demo and scene (stills and short animations) into DIR with "
            "an index.html");
        cmd->add_option("-o,--output", dir_, "Output folder (created if missing)")
            ->default_val("gallery");
        cmd->add_option("--size", sizeText_,
                        "Size of every still, WxH (default: each entry's own canvas size); "
                        "animations are half as large")
            ->check(CLI::Validator(
                [](std::string& s) {
                    Result<ImageSize> r = parseImageSize(s);
                    return r ? std::string() : r.error().message;
                },
                "WxH"));
        cmd->add_flag("--no-animations", noAnimations_, "Stills only: no GIFs");
        cmd->add_flag("--quiet,-q", quiet_, "No progress output");
        return cmd;
    }
    Status run(const Streams& io) override {
        const fs::path dir(dir_);
        std::error_code ec;
        fs::create_directories(dir, ec);
        if (ec) return Error(dir_ + ": cannot create folder: " + ec.message());

        // The work: one unit per still and per animation frame, so the bar moves evenly.
        int totalUnits = 0;
        for (const CatalogEntry& e : catalog()) totalUnits += unitsOf(e);
        Progress progress(io.err, io.errIsTerminal, quiet_, "gallery", totalUnits);
        int done = 0;  // units so far

        std::vector<Outcome> outcomes;
        int stills = 0, animations = 0, failures = 0;
        for (const CatalogEntry& e : catalog()) {
            Outcome o{&e};
            o.still = stillSize(e);
            const int after = done + unitsOf(e);
            o.error = renderOne(e, dir, o, progress, done);
            done = after;  // also when the entry failed half-way
            if (!o.error.empty()) {
                ++failures;
                if (!quiet_ && io.errIsTerminal) io.err << '\n';
                io.err << "softgl: error: gallery: " << e.name << ": " << o.error << '\n';
            }
            stills += o.wroteStill;
            animations += o.wroteAnimation;
            outcomes.push_back(std::move(o));
        }
        progress.finish();

        const std::string index = (dir / "index.html").string();
        if (Status s = writeIndex(index, outcomes); !s) return s;
        io.out << "wrote " << stills << " images, " << animations << " animations and " << index
               << '\n';
        if (failures)
            return Error(
                stringPrintf("%d of %zu entries failed (see above)", failures, catalog().size()));
        return Ok{};
    }

  private:
    /// What became of one entry.
    struct Outcome {
        const CatalogEntry* entry;
        ImageSize still;
        bool wroteStill = false, wroteAnimation = false;
        std::string error;  ///< empty on success
    };

    bool hasAnimation(const CatalogEntry& e) const {
        return !noAnimations_ && e.animated && e.animationSeconds > 0.0;
    }
    /// Progress units of an entry: its still and its animation's frames.
    int unitsOf(const CatalogEntry& e) const {
        return 1 + (hasAnimation(e) ? frameTiming(e.animationSeconds, AnimationFps).count : 0);
    }
    ImageSize stillSize(const CatalogEntry& e) const {
        if (!sizeText_.empty()) return *parseImageSize(sizeText_);  // validated by the parser
        return {e.defaultWidth, e.defaultHeight};
    }

    /// Writes NAME.png and, if animated, NAME.gif; returns the error text or "".
    std::string renderOne(const CatalogEntry& e, const fs::path& dir, Outcome& o,
                          Progress& progress, int& done) const {
        Result<Params> params = Params::make(e.params, {}, e.stillTime);
        if (!params) return params.error().message;
        Result<Image> image = renderEntry(e, o.still.width, o.still.height, *params);
        if (!image) return image.error().toString();
        if (Status s = writePng((dir / (e.name + ".png")).string(), *image); !s)
            return s.error().toString();
        o.wroteStill = true;
        progress.update(++done, e.name);
        if (!hasAnimation(e)) return "";

        // The animation starts at time 0, whatever the still's time.
        Params start = *params;
        start.timeSeconds = 0.0;
        const int before = done;
        const Status written =
            writeAnimation(e, gallerySizeOfAnimation(o.still), start, e.animationSeconds,
                           AnimationFps, (dir / (e.name + ".gif")).string(), false,
                           [&](int frames) { progress.update(done = before + frames, e.name); });
        if (!written) return written.error().toString();
        o.wroteAnimation = true;
        return "";
    }

    Status writeIndex(const std::string& path, const std::vector<Outcome>& outcomes) const;

    std::string dir_ = "gallery";
    std::string sizeText_;
    bool noAnimations_ = false;
    bool quiet_ = false;
};

Status GalleryCommand::writeIndex(const std::string& path,
                                  const std::vector<Outcome>& outcomes) const {
    std::ofstream f(path);
    if (!f) return Error(path + ": cannot open for writing");
    f << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      << "<title>softgl gallery</title>\n<style>\n"
      << "body { font-family: sans-serif; color: #222; max-width: 62em; margin: 2em auto; "
         "padding: 0 1em; line-height: 1.4; }\n"
      << "h2 { border-bottom: 2px solid #1F8DD6; padding-bottom: 0.2em; margin-top: 2em; }\n"
      << "section.entry { margin: 1.2em 0 2.4em; }\n"
      << "section.entry h3 { margin-bottom: 0.3em; }\n"
      << "section.entry h3 code { font-size: 0.8em; color: #555; font-weight: normal; }\n"
      << ".images img { vertical-align: top; margin: 0 1em 0.5em 0; max-width: 100%; "
         "height: auto; border: 1px solid #ccc; }\n"
      << "table.params { border-collapse: collapse; font-size: 0.9em; margin-top: 0.5em; }\n"
      << "table.params th, table.params td { border: 1px solid #ddd; padding: 0.15em 0.6em; "
         "text-align: left; }\n"
      << "p.command { font-size: 0.9em; color: #555; margin: 0.2em 0; }\n"
      << "p.error { color: #b00; }\nnav li { margin: 0.1em 0; }\n"
      << "</style>\n</head>\n<body>\n"
      << "<h1>softgl gallery</h1>\n"
      << "<p>Every core scene, assignment task and lecture demo, rendered by softgl's "
         "software pipeline with <code>softgl gallery</code>. Stills are at each entry's "
         "gallery time; animations are GIFs at "
      << AnimationFps << " frames per second and half the still's size. "
      << "<code>softgl render NAME --set key=value</code> renders one with other parameters, "
         "<code>softgl animate NAME</code> animates one and <code>softgl list</code> lists "
         "them.</p>\n";

    // Contents.
    f << "<nav>\n<ul>\n";
    for (const Section& section : Sections) {
        f << "<li><a href=\"#" << section.name << "\">" << section.heading << "</a>";
        const std::vector<const CatalogEntry*> entries = entriesOf(section.name);
        if (!entries.empty()) {
            f << ":";
            for (const CatalogEntry* e : entries)
                f << " <a href=\"#" << htmlEscape(e->name) << "\">" << htmlEscape(e->title)
                  << "</a>" << (e == entries.back() ? "" : ",");
        }
        f << "</li>\n";
    }
    f << "</ul>\n</nav>\n";

    for (const Section& section : Sections) {
        f << "\n<h2 id=\"" << section.name << "\">" << section.heading << "</h2>\n";
        bool any = false;
        for (const Outcome& o : outcomes) {
            const CatalogEntry& e = *o.entry;
            if (e.section != section.name) continue;
            any = true;
            const std::string name = htmlEscape(e.name);
            f << "<section class=\"entry\" id=\"" << name << "\">\n<h3>" << htmlEscape(e.title)
              << " <code>" << name << "</code></h3>\n<p>" << htmlEscape(e.explanation) << "</p>\n";
            if (!o.error.empty())
                f << "<p class=\"error\">Rendering failed: " << htmlEscape(o.error) << "</p>\n";
            f << "<div class=\"images\">\n";
            if (o.wroteStill)
                f << "<img src=\"" << name << ".png\" width=\"" << o.still.width << "\" height=\""
                  << o.still.height << "\" alt=\"" << htmlEscape(e.title) << ", t = " << e.stillTime
                  << " s\">\n";
            if (o.wroteAnimation) {
                const ImageSize a = gallerySizeOfAnimation(o.still);
                f << "<img src=\"" << name << ".gif\" width=\"" << a.width << "\" height=\""
                  << a.height << "\" alt=\"" << htmlEscape(e.title) << ", animated\">\n";
            }
            f << "</div>\n<p class=\"command\"><code>softgl render " << name << "</code>"
              << " (" << e.defaultWidth << "x" << e.defaultHeight << ", t = " << e.stillTime
              << " s)";
            if (e.animated)
                f << " &middot; <code>softgl animate " << name << "</code> (" << e.animationSeconds
                  << " s)";
            if (e.pick) f << " &middot; <code>softgl pick " << name << " --at X,Y</code>";
            f << "</p>\n";
            if (!e.params.empty()) {
                f << "<table class=\"params\">\n<tr><th>--set</th><th>type</th><th>values</th>"
                     "<th>default</th><th>meaning</th></tr>\n";
                for (const ParamSpec& p : e.params)
                    f << "<tr><td><code>" << htmlEscape(p.name) << "</code></td><td>"
                      << kindName(p.kind) << "</td><td>" << htmlEscape(valuesOf(p))
                      << "</td><td><code>" << htmlEscape(p.defaultValue) << "</code></td><td>"
                      << htmlEscape(p.description) << "</td></tr>\n";
                f << "</table>\n";
            }
            f << "</section>\n";
        }
        if (!any) f << "<p>No entries in this build.</p>\n";
    }
    f << "</body>\n</html>\n";
    f.close();
    if (!f) return Error(path + ": write failed");
    return Ok{};
}

/// CLI11 reports errors in its own words; make them one "softgl: error: ..." line.
void printError(std::ostream& err, const std::string& message) {
    std::string line = message;
    for (char& c : line)
        if (c == '\n') c = ' ';
    err << "softgl: error: " << line << '\n';
}

}  // namespace

int runCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
    CLI::App app(
        "softgl: a software implementation of the OpenGL pipeline, and the course's "
        "assignment tasks and lecture demos rendered with it",
        "softgl");
    app.require_subcommand(1);
    app.set_version_flag("--version", "softgl 0.1.0");
    app.footer("Run 'softgl COMMAND --help' for a command's options.");

    // The subcommands, in help order.
    std::vector<std::unique_ptr<Command>> commands;
    commands.push_back(std::make_unique<ListCommand>());
    commands.push_back(std::make_unique<RenderCommand>());
    commands.push_back(std::make_unique<AnimateCommand>());
    commands.push_back(std::make_unique<ViewCommand>());
    commands.push_back(std::make_unique<PickCommand>());
    commands.push_back(std::make_unique<GalleryCommand>());
    std::vector<std::pair<CLI::App*, Command*>> added;
    for (const auto& c : commands) added.emplace_back(c->add(app), c.get());

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e, out, err);  // prints the help of the (sub)command asked about
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e, out, err);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e, out, err);
    } catch (const CLI::ValidationError& e) {
        printError(err, e.what());  // a bad value; the validator's message says why
        return ExitUsage;
    } catch (const CLI::ParseError& e) {
        // Missing or extra arguments: point at the help of the subcommand being parsed.
        std::string help = "softgl";
        for (const CLI::App* sub : app.get_subcommands()) help += " " + sub->get_name();
        std::string message = e.what();
        if (app.get_subcommands().empty() && argc > 1 && argv[1][0] != '-')
            message = std::string("unknown command '") + argv[1] + "'";
        printError(err, message + " (see '" + help + " --help')");
        return ExitUsage;
    }

    const Streams io{out, err, &err == &std::cerr && isatty(STDERR_FILENO) == 1};
    for (const auto& [sub, command] : added) {
        if (!sub->parsed()) continue;
        try {
            if (Status s = command->prepare(); !s) {
                printError(err, s.error().toString());
                return ExitUsage;
            }
            if (Status s = command->run(io); !s) {
                printError(err, s.error().toString());
                return ExitFailure;
            }
        } catch (const std::exception& e) {  // e.g. std::bad_alloc for a huge image
            printError(err, e.what());
            return ExitFailure;
        }
        return ExitOk;
    }
    UNREACHABLE();  // require_subcommand(1) guarantees one was parsed
}

}  // namespace sgl
