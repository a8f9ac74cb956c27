/* Feedback of every primitive type: window coordinates, colours and
 * texture coordinates of points, lines and polygons (quads, strips, fans and
 * polygons as the GL splits them), flat and smooth, in each feedback type. */
#include "feedback.h"

static GLfloat buf[8192];

static void scene(void)
{
    glColor3f(1, 0, 0);
    glTexCoord4f(0.5f, 0.25f, 0.0f, 1.0f);
    glBegin(GL_POINTS);
    glVertex3f(0, 0, -2);
    glColor3f(0, 0, 1);
    glVertex3f(-0.25f, 0.5f, -3);
    glEnd();
    glPassThrough(LINES_FOLLOW);
    glBegin(GL_LINES);
    glColor3f(0, 1, 0);
    glVertex3f(-0.5f, 0, -2);
    glColor3f(0, 0, 1);
    glVertex3f(0.5f, 0.2f, -3);
    glVertex3f(0, 0, -2);
    glVertex3f(0.5f, 0.25f, -3);
    glEnd();
    glPassThrough(LINE_STRIP_FOLLOWS);
    glBegin(GL_LINE_STRIP);
    glColor3f(1, 1, 0);
    glVertex3f(-0.5f, -0.5f, -2);
    glColor3f(0, 1, 1);
    glVertex3f(0.5f, -0.5f, -2);
    glVertex3f(0.5f, 0.5f, -4);
    glEnd();
    glPassThrough(LINE_STRIP_FOLLOWS);
    glBegin(GL_LINE_LOOP);
    glVertex3f(-0.5f, -0.5f, -2);
    glVertex3f(0.5f, -0.5f, -2);
    glColor3f(1, 0, 1);
    glVertex3f(0.5f, 0.5f, -4);
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex3f(-0.5f, -0.5f, -2);
    glColor3f(0, 1, 0);
    glVertex3f(0.5f, -0.5f, -2);
    glColor3f(0, 0, 1);
    glVertex3f(0, 0.5f, -3);
    glEnd();
    glBegin(GL_TRIANGLE_STRIP);
    glVertex3f(-0.5f, -0.5f, -2);
    glVertex3f(0.5f, -0.5f, -2);
    glColor3f(1, 1, 1);
    glVertex3f(-0.5f, 0.5f, -2);
    glVertex3f(0.5f, 0.5f, -2.5f);
    glVertex3f(-0.5f, 0.8f, -2);
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(0, 1, 0);
    glVertex3f(0, 0, -2);
    glVertex3f(0.5f, 0, -2);
    glColor3f(0, 1, 1);
    glVertex3f(0.5f, 0.5f, -2);
    glVertex3f(0, 0.5f, -2);
    glVertex3f(-0.5f, 0.25f, -2);
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0);
    glVertex3f(-0.5f, -0.5f, -2);
    glColor3f(0, 1, 0);
    glVertex3f(0.5f, -0.5f, -2);
    glColor3f(0, 0, 1);
    glVertex3f(0.5f, 0.5f, -2);
    glColor3f(1, 1, 0);
    glVertex3f(-0.5f, 0.5f, -2);
    glEnd();
    glBegin(GL_QUAD_STRIP);
    glColor3f(1, 0, 0);
    glVertex3f(-0.5f, -0.5f, -2);
    glVertex3f(0.5f, -0.5f, -2);
    glColor3f(0, 1, 0);
    glVertex3f(-0.5f, 0, -2);
    glVertex3f(0.5f, 0, -2);
    glColor3f(0, 0, 1);
    glVertex3f(-0.5f, 0.5f, -2);
    glVertex3f(0.5f, 0.5f, -2);
    glEnd();
    glBegin(GL_POLYGON);
    glColor3f(1, 0, 0);
    glVertex3f(-0.5f, -0.5f, -2);
    glColor3f(0, 1, 0);
    glVertex3f(0.5f, -0.5f, -2);
    glVertex3f(0.7f, 0, -2);
    glColor3f(0, 0, 1);
    glVertex3f(0.5f, 0.5f, -2);
    glVertex3f(-0.5f, 0.5f, -2);
    glEnd();
    glRectf(-0.25f, -0.25f, 0.25f, 0.5f);
}

static void pass(const char *what, GLenum type)
{
    GLint n;
    glFeedbackBuffer(8192, type, buf);
    glRenderMode(GL_FEEDBACK);
    glPassThrough(1.0f);
    scene();
    glPassThrough(2.5f);
    n = glRenderMode(GL_RENDER);
    show_feedback(what, buf, n, 8192, type);
}

int main(void)
{
    begin_state_test();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glViewport(2, 1, 12, 14);
    glDepthRange(0.25, 0.75);

    pass("smooth.4D_COLOR_TEXTURE", GL_4D_COLOR_TEXTURE);
    glShadeModel(GL_FLAT);
    pass("flat.3D_COLOR", GL_3D_COLOR);
    glShadeModel(GL_SMOOTH);
    pass("2D", GL_2D);
    pass("3D", GL_3D);
    glMatrixMode(GL_TEXTURE);
    glScalef(2, 3, 1);
    glMatrixMode(GL_MODELVIEW);
    pass("texmatrix.3D_COLOR_TEXTURE", GL_3D_COLOR_TEXTURE);
    show_error("end");
    return 0;
}
