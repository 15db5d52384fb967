/* The immediate-mode entry point forms: glVertex{2,3,4}{s,i,f,d}[v], glColor{3,4}{b,s,i,f,d,
 * ub,us,ui}[v] and glRect{s,i,f,d}[v]; each draws a small quad in its own cell. */
#include "harness.h"

const struct program_config config = {.width = 128, .height = 48, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    glBegin(GL_QUADS);
    /* row 1: vertex forms, colour 3f */
    glColor3f(1, 0, 0);
    glVertex2s(2, 2), glVertex2i(10, 2), glVertex2f(10, 10), glVertex2d(2, 10);
    const GLshort vs[4] = {14, 2, 0, 1};
    const GLint vi[4] = {22, 2, 0, 1};
    const GLfloat vf[4] = {22, 10, 0, 1};
    const GLdouble vd[4] = {14, 10, 0, 1};
    glColor3f(0, 1, 0);
    glVertex2sv(vs), glVertex2iv(vi), glVertex2fv(vf), glVertex2dv(vd);
    glColor3f(0, 0, 1);
    glVertex3s(26, 2, 0), glVertex3i(34, 2, 0), glVertex3f(34, 10, 0), glVertex3d(26, 10, 0);
    glColor3f(1, 1, 0);
    glVertex3sv((const GLshort[]){38, 2, 0}), glVertex3iv((const GLint[]){46, 2, 0});
    glVertex3fv((const GLfloat[]){46, 10, 0}), glVertex3dv((const GLdouble[]){38, 10, 0});
    glColor3f(0, 1, 1); /* w = 2: coordinates doubled, then divided */
    glVertex4s(100, 4, 0, 2), glVertex4i(116, 4, 0, 2), glVertex4f(116, 20, 0, 2),
        glVertex4d(100, 20, 0, 2);
    const GLshort vs4[4] = {60, 2, 0, 1};
    const GLint vi4[4] = {68, 2, 0, 1};
    const GLfloat vf4[4] = {68, 10, 0, 1};
    const GLdouble vd4[4] = {60, 10, 0, 1};
    glColor3f(1, 0, 1);
    glVertex4sv(vs4), glVertex4iv(vi4), glVertex4fv(vf4), glVertex4dv(vd4);
    /* row 2: colour forms */
    const float y0 = 16, y1 = 24;
    int x = 2;
#define CELL(colour_call)                                                                 \
    colour_call;                                                                          \
    glVertex2f((float)x, y0), glVertex2f((float)x + 6, y0), glVertex2f((float)x + 6, y1), \
        glVertex2f((float)x, y1);                                                         \
    x += 8
    CELL(glColor3b(127, 64, 0));
    CELL(glColor3s(32767, 0, 16384));
    CELL(glColor3i(0, 2147483647, 1073741824));
    CELL(glColor3d(0.25, 0.5, 0.75));
    CELL(glColor3ub(200, 100, 50));
    CELL(glColor3us(65535, 30000, 0));
    CELL(glColor3ui(0, 0, 4294967295u));
    CELL(glColor4b(127, 127, 0, 127));
    CELL(glColor4s(0, 32767, 32767, 32767));
    CELL(glColor4i(2147483647, 0, 2147483647, 2147483647));
    CELL(glColor4d(0.9, 0.8, 0.1, 1));
    CELL(glColor4ub(10, 200, 90, 255));
    CELL(glColor4us(40000, 40000, 65535, 65535));
    CELL(glColor4ui(4294967295u, 2147483648u, 0, 4294967295u));
    CELL(glColor3bv((const GLbyte[]){-128, 100, 20})); /* negative clamps to 0 */
    CELL(glColor4fv((const GLfloat[]){0.3f, 0.3f, 1, 1}));
#undef CELL
    glEnd();
    /* row 3: rectangles */
    glColor3f(1, 0.5f, 0);
    glRects(2, 30, 10, 38);
    glColor3f(0.5f, 1, 0);
    glRecti(22, 30, 14, 38); /* reversed x: same rectangle, other winding */
    glColor3f(0, 0.5f, 1);
    glRectf(26.5f, 30.5f, 34.5f, 38.5f);
    glColor3f(1, 0, 0.5f);
    glRectd(38, 30, 46, 38);
    glColor3f(1, 1, 1);
    glRectfv((const GLfloat[]){50, 30}, (const GLfloat[]){58, 38});
    glColor3f(0.6f, 0.6f, 0.6f);
    glRectiv((const GLint[]){62, 30}, (const GLint[]){70, 38});
    glRectsv((const GLshort[]){74, 30}, (const GLshort[]){82, 38});
    glRectdv((const GLdouble[]){86, 30}, (const GLdouble[]){94, 46});
}
