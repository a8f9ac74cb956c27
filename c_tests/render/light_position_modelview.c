/* A light's position and spot direction are transformed by the modelview
 * matrix current when glLight is called, not when drawing. Panels: position
 * given in eye space (identity modelview), after the camera's gluLookAt
 * (fixed in the world: moves when the camera moves), after an extra
 * rotation, and a spotlight whose direction was given under a rotation. */
#include "../common.h"
#include "../shapes.h"

int main(int argc, char **argv)
{
    GLfloat p[] = {0, 0, 3, 1}, dir[] = {0, 0, -1}, white[] = {1, 1, 1, 1};
    begin_test(argc, argv, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    default_material();
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 20);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(30, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW);

    /* 1: in eye space, at the viewer. */
    panel(0, 1, 2, 2);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, p);
    gluLookAt(3, 2, 4, 0, 0, 0, 0, 1, 0);
    draw_sphere(1, 24, 16);

    /* 2: in world space, set after the camera: lit from world +z. */
    panel(1, 1, 2, 2);
    glLoadIdentity();
    gluLookAt(3, 2, 4, 0, 0, 0, 0, 1, 0);
    glLightfv(GL_LIGHT0, GL_POSITION, p);
    draw_sphere(1, 24, 16);

    /* 3: the light rotated 90 degrees about y before being set. */
    panel(0, 0, 2, 2);
    glLoadIdentity();
    gluLookAt(3, 2, 4, 0, 0, 0, 0, 1, 0);
    glPushMatrix();
    glRotatef(90, 0, 1, 0);
    glLightfv(GL_LIGHT0, GL_POSITION, p);
    glPopMatrix();
    draw_sphere(1, 24, 16);

    /* 4: a spotlight at the viewer whose direction, given under a rotation
     * of 8 degrees, points to the side of the sphere. */
    panel(1, 0, 2, 2);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, p);
    glPushMatrix();
    glRotatef(8, 0, 1, 0);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
    glPopMatrix();
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 12);
    glTranslatef(0, 0, -3);
    draw_sphere(1, 32, 24);
    return end_test();
}
