/* Multitexture state (GL 1.3, §2.7, §2.8, §3.8.16, §6.1.2): the number of
 * units and texture stack depth; per-unit state read back through the
 * active unit (bindings, enables, the environment, texgen, the texture
 * matrix and its stack, current and raster texture coordinates) after each
 * unit was given its own; the client active unit and per-unit texture
 * coordinate arrays; glPushAttrib/glPopAttrib of GL_TEXTURE_BIT (every
 * unit, and the active unit), GL_ENABLE_BIT (every unit's enables),
 * GL_CURRENT_BIT and glPush/PopClientAttrib; display lists recording
 * glActiveTexture and glMultiTexCoord; glSampleCoverage; the
 * compressed-texture commands; the GL 1.3 and 1.4 texture hints; and the
 * errors of a bad unit. */
#include "../common.h"

static void show_unit(int u)
{
    char name[64];
    glActiveTexture(GL_TEXTURE0 + u);
    printf("-- unit %d\n", u);
    SHOW_GET(GL_ACTIVE_TEXTURE, 1);
    SHOW_GET(GL_TEXTURE_BINDING_1D, 1);
    SHOW_GET(GL_TEXTURE_BINDING_2D, 1);
    SHOW_GET(GL_TEXTURE_BINDING_3D, 1);
    SHOW_GET(GL_TEXTURE_BINDING_CUBE_MAP, 1);
    SHOW_ENABLED(GL_TEXTURE_1D);
    SHOW_ENABLED(GL_TEXTURE_2D);
    SHOW_ENABLED(GL_TEXTURE_3D);
    SHOW_ENABLED(GL_TEXTURE_CUBE_MAP);
    SHOW_ENABLED(GL_TEXTURE_GEN_S);
    SHOW_ENABLED(GL_TEXTURE_GEN_T);
    SHOW_ENABLED(GL_TEXTURE_GEN_R);
    SHOW_ENABLED(GL_TEXTURE_GEN_Q);
    SHOW_GET(GL_CURRENT_TEXTURE_COORDS, 4);
    SHOW_GET(GL_CURRENT_RASTER_TEXTURE_COORDS, 4);
    SHOW_GET_APPROX(GL_TEXTURE_MATRIX, 16);
    SHOW_GET(GL_TEXTURE_STACK_DEPTH, 1);
    {
        GLint mode = 0, combine = 0, src = 0, gen = 0;
        GLfloat color[4] = {-1, -1, -1, -1}, bias = -1, plane[4] = {-1, -1, -1, -1};
        glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
        glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, color);
        glGetTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_RGB, &combine);
        glGetTexEnviv(GL_TEXTURE_ENV, GL_SOURCE0_RGB, &src);
        glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &bias);
        glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &gen);
        glGetTexGenfv(GL_T, GL_OBJECT_PLANE, plane);
        sprintf(name, "env.unit%d", u);
        printf("%s mode %#x color %.4f %.4f %.4f %.4f combine %#x source0 %#x bias %.4f\n", name, mode, color[0],
               color[1], color[2], color[3], combine, src, bias);
        printf("texgen.unit%d s_mode %#x t_object %.4f %.4f %.4f %.4f\n", u, gen, plane[0], plane[1], plane[2],
               plane[3]);
    }
    show_error("unit reading");
}

static void show_client(int u)
{
    glClientActiveTexture(GL_TEXTURE0 + u);
    printf("-- client unit %d\n", u);
    SHOW_GET(GL_CLIENT_ACTIVE_TEXTURE, 1);
    SHOW_ENABLED(GL_TEXTURE_COORD_ARRAY);
    SHOW_GET(GL_TEXTURE_COORD_ARRAY_SIZE, 1);
    SHOW_GET(GL_TEXTURE_COORD_ARRAY_TYPE, 1);
    SHOW_GET(GL_TEXTURE_COORD_ARRAY_STRIDE, 1);
    {
        GLvoid *p = (GLvoid *)1;
        glGetPointerv(GL_TEXTURE_COORD_ARRAY_POINTER, &p);
        printf("GL_TEXTURE_COORD_ARRAY_POINTER.set %d\n", p != NULL);
    }
    show_error("client reading");
}

/* Gives unit u its own state: a binding, an enable, an environment, a
 * texgen mode and plane, a texture matrix pushed once, coordinates. */
static void set_unit(int u, GLuint tex)
{
    GLfloat color[4] = {0.1f * (float)u, 0.2f, 0.3f, 0.4f + 0.05f * (float)u};
    GLfloat plane[4] = {(float)u, 1, 2, 3};
    glActiveTexture(GL_TEXTURE0 + u);
    glBindTexture(u == 2 ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D, tex);
    glEnable(u == 2 ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D);
    if (u == 3)
        glEnable(GL_TEXTURE_GEN_T);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, u == 1 ? GL_COMBINE : GL_ADD);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE0 + u);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, color);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0.5f * (float)u);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, u == 1 ? GL_OBJECT_LINEAR : GL_SPHERE_MAP);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, plane);
    glMatrixMode(GL_TEXTURE);
    glPushMatrix();
    glTranslatef((float)u, 0, 0);
    glScalef(1, (float)(u + 1), 1);
    glMatrixMode(GL_MODELVIEW);
    glMultiTexCoord4f(GL_TEXTURE0 + u, (float)u, 0.5f, 0.25f, 1.0f + (float)u);
}

