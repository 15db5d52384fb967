/* Mipmapping: a 32x32 texture with hand-made levels of distinct colours (so the chosen level
 * shows), on a floor receding into the distance, with the four mipmapped min filters
 * NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST, NEAREST_MIPMAP_LINEAR, LINEAR_MIPMAP_LINEAR
 * (and GL_NEAREST, GL_LINEAR) in six columns. */
#include "harness.h"

const struct program_config config = {.width = 144, .height = 64, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    static const GLubyte level_colour[6][3] = {{255, 255, 255}, {255, 60, 60}, {60, 255, 60},
                                               {60, 60, 255},   {255, 255, 0}, {0, 255, 255}};
    static GLubyte img[32 * 32 * 4];
    for (int level = 0, n = 32; n >= 1; ++level, n /= 2) {
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                GLubyte* p = img + 4 * (y * n + x);
                const int dark = (x + y) % 2;
                for (int c = 0; c < 3; ++c)
                    p[c] = (GLubyte)(dark ? level_colour[level][c] / 3 : level_colour[level][c]);
                p[3] = 255;
            }
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    static const GLenum filters[6] = {GL_NEAREST_MIPMAP_NEAREST,
                                      GL_LINEAR_MIPMAP_NEAREST,
                                      GL_NEAREST_MIPMAP_LINEAR,
                                      GL_LINEAR_MIPMAP_LINEAR,
                                      GL_NEAREST,
                                      GL_LINEAR};
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.05, 0.05, -0.05, 0.05, 0.1, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int i = 0; i < 6; ++i) {
        glViewport(24 * i, 0, 24, 64);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filters[i]);
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0);
        glVertex3f(-1, -1, -1);
        glTexCoord2f(4, 0);
        glVertex3f(1, -1, -1);
        glTexCoord2f(4, 80);
        glVertex3f(1, -1, -60);
        glTexCoord2f(0, 80);
        glVertex3f(-1, -1, -60);
        glEnd();
    }
}
