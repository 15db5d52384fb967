// SPDX-License-Identifier: MIT
// softgl's GLU matrix and projection functions (src/gl/glu.cpp) through softgl's own GL and
// OSMesa context: gluPerspective, gluLookAt, gluOrtho2D and gluPickMatrix read back from the
// matrix stacks with glGetFloatv, and gluProject/gluUnProject/gluUnProject4, all against glm
// on seeded random inputs, plus round trips and the failure cases of GLU 1.3 §4.
// Tolerances: the matrices reach GL as float (softgl's stacks are float), so matrix entries
// agree to float precision (1e-5 relative); gluProject/UnProject are double throughout.
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_access.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace {

/// A current softgl OSMesa context on a small RGBA buffer for each test.
class Glu : public testing::Test {
  protected:
    void SetUp() override {
        ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
        ASSERT_NE(ctx_, nullptr);
        ASSERT_TRUE(OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, 8, 8));
    }
    void TearDown() override {
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << "GLU must not cause GL errors";
        OSMesaDestroyContext(ctx_);
    }

    /// The top of `stack` (GL_PROJECTION_MATRIX / GL_MODELVIEW_MATRIX) as a glm matrix.
    static glm::dmat4 top(GLenum stack) {
        GLfloat m[16];
        glGetFloatv(stack, m);
        return glm::dmat4(glm::make_mat4(m));
    }
    /// Loads `m` on the projection stack (rounded to float, as GL keeps it) and returns what
    /// GL holds.
    static glm::dmat4 load(const glm::dmat4& m) {
        glLoadMatrixd(glm::value_ptr(m));
        return top(GL_PROJECTION_MATRIX);
    }

    std::mt19937 rng_{20240601};
    double uniform(double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng_); }
    glm::dvec3 vec3(double lo, double hi) {
        return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)};
    }

  private:
    OSMesaContext ctx_ = nullptr;
    std::array<unsigned char, 8 * 8 * 4> buffer_{};
};

/// Entry-wise |a - b| <= tol * max(1, |b|).
testing::AssertionResult near(const glm::dmat4& a, const glm::dmat4& b, double tol) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!(std::fabs(a[c][r] - b[c][r]) <= tol * std::max(1.0, std::fabs(b[c][r]))))
                return testing::AssertionFailure()
                       << "entry [" << c << "][" << r << "]: " << a[c][r] << " vs " << b[c][r];
    return testing::AssertionSuccess();
}

// ---- Matrices ------------------------------------------------------------------------------

TEST_F(Glu, PerspectiveMatchesGlm) {
    glMatrixMode(GL_PROJECTION);
    for (int i = 0; i < 200; ++i) {
        const double fovy = uniform(1.0, 179.0), aspect = uniform(0.1, 8.0);
        const double zNear = uniform(0.01, 10.0), zFar = zNear + uniform(0.1, 1000.0);
        glLoadIdentity();
        gluPerspective(fovy, aspect, zNear, zFar);
        EXPECT_TRUE(near(top(GL_PROJECTION_MATRIX),
                         glm::perspective(glm::radians(fovy), aspect, zNear, zFar), 1e-5))
            << fovy << " " << aspect << " " << zNear << " " << zFar;
    }
}

TEST_F(Glu, PerspectiveMultipliesTheCurrentMatrix) {
    glMatrixMode(GL_PROJECTION);
    for (int i = 0; i < 50; ++i) {
        glm::dmat4 m;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m[c][r] = uniform(-2, 2);
        const glm::dmat4 before = load(m);
        gluPerspective(45.0, 1.5, 0.5, 50.0);
        EXPECT_TRUE(near(top(GL_PROJECTION_MATRIX),
                         before * glm::perspective(glm::radians(45.0), 1.5, 0.5, 50.0), 1e-5));
    }
}

TEST_F(Glu, DegeneratePerspectiveLeavesTheMatrix) {
    glMatrixMode(GL_PROJECTION);
    const glm::dmat4 m = load(glm::dmat4(2.0));
    gluPerspective(60.0, 1.0, 3.0, 3.0);   // zNear == zFar
    gluPerspective(60.0, 0.0, 1.0, 10.0);  // aspect 0
    gluPerspective(0.0, 1.0, 1.0, 10.0);   // fovy 0: no cotangent
    EXPECT_EQ(top(GL_PROJECTION_MATRIX), m);
}

