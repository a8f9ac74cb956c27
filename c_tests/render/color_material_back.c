/* glColorMaterial(GL_BACK, GL_DIFFUSE) with two-sided lighting: a front-
 * facing quad (left) keeps its grey material; a back-facing quad (right) is
 * lit with the back material and the negated normal, which faces away from
 * the light, so only ambient remains: 0.5 scene ambient x 0.3 = 0.15 grey in
 * every channel (the tracked diffuse colour does not show). A second pair
 * faces the light from behind, so the tracked back diffuse colour shows. */
#include "../common.h"
#include "../shapes.h"

int main(int argc, char **argv)
{
    GLfloat grey[] = {0.3f, 0.3f, 0.3f, 1}, black[] = {0, 0, 0, 1}, p[] = {1, 1, 2, 0}, amb[] = {0.5f, 0.5f, 0.5f, 1};
    GLfloat behind[] = {0.5f, 0, -1, 0};
    int i;
    begin_test(argc, argv, 128, 64);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    camera(30, 1);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, grey);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, grey);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glColorMaterial(GL_BACK, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    for (i = 0; i < 2; i++) {
        panel(i, 0, 2, 1);
        glLightfv(GL_LIGHT0, GL_POSITION, i ? behind : p);
        glPushMatrix();
        glRotatef(60, 0, 1, 0);
        glBegin(GL_QUADS);
        glNormal3f(0, 0, 1);
        glColor3f(1, 0, 0);
        glVertex3f(-1, -1, 0);
        glVertex3f(0, -1, 0);
        glColor3f(0, 1, 0);
        glVertex3f(0, 1, 0);
        glVertex3f(-1, 1, 0);
        glEnd();
        glBegin(GL_QUADS); /* clockwise: back-facing */
        glColor3f(0, 0, 1);
        glVertex3f(0, -1, 0);
        glVertex3f(0, 1, 0);
        glColor3f(1, 1, 0);
        glVertex3f(1, 1, 0);
        glVertex3f(1, -1, 0);
        glEnd();
        glPopMatrix();
    }
    glDisable(GL_COLOR_MATERIAL);
    return end_test();
}
