/* Transparency as course programs do it: an opaque lit sphere is drawn with
 * the depth test on, then, with the depth mask off and
 * glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA), three lit translucent
 * squares (alpha 0.4, 0.5 and 0.6 from the diffuse material), farthest
 * first: one behind the sphere (hidden where the sphere is in front), one
 * through it and one in front. */
#include "../common.h"
#include "../shapes.h"

static void square(float s)
{
    glBegin(GL_QUADS);
    glNormal3f(0, 0, 1);
    glVertex3f(-s, -s, 0);
    glVertex3f(s, -s, 0);
    glVertex3f(s, s, 0);
    glVertex3f(-s, s, 0);
    glEnd();
}

static void material(float r, float g, float b, float a)
{
    float d[4] = {r, g, b, a};
    float spec[4] = {0.5f, 0.5f, 0.5f, a};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, d);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
}

int main(int argc, char **argv)
{
    float pos[4] = {2, 3, 4, 0};
    begin_test(argc, argv, 160, 120);
    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    camera(40, 160.0f / 120.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    material(0.8f, 0.6f, 0.2f, 1.0f);
    draw_sphere(0.8f, 24, 16);

    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glPushMatrix();
    glTranslatef(-0.6f, 0.3f, -1.2f);
    material(0.2f, 0.4f, 1.0f, 0.4f);
    square(0.9f);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.5f, -0.2f, 0.0f);
    glRotatef(30, 0, 1, 0);
    material(0.2f, 1.0f, 0.3f, 0.5f);
    square(0.7f);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.1f, -0.4f, 1.0f);
    material(1.0f, 0.2f, 0.3f, 0.6f);
    square(0.5f);
    glPopMatrix();
    glDepthMask(GL_TRUE);
    return end_test();
}
