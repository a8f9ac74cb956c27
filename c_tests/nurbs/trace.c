/* Prints every GLU NURBS tessellator-mode callback for a set of curves and
 * untrimmed surfaces: several orders, uniform, non-uniform and repeated
 * knots, rational maps, colour, normal and texture-coordinate maps, every
 * sampling method at several tolerances (for surfaces too, in several
 * views, with hand-loaded matrices and with patches SGI subdivides), the
 * _DATA callbacks, the properties' defaults and the error cases. The same
 * program is built against SGI's GLU (the system's) and softgl's; the
 * traces must match. */
#include "trace.h"


static int tag = 7;
static void CALLBACK cb_normal(GLfloat *p) { printf("    n %.2f %.2f %.2f\n", r(p[0]), r(p[1]), r(p[2])); }
static void CALLBACK cb_tex(GLfloat *p) { printf("    t %.3f %.3f\n", r(p[0]), r(p[1])); }
static void check(void *d) { if (d != &tag) printf("  (wrong user data)\n"); }
static void CALLBACK cbd_begin(GLenum m, void *d) { check(d); printf("  begin_data %u\n", m); }
static void CALLBACK cbd_end(void *d) { check(d); printf("  end_data\n"); }
static void CALLBACK cbd_vertex(GLfloat *p, void *d) { check(d); printf("    vd %.3f %.3f %.3f\n", r(p[0]), r(p[1]), r(p[2])); }

static GLUnurbs *nb;

/* A NURBS object in tessellator mode with the printing callbacks (SGI
 * keeps using its untrimmed domain-distance shortcut once that method has
 * been chosen, so the other methods' surfaces are traced on a fresh one). */
static GLUnurbs *new_renderer(int normals)
{
    GLUnurbs *n = new_tessellator();
    gluNurbsCallback(n, GLU_NURBS_COLOR, (_GLUfuncptr)cb_color);
    gluNurbsCallback(n, GLU_NURBS_TEXTURE_COORD, (_GLUfuncptr)cb_tex);
    if (normals)
        gluNurbsCallback(n, GLU_NURBS_NORMAL, (_GLUfuncptr)cb_normal);
    return n;
}

static void method(GLenum m, float tolerance)
{
    gluNurbsProperty(nb, GLU_SAMPLING_METHOD, (GLfloat)m);
    if (m == GLU_DOMAIN_DISTANCE) {
        gluNurbsProperty(nb, GLU_U_STEP, tolerance);
        gluNurbsProperty(nb, GLU_V_STEP, tolerance * 0.7f);
    } else if (m == GLU_PARAMETRIC_ERROR || m == GLU_OBJECT_PARAMETRIC_ERROR) {
        gluNurbsProperty(nb, GLU_PARAMETRIC_TOLERANCE, tolerance);
    } else {
        gluNurbsProperty(nb, GLU_SAMPLING_TOLERANCE, tolerance);
    }
    printf("method %u tolerance %g\n", m, tolerance);
}

static float cubic_knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
static float spread_knots[10] = {0, 0, 0, 0, 0.4f, 1.5f, 2, 2, 2, 2};
static float double_knots[9] = {0, 0, 0, 1, 1, 2, 3, 3, 3};
static float uniform_knots[9] = {0, 1, 2, 3, 4, 5, 6, 7, 8};
static float line_knots[8] = {0, 0, 1, 2, 3, 4, 5, 5};
static float points[7][3] = {{-1, -1, 0}, {-0.5f, 1, 0}, {0.5f, -1, 0.2f}, {1, 1, 0}, {2, 0, 0}, {3, 2, 1}, {3.5f, 0, -1}};
static float rational[4][4] = {{1, 0, 0, 1}, {0.7f, 0.7f, 0, 0.7f}, {0, 2, 0, 2}, {-1, 1, 0.5f, 1}};
static float colors[4][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 0.5f}, {1, 1, 1, 1}};