int main(void)
{
    static const GLfloat coords[8] = {0, 1, 2, 3, 4, 5, 6, 7};
    GLuint tex[4];
    GLuint list;
    GLint i;
    GLubyte buf[64];
    begin_state_test();

    printf("-- limits and defaults\n");
    SHOW_GET(GL_MAX_TEXTURE_UNITS, 1);
    SHOW_GET(GL_MAX_TEXTURE_STACK_DEPTH, 1);
    SHOW_GET(GL_ACTIVE_TEXTURE, 1);
    SHOW_GET(GL_CLIENT_ACTIVE_TEXTURE, 1);
    SHOW_GET(GL_SAMPLE_COVERAGE_VALUE, 1);
    SHOW_GET(GL_SAMPLE_COVERAGE_INVERT, 1);
    SHOW_GET(GL_NUM_COMPRESSED_TEXTURE_FORMATS, 1);
    show_unit(5);
    show_unit(0);

    glGenTextures(4, tex);
    for (i = 0; i < 4; i++)
        set_unit(i, tex[i]);
    glRasterPos2f(0, 0);
    for (i = 0; i < 5; i++)
        show_unit(i);

    printf("-- stack per unit\n");
    glActiveTexture(GL_TEXTURE2);
    glMatrixMode(GL_TEXTURE);
    glPopMatrix();
    glPopMatrix();
    show_error("second pop on unit 2");
    SHOW_GET(GL_TEXTURE_STACK_DEPTH, 1);
    glActiveTexture(GL_TEXTURE3);
    SHOW_GET(GL_TEXTURE_STACK_DEPTH, 1);
    glMatrixMode(GL_MODELVIEW);

    printf("-- GL_TEXTURE_BIT and GL_ENABLE_BIT\n");
    glActiveTexture(GL_TEXTURE1);
    glPushAttrib(GL_TEXTURE_BIT);
    glActiveTexture(GL_TEXTURE3);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_TEXTURE_GEN_T);
    glBindTexture(GL_TEXTURE_2D, 0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glActiveTexture(GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
    glPopAttrib();
    SHOW_GET(GL_ACTIVE_TEXTURE, 1);
    show_unit(3);
    show_unit(0);
    glPushAttrib(GL_ENABLE_BIT);
    glActiveTexture(GL_TEXTURE2);
    glDisable(GL_TEXTURE_CUBE_MAP);
    glActiveTexture(GL_TEXTURE3);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_1D);
    glPopAttrib();
    SHOW_GET(GL_ACTIVE_TEXTURE, 1);
    glActiveTexture(GL_TEXTURE2);
    SHOW_ENABLED(GL_TEXTURE_CUBE_MAP);
    glActiveTexture(GL_TEXTURE3);
    SHOW_ENABLED(GL_TEXTURE_2D);
    SHOW_ENABLED(GL_TEXTURE_1D);
    SHOW_ENABLED(GL_TEXTURE_GEN_T);
    glPushAttrib(GL_CURRENT_BIT);
    glMultiTexCoord2f(GL_TEXTURE2, 9, 9);
    glPopAttrib();
    glActiveTexture(GL_TEXTURE2);
    {
        GLfloat t[4];
        glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
        printf("pending.current.unit2.texcoords %g %g %g %g\n", t[0], t[1], t[2], t[3]);
    }
    glActiveTexture(GL_TEXTURE1);
    SHOW_GET(GL_CURRENT_TEXTURE_COORDS, 4);

    printf("-- client state\n");
    show_client(0);
    glClientActiveTexture(GL_TEXTURE1);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(3, GL_SHORT, 6, coords);
    glClientActiveTexture(GL_TEXTURE3);
    glInterleavedArrays(GL_T4F_V4F, 0, coords);
    show_client(0);
    show_client(1);
    show_client(3);
    glClientActiveTexture(GL_TEXTURE1);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glClientActiveTexture(GL_TEXTURE2);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE1);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE3);
    glPopClientAttrib();
    SHOW_GET(GL_CLIENT_ACTIVE_TEXTURE, 1);
    show_client(1);
    show_client(2);
    glDisableClientState(GL_VERTEX_ARRAY);
    glClientActiveTexture(GL_TEXTURE1);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE3);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);

    printf("-- display lists\n");
    glActiveTexture(GL_TEXTURE0);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glActiveTexture(GL_TEXTURE2);
    glMultiTexCoord2f(GL_TEXTURE1, 7, 8);
    glClientActiveTexture(GL_TEXTURE3);
    glEndList();
    SHOW_GET(GL_ACTIVE_TEXTURE, 1);
    SHOW_GET(GL_CLIENT_ACTIVE_TEXTURE, 1);
    glCallList(list);
    SHOW_GET(GL_ACTIVE_TEXTURE, 1);
    glActiveTexture(GL_TEXTURE1);
    SHOW_GET(GL_CURRENT_TEXTURE_COORDS, 4);
    glClientActiveTexture(GL_TEXTURE0);

    printf("-- glSampleCoverage\n");
    glSampleCoverage(0.25f, GL_TRUE);
    SHOW_GET(GL_SAMPLE_COVERAGE_VALUE, 1);
    SHOW_GET(GL_SAMPLE_COVERAGE_INVERT, 1);
    glPushAttrib(GL_MULTISAMPLE_BIT);
    glSampleCoverage(2.0f, GL_FALSE);
    SHOW_GET(GL_SAMPLE_COVERAGE_VALUE, 1);
    glPopAttrib();
    SHOW_GET(GL_SAMPLE_COVERAGE_VALUE, 1);
    SHOW_GET(GL_SAMPLE_COVERAGE_INVERT, 1);
    glSampleCoverage(-1.0f, GL_FALSE);
    SHOW_GET(GL_SAMPLE_COVERAGE_VALUE, 1);

    printf("-- hints\n");
    SHOW_GET(GL_TEXTURE_COMPRESSION_HINT, 1);
    SHOW_GET(GL_GENERATE_MIPMAP_HINT, 1);
    glHint(GL_TEXTURE_COMPRESSION_HINT, GL_NICEST);
    glHint(GL_GENERATE_MIPMAP_HINT, GL_FASTEST);
    show_error("glHint");
    SHOW_GET(GL_TEXTURE_COMPRESSION_HINT, 1);
    SHOW_GET(GL_GENERATE_MIPMAP_HINT, 1);

    printf("-- compressed textures\n");
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, 16, buf);
    show_error("glCompressedTexImage2D(GL_RGBA)");
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA, 4, 4, 0, 16, buf);
    show_error("glCompressedTexImage2D(GL_COMPRESSED_RGBA)");
    glCompressedTexImage2D(0x1234, 0, GL_RGBA, 4, 4, 0, 16, buf);
    show_error("glCompressedTexImage2D(bad target)");
    glCompressedTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 4, 0, 8, buf);
    show_error("glCompressedTexImage1D(GL_RGB)");
    glCompressedTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 4, 4, 4, 0, 8, buf);
    show_error("glCompressedTexImage3D(GL_RGB)");
    glCompressedTexSubImage1D(GL_TEXTURE_1D, 0, 0, 4, GL_RGB, 8, buf);
    show_error("glCompressedTexSubImage1D(GL_RGB)");
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, buf);
    show_error("glTexImage2D(GL_COMPRESSED_RGB)");
    {
        GLint c = -1;
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &c);
        printf("generic compressed width %d\n", c);
    }
    glGetCompressedTexImage(GL_TEXTURE_2D, -1, buf);
    show_error("glGetCompressedTexImage(level -1)");
    glGetCompressedTexImage(0x1234, 0, buf);
    show_error("glGetCompressedTexImage(bad target)");

    printf("-- errors\n");
    glActiveTexture(GL_TEXTURE0 + 32);
    show_error("glActiveTexture(GL_TEXTURE0+32)");
    glActiveTexture(GL_TEXTURE8);
    show_error("glActiveTexture(GL_TEXTURE8)");
    glActiveTexture(GL_TEXTURE0 - 1);
    show_error("glActiveTexture(GL_TEXTURE0-1)");
    glActiveTexture(GL_TEXTURE1);
    glActiveTexture(0);
    show_error("glActiveTexture(0)");
    SHOW_GET(GL_ACTIVE_TEXTURE, 1);
    glClientActiveTexture(GL_TEXTURE8);
    show_error("glClientActiveTexture(GL_TEXTURE8)");
    glClientActiveTexture(0);
    show_error("glClientActiveTexture(0)");
    SHOW_GET(GL_CLIENT_ACTIVE_TEXTURE, 1);
    glMultiTexCoord2f(GL_TEXTURE0 + 32, 1, 2);
    show_error("glMultiTexCoord2f(GL_TEXTURE0+32)");
    glMultiTexCoord2f(GL_TEXTURE7, 1, 2);
    show_error("glMultiTexCoord2f(GL_TEXTURE7)");
    glActiveTexture(GL_TEXTURE7);
    SHOW_GET(GL_CURRENT_TEXTURE_COORDS, 4);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE7);
    show_error("glTexEnv(GL_SOURCE0_RGB, GL_TEXTURE7)");
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE8);
    show_error("glTexEnv(GL_SOURCE0_RGB, GL_TEXTURE8)");
    glBegin(GL_POINTS);
    glActiveTexture(GL_TEXTURE1);
    glEnd();
    show_error("glActiveTexture inside glBegin");
    SHOW_GET(GL_ACTIVE_TEXTURE, 1);
    return end_state_test();
}
