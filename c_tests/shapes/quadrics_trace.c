/* Records the geometry of GLU quadrics (trace.h) in every draw style,
 * normal mode, orientation and texture setting, plus degenerate arguments
 * and the error callback, for comparison of softgl's GLU with Mesa's
 * (SGI's). Errors are written into the record where they happen.
 *
 *   cc quadrics_trace.c -rdynamic -lOSMesa -lGLU -lGL -lm -ldl
 *   ./a.out out.trace
 *
 * Left out: the combinations for which SGI's code reads values it never
 * computed (flat normals with GLU_POINT, and with GLU_SILHOUETTE for
 * spheres and cylinders; a smooth untextured filled sphere with more
 * stacks than slices, whose south pole normal is read past the table).
 */
#include "trace.h"
#include <GL/osmesa.h>
#include <GL/glu.h>

static GLUquadric *q;
static char label[200];

static void GLAPIENTRY on_error(GLenum e)
{
    char text[64];
    snprintf(text, sizeof text, "error %u", e);
    trace_note(text);
}

static void GLAPIENTRY other_error(GLenum e)
{
    char text[64];
    snprintf(text, sizeof text, "other error %u", e);
    trace_note(text);
}

static const char *style_name(GLenum s)
{
    return s == GLU_FILL ? "fill" : s == GLU_LINE ? "line" : s == GLU_SILHOUETTE ? "silhouette" : "point";
}

static const char *normal_name(GLenum n)
{
    return n == GLU_SMOOTH ? "smooth" : n == GLU_FLAT ? "flat" : "none";
}

#define DRAW(call)                                                                                                     \
    do {                                                                                                               \
        snprintf(label, sizeof label, "%s %s %s %s tex=%d", #call, style_name(style), normal_name(normals),            \
                 orient == GLU_OUTSIDE ? "outside" : "inside", tex);                                                   \
        trace_section(label);                                                                                          \
        call;                                                                                                          \
        trace_stop();                                                                                                  \
    } while (0)

