/* GL_INVALID_VALUE for arguments out of range, and that the rejected call
 * changed nothing: glFrustum and glOrtho with degenerate or negative ranges,
 * light and material parameters out of range, negative or zero sizes. */
#include "../common.h"

#define CHECK(call) \
    do { \
        call; \
        show_error(#call); \
    } while (0)

int main(void)
{
    GLubyte px[64];
    GLfloat neg[4] = {-1, 0, 0, 1};
    begin_state_test();
    glMatrixMode(GL_PROJECTION);
    CHECK(glFrustum(-1, 1, -1, 1, 0, 10));
    CHECK(glFrustum(-1, 1, -1, 1, -1, 10));
    CHECK(glFrustum(-1, 1, -1, 1, 1, -10));
    CHECK(glFrustum(-1, 1, -1, 1, 2, 2));
    CHECK(glFrustum(1, 1, -1, 1, 1, 10));
    CHECK(glFrustum(-1, 1, 2, 2, 1, 10));
    CHECK(glFrustum(-1, 1, -1, 1, 10, 1)); /* near > far is allowed */
    glLoadIdentity();
    CHECK(glOrtho(1, 1, -1, 1, -1, 1));
    CHECK(glOrtho(-1, 1, 3, 3, -1, 1));
    CHECK(glOrtho(-1, 1, -1, 1, 5, 5));
    CHECK(glOrtho(1, -1, 1, -1, 1, -1)); /* reversed ranges are allowed */
    glLoadIdentity();
    SHOW_GET(GL_PROJECTION_MATRIX, 16);
    glMatrixMode(GL_MODELVIEW);

    CHECK(glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 91));
    CHECK(glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, -1));
    CHECK(glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 179));
    CHECK(glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180));
    CHECK(glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90));
    CHECK(glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 0));
    CHECK(glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 129));
    CHECK(glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -0.5f));
    CHECK(glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128));
    CHECK(glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, -1));
    CHECK(glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, -0.1f));
    CHECK(glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, -2));
    CHECK(glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0));
    {
        GLfloat v[4];
        glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, v);
        printf("light0.cutoff %g\n", v[0]);
        glGetLightfv(GL_LIGHT0, GL_SPOT_EXPONENT, v);
        printf("light0.exponent %g\n", v[0]);
        glGetLightfv(GL_LIGHT0, GL_CONSTANT_ATTENUATION, v);
        printf("light0.constant %g\n", v[0]);
    }
    CHECK(glLightfv(GL_LIGHT0, GL_DIFFUSE, neg)); /* colours are not range-checked */
    CHECK(glMaterialf(GL_FRONT, GL_SHININESS, 129));
    CHECK(glMaterialf(GL_FRONT, GL_SHININESS, -1));
    CHECK(glMaterialf(GL_FRONT, GL_SHININESS, 128));
    CHECK(glMaterialfv(GL_FRONT, GL_DIFFUSE, neg));
    {
        GLfloat v[4];
        glGetMaterialfv(GL_FRONT, GL_SHININESS, v);
        printf("front.shininess %g\n", v[0]);
    }
    CHECK(glPointSize(0));
    CHECK(glPointSize(-1));
    CHECK(glPointSize(0.5f));
    SHOW_GET(GL_POINT_SIZE, 1);
    CHECK(glLineWidth(0));
    CHECK(glLineWidth(-2));
    CHECK(glLineWidth(0.25f));
    SHOW_GET(GL_LINE_WIDTH, 1);
    CHECK(glViewport(0, 0, -1, 10));
    CHECK(glViewport(0, 0, 10, -1));
    CHECK(glViewport(-5, -5, 0, 0));
    SHOW_GET(GL_VIEWPORT, 4);
    CHECK(glViewport(0, 0, 100000, 100000)); /* clamped to GL_MAX_VIEWPORT_DIMS */
    glViewport(0, 0, 16, 16);
    CHECK(glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    CHECK(glReadPixels(0, 0, 1, -1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    CHECK(glReadPixels(0, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    CHECK(glPixelStorei(GL_PACK_ALIGNMENT, 3));
    CHECK(glPixelStorei(GL_PACK_ALIGNMENT, 0));
    CHECK(glPixelStorei(GL_PACK_ALIGNMENT, 16));
    CHECK(glPixelStorei(GL_PACK_ROW_LENGTH, -1));
    SHOW_GET(GL_PACK_ALIGNMENT, 1);
    CHECK(glDepthRange(2, -1)); /* clamped, no error */
    SHOW_GET(GL_DEPTH_RANGE, 2);
    return end_state_test();
}
