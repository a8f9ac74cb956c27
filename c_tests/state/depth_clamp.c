/* GL_ARB_depth_clamp (and GL_NV_depth_clamp, the same enum): the
 * GL_DEPTH_CLAMP capability through glIsEnabled and glGet, the enable and
 * transform attribute groups (not the depth-buffer group), raster positions
 * beyond the near and far planes (kept, their depth clamped to the depth
 * range), and the depths clamped geometry leaves: a quad whose depth runs
 * from before the near plane to beyond the far one, lines and points beyond
 * them, under two depth ranges, reversed ones too. */
#include "../common.h"

#ifndef GL_DEPTH_CLAMP
#define GL_DEPTH_CLAMP 0x864F
#endif

/* Row y of the depth buffer (16 pixels), as floats to 4 decimals. */
static void read_depth_row(const char *name, int y)
{
    GLfloat v[16];
    int i;
    glReadPixels(0, y, 16, 1, GL_DEPTH_COMPONENT, GL_FLOAT, v);
    printf("%s", name);
    for (i = 0; i < 16; i++)
        print_approx(v[i]);
    printf("\n");
    show_error(name);
}

/* Row y of the depth buffer: which pixels were drawn over a clear to 1
 * ('x'), which kept it ('-'). */
static void read_drawn_row(const char *name, int y)
{
    GLfloat v[16];
    int i;
    glReadPixels(0, y, 16, 1, GL_DEPTH_COMPONENT, GL_FLOAT, v);
    printf("%s ", name);
    for (i = 0; i < 16; i++)
        putchar(v[i] < 1.0f ? 'x' : '-');
    printf("\n");
    show_error(name);
}

/* A quad over row y whose NDC depth runs from +2.7 at the left edge to
 * -2.7 at the right one (depth test GL_ALWAYS, over a cleared buffer).
 * Pixel centres then fall on depths that print to 4 decimals without
 * ties. */
static void depth_ramp(int y)
{
    glClear(GL_DEPTH_BUFFER_BIT);
    glBegin(GL_QUADS);
    glVertex3f(-1.0f, (y - 8) / 8.0f, 2.7f);
    glVertex3f(1.0f, (y - 8) / 8.0f, -2.7f);
    glVertex3f(1.0f, (y - 7) / 8.0f, -2.7f);
    glVertex3f(-1.0f, (y - 7) / 8.0f, 2.7f);
    glEnd();
}

static void show_raster(const char *name, GLfloat z)
{
    GLint valid;
    GLfloat pos[4];
    glRasterPos3f(0.0f, 0.0f, z);
    glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
    printf("%s.valid %d\n", name, valid);
    printf("%s.z", name);
    print_approx(pos[2]);
    printf("\n");
    show_error(name);
}

