/* GLU quadrics with gluQuadricTexture(GL_TRUE) and GLU_FLAT normals: a textured lit sphere,
 * cylinder and disk (the texture shows GLU's s/t parameterisation). */
#include <GL/glu.h>

#include "harness.h"

const struct program_config config = {.width = 96, .height = 40, .depth_bits = 24};

void draw(void) {
    harness_clear(0.1f, 0.1f, 0.1f);
    glEnable(GL_DEPTH_TEST);
    harness_lit_view();
    GLubyte img[8 * 8 * 4];
    harness_pattern(img, 8);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat lp[4] = {-1, 1, 2, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, lp);
    GLUquadric* q = gluNewQuadric();
    gluQuadricTexture(q, GL_TRUE);
    gluQuadricNormals(q, GLU_FLAT);
    glPushMatrix();
    glTranslatef(-2.2f, 0, 0);
    glRotatef(-80, 1, 0, 0);
    gluSphere(q, 1.0, 16, 10);
    glPopMatrix();
    gluQuadricNormals(q, GLU_SMOOTH);
    glPushMatrix();
    glTranslatef(0, -0.9f, 0);
    glRotatef(-75, 1, 0, 0);
    gluCylinder(q, 0.8, 0.8, 1.8, 16, 4);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(2.2f, 0, 0);
    glRotatef(-20, 1, 0, 0);
    gluDisk(q, 0.2, 1.0, 16, 4);
    glPopMatrix();
    gluDeleteQuadric(q);
}
