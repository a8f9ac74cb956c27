/* glWindowPos4*MESA (GL_MESA_window_pos): the raster position's x, y, z
 * (clamped to [0, 1], then mapped to the depth range) and w, always valid,
 * through the scalar and vector forms of each type. */
#include "../common.h"
#include <GL/glext.h>

typedef void (*f4_fn)(GLfloat, GLfloat, GLfloat, GLfloat);
typedef void (*d4_fn)(GLdouble, GLdouble, GLdouble, GLdouble);
typedef void (*i4_fn)(GLint, GLint, GLint, GLint);
typedef void (*s4_fn)(GLshort, GLshort, GLshort, GLshort);
typedef void (*sv_fn)(const GLshort *);
typedef void (*iv_fn)(const GLint *);
typedef void (*fv_fn)(const GLfloat *);
typedef void (*dv_fn)(const GLdouble *);
#define LOAD(type, name) type name = (type)OSMesaGetProcAddress(#name)

int main(void)
{
    static const GLshort sv[4] = {1, 2, 1, 3};
    static const GLint iv[4] = {-4, 5, 0, 7};
    static const GLfloat fv[4] = {2.25f, 3.5f, 0.75f, -1.5f};
    static const GLdouble dv[4] = {10.5, 11.25, 2.0, 0.5};
    begin_state_test();
    LOAD(f4_fn, glWindowPos4fMESA);
    LOAD(d4_fn, glWindowPos4dMESA);
    LOAD(i4_fn, glWindowPos4iMESA);
    LOAD(s4_fn, glWindowPos4sMESA);
    LOAD(sv_fn, glWindowPos4svMESA);
    LOAD(iv_fn, glWindowPos4ivMESA);
    LOAD(fv_fn, glWindowPos4fvMESA);
    LOAD(dv_fn, glWindowPos4dvMESA);
    glDepthRange(0.25, 0.75);
    glColor4f(0.5f, 0.25f, 1.0f, 1.0f);
    glWindowPos4fMESA(3.5f, 4.25f, 0.5f, 2.0f);
    SHOW_GET(GL_CURRENT_RASTER_POSITION, 4);
    SHOW_GET(GL_CURRENT_RASTER_POSITION_VALID, 1);
    SHOW_GET(GL_CURRENT_RASTER_COLOR, 4);
    glWindowPos4dMESA(-2.0, 8.0, 1.5, 4.0);
    SHOW_GET(GL_CURRENT_RASTER_POSITION, 4);
    glWindowPos4iMESA(6, 7, -1, 3);
    SHOW_GET(GL_CURRENT_RASTER_POSITION, 4);
    glWindowPos4sMESA(1, 1, 0, 0);
    SHOW_GET(GL_CURRENT_RASTER_POSITION, 4);
    glWindowPos4svMESA(sv);
    SHOW_GET(GL_CURRENT_RASTER_POSITION, 4);
    glWindowPos4ivMESA(iv);
    SHOW_GET(GL_CURRENT_RASTER_POSITION, 4);
    glWindowPos4fvMESA(fv);
    SHOW_GET(GL_CURRENT_RASTER_POSITION, 4);
    glWindowPos4dvMESA(dv);
    SHOW_GET(GL_CURRENT_RASTER_POSITION, 4);
    SHOW_GET(GL_CURRENT_RASTER_DISTANCE, 1);
    show_error("glWindowPos4*MESA");
    return end_state_test();
}
