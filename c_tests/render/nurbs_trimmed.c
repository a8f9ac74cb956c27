/* Trimmed NURBS surfaces, lit: the Red Book's hill with a hole bounded by
 * a NURBS trimming curve and a piecewise-linear one (GLU_MAP1_TRIM_2), and
 * a surface trimmed to a disc by a rational NURBS circle (GLU_MAP1_TRIM_3)
 * with a square hole. */
#include "../common.h"
#include "nurbs_hill.h"

int main(int argc, char **argv)
{
    static const GLfloat diffuse[4] = {0.8f, 0.6f, 0.3f, 1};

    return lit_hills(argc, argv, diffuse, hill);
}
