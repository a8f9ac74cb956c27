/* Prints every GLU NURBS tessellator-mode callback for trimmed surfaces: a
 * hole bounded by a piecewise-linear loop, a hole bounded by a rational
 * NURBS circle, a hole bounded by a cubic NURBS arch and a line, an outer
 * trimming loop smaller than the domain, and two holes, on a bicubic patch
 * in an orthographic view: filled (path length, domain distance, path
 * length with step limits low enough that SGI halves the cells) and
 * outlined (GLU_OUTLINE_PATCH: path length, parametric error, domain
 * distance, with untrimmed surfaces of one to three patches too); then
 * untrimmed surfaces under GLU_OUTLINE_POLYGON, GLU_CULLING with patches
 * partly and wholly out of view, a colour map that varies far more than
 * its flat vertex map, and a trimmed surface of three by two patches,
 * filled and outlined. The same program is built against SGI's GLU
 * (the system's) and softgl's; tests/nurbs.rs compares the two traces line
 * for line (the filled part and the outlined part in separate tests). */
#include "trace.h"



static GLUnurbs *nb;
static float cubic_knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};

/* The whole domain, counter-clockwise. */
static void border(void)
{
    static GLfloat edge[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
    gluBeginTrim(nb);
    gluPwlCurve(nb, 5, &edge[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(nb);
}

/* A clockwise quadrilateral hole. */
static void pwl_hole(float u0, float v0, float u1, float v1)
{
    GLfloat q[5][2] = {{u0, v0}, {u0 + 0.05f, v1}, {u1, v1 - 0.03f}, {u1, v0}, {u0, v0}};
    gluBeginTrim(nb);
    gluPwlCurve(nb, 5, &q[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(nb);
}

static void cases(void)
{
    /* A rational quadratic circle (four arcs) about (0.5, 0.5), clockwise. */
    static GLfloat circle[9][3];
    static GLfloat circle_knots[12] = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    /* A cubic arch closed by a line, clockwise. */
    static GLfloat arch[4][2] = {{0.3f, 0.4f}, {0.35f, 0.85f}, {0.7f, 0.8f}, {0.75f, 0.4f}};
    static GLfloat arch_close[2][2] = {{0.75f, 0.4f}, {0.3f, 0.4f}};
    /* An outer loop inside the domain, counter-clockwise. */
    static GLfloat diamond[5][2] = {{0.5f, 0.1f}, {0.9f, 0.45f}, {0.55f, 0.9f}, {0.15f, 0.5f}, {0.5f, 0.1f}};
    int i;

    for (i = 0; i < 9; i++) {
        static const float dx[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1};
        static const float dy[9] = {0, -1, -1, -1, 0, 1, 1, 1, 0};
        float w = (i % 2) ? 0.70710678f : 1.0f;
        circle[i][0] = (0.5f + 0.3f * dx[i]) * w;
        circle[i][1] = (0.5f + 0.3f * dy[i]) * w;
        circle[i][2] = w;
    }

    printf(" a piecewise-linear hole\n");
    gluBeginSurface(nb);
    gluNurbsSurface(nb, 8, cubic_knots, 8, cubic_knots, 12, 3, &patch[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    border();
    pwl_hole(0.3f, 0.35f, 0.7f, 0.6f);
    gluEndSurface(nb);

    printf(" a hole bounded by a NURBS curve\n");
    gluBeginSurface(nb);
    gluNurbsSurface(nb, 8, cubic_knots, 8, cubic_knots, 12, 3, &patch[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    border();
    gluBeginTrim(nb);
    gluNurbsCurve(nb, 12, circle_knots, 3, &circle[0][0], 3, GLU_MAP1_TRIM_3);
    gluEndTrim(nb);
    gluEndSurface(nb);

    printf(" a NURBS arch and a line\n");
    gluBeginSurface(nb);
    gluNurbsSurface(nb, 8, cubic_knots, 8, cubic_knots, 12, 3, &patch[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    border();
    gluBeginTrim(nb);
    gluNurbsCurve(nb, 8, cubic_knots, 2, &arch[0][0], 4, GLU_MAP1_TRIM_2);
    gluPwlCurve(nb, 2, &arch_close[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(nb);
    gluEndSurface(nb);

    printf(" an outer loop inside the domain\n");
    gluBeginSurface(nb);
    gluNurbsSurface(nb, 8, cubic_knots, 8, cubic_knots, 12, 3, &patch[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluBeginTrim(nb);
    gluPwlCurve(nb, 5, &diamond[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(nb);
    gluEndSurface(nb);

    printf(" two holes\n");
    gluBeginSurface(nb);
    gluNurbsSurface(nb, 8, cubic_knots, 8, cubic_knots, 12, 3, &patch[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    border();
    pwl_hole(0.15f, 0.2f, 0.4f, 0.45f);
    pwl_hole(0.55f, 0.5f, 0.85f, 0.8f);
    gluEndSurface(nb);
}

/* Untrimmed surfaces of one, two and three patches (outlined, SGI draws
 * the sampled borders of every patch). */
static void untrimmed(void)
{
    static float knots6[10] = {0, 0, 0, 0, 1, 3, 4, 4, 4, 4};
    static float q2_knots[7] = {0, 0, 0, 0.45f, 1, 1, 1};
    static float wide[6][4][3];
    int i, j;

    for (i = 0; i < 6; i++)
        for (j = 0; j < 4; j++) {
            wide[i][j][0] = i * 0.6f;
            wide[i][j][1] = (float)j;
            wide[i][j][2] = (float)((i * 7 + j * 3) % 5) * 0.3f;
        }
    printf(" bicubic\n");
    gluBeginSurface(nb);
    gluNurbsSurface(nb, 8, cubic_knots, 8, cubic_knots, 12, 3, &patch[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluEndSurface(nb);
    printf(" cubic by quadratic, two spans in t\n");
    gluBeginSurface(nb);
    gluNurbsSurface(nb, 8, cubic_knots, 7, q2_knots, 12, 3, &patch[0][0][0], 4, 3, GL_MAP2_VERTEX_3);
    gluEndSurface(nb);
    printf(" three patches in s\n");
    gluBeginSurface(nb);
    gluNurbsSurface(nb, 10, knots6, 8, cubic_knots, 12, 3, &wide[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluEndSurface(nb);
}

/* A trimmed surface of three patches in s and two in t: the domain's
 * border, a clockwise quadrilateral hole across the s = 1 and t = 0.45
 * breakpoints and a clockwise NURBS circle across s = 3 (SGI cuts the
 * arcs along every breakpoint and joins them along the cut lines). */
static void several_patches(void)
{
    static float knots6[10] = {0, 0, 0, 0, 1, 3, 4, 4, 4, 4};
    static float q2_knots[7] = {0, 0, 0, 0.45f, 1, 1, 1};
    static GLfloat edge[5][2] = {{0, 0}, {4, 0}, {4, 1}, {0, 1}, {0, 0}};
    static GLfloat hole[5][2] = {{0.5f, 0.2f}, {0.6f, 0.7f}, {2.2f, 0.65f}, {2.2f, 0.2f}, {0.5f, 0.2f}};
    static GLfloat circle_knots[12] = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    static float wide[6][4][3];
    static GLfloat circle[9][3];
    int i, j;

    for (i = 0; i < 6; i++)
        for (j = 0; j < 4; j++) {
            wide[i][j][0] = i * 0.6f;
            wide[i][j][1] = (float)j;
            wide[i][j][2] = (float)((i * 7 + j * 3) % 5) * 0.3f;
        }
    for (i = 0; i < 9; i++) {
        static const float dx[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1};
        static const float dy[9] = {0, -1, -1, -1, 0, 1, 1, 1, 0};
        float w = (i % 2) ? 0.70710678f : 1.0f;
        circle[i][0] = (3.1f + 0.5f * dx[i]) * w;
        circle[i][1] = (0.5f + 0.3f * dy[i]) * w;
        circle[i][2] = w;
    }
    gluBeginSurface(nb);
    gluNurbsSurface(nb, 10, knots6, 7, q2_knots, 12, 3, &wide[0][0][0], 4, 3, GL_MAP2_VERTEX_3);
    gluBeginTrim(nb);
    gluPwlCurve(nb, 5, &edge[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(nb);
    gluBeginTrim(nb);
    gluPwlCurve(nb, 5, &hole[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(nb);
    gluBeginTrim(nb);
    gluNurbsCurve(nb, 12, circle_knots, 3, &circle[0][0], 3, GLU_MAP1_TRIM_3);
    gluEndTrim(nb);
    gluEndSurface(nb);
}

int main(void)
{
    int i, j;

    begin_trace();

    nb = new_tessellator();
    printf("path length 20\n");
    gluNurbsProperty(nb, GLU_SAMPLING_TOLERANCE, 20);
    cases();
    printf("path length 60\n");
    gluNurbsProperty(nb, GLU_SAMPLING_TOLERANCE, 60);
    cases();
    gluDeleteNurbsRenderer(nb);

    nb = new_tessellator();
    printf("domain distance 6 by 4\n");
    gluNurbsProperty(nb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(nb, GLU_U_STEP, 6);
    gluNurbsProperty(nb, GLU_V_STEP, 4);
    cases();
    printf("subdivided trimmed patches, path length 20, steps at most 4 by 3\n");
    gluDeleteNurbsRenderer(nb);
    nb = new_tessellator();
    gluNurbsProperty(nb, GLU_SAMPLING_TOLERANCE, 20);
    gluNurbsProperty(nb, GLU_U_STEP, 4);
    gluNurbsProperty(nb, GLU_V_STEP, 3);
    cases();
    gluNurbsProperty(nb, GLU_U_STEP, 100);
    gluNurbsProperty(nb, GLU_V_STEP, 100);
    printf("outlined patches, path length 20\n");
    gluNurbsProperty(nb, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH);
    gluNurbsProperty(nb, GLU_SAMPLING_METHOD, GLU_PATH_LENGTH);
    gluNurbsProperty(nb, GLU_SAMPLING_TOLERANCE, 20);
    cases();
    untrimmed();
    printf("outlined patches, parametric error 0.2\n");
    gluNurbsProperty(nb, GLU_SAMPLING_METHOD, GLU_PARAMETRIC_ERROR);
    gluNurbsProperty(nb, GLU_PARAMETRIC_TOLERANCE, 0.2f);
    cases();
    untrimmed();
    gluDeleteNurbsRenderer(nb);
    nb = new_tessellator();
    printf("outlined patches, domain distance 6 by 4\n");
    gluNurbsProperty(nb, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH);
    gluNurbsProperty(nb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(nb, GLU_U_STEP, 6);
    gluNurbsProperty(nb, GLU_V_STEP, 4);
    cases();
    untrimmed();
    gluDeleteNurbsRenderer(nb);

    /* GLU_CULLING: patches wholly outside the view are dropped. */
    nb = new_tessellator();
    gluNurbsProperty(nb, GLU_CULLING, GL_TRUE);
    gluNurbsProperty(nb, GLU_SAMPLING_TOLERANCE, 20);
    glPushMatrix();
    glTranslatef(-3.5f, 0, 0);
    printf("culling, partly in view, filled\n");
    untrimmed();
    printf("culling, partly in view, outlined\n");
    gluNurbsProperty(nb, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH);
    untrimmed();
    glTranslatef(-2, 0, 0);
    printf("culling, out of view, outlined\n");
    cases();
    untrimmed();
    glPopMatrix();
    gluDeleteNurbsRenderer(nb);

    nb = new_tessellator();
    printf("outlined polygons, path length 20\n");
    gluNurbsProperty(nb, GLU_DISPLAY_MODE, GLU_OUTLINE_POLYGON);
    gluNurbsProperty(nb, GLU_SAMPLING_TOLERANCE, 20);
    untrimmed();
    printf("outlined polygons, domain distance 6 by 4\n");
    gluNurbsProperty(nb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(nb, GLU_U_STEP, 6);
    gluNurbsProperty(nb, GLU_V_STEP, 4);
    untrimmed();
    gluDeleteNurbsRenderer(nb);

    /* Only the vertex map sets the sampling: a flat bilinear patch with a
     * wildly varying bicubic colour map is sampled as the patch alone. */
    nb = new_tessellator();
    gluNurbsCallback(nb, GLU_NURBS_COLOR, (_GLUfuncptr)cb_color);
    {
        static float l_knots[4] = {0, 0, 1, 1};
        static float flat[2][2][3] = {{{0, 0, 0}, {0, 3, 0}}, {{3, 0, 0}, {3, 3, 0}}};
        static float colors[4][4][4];
        for (i = 0; i < 4; i++)
            for (j = 0; j < 4; j++) {
                colors[i][j][0] = (float)((i * 5 + j * 3) % 7) * 40.0f;
                colors[i][j][1] = (float)i;
                colors[i][j][2] = (float)j;
                colors[i][j][3] = 1;
            }
        printf("colour map over a flat patch, filled and outlined\n");
        gluNurbsProperty(nb, GLU_SAMPLING_TOLERANCE, 20);
        for (i = 0; i < 2; i++) {
            gluBeginSurface(nb);
            gluNurbsSurface(nb, 4, l_knots, 4, l_knots, 6, 3, &flat[0][0][0], 2, 2, GL_MAP2_VERTEX_3);
            gluNurbsSurface(nb, 8, cubic_knots, 8, cubic_knots, 16, 4, &colors[0][0][0], 4, 4, GL_MAP2_COLOR_4);
            gluEndSurface(nb);
            gluNurbsProperty(nb, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH);
        }
    }
    gluDeleteNurbsRenderer(nb);

    nb = new_tessellator();
    gluNurbsProperty(nb, GLU_SAMPLING_TOLERANCE, 20);
    printf("several patches, trimmed, path length 20, filled\n");
    several_patches();
    printf("several patches, trimmed, path length 20, outlined\n");
    gluNurbsProperty(nb, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH);
    several_patches();
    gluDeleteNurbsRenderer(nb);
    nb = new_tessellator();
    gluNurbsProperty(nb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(nb, GLU_U_STEP, 6);
    gluNurbsProperty(nb, GLU_V_STEP, 4);
    printf("several patches, trimmed, domain distance 6 by 4, filled\n");
    several_patches();
    printf("several patches, trimmed, domain distance 6 by 4, outlined\n");
    gluNurbsProperty(nb, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH);
    several_patches();
    gluDeleteNurbsRenderer(nb);
    printf("done\n");
    return 0;
}
