/* glPushAttrib/glPopAttrib around state changes, as course code uses them
 * (OpenGL 1.5 §6.1.14): each panel changes state between a push and a pop,
 * and what it draws after the pop shows which state came back.
 *
 * The base state: one white light from the upper left, a red material,
 * depth test, filled and smoothly shaded polygons, a dark clear colour.
 *   bottom left:  a red sphere in front of a grey wall (the wall's material
 *                 is set inside GL_LIGHTING_BIT, in both bottom panels).
 *   bottom right: inside GL_LIGHTING_BIT | GL_POLYGON_BIT |
 *                 GL_DEPTH_BUFFER_BIT a blue shiny, flat-shaded wireframe
 *                 sphere lit from the right, behind the wall but drawn over
 *                 it with the depth test off; after the pop a red filled
 *                 sphere that pokes through the wall.
 *   top left:     a display list that pushes GL_LIGHTING_BIT for a green
 *                 sphere, called under GL_POLYGON_BIT with lines, then with
 *                 fill; then a red sphere (the material is back).
 *   top right:    unlit rectangles in nested GL_ENABLE_BIT and
 *                 GL_CURRENT_BIT pushes, one in a smaller viewport
 *                 (GL_VIEWPORT_BIT), the projection changed under
 *                 GL_TRANSFORM_BIT; then a lit red sphere in the whole
 *                 panel, moved by the modelview matrix.
 */
#include "../common.h"
#include "../shapes.h"

/* A grey wall behind the middle of the panel (the material set and put back
 * with GL_LIGHTING_BIT). */
static void wall(GLfloat *grey)
{
    glPushAttrib(GL_LIGHTING_BIT);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, grey);
    glPushMatrix();
    glTranslatef(0.3f, -0.2f, -0.4f);
    draw_grid(0.45f, 6);
    glPopMatrix();
    glPopAttrib();
}

static void sphere_at(float x, float y, float z, float r)
{
    glPushMatrix();
    glTranslatef(x, y, z);
    draw_sphere(r, 16, 12);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    GLfloat red[] = {0.8f, 0.1f, 0.1f, 1}, grey[] = {0.5f, 0.5f, 0.5f, 1};
    GLfloat blue[] = {0.1f, 0.2f, 0.9f, 1}, green[] = {0.1f, 0.8f, 0.2f, 1};
    GLfloat white[] = {1, 1, 1, 1}, none[] = {0, 0, 0, 1};
    GLfloat upper_left[] = {-1, 1, 1, 0}, right[] = {1, 0, 0.3f, 0};
    GLuint list;

    begin_test(argc, argv, 128, 128);
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    camera(30, 1);
    glLightfv(GL_LIGHT0, GL_POSITION, upper_left);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, red);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, none);

    /* bottom left */
    panel(0, 0, 2, 2);
    sphere_at(-0.1f, 0.1f, 0.2f, 0.5f);
    wall(grey);

    /* bottom right */
    panel(1, 0, 2, 2);
    wall(grey);
    glPushAttrib(GL_LIGHTING_BIT | GL_POLYGON_BIT | GL_DEPTH_BUFFER_BIT);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, blue);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30);
    glPushMatrix();
    glRotatef(40, 0, 1, 0); /* the light is placed under another modelview */
    glLightfv(GL_LIGHT0, GL_POSITION, right);
    glPopMatrix();
    glShadeModel(GL_FLAT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glDisable(GL_DEPTH_TEST);
    sphere_at(0.0f, 0.1f, -0.8f, 0.4f); /* behind the wall, drawn over it */
    glPopAttrib();
    sphere_at(0.35f, -0.35f, -0.7f, 0.35f);

    /* top left */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPushAttrib(GL_LIGHTING_BIT);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, green);
    draw_sphere(0.3f, 12, 8);
    glPopAttrib();
    glEndList();
    panel(0, 1, 2, 2);
    glPushAttrib(GL_POLYGON_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glPushMatrix();
    glTranslatef(-0.4f, -0.3f, 0);
    glCallList(list);
    glPopMatrix();
    glPopAttrib();
    glPushMatrix();
    glTranslatef(0.4f, -0.3f, 0);
    glCallList(list);
    glPopMatrix();
    sphere_at(0, 0.4f, 0, 0.3f);
    glDeleteLists(list, 1);

    /* top right */
    panel(1, 1, 2, 2);
    glColor3f(0.2f, 0.8f, 0.8f);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glPushAttrib(GL_CURRENT_BIT | GL_VIEWPORT_BIT | GL_TRANSFORM_BIT);
    glViewport(64 + 8, 64 + 40, 20, 20);
    glPushMatrix();
    glLoadIdentity();
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glColor3f(0.9f, 0.9f, 0.2f);
    glRectf(-1, -1, 1, 1); /* fills the small viewport */
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopAttrib();
    /* the modelview matrix mode again, the cyan colour, the whole panel */
    glTranslatef(0.2f, 0, 0);
    glRectf(0.1f, 0.3f, 0.6f, 0.6f);
    glPopAttrib();
    sphere_at(0, -0.3f, 0, 0.35f);

    return end_test();
}
