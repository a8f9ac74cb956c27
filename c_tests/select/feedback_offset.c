/* Polygon offset in feedback and selection. Offset moves the depth of the
 * fragments a polygon produces (OpenGL 1.5 §3.5.5); feedback and selection
 * report the primitive's window coordinates, which it leaves alone (the
 * glPolygonOffset manual: "no effect on depth coordinates placed in the
 * feedback buffer", "no effect on selection"). Each state is printed
 * without offset (section MODE) and with it (offset.MODE.*). */
#include "feedback.h"

static GLfloat buf[4096];
static GLuint names[256];

static void scene(void)
{
    glLoadName(1);
    /* Flat in depth: the offset would be the units alone. */
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, -2);
    glVertex3f(0.5f, -0.5f, -2);
    glVertex3f(0, 0.5f, -2);
    glEnd();
    glLoadName(2);
    /* Sloped (and not planar): the factor times the steeper slope. */
    glBegin(GL_QUADS);
    glVertex3f(-0.5f, -0.5f, -2);
    glVertex3f(0.5f, -0.5f, -3);
    glVertex3f(0.5f, 0.5f, -4);
    glVertex3f(-0.5f, 0.5f, -2.5f);
    glEnd();
    glLoadName(3);
    /* Clipped at the left edge. */
    glBegin(GL_POLYGON);
    glVertex3f(-3, -0.5f, -2);
    glVertex3f(0.5f, -0.5f, -3);
    glVertex3f(0.5f, 0.5f, -2);
    glEnd();
}

static void pass(const char *what)
{
    char hits[64];
    GLint n;
    glFeedbackBuffer(4096, GL_3D, buf);
    glRenderMode(GL_FEEDBACK);
    glInitNames();
    glPushName(0);
    scene();
    n = glRenderMode(GL_RENDER);
    show_feedback(what, buf, n, 4096, GL_3D);
    glSelectBuffer(256, names);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);
    scene();
    n = glRenderMode(GL_RENDER);
    snprintf(hits, sizeof hits, "%s.select", what);
    show_hits(hits, names, n, 256);
}

/* The state's pass without offset, then with each offset. */
static void passes(const char *mode, GLenum enable)
{
    char what[64];
    pass(mode);
    glEnable(enable);
    glPolygonOffset(0, 100000);
    snprintf(what, sizeof what, "offset.%s.units", mode);
    pass(what);
    glPolygonOffset(4, 0);
    snprintf(what, sizeof what, "offset.%s.factor", mode);
    pass(what);
    glPolygonOffset(-2, -300000);
    snprintf(what, sizeof what, "offset.%s.negative", mode);
    pass(what);
    glDisable(enable);
}

int main(void)
{
    begin_state_test();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glViewport(0, 0, 16, 16);
    glDepthRange(0.25, 0.75);

    passes("fill", GL_POLYGON_OFFSET_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    passes("line", GL_POLYGON_OFFSET_LINE);
    /* Enabled for another mode than the one drawn. */
    passes("line_fill_enabled", GL_POLYGON_OFFSET_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    passes("point", GL_POLYGON_OFFSET_POINT);
    /* Back faces outlined: the mode of the face drawn decides. */
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    glFrontFace(GL_CW);
    passes("back_line", GL_POLYGON_OFFSET_LINE);
    show_error("end");
    return 0;
}