TEST_F(Glu, LookAtMatchesGlm) {
    glMatrixMode(GL_MODELVIEW);
    int tested = 0;
    while (tested < 200) {
        const glm::dvec3 eye = vec3(-10, 10), center = vec3(-10, 10), up = vec3(-1, 1);
        const glm::dvec3 f = center - eye;
        // glm and GLU agree for any up not (nearly) parallel to the view direction.
        if (glm::length(f) < 0.1 || glm::length(up) < 0.1 ||
            glm::length(glm::cross(glm::normalize(f), glm::normalize(up))) < 0.2)
            continue;
        glLoadIdentity();
        gluLookAt(eye.x, eye.y, eye.z, center.x, center.y, center.z, up.x, up.y, up.z);
        // The rotation is float math (1e-6), the translation column scales with |eye|.
        EXPECT_TRUE(near(top(GL_MODELVIEW_MATRIX), glm::lookAt(eye, center, up), 2e-5));
        ++tested;
    }
}

TEST_F(Glu, LookAtMapsEyeToOriginAndCenterToMinusZ) {
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const glm::dvec3 eye(1, 2, 3), center(4, -2, 3), up(0, 0, 1);
    gluLookAt(eye.x, eye.y, eye.z, center.x, center.y, center.z, up.x, up.y, up.z);
    const glm::dmat4 m = top(GL_MODELVIEW_MATRIX);
    const glm::dvec4 e = m * glm::dvec4(eye, 1), c = m * glm::dvec4(center, 1);
    EXPECT_NEAR(glm::length(glm::dvec3(e)), 0.0, 1e-6);
    EXPECT_NEAR(c.x, 0.0, 1e-6);
    EXPECT_NEAR(c.y, 0.0, 1e-6);
    EXPECT_NEAR(c.z, -5.0, 1e-5);  // |center - eye| = 5, straight ahead
    const glm::dvec4 u = m * glm::dvec4(up, 0);
    EXPECT_NEAR(u.y, 1.0, 1e-6);  // up maps to +y
}

TEST_F(Glu, DegenerateLookAtStaysFinite) {
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(1, 1, 1, 1, 1, 1, 0, 1, 0);  // eye == center
    gluLookAt(0, 0, 0, 0, 1, 0, 0, 1, 0);  // up parallel to the view direction
    const glm::dmat4 m = top(GL_MODELVIEW_MATRIX);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(m[c][r]));
}

TEST_F(Glu, Ortho2DMatchesGlm) {
    glMatrixMode(GL_PROJECTION);
    for (int i = 0; i < 100; ++i) {
        double l = uniform(-100, 100), r = uniform(-100, 100);
        double b = uniform(-100, 100), t = uniform(-100, 100);
        if (std::fabs(r - l) < 0.1 || std::fabs(t - b) < 0.1) continue;
        glLoadIdentity();
        gluOrtho2D(l, r, b, t);
        // glOrtho rounds its arguments to float before building the matrix (softgl as Mesa
        // does), which matters when r - l or t - b cancels: the oracle takes them rounded too.
        const glm::dmat4 want =
            glm::ortho(double(float(l)), double(float(r)), double(float(b)), double(float(t)));
        EXPECT_TRUE(near(top(GL_PROJECTION_MATRIX), want, 1e-5));
    }
}