static void curves(void)
{
    printf(" cubic\n");
    gluBeginCurve(nb);
    gluNurbsCurve(nb, 8, cubic_knots, 3, &points[0][0], 4, GL_MAP1_VERTEX_3);
    gluEndCurve(nb);
    printf(" cubic, two spans\n");
    gluBeginCurve(nb);
    gluNurbsCurve(nb, 10, spread_knots, 3, &points[0][0], 4, GL_MAP1_VERTEX_3);
    gluEndCurve(nb);
    printf(" quadratic, double knots\n");
    gluBeginCurve(nb);
    gluNurbsCurve(nb, 9, double_knots, 3, &points[0][0], 3, GL_MAP1_VERTEX_3);
    gluEndCurve(nb);
    printf(" uniform quadratic\n");
    gluBeginCurve(nb);
    gluNurbsCurve(nb, 9, uniform_knots, 3, &points[0][0], 3, GL_MAP1_VERTEX_3);
    gluEndCurve(nb);
    printf(" polyline\n");
    gluBeginCurve(nb);
    gluNurbsCurve(nb, 8, line_knots, 3, &points[0][0], 2, GL_MAP1_VERTEX_3);
    gluEndCurve(nb);
    printf(" rational arc\n");
    gluBeginCurve(nb);
    gluNurbsCurve(nb, 8, cubic_knots, 4, &rational[0][0], 4, GL_MAP1_VERTEX_4);
    gluEndCurve(nb);
}

static float wide[6][4][3];
static float rpatch[3][3][4];
static float knots6[10] = {0, 0, 0, 0, 1, 3, 4, 4, 4, 4};
static float q_knots[6] = {0, 0, 0, 1, 1, 1};
static float l_knots[4] = {0, 0, 1, 1};
static float q2_knots[7] = {0, 0, 0, 0.45f, 1, 1, 1};

