/* Stencil, logic-op and polygon-stipple state: defaults, values set, every
 * query type, the error-table rows (bad enums, calls between glBegin and
 * glEnd), what glPushAttrib saves (GL_STENCIL_BUFFER_BIT, GL_COLOR_BUFFER_BIT
 * for the logic op, GL_ENABLE_BIT), the stencil clear under the write mask
 * and the scissor, stencil values after drawing read back with
 * glReadPixels(GL_STENCIL_INDEX), and the sample counts of occlusion
 * queries with their error rows. */
#define GL_GLEXT_PROTOTYPES 1
#include "../common.h"

#ifndef GL_INCR_WRAP
#define GL_INCR_WRAP 0x8507
#define GL_DECR_WRAP 0x8508
#endif

static void show_all(const char *when)
{
    printf("-- %s\n", when);
    SHOW_ENABLED(GL_STENCIL_TEST);
    SHOW_ENABLED(GL_COLOR_LOGIC_OP);
    SHOW_ENABLED(GL_INDEX_LOGIC_OP);
    SHOW_ENABLED(GL_POLYGON_STIPPLE);
    SHOW_GET(GL_STENCIL_TEST, 1);
    SHOW_GET(GL_STENCIL_FUNC, 1);
    SHOW_GET(GL_STENCIL_REF, 1);
    SHOW_GET(GL_STENCIL_VALUE_MASK, 1);
    SHOW_GET(GL_STENCIL_WRITEMASK, 1);
    SHOW_GET(GL_STENCIL_FAIL, 1);
    SHOW_GET(GL_STENCIL_PASS_DEPTH_FAIL, 1);
    SHOW_GET(GL_STENCIL_PASS_DEPTH_PASS, 1);
    SHOW_GET(GL_STENCIL_CLEAR_VALUE, 1);
    SHOW_GET(GL_STENCIL_BITS, 1);
    SHOW_GET(GL_COLOR_LOGIC_OP, 1);
    SHOW_GET(GL_LOGIC_OP_MODE, 1);
    SHOW_GET(GL_POLYGON_STIPPLE, 1);
}

static void show_stencil_row(const char *name, int y)
{
    GLubyte v[16];
    GLuint w[4];
    int i;
    memset(v, 0xee, sizeof v);
    glReadPixels(0, y, 16, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, v);
    printf("%s", name);
    for (i = 0; i < 16; i++)
        printf(" %d", v[i]);
    printf("\n");
    glReadPixels(0, y, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_INT, w);
    printf("%s.uint %u %u %u %u\n", name, w[0], w[1], w[2], w[3]);
    show_error("readpixels");
}

static void rect(int x0, int y0, int x1, int y1)
{
    glBegin(GL_QUADS);
    glVertex2i(x0, y0);
    glVertex2i(x1, y0);
    glVertex2i(x1, y1);
    glVertex2i(x0, y1);
    glEnd();
}

static void show_query(const char *name, GLuint q)
{
    GLint iv = -7, avail = -7;
    GLuint uv = 7;
    glGetQueryObjectiv(q, GL_QUERY_RESULT, &iv);
    glGetQueryObjectuiv(q, GL_QUERY_RESULT, &uv);
    glGetQueryObjectiv(q, GL_QUERY_RESULT_AVAILABLE, &avail);
    printf("%s %d %u %d\n", name, iv, uv, avail);
    show_error(name);
}

