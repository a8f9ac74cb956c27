/* GL_GENERATE_MIPMAP (GL 1.4): a 32×32 checker of 4-texel squares with a
 * diagonal stripe, its levels generated when level 0 is specified and
 * again when glTexSubImage2D changes it; minified squares of 32, 16, 8, 4
 * and 2 pixels under GL_LINEAR_MIPMAP_NEAREST and GL_LINEAR_MIPMAP_LINEAR,
 * and a receding plane. A second texture sets GL_GENERATE_MIPMAP after its
 * image: nothing is generated and it stays incomplete (untextured). */
#include "../common.h"

#ifndef GL_GENERATE_MIPMAP
#define GL_GENERATE_MIPMAP 0x8191
#endif

static void square(float x, float y, float size)
{
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex2f(x, y);
    glTexCoord2f(1, 0);
    glVertex2f(x + size, y);
    glTexCoord2f(1, 1);
    glVertex2f(x + size, y + size);
    glTexCoord2f(0, 1);
    glVertex2f(x, y + size);
    glEnd();
}

int main(int argc, char **argv)
{
    static GLubyte img[32][32][4], patch[8][8][4];
    GLuint tex[2];
    int x, y, row;
    for (y = 0; y < 32; y++)
        for (x = 0; x < 32; x++) {
            int on = ((x >> 2) + (y >> 2)) & 1;
            int stripe = (x - y + 32) % 11 < 2;
            img[y][x][0] = (GLubyte)(stripe ? 250 : on ? 230 : 20);
            img[y][x][1] = (GLubyte)(stripe ? 30 : on ? 200 : 40);
            img[y][x][2] = (GLubyte)(stripe ? 30 : on ? 60 : 160);
            img[y][x][3] = 255;
        }
    for (y = 0; y < 8; y++)
        for (x = 0; x < 8; x++) {
            patch[y][x][0] = 0;
            patch[y][x][1] = (GLubyte)(255 - 20 * x);
            patch[y][x][2] = (GLubyte)(30 * y);
            patch[y][x][3] = 255;
        }
    begin_test(argc, argv, 160, 150);
    glClearColor(0.4f, 0.4f, 0.4f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 160, 0, 150, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    for (row = 0; row < 3; row++) {
        float y0 = 4 + 36 * row;
        if (row == 2)
            glTexSubImage2D(GL_TEXTURE_2D, 0, 12, 4, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, patch);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, row == 0 ? GL_LINEAR_MIPMAP_NEAREST : GL_LINEAR_MIPMAP_LINEAR);
        square(4, y0, 32);
        square(40, y0, 16);
        square(60, y0, 11);
        square(75, y0, 8);
        square(87, y0, 5);
        square(96, y0, 4);
        square(104, y0, 2);
    }
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glColor3f(0.9f, 0.3f, 0.6f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    square(120, 4, 32);
    /* A receding plane through the generated levels. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glViewport(0, 112, 160, 38);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -0.25, 0.25, 1, 30);
    glMatrixMode(GL_MODELVIEW);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex3f(-1.5f, -0.25f, -1);
    glTexCoord2f(3, 0);
    glVertex3f(1.5f, -0.25f, -1);
    glTexCoord2f(3, 30);
    glVertex3f(1.5f, -0.25f, -30);
    glTexCoord2f(0, 30);
    glVertex3f(-1.5f, -0.25f, -30);
    glEnd();
    return end_test();
}
