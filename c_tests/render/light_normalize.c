/* Normals under scaling: a sphere drawn with glScalef. Panels (top left
 * first): uniform scale 0.5 with no fix (normals grow by 2: too bright), with
 * GL_RESCALE_NORMAL, with GL_NORMALIZE; non-uniform scale (2, 0.5, 1) with
 * GL_RESCALE_NORMAL (not enough for non-uniform scales) and with
 * GL_NORMALIZE; and unit-scale normals of length 3 given by the program,
 * with GL_NORMALIZE. */
#include "../common.h"
#include "../shapes.h"

static void long_normal_sphere(void)
{
    int i, j;
    for (i = 0; i < 12; i++) {
        float t0 = (float)(M_PI * i / 12 - M_PI / 2), t1 = (float)(M_PI * (i + 1) / 12 - M_PI / 2);
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= 16; j++) {
            float p = (float)(2 * M_PI * j / 16);
            glNormal3f(3 * cosf(t1) * cosf(p), 3 * sinf(t1), 3 * cosf(t1) * sinf(p));
            glVertex3f(cosf(t1) * cosf(p), sinf(t1), cosf(t1) * sinf(p));
            glNormal3f(3 * cosf(t0) * cosf(p), 3 * sinf(t0), 3 * cosf(t0) * sinf(p));
            glVertex3f(cosf(t0) * cosf(p), sinf(t0), cosf(t0) * sinf(p));
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    GLfloat p[] = {1, 1, 2, 0}, white[] = {1, 1, 1, 1};
    begin_test(argc, argv, 192, 128);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    default_material();
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);
    camera(30, 1);
    glLightfv(GL_LIGHT0, GL_POSITION, p);

    panel(0, 1, 3, 2);
    glPushMatrix();
    glScalef(0.5f, 0.5f, 0.5f);
    draw_sphere(2, 24, 16);
    glPopMatrix();

    panel(1, 1, 3, 2);
    glEnable(GL_RESCALE_NORMAL);
    glPushMatrix();
    glScalef(0.5f, 0.5f, 0.5f);
    draw_sphere(2, 24, 16);
    glPopMatrix();
    glDisable(GL_RESCALE_NORMAL);

    panel(2, 1, 3, 2);
    glEnable(GL_NORMALIZE);
    glPushMatrix();
    glScalef(0.5f, 0.5f, 0.5f);
    draw_sphere(2, 24, 16);
    glPopMatrix();
    glDisable(GL_NORMALIZE);

    panel(0, 0, 3, 2);
    glEnable(GL_RESCALE_NORMAL);
    glPushMatrix();
    glScalef(1.4f, 0.5f, 1);
    draw_sphere(0.8f, 24, 16);
    glPopMatrix();
    glDisable(GL_RESCALE_NORMAL);

    panel(1, 0, 3, 2);
    glEnable(GL_NORMALIZE);
    glPushMatrix();
    glScalef(1.4f, 0.5f, 1);
    draw_sphere(0.8f, 24, 16);
    glPopMatrix();

    panel(2, 0, 3, 2);
    long_normal_sphere();
    glDisable(GL_NORMALIZE);
    return end_test();
}
