/* GL 1.4's fog coordinate and secondary colour (EXT_fog_coord,
 * EXT_secondary_color): the current values each glFogCoord and
 * glSecondaryColor variant sets (integer colours normalised), the
 * GL_FOG_COORDINATE_SOURCE and GL_COLOR_SUM state, GL_CURRENT_BIT, the
 * two arrays' state and glPushClientAttrib, display lists, and the errors:
 * a bad source, bad array sizes, types and strides. (Mesa 22.3 restores
 * neither the source nor GL_COLOR_SUM on popping GL_FOG_BIT or
 * GL_ENABLE_BIT, where the spec's state tables put them, and keeps what an
 * erroneous gl*Pointer call names; the unit tests of src/gl/attrib_stack.rs
 * cover the two bits.) */
#define GL_GLEXT_PROTOTYPES
#include "../common.h"
#include <GL/glext.h>

static void show_current(const char *when)
{
    printf("-- %s\n", when);
    SHOW_GET(GL_CURRENT_FOG_COORDINATE, 1);
    SHOW_GET_APPROX(GL_CURRENT_SECONDARY_COLOR, 4);
}

static void show_fog(const char *when)
{
    printf("-- %s\n", when);
    SHOW_GET(GL_FOG_COORDINATE_SOURCE, 1);
    SHOW_ENABLED(GL_COLOR_SUM);
    SHOW_GET(GL_COLOR_SUM, 1);
    SHOW_ENABLED(GL_FOG);
}

static void show_arrays(const char *when)
{
    GLvoid *p = NULL;
    printf("-- %s\n", when);
    SHOW_ENABLED(GL_SECONDARY_COLOR_ARRAY);
    SHOW_GET(GL_SECONDARY_COLOR_ARRAY_SIZE, 1);
    SHOW_GET(GL_SECONDARY_COLOR_ARRAY_TYPE, 1);
    SHOW_GET(GL_SECONDARY_COLOR_ARRAY_STRIDE, 1);
    SHOW_GET(GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, 1);
    glGetPointerv(GL_SECONDARY_COLOR_ARRAY_POINTER, &p);
    printf("GL_SECONDARY_COLOR_ARRAY_POINTER set %d\n", p != NULL);
    SHOW_ENABLED(GL_FOG_COORDINATE_ARRAY);
    SHOW_GET(GL_FOG_COORDINATE_ARRAY_TYPE, 1);
    SHOW_GET(GL_FOG_COORDINATE_ARRAY_STRIDE, 1);
    SHOW_GET(GL_FOG_COORDINATE_ARRAY_BUFFER_BINDING, 1);
    p = NULL;
    glGetPointerv(GL_FOG_COORDINATE_ARRAY_POINTER, &p);
    printf("GL_FOG_COORDINATE_ARRAY_POINTER set %d\n", p != NULL);
}

int main(void)
{
    static const GLbyte b3[3] = {127, -128, 64};
    static const GLshort s3[3] = {32767, 0, -16384};
    static const GLint i3[3] = {0x7fffffff, 0x40000000, 0};
    static const GLubyte ub3[3] = {255, 128, 0};
    static const GLushort us3[3] = {0, 65535, 32768};
    static const GLuint ui3[3] = {0xffffffffu, 0x80000000u, 0};
    static const GLfloat f3[3] = {0.25f, 1.5f, -0.5f};
    static const GLdouble d3[3] = {0.125, 0.5, 0.75};
    static const GLfloat ff = 7.5f;
    static const GLdouble fd = -2.25;
    static GLfloat data[16];
    begin_state_test();
    show_current("defaults");
    show_fog("defaults");
    show_arrays("defaults");

    glSecondaryColor3b(127, -128, 64);
    show_current("glSecondaryColor3b");
    glSecondaryColor3bv(b3);
    show_current("glSecondaryColor3bv");
    glSecondaryColor3sv(s3);
    show_current("glSecondaryColor3sv");
    glSecondaryColor3iv(i3);
    show_current("glSecondaryColor3iv");
    glSecondaryColor3ubv(ub3);
    show_current("glSecondaryColor3ubv");
    glSecondaryColor3usv(us3);
    show_current("glSecondaryColor3usv");
    glSecondaryColor3uiv(ui3);
    show_current("glSecondaryColor3uiv");
    glSecondaryColor3dv(d3);
    show_current("glSecondaryColor3dv");
    glSecondaryColor3fvEXT(f3); /* not clamped when set */
    glFogCoordf(3.0f);
    show_current("glSecondaryColor3fvEXT, glFogCoordf");
    glFogCoordfv(&ff);
    show_current("glFogCoordfv");
    glFogCoorddEXT(-1.5);
    show_current("glFogCoorddEXT");
    glFogCoorddv(&fd);
    show_current("glFogCoorddv");
    glBegin(GL_POINTS); /* both are legal between glBegin and glEnd */
    glFogCoordfEXT(4.0f);
    glSecondaryColor3f(0.5f, 0.25f, 1.0f);
    glEnd();
    show_error("glFogCoord and glSecondaryColor inside glBegin/glEnd");
    show_current("set inside glBegin/glEnd");

    glPushAttrib(GL_CURRENT_BIT);
    glFogCoordf(9.0f);
    glSecondaryColor3f(0, 0, 0);
    glPopAttrib();
    show_current("GL_CURRENT_BIT popped");

    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glEnable(GL_COLOR_SUM);
    show_fog("source GL_FOG_COORDINATE, GL_COLOR_SUM on");
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_LESS);
    show_error("glFogi(GL_FOG_COORDINATE_SOURCE, GL_LESS)");
    glFogf(GL_FOG_COORDINATE_SOURCE, (GLfloat)GL_FRAGMENT_DEPTH);
    show_fog("glFogf back to GL_FRAGMENT_DEPTH");
    glDisable(GL_COLOR_SUM);

    glNewList(1, GL_COMPILE);
    glFogCoordf(11.0f);
    glSecondaryColor3ub(0, 255, 0);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glEndList();
    show_current("after compiling a list (nothing changed yet)");
    glCallList(1);
    show_current("after calling it");
    show_fog("after calling it");

    glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 8, data);
    glFogCoordPointer(GL_DOUBLE, 16, data + 4);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glEnableClientState(GL_FOG_COORDINATE_ARRAY);
    show_arrays("pointers set, arrays enabled");
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glSecondaryColorPointerEXT(3, GL_FLOAT, 0, data + 8);
    glFogCoordPointerEXT(GL_FLOAT, 4, data + 8);
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDisableClientState(GL_FOG_COORDINATE_ARRAY);
    glPopClientAttrib();
    show_arrays("GL_CLIENT_VERTEX_ARRAY_BIT popped");
    glInterleavedArrays(GL_V3F, 0, data);
    show_arrays("glInterleavedArrays leaves both");

    glSecondaryColorPointer(2, GL_FLOAT, 0, data);
    show_error("glSecondaryColorPointer size 2");
    glSecondaryColorPointer(3, GL_FLOAT, -4, data);
    show_error("glSecondaryColorPointer stride -4");
    glFogCoordPointer(GL_INT, 0, data);
    show_error("glFogCoordPointer(GL_INT)");
    glFogCoordPointer(GL_FLOAT, -1, data);
    show_error("glFogCoordPointer stride -1");
    return end_state_test();
}
