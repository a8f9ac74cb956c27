/* Per-face stencil state: GL_ATI_separate_stencil (glStencilFuncSeparateATI,
 * glStencilOpSeparateATI) and GL_EXT_stencil_two_side (glActiveStencilFaceEXT,
 * GL_STENCIL_TEST_TWO_SIDE_EXT): defaults, values set, which face the
 * one-face commands and queries reach, the error rows, what glPushAttrib
 * saves, and the stencil values front and back faces, lines and points
 * leave, read back with glReadPixels(GL_STENCIL_INDEX). */
#define GL_GLEXT_PROTOTYPES 1
#include "../common.h"

#ifndef GL_INCR_WRAP
#define GL_INCR_WRAP 0x8507
#define GL_DECR_WRAP 0x8508
#endif
#define TWO_SIDE 0x8910
#define ACTIVE_FACE 0x8911
#define BACK_FUNC 0x8800
#define BACK_FAIL 0x8801
#define BACK_PASS_DEPTH_FAIL 0x8802
#define BACK_PASS_DEPTH_PASS 0x8803
#define BACK_REF 0x8CA3
#define BACK_VALUE_MASK 0x8CA4
#define BACK_WRITEMASK 0x8CA5

/* Extension functions, from OSMesaGetProcAddress (Mesa's libOSMesa does not
 * export them). */
static void (*StencilFuncSeparateATI)(GLenum frontfunc, GLenum backfunc, GLint ref, GLuint mask);
static void (*StencilOpSeparateATI)(GLenum face, GLenum sfail, GLenum dpfail, GLenum dppass);
static void (*ActiveStencilFaceEXT)(GLenum face);
#define glStencilFuncSeparateATI StencilFuncSeparateATI
#define glStencilOpSeparateATI StencilOpSeparateATI
#define glActiveStencilFaceEXT ActiveStencilFaceEXT

static void show_all(const char *when)
{
    printf("-- %s\n", when);
    show_enabled("GL_STENCIL_TEST_TWO_SIDE_EXT", TWO_SIDE);
    show_get("GL_STENCIL_TEST_TWO_SIDE_EXT", TWO_SIDE, 1);
    show_get("GL_ACTIVE_STENCIL_FACE_EXT", ACTIVE_FACE, 1);
    SHOW_GET(GL_STENCIL_FUNC, 1);
    SHOW_GET(GL_STENCIL_REF, 1);
    SHOW_GET(GL_STENCIL_VALUE_MASK, 1);
    SHOW_GET(GL_STENCIL_WRITEMASK, 1);
    SHOW_GET(GL_STENCIL_FAIL, 1);
    SHOW_GET(GL_STENCIL_PASS_DEPTH_FAIL, 1);
    SHOW_GET(GL_STENCIL_PASS_DEPTH_PASS, 1);
    show_get("GL_STENCIL_BACK_FUNC", BACK_FUNC, 1);
    show_get("GL_STENCIL_BACK_REF", BACK_REF, 1);
    show_get("GL_STENCIL_BACK_VALUE_MASK", BACK_VALUE_MASK, 1);
    show_get("GL_STENCIL_BACK_WRITEMASK", BACK_WRITEMASK, 1);
    show_get("GL_STENCIL_BACK_FAIL", BACK_FAIL, 1);
    show_get("GL_STENCIL_BACK_PASS_DEPTH_FAIL", BACK_PASS_DEPTH_FAIL, 1);
    show_get("GL_STENCIL_BACK_PASS_DEPTH_PASS", BACK_PASS_DEPTH_PASS, 1);
}

/* The first 16 stencil values of row y, as "kind case values". */
static void show_stencil_row(const char *kind, const char *name, int y)
{
    GLubyte v[16];
    int i;
    memset(v, 0xee, sizeof v);
    glReadPixels(0, y, 16, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, v);
    printf("%s %s", kind, name);
    for (i = 0; i < 16; i++)
        printf(" %d", v[i]);
    printf("\n");
    show_error("readpixels");
}

