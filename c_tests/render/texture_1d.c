/* One-dimensional textures: an 8-texel stripe pattern (glTexImage1D, one
 * texel of it replaced by glTexSubImage1D) on quads with s from -0.5 to
 * 1.5: GL_NEAREST and GL_LINEAR under GL_REPEAT, GL_LINEAR under GL_CLAMP
 * with a border colour and under GL_MIRRORED_REPEAT; the t coordinate
 * varies and must not matter. A 1D texture enabled together with a 2D one
 * yields to it; the last row mipmaps a 64-texel ramp built by
 * gluBuild1DMipmaps on a receding strip. GL_MODULATE over a grey colour. */
#include "../common.h"

#ifndef GL_MIRRORED_REPEAT
#define GL_MIRRORED_REPEAT 0x8370
#endif

static void strip(float y, float s0, float s1)
{
    glBegin(GL_QUADS);
    glTexCoord2f(s0, -3.0f);
    glVertex2f(4, y);
    glTexCoord2f(s1, 5.0f);
    glVertex2f(164, y);
    glTexCoord2f(s1, 0.0f);
    glVertex2f(164, y + 20);
    glTexCoord2f(s0, 9.0f);
    glVertex2f(4, y + 20);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLfloat border[4] = {1.0f, 1.0f, 0.0f, 1.0f};
    GLubyte stripes[8][4], texel[4] = {255, 255, 255, 255}, ramp[64][3], white[4] = {255, 255, 255, 255};
    GLuint tex[3];
    int i;
    for (i = 0; i < 8; i++) {
        stripes[i][0] = (GLubyte)(i & 1 ? 255 : 30);
        stripes[i][1] = (GLubyte)(i * 32);
        stripes[i][2] = (GLubyte)(i & 2 ? 200 : 60);
        stripes[i][3] = 255;
    }
    for (i = 0; i < 64; i++) {
        ramp[i][0] = (GLubyte)(i * 4);
        ramp[i][1] = (GLubyte)(i & 4 ? 255 : 0);
        ramp[i][2] = (GLubyte)(255 - i * 4);
    }
    begin_test(argc, argv, 168, 150);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 168, 0, 150, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glGenTextures(3, tex);
    glBindTexture(GL_TEXTURE_1D, tex[0]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, stripes);
    glTexSubImage1D(GL_TEXTURE_1D, 0, 5, 1, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    glTexParameterfv(GL_TEXTURE_1D, GL_TEXTURE_BORDER_COLOR, border);
    glEnable(GL_TEXTURE_1D);
    glColor3f(0.8f, 0.8f, 0.8f);

    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    strip(4, -0.5f, 1.5f);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    strip(28, -0.5f, 1.5f);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP);
    strip(52, -0.5f, 1.5f);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT);
    strip(76, -0.5f, 1.5f);

    /* A 2D texture enabled too takes precedence. */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glColor3f(0.9f, 0.5f, 0.2f);
    strip(100, 0.0f, 1.0f);
    glDisable(GL_TEXTURE_2D);

    /* Mipmapped, minified along a receding strip. */
    glBindTexture(GL_TEXTURE_1D, tex[2]);
    gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGB, 64, GL_RGB, GL_UNSIGNED_BYTE, ramp);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glColor3f(1, 1, 1);
    glBegin(GL_QUADS);
    glTexCoord1f(0.0f);
    glVertex2f(4, 124);
    glTexCoord1f(1.0f);
    glVertex2f(20, 124);
    glTexCoord1f(1.0f);
    glVertex2f(20, 146);
    glTexCoord1f(0.0f);
    glVertex2f(4, 146);
    glTexCoord1f(0.0f);
    glVertex2f(24, 124);
    glTexCoord1f(4.0f);
    glVertex2f(156, 124);
    glTexCoord1f(4.0f);
    glVertex2f(156, 146);
    glTexCoord1f(0.0f);
    glVertex2f(24, 146);
    glEnd();
    return end_test();
}
