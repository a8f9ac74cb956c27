/* Facing comes from the winding in window space, after all transforms: a
 * mirroring glScalef(-1, 1, 1), a negative-height glOrtho, and a triangle
 * strip (whose every other triangle is stored reversed) under GL_CULL_FACE
 * with GL_BACK culled. */
#include "../common.h"

static void shapes(void)
{
    int i;
    glColor3f(1, 0, 0);
    glBegin(GL_TRIANGLES); /* counter-clockwise in object space */
    glVertex2f(0.1f, 0.1f);
    glVertex2f(0.9f, 0.1f);
    glVertex2f(0.5f, 0.9f);
    glEnd();
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 8; i++) {
        glColor3f(0, (float)i / 7, 1);
        glVertex2f(-0.9f + 0.25f * i, (i % 2) ? -0.1f : -0.9f);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    begin_test(argc, argv, 192, 64);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    panel(0, 0, 3, 1);
    shapes();
    panel(1, 0, 3, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glScalef(-1, 1, 1); /* mirrored: everything turns back-facing */
    shapes();
    glLoadIdentity();
    panel(2, 0, 3, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, 1, -1, -1, 1); /* y flipped: back-facing too */
    glMatrixMode(GL_MODELVIEW);
    glScalef(-1, 1, 1); /* and mirrored back: front-facing again */
    shapes();
    return end_test();
}
