/* Polygon offset (GL 1.5 §3.5.5) for hidden-line drawing, as the lecture
 * does it. Left: a sphere drawn twice — filled in the background colour with
 * GL_POLYGON_OFFSET_FILL pushing the fill back, then as a wire frame with
 * glPolygonMode(GL_LINE) over it, so only the edges of the front half
 * remain. Right: a wavy height field the other way round — filled and lit
 * without offset, then its edges with GL_POLYGON_OFFSET_LINE and a negative
 * offset pulling them forward, and its vertices with
 * GL_POLYGON_OFFSET_POINT in point mode. */
#include "../common.h"

static void sphere(float r, int slices, int stacks)
{
    int i, j;
    for (i = 0; i < stacks; i++) {
        double t0 = M_PI * i / stacks - M_PI / 2, t1 = M_PI * (i + 1) / stacks - M_PI / 2;
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            double p = 2 * M_PI * j / slices;
            glVertex3f(r * (float)(cos(t1) * cos(p)), r * (float)(cos(t1) * sin(p)), r * (float)sin(t1));
            glVertex3f(r * (float)(cos(t0) * cos(p)), r * (float)(cos(t0) * sin(p)), r * (float)sin(t0));
        }
        glEnd();
    }
}

static float height(float x, float y)
{
    return 0.25f * (float)(sin(3 * x) * cos(2 * y));
}

static void field(int n, int coloured)
{
    int i, j;
    for (i = 0; i < n; i++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= n; j++) {
            float x0 = -1 + 2.0f * i / n, x1 = -1 + 2.0f * (i + 1) / n, y = -1 + 2.0f * j / n;
            if (coloured)
                glColor3f(0.3f, 0.4f + 0.3f * y, 0.6f);
            glVertex3f(x1, y, height(x1, y));
            glVertex3f(x0, y, height(x0, y));
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    begin_test(argc, argv, 256, 128);
    glClearColor(0.05f, 0.05f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40, 1, 2, 8);
    glMatrixMode(GL_MODELVIEW);

    /* Left: hidden-line sphere. */
    panel(0, 0, 2, 1);
    glLoadIdentity();
    glTranslatef(0, 0, -4);
    glRotatef(70, 1, 0, 0);
    glRotatef(20, 0, 1, 0);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1, 1);
    glColor3f(0.05f, 0.05f, 0.1f);
    sphere(1.2f, 18, 12);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1, 1, 1);
    sphere(1.2f, 18, 12);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* Right: the field's edges and vertices pulled in front of its fill. */
    panel(1, 0, 2, 1);
    glLoadIdentity();
    glTranslatef(0, 0, -4.6f);
    glRotatef(-60, 1, 0, 0);
    glRotatef(30, 0, 0, 1);
    field(10, 1);
    glPolygonOffset(-1, -2);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1, 0.9f, 0.3f);
    glBegin(GL_QUADS); /* a frame around the field, as quads in line mode */
    glVertex3f(-1.05f, -1.05f, 0);
    glVertex3f(1.05f, -1.05f, 0);
    glVertex3f(1.05f, 1.05f, 0);
    glVertex3f(-1.05f, 1.05f, 0);
    glEnd();
    field(10, 0);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glEnable(GL_POLYGON_OFFSET_POINT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(3);
    glColor3f(1, 0.3f, 0.3f);
    field(5, 0);
    glDisable(GL_POLYGON_OFFSET_POINT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    return end_test();
}
