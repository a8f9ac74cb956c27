/* gluPerspective: a row of cubes going into the distance, seen with a
 * 30-degree and a 90-degree field of view, and with a wide aspect ratio
 * (the image is 2:1 in the bottom panel). */
#include "../common.h"
#include "../shapes.h"

static void cubes(void)
{
    int i;
    for (i = 0; i < 6; i++) {
        glPushMatrix();
        glTranslatef(i % 2 ? 1.2f : -1.2f, -0.5f, -3.0f - 2.5f * i);
        glRotatef(25.0f * i, 0, 1, 0);
        draw_cube(0.5f);
        glPopMatrix();
    }
}

static void view(double fovy, double aspect)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(fovy, aspect, 0.5, 30);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 1.5, 1, 0, -0.5, -8, 0, 1, 0);
}

int main(int argc, char **argv)
{
    begin_test(argc, argv, 128, 128);
    glClearColor(0.2f, 0.2f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glViewport(0, 64, 64, 64);
    view(30, 1);
    cubes();
    glViewport(64, 64, 64, 64);
    view(90, 1);
    cubes();
    glViewport(0, 0, 128, 64);
    view(60, 2);
    cubes();
    return end_test();
}