TEST_F(Glu, PickMatrixMatchesGlmAndMapsTheRegionOntoTheClipVolume) {
    glMatrixMode(GL_PROJECTION);
    for (int i = 0; i < 100; ++i) {
        const GLint view[4] = {int(uniform(-50, 50)), int(uniform(-50, 50)), int(uniform(10, 1000)),
                               int(uniform(10, 1000))};
        const double x = view[0] + uniform(0, view[2]), y = view[1] + uniform(0, view[3]);
        const double dx = uniform(0.5, 20), dy = uniform(0.5, 20);
        glLoadIdentity();
        GLint viewCopy[4] = {view[0], view[1], view[2], view[3]};
        gluPickMatrix(x, y, dx, dy, viewCopy);
        const glm::dmat4 pick = top(GL_PROJECTION_MATRIX);
        EXPECT_TRUE(near(pick,
                         glm::pickMatrix(glm::dvec2(x, y), glm::dvec2(dx, dy),
                                         glm::ivec4(view[0], view[1], view[2], view[3])),
                         1e-5));
        // The region's corners, in NDC before the pick matrix, land on the clip square.
        for (int cx : {-1, 1})
            for (int cy : {-1, 1}) {
                const double wx = x + cx * dx / 2, wy = y + cy * dy / 2;
                const glm::dvec4 ndc((wx - view[0]) / view[2] * 2 - 1,
                                     (wy - view[1]) / view[3] * 2 - 1, 0, 1);
                const glm::dvec4 p = pick * ndc;
                // Entries reach view / delta ~ 2000, kept as float: 1e-3 absolute.
                EXPECT_NEAR(p.x, cx, 1e-3);
                EXPECT_NEAR(p.y, cy, 1e-3);
            }
    }
}

TEST_F(Glu, EmptyPickRegionLeavesTheMatrix) {
    glMatrixMode(GL_PROJECTION);
    const glm::dmat4 m = load(glm::dmat4(3.0));
    GLint view[4] = {0, 0, 100, 100};
    gluPickMatrix(10, 10, 0, 5, view);
    gluPickMatrix(10, 10, 5, -1, view);
    gluPickMatrix(10, 10, 5, 5, nullptr);
    EXPECT_EQ(top(GL_PROJECTION_MATRIX), m);
}

// ---- gluProject / gluUnProject ---------------------------------------------------------------

struct Camera {
    glm::dmat4 model, proj;
    GLint view[4];
    glm::dvec4 viewport() const { return {view[0], view[1], view[2], view[3]}; }
};

class GluProject : public Glu {
  protected:
    Camera randomCamera() {
        Camera c;
        const glm::dvec3 eye = vec3(-5, 5) + glm::dvec3(0, 0, 12);
        c.model = glm::lookAt(eye, vec3(-1, 1), glm::dvec3(0, 1, 0)) *
                  glm::rotate(glm::dmat4(1), uniform(0, 6), glm::normalize(vec3(0.1, 1)));
        c.proj = glm::perspective(uniform(0.3, 2.5), uniform(0.5, 2), 0.5, 60.0);
        c.view[0] = int(uniform(-20, 20)), c.view[1] = int(uniform(-20, 20));
        c.view[2] = int(uniform(50, 800)), c.view[3] = int(uniform(50, 800));
        return c;
    }
};

TEST_F(GluProject, ProjectMatchesGlm) {
    for (int i = 0; i < 300; ++i) {
        const Camera c = randomCamera();
        const glm::dvec3 obj = vec3(-3, 3);
        double wx, wy, wz;
        ASSERT_EQ(gluProject(obj.x, obj.y, obj.z, glm::value_ptr(c.model), glm::value_ptr(c.proj),
                             c.view, &wx, &wy, &wz),
                  GL_TRUE);
        const glm::dvec3 w = glm::projectNO(obj, c.model, c.proj, c.viewport());
        EXPECT_NEAR(wx, w.x, 1e-9 * std::max(1.0, std::fabs(w.x)));
        EXPECT_NEAR(wy, w.y, 1e-9 * std::max(1.0, std::fabs(w.y)));
        EXPECT_NEAR(wz, w.z, 1e-9 * std::max(1.0, std::fabs(w.z)));
    }
}

TEST_F(GluProject, UnProjectMatchesGlmAndRoundTrips) {
    for (int i = 0; i < 300; ++i) {
        const Camera c = randomCamera();
        const glm::dvec3 win(c.view[0] + uniform(0, c.view[2]), c.view[1] + uniform(0, c.view[3]),
                             uniform(0, 1));
        double ox, oy, oz;
        ASSERT_EQ(gluUnProject(win.x, win.y, win.z, glm::value_ptr(c.model), glm::value_ptr(c.proj),
                               c.view, &ox, &oy, &oz),
                  GL_TRUE);
        const glm::dvec3 o = glm::unProjectNO(win, c.model, c.proj, c.viewport());
        const double scale = std::max(1.0, glm::length(o));
        EXPECT_NEAR(ox, o.x, 1e-8 * scale);
        EXPECT_NEAR(oy, o.y, 1e-8 * scale);
        EXPECT_NEAR(oz, o.z, 1e-8 * scale);
        // And back: projecting the result gives the window point again.
        double wx, wy, wz;
        ASSERT_EQ(gluProject(ox, oy, oz, glm::value_ptr(c.model), glm::value_ptr(c.proj), c.view,
                             &wx, &wy, &wz),
                  GL_TRUE);
        EXPECT_NEAR(wx, win.x, 1e-6);
        EXPECT_NEAR(wy, win.y, 1e-6);
        EXPECT_NEAR(wz, win.z, 1e-8);
    }
}

