/* Texture environment: GL_MODULATE, GL_REPLACE, GL_DECAL and GL_BLEND (with
 * GL_TEXTURE_ENV_COLOR) on an RGBA texture over smooth-coloured quads, and MODULATE/BLEND on
 * an RGB and a LUMINANCE texture (second row). */
#include "harness.h"

const struct program_config config = {.width = 128, .height = 64, .depth_bits = 0};

static void quad(float x, float y) {
    glBegin(GL_QUADS);
    glColor4f(1, 0.2f, 0.2f, 1);
    glTexCoord2f(0, 0);
    glVertex2f(x, y);
    glColor4f(0.2f, 1, 0.2f, 0.5f);
    glTexCoord2f(1, 0);
    glVertex2f(x + 28, y);
    glColor4f(0.2f, 0.2f, 1, 1);
    glTexCoord2f(1, 1);
    glVertex2f(x + 28, y + 28);
    glColor4f(1, 1, 1, 0.25f);
    glTexCoord2f(0, 1);
    glVertex2f(x, y + 28);
    glEnd();
}

void draw(void) {
    harness_clear(0.3f, 0.3f, 0.3f);
    harness_pixel_ortho();
    GLubyte img[8 * 8 * 4];
    harness_pattern(img, 8);
    GLuint tex[3];
    glGenTextures(3, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    const GLfloat envColour[4] = {0.1f, 0.9f, 0.8f, 0.6f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envColour);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    static const GLint modes[4] = {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND};
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    for (int i = 0; i < 4; ++i) {
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, modes[i]);
        quad(2.25f + 32.0f * (float)i, 34.25f);
    }
    for (int i = 0; i < 4; ++i) {
        glBindTexture(GL_TEXTURE_2D, tex[1 + i / 2]);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, i % 2 ? GL_BLEND : GL_MODULATE);
        quad(2.25f + 32.0f * (float)i, 2.25f);
    }
}
