/* A light's ambient term only (diffuse and specular of the light set to 0,
 * scene ambient 0): directional light (flat colour), and a positional light
 * whose ambient is scaled by attenuation, and by a spot cone. */
#include "../common.h"
#include "../shapes.h"

int main(int argc, char **argv)
{
    GLfloat zero[] = {0, 0, 0, 1}, amb[] = {0.8f, 0.6f, 0.3f, 1}, mat[] = {1, 1, 1, 1};
    GLfloat dir[] = {0, 0, 1, 0}, pos[] = {0, 0, 2, 1}, down[] = {0, 0, -1};
    begin_test(argc, argv, 192, 64);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, zero);
    glLightfv(GL_LIGHT0, GL_SPECULAR, zero);
    glMaterialfv(GL_FRONT, GL_AMBIENT, mat);
    camera(30, 1);
    panel(0, 0, 3, 1);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    draw_sphere(1, 16, 12);
    panel(1, 0, 3, 1);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.5f);
    draw_grid(1.3f, 16);
    panel(2, 0, 3, 1);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 25);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, down);
    draw_grid(1.3f, 16);
    return end_test();
}
