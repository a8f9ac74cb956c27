/* glCopyPixels: a drawn pattern (smooth triangle, quads) copied
 * - to a disjoint place, unzoomed;
 * - onto itself shifted by a few pixels both ways (overlapping source and
 *   destination: the source is read before it is overwritten);
 * - zoomed (2, -1) and (-0.5, 1.5);
 * - through GL_RED_SCALE / GL_BLUE_BIAS;
 * - from a rectangle partly outside the window (those pixels are not drawn);
 * - GL_DEPTH: a depth pattern copied, then revealed by a quad drawn with
 *   GL_LESS;
 * - with the raster position invalid: nothing. */
#include "../common.h"

int main(int argc, char **argv)
{
    begin_test(argc, argv, 160, 128);
    pixel_projection(160, 128);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(2, 2);
    glColor3f(0, 1, 0);
    glVertex2f(30, 4);
    glColor3f(0, 0, 1);
    glVertex2f(12, 30);
    glEnd();
    glColor3f(1, 1, 0);
    glRectf(20, 20, 28, 28);
    glColor3f(0, 1, 1);
    glRectf(4, 22, 10, 30);
    /* Disjoint copy. */
    glRasterPos2i(40, 2);
    glCopyPixels(0, 0, 32, 32, GL_COLOR);
    /* Overlapping: shifted up-right by 5, 3, then down-left of that. */
    glRasterPos2i(45, 5);
    glCopyPixels(40, 2, 32, 32, GL_COLOR);
    glRasterPos2i(80, 0);
    glCopyPixels(84, 3, 32, 32, GL_COLOR);
    /* Zoomed. */
    glPixelZoom(2, -1);
    glRasterPos2i(2, 100);
    glCopyPixels(0, 0, 32, 32, GL_COLOR);
    glPixelZoom(-0.4f, 1.6f);
    glRasterPos2f(100.25f, 40.25f);
    glCopyPixels(0, 0, 32, 32, GL_COLOR);
    glPixelZoom(1, 1);
    /* Through pixel transfer. */
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_BLUE_BIAS, 0.3f);
    glRasterPos2i(68, 100);
    glCopyPixels(0, 0, 32, 26, GL_COLOR);
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferf(GL_BLUE_BIAS, 0);
    /* A source partly outside the window. */
    glRasterPos2i(110, 76);
    glCopyPixels(-10, -6, 30, 30, GL_COLOR);
    /* Depth: a tilted quad's depths copied, then a flat quad in front of
     * part of them. */
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_QUADS);
    glColor3f(0.5f, 0.5f, 0.5f);
    glVertex3f(120, 2, -1);
    glVertex3f(150, 2, -1);
    glVertex3f(150, 30, 1);
    glVertex3f(120, 30, 1);
    glEnd();
    glRasterPos2i(120, 40);
    glCopyPixels(120, 2, 30, 28, GL_DEPTH);
    glColor3f(1, 0.4f, 0.8f);
    glRectf(118, 38, 156, 72);
    glDisable(GL_DEPTH_TEST);
    /* Invalid raster position. */
    glRasterPos2f(-5, -5);
    glCopyPixels(0, 0, 32, 32, GL_COLOR);
    return end_test();
}
