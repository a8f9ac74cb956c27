/* Display lists of many vertices: what a list leaves current (the last
 * colour, normal and texture coordinates it set, even after its last
 * vertex; what it never sets stays the caller's; the edge flag), nested
 * lists, a list called between glBegin and glEnd, GL_COMPILE_AND_EXECUTE,
 * glMaterial between the vertices under colour material, and what a list
 * of points and one of triangles give in feedback and selection. */
#include "../common.h"

enum { RUN = 70 }; /* more vertices than one batch */

static float coord(int i, int k)
{
    return (float)((i * 37 + k * 11) % 100) / 50.0f - 1.0f;
}

/* RUN points, a colour at every vertex, texture coordinates at every third
 * one, then a colour and texture coordinates after glEnd. (Set between the
 * last vertex and glEnd, llvmpipe leaves other values current than the
 * ones set; tests/list_blocks.rs checks softgl's there.) */
static void points(void)
{
    int i;
    glBegin(GL_POINTS);
    for (i = 0; i < RUN; i++) {
        glColor3f(coord(i, 0) * 0.5f + 0.5f, coord(i, 1) * 0.5f + 0.5f, 0.25f);
        if (i % 3 == 1)
            glTexCoord4f(coord(i, 2), coord(i, 3), 0.0f, 2.0f);
        glVertex3f(coord(i, 4) * 0.9f, coord(i, 5) * 0.9f, coord(i, 6) * 0.5f);
    }
    glEnd();
    glColor4f(0.125f, 0.75f, 0.5f, 0.25f);
    glTexCoord2f(3.0f, 4.0f);
}

static void show_current(const char *what)
{
    printf("# %s\n", what);
    SHOW_GET(GL_CURRENT_COLOR, 4);
    SHOW_GET(GL_CURRENT_NORMAL, 3);
    SHOW_GET(GL_CURRENT_TEXTURE_COORDS, 4);
    SHOW_GET(GL_EDGE_FLAG, 1);
    show_error(what);
}

static void show_feedback(const char *what, GLuint list)
{
    static GLfloat buf[4096];
    GLint n, i;
    glFeedbackBuffer(4096, GL_3D_COLOR, buf);
    glRenderMode(GL_FEEDBACK);
    glCallList(list);
    n = glRenderMode(GL_RENDER);
    printf("feedback.%s.count %d\n", what, n);
    printf("feedback.%s", what);
    for (i = 0; i < n; i++)
        print_approx(buf[i]);
    printf("\n");
    show_error(what);
}

static void show_selection(const char *what, GLuint list)
{
    static GLuint buf[256];
    GLint hits, i;
    glSelectBuffer(256, buf);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(5);
    glCallList(list);
    hits = glRenderMode(GL_RENDER);
    printf("select.%s.hits %d", what, hits);
    for (i = 0; i < hits * 4 && i < 256; i++) {
        if (i % 4 == 1 || i % 4 == 2)
            print_approx(buf[i] / 4294967295.0);
        else
            printf(" %u", buf[i]);
    }
    printf("\n");
    show_error(what);
}

int main(void)
{
    GLuint l = 0, i;
    GLfloat m[4];
    begin_state_test();
    l = glGenLists(6);

    /* l: the points; l + 1: strips with a normal per pair and an edge
     * flag change in the middle; l + 2: a bare run of vertices and
     * attributes (no glBegin), called between glBegin and glEnd; l + 3:
     * calls l + 2 inside its own glBegin/glEnd and l; l + 4: a
     * glMaterial between vertices. */
    glNewList(l, GL_COMPILE);
    points();
    glEndList();
    show_current("after compiling (nothing ran)");

    glColor4f(0.5f, 0.5f, 0.5f, 1.0f);
    glNormal3f(0.0f, 0.6f, 0.8f);
    glTexCoord4f(0.1f, 0.2f, 0.3f, 0.4f);
    glEdgeFlag(GL_FALSE);
    glCallList(l);
    show_current("after the points (the normal and edge flag are the caller's)");

    glNewList(l + 1, GL_COMPILE);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i < 40; i++) {
        if (i % 2 == 0)
            glNormal3f(coord(i, 0), coord(i, 1), 1.0f);
        if (i == 20)
            glEdgeFlag(GL_TRUE);
        glVertex2f(coord(i, 2) * 0.9f, (float)i / 20.0f - 1.0f);
    }
    glEnd();
    glEndList();
    glCallList(l + 1);
    show_current("after the strip");

    glNewList(l + 2, GL_COMPILE);
    for (i = 0; i < 30; i++) {
        if (i % 5 == 0)
            glColor3f(0.0f, 0.1f * (float)(i / 5), 1.0f);
        glVertex3f(coord(i, 0) * 0.8f, coord(i, 1) * 0.8f, 0.0f);
    }
    glNormal3f(1.0f, 0.0f, 0.0f);
    glEndList();
    glCallList(l + 2); /* outside glBegin/glEnd: only the attributes count */
    show_current("after the bare run outside glBegin");

    glNewList(l + 3, GL_COMPILE);
    glColor3f(1.0f, 0.0f, 0.0f);
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.9f, -0.9f, 0.0f);
    glVertex3f(0.9f, -0.9f, 0.0f);
    glCallList(l + 2);
    glVertex3f(0.0f, 0.9f, 0.0f);
    glEnd();
    glCallList(l);
    glEndList();
    glColor3f(0.0f, 0.0f, 0.0f);
    glCallList(l + 3);
    show_current("after the nested lists");

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glNewList(l + 4, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 24; i++) {
        glColor3f((float)i / 24.0f, 0.5f, 0.25f);
        if (i == 12) {
            GLfloat spec[4] = {0.5f, 0.25f, 0.125f, 1.0f};
            glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
        }
        glNormal3f(0.0f, 0.0f, 1.0f);
        glVertex2f(coord(i, 0), coord(i, 1));
    }
    glEnd();
    glEndList();
    show_current("after compiling and executing under colour material");
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
    printf("material.diffuse");
    for (i = 0; i < 4; i++)
        print_float(m[i]);
    printf("\n");
    glGetMaterialfv(GL_FRONT, GL_SPECULAR, m);
    printf("material.specular");
    for (i = 0; i < 4; i++)
        print_float(m[i]);
    printf("\n");
    glColor3f(0.0f, 0.0f, 0.0f);
    glCallList(l + 4);
    show_current("after calling it again");
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);

    show_feedback("points", l);
    show_feedback("nested", l + 3);
    show_selection("points", l);
    show_selection("strip", l + 1);
    show_current("after feedback and selection");

    glBegin(GL_LINES);
    glCallList(l + 2);
    glEnd();
    show_current("after the bare run inside glBegin");
    return 0;
}
