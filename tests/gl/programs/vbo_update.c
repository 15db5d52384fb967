/* Buffer objects updated in place: glBufferSubData replaces some colours, glMapBuffer
 * (GL_WRITE_ONLY) moves vertices, glUnmapBuffer; the strip is drawn before and after each. */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include "harness.h"

const struct program_config config = {.width = 96, .height = 48, .depth_bits = 0};

void draw(void) {
    harness_clear(0.1f, 0.1f, 0.1f);
    harness_pixel_ortho();
    GLfloat data[8 * 2 + 8 * 3];
    for (int i = 0; i < 8; ++i) {
        data[2 * i] = 2.0f + 4.0f * (float)i;
        data[2 * i + 1] = i % 2 ? 14.0f : 2.0f;
        data[16 + 3 * i] = 0.2f, data[16 + 3 * i + 1] = 0.4f + 0.08f * (float)i;
        data[16 + 3 * i + 2] = 0.9f;
    }
    GLuint buf;
    glGenBuffers(1, &buf);
    glBindBuffer(GL_ARRAY_BUFFER, buf);
    glBufferData(GL_ARRAY_BUFFER, sizeof data, data, GL_DYNAMIC_DRAW);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, (const void*)0);
    glColorPointer(3, GL_FLOAT, 0, (const void*)(16 * sizeof(GLfloat)));
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 8);
    const GLfloat reds[9] = {1, 0, 0, 1, 0.5f, 0, 1, 1, 0};
    glBufferSubData(GL_ARRAY_BUFFER, (16 + 3 * 2) * sizeof(GLfloat), sizeof reds, reds);
    glTranslatef(0, 16, 0);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 8);
    GLfloat* p = (GLfloat*)glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    if (p) {
        for (int i = 0; i < 8; ++i) {
            p[2 * i] = 40.0f + 7.0f * (float)i;
            p[2 * i + 1] = (i % 2 ? 30.0f : 2.0f) - (float)i;
        }
        for (int i = 0; i < 8; ++i)
            p[16 + 3 * i] = 0.1f * (float)i, p[16 + 3 * i + 1] = 1, p[16 + 3 * i + 2] = 0.3f;
    }
    const GLboolean unmapped = glUnmapBuffer(GL_ARRAY_BUFFER);
    glLoadIdentity();
    glTranslatef(0, 14, 0);
    if (p && unmapped) glDrawArrays(GL_TRIANGLE_STRIP, 0, 8);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDeleteBuffers(1, &buf);
}
