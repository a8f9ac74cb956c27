/* Diffuse term only: directional white light from the upper right, a red
 * positional light close to the sphere, a light behind the sphere (its lit
 * side faces away), and a coloured light on a coloured material. */
#include "../common.h"
#include "../shapes.h"

int main(int argc, char **argv)
{
    GLfloat zero[] = {0, 0, 0, 1}, white[] = {1, 1, 1, 1}, red[] = {1, 0.2f, 0.2f, 1};
    GLfloat cyan[] = {0.2f, 0.9f, 0.9f, 1}, yellow[] = {1, 1, 0, 1};
    GLfloat p0[] = {1, 1, 1, 0}, p1[] = {1.2f, 0, 1.5f, 1}, p2[] = {0.3f, 0.5f, -1, 0};
    begin_test(argc, argv, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glMaterialfv(GL_FRONT, GL_AMBIENT, zero);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, white);
    camera(30, 1);
    panel(0, 1, 2, 2);
    glLightfv(GL_LIGHT0, GL_POSITION, p0);
    draw_sphere(1, 24, 16);
    panel(1, 1, 2, 2);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, red);
    glLightfv(GL_LIGHT0, GL_POSITION, p1);
    draw_sphere(1, 24, 16);
    panel(0, 0, 2, 2);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_POSITION, p2);
    draw_sphere(1, 24, 16);
    panel(1, 0, 2, 2);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, yellow);
    glLightfv(GL_LIGHT0, GL_POSITION, p0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, cyan);
    draw_sphere(1, 24, 16);
    return end_test();
}
