/* The accumulation buffer as state: GL_ACCUM_*_BITS without and with an
 * accumulation buffer (OSMesaCreateContext, OSMesaCreateContextExt's
 * accumBits, OSMESA_ACCUM_BITS); GL_ACCUM_CLEAR_VALUE clamped to [-1, 1];
 * GL_ACCUM_BUFFER_BIT saving it in the attribute stack; the errors (no
 * accumulation buffer, a bad operation, between glBegin and glEnd); glAccum
 * compiled into a display list; and the values GL_RETURN writes, read
 * back pixel by pixel (a grey loaded, accumulated, scaled and biased). */
#include "../common.h"

static GLubyte small[16 * 16 * 4];

static void show_pixel(const char *what, int x, int y)
{
    GLubyte p[4] = {0, 0, 0, 0};
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    printf("%s %d %d %d %d\n", what, p[0], p[1], p[2], p[3]);
}

static void show_bits(const char *what)
{
    printf("%s\n", what);
    SHOW_GET(GL_ACCUM_RED_BITS, 1);
    SHOW_GET(GL_ACCUM_GREEN_BITS, 1);
    SHOW_GET(GL_ACCUM_BLUE_BITS, 1);
    SHOW_GET(GL_ACCUM_ALPHA_BITS, 1);
}

int main(void)
{
    static const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_ACCUM_BITS, 16, 0};
    OSMesaContext plain, attr;
    GLuint list;

    /* No accumulation buffer: OSMesaCreateContextExt(..., 0, ...). */
    begin_state_test();
    show_bits("none");
    SHOW_GET(GL_ACCUM_CLEAR_VALUE, 4);
    glAccum(GL_RETURN, 1.0f);
    show_error("none.return");
    glAccum(GL_ACCUM, 0.5f);
    show_error("none.accum");
    glAccum(0x1234, 1.0f);
    show_error("none.bad_op");
    glClearAccum(0.5f, 0.5f, 0.5f, 0.5f);
    show_error("none.clear_accum");
    glClear(GL_ACCUM_BUFFER_BIT);
    show_error("none.clear");

    /* OSMesaCreateContext's default and OSMESA_ACCUM_BITS. */
    plain = OSMesaCreateContext(OSMESA_RGBA, NULL);
    OSMesaMakeCurrent(plain, small, GL_UNSIGNED_BYTE, 16, 16);
    show_bits("default");
    attr = OSMesaCreateContextAttribs(attribs, NULL);
    OSMesaMakeCurrent(attr, small, GL_UNSIGNED_BYTE, 16, 16);
    show_bits("attribs");

    /* With an accumulation buffer (accumBits 16). */
    test_ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 16, NULL);
    OSMesaMakeCurrent(test_ctx, test_buffer, GL_UNSIGNED_BYTE, 16, 16);
    show_bits("accum");
    SHOW_GET(GL_ACCUM_CLEAR_VALUE, 4);
    glClearAccum(2.0f, -3.0f, 0.25f, -0.5f);
    SHOW_GET(GL_ACCUM_CLEAR_VALUE, 4);
    glAccum(0x1234, 1.0f);
    show_error("accum.bad_op");
    glAccum(GL_ACCUM_BUFFER_BIT, 1.0f);
    show_error("accum.bit_as_op");
    glBegin(GL_POINTS);
    glAccum(GL_RETURN, 1.0f);
    glEnd();
    show_error("accum.inside");

    /* The attribute stack: GL_ACCUM_BUFFER_BIT saves the clear value. */
    glPushAttrib(GL_ACCUM_BUFFER_BIT);
    glClearAccum(0.1f, 0.2f, 0.3f, 0.4f);
    glPopAttrib();
    printf("after_pop_accum\n");
    SHOW_GET(GL_ACCUM_CLEAR_VALUE, 4);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glClearAccum(0.1f, 0.2f, 0.3f, 0.4f);
    glPopAttrib();
    printf("after_pop_color\n");
    SHOW_GET(GL_ACCUM_CLEAR_VALUE, 4);

    /* What GL_RETURN writes. */
    glClearColor(0.4f, 0.4f, 0.4f, 0.4f);
    glClear(GL_COLOR_BUFFER_BIT);
    glAccum(GL_LOAD, 1.0f);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glAccum(GL_RETURN, 1.0f);
    show_pixel("load_return", 3, 3);
    glAccum(GL_RETURN, 0.5f);
    show_pixel("return_half", 3, 3);
    glAccum(GL_RETURN, 3.0f);
    show_pixel("return_3", 3, 3);
    glAccum(GL_ACCUM, 0.5f);
    glAccum(GL_RETURN, 1.0f);
    show_pixel("accum_half", 3, 3);
    glAccum(GL_MULT, 0.25f);
    glAccum(GL_RETURN, 1.0f);
    show_pixel("mult", 3, 3);
    glAccum(GL_ADD, -0.1f);
    glAccum(GL_RETURN, 1.0f);
    show_pixel("add", 3, 3);
    glAccum(GL_ADD, -0.5f);
    glAccum(GL_RETURN, -1.0f);
    show_pixel("negative_return", 3, 3);
    glClearAccum(0.2f, -0.2f, 0.6f, 1.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    glAccum(GL_RETURN, 1.0f);
    show_pixel("cleared", 3, 3);
    glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_FALSE);
    glClearAccum(1, 1, 1, 1);
    glClear(GL_ACCUM_BUFFER_BIT);
    glAccum(GL_RETURN, 1.0f);
    show_pixel("masked", 3, 3);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 2, 2);
    glClearAccum(0, 0, 0, 0);
    glClear(GL_ACCUM_BUFFER_BIT);
    glAccum(GL_RETURN, 1.0f);
    glDisable(GL_SCISSOR_TEST);
    show_pixel("scissored_in", 1, 1);
    show_pixel("scissored_out", 3, 3);

    /* A display list: glAccum is compiled, not executed. */
    glClearAccum(0.6f, 0.6f, 0.6f, 0.6f);
    glClear(GL_ACCUM_BUFFER_BIT);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glAccum(GL_MULT, 0.5f);
    glAccum(GL_RETURN, 1.0f);
    glEndList();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    show_pixel("list_compiled", 3, 3);
    glCallList(list);
    show_pixel("list_called", 3, 3);
    show_error("end");
    return 0;
}
