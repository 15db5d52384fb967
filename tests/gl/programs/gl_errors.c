/* GL error semantics: each check provokes (or not) an error and draws a green cell when
 * glGetError returned what the spec says, red otherwise; errors inside glBegin/glEnd, bad
 * enums, negative sizes, stack underflow and overflow. */
#include "harness.h"

const struct program_config config = {
    .width = 96, .height = 16, .depth_bits = 0, .expect_errors = 1};

static int cell = 0;

static void check(GLenum expected) {
    const GLenum got = glGetError();
    const int ok = got == expected;
    glColor3f(ok ? 0.0f : 1.0f, ok ? 1.0f : 0.0f, 0.2f * (float)(cell % 2));
    glBegin(GL_QUADS);
    glVertex2f(1.0f + 6.0f * (float)cell, 2);
    glVertex2f(6.0f + 6.0f * (float)cell, 2);
    glVertex2f(6.0f + 6.0f * (float)cell, 14);
    glVertex2f(1.0f + 6.0f * (float)cell, 14);
    glEnd();
    ++cell;
    while (glGetError() != GL_NO_ERROR) {
    }
}

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    check(GL_NO_ERROR);
    glEnable(0x1234);
    check(GL_INVALID_ENUM);
    glMatrixMode(GL_TEXTURE + 100);
    check(GL_INVALID_ENUM);
    glBegin(GL_POINTS);
    glEnd();
    check(GL_NO_ERROR);
    glBegin(0x1234); /* not GL_POLYGON + 1: that is GL_LINES_ADJACENCY in GL 3.2 */
    check(GL_INVALID_ENUM);
    glBegin(GL_TRIANGLES);
    glClear(GL_COLOR_BUFFER_BIT); /* not allowed between Begin and End */
    glEnd();
    check(GL_INVALID_OPERATION);
    glEnd(); /* End without Begin */
    check(GL_INVALID_OPERATION);
    glViewport(0, 0, -1, 10);
    check(GL_INVALID_VALUE);
    glLineWidth(0);
    check(GL_INVALID_VALUE);
    glPointSize(-1);
    check(GL_INVALID_VALUE);
    glPopMatrix(); /* modelview stack has only one matrix */
    check(GL_STACK_UNDERFLOW);
    glMatrixMode(GL_PROJECTION);
    for (int i = 0; i < 100; ++i) glPushMatrix(); /* deeper than any projection stack */
    check(GL_STACK_OVERFLOW);
    for (int i = 0; i < 100; ++i) glPopMatrix();
    while (glGetError() != GL_NO_ERROR) { /* the pops past the bottom underflowed */
    }
    glMatrixMode(GL_MODELVIEW);
    glDepthFunc(GL_ALWAYS + 1);
    check(GL_INVALID_ENUM);
    glBlendFunc(GL_SRC_ALPHA, GL_RGBA);
    check(GL_INVALID_ENUM);
    glClear(0x80000000);
    check(GL_INVALID_VALUE);
    glOrtho(0, 0, 0, 1, 0, 1);
    check(GL_INVALID_VALUE);
}
