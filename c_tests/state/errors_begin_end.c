/* Errors around glBegin/glEnd (piglit's geterror-inside-begin and
 * beginend-coverage): glEnd without glBegin, glBegin inside glBegin, and
 * calls that are illegal between glBegin and glEnd (each raises
 * GL_INVALID_OPERATION, reported after glEnd, and does nothing); the calls
 * that are legal there leave no error and take effect. */
#include "../common.h"

#define INSIDE(what, call) \
    do { \
        glBegin(GL_TRIANGLES); \
        call; \
        glEnd(); \
        show_error(what); \
    } while (0)

int main(void)
{
    GLfloat f[16];
    GLint iv[16];
    GLubyte px[4];
    begin_state_test();
    glEnd();
    show_error("glEnd without glBegin");
    glBegin(GL_POINTS);
    glBegin(GL_LINES);
    glEnd();
    show_error("glBegin inside glBegin");
    glEnd();
    show_error("glEnd after that");
    glBegin(GL_TRIANGLES);
    glGetError(); /* illegal inside: raises GL_INVALID_OPERATION, returns 0 */
    glEnd();
    show_error("glGetError inside");
    INSIDE("glEnable inside", glEnable(GL_LIGHTING));
    SHOW_ENABLED(GL_LIGHTING);
    INSIDE("glDisable inside", glDisable(GL_DITHER));
    INSIDE("glIsEnabled inside", glIsEnabled(GL_DITHER));
    INSIDE("glMatrixMode inside", glMatrixMode(GL_PROJECTION));
    SHOW_GET(GL_MATRIX_MODE, 1);
    INSIDE("glLoadIdentity inside", glLoadIdentity());
    INSIDE("glLoadMatrixf inside", glLoadMatrixf(f));
    INSIDE("glMultMatrixf inside", glMultMatrixf(f));
    INSIDE("glTranslatef inside", glTranslatef(1, 2, 3));
    SHOW_GET(GL_MODELVIEW_MATRIX, 16);
    INSIDE("glRotatef inside", glRotatef(1, 2, 3, 4));
    INSIDE("glScalef inside", glScalef(1, 2, 3));
    INSIDE("glPushMatrix inside", glPushMatrix());
    SHOW_GET(GL_MODELVIEW_STACK_DEPTH, 1);
    INSIDE("glPopMatrix inside", glPopMatrix());
    INSIDE("glOrtho inside", glOrtho(0, 1, 0, 1, 0, 1));
    INSIDE("glFrustum inside", glFrustum(0, 1, 0, 1, 1, 2));
    INSIDE("glViewport inside", glViewport(0, 0, 5, 5));
    SHOW_GET(GL_VIEWPORT, 4);
    INSIDE("glDepthRange inside", glDepthRange(0, 0.5));
    INSIDE("glClear inside", glClear(GL_COLOR_BUFFER_BIT));
    INSIDE("glClearColor inside", glClearColor(1, 1, 1, 1));
    INSIDE("glClearDepth inside", glClearDepth(0.5));
    INSIDE("glDepthFunc inside", glDepthFunc(GL_NEVER));
    INSIDE("glDepthMask inside", glDepthMask(GL_FALSE));
    INSIDE("glColorMask inside", glColorMask(0, 0, 0, 0));
    INSIDE("glShadeModel inside", glShadeModel(GL_FLAT));
    SHOW_GET(GL_SHADE_MODEL, 1);
    INSIDE("glLightfv inside", glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2));
    INSIDE("glLightModeli inside", glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1));
    INSIDE("glGetLightfv inside", glGetLightfv(GL_LIGHT0, GL_AMBIENT, f));
    INSIDE("glGetMaterialfv inside", glGetMaterialfv(GL_FRONT, GL_AMBIENT, f));
    INSIDE("glColorMaterial inside", glColorMaterial(GL_FRONT, GL_AMBIENT));
    INSIDE("glFrontFace inside", glFrontFace(GL_CW));
    INSIDE("glCullFace inside", glCullFace(GL_FRONT));
    INSIDE("glPolygonMode inside", glPolygonMode(GL_FRONT, GL_LINE));
    INSIDE("glPointSize inside", glPointSize(3));
    INSIDE("glLineWidth inside", glLineWidth(3));
    INSIDE("glGetIntegerv inside", glGetIntegerv(GL_VIEWPORT, iv));
    INSIDE("glGetFloatv inside", glGetFloatv(GL_VIEWPORT, f));
    INSIDE("glHint inside", glHint(GL_FOG_HINT, GL_NICEST));
    INSIDE("glFlush inside", glFlush());
    INSIDE("glFinish inside", glFinish());
    INSIDE("glReadPixels inside", glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    INSIDE("glPixelStorei inside", glPixelStorei(GL_PACK_ALIGNMENT, 2));
    SHOW_GET(GL_PACK_ALIGNMENT, 1);
    INSIDE("glDrawBuffer inside", glDrawBuffer(GL_FRONT));
    INSIDE("glReadBuffer inside", glReadBuffer(GL_FRONT));
    INSIDE("glRectf inside", glRectf(0, 0, 1, 1));
    INSIDE("glGetString inside", glGetString(GL_VENDOR));
    INSIDE("glLoadTransposeMatrixf inside", glLoadTransposeMatrixf(f));
    /* Legal inside: vertex attributes and glMaterial. */
    glBegin(GL_POINTS);
    glColor3f(0.5f, 0.25f, 1);
    glNormal3f(0, 1, 0);
    glTexCoord2f(0.5f, 0.5f);
    glEdgeFlag(GL_FALSE);
    glMaterialf(GL_FRONT, GL_SHININESS, 7);
    glVertex3f(0, 0, 0);
    glEnd();
    show_error("legal calls inside");
    SHOW_GET(GL_CURRENT_COLOR, 4);
    SHOW_GET(GL_CURRENT_NORMAL, 3);
    SHOW_GET(GL_EDGE_FLAG, 1);
    glGetMaterialfv(GL_FRONT, GL_SHININESS, f);
    printf("shininess %g\n", f[0]);
    return end_state_test();
}
