/* Sized internal formats stored at their precision: a smooth 32-texel
 * ramp of every channel uploaded as GL_RGBA4, GL_R3_G3_B2, GL_RGB5_A1,
 * GL_RGB10_A2 (2 bits of alpha), GL_LUMINANCE4_ALPHA4, GL_RGB5, GL_RGBA2,
 * GL_LUMINANCE4 (kept with 8 bits), GL_RGBA8 and GL_INTENSITY, drawn
 * magnified with GL_NEAREST and GL_LINEAR and blended over a checker, so
 * that colour and alpha quantisation show. */
#include "../common.h"

int main(int argc, char **argv)
{
    static const GLenum formats[10] = {GL_RGBA4, GL_R3_G3_B2, GL_RGB5_A1, GL_RGB10_A2, GL_LUMINANCE4_ALPHA4,
                                       GL_RGB5, GL_RGBA2, GL_LUMINANCE4, GL_RGBA8, GL_INTENSITY};
    static GLubyte ramp[32][4];
    GLuint tex;
    int i, f;
    for (i = 0; i < 32; i++) {
        ramp[i][0] = (GLubyte)(i * 8 + 3);
        ramp[i][1] = (GLubyte)(255 - i * 8);
        ramp[i][2] = (GLubyte)((i * 21) & 255);
        ramp[i][3] = (GLubyte)(i * 8 + 7);
    }
    begin_test(argc, argv, 140, 204);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 140, 0, 204, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    /* A checker behind, to show alpha. */
    for (i = 0; i < 18; i++) {
        glColor3f(i & 1 ? 0.8f : 0.2f, 0.5f, i & 1 ? 0.2f : 0.8f);
        glRectf(8.0f * i, 0, 8.0f * i + 8, 204);
    }
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor3f(1, 1, 1);
    for (f = 0; f < 10; f++) {
        float y = 4 + 20 * f;
        glTexImage2D(GL_TEXTURE_2D, 0, formats[f], 32, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, ramp);
        for (i = 0; i < 2; i++) {
            GLenum filter = i == 0 ? GL_NEAREST : GL_LINEAR;
            float x = 4 + 68 * i;
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
            glBegin(GL_QUADS);
            glTexCoord2f(0, 0.5f);
            glVertex2f(x, y);
            glTexCoord2f(1, 0.5f);
            glVertex2f(x + 64, y);
            glTexCoord2f(1, 0.5f);
            glVertex2f(x + 64, y + 16);
            glTexCoord2f(0, 0.5f);
            glVertex2f(x, y + 16);
            glEnd();
        }
    }
    return end_test();
}
