/* State set to other values and read back in every type: conversions between
 * Boolean, Integer, Float and Double (colours map [-1,1] linearly onto the
 * integer range; other values round to the nearest integer; any non-zero
 * value is GL_TRUE), and clamping of values that GL clamps. */
#include "../common.h"

int main(void)
{
    begin_state_test();
    glColor4f(1.0f, 0.5f, -0.25f, 0.0f);
    SHOW_GET(GL_CURRENT_COLOR, 4);
    glColor3ub(255, 128, 0);
    SHOW_GET(GL_CURRENT_COLOR, 4);
    glColor4d(2.0, -3.0, 0.75, 0.2);
    SHOW_GET(GL_CURRENT_COLOR, 4);
    glColor3i(0x7fffffff, 0, -0x7fffffff - 1);
    SHOW_GET(GL_CURRENT_COLOR, 4);
    glNormal3f(0.5f, -2.5f, 3.7f);
    SHOW_GET(GL_CURRENT_NORMAL, 3);
    glNormal3b(127, -128, 64);
    SHOW_GET(GL_CURRENT_NORMAL, 3);
    glTexCoord2f(0.25f, -1.5f);
    SHOW_GET(GL_CURRENT_TEXTURE_COORDS, 4);
    glTexCoord4f(1, 2, 3, 4);
    SHOW_GET(GL_CURRENT_TEXTURE_COORDS, 4);
    glTexCoord1i(7);
    SHOW_GET(GL_CURRENT_TEXTURE_COORDS, 4);
    glEdgeFlag(GL_FALSE);
    SHOW_GET(GL_EDGE_FLAG, 1);
    glEdgeFlag(GL_TRUE);
    glClearColor(0.1f, 0.6f, 1.5f, -0.5f); /* clamped to [0,1] */
    SHOW_GET(GL_COLOR_CLEAR_VALUE, 4);
    glClearDepth(0.3);
    SHOW_GET(GL_DEPTH_CLEAR_VALUE, 1);
    glClearDepth(2.0);
    SHOW_GET(GL_DEPTH_CLEAR_VALUE, 1);
    glDepthRange(0.25, 0.75);
    SHOW_GET(GL_DEPTH_RANGE, 2);
    glDepthRange(-1.0, 3.0);
    SHOW_GET(GL_DEPTH_RANGE, 2);
    glDepthRange(1.0, 0.0);
    SHOW_GET(GL_DEPTH_RANGE, 2);
    glDepthFunc(GL_GEQUAL);
    SHOW_GET(GL_DEPTH_FUNC, 1);
    glDepthMask(GL_FALSE);
    SHOW_GET(GL_DEPTH_WRITEMASK, 1);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    SHOW_GET(GL_COLOR_WRITEMASK, 4);
    glViewport(3, 4, 50, 60);
    SHOW_GET(GL_VIEWPORT, 4);
    glShadeModel(GL_FLAT);
    SHOW_GET(GL_SHADE_MODEL, 1);
    glFrontFace(GL_CW);
    SHOW_GET(GL_FRONT_FACE, 1);
    glCullFace(GL_FRONT_AND_BACK);
    SHOW_GET(GL_CULL_FACE_MODE, 1);
    glPolygonMode(GL_FRONT, GL_LINE);
    SHOW_GET(GL_POLYGON_MODE, 2);
    glPolygonMode(GL_BACK, GL_POINT);
    SHOW_GET(GL_POLYGON_MODE, 2);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    SHOW_GET(GL_POLYGON_MODE, 2);
    glPointSize(2.5f);
    SHOW_GET(GL_POINT_SIZE, 1);
    glPointSize(3.5f);
    SHOW_GET(GL_POINT_SIZE, 1);
    glLineWidth(1.5f);
    SHOW_GET(GL_LINE_WIDTH, 1);
    glLineWidth(2.49f);
    SHOW_GET(GL_LINE_WIDTH, 1);
    SHOW_GET(GL_LINE_STIPPLE_PATTERN, 1);
    SHOW_GET(GL_LINE_STIPPLE_REPEAT, 1);
    glLineStipple(3, 0xabcd);
    SHOW_GET(GL_LINE_STIPPLE_PATTERN, 1);
    SHOW_GET(GL_LINE_STIPPLE_REPEAT, 1);
    glLineStipple(300, 0x1234);
    SHOW_GET(GL_LINE_STIPPLE_REPEAT, 1);
    glLineStipple(-5, 0x1234);
    SHOW_GET(GL_LINE_STIPPLE_REPEAT, 1);
    show_error("glLineStipple(-5)");
    glEnable(GL_LINE_STIPPLE);
    show_enabled("GL_LINE_STIPPLE", GL_LINE_STIPPLE);
    SHOW_GET(GL_LINE_STIPPLE, 1);
    glDisable(GL_LINE_STIPPLE);
    show_enabled("GL_LINE_STIPPLE", GL_LINE_STIPPLE);
    SHOW_GET(GL_LINE_STIPPLE, 1);
    glEnable(GL_AUTO_NORMAL);
    SHOW_GET(GL_AUTO_NORMAL, 1);
    glDisable(GL_AUTO_NORMAL);
    SHOW_GET(GL_AUTO_NORMAL, 1);
    show_error("glGet of GL_LINE_STIPPLE and GL_AUTO_NORMAL");
    {
        GLfloat amb[4] = {0.5f, -0.5f, 2.0f, 1.0f};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
        SHOW_GET(GL_LIGHT_MODEL_AMBIENT, 4);
    }
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 5);
    SHOW_GET(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 0.5f);
    SHOW_GET(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    SHOW_GET(GL_LIGHT_MODEL_COLOR_CONTROL, 1);
    glColorMaterial(GL_BACK, GL_SPECULAR);
    SHOW_GET(GL_COLOR_MATERIAL_FACE, 1);
    SHOW_GET(GL_COLOR_MATERIAL_PARAMETER, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    SHOW_GET(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    SHOW_GET(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 20);
    SHOW_GET(GL_PACK_ROW_LENGTH, 1);
    glMatrixMode(GL_PROJECTION);
    SHOW_GET(GL_MATRIX_MODE, 1);
    glMatrixMode(GL_TEXTURE);
    SHOW_GET(GL_MATRIX_MODE, 1);
    glMatrixMode(GL_MODELVIEW);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    SHOW_GET(GL_PERSPECTIVE_CORRECTION_HINT, 1);
    glHint(GL_FOG_HINT, GL_FASTEST);
    SHOW_GET(GL_FOG_HINT, 1);
    glDrawBuffer(GL_FRONT);
    show_error("glDrawBuffer(GL_FRONT)");
    SHOW_GET(GL_DRAW_BUFFER, 1);
    glReadBuffer(GL_FRONT);
    show_error("glReadBuffer(GL_FRONT)");
    SHOW_GET(GL_READ_BUFFER, 1);
    glDrawBuffer(GL_FRONT_LEFT);
    show_error("glDrawBuffer(GL_FRONT_LEFT)");
    SHOW_GET(GL_DRAW_BUFFER, 1);
    /* A single-buffered context has no back buffer: GL_INVALID_OPERATION by
     * the spec (Mesa accepts it; see tests/c_state.rs). */
    glDrawBuffer(GL_BACK);
    show_error("glDrawBuffer(GL_BACK)");
    glDrawBuffer(GL_FRONT);
    glReadBuffer(GL_BACK);
    show_error("glReadBuffer(GL_BACK)");
    glDrawBuffer(GL_NONE);
    show_error("glDrawBuffer(GL_NONE)");
    SHOW_GET(GL_DRAW_BUFFER, 1);
    glDrawBuffer(GL_FRONT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT3);
    glEnable(GL_NORMALIZE);
    glEnable(GL_RESCALE_NORMAL);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glDisable(GL_DITHER);
    SHOW_ENABLED(GL_LIGHTING);
    SHOW_ENABLED(GL_LIGHT3);
    SHOW_ENABLED(GL_LIGHT4);
    SHOW_ENABLED(GL_NORMALIZE);
    SHOW_ENABLED(GL_RESCALE_NORMAL);
    SHOW_ENABLED(GL_COLOR_MATERIAL);
    SHOW_ENABLED(GL_DEPTH_TEST);
    SHOW_ENABLED(GL_CULL_FACE);
    SHOW_ENABLED(GL_DITHER);
    SHOW_GET(GL_LIGHT3, 1);
    SHOW_GET(GL_CULL_FACE, 1);
    glDisable(GL_LIGHT3);
    SHOW_ENABLED(GL_LIGHT3);
    /* glColor with GL_COLOR_MATERIAL on changes the material. */
    glColor3f(0.1f, 0.2f, 0.3f);
    {
        GLfloat m[4];
        glGetMaterialfv(GL_BACK, GL_SPECULAR, m);
        printf("color_material.back_specular");
        print_float(m[0]); print_float(m[1]); print_float(m[2]); print_float(m[3]);
        printf("\n");
        glGetMaterialfv(GL_FRONT, GL_SPECULAR, m);
        printf("color_material.front_specular");
        print_float(m[0]); print_float(m[1]); print_float(m[2]); print_float(m[3]);
        printf("\n");
    }
    return end_state_test();
}
