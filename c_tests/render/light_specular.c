/* The specular term for shininess 0, 1, 5, 20, 50 and 128 (3x2 panels, top
 * left first) on a dim diffuse sphere. Shininess 0 gives a specular factor
 * of 1 wherever the surface faces the light. */
#include "../common.h"
#include "../shapes.h"

int main(int argc, char **argv)
{
    static const float shininess[6] = {0, 1, 5, 20, 50, 128};
    GLfloat dim[] = {0.2f, 0.2f, 0.4f, 1}, spec[] = {1, 1, 1, 1}, p[] = {1, 1, 2, 0};
    int i;
    begin_test(argc, argv, 192, 128);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, dim);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    camera(30, 1);
    glLightfv(GL_LIGHT0, GL_POSITION, p);
    for (i = 0; i < 6; i++) {
        panel(i % 3, 1 - i / 3, 3, 2);
        glMaterialf(GL_FRONT, GL_SHININESS, shininess[i]);
        draw_sphere(1, 32, 24);
    }
    return end_test();
}
