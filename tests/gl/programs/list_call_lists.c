/* glCallLists with glListBase: a "string" of list indices as GL_UNSIGNED_BYTE and
 * GL_UNSIGNED_SHORT and GL_INT arrays, each list drawing one glyph-like bar pattern and
 * advancing. */
#include "harness.h"

const struct program_config config = {.width = 128, .height = 48, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    const GLuint base = glGenLists(8);
    for (GLuint i = 0; i < 8; ++i) {
        glNewList(base + i, GL_COMPILE);
        glBegin(GL_QUADS);
        for (int bit = 0; bit < 3; ++bit) {
            if (!((i >> bit) & 1)) continue;
            glVertex2f(0, 4.0f * (float)bit);
            glVertex2f(6, 4.0f * (float)bit);
            glVertex2f(6, 4.0f * (float)bit + 3);
            glVertex2f(0, 4.0f * (float)bit + 3);
        }
        glVertex2f(0, 0); /* a thin base line in every glyph */
        glVertex2f(6, 0);
        glVertex2f(6, 1);
        glVertex2f(0, 1);
        glEnd();
        glTranslatef(8, 0, 0);
        glEndList();
    }
    glListBase(base);
    const GLubyte s1[] = {1, 2, 3, 4, 5, 6, 7, 0, 7, 5};
    glColor3f(1, 0.8f, 0.2f);
    glTranslatef(2, 32, 0);
    glCallLists(10, GL_UNSIGNED_BYTE, s1);
    const GLushort s2[] = {7, 6, 5, 4, 3, 2, 1};
    glLoadIdentity();
    glTranslatef(2, 18, 0);
    glColor3f(0.3f, 0.9f, 1);
    glCallLists(7, GL_UNSIGNED_SHORT, s2);
    glListBase(base + 2); /* offsets relative to base + 2: -2 is list base */
    const GLint s3[] = {-2, -1, 0, 1, 2, 3, 4, 5};
    glLoadIdentity();
    glTranslatef(2, 4, 0);
    glColor3f(1, 0.3f, 0.6f);
    glCallLists(8, GL_INT, s3);
    glListBase(0);
}
