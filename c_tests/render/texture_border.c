/* Borders: GL_CLAMP blends the edge with the border colour under every
 * filter that reads two texels (GL_LINEAR and the linear mipmap filters,
 * magnified and minified), GL_CLAMP_TO_BORDER reads the colour itself,
 * GL_NEAREST under GL_CLAMP never does; and a 1-texel border image (an
 * 8×8 interior in a 10×10 image, border=1), whose border Mesa's drivers
 * drop: it samples as its interior alone. */
#include "../common.h"

static void square(float x, float y, float size, float lo, float hi)
{
    glBegin(GL_QUADS);
    glTexCoord2f(lo, lo);
    glVertex2f(x, y);
    glTexCoord2f(hi, lo);
    glVertex2f(x + size, y);
    glTexCoord2f(hi, hi);
    glVertex2f(x + size, y + size);
    glTexCoord2f(lo, hi);
    glVertex2f(x, y + size);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLfloat border[4] = {0.1f, 0.9f, 0.2f, 1.0f};
    static const GLenum filters[4] = {GL_NEAREST, GL_LINEAR, GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR};
    static GLubyte img[8][8][4], framed[10][10][4];
    GLuint tex[2];
    int x, y, i;
    for (y = 0; y < 8; y++)
        for (x = 0; x < 8; x++) {
            img[y][x][0] = (GLubyte)(40 + 25 * x);
            img[y][x][1] = (GLubyte)(20 + 10 * y);
            img[y][x][2] = (GLubyte)(200 - 20 * x);
            img[y][x][3] = 255;
        }
    for (y = 0; y < 10; y++)
        for (x = 0; x < 10; x++) {
            int edge = x == 0 || y == 0 || x == 9 || y == 9;
            framed[y][x][0] = (GLubyte)(edge ? 255 : 30 * (x - 1));
            framed[y][x][1] = (GLubyte)(edge ? 0 : 30 * (y - 1));
            framed[y][x][2] = (GLubyte)(edge ? 255 : 120);
            framed[y][x][3] = 255;
        }
    begin_test(argc, argv, 200, 110);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 200, 0, 110, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    for (i = 0; i < 4; i++) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filters[i]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, i == 0 ? GL_NEAREST : GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
        square(4 + 40 * i, 56, 36, -0.2f, 1.2f);  /* magnified */
        square(4 + 40 * i, 36, 16, -0.5f, 1.5f);  /* minified */
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
        square(24 + 40 * i, 36, 16, -0.5f, 1.5f);
    }
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 10, 10, 1, GL_RGBA, GL_UNSIGNED_BYTE, framed);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    square(164, 56, 32, 0.0f, 1.0f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    square(164, 4, 32, -0.5f, 1.5f);
    return end_test();
}
