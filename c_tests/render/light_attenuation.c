/* Distance attenuation 1/(k0 + k1 d + k2 d^2) of a positional light close
 * above a finely divided floor: constant 1 (none), constant 2, linear 1,
 * quadratic 1, and all three (2x2 panels... plus a specular highlight that
 * is attenuated as well). */
#include "../common.h"
#include "../shapes.h"

int main(int argc, char **argv)
{
    static const float k[4][3] = {{2, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.5f, 0.3f, 0.4f}};
    GLfloat zero[] = {0, 0, 0, 1}, white[] = {1, 1, 1, 1}, p[] = {0.3f, 0.2f, 0.6f, 1};
    int i;
    begin_test(argc, argv, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, white);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);
    camera(30, 1);
    glLightfv(GL_LIGHT0, GL_POSITION, p);
    for (i = 0; i < 4; i++) {
        panel(i % 2, 1 - i / 2, 2, 2);
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, k[i][0]);
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, k[i][1]);
        glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, k[i][2]);
        draw_grid(1.3f, 24);
    }
    return end_test();
}
