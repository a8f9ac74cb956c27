/* glDrawPixels with the depth buffer:
 * left: a GL_DEPTH_COMPONENT image (a ramp of float depths, then the same
 *       as unsigned shorts with GL_DEPTH_SCALE/BIAS) written with the depth
 *       test on (GL_ALWAYS), in the raster colour; then a quad at depth
 *       0.5 (z = 0 in an ortho volume) drawn with GL_LESS shows where the
 *       ramp is farther;
 * right: a colour image drawn at the raster position's depth: first a quad
 *       at z = 0, then images at raster z in front of and behind it with
 *       GL_LESS, then one blended over everything, then one shrunk. */
#include "../common.h"

#define W 32
#define H 24

static GLfloat depth[H][W];
static GLushort depth16[H][W];
static GLubyte img[H][W][4];

int main(int argc, char **argv)
{
    int x, y;
    begin_test(argc, argv, 128, 128);
    pixel_projection(128, 128);
    glClearColor(0, 0, 0, 1);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (y = 0; y < H; y++) {
        for (x = 0; x < W; x++) {
            depth[y][x] = (x + y) / (GLfloat)(W + H - 2);
            depth16[y][x] = (GLushort)(65535 - 1200 * x - 700 * y);
            img[y][x][0] = (GLubyte)(8 * x);
            img[y][x][1] = (GLubyte)(255 - 10 * y);
            img[y][x][2] = (GLubyte)(120 + 4 * x);
            img[y][x][3] = (GLubyte)(100 + 5 * y);
        }
    }
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glColor3f(0.2f, 0.6f, 1.0f);
    glRasterPos2f(4.25f, 4);
    glPixelZoom(1.6f, 2);
    glDrawPixels(W, H, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    glColor3f(1.0f, 0.5f, 0.2f);
    glRasterPos2f(4.25f, 60);
    glPixelTransferf(GL_DEPTH_SCALE, 0.8f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.1f);
    glDrawPixels(W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, depth16);
    glPixelTransferf(GL_DEPTH_SCALE, 1);
    glPixelTransferf(GL_DEPTH_BIAS, 0);
    glPixelZoom(1, 1);
    glDepthFunc(GL_LESS);
    glColor3f(0.9f, 0.9f, 0.9f);
    glRectf(0, 0, 60, 120);
    /* Right half: colour images against a quad at depth 0.5. */
    glColor3f(0.3f, 0.8f, 0.3f);
    glRectf(70, 10, 120, 110);
    glRasterPos3f(66, 14, 0.5f); /* nearer (window z 0.25) */
    glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glRasterPos3f(90, 14, -0.5f); /* farther (window z 0.75): hidden on the quad */
    glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glRasterPos3f(76, 48, 0.9f);
    glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glDisable(GL_BLEND);
    glRasterPos3f(80.25f, 80.25f, 0.9f);
    glPixelZoom(0.6f, 0.4f);
    glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, img);
    return end_test();
}
