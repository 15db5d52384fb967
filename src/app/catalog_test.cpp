// SPDX-License-Identifier: MIT
// Tests of the catalog API (app/catalog.h): Params validation and its error messages,
// parseSetting, and that every registered entry is well formed (so a new task or demo with a
// duplicate name, a bad default or a missing render function fails here, not in the gallery).
#include "app/catalog.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace sgl {
namespace {

using Sets = std::vector<std::pair<std::string, std::string>>;

std::vector<ParamSpec> sampleSpecs() {
    std::vector<ParamSpec> s(5);
    s[0].name = "near";
    s[0].kind = ParamSpec::Kind::Float;
    s[0].min = 0.01;
    s[0].max = 100;
    s[0].defaultValue = "0.1";
    s[1].name = "knee-angle";
    s[1].kind = ParamSpec::Kind::Int;
    s[1].min = 0;
    s[1].max = 160;
    s[1].defaultValue = "0";
    s[2].name = "offset";
    s[2].kind = ParamSpec::Kind::Bool;
    s[2].defaultValue = "false";
    s[3].name = "normals";
    s[3].kind = ParamSpec::Kind::Choice;
    s[3].choices = {"vertex", "face", "auto"};
    s[3].defaultValue = "auto";
    s[4].name = "mesh";
    s[4].kind = ParamSpec::Kind::Text;
    s[4].defaultValue = "bunny.obj";
    return s;
}

std::string errorOf(const Sets& sets) {
    Result<Params> p = Params::make(sampleSpecs(), sets);
    return p.ok() ? std::string("(accepted)") : p.error().message;
}

TEST(Params, DefaultsApplyWhenNothingIsSet) {
    Result<Params> p = Params::make(sampleSpecs(), {}, 2.5);
    ASSERT_TRUE(p.ok()) << p.error().message;
    EXPECT_EQ(p->timeSeconds, 2.5);
    EXPECT_DOUBLE_EQ(p->getFloat("near"), 0.1);
    EXPECT_EQ(p->getInt("knee-angle"), 0);
    EXPECT_FALSE(p->getBool("offset"));
    EXPECT_EQ(p->getText("normals"), "auto");
    EXPECT_EQ(p->getText("mesh"), "bunny.obj");
}

TEST(Params, SettingsOverrideAndTheLastOneWins) {
    Result<Params> p = Params::make(sampleSpecs(), {{"near", "5"},
                                                    {"knee-angle", "+90"},
                                                    {"offset", "on"},
                                                    {"normals", "face"},
                                                    {"mesh", "a b.off"},
                                                    {"near", "1e1"}});
    ASSERT_TRUE(p.ok()) << p.error().message;
    EXPECT_DOUBLE_EQ(p->getFloat("near"), 10.0);
    EXPECT_EQ(p->getInt("knee-angle"), 90);
    EXPECT_TRUE(p->getBool("offset"));
    EXPECT_EQ(p->getText("normals"), "face");
    EXPECT_EQ(p->getText("mesh"), "a b.off");
}

TEST(Params, BoolSpellings) {
    for (const char* yes : {"true", "1", "on", "yes", "TRUE", "Yes"}) {
        Result<Params> p = Params::make(sampleSpecs(), {{"offset", yes}});
        ASSERT_TRUE(p.ok()) << yes;
        EXPECT_TRUE(p->getBool("offset")) << yes;
    }
    for (const char* no : {"false", "0", "off", "no"}) {
        Result<Params> p = Params::make(sampleSpecs(), {{"offset", no}});
        ASSERT_TRUE(p.ok()) << no;
        EXPECT_FALSE(p->getBool("offset")) << no;
    }
}

TEST(Params, UnknownKeyNamesItAndListsTheValidOnes) {
    const std::string e = errorOf({{"nera", "1"}});
    EXPECT_NE(e.find("'nera'"), std::string::npos) << e;
    for (const char* key : {"near", "knee-angle", "offset", "normals", "mesh"})
        EXPECT_NE(e.find(key), std::string::npos) << e;

    Result<Params> none = Params::make({}, {{"x", "1"}});
    ASSERT_FALSE(none.ok());
    EXPECT_NE(none.error().message.find("'x'"), std::string::npos);
    EXPECT_NE(none.error().message.find("no parameters"), std::string::npos);
}

TEST(Params, BadValuesNameTheKeyAndWhatIsWrong) {
    struct Case {
        Sets sets;
        const char* mentions;
    };
    const Case cases[] = {
        {{{"near", "abc"}}, "not a number"},
        {{{"near", ""}}, "not a number"},
        {{{"near", " 1"}}, "not a number"},
        {{{"near", "1x"}}, "not a number"},
        {{{"near", "nan"}}, "not a number"},
        {{{"near", "inf"}}, "not a number"},
        {{{"near", "0x10"}}, "not a number"},
        {{{"near", "1e999"}}, "not a number"},
        {{{"near", "1000"}}, "out of range 0.01..100"},
        {{{"near", "0"}}, "out of range"},
        {{{"knee-angle", "1.5"}}, "not an integer"},
        {{{"knee-angle", "+-1"}}, "not an integer"},
        {{{"knee-angle", "161"}}, "out of range 0..160"},
        {{{"knee-angle", "-1"}}, "out of range"},
        {{{"knee-angle", "99999999999999999999"}}, "not an integer"},
        {{{"offset", "maybe"}}, "not true or false"},
        {{{"normals", "smooth"}}, "not one of vertex, face, auto"},
    };
    for (const Case& c : cases) {
        const std::string e = errorOf(c.sets);
        EXPECT_NE(e.find(c.sets[0].first + "=" + c.sets[0].second), std::string::npos) << e;
        EXPECT_NE(e.find(c.mentions), std::string::npos) << e;
    }
}

TEST(Params, RangeBoundsAreInclusive) {
    EXPECT_TRUE(Params::make(sampleSpecs(), {{"near", "0.01"}, {"knee-angle", "160"}}).ok());
    EXPECT_TRUE(Params::make(sampleSpecs(), {{"near", "100"}, {"knee-angle", "0"}}).ok());
}

TEST(Params, NoRangeWhenMinIsNotBelowMax) {
    std::vector<ParamSpec> s(1);
    s[0].name = "x";
    s[0].kind = ParamSpec::Kind::Float;
    s[0].defaultValue = "0";
    Result<Params> p = Params::make(s, {{"x", "-12345.5"}});
    ASSERT_TRUE(p.ok()) << p.error().message;
    EXPECT_EQ(p->getFloat("x"), -12345.5);
}

TEST(Params, BadDefaultsAndDuplicateKeysAreReported) {
    std::vector<ParamSpec> s = sampleSpecs();
    s[0].defaultValue = "200";
    Result<Params> p = Params::make(s, {});
    ASSERT_FALSE(p.ok());
    EXPECT_NE(p.error().message.find("default"), std::string::npos) << p.error().message;

    s = sampleSpecs();
    s.push_back(s[0]);
    Result<Params> d = Params::make(s, {});
    ASSERT_FALSE(d.ok());
    EXPECT_NE(d.error().message.find("twice"), std::string::npos) << d.error().message;
}

TEST(ParseSetting, SplitsAtTheFirstEquals) {
    Result<std::pair<std::string, std::string>> kv = parseSetting("mesh=a=b.obj");
    ASSERT_TRUE(kv.ok());
    EXPECT_EQ(kv->first, "mesh");
    EXPECT_EQ(kv->second, "a=b.obj");
    Result<std::pair<std::string, std::string>> empty = parseSetting("matcap=");
    ASSERT_TRUE(empty.ok());
    EXPECT_EQ(empty->second, "");
    for (const char* bad : {"", "near", "=1", "ne ar=1"}) {
        Result<std::pair<std::string, std::string>> r = parseSetting(bad);
        EXPECT_FALSE(r.ok()) << bad;
        if (!r.ok()) {
            EXPECT_NE(r.error().message.find(std::string("'") + bad + "'"), std::string::npos);
        }
    }
}

// ---------------------------------------------------------------------------------------
// The registered entries.

bool isName(const std::string& s) {
    if (s.empty() || s.front() == '-' || s.back() == '-') return false;
    for (char c : s)
        if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-')) return false;
    return true;
}

TEST(Catalog, NamesAreUniqueLowerCaseAndFindable) {
    std::set<std::string> seen;
    for (const CatalogEntry& e : catalog()) {
        EXPECT_TRUE(isName(e.name)) << "'" << e.name << "': lower case, digits and '-' only";
        EXPECT_TRUE(seen.insert(e.name).second) << "two entries are called '" << e.name << "'";
        EXPECT_EQ(findEntry(e.name), &e) << e.name;
    }
    EXPECT_EQ(findEntry("no-such-entry"), nullptr);
    EXPECT_EQ(catalog().data(), catalog().data());  // built once
}

TEST(Catalog, SectionsComeInGalleryOrder) {
    const std::vector<std::string> order = {"core", "assignment", "lecture"};
    size_t at = 0;
    for (const CatalogEntry& e : catalog()) {
        const auto it = std::find(order.begin(), order.end(), e.section);
        ASSERT_NE(it, order.end()) << e.name << ": unknown section '" << e.section << "'";
        const size_t index = size_t(it - order.begin());
        EXPECT_GE(index, at) << e.name << " (" << e.section << ") comes after a later section";
        at = std::max(at, index);
    }
    EXPECT_FALSE(coreEntries().empty());
}

TEST(Catalog, EntriesAreWellFormed) {
    for (const CatalogEntry& e : catalog()) {
        SCOPED_TRACE(e.name);
        EXPECT_FALSE(e.title.empty());
        EXPECT_FALSE(e.explanation.empty());
        EXPECT_EQ(e.explanation.find('\n'), std::string::npos) << "one line";
        EXPECT_TRUE(bool(e.render));
        EXPECT_GE(e.defaultWidth, 1);
        EXPECT_GE(e.defaultHeight, 1);
        EXPECT_LE(e.defaultWidth, 4096);
        EXPECT_LE(e.defaultHeight, 4096);
        EXPECT_TRUE(std::isfinite(e.stillTime) && e.stillTime >= 0.0);
        EXPECT_TRUE(std::isfinite(e.animationSeconds) && e.animationSeconds >= 0.0);
        if (!e.animated) {
            EXPECT_EQ(e.animationSeconds, 0.0) << "a still entry has no animation";
        }
        EXPECT_LE(e.animationSeconds, 30.0) << "gallery animations stay short";
        for (const ParamSpec& p : e.params) {
            EXPECT_TRUE(isName(p.name)) << "parameter '" << p.name << "'";
            EXPECT_FALSE(p.description.empty()) << p.name;
            if (p.kind == ParamSpec::Kind::Choice) {
                EXPECT_FALSE(p.choices.empty()) << p.name;
            }
        }
        Result<Params> defaults = Params::make(e.params, {}, e.stillTime);
        EXPECT_TRUE(defaults.ok()) << defaults.error().message;
    }
}

}  // namespace
}  // namespace sgl
