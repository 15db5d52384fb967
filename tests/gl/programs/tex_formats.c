/* Texture formats: one 4x4 source uploaded as GL_RGB, GL_RGBA, GL_LUMINANCE,
 * GL_LUMINANCE_ALPHA and GL_ALPHA (client formats RGB, RGBA, LUMINANCE, LUMINANCE_ALPHA,
 * ALPHA), drawn with MODULATE over an orange colour and alpha blending onto stripes. */
#include "harness.h"

const struct program_config config = {.width = 160, .height = 32, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    glBegin(GL_QUADS); /* background stripes */
    for (int i = 0; i < 8; ++i) {
        glColor3f(i % 2 ? 0.2f : 0.9f, 0.9f, i % 2 ? 0.9f : 0.2f);
        glVertex2f(0, 4.0f * (float)i);
        glVertex2f(160, 4.0f * (float)i);
        glVertex2f(160, 4.0f * (float)i + 4);
        glVertex2f(0, 4.0f * (float)i + 4);
    }
    glEnd();
    GLubyte rgba[16 * 4], rgb[16 * 3], lum[16], la[16 * 2], alpha[16];
    for (int i = 0; i < 16; ++i) {
        rgba[4 * i] = rgb[3 * i] = (GLubyte)(i * 16);
        rgba[4 * i + 1] = rgb[3 * i + 1] = (GLubyte)(255 - i * 16);
        rgba[4 * i + 2] = rgb[3 * i + 2] = (GLubyte)(i % 2 ? 255 : 0);
        rgba[4 * i + 3] = alpha[i] = la[2 * i + 1] = (GLubyte)(255 - 12 * i);
        lum[i] = la[2 * i] = (GLubyte)(i * 17);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1, 0.6f, 0.3f, 1);
    static const GLenum formats[5] = {GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA};
    const void* data[5] = {rgb, rgba, lum, la, alpha};
    for (int i = 0; i < 5; ++i) {
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)formats[i], 4, 4, 0, formats[i], GL_UNSIGNED_BYTE,
                     data[i]);
        harness_tex_quad(2.0f + 32.0f * (float)i, 2, 30.0f + 32.0f * (float)i, 30, 0, 0, 1, 1);
    }
}