TEST_F(GluProject, UnProject4MatchesTheInverseTransform) {
    for (int i = 0; i < 200; ++i) {
        const Camera c = randomCamera();
        const double nearVal = uniform(0, 0.4), farVal = uniform(0.6, 1);
        const glm::dvec4 win(c.view[0] + uniform(0, c.view[2]), c.view[1] + uniform(0, c.view[3]),
                             uniform(nearVal, farVal), uniform(0.2, 3));
        double o[4];
        ASSERT_EQ(gluUnProject4(win.x, win.y, win.z, win.w, glm::value_ptr(c.model),
                                glm::value_ptr(c.proj), c.view, nearVal, farVal, &o[0], &o[1],
                                &o[2], &o[3]),
                  GL_TRUE);
        // GLU 1.3 §4.3: (obj, objW) = (P M)^-1 (2(win - view)/size - 1, 2(z - n)/(f - n) - 1, w).
        const glm::dvec4 ndc((win.x - c.view[0]) / c.view[2] * 2 - 1,
                             (win.y - c.view[1]) / c.view[3] * 2 - 1,
                             (win.z - nearVal) / (farVal - nearVal) * 2 - 1, win.w);
        const glm::dvec4 want = glm::inverse(c.proj * c.model) * ndc;
        for (int k = 0; k < 4; ++k)
            EXPECT_NEAR(o[k], want[k], 1e-8 * std::max(1.0, std::fabs(want[k])));
        // With clipW = 1 and the default range it agrees with gluUnProject after the divide.
        double u[4], p[3];
        ASSERT_EQ(
            gluUnProject4(win.x, win.y, win.z, 1.0, glm::value_ptr(c.model), glm::value_ptr(c.proj),
                          c.view, 0.0, 1.0, &u[0], &u[1], &u[2], &u[3]),
            GL_TRUE);
        ASSERT_EQ(gluUnProject(win.x, win.y, win.z, glm::value_ptr(c.model), glm::value_ptr(c.proj),
                               c.view, &p[0], &p[1], &p[2]),
                  GL_TRUE);
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(u[k] / u[3], p[k], 1e-9 * std::max(1.0, std::fabs(p[k])));
    }
}

TEST_F(GluProject, FailuresReturnFalseAndLeaveTheOutputs) {
    const glm::dmat4 ident(1.0), zero(0.0);
    const GLint view[4] = {0, 0, 100, 100};
    double x = 7, y = 8, z = 9, w = 10;
    auto untouched = [&] { return x == 7 && y == 8 && z == 9 && w == 10; };
    // w == 0 after the projection: the projection's last row is zero.
    glm::dmat4 noW(1.0);
    noW[3][3] = 0.0;
    EXPECT_EQ(gluProject(1, 2, 3, glm::value_ptr(ident), glm::value_ptr(noW), view, &x, &y, &z),
              GL_FALSE);
    EXPECT_EQ(gluProject(1, 2, 3, glm::value_ptr(ident), glm::value_ptr(zero), view, &x, &y, &z),
              GL_FALSE);
    EXPECT_TRUE(untouched());
    // Singular matrices: zero, rank 3 (two equal rows), and a singular model.
    glm::dmat4 rank3(1.0);
    rank3 = glm::row(rank3, 2, glm::row(rank3, 1));
    glm::dmat4 flatten(1.0);
    flatten[2][2] = 0.0;  // projects onto z = 0
    const glm::dmat4* singular[] = {&zero, &rank3};
    for (const glm::dmat4* m : singular) {
        EXPECT_EQ(
            gluUnProject(5, 5, 0.5, glm::value_ptr(ident), glm::value_ptr(*m), view, &x, &y, &z),
            GL_FALSE);
        EXPECT_EQ(gluUnProject4(5, 5, 0.5, 1, glm::value_ptr(ident), glm::value_ptr(*m), view, 0, 1,
                                &x, &y, &z, &w),
                  GL_FALSE);
    }
    EXPECT_EQ(
        gluUnProject(5, 5, 0.5, glm::value_ptr(flatten), glm::value_ptr(ident), view, &x, &y, &z),
        GL_FALSE);
    EXPECT_TRUE(untouched());
    // Null pointers.
    EXPECT_EQ(gluProject(1, 2, 3, nullptr, glm::value_ptr(ident), view, &x, &y, &z), GL_FALSE);
    EXPECT_EQ(
        gluProject(1, 2, 3, glm::value_ptr(ident), glm::value_ptr(ident), nullptr, &x, &y, &z),
        GL_FALSE);
    EXPECT_EQ(gluUnProject(1, 2, 0.5, glm::value_ptr(ident), glm::value_ptr(ident), view, &x, &y,
                           nullptr),
              GL_FALSE);
    EXPECT_TRUE(untouched());
}

