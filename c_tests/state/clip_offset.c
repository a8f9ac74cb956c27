/* User clip planes (GL 1.5 §2.12) and polygon offset (§3.5.5) as state:
 * defaults; glClipPlane under modelviews that are not the identity (the
 * equation is stored in eye coordinates: transformed by the inverse of the
 * modelview current at the call, also when the call comes from a display
 * list); glGetClipPlane; the enables and their glGet forms; polygon offset
 * values; the errors; and which attribute groups save what
 * (GL_TRANSFORM_BIT: equations and enables; GL_ENABLE_BIT: enables only;
 * GL_POLYGON_BIT: the offset values and enables); the raster position is
 * made invalid by an enabled plane it is outside of. */
#include "../common.h"

static void show_plane(const char *what, GLenum plane)
{
    GLdouble eq[4] = {-999, -999, -999, -999};
    int i;
    glGetClipPlane(plane, eq);
    printf("%s.plane%d", what, (int)(plane - GL_CLIP_PLANE0));
    for (i = 0; i < 4; i++)
        print_approx(eq[i]);
    printf("\n");
    show_error(what);
}

static void show_offset(const char *what)
{
    printf("%s\n", what);
    SHOW_GET(GL_POLYGON_OFFSET_FACTOR, 1);
    SHOW_GET(GL_POLYGON_OFFSET_UNITS, 1);
    SHOW_ENABLED(GL_POLYGON_OFFSET_FILL);
    SHOW_ENABLED(GL_POLYGON_OFFSET_LINE);
    SHOW_ENABLED(GL_POLYGON_OFFSET_POINT);
}

