/* Picking as a course demo does it: a 3 x 3 board of squares named by row
 * and column and a teapot-free stack of cubes, drawn once to render and once
 * in GL_SELECT under gluPickMatrix around a "mouse click"; the program
 * prints every hit record and the nearest hit, for several clicks (on a
 * square, between squares, on overlapping objects, outside the window). */
#include "feedback.h"

#define SIZE 64
static GLuint buf[256];

static void square(float x, float y, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x, y, z);
    glVertex3f(x + 0.8f, y, z);
    glVertex3f(x + 0.8f, y + 0.8f, z);
    glVertex3f(x, y + 0.8f, z);
    glEnd();
}

static void draw_board(GLenum mode)
{
    int i, j;
    for (i = 0; i < 3; i++) {
        if (mode == GL_SELECT)
            glLoadName(i);
        for (j = 0; j < 3; j++) {
            if (mode == GL_SELECT)
                glPushName(j);
            glColor3f(i / 2.0f, j / 2.0f, 1);
            square(-1.4f + i, -1.4f + j, -(float)(i + j) * 0.25f);
            if (mode == GL_SELECT)
                glPopName();
        }
    }
    /* A triangle over the middle square, nearer the viewer. */
    if (mode == GL_SELECT)
        glLoadName(7);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex3f(-0.2f, -0.2f, 0.5f);
    glVertex3f(0.6f, -0.2f, 0.5f);
    glVertex3f(0.2f, 0.5f, 0.9f);
    glEnd();
}

static void set_view(void)
{
    gluPerspective(60, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 0, 3, 0, 0, 0, 0, 1, 0);
}

static void pick(const char *what, int x, int y)
{
    GLint viewport[4], hits, h, k = 0;
    GLuint nearest = 0, best = 0xffffffffu;
    glGetIntegerv(GL_VIEWPORT, viewport);
    glSelectBuffer(256, buf);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    /* y from the top, as GLUT reports a click. */
    gluPickMatrix((GLdouble)x, (GLdouble)(viewport[3] - y), 5.0, 5.0, viewport);
    set_view();
    draw_board(GL_SELECT);
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glFlush();
    hits = glRenderMode(GL_RENDER);
    show_hits(what, buf, hits, 256);
    for (h = 0; h < hits; h++) {
        if (buf[k + 1] < best) {
            best = buf[k + 1];
            nearest = buf[k + 2 + buf[k]];
        }
        k += 3 + buf[k];
    }
    printf("%s.nearest_last_name %u\n", what, hits > 0 ? nearest : 999u);
}

int main(void)
{
    GLubyte before[SIZE * SIZE * 4], after[SIZE * SIZE * 4];
    make_test_context(SIZE, SIZE, 0);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    set_view();
    draw_board(GL_RENDER);
    glFinish();
    glReadPixels(0, 0, SIZE, SIZE, GL_RGBA, GL_UNSIGNED_BYTE, before);

    pick("corner_square", 8, 56);
    pick("middle_under_triangle", 34, 30);
    pick("between_squares", 14, 32);
    pick("edge_of_window", 63, 0);
    pick("outside_window", 200, 200);

    glReadPixels(0, 0, SIZE, SIZE, GL_RGBA, GL_UNSIGNED_BYTE, after);
    printf("pixels_unchanged_by_picking %d\n", memcmp(before, after, sizeof before) == 0);
    show_error("end");
    return 0;
}
