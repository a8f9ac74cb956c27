/* Textures from the framebuffer: a rendered 32×32 frame (smooth-shaded
 * triangles on a cleared background) becomes a texture with
 * glCopyTexImage2D (GL_RGBA and GL_LUMINANCE, luminance taken from red),
 * part of it is replaced from another region by glCopyTexSubImage2D, a row
 * becomes a 1D texture with glCopyTexImage1D / glCopyTexSubImage1D; the
 * frame is then cleared and the textures drawn, rotated and magnified.
 * The copies read the buffer glReadBuffer names (GL_FRONT). */
#include "../common.h"

static void quad(float cx, float cy, float size, float angle)
{
    int k;
    static const float c[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    float ca = (float)cos(angle), sa = (float)sin(angle);
    glBegin(GL_QUADS);
    for (k = 0; k < 4; k++) {
        float x = c[k][0] * size, y = c[k][1] * size;
        glTexCoord2f((c[k][0] + 1) / 2, (c[k][1] + 1) / 2);
        glVertex2f(cx + ca * x - sa * y, cy + sa * x + ca * y);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    GLuint tex[3];
    begin_test(argc, argv, 160, 110);
    glReadBuffer(GL_FRONT);
    glClearColor(0.1f, 0.2f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 160, 0, 110, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    /* The frame to copy, in the lower left 32×32 pixels. */
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(2, 2);
    glColor3f(0, 1, 0);
    glVertex2f(30, 6);
    glColor3f(1, 1, 1);
    glVertex2f(12, 30);
    glColor3f(1, 1, 0);
    glVertex2f(40, 2);
    glColor3f(1, 0, 1);
    glVertex2f(60, 20);
    glColor3f(0, 1, 1);
    glVertex2f(44, 30);
    glEnd();
    glGenTextures(3, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 32, 32, 0);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 16, 0, 40, 4, 16, 16);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 0, 0, 32, 32, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_1D, tex[2]);
    glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 0, 10, 64, 0);
    glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 40, 4, 20, 16);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

    glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    quad(30, 60, 24, 0.3f);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    quad(90, 60, 24, -0.2f);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_1D);
    glBegin(GL_QUADS);
    glTexCoord1f(0);
    glVertex2f(4, 4);
    glTexCoord1f(1);
    glVertex2f(156, 4);
    glTexCoord1f(1);
    glVertex2f(156, 24);
    glTexCoord1f(0);
    glVertex2f(4, 24);
    glEnd();
    return end_test();
}
