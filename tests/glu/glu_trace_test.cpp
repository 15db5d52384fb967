// SPDX-License-Identifier: MIT
// Differential test of softgl's GLU against Mesa's libGLU: runs glu_trace_mesa and
// glu_trace_softgl (glu_trace_program.cpp, one group of glu_trace_cases.h per test) and
// compares the recorded GL call streams line by line. The streams must be identical, with
// two stated exceptions:
//  - cases where libGLU reads normals from a table it never filled (uninitialised stack
//    memory: GLU_FLAT with GLU_POINT or GLU_SILHOUETTE for spheres and cylinders, and the
//    south-pole normal of a filled untextured smooth sphere with stacks > slices): there the
//    Normal3f calls must be at the same places but their values are not compared (softgl's
//    are checked to be finite);
//  - gluUnProject/gluUnProject4 results, compared to 1e-9 relative: libGLU inverts with
//    cofactors, softgl with Gauss-Jordan elimination, which round differently.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "glu_trace_cases.h"

namespace {

using sgl::glutrace::QuadricCase;
using sgl::glutrace::Shape;

/// Case name -> its lines.
using Trace = std::map<std::string, std::vector<std::string>>;

/// Runs `program group` and splits its stdout at the "== NAME" headers.
Trace run(const std::string& program, const std::string& group, int* status) {
    Trace trace;
    const std::string cmd = "'" + program + "' " + group;
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
    if (!pipe) {
        *status = -1;
        return trace;
    }
    std::string current, line;
    char buf[4096];
    while (std::fgets(buf, sizeof buf, pipe.get())) {
        line += buf;
        if (line.empty() || line.back() != '\n') continue;
        line.pop_back();
        if (line.rfind("== ", 0) == 0) {
            current = line.substr(3);
            trace[current];
        } else {
            trace[current].push_back(line);
        }
        line.clear();
    }
    *status = pclose(pipe.release());
    return trace;
}

std::vector<std::string> tokens(const std::string& line) {
    std::istringstream in(line);
    std::vector<std::string> t;
    for (std::string s; in >> s;) t.push_back(s);
    return t;
}

/// Where libGLU's normals are undefined (see the file comment).
bool mesaNormalsUndefined(const QuadricCase& c) {
    const bool sphereOrCylinder = c.shape == Shape::Sphere || c.shape == Shape::Cylinder;
    if (sphereOrCylinder && c.normals == GLU_FLAT &&
        (c.drawStyle == GLU_POINT || c.drawStyle == GLU_SILHOUETTE))
        return true;
    const int slices = std::min(c.slices, 239), stacks = std::min(c.stacks, 239);
    return c.shape == Shape::Sphere && c.drawStyle == GLU_FILL && c.normals == GLU_SMOOTH &&
           !c.texture && stacks > slices;
}

/// Numbers of two lines of the "project" group agree to 1e-9 relative, the rest exactly.
bool nearlyEqual(const std::string& a, const std::string& b) {
    const std::vector<std::string> ta = tokens(a), tb = tokens(b);
    if (ta.size() != tb.size()) return false;
    for (size_t i = 0; i < ta.size(); ++i) {
        if (ta[i] == tb[i]) continue;
        if (i < 2) return false;  // the call's name and its GL_TRUE/GL_FALSE
        const double x = std::strtod(ta[i].c_str(), nullptr);
        const double y = std::strtod(tb[i].c_str(), nullptr);
        if (!(std::fabs(x - y) <= 1e-9 * std::max({1.0, std::fabs(x), std::fabs(y)}))) return false;
    }
    return true;
}

/// Compares one case; returns a description of the first difference, or "".
std::string compare(const std::string& name, const std::vector<std::string>& mesa,
                    const std::vector<std::string>& softgl, const QuadricCase* quadric) {
    const bool normalsUndefined = quadric && mesaNormalsUndefined(*quadric);
    const size_t n = std::min(mesa.size(), softgl.size());
    for (size_t i = 0; i < n; ++i) {
        const std::string &m = mesa[i], &s = softgl[i];
        if (m == s) continue;
        if (normalsUndefined && m.rfind("Normal3f ", 0) == 0 && s.rfind("Normal3f ", 0) == 0) {
            for (size_t k = 1; k < 4; ++k)
                if (!std::isfinite(std::strtod(tokens(s)[k].c_str(), nullptr)))
                    return "line " + std::to_string(i + 1) + ": softgl normal not finite: " + s;
            continue;
        }
        if (name == "project" && nearlyEqual(m, s)) continue;
        return "line " + std::to_string(i + 1) + ":\n  mesa:   " + m + "\n  softgl: " + s;
    }
    if (mesa.size() != softgl.size())
        return "mesa has " + std::to_string(mesa.size()) + " lines, softgl " +
               std::to_string(softgl.size()) +
               "; first extra: " + (mesa.size() > n ? "mesa: " + mesa[n] : "softgl: " + softgl[n]);
    return "";
}

class GluTrace : public testing::TestWithParam<std::string> {};

TEST_P(GluTrace, SoftglMakesTheSameGlCallsAsMesaLibGlu) {
    const std::string group = GetParam();
    int mesaStatus = 0, softglStatus = 0;
    const Trace mesa = run(GLU_TRACE_MESA, group, &mesaStatus);
    const Trace softgl = run(GLU_TRACE_SOFTGL, group, &softglStatus);
    ASSERT_EQ(mesaStatus, 0) << GLU_TRACE_MESA << " " << group;
    ASSERT_EQ(softglStatus, 0) << GLU_TRACE_SOFTGL << " " << group;
    ASSERT_FALSE(mesa.empty());

    std::map<std::string, QuadricCase> quadrics;
    for (const QuadricCase& c : sgl::glutrace::quadricCases())
        if (c.group == group) quadrics[c.name] = c;

    std::vector<std::string> names;
    for (const auto& [name, lines] : mesa) names.push_back(name);
    std::vector<std::string> softglNames;
    for (const auto& [name, lines] : softgl) softglNames.push_back(name);
    ASSERT_EQ(names, softglNames);
    if (!quadrics.empty()) {
        EXPECT_EQ(names.size(), quadrics.size());
    }

    for (const std::string& name : names) {
        const auto q = quadrics.find(name);
        const std::string diff = compare(name, mesa.at(name), softgl.at(name),
                                         q == quadrics.end() ? nullptr : &q->second);
        EXPECT_EQ(diff, "") << "case " << name;
    }
}

// Sanity of the oracle itself: the drawing groups record GL calls at all, and an invalid
// input records the error callback (otherwise equal empty streams would pass vacuously).
TEST(GluTraceOracle, MesaStreamsAreNotEmpty) {
    int status = 0;
    const Trace sphere = run(GLU_TRACE_MESA, "sphere_r1_s8_t4", &status);
    ASSERT_EQ(status, 0);
    const auto& fill = sphere.at("sphere_r1_s8_t4_fill_smooth_out");
    EXPECT_GT(fill.size(), 100u);
    EXPECT_EQ(fill.front(), "Normal3f 0x0p+0 0x0p+0 0x1p+0");  // the north pole's normal
    const Trace bad = run(GLU_TRACE_MESA, "bad_input", &status);
    ASSERT_EQ(status, 0);
    EXPECT_EQ(bad.at("bad_sphere_negative_radius"),
              std::vector<std::string>{"Error " + std::to_string(GLU_INVALID_VALUE)});
    EXPECT_TRUE(bad.at("bad_sphere_negative_radius_no_callback").empty());
}

std::string testName(const testing::TestParamInfo<std::string>& info) { return info.param; }

INSTANTIATE_TEST_SUITE_P(Groups, GluTrace, testing::ValuesIn(sgl::glutrace::allGroups()), testName);

}  // namespace
