/* GL_INVALID_ENUM for a bad enumerant in every function that takes one
 * (piglit's geterror-invalid-enum), and that the erroneous call changed
 * nothing. Only the first error is kept until glGetError reads it.
 * (Left out: a vector parameter such as GL_AMBIENT passed to glLightf or
 * glMaterialf is GL_INVALID_ENUM by the spec, but Mesa accepts it.) */
#include "../common.h"

#define BAD 0x9999

int main(void)
{
    GLfloat f[16];
    GLint iv[16];
    GLboolean b[16];
    GLdouble dv[16];
    begin_state_test();
    show_error("start");
    glBegin(BAD);
    show_error("glBegin(bad)");
    glMatrixMode(BAD);
    show_error("glMatrixMode(bad)");
    SHOW_GET(GL_MATRIX_MODE, 1);
    glEnable(BAD);
    show_error("glEnable(bad)");
    glDisable(BAD);
    show_error("glDisable(bad)");
    glIsEnabled(BAD);
    show_error("glIsEnabled(bad)");
    glEnable(GL_LIGHT0 + 8);
    show_error("glEnable(GL_LIGHT0+8)");
    glDepthFunc(BAD);
    show_error("glDepthFunc(bad)");
    SHOW_GET(GL_DEPTH_FUNC, 1);
    glShadeModel(BAD);
    show_error("glShadeModel(bad)");
    glShadeModel(GL_FILL);
    show_error("glShadeModel(GL_FILL)");
    glFrontFace(BAD);
    show_error("glFrontFace(bad)");
    glCullFace(BAD);
    show_error("glCullFace(bad)");
    glCullFace(GL_LEFT);
    show_error("glCullFace(GL_LEFT)");
    glPolygonMode(BAD, GL_LINE);
    show_error("glPolygonMode(bad, GL_LINE)");
    glPolygonMode(GL_FRONT, BAD);
    show_error("glPolygonMode(GL_FRONT, bad)");
    SHOW_GET(GL_POLYGON_MODE, 2);
    glLightf(BAD, GL_SPOT_EXPONENT, 1);
    show_error("glLightf(bad light)");
    glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1);
    show_error("glLightf(GL_LIGHT0+8)");
    glLightf(GL_LIGHT0, BAD, 1);
    show_error("glLightf(GL_LIGHT0, bad)");
    glGetLightfv(GL_LIGHT0, BAD, f);
    show_error("glGetLightfv(bad)");
    glGetLightfv(BAD, GL_AMBIENT, f);
    show_error("glGetLightfv(bad light)");
    glLightModelf(BAD, 1);
    show_error("glLightModelf(bad)");
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, BAD);
    show_error("glLightModeli(COLOR_CONTROL, bad)");
    glMaterialf(BAD, GL_SHININESS, 1);
    show_error("glMaterialf(bad face)");
    glMaterialf(GL_FRONT, BAD, 1);
    show_error("glMaterialf(GL_FRONT, bad)");
    glGetMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, f);
    show_error("glGetMaterialfv(GL_FRONT_AND_BACK)");
    glGetMaterialfv(GL_FRONT, BAD, f);
    show_error("glGetMaterialfv(bad)");
    glColorMaterial(BAD, GL_DIFFUSE);
    show_error("glColorMaterial(bad face)");
    glColorMaterial(GL_FRONT, BAD);
    show_error("glColorMaterial(GL_FRONT, bad)");
    glColorMaterial(GL_FRONT, GL_SHININESS);
    show_error("glColorMaterial(GL_FRONT, GL_SHININESS)");
    glGetIntegerv(BAD, iv);
    show_error("glGetIntegerv(bad)");
    glGetFloatv(BAD, f);
    show_error("glGetFloatv(bad)");
    glGetBooleanv(BAD, b);
    show_error("glGetBooleanv(bad)");
    glGetDoublev(BAD, dv);
    show_error("glGetDoublev(bad)");
    glGetString(BAD);
    show_error("glGetString(bad)");
    printf("glGetString(bad).null %d\n", glGetString(BAD) == NULL);
    glGetError();
    glHint(BAD, GL_NICEST);
    show_error("glHint(bad, GL_NICEST)");
    glHint(GL_FOG_HINT, BAD);
    show_error("glHint(GL_FOG_HINT, bad)");
    glPixelStorei(BAD, 1);
    show_error("glPixelStorei(bad)");
    glReadPixels(0, 0, 1, 1, BAD, GL_UNSIGNED_BYTE, iv);
    show_error("glReadPixels(bad format)");
    glReadPixels(0, 0, 1, 1, GL_RGBA, BAD, iv);
    show_error("glReadPixels(bad type)");
    glDrawBuffer(BAD);
    show_error("glDrawBuffer(bad)");
    glReadBuffer(BAD);
    show_error("glReadBuffer(bad)");
    glClear(0x00000001); /* a bit that is no buffer */
    show_error("glClear(bad bit)");
    glClear(0);
    show_error("glClear(0)");
    /* Only the first error is recorded until it is read. */
    glEnable(BAD);
    glViewport(0, 0, -1, -1);
    show_error("two errors: first");
    show_error("two errors: second");
    return end_state_test();
}
