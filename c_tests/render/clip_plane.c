/* User clip planes (GL 1.5 §2.12), the lecture's cutaway: a lit sphere cut
 * by two planes, with two-sided lighting so the inside shows through the
 * cut in the back material. The planes are given under modelviews that
 * differ from the one the sphere is drawn with (one under an extra
 * rotation), so only their eye-space equations put the cuts where they are.
 * Below, smooth lines crossing a third plane are cut where they cross it
 * (the colour interpolated to the cut), and a row of wide points is kept or
 * dropped whole by it. */
#include "../common.h"

static void sphere(float r, int slices, int stacks)
{
    int i, j;
    for (i = 0; i < stacks; i++) {
        double t0 = M_PI * i / stacks - M_PI / 2, t1 = M_PI * (i + 1) / stacks - M_PI / 2;
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            double p = 2 * M_PI * j / slices;
            float x0 = (float)(cos(t0) * cos(p)), y0 = (float)(cos(t0) * sin(p)), z0 = (float)sin(t0);
            float x1 = (float)(cos(t1) * cos(p)), y1 = (float)(cos(t1) * sin(p)), z1 = (float)sin(t1);
            glNormal3f(x1, y1, z1);
            glVertex3f(r * x1, r * y1, r * z1);
            glNormal3f(x0, y0, z0);
            glVertex3f(r * x0, r * y0, r * z0);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const GLdouble cut_x[4] = {1.0, 0.0, 0.0, 0.4};
    static const GLdouble cut_y[4] = {0.0, -1.0, 0.0, 0.55};
    static const GLdouble cut_lines[4] = {1.0, 0.0, 0.0, 0.0};
    static const GLfloat pos[4] = {2, 3, 4, 0};
    static const GLfloat front[4] = {0.9f, 0.5f, 0.2f, 1};
    static const GLfloat back[4] = {0.2f, 0.6f, 0.9f, 1};
    int i;
    begin_test(argc, argv, 240, 240);
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    /* Top: the sphere. */
    glViewport(0, 70, 240, 170);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.425, 0.425, 2, 8);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -5);
    glRotatef(35, 1, 1, 0);
    glPushMatrix();
    glRotatef(40, 0, 0, 1); /* the first cut turned about the view axis */
    glClipPlane(GL_CLIP_PLANE0, cut_x);
    glPopMatrix();
    glClipPlane(GL_CLIP_PLANE3, cut_y);
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_CLIP_PLANE3);

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
    glRotatef(-60, 0, 1, 0); /* the sphere's own turn: the planes stay */
    sphere(1.0f, 24, 16);
    glDisable(GL_LIGHTING);
    glDisable(GL_CLIP_PLANE0);
    glDisable(GL_CLIP_PLANE3);

    /* Bottom: lines and points against x >= 0 set under a tilt. */
    glViewport(0, 0, 240, 70);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.6, 1.6, -0.47, 0.47, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(20, 0, 0, 1);
    glClipPlane(GL_CLIP_PLANE5, cut_lines);
    glLoadIdentity();
    glEnable(GL_CLIP_PLANE5);
    glBegin(GL_LINES);
    for (i = 0; i < 6; i++) {
        float y = -0.4f + 0.16f * i;
        glColor3f(1, 0, 0);
        glVertex2f(-1.5f, y);
        glColor3f(0, 1, 0.5f);
        glVertex2f(1.5f, y + 0.05f);
    }
    glEnd();
    glPointSize(5);
    glBegin(GL_POINTS);
    glColor3f(1, 1, 0);
    for (i = 0; i < 9; i++)
        glVertex2f(-1.4f + 0.35f * i, 0.43f);
    glEnd();
    glDisable(GL_CLIP_PLANE5);
    return end_test();
}