// ---- Strings ---------------------------------------------------------------------------------

TEST_F(Glu, ErrorStringNamesEveryErrorSoftglReports) {
    // Provoke each GL error softgl's glGetError can return and look its text up.
    std::set<std::string> texts;
    auto text = [&](GLenum e) {
        const GLubyte* s = gluErrorString(e);
        EXPECT_NE(s, nullptr) << e;
        if (s) texts.insert(reinterpret_cast<const char*>(s));
    };
    glMatrixMode(0);
    text(glGetError());  // GL_INVALID_ENUM
    glViewport(0, 0, -1, 1);
    text(glGetError());  // GL_INVALID_VALUE
    glBegin(GL_POINTS);
    glBegin(GL_POINTS);
    text(glGetError());  // GL_INVALID_OPERATION
    glEnd();
    glMatrixMode(GL_PROJECTION);
    for (int i = 0; i < 100; ++i) glPushMatrix();
    text(glGetError());  // GL_STACK_OVERFLOW
    for (int i = 0; i < 200; ++i) glPopMatrix();
    text(glGetError());  // GL_STACK_UNDERFLOW
    EXPECT_EQ(texts.size(), 5u);
    // Unknown codes have no text.
    EXPECT_EQ(gluErrorString(0x1234), nullptr);
    EXPECT_NE(gluErrorString(GLU_INVALID_VALUE), nullptr);
}

TEST_F(Glu, GetStringAndCheckExtension) {
    ASSERT_NE(gluGetString(GLU_VERSION), nullptr);
    EXPECT_STREQ(reinterpret_cast<const char*>(gluGetString(GLU_VERSION)), "1.3");
    ASSERT_NE(gluGetString(GLU_EXTENSIONS), nullptr);
    EXPECT_EQ(gluGetString(GL_VENDOR), nullptr);
    auto check = [](const char* name, const char* list) {
        return gluCheckExtension(reinterpret_cast<const GLubyte*>(name),
                                 reinterpret_cast<const GLubyte*>(list));
    };
    EXPECT_EQ(check("GL_B", "GL_A GL_B GL_C"), GL_TRUE);
    EXPECT_EQ(check("GL_A", "GL_AB GL_BA"), GL_FALSE);  // whole words only
    EXPECT_EQ(check("GL_AB", "GL_A"), GL_FALSE);
    EXPECT_EQ(check("", "GL_A"), GL_FALSE);
    EXPECT_EQ(check("GL_A", ""), GL_FALSE);
    EXPECT_EQ(gluCheckExtension(nullptr, reinterpret_cast<const GLubyte*>("GL_A")), GL_FALSE);
    // Every word of softgl's own GL extension string is found in it.
    const char* ext = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
    if (ext) {
        std::string word;
        for (const char* p = ext;; ++p) {
            if (*p == ' ' || *p == 0) {
                if (!word.empty()) {
                    EXPECT_EQ(check(word.c_str(), ext), GL_TRUE) << word;
                }
                word.clear();
                if (*p == 0) break;
            } else {
                word += *p;
            }
        }
    }
}

}  // namespace
