/* glPointParameter under its core, ARB and EXT names: the defaults, values
 * set through each form, the errors, GL_POINT_BIT; and the antialiasing and
 * multisample capabilities (valid, with no sample buffers). The functions
 * are fetched with OSMesaGetProcAddress, as a program would load them (some
 * of Mesa's directly linked extension names do nothing). */
#include "../common.h"
#include <GL/glext.h>

typedef void (*pf_fn)(GLenum, GLfloat);
typedef void (*pfv_fn)(GLenum, const GLfloat *);
typedef void (*pi_fn)(GLenum, GLint);
typedef void (*piv_fn)(GLenum, const GLint *);
#define LOAD(type, name) type name = (type)OSMesaGetProcAddress(#name)

static void show_points(const char *when)
{
    printf("-- %s\n", when);
    SHOW_GET(GL_POINT_SIZE_MIN, 1);
    SHOW_GET(GL_POINT_SIZE_MAX, 1);
    SHOW_GET(GL_POINT_FADE_THRESHOLD_SIZE, 1);
    SHOW_GET(GL_POINT_DISTANCE_ATTENUATION, 3);
}

int main(void)
{
    static const GLfloat att[3] = {0.5f, 0.25f, 0.125f};
    static const GLint iatt[3] = {2, 0, 1};
    GLfloat one = 7.5f;
    GLint ione = 3;
    begin_state_test();
    LOAD(pf_fn, glPointParameterf);
    LOAD(pf_fn, glPointParameterfARB);
    LOAD(pf_fn, glPointParameterfEXT);
    LOAD(pfv_fn, glPointParameterfv);
    LOAD(pfv_fn, glPointParameterfvARB);
    LOAD(pfv_fn, glPointParameterfvEXT);
    LOAD(pi_fn, glPointParameteri);
    LOAD(piv_fn, glPointParameteriv);
    show_points("defaults");

    glPointParameterf(GL_POINT_SIZE_MIN, 2.5f);
    glPointParameterfARB(GL_POINT_SIZE_MAX, 40.0f);
    glPointParameterfEXT(GL_POINT_FADE_THRESHOLD_SIZE, 0.0f);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
    show_error("set");
    show_points("set with f and fv");

    glPushAttrib(GL_POINT_BIT);
    glPointParameteri(GL_POINT_SIZE_MIN, 4);
    glPointParameteriv(GL_POINT_DISTANCE_ATTENUATION, iatt);
    glPointParameterfvARB(GL_POINT_SIZE_MAX, &one);
    glPointParameteriv(GL_POINT_FADE_THRESHOLD_SIZE, &ione);
    glPointParameterfvEXT(GL_POINT_SIZE_MIN, &one);
    show_error("set in the group");
    show_points("set with i, iv and the extension names");
    glPopAttrib();
    show_points("after glPopAttrib(GL_POINT_BIT)");

    glPointParameterf(GL_POINT_SIZE_MIN, -1.0f);
    show_error("negative minimum");
    glPointParameteri(GL_POINT_SIZE_MAX, -2);
    show_error("negative maximum");
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, -0.5f);
    show_error("negative threshold");
    glPointParameterf(GL_POINT_SIZE, 1.0f);
    show_error("not a point parameter");
    show_points("after the errors");

    SHOW_GET(GL_SAMPLE_BUFFERS, 1);
    SHOW_GET(GL_SAMPLES, 1);
    glEnable(GL_MULTISAMPLE);
    glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glEnable(GL_SAMPLE_ALPHA_TO_ONE);
    glEnable(GL_SAMPLE_COVERAGE);
    glEnable(GL_LINE_SMOOTH);
    glEnable(GL_POLYGON_SMOOTH);
    show_error("the enables");
    SHOW_ENABLED(GL_MULTISAMPLE);
    SHOW_ENABLED(GL_SAMPLE_ALPHA_TO_COVERAGE);
    SHOW_ENABLED(GL_SAMPLE_ALPHA_TO_ONE);
    SHOW_ENABLED(GL_SAMPLE_COVERAGE);
    SHOW_ENABLED(GL_LINE_SMOOTH);
    SHOW_ENABLED(GL_POLYGON_SMOOTH);
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    glHint(GL_POINT_SMOOTH_HINT, GL_FASTEST);
    show_error("hints");
    SHOW_GET(GL_LINE_SMOOTH_HINT, 1);
    SHOW_GET(GL_POINT_SMOOTH_HINT, 1);
    return end_state_test();
}
