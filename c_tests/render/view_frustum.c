/* glFrustum: a symmetric frustum, an off-centre one (as for one eye of a
 * stereo pair or a tiled display) and one with a near plane very close to
 * the eye, over the same cube and floor. */
#include "../common.h"
#include "../shapes.h"

static void scene(void)
{
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, -0.3f, -4);
    glRotatef(35, 1, 1, 0);
    draw_cube(0.8f);
    glLoadIdentity();
    glBegin(GL_QUADS);
    glColor3f(0.4f, 0.4f, 0.4f);
    glVertex3f(-4, -1.5f, -1);
    glVertex3f(4, -1.5f, -1);
    glColor3f(0.1f, 0.1f, 0.1f);
    glVertex3f(4, -1.5f, -12);
    glVertex3f(-4, -1.5f, -12);
    glEnd();
}

int main(int argc, char **argv)
{
    begin_test(argc, argv, 192, 64);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    panel(0, 0, 3, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 20);
    scene();
    panel(1, 0, 3, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.1, 0.7, -0.6, 0.2, 1, 20);
    scene();
    panel(2, 0, 3, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.01, 0.01, -0.01, 0.01, 0.02, 100);
    scene();
    return end_test();
}
