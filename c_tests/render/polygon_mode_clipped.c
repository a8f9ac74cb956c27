/* Polygon mode GL_LINE and GL_POINT on polygons that clipping cuts: a
 * quad crossing the near plane (in perspective), one crossing the left
 * side of the view volume, and five nested ones cut by a user clip plane. Edges that
 * lie along the view volume's planes are not boundary edges and are not
 * drawn; the edge along a user clip plane is drawn, as both Mesa drivers
 * (and other vendors' drivers) draw it. */
#include "../common.h"

static void near_quad(void)
{
    glBegin(GL_QUADS);
    glColor3f(1, 1, 0);
    glVertex3f(-0.6f, -0.6f, -0.5f); /* in front of the near plane */
    glVertex3f(0.6f, -0.6f, -0.5f);
    glColor3f(0, 1, 1);
    glVertex3f(0.5f, 0.5f, -3.0f);
    glVertex3f(-0.5f, 0.5f, -3.0f);
    glEnd();
}

static void side_triangle(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 1);
    glVertex3f(-3.0f, -0.5f, -2.0f); /* left of the view volume */
    glColor3f(1, 1, 1);
    glVertex3f(0.6f, -0.4f, -2.0f);
    glVertex3f(0.2f, 0.6f, -2.0f);
    glEnd();
}

static void user_plane_polygons(void)
{
    static const GLdouble plane[4] = {1, 1, 0, -0.15}; /* x + y >= 0.15 */
    float r;
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    for (r = 0.9f; r > 0.2f; r -= 0.15f) {
        glBegin(GL_POLYGON);
        glColor3f(0, 1, 0);
        glVertex3f(-r, -r, -2.0f);
        glVertex3f(r, -r, -2.0f);
        glColor3f(1, 0.5f, 0);
        glVertex3f(r, r, -2.0f);
        glVertex3f(-r, r, -2.0f);
        glEnd();
    }
    glDisable(GL_CLIP_PLANE0);
}

int main(int argc, char **argv)
{
    int row;
    begin_test(argc, argv, 120, 80);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPointSize(3);
    for (row = 0; row < 2; row++) {
        glPolygonMode(GL_FRONT_AND_BACK, row == 1 ? GL_LINE : GL_POINT);
        panel(0, row, 3, 2);
        near_quad();
        panel(1, row, 3, 2);
        side_triangle();
        panel(2, row, 3, 2);
        user_plane_polygons();
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    return end_test();
}
