/* glScissor limits glClear (colour and depth) and drawing; a scissor box partly outside the
 * buffer, and a cleared depth window letting a far quad through. */
#include "harness.h"

const struct program_config config = {.width = 64, .height = 48, .depth_bits = 24};

void draw(void) {
    harness_clear(0.2f, 0.2f, 0.2f);
    harness_pixel_ortho();
    glEnable(GL_SCISSOR_TEST);
    glScissor(4, 6, 20, 12);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(50, 30, 40, 40); /* past the top-right corner */
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(10, 10, 30, 30);
    glBegin(GL_TRIANGLES);
    glColor3f(0, 1, 0);
    glVertex2f(0, 0);
    glVertex2f(64, 0);
    glVertex2f(32, 48);
    glEnd();
    /* depth: everything near, then a window of the depth cleared to 1 */
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glClearDepth(0.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(30, 2, 20, 20);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glBegin(GL_QUADS); /* z = 0 maps to depth 0.5: passes only inside the cleared window */
    glColor3f(1, 1, 0);
    glVertex2f(20, 8);
    glVertex2f(60, 8);
    glVertex2f(60, 16);
    glVertex2f(20, 16);
    glEnd();
}
