/* glDrawPixels fragments are textured like any other (§3.6.4): they take
 * the raster position's texture coordinates. Panels (left to right, bottom
 * to top): plain; GL_COLOR_SUM on, with a secondary colour (pixel
 * fragments carry none, so nothing is added); a 2D texture with
 * GL_REPLACE, and with GL_BLEND; the texture with GL_MODULATE, with GL_ADD,
 * with GL_MODULATE and the colour sum; and a GL_LUMINANCE image (alpha 1)
 * with GL_DECAL. The image is a 24x24 colour ramp with alpha. (Fog is left
 * out: Mesa does not fog pixel rectangles, docs/pixels.md.) */
#include "../common.h"
#include <GL/glext.h>

#define N 24

typedef void (*secondary_color3f)(GLfloat, GLfloat, GLfloat);

static GLubyte img[N][N][4];
static GLubyte lum[N][N];
static GLubyte tex[4][4][4];

static void at(int col, int row)
{
    glRasterPos3f(4.0f + 30.0f * col, 4.0f + 30.0f * row, -2.0f);
}

int main(int argc, char **argv)
{
    secondary_color3f sc = (secondary_color3f)OSMesaGetProcAddress("glSecondaryColor3fEXT");
    static const GLfloat env_color[4] = {0.2f, 0.3f, 0.9f, 0.5f};
    int x, y;
    begin_test(argc, argv, 128, 64);
    for (y = 0; y < N; y++)
        for (x = 0; x < N; x++) {
            img[y][x][0] = (GLubyte)(x * 10);
            img[y][x][1] = (GLubyte)(y * 10);
            img[y][x][2] = (GLubyte)(240 - x * 5);
            img[y][x][3] = (GLubyte)(128 + y * 5);
            lum[y][x] = (GLubyte)((x + y) * 5);
        }
    for (y = 0; y < 4; y++)
        for (x = 0; x < 4; x++) {
            tex[y][x][0] = (GLubyte)(60 * x + 50);
            tex[y][x][1] = (GLubyte)(60 * y + 50);
            tex[y][x][2] = (GLubyte)((x ^ y) & 1 ? 255 : 40);
            tex[y][x][3] = (GLubyte)(200 - 30 * x);
        }
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 128, 0, 64, 0, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

    glColor4f(0.8f, 0.6f, 0.4f, 0.9f);
    at(0, 0);
    glDrawPixels(N, N, GL_RGBA, GL_UNSIGNED_BYTE, img);

    glEnable(GL_COLOR_SUM);
    sc(0.3f, 0.0f, 0.5f);
    at(1, 0);
    glDrawPixels(N, N, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glDisable(GL_COLOR_SUM);
    sc(0.0f, 0.0f, 0.0f);

    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glTexCoord2f(0.4f, 0.6f);
    at(2, 0);
    glDrawPixels(N, N, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
    glTexCoord2f(0.9f, 0.1f);
    at(3, 0);
    glDrawPixels(N, N, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glDisable(GL_TEXTURE_2D);

    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexCoord2f(0.6f, 0.3f);
    at(0, 1);
    glDrawPixels(N, N, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glTexCoord2f(0.1f, 0.9f);
    at(1, 1);
    glDrawPixels(N, N, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glEnable(GL_COLOR_SUM);
    sc(0.0f, 0.4f, 0.0f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexCoord2f(0.35f, 0.65f);
    at(2, 1);
    glDrawPixels(N, N, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glDisable(GL_COLOR_SUM);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glTexCoord2f(0.9f, 0.6f);
    at(3, 1);
    glDrawPixels(N, N, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
    glDisable(GL_TEXTURE_2D);
    return end_test();
}
