/* Edge flags in line and point mode: a hexagon drawn as GL_POLYGON, and as
 * GL_TRIANGLES with the inner edges flagged off, draws only its outline in
 * GL_LINE mode; in GL_POINT mode vertices that start a non-boundary edge are
 * not drawn. Separate quads use edge flags too. (Strips and fans are left
 * out: the spec defines edge flags for separate triangles, quads and
 * polygons only, and Mesa applies them to fans as well.) */
#include "../common.h"

static void hexagon_triangles(void)
{
    int i;
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 6; i++) {
        double a0 = 2 * M_PI * i / 6, a1 = 2 * M_PI * (i + 1) / 6;
        glColor3f(1, 1, 1);
        glEdgeFlag(GL_FALSE); /* centre -> rim: inner edge */
        glVertex2f(0, 0);
        glEdgeFlag(GL_TRUE); /* rim edge */
        glColor3f(1, 0.5f, 0);
        glVertex2f(0.8f * (float)cos(a0), 0.8f * (float)sin(a0));
        glEdgeFlag(GL_FALSE); /* rim -> centre: inner edge */
        glColor3f(0, 0.5f, 1);
        glVertex2f(0.8f * (float)cos(a1), 0.8f * (float)sin(a1));
    }
    glEnd();
    glEdgeFlag(GL_TRUE);
}

static void polygon_with_hidden_edges(void)
{
    int i;
    glBegin(GL_POLYGON);
    for (i = 0; i < 6; i++) {
        double a = 2 * M_PI * i / 6;
        glEdgeFlag(i % 2 == 0);
        glColor3f(0, 1, (float)i / 5);
        glVertex2f(0.8f * (float)cos(a), 0.8f * (float)sin(a));
    }
    glEnd();
    glEdgeFlag(GL_TRUE);
}

static void quads_with_hidden_diagonal_edges(void)
{
    glBegin(GL_QUADS);
    glColor3f(1, 0, 1);
    glEdgeFlag(GL_TRUE);
    glVertex2f(-0.8f, -0.8f);
    glEdgeFlag(GL_FALSE);
    glVertex2f(0.0f, -0.8f);
    glEdgeFlag(GL_TRUE);
    glVertex2f(0.0f, 0.0f);
    glEdgeFlag(GL_FALSE);
    glVertex2f(-0.8f, 0.0f);
    glColor3f(1, 1, 0);
    glEdgeFlag(GL_FALSE);
    glVertex2f(0.1f, 0.1f);
    glVertex2f(0.8f, 0.1f);
    glEdgeFlag(GL_TRUE);
    glVertex2f(0.8f, 0.8f);
    glVertex2f(0.1f, 0.8f);
    glEnd();
    glEdgeFlag(GL_TRUE);
}

int main(int argc, char **argv)
{
    begin_test(argc, argv, 192, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(4);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    panel(0, 1, 3, 2);
    hexagon_triangles();
    panel(1, 1, 3, 2);
    polygon_with_hidden_edges();
    panel(2, 1, 3, 2);
    quads_with_hidden_diagonal_edges();
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    panel(0, 0, 3, 2);
    hexagon_triangles();
    panel(1, 0, 3, 2);
    polygon_with_hidden_edges();
    panel(2, 0, 3, 2);
    quads_with_hidden_diagonal_edges();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    return end_test();
}
