// SPDX-License-Identifier: MIT
#include "app/cli.h"

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "app/core_scenes.h"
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
        if (s.empty() || s.find_first_not_of("0123456789") != std::string_view::npos)
            return false;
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
        return Error(stringPrintf("'%s' has a side outside 1..%d pixels", shown.c_str(),
                                  MaxImageSide));
    return size;
}

namespace {

constexpr const char* DefaultSize = "256x256";

// ---------------------------------------------------------------------------------------
// Options shared by several subcommands. Each adds the option and a validator, so bad values
// are usage errors reported by the parser, before any work starts.

/// --size WxH into `text` (parse it with parseImageSize once the parse has succeeded).
void addSizeOption(CLI::App& cmd, std::string& text) {
    cmd.add_option("--size", text, "Image size in pixels, WxH")
        ->default_val(DefaultSize)
        ->check(CLI::Validator(
            [](std::string& s) {
                Result<ImageSize> r = parseImageSize(s);
                return r ? std::string() : r.error().message;
            },
            "WxH"));
}

/// --time T, seconds: a finite decimal number.
void addTimeOption(CLI::App& cmd, double& seconds) {
    cmd.add_option("--time,-t", seconds, "Scene time in seconds (animated scenes turn with it)")
        ->default_val(0.0)
        ->check(CLI::Validator(
            [](std::string& s) {
                // Validators see the text before CLI11 converts it, so check all of it here
                // (strtod alone would accept "inf", "nan" and overflow to infinity).
                char* end = nullptr;
                const double v = std::strtod(s.c_str(), &end);
                if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v))
                    return "'" + s + "' is not a finite number of seconds";
                return std::string();
            },
            "SECONDS"));
}

/// A positional scene name that must be in the registry.
void addSceneArgument(CLI::App& cmd, std::string& name) {
    cmd.add_option("NAME", name, "Scene name (see 'softgl list')")
        ->required()
        ->check(CLI::Validator(
            [](std::string& s) {
                return findCoreScene(s)
                           ? std::string()
                           : "unknown scene '" + s + "'; 'softgl list' shows the names";
            },
            "SCENE"));
}

// ---------------------------------------------------------------------------------------
// Subcommands.

/// One subcommand. add() registers it and its options; run() is called when it was chosen.
class Command {
public:
    virtual ~Command() = default;
    virtual CLI::App* add(CLI::App& app) = 0;
    virtual Status run(std::ostream& out) = 0;
};

class ListCommand final : public Command {
public:
    CLI::App* add(CLI::App& app) override {
        CLI::App* cmd = app.add_subcommand("list", "List the built-in scenes");
        cmd->add_flag("--verbose,-v", verbose_, "Also print each scene's explanation");
        return cmd;
    }
    Status run(std::ostream& out) override {
        size_t width = 0;
        for (const CoreScene& s : coreScenes()) width = std::max(width, s.name.size());
        for (const CoreScene& s : coreScenes()) {
            out << s.name << std::string(width + 2 - s.name.size(), ' ') << s.title
                << (s.animated ? " (animated)" : "") << '\n';
            if (verbose_) out << std::string(width + 2, ' ') << s.explanation << '\n';
        }
        return Ok{};
    }

private:
    bool verbose_ = false;
};

class RenderCommand final : public Command {
public:
    CLI::App* add(CLI::App& app) override {
        CLI::App* cmd = app.add_subcommand("render", "Render one scene to a PNG file");
        addSceneArgument(*cmd, scene_);
        addTimeOption(*cmd, time_);
        addSizeOption(*cmd, size_);
        cmd->add_option("-o,--output", output_, "Output PNG file (default: NAME.png)");
        return cmd;
    }
    Status run(std::ostream& out) override {
        const CoreScene* scene = findCoreScene(scene_);
        CHECK(scene);  // the validator accepted the name
        Result<ImageSize> size = parseImageSize(size_);
        if (!size) return size.error();
        const std::string path = output_.empty() ? std::string(scene->name) + ".png" : output_;
        SceneParams params;
        params.timeSeconds = time_;
        Result<Image> image = renderCoreScene(*scene, size->width, size->height, params);
        if (!image) return Error(std::string(scene->name) + ": " + image.error().toString());
        if (Status s = writePng(path, *image); !s) return s;
        out << "wrote " << path << '\n';
        return Ok{};
    }

private:
    std::string scene_;
    std::string size_ = DefaultSize;
    std::string output_;
    double time_ = 0.0;
};

