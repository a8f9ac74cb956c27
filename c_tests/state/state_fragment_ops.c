/* The alpha test, blending and fog: defaults, values set (with the clamping
 * GL does), every query type, and what glPushAttrib/glPopAttrib save:
 * GL_COLOR_BUFFER_BIT holds the alpha function, blend factors, equation and
 * colour and the GL_ALPHA_TEST and GL_BLEND enables, GL_FOG_BIT the fog
 * parameters and GL_FOG, GL_ENABLE_BIT the three enables. */
#include "../common.h"

#ifndef GL_BLEND_DST_RGB
#define GL_BLEND_DST_RGB 0x80C8
#define GL_BLEND_SRC_RGB 0x80C9
#define GL_BLEND_DST_ALPHA 0x80CA
#define GL_BLEND_SRC_ALPHA 0x80CB
#endif

static void show_all(const char *when)
{
    printf("-- %s\n", when);
    SHOW_ENABLED(GL_ALPHA_TEST);
    SHOW_ENABLED(GL_BLEND);
    SHOW_ENABLED(GL_FOG);
    SHOW_ENABLED(GL_DITHER);
    SHOW_GET(GL_ALPHA_TEST, 1);
    SHOW_GET(GL_BLEND, 1);
    SHOW_GET(GL_FOG, 1);
    SHOW_GET(GL_ALPHA_TEST_FUNC, 1);
    SHOW_GET(GL_ALPHA_TEST_REF, 1);
    SHOW_GET(GL_BLEND_SRC, 1);
    SHOW_GET(GL_BLEND_DST, 1);
    SHOW_GET(GL_BLEND_SRC_RGB, 1);
    SHOW_GET(GL_BLEND_DST_RGB, 1);
    SHOW_GET(GL_BLEND_SRC_ALPHA, 1);
    SHOW_GET(GL_BLEND_DST_ALPHA, 1);
    SHOW_GET(GL_BLEND_EQUATION, 1);
    SHOW_GET(GL_BLEND_COLOR, 4);
    SHOW_GET(GL_FOG_MODE, 1);
    SHOW_GET(GL_FOG_DENSITY, 1);
    SHOW_GET(GL_FOG_START, 1);
    SHOW_GET(GL_FOG_END, 1);
    SHOW_GET(GL_FOG_COLOR, 4);
    SHOW_GET(GL_FOG_HINT, 1);
}

static void set_all(void)
{
    static const GLfloat fog_color[4] = {0.25f, 1.5f, -0.5f, 0.75f};
    glEnable(GL_ALPHA_TEST);
    glEnable(GL_BLEND);
    glEnable(GL_FOG);
    glAlphaFunc(GL_GEQUAL, 0.3f);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
    glBlendColor(0.2f, 0.4f, 1.25f, -0.5f);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_DENSITY, 0.35f);
    glFogf(GL_FOG_START, 2.5f);
    glFogi(GL_FOG_END, 12);
    glFogfv(GL_FOG_COLOR, fog_color);
    glHint(GL_FOG_HINT, GL_NICEST);
}

int main(void)
{
    static const GLint fog_icolor[4] = {0x7fffffff, 0x40000000, 0, -0x40000000};
    static const GLint fog_imode[1] = {GL_EXP2};
    static const GLfloat fog_color2[4] = {0.9f, 0.8f, 0.7f, 0.6f};
    begin_state_test();
    show_all("defaults");
    set_all();
    show_all("set");
    glAlphaFunc(GL_LESS, 1.5f); /* clamped */
    SHOW_GET(GL_ALPHA_TEST_REF, 1);
    glAlphaFunc(GL_LESS, -0.5f);
    SHOW_GET(GL_ALPHA_TEST_REF, 1);
    glFogiv(GL_FOG_COLOR, fog_icolor);
    SHOW_GET(GL_FOG_COLOR, 4);
    glFogiv(GL_FOG_MODE, fog_imode);
    SHOW_GET(GL_FOG_MODE, 1);
    glFogf(GL_FOG_START, -4.0f); /* start and end are not clamped */
    glFogf(GL_FOG_END, -1.0f);
    SHOW_GET(GL_FOG_START, 1);
    SHOW_GET(GL_FOG_END, 1);
    glFogf(GL_FOG_DENSITY, -1.0f);
    show_error("glFogf(GL_FOG_DENSITY,-1)");
    SHOW_GET(GL_FOG_DENSITY, 1);
    glBlendFunc(GL_ONE, GL_FOG);
    show_error("glBlendFunc(GL_ONE,GL_FOG)");
    SHOW_GET(GL_BLEND_SRC, 1);

    /* Back to the set values, then push and change everything. */
    set_all();
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_FOG);
    glAlphaFunc(GL_NEVER, 0.9f);
    glBlendFunc(GL_ZERO, GL_DST_COLOR);
    glBlendEquation(GL_MAX);
    glBlendColor(1, 1, 1, 1);
    glFogi(GL_FOG_MODE, GL_EXP);
    glPopAttrib();
    show_all("GL_COLOR_BUFFER_BIT popped (fog stays changed)");

    set_all();
    glPushAttrib(GL_FOG_BIT);
    glDisable(GL_FOG);
    glDisable(GL_BLEND);
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 2.0f);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 1.0f);
    glBlendFunc(GL_ONE, GL_ONE);
    glPopAttrib();
    show_all("GL_FOG_BIT popped (blending stays changed)");

    set_all();
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_FOG);
    glDisable(GL_DITHER);
    glAlphaFunc(GL_LESS, 0.1f);
    glPopAttrib();
    show_all("GL_ENABLE_BIT popped (the alpha function stays changed)");

    /* The commands compile into display lists and run when called. */
    glNewList(1, GL_COMPILE);
    glAlphaFunc(GL_NOTEQUAL, 0.25f);
    glBlendFunc(GL_DST_COLOR, GL_ZERO);
    glBlendEquation(GL_MIN);
    glBlendColor(0.1f, 0.2f, 0.3f, 0.4f);
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.75f);
    glFogfv(GL_FOG_COLOR, fog_color2);
    glEndList();
    show_all("after compiling a list (nothing changed yet)");
    glCallList(1);
    show_all("after calling it");
    return end_state_test();
}
