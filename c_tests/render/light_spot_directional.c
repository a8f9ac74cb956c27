/* A spot cone on a directional light (piglit's infinite-spot-light): the
 * direction to the light is the same everywhere, so the spot factor is one
 * constant: full inside the cone, zero outside, pow(cos, exponent) with an
 * exponent. Panels: spot direction opposite the light direction (inside),
 * 20 degrees off with cutoff 30 (inside), 40 degrees off (outside), and 20
 * degrees off with exponent 10. */
#include "../common.h"
#include "../shapes.h"

int main(int argc, char **argv)
{
    GLfloat zero[] = {0, 0, 0, 1}, white[] = {1, 1, 1, 1}, p[] = {0, 0, 1, 0};
    float angles[4] = {0, 20, 40, 20}, exps[4] = {0, 0, 0, 10};
    int i;
    begin_test(argc, argv, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, white);
    camera(30, 1);
    glLightfv(GL_LIGHT0, GL_POSITION, p);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30);
    for (i = 0; i < 4; i++) {
        double a = angles[i] * M_PI / 180;
        GLfloat d[3];
        d[0] = (float)sin(a);
        d[1] = 0;
        d[2] = -(float)cos(a);
        panel(i % 2, 1 - i / 2, 2, 2);
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exps[i]);
        draw_sphere(1, 24, 16);
    }
    return end_test();
}
