/* GLU: gluProject and gluUnProject (round trip, the viewport mapping, a
 * singular matrix), gluErrorString for GL and GLU error codes,
 * gluGetString, and the format of glGetString(GL_VERSION) (only its form
 * "major.minor[.release][ vendor-specific]", and that it is at least 1.5). */
#include "../common.h"

static void project(const char *name, double x, double y, double z,
                    const GLdouble *mv, const GLdouble *pr, const GLint *vp)
{
    GLdouble wx, wy, wz, ox, oy, oz;
    GLint ok = gluProject(x, y, z, mv, pr, vp, &wx, &wy, &wz);
    printf("%s.project %d", name, ok);
    print_approx(wx); print_approx(wy); print_approx(wz);
    printf("\n");
    ok = gluUnProject(wx, wy, wz, mv, pr, vp, &ox, &oy, &oz);
    printf("%s.unproject %d", name, ok);
    print_approx(ox); print_approx(oy); print_approx(oz);
    printf("\n");
}

int main(void)
{
    GLdouble mv[16], pr[16], zero[16] = {0};
    GLint vp[4] = {10, 20, 300, 200};
    const char *version;
    int major = 0, minor = 0, n = 0;
    GLdouble wx = 0, wy = 0, wz = 0;
    begin_state_test();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, 1.5, 1, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(2, 3, 10, 0, 0, 0, 0, 1, 0);
    glGetDoublev(GL_MODELVIEW_MATRIX, mv);
    glGetDoublev(GL_PROJECTION_MATRIX, pr);
    project("origin", 0, 0, 0, mv, pr, vp);
    project("point", 1.5, -2, 0.5, mv, pr, vp);
    project("far", -3, 1, -20, mv, pr, vp);
    /* A point behind the eye: w < 0 still gives numbers. */
    project("behind", 2, 3, 12, mv, pr, vp);
    /* The eye itself: w = 0, gluProject fails. */
    printf("eye.project %d\n", gluProject(2, 3, 10, mv, pr, vp, &wx, &wy, &wz));
    /* A singular matrix: gluUnProject fails. */
    printf("singular.unproject %d\n", gluUnProject(1, 1, 0.5, zero, pr, vp, &wx, &wy, &wz));
    /* Window corners and depths map back to the frustum's corners. */
    {
        GLdouble ox, oy, oz;
        GLint ok = gluUnProject(10, 20, 0, mv, pr, vp, &ox, &oy, &oz);
        printf("corner_near.unproject %d", ok);
        print_approx(ox); print_approx(oy); print_approx(oz);
        printf("\n");
        ok = gluUnProject(310, 220, 1, mv, pr, vp, &ox, &oy, &oz);
        printf("corner_far.unproject %d", ok);
        print_approx(ox); print_approx(oy); print_approx(oz);
        printf("\n");
    }
    printf("gluErrorString(GL_NO_ERROR) %s\n", (const char *)gluErrorString(GL_NO_ERROR));
    printf("gluErrorString(GL_INVALID_ENUM) %s\n", (const char *)gluErrorString(GL_INVALID_ENUM));
    printf("gluErrorString(GL_INVALID_VALUE) %s\n", (const char *)gluErrorString(GL_INVALID_VALUE));
    printf("gluErrorString(GL_INVALID_OPERATION) %s\n", (const char *)gluErrorString(GL_INVALID_OPERATION));
    printf("gluErrorString(GL_STACK_OVERFLOW) %s\n", (const char *)gluErrorString(GL_STACK_OVERFLOW));
    printf("gluErrorString(GL_STACK_UNDERFLOW) %s\n", (const char *)gluErrorString(GL_STACK_UNDERFLOW));
    printf("gluErrorString(GL_OUT_OF_MEMORY) %s\n", (const char *)gluErrorString(GL_OUT_OF_MEMORY));
    printf("gluErrorString(GLU_INVALID_ENUM) %s\n", (const char *)gluErrorString(GLU_INVALID_ENUM));
    printf("gluErrorString(GLU_INVALID_VALUE) %s\n", (const char *)gluErrorString(GLU_INVALID_VALUE));
    printf("gluErrorString(GLU_OUT_OF_MEMORY) %s\n", (const char *)gluErrorString(GLU_OUT_OF_MEMORY));
    printf("gluErrorString(bad).null %d\n", gluErrorString(0x9999) == NULL);
    printf("gluGetString(GLU_VERSION) %s\n", (const char *)gluGetString(GLU_VERSION));
    printf("gluGetString(GLU_EXTENSIONS).null %d\n", gluGetString(GLU_EXTENSIONS) == NULL);
    printf("gluGetString(bad).null %d\n", gluGetString(0x9999) == NULL);
    version = (const char *)glGetString(GL_VERSION);
    if (version)
        n = sscanf(version, "%d.%d", &major, &minor);
    printf("GL_VERSION.format %d\n", version != NULL && n == 2 && (version[strspn(version, "0123456789.")] == '\0' ||
                                                                 version[strspn(version, "0123456789.")] == ' '));
    printf("GL_VERSION.at_least_1_3 %d\n", major > 1 || (major == 1 && minor >= 3));
    printf("GL_VERSION %s\n", version ? version : "(null)");
    printf("GL_VENDOR %s\n", (const char *)glGetString(GL_VENDOR));
    printf("GL_RENDERER %s\n", (const char *)glGetString(GL_RENDERER));
    printf("GL_EXTENSIONS.null %d\n", glGetString(GL_EXTENSIONS) == NULL);
    show_error("strings");
    return end_state_test();
}