static void surfaces(void)
{
    printf(" bicubic\n");
    gluBeginSurface(nb);
    gluNurbsSurface(nb, 8, cubic_knots, 8, cubic_knots, 12, 3, &patch[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluEndSurface(nb);
    printf(" three patches in s\n");
    gluBeginSurface(nb);
    gluNurbsSurface(nb, 10, knots6, 8, cubic_knots, 12, 3, &wide[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluEndSurface(nb);
    printf(" rational quadratic\n");
    gluBeginSurface(nb);
    gluNurbsSurface(nb, 6, q_knots, 6, q_knots, 12, 4, &rpatch[0][0][0], 3, 3, GL_MAP2_VERTEX_4);
    gluEndSurface(nb);
    printf(" cubic by quadratic, two spans in t\n");
    gluBeginSurface(nb);
    gluNurbsSurface(nb, 8, cubic_knots, 7, q2_knots, 12, 3, &patch[0][0][0], 4, 3, GL_MAP2_VERTEX_3);
    gluEndSurface(nb);
    printf(" bilinear with colour\n");
    gluBeginSurface(nb);
    gluNurbsSurface(nb, 4, l_knots, 4, l_knots, 6, 3, &patch[0][0][0], 2, 2, GL_MAP2_VERTEX_3);
    gluNurbsSurface(nb, 4, l_knots, 4, l_knots, 8, 4, &colors[0][0], 2, 2, GL_MAP2_COLOR_4);
    gluEndSurface(nb);
}

int main(void)
{
    static const GLenum methods[] = {GLU_PATH_LENGTH, GLU_PARAMETRIC_ERROR, GLU_DOMAIN_DISTANCE,
                                     GLU_OBJECT_PATH_LENGTH, GLU_OBJECT_PARAMETRIC_ERROR};
    static const float tolerances[] = {50, 0.5f, 4, 1, 0.05f};
    static const GLenum properties[] = {GLU_SAMPLING_METHOD, GLU_SAMPLING_TOLERANCE, GLU_PARAMETRIC_TOLERANCE,
                                        GLU_U_STEP, GLU_V_STEP, GLU_DISPLAY_MODE, GLU_CULLING,
                                        GLU_AUTO_LOAD_MATRIX, GLU_NURBS_MODE};
    int i, j, m, t;
    float f;

    begin_trace();
    for (i = 0; i < 6; i++)
        for (j = 0; j < 4; j++) {
            wide[i][j][0] = i * 0.6f;
            wide[i][j][1] = (float)j;
            wide[i][j][2] = (float)((i * 7 + j * 3) % 5) * 0.3f;
        }
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            float w = (i == 1 || j == 1) ? 0.7f : 1.0f;
            rpatch[i][j][0] = i * w;
            rpatch[i][j][1] = j * w;
            rpatch[i][j][2] = (i == 1 && j == 1) ? 2 * w : 0;
            rpatch[i][j][3] = w;
        }

    nb = gluNewNurbsRenderer();
    gluNurbsCallback(nb, GLU_NURBS_ERROR, (_GLUfuncptr)cb_error);
    printf("defaults\n");
    for (i = 0; i < (int)(sizeof properties / sizeof properties[0]); i++) {
        gluGetNurbsProperty(nb, properties[i], &f);
        printf("  %u = %g\n", properties[i], f);
    }
    gluNurbsProperty(nb, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
    gluNurbsCallback(nb, GLU_NURBS_BEGIN, (_GLUfuncptr)cb_begin);
    gluNurbsCallback(nb, GLU_NURBS_END, (_GLUfuncptr)cb_end);
    gluNurbsCallback(nb, GLU_NURBS_VERTEX, (_GLUfuncptr)cb_vertex);
    gluNurbsCallback(nb, GLU_NURBS_COLOR, (_GLUfuncptr)cb_color);
    gluNurbsCallback(nb, GLU_NURBS_TEXTURE_COORD, (_GLUfuncptr)cb_tex);

    for (m = 0; m < 5; m++)
        for (t = 0; t < 3; t++) {
            method(methods[m], tolerances[m] * (t == 0 ? 1.0f : t == 1 ? 0.25f : 4.0f));
            curves();
        }

    printf("curve with colour and texture maps\n");
    method(GLU_PATH_LENGTH, 30);
    gluBeginCurve(nb);
    gluNurbsCurve(nb, 8, cubic_knots, 4, &colors[0][0], 4, GL_MAP1_COLOR_4);
    gluNurbsCurve(nb, 8, cubic_knots, 3, &points[0][0], 4, GL_MAP1_TEXTURE_COORD_2);
    gluNurbsCurve(nb, 8, cubic_knots, 3, &points[0][0], 4, GL_MAP1_VERTEX_3);
    gluEndCurve(nb);

    printf("a magnified view\n");
    glPushMatrix();
    glScalef(5, 5, 5);
    curves();
    glPopMatrix();

    printf("surfaces without normals\n");
    for (t = 0; t < 3; t++) {
        method(GLU_DOMAIN_DISTANCE, t == 0 ? 4.0f : t == 1 ? 1.5f : 9.0f);
        surfaces();
    }
    printf("surfaces with normals\n");
    gluNurbsCallback(nb, GLU_NURBS_NORMAL, (_GLUfuncptr)cb_normal);
    for (t = 0; t < 2; t++) {
        method(GLU_DOMAIN_DISTANCE, t == 0 ? 3.0f : 2.0f);
        surfaces();
    }
    printf("fewer u steps than v steps\n");
    gluNurbsProperty(nb, GLU_U_STEP, 2);
    gluNurbsProperty(nb, GLU_V_STEP, 5);
    surfaces();

    printf("surfaces under every method\n");
    gluDeleteNurbsRenderer(nb);
    nb = new_renderer(1);
    for (m = 0; m < 5; m++) {
        if (methods[m] == GLU_DOMAIN_DISTANCE)
            continue;
        for (t = 0; t < 3; t++) {
            method(methods[m], tolerances[m] * (t == 0 ? 1.0f : t == 1 ? 0.3f : 3.7f));
            surfaces();
        }
    }

    printf("a magnified, rotated view\n");
    method(GLU_PATH_LENGTH, 20);
    glPushMatrix();
    glRotatef(30, 0, 0, 1);
    glScalef(1.5f, 1.5f, 1.5f);
    surfaces();
    method(GLU_PARAMETRIC_ERROR, 0.7f);
    surfaces();
    glPopMatrix();
    printf("a perspective view\n");
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluPerspective(50, 4.0 / 3.0, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glTranslatef(-1.5f, -1.5f, -6);
    glRotatef(-50, 1, 0, 0);
    method(GLU_PATH_LENGTH, 15);
    surfaces();
    printf("matrices loaded by hand\n");
    {
        GLfloat model[16], proj[16];
        GLint view[4] = {0, 0, 200, 100};
        glGetFloatv(GL_MODELVIEW_MATRIX, model);
        glGetFloatv(GL_PROJECTION_MATRIX, proj);
        gluNurbsProperty(nb, GLU_AUTO_LOAD_MATRIX, GL_FALSE);
        gluLoadSamplingMatrices(nb, model, proj, view);
        glLoadIdentity();
        surfaces();
        gluNurbsProperty(nb, GLU_AUTO_LOAD_MATRIX, GL_TRUE);
    }
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    printf("object-space methods, scaled\n");
    glPushMatrix();
    glScalef(3, 3, 3);
    method(GLU_OBJECT_PATH_LENGTH, 0.7f);
    surfaces();
    method(GLU_OBJECT_PARAMETRIC_ERROR, 0.03f);
    surfaces();
    glPopMatrix();

    printf("a step limit below the tolerance's: subdivided patches\n");
    gluNurbsProperty(nb, GLU_U_STEP, 4);
    gluNurbsProperty(nb, GLU_V_STEP, 3);
    method(GLU_PATH_LENGTH, 20);
    surfaces();
    method(GLU_PARAMETRIC_ERROR, 0.3f);
    surfaces();
    gluNurbsProperty(nb, GLU_U_STEP, 100);
    gluNurbsProperty(nb, GLU_V_STEP, 100);

    printf("data callbacks\n");
    gluNurbsCallbackData(nb, &tag);
    gluNurbsCallback(nb, GLU_NURBS_BEGIN_DATA, (_GLUfuncptr)cbd_begin);
    gluNurbsCallback(nb, GLU_NURBS_END_DATA, (_GLUfuncptr)cbd_end);
    gluNurbsCallback(nb, GLU_NURBS_VERTEX_DATA, (_GLUfuncptr)cbd_vertex);
    gluNurbsCallback(nb, GLU_NURBS_NORMAL, NULL);
    method(GLU_DOMAIN_DISTANCE, 2);
    gluBeginCurve(nb);
    gluNurbsCurve(nb, 8, cubic_knots, 3, &points[0][0], 4, GL_MAP1_VERTEX_3);
    gluEndCurve(nb);
    gluBeginSurface(nb);
    gluNurbsSurface(nb, 4, l_knots, 4, l_knots, 6, 3, &patch[0][0][0], 2, 2, GL_MAP2_VERTEX_3);
    gluEndSurface(nb);
    printf("implicit begin and end\n");
    gluNurbsCurve(nb, 8, cubic_knots, 3, &points[0][0], 4, GL_MAP1_VERTEX_3);

    printf("errors\n");
    gluEndSurface(nb);
    gluEndCurve(nb);
    gluEndTrim(nb);
    gluBeginCurve(nb);
    gluBeginCurve(nb);
    gluEndCurve(nb);
    gluNurbsCurve(nb, 8, cubic_knots, 3, &points[0][0], 0, GL_MAP1_VERTEX_3);
    gluNurbsCurve(nb, 8, cubic_knots, 3, &points[0][0], 30, GL_MAP1_VERTEX_3);
    gluNurbsCurve(nb, 3, cubic_knots, 3, &points[0][0], 2, GL_MAP1_VERTEX_3);
    {
        static float empty[4] = {0, 1, 1, 1};
        static float decreasing[6] = {0, 0, 1, 0.5f, 2, 2};
        static float too_many[8] = {0, 1, 1, 1, 1, 2, 3, 4};
        gluNurbsCurve(nb, 4, empty, 3, &points[0][0], 2, GL_MAP1_VERTEX_3);
        gluNurbsCurve(nb, 6, decreasing, 3, &points[0][0], 2, GL_MAP1_VERTEX_3);
        gluNurbsCurve(nb, 8, too_many, 3, &points[0][0], 2, GL_MAP1_VERTEX_3);
    }
    gluNurbsCurve(nb, 8, cubic_knots, 3, &points[0][0], 4, 0x1234);
    gluNurbsCurve(nb, 8, cubic_knots, -3, &points[0][0], 4, GL_MAP1_VERTEX_3);
    gluNurbsCurve(nb, 8, cubic_knots, 3, NULL, 4, GL_MAP1_VERTEX_3);
    gluNurbsProperty(nb, 0x1234, 1);
    gluNurbsProperty(nb, GLU_SAMPLING_METHOD, 5);
    gluNurbsProperty(nb, GLU_DISPLAY_MODE, 5);
    gluNurbsProperty(nb, GLU_NURBS_MODE, 5);
    gluGetNurbsProperty(nb, 0x1234, &f);
    gluNurbsCallback(nb, 0x1234, NULL);
    gluPwlCurve(nb, 2, cubic_knots, 2, GLU_MAP1_TRIM_2);
    gluBeginTrim(nb);
    gluEndTrim(nb);
    gluEndSurface(nb);
    gluBeginSurface(nb);
    gluBeginSurface(nb);
    gluBeginTrim(nb);
    gluBeginTrim(nb);
    gluPwlCurve(nb, 2, cubic_knots, 2, GL_MAP1_VERTEX_3);
    gluPwlCurve(nb, -2, cubic_knots, 2, GLU_MAP1_TRIM_2);
    gluEndSurface(nb);
    printf("a curve without geometry\n");
    gluBeginCurve(nb);
    gluNurbsCurve(nb, 8, cubic_knots, 4, &colors[0][0], 4, GL_MAP1_COLOR_4);
    gluEndCurve(nb);
    gluDeleteNurbsRenderer(nb);
    printf("done\n");
    return 0;
}
