// SPDX-License-Identifier: MIT
// The catalog of everything the softgl command renders: the core's scenes, the assignment's
// tasks 1-7 and the lecture's demos. Each entry names its parameters (for
// `softgl render NAME --set key=value`), renders into a framebuffer from a time and parameter
// values (never from a clock), and may answer picking queries (`softgl pick NAME --at X,Y`).
#pragma once

#include <functional>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "math/vec.h"
#include "raster/framebuffer.h"
#include "util/error.h"

namespace sgl {

/// One settable parameter of an entry.
struct ParamSpec {
    enum class Kind { Float, Int, Bool, Choice, Text };
    std::string name;          ///< the key of --set key=value: lower case, '-' separated
    Kind kind = Kind::Float;
    std::string description;   ///< one line, with units
    double min = 0.0, max = 0.0;  ///< inclusive range for Float and Int
    std::string defaultValue;  ///< as it would be written after '='
    std::vector<std::string> choices;  ///< for Choice
};

/// Parameter values of one render, validated against an entry's specs. Every spec has a
/// value (its default unless set).
class Params {
public:
    double timeSeconds = 0.0;  ///< animated entries move with it

    /// Defaults of `specs`, overridden by `sets` (key, value) in order. Errors name the key:
    /// an unknown key (listing the valid ones), a value of the wrong kind, out of range, or
    /// not one of the choices.
    static Result<Params> make(std::span<const ParamSpec> specs,
                               const std::vector<std::pair<std::string, std::string>>& sets,
                               double timeSeconds = 0.0);

    /// The value of a parameter; asking for a key the entry does not declare, or with the
    /// wrong kind, is a logic error (CHECK).
    double getFloat(std::string_view key) const;
    int getInt(std::string_view key) const;
    bool getBool(std::string_view key) const;
    const std::string& getText(std::string_view key) const;  ///< Text and Choice

private:
    const ParamSpec& spec(std::string_view key, ParamSpec::Kind kind) const;
    std::vector<ParamSpec> specs_;
    std::map<std::string, std::string, std::less<>> values_;
};

/// Parses "key=value"; the error says what is wrong.
Result<std::pair<std::string, std::string>> parseSetting(std::string_view text);

/// What a pick query selected.
struct PickResult {
    int index = -1;      ///< the demo's object index, -1 when nothing is selected
    std::string label;   ///< a human-readable description ("square 2 at (4, 10)", "nothing")
};

struct CatalogEntry {
    std::string name;         ///< command-line and file name: lower case, '-' separated
    std::string title;        ///< a few words
    std::string explanation;  ///< one sentence: what the image shows and why
    std::string section;      ///< "core", "assignment" or "lecture" (gallery grouping)
    int defaultWidth = 256, defaultHeight = 256;  ///< the original canvas size
    bool animated = false;
    double stillTime = 0.0;          ///< the time of the gallery's still image, seconds
    double animationSeconds = 0.0;   ///< gallery animation length; 0 means still only
    std::vector<ParamSpec> params;
    /// --set values the golden-image test renders with, to pin inputs that would otherwise
    /// depend on the environment (the meshviewer's default mesh is a fetched file).
    std::vector<std::pair<std::string, std::string>> goldenSettings;
    /// Clears and draws all of `fb` (any size; D24S8 depth). Errors are draw errors.
    std::function<Status(Framebuffer& fb, const Params& params)> render;
    /// Optional: which object a click at window pixel `at` (GL convention, origin bottom-left)
    /// of a width x height image selects.
    std::function<Result<PickResult>(int width, int height, vec2 at, const Params& params)> pick;
};

/// Every entry, in gallery order (core, assignment, lecture).
std::span<const CatalogEntry> catalog();
const CatalogEntry* findEntry(std::string_view name);

/// Renders `entry` into a new width x height framebuffer; colour top row first.
Result<Image> renderEntry(const CatalogEntry& entry, int width, int height, const Params& params);

// Each section registers its entries here (catalog.cpp concatenates them).
std::vector<CatalogEntry> coreEntries();        ///< app/core_scenes.cpp
std::vector<CatalogEntry> assignmentEntries();  ///< app/a3_tasks.cpp
std::vector<CatalogEntry> lectureEntries();     ///< app/lecture_demos.cpp

}  // namespace sgl
