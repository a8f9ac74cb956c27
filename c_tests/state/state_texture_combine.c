/* The GL_COMBINE environment's state (GL 1.3, ARB_texture_env_combine and
 * _dot3): every parameter's default, set and read back through
 * glGetTexEnviv and glGetTexEnvfv; what GL_TEXTURE_BIT saves; display
 * lists; and the errors: functions a half does not take (DOT3 for alpha),
 * bad sources and operands (GL_SRC_COLOR for alpha), GL_TEXTUREn of a unit
 * that does not exist, scales other than 1, 2 and 4. */
#include "../common.h"

static const GLenum names[] = {
    GL_TEXTURE_ENV_MODE, GL_COMBINE_RGB,     GL_COMBINE_ALPHA,   GL_SOURCE0_RGB,     GL_SOURCE1_RGB,
    GL_SOURCE2_RGB,      GL_SOURCE0_ALPHA,   GL_SOURCE1_ALPHA,   GL_SOURCE2_ALPHA,   GL_OPERAND0_RGB,
    GL_OPERAND1_RGB,     GL_OPERAND2_RGB,    GL_OPERAND0_ALPHA,  GL_OPERAND1_ALPHA,  GL_OPERAND2_ALPHA,
    GL_RGB_SCALE,        GL_ALPHA_SCALE,
};

static void show_env(const char *when)
{
    unsigned k;
    printf("-- %s\n", when);
    for (k = 0; k < sizeof names / sizeof names[0]; k++) {
        GLint i = -1;
        GLfloat f = -1;
        glGetTexEnviv(GL_TEXTURE_ENV, names[k], &i);
        glGetTexEnvfv(GL_TEXTURE_ENV, names[k], &f);
        printf("%#06x i %d f %g\n", names[k], i, f);
    }
    show_error("reading");
}

static void set(GLenum pname, GLenum value)
{
    glTexEnvi(GL_TEXTURE_ENV, pname, (GLint)value);
}

static void set_all(void)
{
    set(GL_TEXTURE_ENV_MODE, GL_COMBINE);
    set(GL_COMBINE_RGB, GL_DOT3_RGBA);
    set(GL_COMBINE_ALPHA, GL_ADD_SIGNED);
    set(GL_SOURCE0_RGB, GL_CONSTANT);
    set(GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
    set(GL_SOURCE2_RGB, GL_TEXTURE0);
    set(GL_SOURCE0_ALPHA, GL_PREVIOUS);
    set(GL_SOURCE1_ALPHA, GL_TEXTURE);
    set(GL_SOURCE2_ALPHA, GL_PRIMARY_COLOR);
    set(GL_OPERAND0_RGB, GL_ONE_MINUS_SRC_COLOR);
    set(GL_OPERAND1_RGB, GL_SRC_ALPHA);
    set(GL_OPERAND2_RGB, GL_ONE_MINUS_SRC_ALPHA);
    set(GL_OPERAND0_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    set(GL_OPERAND1_ALPHA, GL_SRC_ALPHA);
    set(GL_OPERAND2_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 4.0f);
    glTexEnvi(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 2);
}

int main(void)
{
    static const GLfloat two = 2.0f;
    GLint units = 0;
    begin_state_test();
    show_env("defaults");
    set_all();
    show_env("set");

    set(GL_COMBINE_ALPHA, GL_DOT3_RGB);
    show_error("GL_COMBINE_ALPHA GL_DOT3_RGB");
    set(GL_COMBINE_RGB, GL_DECAL);
    show_error("GL_COMBINE_RGB GL_DECAL");
    set(GL_SOURCE1_RGB, GL_DEPTH_TEST);
    show_error("GL_SOURCE1_RGB GL_DEPTH_TEST");
    glGetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
    set(GL_SOURCE0_ALPHA, GL_TEXTURE0 + (GLenum)units);
    show_error("GL_SOURCE0_ALPHA past the last unit");
    set(GL_OPERAND1_ALPHA, GL_SRC_COLOR);
    show_error("GL_OPERAND1_ALPHA GL_SRC_COLOR");
    set(GL_OPERAND2_RGB, GL_ZERO);
    show_error("GL_OPERAND2_RGB GL_ZERO");
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3.0f);
    show_error("GL_RGB_SCALE 3");
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 0.5f);
    show_error("GL_ALPHA_SCALE 0.5");
    show_env("after the errors (unchanged)");

    glPushAttrib(GL_TEXTURE_BIT);
    set(GL_TEXTURE_ENV_MODE, GL_MODULATE);
    set(GL_COMBINE_RGB, GL_REPLACE);
    set(GL_SOURCE2_ALPHA, GL_CONSTANT);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
    glPopAttrib();
    show_env("GL_TEXTURE_BIT popped");

    glNewList(1, GL_COMPILE);
    set(GL_COMBINE_RGB, GL_INTERPOLATE);
    set(GL_OPERAND0_ALPHA, GL_SRC_ALPHA);
    glTexEnvfv(GL_TEXTURE_ENV, GL_ALPHA_SCALE, &two);
    glEndList();
    set(GL_COMBINE_RGB, GL_SUBTRACT);
    show_env("after compiling a list");
    glCallList(1);
    show_env("after calling it");
    return end_state_test();
}
