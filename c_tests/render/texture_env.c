/* Each texture environment mode with each base internal format: columns,
 * left to right, GL_MODULATE, GL_DECAL, GL_BLEND (a teal environment
 * colour), GL_REPLACE and GL_ADD; rows, bottom to top, GL_RGB, GL_RGBA,
 * GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA and GL_INTENSITY textures, on
 * smooth-shaded squares whose colour and alpha vary. The 2×2 images come
 * in different client formats and types (packed 5_6_5, BGRA with
 * 8_8_8_8_REV, floats, shorts, signed bytes, bytes with a row length and
 * skipped pixels), and the results' alpha is kept in the image. */
#include "../common.h"

static void square(float x, float y)
{
    glBegin(GL_QUADS);
    glColor4f(1.0f, 0.3f, 0.2f, 1.0f);
    glTexCoord2f(0, 0);
    glVertex2f(x, y);
    glColor4f(0.2f, 1.0f, 0.4f, 0.7f);
    glTexCoord2f(1, 0);
    glVertex2f(x + 28, y);
    glColor4f(0.3f, 0.4f, 1.0f, 0.4f);
    glTexCoord2f(1, 1);
    glVertex2f(x + 28, y + 28);
    glColor4f(0.9f, 0.9f, 0.9f, 0.1f);
    glTexCoord2f(0, 1);
    glVertex2f(x, y + 28);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLenum modes[5] = {GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD};
    static const GLfloat env_color[4] = {0.1f, 0.6f, 0.6f, 0.5f};
    static const GLushort rgb565[4] = {0xf800, 0x07e0, 0x001f, 0xffff};
    static const GLuint bgra[4] = {0xff0000ffu, 0x8000ff00u, 0x40ff0000u, 0xc0808080u};
    static const GLfloat lum[4] = {0.0f, 0.33f, 0.66f, 1.0f};
    static const GLushort lum_alpha[8] = {0xffff, 0x2000, 0x8000, 0xffff, 0x4000, 0x8000, 0x0000, 0xc000};
    static const GLbyte alpha[4] = {127, 64, 0, 32};
    /* Rows of 3 pixels, one skipped at the start: 2×2 intensities. */
    static const GLubyte inten[6] = {0, 40, 250, 0, 120, 180};
    GLuint tex[6];
    int i, j;
    begin_test(argc, argv, 160, 192);
    glClearColor(0.1f, 0.1f, 0.1f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 160, 0, 192, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glGenTextures(6, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, rgb565);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, bgra);
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 2, 2, 0, GL_LUMINANCE, GL_FLOAT, lum);
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 2, 2, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_SHORT, lum_alpha);
    glBindTexture(GL_TEXTURE_2D, tex[4]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, 2, 2, 0, GL_ALPHA, GL_BYTE, alpha);
    glBindTexture(GL_TEXTURE_2D, tex[5]);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 3);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_INTENSITY, 2, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, inten);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
    glEnable(GL_TEXTURE_2D);
    for (j = 0; j < 6; j++) {
        glBindTexture(GL_TEXTURE_2D, tex[j]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        for (i = 0; i < 5; i++) {
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, modes[i]);
            square(2.0f + 32.0f * i, 2.0f + 32.0f * j);
        }
    }
    return end_test();
}
