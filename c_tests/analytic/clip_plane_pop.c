/* glPopAttrib restores a user clip plane's equation and enable together
 * (OpenGL 1.5 §6.1.14: GL_TRANSFORM_BIT holds both, GL_ENABLE_BIT the
 * enable), and clipping then uses the restored equation.
 * State A: plane 1 = (1, 2, 3, 4) (keeps the whole picture) enabled. Pushed
 * with a mask, then B: plane 1 = (-1, 0, 0, 0) (keeps x <= 0) and disabled;
 * popped. A rectangle over x in [0.1, 0.9] is drawn and the raster position
 * set at x = 0.5; printed: whether the pixel at x = 0.75 is lit, the raster
 * position's validity, and glGetClipPlane's first coefficient.
 * Expected for every mask that holds GL_TRANSFORM_BIT: lit 255, valid 1,
 * plane 1. Mesa 22.3 (both drivers), for GL_ENABLE_BIT | GL_TRANSFORM_BIT
 * and GL_ALL_ATTRIB_BITS: glGetClipPlane answers 1 but drawing and the
 * raster position still clip with B's plane (lit 0, valid 0), and go on
 * doing so after glClipPlane sets A's equation again (the same values as
 * stored, so nothing is updated). GL_TRANSFORM_BIT alone is right. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>

#define W 16
#define H 16
static unsigned char buf[W * H * 4];

int main(void)
{
    static const GLdouble keep[4] = {1, 2, 3, 4}, cut[4] = {-1, 0, 0, 0};
    static const GLbitfield masks[3] = {GL_TRANSFORM_BIT, GL_ENABLE_BIT | GL_TRANSFORM_BIT, GL_ALL_ATTRIB_BITS};
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    int m;
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H))
        return 1;
    for (m = 0; m < 3; m++) {
        GLubyte px[4];
        GLint valid;
        GLdouble eq[4];
        glClipPlane(GL_CLIP_PLANE1, keep);
        glEnable(GL_CLIP_PLANE1);
        glPushAttrib(masks[m]);
        glClipPlane(GL_CLIP_PLANE1, cut);
        glDisable(GL_CLIP_PLANE1);
        glPopAttrib();
        glClear(GL_COLOR_BUFFER_BIT);
        glRectf(0.1f, 0.1f, 0.9f, 0.9f);
        glReadPixels(14, 12, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        glRasterPos2f(0.5f, 0.25f);
        glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
        glGetClipPlane(GL_CLIP_PLANE1, eq);
        printf("mask %x lit %d valid %d plane %g\n", masks[m], px[0], valid, eq[0]);
    }
    return glGetError() == GL_NO_ERROR ? 0 : 3;
}