int main(void)
{
    begin_state_test();
    show_error("start");

    SHOW_ENABLED(GL_DEPTH_CLAMP);
    SHOW_GET(GL_DEPTH_CLAMP, 1);
    glEnable(GL_DEPTH_CLAMP);
    show_error("enable");
    SHOW_ENABLED(GL_DEPTH_CLAMP);
    SHOW_GET(GL_DEPTH_CLAMP, 1);

    /* Attribute groups: enable and transform hold it, depth-buffer not. */
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_DEPTH_CLAMP);
    glPopAttrib();
    show_enabled("pop.GL_ENABLE_BIT", GL_DEPTH_CLAMP);
    glPushAttrib(GL_TRANSFORM_BIT);
    glDisable(GL_DEPTH_CLAMP);
    glPopAttrib();
    show_enabled("pop.GL_TRANSFORM_BIT", GL_DEPTH_CLAMP);
    glPushAttrib(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_DEPTH_CLAMP);
    glPopAttrib();
    show_enabled("pop.GL_DEPTH_BUFFER_BIT", GL_DEPTH_CLAMP);
    glEnable(GL_DEPTH_CLAMP);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glDisable(GL_DEPTH_CLAMP);
    glPopAttrib();
    show_enabled("pop.GL_COLOR_BUFFER_BIT", GL_DEPTH_CLAMP);

    /* Errors: in glBegin/glEnd. */
    glBegin(GL_POINTS);
    glEnable(GL_DEPTH_CLAMP);
    glEnd();
    show_error("enable.in_begin");

    /* Raster positions (identity matrices: the view volume is the cube). */
    glDisable(GL_DEPTH_CLAMP);
    show_raster("raster.off.far", 2.0f);
    show_raster("raster.off.near", -2.0f);
    show_raster("raster.off.inside", 0.5f);
    glEnable(GL_DEPTH_CLAMP);
    show_raster("raster.on.far", 2.0f);
    show_raster("raster.on.near", -2.0f);
    show_raster("raster.on.inside", 0.5f);
    glDepthRange(0.25, 0.75);
    show_raster("raster.on.range.far", 2.0f);
    show_raster("raster.on.range.near", -2.0f);
    show_raster("raster.on.range.inside", 0.5f);
    glDepthRange(0.75, 0.25);
    show_raster("raster.on.reversed.far", 2.0f);
    show_raster("raster.on.reversed.near", -2.0f);
    glDepthRange(0.0, 1.0);
    glRasterPos4f(0.0f, 0.0f, 0.0f, -1.0f);
    show_raster("raster.on.behind_eye", 0.0f);
    glRasterPos4f(0.0f, 0.0f, 0.5f, -1.0f);
    {
        GLint valid;
        glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
        printf("raster.on.w_negative.valid %d\n", valid);
    }

    /* Depths geometry leaves. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glDisable(GL_DEPTH_CLAMP);
    /* Without clamping the quad is clipped at both planes (which pixels
     * remain, not their depths: those of clipped polygons are the
     * rasterizer's rounding). */
    depth_ramp(2);
    read_drawn_row("ramp.off", 2);
    glEnable(GL_DEPTH_CLAMP);
    depth_ramp(3);
    read_depth_row("ramp.on", 3);
    glDepthRange(0.25, 0.75);
    depth_ramp(4);
    read_depth_row("ramp.on.range", 4);
    glDepthRange(0.75, 0.25);
    depth_ramp(5);
    read_depth_row("ramp.on.reversed", 5);
    glDepthRange(0.0, 1.0);
    /* GL_LESS against the clamped depths: a flat quad at NDC z = 2 (beyond
     * far, clamped to 1) fails against a cleared 1.0; GL_LEQUAL passes. */
    glDepthFunc(GL_LESS);
    glClear(GL_DEPTH_BUFFER_BIT);
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    glClearDepth(1.0);
    glBegin(GL_QUADS);
    glVertex3f(-1.0f, -1.0f, -2.0f);
    glVertex3f(1.0f, -1.0f, -2.0f);
    glVertex3f(1.0f, 1.0f, -2.0f);
    glVertex3f(-1.0f, 1.0f, -2.0f);
    glEnd();
    read_depth_row("flat.near.less", 8);
    /* Lines and points beyond the planes, over depths of 0.5. */
    glDepthFunc(GL_ALWAYS);
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    glBegin(GL_LINES);
    glVertex3f(-2.0f, (10 - 8 + 0.5f) / 8.0f, -10.6f);
    glVertex3f(0.95f, (10 - 8 + 0.5f) / 8.0f, 5.035f);
    glEnd();
    read_depth_row("line.on", 10);
    glBegin(GL_POINTS);
    glVertex3f((0.5f - 8) / 8.0f, (12 - 8 + 0.5f) / 8.0f, 4.0f);
    glVertex3f((3.5f - 8) / 8.0f, (12 - 8 + 0.5f) / 8.0f, -4.0f);
    glVertex3f((6.5f - 8) / 8.0f, (12 - 8 + 0.5f) / 8.0f, 0.5f);
    glEnd();
    read_depth_row("points.on", 12);
    /* A pixel rectangle at a raster position beyond far: its fragments'
     * depths are clamped too. (With a depth range other than [0, 1] Mesa
     * clamps them to [0, 1], the range it draws pixel rectangles with;
     * softgl to the current range, as the depth test's clamp says.) */
    {
        static const GLubyte red[4 * 4] = {255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255};
        glRasterPos3f(0.0f, 0.5f, 3.0f);
        glDrawPixels(4, 1, GL_RGBA, GL_UNSIGNED_BYTE, red);
        read_depth_row("drawpixels.on", 12);
    }
    glDisable(GL_DEPTH_CLAMP);
    glClear(GL_DEPTH_BUFFER_BIT);
    glBegin(GL_POINTS);
    glVertex3f((0.5f - 8) / 8.0f, (12 - 8 + 0.5f) / 8.0f, -0.5f);
    glVertex3f((3.5f - 8) / 8.0f, (12 - 8 + 0.5f) / 8.0f, -4.0f);
    glEnd();
    read_depth_row("points.off", 12);
    glClearDepth(1.0);
    return end_state_test();
}
