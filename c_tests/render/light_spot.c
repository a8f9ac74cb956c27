/* Spotlights (piglit's spot-light): a light above a finely divided floor
 * pointing straight at it. Bottom row: cutoff 15, 30, 45 and 90 degrees,
 * exponent 0. Top row: cutoff 60 with exponent 0, 2, 20 and 128. */
#include "../common.h"
#include "../shapes.h"

int main(int argc, char **argv)
{
    static const float cutoff[4] = {15, 30, 45, 90}, exponent[4] = {0, 2, 20, 128};
    GLfloat zero[] = {0, 0, 0, 1}, white[] = {1, 1, 1, 1}, p[] = {0, 0, 1.5f, 1}, down[] = {0, 0, -1};
    int i;
    begin_test(argc, argv, 256, 128);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, white);
    camera(30, 1);
    glLightfv(GL_LIGHT0, GL_POSITION, p);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, down);
    for (i = 0; i < 4; i++) {
        panel(i, 0, 4, 2);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff[i]);
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0);
        draw_grid(1.3f, 32);
        panel(i, 1, 4, 2);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60);
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent[i]);
        draw_grid(1.3f, 32);
    }
    return end_test();
}