int main(void)
{
    static const GLdouble a[4] = {1, 2, 3, 4};
    static const GLdouble b[4] = {-0.5, 0.25, 1, -2};
    static const GLdouble c[4] = {0, 1, 0, 0.5};
    GLuint list;
    int i;
    begin_state_test();

    /* Defaults. */
    SHOW_GET(GL_MAX_CLIP_PLANES, 1);
    for (i = 0; i < 8; i++) {
        show_plane("default", GL_CLIP_PLANE0 + i);
        show_enabled("default.GL_CLIP_PLANEi", GL_CLIP_PLANE0 + i);
    }
    show_offset("default");

    /* The raster position is clipped by enabled planes too. */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    {
        static const GLdouble right_half[4] = {1, 0, 0, 0};
        glClipPlane(GL_CLIP_PLANE2, right_half);
        glEnable(GL_CLIP_PLANE2);
        glRasterPos2f(0.5f, 0.25f);
        SHOW_GET(GL_CURRENT_RASTER_POSITION_VALID, 1);
        glRasterPos2f(-0.5f, 0.25f);
        SHOW_GET(GL_CURRENT_RASTER_POSITION_VALID, 1);
        glDisable(GL_CLIP_PLANE2);
        glRasterPos2f(-0.5f, 0.25f);
        SHOW_GET(GL_CURRENT_RASTER_POSITION_VALID, 1);
    }

    /* Under the identity, then under a translation, rotation and scale. */
    glLoadIdentity();
    glClipPlane(GL_CLIP_PLANE0, a);
    show_plane("identity", GL_CLIP_PLANE0);
    glTranslatef(1, -2, 3);
    glClipPlane(GL_CLIP_PLANE1, a);
    show_plane("translated", GL_CLIP_PLANE1);
    glRotatef(30, 0, 0, 1);
    glClipPlane(GL_CLIP_PLANE2, b);
    show_plane("rotated", GL_CLIP_PLANE2);
    glScalef(2, 0.5f, 4);
    glClipPlane(GL_CLIP_PLANE5, b);
    show_plane("scaled", GL_CLIP_PLANE5);
    /* Changing the modelview afterwards does not move a stored plane. */
    glLoadIdentity();
    show_plane("after", GL_CLIP_PLANE5);
    /* A projection matrix plays no part. */
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1, 1, -1, 1, 1, 10);
    glClipPlane(GL_CLIP_PLANE3, c);
    show_plane("projection", GL_CLIP_PLANE3);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);

    /* From a display list: the modelview at execution, not at compilation. */
    list = glGenLists(1);
    glLoadIdentity();
    glNewList(list, GL_COMPILE);
    glClipPlane(GL_CLIP_PLANE4, c);
    glPolygonOffset(3, 7);
    glEndList();
    show_plane("compiled", GL_CLIP_PLANE4);
    show_offset("compiled");
    glTranslatef(0, 10, 0);
    glCallList(list);
    show_plane("called", GL_CLIP_PLANE4);
    show_offset("called");
    glLoadIdentity();

    /* Enables, through glIsEnabled and glGet. */
    glEnable(GL_CLIP_PLANE2);
    glEnable(GL_CLIP_PLANE5);
    glEnable(GL_CLIP_PLANE0 + 7);
    for (i = 0; i < 8; i++)
        show_enabled("enabled.GL_CLIP_PLANEi", GL_CLIP_PLANE0 + i);
    SHOW_GET(GL_CLIP_PLANE2, 1);
    SHOW_GET(GL_CLIP_PLANE3, 1);
    glDisable(GL_CLIP_PLANE2);
    glDisable(GL_CLIP_PLANE0 + 7);
    SHOW_ENABLED(GL_CLIP_PLANE2);
    /* Planes 6 and 7 (Mesa has 8) have no names in GL 1.x headers. */
    glClipPlane(GL_CLIP_PLANE0 + 7, b);
    show_plane("last", GL_CLIP_PLANE0 + 7);

    /* Polygon offset values: any float is accepted. */
    glPolygonOffset(-1.5f, 2.25f);
    show_offset("negative");
    glPolygonOffset(1e6f, -1e-3f);
    show_offset("extreme");
    glEnable(GL_POLYGON_OFFSET_FILL);
    glEnable(GL_POLYGON_OFFSET_POINT);
    show_offset("enabled");
    SHOW_GET(GL_POLYGON_OFFSET_FILL, 1);
    SHOW_GET(GL_POLYGON_OFFSET_LINE, 1);

    /* Errors. */
    glClipPlane(GL_CLIP_PLANE0 + 8, a);
    show_error("glClipPlane(GL_CLIP_PLANE0+8)");
    glClipPlane(GL_CLIP_PLANE0 - 1, a);
    show_error("glClipPlane(GL_CLIP_PLANE0-1)");
    glClipPlane(0, a);
    show_error("glClipPlane(0)");
    {
        GLdouble eq[4] = {-999, -999, -999, -999};
        glGetClipPlane(GL_CLIP_PLANE0 + 8, eq);
        show_error("glGetClipPlane(GL_CLIP_PLANE0+8)");
        printf("unwritten %g\n", eq[0]);
    }
    glEnable(GL_CLIP_PLANE0 + 8);
    show_error("glEnable(GL_CLIP_PLANE0+8)");
    glBegin(GL_POINTS);
    glClipPlane(GL_CLIP_PLANE0, b);
    glEnd();
    show_error("glClipPlane inside glBegin");
    show_plane("inside", GL_CLIP_PLANE0);
    glBegin(GL_POINTS);
    glPolygonOffset(9, 9);
    glEnd();
    show_error("glPolygonOffset inside glBegin");
    glBegin(GL_POINTS);
    {
        GLdouble eq[4];
        glGetClipPlane(GL_CLIP_PLANE0, eq);
    }
    glEnd();
    show_error("glGetClipPlane inside glBegin");
    show_offset("inside");

    /* Attribute groups. State "A": */
    glLoadIdentity();
    glClipPlane(GL_CLIP_PLANE1, a);
    glEnable(GL_CLIP_PLANE1);
    glDisable(GL_CLIP_PLANE5);
    glPolygonOffset(1, 2);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glDisable(GL_POLYGON_OFFSET_FILL);
    {
        static const GLbitfield masks[4] = {GL_TRANSFORM_BIT, GL_ENABLE_BIT, GL_POLYGON_BIT, GL_ALL_ATTRIB_BITS};
        static const char *names[4] = {"GL_TRANSFORM_BIT", "GL_ENABLE_BIT", "GL_POLYGON_BIT", "GL_ALL_ATTRIB_BITS"};
        int m;
        for (m = 0; m < 4; m++) {
            char what[64];
            glPushAttrib(masks[m]);
            /* State "B": */
            glTranslatef(0, 0, 5);
            glClipPlane(GL_CLIP_PLANE1, b);
            glLoadIdentity();
            glDisable(GL_CLIP_PLANE1);
            glEnable(GL_CLIP_PLANE5);
            glPolygonOffset(-4, -8);
            glDisable(GL_POLYGON_OFFSET_LINE);
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPopAttrib();
            snprintf(what, sizeof what, "%s", names[m]);
            show_plane(what, GL_CLIP_PLANE1);
            show_enabled(what, GL_CLIP_PLANE1);
            show_enabled(what, GL_CLIP_PLANE5);
            show_offset(what);
            /* Back to "A". */
            glClipPlane(GL_CLIP_PLANE1, a);
            glEnable(GL_CLIP_PLANE1);
            glDisable(GL_CLIP_PLANE5);
            glPolygonOffset(1, 2);
            glEnable(GL_POLYGON_OFFSET_LINE);
            glDisable(GL_POLYGON_OFFSET_FILL);
        }
    }

    /* A singular modelview. */
    glLoadIdentity();
    glScalef(0, 1, 1);
    glClipPlane(GL_CLIP_PLANE0, a);
    show_plane("singular", GL_CLIP_PLANE0);
    glLoadIdentity();
    return end_state_test();
}
