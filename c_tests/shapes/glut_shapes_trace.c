/* Records the geometry of every GLUT shape (trace.h), for comparison of
 * softgl's GLUT with freeglut: each call in its own section, solid and wire,
 * with ordinary, coarse and degenerate subdivisions. The first display
 * writes the record to $TRACE_OUT and exits.
 *
 *   cc glut_shapes_trace.c -rdynamic -lglut -lGL -lm -ldl
 */
#include "trace.h"
#include <GL/freeglut.h>

static char label[128];

#define SHAPE(call)                                                                                                    \
    do {                                                                                                               \
        snprintf(label, sizeof label, "%s", #call);                                                                    \
        trace_section(label);                                                                                          \
        call;                                                                                                          \
        trace_stop();                                                                                                  \
    } while (0)

static void display(void)
{
    static double offset[3] = {0.25, -0.5, 0.125};
    static double origin[3] = {0, 0, 0};
    GLfloat n[4];

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    trace_open("glut_shapes.trace");

    SHAPE(glutSolidCube(1.0));
    SHAPE(glutSolidCube(0.75));
    SHAPE(glutWireCube(1.0));
    SHAPE(glutWireCube(2.5));
    SHAPE(glutSolidTetrahedron());
    SHAPE(glutWireTetrahedron());
    SHAPE(glutSolidOctahedron());
    SHAPE(glutWireOctahedron());
    SHAPE(glutSolidDodecahedron());
    SHAPE(glutWireDodecahedron());
    SHAPE(glutSolidIcosahedron());
    SHAPE(glutWireIcosahedron());
    SHAPE(glutSolidRhombicDodecahedron());
    SHAPE(glutWireRhombicDodecahedron());

    SHAPE(glutSolidSphere(1.0, 16, 12));
    SHAPE(glutSolidSphere(0.7, 5, 2));
    SHAPE(glutSolidSphere(1.0, 3, 3));
    SHAPE(glutSolidSphere(1.0, 0, 4));
    SHAPE(glutSolidSphere(1.0, 8, 1));
    SHAPE(glutWireSphere(1.0, 16, 12));
    SHAPE(glutWireSphere(0.5, 7, 3));

    SHAPE(glutSolidCone(1.0, 2.0, 16, 8));
    SHAPE(glutSolidCone(0.5, 1.5, 5, 1));
    SHAPE(glutSolidCone(1.0, 1.0, 4, 0));
    SHAPE(glutWireCone(1.0, 2.0, 16, 8));
    SHAPE(glutWireCone(0.5, 1.5, 3, 2));

    SHAPE(glutSolidCylinder(1.0, 2.0, 16, 8));
    SHAPE(glutSolidCylinder(0.5, 1.5, 5, 1));
    SHAPE(glutWireCylinder(1.0, 2.0, 16, 8));
    SHAPE(glutWireCylinder(0.5, 1.5, 3, 2));

    SHAPE(glutSolidTorus(0.3, 1.0, 12, 24));
    SHAPE(glutSolidTorus(0.25, 0.75, 3, 4));
    SHAPE(glutSolidTorus(0.25, 0.75, 1, 4));
    SHAPE(glutWireTorus(0.3, 1.0, 12, 24));
    SHAPE(glutWireTorus(0.25, 0.75, 3, 5));

    SHAPE(glutSolidSierpinskiSponge(0, origin, 1.0));
    SHAPE(glutSolidSierpinskiSponge(2, offset, 1.5));
    SHAPE(glutWireSierpinskiSponge(1, offset, 0.5));
    SHAPE(glutWireSierpinskiSponge(-1, offset, 0.5));

    /* The teapots cache their normals from the first size drawn. */
    SHAPE(glutSolidTeapot(1.0));
    SHAPE(glutSolidTeapot(0.5));
    SHAPE(glutWireTeapot(0.75));
    SHAPE(glutWireTeapot(1.0));
    SHAPE(glutSolidTeacup(1.0));
    SHAPE(glutWireTeacup(1.0));
    SHAPE(glutSolidTeaspoon(1.0));
    SHAPE(glutWireTeaspoon(1.0));

    /* Normals shown as lines (solid shapes only). */
    glutSetOption(GLUT_GEOMETRY_VISUALIZE_NORMALS, 1);
    glNormal3f(0.0f, 0.6f, 0.8f);
    SHAPE(glutSolidOctahedron());
    SHAPE(glutWireOctahedron());
    SHAPE(glutSolidSphere(0.5, 4, 3));
    SHAPE(glutSolidTeaspoon(1.0));
    glutSetOption(GLUT_GEOMETRY_VISUALIZE_NORMALS, 0);

    /* Shapes leave the current normal and texture coordinates alone. */
    glNormal3f(0.25f, 0.5f, 0.75f);
    glTexCoord2f(0.125f, 0.375f);
    glutSolidCube(1.0);
    glutSolidTeapot(1.0);
    glGetFloatv(GL_CURRENT_NORMAL, n);
    fprintf(stderr, "current normal %g %g %g\n", n[0], n[1], n[2]);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, n);
    fprintf(stderr, "current texcoord %g %g %g %g\n", n[0], n[1], n[2], n[3]);

    trace_close();
    exit(0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DEPTH | GLUT_SINGLE);
    glutInitWindowSize(64, 64);
    glutCreateWindow("shapes trace");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
