/* Evaluator state: glGetMap (COEFF, ORDER, DOMAIN) in each type for the
 * defaults and for set maps, the errors of glMap, glMapGrid, glEvalMesh and
 * glGetMap, the grid queries, the enables, evaluated current values, maps
 * in display lists and GL_EVAL_BIT. */
#include "../common.h"

static void show_map(const char *name, GLenum target, GLenum query, int n)
{
    GLfloat f[64];
    GLdouble d[64];
    GLint iv[64];
    int i;
    for (i = 0; i < 64; i++) { f[i] = -99; d[i] = -99; iv[i] = -99; }
    glGetMapfv(target, query, f);
    glGetMapdv(target, query, d);
    glGetMapiv(target, query, iv);
    printf("%s.f", name);
    for (i = 0; i < n + 1; i++) print_float(f[i]);
    printf("\n%s.d", name);
    for (i = 0; i < n + 1; i++) print_float(d[i]);
    printf("\n%s.i", name);
    for (i = 0; i < n + 1; i++) printf(" %d", iv[i]);
    printf("\n");
    show_error(name);
}

int main(void)
{
    static const GLfloat curve[4][3] = {{-1, -1, 0}, {-0.5f, 1, 0.25f}, {0.5f, -1, 0.5f}, {1, 1.6f, 0}};
    static const GLdouble colors[3][5] = {{1, 0, 0, 1, 9}, {0, 1, 0, 1, 9}, {0, 0, 1, 0.5, 9}};
    static const GLfloat patch[2][3][3] = {{{0, 0, 0}, {1, 0, 1}, {2, 0, 0}}, {{0, 2, 0}, {1, 2, 2.5f}, {2, 2, 0}}};
    GLfloat cur[4];
    GLuint list;
    begin_state_test();

    /* Defaults. */
    show_map("default.MAP1_VERTEX_3.COEFF", GL_MAP1_VERTEX_3, GL_COEFF, 3);
    show_map("default.MAP1_VERTEX_4.COEFF", GL_MAP1_VERTEX_4, GL_COEFF, 4);
    show_map("default.MAP1_COLOR_4.COEFF", GL_MAP1_COLOR_4, GL_COEFF, 4);
    show_map("default.MAP1_NORMAL.COEFF", GL_MAP1_NORMAL, GL_COEFF, 3);
    show_map("default.MAP1_INDEX.COEFF", GL_MAP1_INDEX, GL_COEFF, 1);
    show_map("default.MAP1_TEXTURE_COORD_2.COEFF", GL_MAP1_TEXTURE_COORD_2, GL_COEFF, 2);
    show_map("default.MAP1_TEXTURE_COORD_4.COEFF", GL_MAP1_TEXTURE_COORD_4, GL_COEFF, 4);
    show_map("default.MAP2_VERTEX_3.COEFF", GL_MAP2_VERTEX_3, GL_COEFF, 3);
    show_map("default.MAP1_VERTEX_3.ORDER", GL_MAP1_VERTEX_3, GL_ORDER, 1);
    show_map("default.MAP2_NORMAL.ORDER", GL_MAP2_NORMAL, GL_ORDER, 2);
    show_map("default.MAP1_VERTEX_3.DOMAIN", GL_MAP1_VERTEX_3, GL_DOMAIN, 2);
    show_map("default.MAP2_TEXTURE_COORD_1.DOMAIN", GL_MAP2_TEXTURE_COORD_1, GL_DOMAIN, 4);
    SHOW_GET(GL_MAX_EVAL_ORDER, 1);
    SHOW_GET(GL_MAP1_GRID_DOMAIN, 2);
    SHOW_GET(GL_MAP1_GRID_SEGMENTS, 1);
    SHOW_GET(GL_MAP2_GRID_DOMAIN, 4);
    SHOW_GET(GL_MAP2_GRID_SEGMENTS, 2);
    SHOW_GET(GL_AUTO_NORMAL, 1);
    SHOW_GET(GL_MAP1_VERTEX_3, 1);

    /* Set maps: strides larger than the components. */
    glMap1f(GL_MAP1_VERTEX_3, 2, 6, 3, 4, &curve[0][0]);
    show_error("glMap1f(VERTEX_3)");
    show_map("MAP1_VERTEX_3.COEFF", GL_MAP1_VERTEX_3, GL_COEFF, 12);
    show_map("MAP1_VERTEX_3.ORDER", GL_MAP1_VERTEX_3, GL_ORDER, 1);
    show_map("MAP1_VERTEX_3.DOMAIN", GL_MAP1_VERTEX_3, GL_DOMAIN, 2);
    glMap1d(GL_MAP1_COLOR_4, -1.5, 2.5, 5, 3, &colors[0][0]);
    show_error("glMap1d(COLOR_4, stride 5)");
    show_map("MAP1_COLOR_4.COEFF", GL_MAP1_COLOR_4, GL_COEFF, 12);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 9, 2, 0, 1, 3, 3, &patch[0][0][0]);
    show_error("glMap2f(VERTEX_3)");
    show_map("MAP2_VERTEX_3.COEFF", GL_MAP2_VERTEX_3, GL_COEFF, 18);
    show_map("MAP2_VERTEX_3.ORDER", GL_MAP2_VERTEX_3, GL_ORDER, 2);
    show_map("MAP2_VERTEX_3.DOMAIN", GL_MAP2_VERTEX_3, GL_DOMAIN, 4);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 3, 0, 1, 9, 2, &patch[0][0][0]);
    show_error("glMap2f(VERTEX_3, v major)");
    show_map("MAP2_VERTEX_3.COEFF.vmajor", GL_MAP2_VERTEX_3, GL_COEFF, 18);

    /* Errors. */
    glMap1f(GL_MAP1_VERTEX_3, 1, 1, 3, 4, &curve[0][0]);
    show_error("glMap1f(u1 == u2)");
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 4, &curve[0][0]);
    show_error("glMap1f(stride < 3)");
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, &curve[0][0]);
    show_error("glMap1f(order 0)");
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 31, &curve[0][0]);
    show_error("glMap1f(order 31)");
    glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, &curve[0][0]);
    show_error("glMap1f(MAP2 target)");
    glMap1f(0x1234, 0, 1, 3, 4, &curve[0][0]);
    show_error("glMap1f(bad target)");
    glMap2f(GL_MAP1_VERTEX_3, 0, 1, 9, 2, 0, 1, 3, 3, &patch[0][0][0]);
    show_error("glMap2f(MAP1 target)");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 9, 2, 0, 0, 3, 3, &patch[0][0][0]);
    show_error("glMap2f(v1 == v2)");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 9, 2, 0, 1, 2, 3, &patch[0][0][0]);
    show_error("glMap2f(vstride < 3)");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 9, 2, 0, 1, 3, 0, &patch[0][0][0]);
    show_error("glMap2f(vorder 0)");
    show_map("MAP2_VERTEX_3.ORDER.unchanged", GL_MAP2_VERTEX_3, GL_ORDER, 2);
    show_map("bad_target", 0x1234, GL_COEFF, 0);
    show_map("bad_query", GL_MAP1_VERTEX_3, 0x1234, 0);
    glMapGrid1f(0, 0, 1);
    show_error("glMapGrid1f(0)");
    glMapGrid2f(4, 0, 1, -1, 0, 1);
    show_error("glMapGrid2f(vn -1)");
    glMapGrid1d(8, 2, 6);
    glMapGrid2f(5, 0.25f, 0.75f, 3, 1, 0);
    show_error("glMapGrid");
    SHOW_GET(GL_MAP1_GRID_DOMAIN, 2);
    SHOW_GET(GL_MAP1_GRID_SEGMENTS, 1);
    SHOW_GET(GL_MAP2_GRID_DOMAIN, 4);
    SHOW_GET(GL_MAP2_GRID_SEGMENTS, 2);
    glEvalMesh1(GL_FILL, 0, 4);
    show_error("glEvalMesh1(GL_FILL)");
    glEvalMesh2(0x1234, 0, 4, 0, 4);
    show_error("glEvalMesh2(bad mode)");
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5f);
    glEvalPoint1(1);
    glMapGrid1f(2, 0, 1);
    glEnd();
    show_error("glMapGrid1f(inside begin)");

    /* Enables and evaluated values leave the current values alone. */
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);
    glEnable(GL_AUTO_NORMAL);
    SHOW_GET(GL_MAP1_VERTEX_3, 1);
    SHOW_GET(GL_MAP1_COLOR_4, 1);
    SHOW_GET(GL_AUTO_NORMAL, 1);
    printf("glIsEnabled(MAP2_VERTEX_4) %d\n", glIsEnabled(GL_MAP2_VERTEX_4));
    glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5f);
    glEnd();
    glGetFloatv(GL_CURRENT_COLOR, cur);
    printf("current color after glEvalCoord1f");
    print_float(cur[0]); print_float(cur[1]); print_float(cur[2]); print_float(cur[3]);
    printf("\n");
    show_error("glEvalCoord1f");

    /* glMap in a display list keeps the points it was compiled with. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, &curve[2][0]);
    glMapGrid1f(3, 0.5f, 1);
    glEndList();
    show_map("MAP1_VERTEX_3.ORDER.before_list", GL_MAP1_VERTEX_3, GL_ORDER, 1);
    glCallList(list);
    show_map("MAP1_VERTEX_3.COEFF.from_list", GL_MAP1_VERTEX_3, GL_COEFF, 6);
    SHOW_GET(GL_MAP1_GRID_SEGMENTS, 1);
    glNewList(list, GL_COMPILE);
    glMap1f(GL_MAP1_VERTEX_3, 1, 1, 3, 2, &curve[2][0]);
    glEndList();
    show_error("glMap1f(u1 == u2) compiled");
    glCallList(list);
    show_error("glMap1f(u1 == u2) called");

    /* GL_EVAL_BIT: enables and grids. */
    glPushAttrib(GL_EVAL_BIT);
    glDisable(GL_MAP1_VERTEX_3);
    glDisable(GL_AUTO_NORMAL);
    glEnable(GL_MAP2_NORMAL);
    glMapGrid1f(7, -1, 1);
    glMapGrid2f(9, -1, 1, 11, -2, 2);
    SHOW_GET(GL_MAP1_VERTEX_3, 1);
    SHOW_GET(GL_MAP1_GRID_SEGMENTS, 1);
    glPopAttrib();
    show_error("glPopAttrib(GL_EVAL_BIT)");
    SHOW_GET(GL_MAP1_VERTEX_3, 1);
    SHOW_GET(GL_AUTO_NORMAL, 1);
    SHOW_GET(GL_MAP2_NORMAL, 1);
    SHOW_GET(GL_MAP1_GRID_DOMAIN, 2);
    SHOW_GET(GL_MAP1_GRID_SEGMENTS, 1);
    SHOW_GET(GL_MAP2_GRID_DOMAIN, 4);
    SHOW_GET(GL_MAP2_GRID_SEGMENTS, 2);
    return 0;
}