#define PLAIN(call)                                                                                                    \
    do {                                                                                                               \
        trace_section(#call);                                                                                          \
        call;                                                                                                          \
        trace_stop();                                                                                                  \
    } while (0)

int main(int argc, char **argv)
{
    static const GLenum styles[] = {GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT};
    static const GLenum normal_modes[] = {GLU_SMOOTH, GLU_FLAT, GLU_NONE};
    static const GLenum orients[] = {GLU_OUTSIDE, GLU_INSIDE};
    GLubyte *buffer = calloc(32 * 32, 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    int a, b, c, tex;

    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 32, 32)) {
        fprintf(stderr, "no context\n");
        return 1;
    }
    trace_open(argc > 1 ? argv[1] : "quadrics.trace");
    q = gluNewQuadric();
    gluQuadricCallback(q, GLU_ERROR, (_GLUfuncptr)on_error);

    for (a = 0; a < 4; a++)
        for (b = 0; b < 3; b++)
            for (c = 0; c < 2; c++)
                for (tex = 0; tex < 2; tex++) {
                    GLenum style = styles[a], normals = normal_modes[b], orient = orients[c];
                    int flat_undefined = normals == GLU_FLAT && (style == GLU_POINT || style == GLU_SILHOUETTE);
                    gluQuadricDrawStyle(q, style);
                    gluQuadricNormals(q, normals);
                    gluQuadricOrientation(q, orient);
                    gluQuadricTexture(q, (GLboolean)tex);
                    if (!flat_undefined) {
                        DRAW(gluSphere(q, 1.0, 12, 8));
                        DRAW(gluSphere(q, 0.5, 5, 3));
                        DRAW(gluSphere(q, 0.75, 4, 1));
                        DRAW(gluCylinder(q, 1.0, 0.5, 2.0, 10, 3));
                        DRAW(gluCylinder(q, 0.5, 0.0, 1.5, 7, 2));
                        DRAW(gluCylinder(q, 0.0, 0.5, 1.0, 3, 1));
                    }
                    DRAW(gluDisk(q, 0.3, 1.0, 12, 3));
                    DRAW(gluDisk(q, 0.0, 1.0, 8, 2));
                    DRAW(gluDisk(q, 0.5, 0.5, 6, 2));
                    DRAW(gluPartialDisk(q, 0.25, 1.0, 10, 3, 30.0, 120.0));
                    DRAW(gluPartialDisk(q, 0.0, 1.0, 6, 2, -45.0, -90.0));
                    DRAW(gluPartialDisk(q, 0.5, 0.5, 5, 1, 10.0, 200.0));
                    DRAW(gluPartialDisk(q, 0.2, 0.8, 4, 2, 0.0, 360.0));
                }

    /* Defaults back, then degenerate arguments and limits. */
    gluQuadricDrawStyle(q, GLU_FILL);
    gluQuadricNormals(q, GLU_SMOOTH);
    gluQuadricOrientation(q, GLU_OUTSIDE);
    gluQuadricTexture(q, GL_FALSE);
    PLAIN(gluSphere(q, 1.0, 1, 4));
    PLAIN(gluSphere(q, 1.0, 4, 0));
    PLAIN(gluSphere(q, -1.0, 4, 4));
    PLAIN(gluSphere(q, 0.0, 3, 2));
    PLAIN(gluSphere(q, 1.0, 300, 2));
    PLAIN(gluCylinder(q, 1.0, 1.0, 1.0, 1, 1));
    PLAIN(gluCylinder(q, 1.0, 1.0, 1.0, 3, 0));
    PLAIN(gluCylinder(q, -1.0, 1.0, 1.0, 3, 1));
    PLAIN(gluCylinder(q, 1.0, -1.0, 1.0, 3, 1));
    PLAIN(gluCylinder(q, 1.0, 1.0, -1.0, 3, 1));
    PLAIN(gluCylinder(q, 0.0, 0.0, 0.0, 3, 1));
    PLAIN(gluCylinder(q, 1.0, 0.5, 0.0, 4, 2));
    PLAIN(gluCylinder(q, 1.0, 1.0, 1.0, 250, 1));
    PLAIN(gluDisk(q, 0.0, 1.0, 1, 1));
    PLAIN(gluDisk(q, 0.0, 1.0, 3, 0));
    PLAIN(gluDisk(q, 0.0, 0.0, 3, 1));
    PLAIN(gluDisk(q, -0.5, 1.0, 3, 1));
    PLAIN(gluDisk(q, 1.5, 1.0, 3, 1));
    PLAIN(gluPartialDisk(q, 0.0, 1.0, 4, 1, 0.0, 400.0));
    PLAIN(gluPartialDisk(q, 0.0, 1.0, 4, 1, 90.0, -400.0));
    PLAIN(gluPartialDisk(q, 0.5, 1.0, 4, 1, 90.0, 0.0));
    PLAIN(gluPartialDisk(q, 0.5, 1.0, 4, 1, 90.0, -360.0));

    /* Bad settings: reported, the setting kept. */
    PLAIN(gluQuadricDrawStyle(q, GL_LINE));
    PLAIN(gluQuadricNormals(q, GL_FLAT));
    PLAIN(gluQuadricOrientation(q, GL_FRONT));
    PLAIN(gluSphere(q, 0.5, 3, 2));
    /* A callback for another event is an error for the current callback. */
    PLAIN(gluQuadricCallback(q, GLU_TESS_BEGIN, (_GLUfuncptr)other_error));
    gluQuadricCallback(q, GLU_ERROR, (_GLUfuncptr)other_error);
    PLAIN(gluSphere(q, 1.0, 1, 1));
    gluQuadricCallback(q, GLU_ERROR, NULL);
    PLAIN(gluSphere(q, 1.0, 1, 1));
    gluDeleteQuadric(q);

    trace_close();
    return 0;
}
