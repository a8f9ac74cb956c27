/* GL_TRIANGLES of several shapes, both windings, smooth per-vertex colours;
 * an incomplete last triangle is ignored. */
#include "../common.h"

static void tri(float x0, float y0, float x1, float y1, float x2, float y2)
{
    glColor3f(1, 0, 0);
    glVertex2f(x0, y0);
    glColor3f(0, 1, 0);
    glVertex2f(x1, y1);
    glColor3f(0, 0, 1);
    glVertex2f(x2, y2);
}

int main(int argc, char **argv)
{
    begin_test(argc, argv, 128, 128);
    pixel_projection(128, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    tri(4, 4, 60, 8, 20, 60);          /* CCW */
    tri(70, 4, 80, 60, 124, 10);       /* CW */
    tri(4, 70, 60.3f, 71.7f, 5, 124);  /* thin-ish, right angle */
    tri(64, 124, 100, 66.25f, 124, 124); /* flat top */
    glVertex2f(0, 0);                  /* incomplete: dropped */
    glVertex2f(128, 0);
    glEnd();
    glBegin(GL_TRIANGLES);
    tri(66, 90, 98, 64.5f, 90, 98); /* overlaps the flat-top one */
    tri(30.5f, 30.5f, 50.5f, 40.5f, 35.5f, 55.5f);
    glEnd();
    return end_test();
}
