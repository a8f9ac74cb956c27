/* Flat shading with lighting: the lit colour of the provoking vertex colours
 * the whole primitive. Each vertex gets a different normal; panels:
 * GL_TRIANGLES (last vertex), GL_QUADS (last vertex), GL_POLYGON (first
 * vertex). */
#include "../common.h"
#include "../shapes.h"

static void vertex(int i, float x, float y)
{
    static const float normals[6][3] = {{0, 0, 1}, {1, 0, 0.3f}, {0, 1, 0.5f},
                                        {-1, -1, 1}, {0.5f, -1, 0.2f}, {-1, 0.3f, 0.2f}};
    glNormal3fv(normals[i % 6]);
    glVertex2f(x, y);
}

int main(int argc, char **argv)
{
    GLfloat p[] = {1, 1, 2, 0}, white[] = {1, 1, 1, 1};
    int i;
    begin_test(argc, argv, 192, 64);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_POSITION, p);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 10);
    panel(0, 0, 3, 1);
    glBegin(GL_TRIANGLES);
    vertex(0, -0.9f, -0.9f);
    vertex(1, 0.0f, -0.9f);
    vertex(2, -0.5f, 0.0f);
    vertex(3, 0.1f, -0.2f);
    vertex(4, 0.9f, 0.3f);
    vertex(5, 0.0f, 0.9f);
    glEnd();
    panel(1, 0, 3, 1);
    glBegin(GL_QUADS);
    vertex(0, -0.9f, -0.9f);
    vertex(1, 0.0f, -0.9f);
    vertex(2, 0.0f, 0.0f);
    vertex(3, -0.9f, 0.0f);
    vertex(4, 0.1f, 0.1f);
    vertex(5, 0.9f, 0.1f);
    vertex(0, 0.9f, 0.9f);
    vertex(2, 0.1f, 0.9f);
    glEnd();
    panel(2, 0, 3, 1);
    glBegin(GL_POLYGON);
    for (i = 0; i < 6; i++) {
        double a = 2 * M_PI * i / 6;
        vertex(i + 1, 0.9f * (float)cos(a), 0.9f * (float)sin(a));
    }
    glEnd();
    glDisable(GL_NORMALIZE);
    return end_test();
}
