/* Prints every GLU NURBS tessellator-mode callback for a bicubic patch
 * trimmed to one counter-clockwise loop inside its domain that SGI does
 * not cut (no clockwise turn at an extreme in u or v): a rectangle (SGI's
 * rectangle triangulation), a triangle, a hexagon, a pentagon with a
 * horizontal top edge, a 200-gon, two non-convex loops monotone in u and
 * v (SGI's monotone-polygon triangulation over the loop's own grid), loops
 * narrower than a step in u, in v or both (SGI's narrow cases: one
 * monotone polygon, or a strip of a convex one), and a quadrilateral of
 * straight order-2 NURBS sides (each side one directed line of many
 * points), under path length 20 and 7 and domain distance 6 by 4 and 13
 * by 17. Built against SGI's GLU
 * (the system's) and softgl's; tests/nurbs.rs compares the traces line for
 * line. */
#include "trace.h"
static GLUnurbs *nb;
static float cubic_knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
static void surface_begin(const char *name)
{
    printf(" %s\n", name);
    gluBeginSurface(nb);
    gluNurbsSurface(nb, 8, cubic_knots, 8, cubic_knots, 12, 3, &patch[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluBeginTrim(nb);
}

static void surface_end(void)
{
    gluEndTrim(nb);
    gluEndSurface(nb);
}

/* The patch trimmed to the closed piecewise-linear loop through pts. */
static void loop(const char *name, int count, GLfloat (*pts)[2])
{
    GLfloat l[300][2];
    int i;
    for (i = 0; i < count; i++) {
        l[i][0] = pts[i][0];
        l[i][1] = pts[i][1];
    }
    l[count][0] = pts[0][0];
    l[count][1] = pts[0][1];
    surface_begin(name);
    gluPwlCurve(nb, count + 1, &l[0][0], 2, GLU_MAP1_TRIM_2);
    surface_end();
}
static void cases(void)
{
    static GLfloat rect[4][2] = {{0.25f, 0.3f}, {0.8f, 0.3f}, {0.8f, 0.7f}, {0.25f, 0.7f}};
    static GLfloat hex[6][2] = {{0.4f, 0.1f}, {0.7f, 0.15f}, {0.9f, 0.5f}, {0.65f, 0.88f}, {0.3f, 0.8f}, {0.12f, 0.45f}};
    static GLfloat tri[3][2] = {{0.1f, 0.1f}, {0.9f, 0.3f}, {0.3f, 0.85f}};
    static GLfloat flat_top[5][2] = {{0.5f, 0.1f}, {0.85f, 0.4f}, {0.8f, 0.7f}, {0.2f, 0.7f}, {0.15f, 0.4f}};
    static GLfloat stair[6][2] = {{0.2f, 0.15f}, {0.85f, 0.2f}, {0.8f, 0.5f}, {0.55f, 0.58f}, {0.5f, 0.85f}, {0.15f, 0.6f}};
    static GLfloat dented[8][2] = {{0.3f, 0.1f}, {0.6f, 0.12f}, {0.62f, 0.3f}, {0.9f, 0.35f},
                                   {0.85f, 0.9f}, {0.4f, 0.88f}, {0.38f, 0.6f}, {0.1f, 0.55f}};
    static GLfloat tall[6][2] = {{0.45f, 0.1f}, {0.52f, 0.12f}, {0.55f, 0.5f}, {0.5f, 0.9f}, {0.44f, 0.85f}, {0.42f, 0.4f}};
    static GLfloat wide[6][2] = {{0.1f, 0.45f}, {0.5f, 0.4f}, {0.9f, 0.44f}, {0.88f, 0.55f}, {0.5f, 0.58f}, {0.12f, 0.52f}};
    static GLfloat flat_tri[3][2] = {{0.1f, 0.45f}, {0.9f, 0.5f}, {0.4f, 0.6f}};
    static GLfloat small[5][2] = {{0.5f, 0.5f}, {0.6f, 0.52f}, {0.62f, 0.6f}, {0.55f, 0.65f}, {0.48f, 0.58f}};
    static GLfloat quad_knots[7] = {0, 0, 1, 2, 3, 4, 4};
    static GLfloat quad[5][2] = {{0.2f, 0.15f}, {0.85f, 0.25f}, {0.75f, 0.85f}, {0.15f, 0.7f}, {0.2f, 0.15f}};
    static GLfloat round[200][2];
    int i;
    for (i = 0; i < 200; i++) {
        round[i][0] = 0.5f + 0.4f * (float)cos(i * 6.2831853 / 200);
        round[i][1] = 0.5f + 0.4f * (float)sin(i * 6.2831853 / 200);
    }
    loop("rect", 4, rect);
    loop("hexagon", 6, hex);
    loop("triangle", 3, tri);
    loop("flat top", 5, flat_top);
    loop("round", 200, round);
    loop("stair", 6, stair);
    loop("dented", 8, dented);
    loop("tall", 6, tall);
    loop("wide", 6, wide);
    loop("flat triangle", 3, flat_tri);
    loop("small", 5, small);
    surface_begin("straight NURBS sides");
    gluNurbsCurve(nb, 7, quad_knots, 2, &quad[0][0], 2, GLU_MAP1_TRIM_2);
    surface_end();
}
int main(void)
{
    begin_trace();
    nb = new_tessellator();
    printf("path length 20\n");
    gluNurbsProperty(nb, GLU_SAMPLING_TOLERANCE, 20);
    cases();
    printf("path length 7\n");
    gluNurbsProperty(nb, GLU_SAMPLING_TOLERANCE, 7);
    cases();
    gluDeleteNurbsRenderer(nb);
    nb = new_tessellator();
    printf("domain distance 6 by 4\n");
    gluNurbsProperty(nb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(nb, GLU_U_STEP, 6);
    gluNurbsProperty(nb, GLU_V_STEP, 4);
    cases();
    printf("domain distance 13 by 17\n");
    gluNurbsProperty(nb, GLU_U_STEP, 13);
    gluNurbsProperty(nb, GLU_V_STEP, 17);
    cases();
    return 0;
}
