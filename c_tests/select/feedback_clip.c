/* Feedback of what clipping, culling and polygon mode leave: lines and
 * polygons cut by the view volume (near plane, a side, behind the eye) and
 * a user clip plane, points outside, polygon mode GL_LINE and GL_POINT
 * (with the edges that clipping makes), culled faces,
 * two-sided lighting's back colours, glBitmap's token, and overflow. */
#include "feedback.h"

static GLfloat buf[4096];

static void clipped(void)
{
    glPassThrough(LINE_STRIP_FOLLOWS);
    glBegin(GL_LINE_STRIP);
    glColor3f(1, 0, 0);
    glVertex3f(-0.5f, 0, -2);
    glColor3f(0, 0, 1);
    glVertex3f(4, 0.5f, -2); /* out of the right side */
    glVertex3f(0, 0, 2);     /* behind the eye */
    glEnd();
    glBegin(GL_TRIANGLES); /* cut by the right side */
    glColor3f(1, 0, 0);
    glVertex3f(-0.5f, -0.5f, -2);
    glColor3f(0, 1, 0);
    glVertex3f(3, -0.5f, -2);
    glColor3f(0, 0, 1);
    glVertex3f(0.5f, 0.5f, -2);
    glEnd();
    glBegin(GL_QUADS); /* cut by the near plane */
    glColor3f(1, 1, 0);
    glVertex3f(-0.5f, -0.5f, -0.5f);
    glVertex3f(0.5f, -0.5f, -0.5f);
    glColor3f(0, 1, 1);
    glVertex3f(0.5f, 0.5f, -3);
    glVertex3f(-0.5f, 0.5f, -3);
    glEnd();
    glBegin(GL_POLYGON); /* cut by two sides */
    glColor3f(1, 0, 1);
    glVertex3f(-3, -3, -2);
    glVertex3f(0.5f, -0.5f, -2);
    glColor3f(1, 1, 1);
    glVertex3f(0.5f, 0.5f, -2);
    glVertex3f(-0.5f, 0.5f, -2);
    glEnd();
}

static void user_plane(void)
{
    static const GLdouble plane[4] = {1, 1, 0, 0.2};
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glBegin(GL_QUADS);
    glColor3f(0, 1, 0);
    glVertex3f(-0.5f, -0.5f, -2);
    glVertex3f(0.5f, -0.5f, -2);
    glColor3f(1, 0.5f, 0);
    glVertex3f(0.5f, 0.5f, -2);
    glVertex3f(-0.5f, 0.5f, -2);
    glEnd();
    glPassThrough(LINES_FOLLOW);
    glBegin(GL_LINES);
    glVertex3f(-0.5f, -0.5f, -2);
    glVertex3f(0.5f, 0.5f, -2);
    glEnd();
    glBegin(GL_POINTS);
    glVertex3f(-0.5f, -0.5f, -2);
    glVertex3f(0.5f, 0.5f, -2);
    glEnd();
    glDisable(GL_CLIP_PLANE0);
}

static void faces(void)
{
    /* Front (counter-clockwise) then back. */
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, -2);
    glVertex3f(0.5f, -0.5f, -2);
    glVertex3f(0, 0.5f, -2);
    glVertex3f(-0.5f, -0.5f, -3);
    glVertex3f(0, 0.5f, -3);
    glVertex3f(0.5f, -0.5f, -3);
    glEnd();
}

static void run(const char *what, GLenum type, void (*draw)(void))
{
    GLint n;
    glFeedbackBuffer(4096, type, buf);
    glRenderMode(GL_FEEDBACK);
    draw();
    n = glRenderMode(GL_RENDER);
    show_feedback(what, buf, n, 4096, type);
}

static void bitmaps(void)
{
    static const GLubyte bits[2] = {0xff, 0xff};
    glColor3f(0.25f, 0.5f, 0.75f);
    glRasterPos3f(0.1f, 0.2f, -2);
    glBitmap(8, 2, 1, 1, 2.5f, 1, bits);
    glBitmap(0, 0, 0, 0, 1, 1, NULL);
    glRasterPos3f(9, 0, -2); /* invalid: no token */
    glBitmap(8, 2, 1, 1, 2.5f, 1, bits);
}

int main(void)
{
    static const GLfloat front[4] = {0.8f, 0.2f, 0.2f, 1}, back[4] = {0.2f, 0.2f, 0.8f, 1};
    GLint n;
    begin_state_test();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    run("clipped", GL_4D_COLOR_TEXTURE, clipped);
    run("user_plane", GL_3D_COLOR, user_plane);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    run("line.clipped", GL_3D, clipped);
    run("line.user_plane", GL_3D, user_plane);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    run("point.clipped", GL_3D, clipped);
    run("point.user_plane", GL_3D, user_plane);
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    run("front_fill_back_line", GL_2D, faces);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnable(GL_CULL_FACE);
    run("cull_back", GL_2D, faces);
    glCullFace(GL_FRONT);
    run("cull_front", GL_2D, faces);
    glDisable(GL_CULL_FACE);

    /* Colours after lighting, back faces with the back material. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
    glNormal3f(0, 0, 1);
    run("lit_two_sided", GL_3D_COLOR, faces);
    glDisable(GL_LIGHTING);

    run("bitmap", GL_4D_COLOR_TEXTURE, bitmaps);

    /* Overflow: what fits is written, the count is -1. */
    memset(buf, 0, sizeof buf);
    glFeedbackBuffer(10, GL_3D, buf);
    glRenderMode(GL_FEEDBACK);
    clipped();
    n = glRenderMode(GL_RENDER);
    printf("overflow.count %d\n", n);
    show_feedback("overflow", buf, n, 10, GL_3D);
    printf("overflow.beyond %g\n", buf[10]);
    show_error("end");
    return 0;
}
