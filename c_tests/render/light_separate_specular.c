/* GL_LIGHT_MODEL_COLOR_CONTROL: with GL_SEPARATE_SPECULAR_COLOR the specular
 * part is clamped and interpolated on its own and added after shading. A
 * triangle whose first corner faces the light (diffuse (1, 0.9, 0.2) plus
 * specular (0, 0.9, 1): saturates) and whose other corners face away (black):
 * with GL_SINGLE_COLOR (left) the clamped white fades to black; with separate
 * specular (right) the two parts fade separately, so green and blue stay
 * brighter. */
#include "../common.h"
#include "../shapes.h"

static void scene(void)
{
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1);
    glVertex3f(-1.2f, -1, 0);
    glNormal3f(0, 0, -1);
    glVertex3f(1.2f, -1, 0);
    glVertex3f(0, 1.2f, 0);
    glEnd();
}

int main(int argc, char **argv)
{
    GLfloat diffuse[] = {1, 0.9f, 0.2f, 1}, spec[] = {0, 0.9f, 1, 1}, zero[] = {0, 0, 0, 1}, p[] = {0, 0, 1, 0};
    begin_test(argc, argv, 128, 64);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glMaterialfv(GL_FRONT, GL_AMBIENT, zero);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 0);
    camera(30, 1);
    glLightfv(GL_LIGHT0, GL_POSITION, p);
    panel(0, 0, 2, 1);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    scene();
    panel(1, 0, 2, 1);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    scene();
    return end_test();
}