/* A quad over columns x0..x1 of rows 0..16, counter-clockwise (front
 * facing) or clockwise (back facing). */
static void quad(int x0, int x1, int ccw)
{
    glBegin(GL_QUADS);
    if (ccw) {
        glVertex2i(x0, 0);
        glVertex2i(x1, 0);
        glVertex2i(x1, 16);
        glVertex2i(x0, 16);
    } else {
        glVertex2i(x0, 0);
        glVertex2i(x0, 16);
        glVertex2i(x1, 16);
        glVertex2i(x1, 0);
    }
    glEnd();
}

/* Two quads, front and back facing, over row 8; a line and a point, which
 * are front facing, over row 2. Softpipe gives lines and points (also of
 * polygons drawn as lines or points) the facing of the last polygon drawn;
 * llvmpipe and the specification make them front facing, so their rows
 * are named "lines_points" for tests/c_state.rs to let softpipe differ. */
static void draw_faces(const char *name, int polygons_as_lines)
{
    glClearStencil(1);
    glClear(GL_STENCIL_BUFFER_BIT);
    quad(0, 4, 1);
    quad(4, 8, 0);
    glBegin(GL_LINES);
    glVertex2f(8.5f, 2.5f);
    glVertex2f(12.5f, 2.5f);
    glEnd();
    glBegin(GL_POINTS);
    glVertex2f(13.5f, 2.5f);
    glEnd();
    show_stencil_row(polygons_as_lines ? "lines_points" : "faces", name, 8);
    show_stencil_row("lines_points", name, 2);
}