/// Escapes text for HTML element content and attribute values.
std::string htmlEscape(std::string_view s) {
    std::string r;
    for (char c : s) {
        switch (c) {
            case '&': r += "&amp;"; break;
            case '<': r += "&lt;"; break;
            case '>': r += "&gt;"; break;
            case '"': r += "&quot;"; break;
            default: r += c;
        }
    }
    return r;
}

class GalleryCommand final : public Command {
public:
    CLI::App* add(CLI::App& app) override {
        CLI::App* cmd = app.add_subcommand(
            "gallery", "Render every scene to DIR/<name>.png and write DIR/index.html");
        cmd->add_option("-o,--output", dir_, "Output folder (created if missing)")
            ->default_val("gallery");
        addSizeOption(*cmd, size_);
        addTimeOption(*cmd, time_);
        return cmd;
    }
    Status run(std::ostream& out) override {
        Result<ImageSize> size = parseImageSize(size_);
        if (!size) return size.error();
        const std::filesystem::path dir(dir_);
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        if (ec) return Error(dir_ + ": cannot create folder: " + ec.message());

        SceneParams params;
        params.timeSeconds = time_;
        for (const CoreScene& scene : coreScenes()) {
            Result<Image> image = renderCoreScene(scene, size->width, size->height, params);
            if (!image) return Error(std::string(scene.name) + ": " + image.error().toString());
            const std::string file = (dir / (std::string(scene.name) + ".png")).string();
            if (Status s = writePng(file, *image); !s) return s;
        }
        const std::string index = (dir / "index.html").string();
        if (Status s = writeIndex(index, *size); !s) return s;
        out << "wrote " << coreScenes().size() << " images and " << index << '\n';
        return Ok{};
    }

private:
    Status writeIndex(const std::string& path, ImageSize size) const {
        std::ofstream f(path);
        if (!f) return Error(path + ": cannot open for writing");
        f << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
          << "<title>softgl gallery</title>\n<style>\n"
          << "body { font-family: sans-serif; background: #f4f4f4; margin: 2em; }\n"
          << "figure { display: inline-block; vertical-align: top; width: "
          << std::max(size.width, 240) << "px; margin: 0 1.5em 1.5em 0; }\n"
          << "img { image-rendering: pixelated; background: #000; }\n"
          << "figcaption { font-size: 0.9em; }\n</style>\n</head>\n<body>\n"
          << "<h1>softgl gallery</h1>\n<p>Every built-in scene at " << size.width << "x"
          << size.height << ", time " << time_ << " s. Rendered with <code>softgl gallery</code>"
          << "; <code>softgl render NAME</code> renders one.</p>\n";
        for (const CoreScene& s : coreScenes()) {
            const std::string name = htmlEscape(s.name);
            f << "<figure id=\"" << name << "\">\n<img src=\"" << name << ".png\" width=\""
              << size.width << "\" height=\"" << size.height << "\" alt=\""
              << htmlEscape(s.title) << "\">\n<figcaption><b>" << htmlEscape(s.title)
              << "</b> <code>" << name << "</code><br>" << htmlEscape(s.explanation)
              << "</figcaption>\n</figure>\n";
        }
        f << "</body>\n</html>\n";
        f.close();
        if (!f) return Error(path + ": write failed");
        return Ok{};
    }

    std::string dir_ = "gallery";
    std::string size_ = DefaultSize;
    double time_ = 0.0;
};

/// CLI11 reports errors in its own words; make them one "softgl: error: ..." line.
void printError(std::ostream& err, const std::string& message) {
    std::string line = message;
    for (char& c : line)
        if (c == '\n') c = ' ';
    err << "softgl: error: " << line << '\n';
}

}  // namespace

int runCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
    CLI::App app("softgl: a software implementation of the OpenGL pipeline", "softgl");
    app.require_subcommand(1);
    app.footer("Run 'softgl COMMAND --help' for a command's options.");

    // The subcommands, in help order. New ones (animate, view, pick, ...) go here.
    std::vector<std::unique_ptr<Command>> commands;
    commands.push_back(std::make_unique<ListCommand>());
    commands.push_back(std::make_unique<RenderCommand>());
    commands.push_back(std::make_unique<GalleryCommand>());
    std::vector<std::pair<CLI::App*, Command*>> added;
    for (const auto& c : commands) added.emplace_back(c->add(app), c.get());

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e, out, err);  // prints the help of the (sub)command asked about
    } catch (const CLI::CallForAllHelp& e) {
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

    for (const auto& [sub, command] : added) {
        if (!sub->parsed()) continue;
        try {
            if (Status s = command->run(out); !s) {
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