int main(void)
{
    GLint v;
    GLuint q[3];
    test_stencil_bits = 8;
    begin_state_test();
    show_all("defaults");

    glEnable(GL_STENCIL_TEST);
    glEnable(GL_COLOR_LOGIC_OP);
    glEnable(GL_INDEX_LOGIC_OP);
    glEnable(GL_POLYGON_STIPPLE);
    glStencilFunc(GL_GEQUAL, 300, 0x1f3);
    glStencilOp(GL_INCR_WRAP, GL_DECR_WRAP, GL_INVERT);
    glStencilMask(0x7c);
    glClearStencil(0x1234);
    glLogicOp(GL_XOR);
    show_all("set");

    glPushAttrib(GL_STENCIL_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_COLOR_LOGIC_OP);
    glStencilFunc(GL_NEVER, -5, 0);
    glStencilOp(GL_ZERO, GL_REPLACE, GL_DECR);
    glStencilMask(0);
    glClearStencil(1);
    glLogicOp(GL_NAND);
    show_all("changed");
    glPopAttrib();
    show_all("popped");
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_COLOR_LOGIC_OP);
    glDisable(GL_POLYGON_STIPPLE);
    glPopAttrib();
    show_all("enable bit popped");

    /* Errors. */
    glStencilFunc(GL_ZERO, 0, 0);
    show_error("glStencilFunc(GL_ZERO)");
    glStencilFunc(GL_KEEP, 0, 0);
    show_error("glStencilFunc(GL_KEEP)");
    glStencilOp(GL_KEEP, GL_LESS, GL_KEEP);
    show_error("glStencilOp(GL_LESS)");
    glStencilOp(GL_KEEP, GL_KEEP, 0);
    show_error("glStencilOp(0)");
    glLogicOp(GL_SET + 1);
    show_error("glLogicOp(GL_SET+1)");
    glLogicOp(GL_COPY - 1 + 0x10);
    show_error("glLogicOp(0x1513)");
    glBegin(GL_TRIANGLES);
    glStencilFunc(GL_LESS, 1, 1);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilMask(1);
    glLogicOp(GL_COPY);
    glClearStencil(3);
    glEnd();
    show_error("stencil_calls_in_begin_end");
    show_all("after errors");

    /* Clearing under the write mask and the scissor box; drawing. */
    glDisable(GL_COLOR_LOGIC_OP);
    glDisable(GL_POLYGON_STIPPLE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 16, 0, 16, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glStencilMask(0xff);
    glClearStencil(0x81);
    glClear(GL_STENCIL_BUFFER_BIT);
    show_stencil_row("clear", 0);
    glStencilMask(0x0f);
    glClearStencil(0x3c);
    glEnable(GL_SCISSOR_TEST);
    glScissor(4, 0, 8, 16);
    glClear(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    show_stencil_row("masked_scissored_clear", 0);
    glStencilMask(0xff);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NOTEQUAL, 0x8c, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    rect(2, 0, 14, 2);
    rect(6, 0, 10, 2);
    show_stencil_row("drawn", 1);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR_WRAP);
    glBegin(GL_POINTS);
    glVertex2f(0.5f, 1.5f);
    glVertex2f(15.5f, 1.5f);
    glEnd();
    show_stencil_row("points", 1);
    glDisable(GL_STENCIL_TEST);

    /* Occlusion queries. */
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &v);
    printf("GL_QUERY_COUNTER_BITS %d\n", v > 0);
    show_error("glGetQueryiv(bits)");
    glGenQueries(3, q);
    printf("glIsQuery(generated) %d\n", glIsQuery(q[0]));
    show_error("glGenQueries");
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    printf("GL_CURRENT_QUERY %d\n", v == (GLint)q[0]);
    printf("glIsQuery(active) %d\n", glIsQuery(q[0]));
    rect(0, 0, 8, 8);
    glBeginQuery(GL_SAMPLES_PASSED, q[1]);
    show_error("glBeginQuery(while active)");
    glGetQueryObjectiv(q[0], GL_QUERY_RESULT, &v);
    show_error("glGetQueryObjectiv(active)");
    glEndQuery(GL_SAMPLES_PASSED);
    show_error("glEndQuery");
    show_query("query_square", q[0]);
    /* Half hidden behind the first square (GL_LESS), with the stencil
     * test discarding a column. */
    glBeginQuery(GL_SAMPLES_PASSED, q[1]);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glEnable(GL_STENCIL_TEST);
    glStencilMask(0xff);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
    rect(0, 12, 1, 16);
    glStencilFunc(GL_NOTEQUAL, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    rect(0, 4, 16, 16);
    glDisable(GL_STENCIL_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEndQuery(GL_SAMPLES_PASSED);
    show_query("query_hidden_and_stencil", q[1]);
    glBeginQuery(GL_SAMPLES_PASSED, q[2]);
    glEndQuery(GL_SAMPLES_PASSED);
    show_query("query_empty", q[2]);
    printf("glIsQuery(ended) %d\n", glIsQuery(q[2]));
    glEndQuery(GL_SAMPLES_PASSED);
    show_error("glEndQuery(none active)");
    glBeginQuery(GL_SAMPLES_PASSED, 0);
    show_error("glBeginQuery(0)");
    glBeginQuery(GL_DEPTH_TEST, q[0]);
    show_error("glBeginQuery(bad target)");
    glGetQueryiv(GL_DEPTH_TEST, GL_CURRENT_QUERY, &v);
    show_error("glGetQueryiv(bad target)");
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_RESULT, &v);
    show_error("glGetQueryiv(bad pname)");
    glGetQueryObjectiv(q[0], GL_CURRENT_QUERY, &v);
    show_error("glGetQueryObjectiv(bad pname)");
    glGetQueryObjectiv(12345, GL_QUERY_RESULT, &v);
    show_error("glGetQueryObjectiv(not a query)");
    glGenQueries(-1, q);
    show_error("glGenQueries(-1)");
    glDeleteQueries(-1, q);
    show_error("glDeleteQueries(-1)");
    glDeleteQueries(3, q);
    printf("glIsQuery(deleted) %d\n", glIsQuery(q[0]));
    show_error("glDeleteQueries");
    glBegin(GL_TRIANGLES);
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    glEnd();
    show_error("glBeginQuery(in begin end)");
    return end_state_test();
}
