/* GL_LIGHT_MODEL_COLOR_CONTROL: on a dark checker texture (GL_MODULATE), GL_SINGLE_COLOR
 * (left) darkens the specular highlight with the texture, GL_SEPARATE_SPECULAR_COLOR (right)
 * adds it after texturing. */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 48, .depth_bits = 0};

static void plane(void) {
    glNormal3f(0, 0, 1);
    for (int j = 0; j < 16; ++j) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= 16; ++i) {
            glTexCoord2f((float)i / 16.0f, (float)j / 16.0f);
            glVertex3f(-1.6f + 0.2f * (float)i, -1.6f + 0.2f * (float)j, 0);
            glTexCoord2f((float)i / 16.0f, (float)(j + 1) / 16.0f);
            glVertex3f(-1.6f + 0.2f * (float)i, -1.4f + 0.2f * (float)j, 0);
        }
        glEnd();
    }
}

void draw(void) {
    harness_clear(0, 0, 0);
    harness_lit_view();
    static const GLubyte checker[4][4][3] = {
        {{40, 20, 20}, {200, 60, 60}, {40, 20, 20}, {200, 60, 60}},
        {{200, 60, 60}, {40, 20, 20}, {200, 60, 60}, {40, 20, 20}},
        {{40, 20, 20}, {200, 60, 60}, {40, 20, 20}, {200, 60, 60}},
        {{200, 60, 60}, {40, 20, 20}, {200, 60, 60}, {40, 20, 20}}};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat pos[4] = {0, 0, 1, 0}, spec[4] = {1, 1, 1, 1}, diff[4] = {1, 1, 1, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diff);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 20);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    for (int i = 0; i < 2; ++i) {
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL,
                      i ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
        glPushMatrix();
        glTranslatef(i ? 1.8f : -1.8f, 0, 0);
        glScalef(0.5f, 0.8f, 1);
        plane();
        glPopMatrix();
    }
}
