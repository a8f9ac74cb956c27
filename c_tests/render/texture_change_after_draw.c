/* Drawing uses the texture as it is when the primitive is drawn: three
 * squares textured with GL_NEAREST and GL_REPLACE from one 2×2 texture,
 * which changes after each square — glTexSubImage2D replaces one texel
 * after the first, glTexImage2D gives a new image (and glTexParameteri
 * GL_LINEAR) after the second, and the texture is deleted after the third,
 * before glFinish. Each square must show the texture of its own time,
 * however long the implementation holds drawn triangles back. */
#include "../common.h"

int main(int argc, char **argv)
{
    static const GLubyte first[2 * 2 * 4] = {
        255, 0, 0, 255, 0, 255, 0, 255,
        0, 0, 255, 255, 255, 255, 255, 255,
    };
    static const GLubyte texel[4] = {255, 255, 0, 255};
    static const GLubyte second[2 * 2 * 4] = {
        0, 255, 255, 255, 255, 0, 255, 255,
        40, 40, 40, 255, 200, 120, 30, 255,
    };
    GLuint tex;
    int i;
    begin_test(argc, argv, 192, 64);
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, first);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 192, 0, 64, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    for (i = 0; i < 3; i++) {
        float x = 64.0f * i;
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0);
        glVertex2f(x, 0);
        glTexCoord2f(1, 0);
        glVertex2f(x + 64, 0);
        glTexCoord2f(1, 1);
        glVertex2f(x + 64, 64);
        glTexCoord2f(0, 1);
        glVertex2f(x, 64);
        glEnd();
        if (i == 0) {
            glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texel);
        } else if (i == 1) {
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, second);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        } else {
            glDeleteTextures(1, &tex);
        }
    }
    return end_test();
}
