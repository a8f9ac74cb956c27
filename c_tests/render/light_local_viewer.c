/* GL_LIGHT_MODEL_LOCAL_VIEWER: with an infinite viewer the half vector uses
 * (0,0,1) everywhere; with a local viewer it uses the direction to the eye,
 * which moves and reshapes highlights on a wide floor and on spheres.
 * Left: infinite viewer, right: local viewer. */
#include "../common.h"
#include "../shapes.h"

static void scene(void)
{
    glPushMatrix();
    glRotatef(-60, 1, 0, 0);
    draw_grid(2, 32);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-0.8f, 0.4f, 0.5f);
    draw_sphere(0.4f, 24, 16);
    glTranslatef(1.6f, 0, 0);
    draw_sphere(0.4f, 24, 16);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    GLfloat grey[] = {0.3f, 0.3f, 0.3f, 1}, white[] = {1, 1, 1, 1}, p[] = {0.3f, 0.866f, -0.4f, 0};
    begin_test(argc, argv, 256, 128);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40);
    camera(45, 1);
    glLightfv(GL_LIGHT0, GL_POSITION, p);
    panel(0, 0, 2, 1);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    scene();
    panel(1, 0, 2, 1);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    scene();
    return end_test();
}
