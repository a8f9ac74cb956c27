/* Trimmed NURBS surfaces whose single trimming loop SGI's GLU triangulates
 * whole (its monotone-polygon triangulation over the loop's own grid),
 * lit, with GL_AUTO_NORMAL: the Red Book's hill trimmed to a disc by a
 * rational NURBS circle (GLU_MAP1_TRIM_3) and to a piecewise-linear
 * hexagon, under path length and domain distance sampling. */
#include "../common.h"
#include "nurbs_hill.h"

/* The hill trimmed to one counter-clockwise loop: a circle of radius 0.42
 * (shape 0) or a hexagon (shape 1). */
static void trimmed_hill(GLUnurbs *nb, int shape)
{
    static GLfloat circle[9][3];
    static GLfloat hexagon[7][2] = {{0.4f, 0.08f}, {0.75f, 0.15f}, {0.93f, 0.5f}, {0.66f, 0.9f},
                                    {0.3f, 0.82f}, {0.1f, 0.45f}, {0.4f, 0.08f}};

    make_circle(circle, 0.42f);
    gluBeginSurface(nb);
    gluNurbsSurface(nb, 8, knots, 8, knots, 4 * 3, 3, &ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluBeginTrim(nb);
    if (shape == 0)
        gluNurbsCurve(nb, 12, circle_knots(), 3, &circle[0][0], 3, GLU_MAP1_TRIM_3);
    else
        gluPwlCurve(nb, 7, &hexagon[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(nb);
    gluEndSurface(nb);
}

int main(int argc, char **argv)
{
    static const GLfloat diffuse[4] = {0.3f, 0.7f, 0.5f, 1};

    return lit_hills(argc, argv, diffuse, trimmed_hill);
}
