/* Two-sided lighting (piglit's two-sided-lighting): a half cylinder seen so
 * that both its outside (front faces) and inside (back faces) show. Front
 * material red, back material blue. Left: one-sided (back faces use the front
 * material and the unflipped normal); right: GL_LIGHT_MODEL_TWO_SIDE (back
 * faces use the back material and the negated normal). */
#include "../common.h"
#include "../shapes.h"

static void half_cylinder(void)
{
    int i;
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 16; i++) {
        double a = M_PI * i / 16;
        float x = (float)cos(a), z = (float)sin(a);
        glNormal3f(x, 0, z);
        glVertex3f(x, -1, z);
        glVertex3f(x, 1, z);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    GLfloat red[] = {1, 0.2f, 0.2f, 1}, blue[] = {0.2f, 0.3f, 1, 1}, white[] = {1, 1, 1, 1};
    GLfloat p[] = {0.5f, 1, 2, 0};
    begin_test(argc, argv, 128, 64);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glMaterialfv(GL_BACK, GL_DIFFUSE, blue);
    glMaterialfv(GL_BACK, GL_SPECULAR, white);
    glMaterialf(GL_BACK, GL_SHININESS, 20);
    camera(40, 1);
    glLightfv(GL_LIGHT0, GL_POSITION, p);
    glRotatef(150, 0, 1, 0);
    glRotatef(25, 1, 0, 0);
    panel(0, 0, 2, 1);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    half_cylinder();
    panel(1, 0, 2, 1);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    half_cylinder();
    return end_test();
}
