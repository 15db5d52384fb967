// SPDX-License-Identifier: MIT
// The table of GLU calls whose GL call streams glu_trace_test.cpp compares between Mesa's
// libGLU and softgl's glu*.cpp (both run by glu_trace_program.cpp). Shared by the program,
// which runs the cases, and the test, which names one GoogleTest case per entry.
#pragma once

#include <GL/glu.h>

#include <string>
#include <vector>

namespace sgl::glutrace {

enum class Shape { Sphere, Cylinder, Disk, PartialDisk };

/// One quadric call with its quadric state. Parameters by shape:
/// Sphere(a = radius), Cylinder(a = base, b = top, c = height), Disk(a = inner, b = outer),
/// PartialDisk(a = inner, b = outer, c = start degrees, d = sweep degrees).
/// `slices` and `stacks` (stacks = loops for disks) are passed unchanged.
struct QuadricCase {
    std::string group;  ///< the geometry's name; the test compares one group per test
    std::string name;
    Shape shape;
    double a = 0, b = 0, c = 0, d = 0;
    int slices = 0, stacks = 0;
    GLenum drawStyle = GLU_FILL;
    GLenum normals = GLU_SMOOTH;
    GLenum orientation = GLU_OUTSIDE;
    bool texture = false;
    /// GLU_FILL / GLU_SMOOTH / GLU_OUTSIDE / GLU_ERROR: after the valid settings, an invalid
    /// enum goes to gluQuadricDrawStyle / Normals / Orientation / Callback, so its error (and
    /// the kept previous setting) shows in the stream; 0 = none.
    GLenum badEnum = 0;
    bool errorCallback = true;  ///< false: no GLU_ERROR callback (bad input must not crash)
};

inline const char* styleName(GLenum s) {
    switch (s) {
        case GLU_FILL:
            return "fill";
        case GLU_LINE:
            return "line";
        case GLU_POINT:
            return "point";
        case GLU_SILHOUETTE:
            return "silhouette";
    }
    return "?";
}
inline const char* normalsName(GLenum n) {
    switch (n) {
        case GLU_NONE:
            return "none";
        case GLU_FLAT:
            return "flat";
        case GLU_SMOOTH:
            return "smooth";
    }
    return "?";
}

/// Every combination of draw style, normals, orientation and texture for each geometry below,
/// plus invalid input. Names are GoogleTest-safe (letters, digits, underscores).
inline std::vector<QuadricCase> quadricCases() {
    struct Geometry {
        const char* name;
        Shape shape;
        double a, b, c, d;
        int slices, stacks;
    };
    const Geometry geometries[] = {
        {"sphere_r1_s8_t4", Shape::Sphere, 1.0, 0, 0, 0, 8, 4},
        {"sphere_r0_7_s13_t7", Shape::Sphere, 0.7, 0, 0, 0, 13, 7},
        {"sphere_r2_5_s3_t1", Shape::Sphere, 2.5, 0, 0, 0, 3, 1},
        {"sphere_r1_s2_t2", Shape::Sphere, 1.0, 0, 0, 0, 2, 2},
        {"sphere_r0_s6_t3", Shape::Sphere, 0.0, 0, 0, 0, 6, 3},
        {"sphere_r1_s300_t2", Shape::Sphere, 1.0, 0, 0, 0, 300, 2},  // slices clamped
        {"sphere_r1_s3_t300", Shape::Sphere, 1.0, 0, 0, 0, 3, 300},  // stacks clamped
        {"cylinder_1_1_2_s8_t3", Shape::Cylinder, 1.0, 1.0, 2.0, 0, 8, 3},
        {"cylinder_cone_s11_t5", Shape::Cylinder, 0.75, 0.0, 1.3, 0, 11, 5},
        {"cylinder_flare_s5_t1", Shape::Cylinder, 0.2, 1.7, 0.9, 0, 5, 1},
        {"cylinder_flat_h0_s7_t2", Shape::Cylinder, 1.0, 0.5, 0.0, 0, 7, 2},
        {"cylinder_s2_t4", Shape::Cylinder, 0.3, 0.6, 3.0, 0, 2, 4},
        {"cylinder_s250_t1", Shape::Cylinder, 1.0, 1.0, 1.0, 0, 250, 1},  // slices clamped
        {"disk_0_1_s8_l3", Shape::Disk, 0.0, 1.0, 0, 0, 8, 3},
        {"disk_0_1_s8_l1", Shape::Disk, 0.0, 1.0, 0, 0, 8, 1},
        {"disk_annulus_s9_l2", Shape::Disk, 0.4, 1.3, 0, 0, 9, 2},
        {"disk_ring_equal_s6_l2", Shape::Disk, 0.8, 0.8, 0, 0, 6, 2},
        {"partial_30_120_s7_l2", Shape::PartialDisk, 0.25, 1.0, 30.0, 120.0, 7, 2},
        {"partial_center_s5_l3", Shape::PartialDisk, 0.0, 2.0, -45.0, 200.0, 5, 3},
        {"partial_negsweep_s6_l1", Shape::PartialDisk, 0.5, 1.0, 90.0, -75.0, 6, 1},
        {"partial_full_s8_l2", Shape::PartialDisk, 0.3, 1.0, 10.0, 360.0, 8, 2},
        {"partial_over_s4_l2", Shape::PartialDisk, 0.0, 1.0, 0.0, 500.0, 4, 2},
        {"partial_under_s4_l2", Shape::PartialDisk, 0.2, 1.0, 15.0, -400.0, 4, 2},
        {"partial_ring_equal_s5_l3", Shape::PartialDisk, 0.6, 0.6, 20.0, 90.0, 5, 3},
    };
    const GLenum styles[] = {GLU_FILL, GLU_LINE, GLU_POINT, GLU_SILHOUETTE};
    const GLenum normals[] = {GLU_NONE, GLU_FLAT, GLU_SMOOTH};
    std::vector<QuadricCase> cases;
    for (const Geometry& g : geometries)
        for (GLenum s : styles)
            for (GLenum n : normals)
                for (GLenum o : {GLenum(GLU_OUTSIDE), GLenum(GLU_INSIDE)})
                    for (bool t : {false, true}) {
                        QuadricCase c;
                        c.group = g.name;
                        c.name = std::string(g.name) + "_" + styleName(s) + "_" + normalsName(n) +
                                 (o == GLU_OUTSIDE ? "_out" : "_in") + (t ? "_tex" : "");
                        c.shape = g.shape;
                        c.a = g.a, c.b = g.b, c.c = g.c, c.d = g.d;
                        c.slices = g.slices, c.stacks = g.stacks;
                        c.drawStyle = s, c.normals = n, c.orientation = o, c.texture = t;
                        cases.push_back(c);
                    }
    // Invalid input: GLU_INVALID_VALUE through the callback and nothing drawn.
    const Geometry bad[] = {
        {"bad_sphere_negative_radius", Shape::Sphere, -1.0, 0, 0, 0, 8, 4},
        {"bad_sphere_slices1", Shape::Sphere, 1.0, 0, 0, 0, 1, 4},
        {"bad_sphere_stacks0", Shape::Sphere, 1.0, 0, 0, 0, 8, 0},
        {"bad_sphere_slices_negative", Shape::Sphere, 1.0, 0, 0, 0, -5, 4},
        {"bad_cylinder_negative_base", Shape::Cylinder, -1.0, 1.0, 1.0, 0, 8, 2},
        {"bad_cylinder_negative_top", Shape::Cylinder, 1.0, -1.0, 1.0, 0, 8, 2},
        {"bad_cylinder_negative_height", Shape::Cylinder, 1.0, 1.0, -1.0, 0, 8, 2},
        {"bad_cylinder_zero_length", Shape::Cylinder, 1.0, 1.0, 0.0, 0, 8, 2},
        {"bad_cylinder_slices1", Shape::Cylinder, 1.0, 1.0, 1.0, 0, 1, 2},
        {"bad_cylinder_stacks0", Shape::Cylinder, 1.0, 1.0, 1.0, 0, 8, 0},
        {"bad_disk_inner_over_outer", Shape::Disk, 2.0, 1.0, 0, 0, 8, 2},
        {"bad_disk_outer_zero", Shape::Disk, 0.0, 0.0, 0, 0, 8, 2},
        {"bad_disk_negative_inner", Shape::Disk, -0.5, 1.0, 0, 0, 8, 2},
        {"bad_disk_loops0", Shape::Disk, 0.0, 1.0, 0, 0, 8, 0},
        {"bad_disk_slices1", Shape::Disk, 0.0, 1.0, 0, 0, 1, 2},
        {"bad_partial_slices1", Shape::PartialDisk, 0.0, 1.0, 0.0, 90.0, 1, 2},
    };
    for (const Geometry& g : bad)
        for (bool callback : {true, false}) {
            QuadricCase c;
            c.group = "bad_input";
            c.name = std::string(g.name) + (callback ? "" : "_no_callback");
            c.shape = g.shape;
            c.a = g.a, c.b = g.b, c.c = g.c, c.d = g.d;
            c.slices = g.slices, c.stacks = g.stacks;
            c.errorCallback = callback;
            cases.push_back(c);
        }
    // Invalid enums: GLU_INVALID_ENUM, and the previous setting stays.
    for (GLenum which :
         {GLenum(GLU_FILL), GLenum(GLU_SMOOTH), GLenum(GLU_OUTSIDE), GLenum(GLU_ERROR)}) {
        QuadricCase c;
        c.group = "bad_enum";
        c.name = std::string("bad_enum_") + (which == GLU_FILL      ? "draw_style"
                                             : which == GLU_SMOOTH  ? "normals"
                                             : which == GLU_OUTSIDE ? "orientation"
                                                                    : "callback");
        c.shape = Shape::Cylinder;
        c.a = 1.0, c.b = 0.5, c.c = 1.0, c.slices = 5, c.stacks = 2;
        c.drawStyle = GLU_LINE, c.normals = GLU_FLAT, c.orientation = GLU_INSIDE;
        c.badEnum = which;
        cases.push_back(c);
    }
    return cases;
}

/// The non-quadric groups (one case each, named like the group).
inline std::vector<std::string> otherGroups() {
    return {"matrices", "project", "error_strings", "get_string", "check_extension"};
}

/// Every group, quadric groups first, in table order.
inline std::vector<std::string> allGroups() {
    std::vector<std::string> groups;
    for (const QuadricCase& c : quadricCases())
        if (groups.empty() || groups.back() != c.group) groups.push_back(c.group);
    for (const std::string& g : otherGroups()) groups.push_back(g);
    return groups;
}

}  // namespace sgl::glutrace