int main(void)
{
    test_stencil_bits = 8;
    begin_state_test();
    StencilFuncSeparateATI = (void (*)(GLenum, GLenum, GLint, GLuint))OSMesaGetProcAddress("glStencilFuncSeparateATI");
    StencilOpSeparateATI = (void (*)(GLenum, GLenum, GLenum, GLenum))OSMesaGetProcAddress("glStencilOpSeparateATI");
    ActiveStencilFaceEXT = (void (*)(GLenum))OSMesaGetProcAddress("glActiveStencilFaceEXT");
    if (!StencilFuncSeparateATI || !StencilOpSeparateATI || !ActiveStencilFaceEXT) {
        fprintf(stderr, "missing extension functions\n");
        return 1;
    }
    show_all("defaults");

    glStencilFuncSeparateATI(GL_LESS, GL_GEQUAL, 300, 0x1f3);
    glStencilOpSeparateATI(GL_FRONT, GL_INCR_WRAP, GL_DECR_WRAP, GL_INVERT);
    glStencilOpSeparateATI(GL_BACK, GL_ZERO, GL_REPLACE, GL_DECR);
    show_all("separate set");
    glStencilOpSeparateATI(GL_FRONT_AND_BACK, GL_KEEP, GL_INCR, GL_REPLACE);
    show_all("separate front and back");

    /* The one-face commands set front and back; with the EXT's back face
     * active, only that face (used by back faces under the two-sided
     * test). */
    glStencilFunc(GL_EQUAL, 5, 0x0f);
    glStencilMask(0x3c);
    show_all("one-face commands");
    glActiveStencilFaceEXT(GL_BACK);
    show_all("active back");
    glStencilFunc(GL_NOTEQUAL, 7, 0x07);
    glStencilOp(GL_INVERT, GL_ZERO, GL_INCR_WRAP);
    glStencilMask(0x55);
    show_all("active back set");
    glEnable(TWO_SIDE);
    show_all("two side enabled");
    glActiveStencilFaceEXT(GL_FRONT);
    show_all("active front");

    /* What the attribute groups save. */
    glPushAttrib(GL_STENCIL_BUFFER_BIT);
    glDisable(TWO_SIDE);
    glActiveStencilFaceEXT(GL_BACK);
    glStencilFunc(GL_NEVER, 1, 1);
    glStencilFuncSeparateATI(GL_GREATER, GL_LEQUAL, 2, 3);
    glStencilOpSeparateATI(GL_BACK, GL_INCR, GL_INCR, GL_INCR);
    show_all("changed");
    glPopAttrib();
    show_all("stencil bit popped");
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(TWO_SIDE);
    glPopAttrib();
    show_all("enable bit popped");

    /* Errors. */
    glStencilFuncSeparateATI(GL_ZERO, GL_LESS, 0, 0);
    show_error("glStencilFuncSeparateATI(GL_ZERO,GL_LESS)");
    glStencilFuncSeparateATI(GL_LESS, GL_KEEP, 0, 0);
    show_error("glStencilFuncSeparateATI(GL_LESS,GL_KEEP)");
    glStencilOpSeparateATI(GL_LEFT, GL_KEEP, GL_KEEP, GL_KEEP);
    show_error("glStencilOpSeparateATI(GL_LEFT)");
    glStencilOpSeparateATI(GL_FRONT, GL_KEEP, GL_LESS, GL_KEEP);
    show_error("glStencilOpSeparateATI(GL_LESS)");
    glActiveStencilFaceEXT(GL_FRONT_AND_BACK);
    show_error("glActiveStencilFaceEXT(GL_FRONT_AND_BACK)");
    glActiveStencilFaceEXT(GL_LEFT);
    show_error("glActiveStencilFaceEXT(GL_LEFT)");
    glBegin(GL_TRIANGLES);
    glStencilFuncSeparateATI(GL_LESS, GL_LESS, 1, 1);
    glEnd();
    show_error("glStencilFuncSeparateATI_in_begin_end");
    glBegin(GL_TRIANGLES);
    glStencilOpSeparateATI(GL_FRONT, GL_KEEP, GL_KEEP, GL_KEEP);
    glEnd();
    show_error("glStencilOpSeparateATI_in_begin_end");
    glBegin(GL_TRIANGLES);
    glActiveStencilFaceEXT(GL_BACK);
    glEnd();
    show_error("glActiveStencilFaceEXT_in_begin_end");
    show_all("after errors");

    /* Drawing: which state each face, line and point takes. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 16, 0, 16, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_STENCIL_TEST);
    glDisable(TWO_SIDE);
    glActiveStencilFaceEXT(GL_FRONT);
    glStencilFuncSeparateATI(GL_ALWAYS, GL_ALWAYS, 9, 0xff);
    glStencilMask(0xff);
    glStencilOpSeparateATI(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR);
    glStencilOpSeparateATI(GL_BACK, GL_KEEP, GL_KEEP, GL_REPLACE);
    draw_faces("separate", 0);
    /* Back faces fail their test; front faces pass theirs. */
    glStencilFuncSeparateATI(GL_EQUAL, GL_NOTEQUAL, 1, 0xff);
    draw_faces("separate_funcs", 0);
    /* The two-sided test: back faces take the EXT back face's state. */
    glEnable(TWO_SIDE);
    glActiveStencilFaceEXT(GL_BACK);
    glStencilFunc(GL_ALWAYS, 6, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glStencilMask(0x0e);
    glActiveStencilFaceEXT(GL_FRONT);
    draw_faces("two_side", 0);
    /* Culling the front faces leaves the back faces' writes alone. */
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    draw_faces("two_side_cull_front", 0);
    glDisable(GL_CULL_FACE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    draw_faces("two_side_line_mode", 1);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    draw_faces("two_side_point_mode", 1);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    /* Off again: back faces take the ATI back face. */
    glDisable(TWO_SIDE);
    draw_faces("two_side_off", 0);
    /* The clear uses the front write mask. */
    glActiveStencilFaceEXT(GL_BACK);
    glStencilMask(0x00);
    glActiveStencilFaceEXT(GL_FRONT);
    glStencilMask(0xf0);
    glClearStencil(0xff);
    glClear(GL_STENCIL_BUFFER_BIT);
    show_stencil_row("faces", "clear_front_mask", 8);
    return end_state_test();
}
