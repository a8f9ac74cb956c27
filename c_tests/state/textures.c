/* Texture state: object names and bindings, parameters (defaults, values
 * set, every query type), level parameters of images and of the proxy,
 * glGetTexImage in several formats and types, the texture environment,
 * GL_TEXTURE_BIT in the attribute stack, and the errors of each command. */
#include "../common.h"

#ifndef GL_TEXTURE_LOD_BIAS
#define GL_TEXTURE_LOD_BIAS 0x8501
#define GL_TEXTURE_FILTER_CONTROL 0x8500
#endif
#ifndef GL_GENERATE_MIPMAP
#define GL_GENERATE_MIPMAP 0x8191
#endif

static void show_params(const char *when)
{
    static const struct {
        const char *name;
        GLenum pname;
        int n;
    } p[] = {
        {"GL_TEXTURE_MIN_FILTER", GL_TEXTURE_MIN_FILTER, 1},
        {"GL_TEXTURE_MAG_FILTER", GL_TEXTURE_MAG_FILTER, 1},
        {"GL_TEXTURE_WRAP_S", GL_TEXTURE_WRAP_S, 1},
        {"GL_TEXTURE_WRAP_T", GL_TEXTURE_WRAP_T, 1},
        {"GL_TEXTURE_WRAP_R", GL_TEXTURE_WRAP_R, 1},
        {"GL_TEXTURE_BORDER_COLOR", GL_TEXTURE_BORDER_COLOR, 4},
        {"GL_TEXTURE_PRIORITY", GL_TEXTURE_PRIORITY, 1},
        {"GL_TEXTURE_RESIDENT", GL_TEXTURE_RESIDENT, 1},
        {"GL_TEXTURE_MIN_LOD", GL_TEXTURE_MIN_LOD, 1},
        {"GL_TEXTURE_MAX_LOD", GL_TEXTURE_MAX_LOD, 1},
        {"GL_TEXTURE_BASE_LEVEL", GL_TEXTURE_BASE_LEVEL, 1},
        {"GL_TEXTURE_MAX_LEVEL", GL_TEXTURE_MAX_LEVEL, 1},
        {"GL_TEXTURE_LOD_BIAS", GL_TEXTURE_LOD_BIAS, 1},
        {"GL_GENERATE_MIPMAP", GL_GENERATE_MIPMAP, 1},
    };
    unsigned i;
    int k;
    printf("-- %s\n", when);
    for (i = 0; i < sizeof p / sizeof p[0]; i++) {
        GLfloat f[4] = {-7, -7, -7, -7};
        GLint v[4] = {-7, -7, -7, -7};
        glGetTexParameterfv(GL_TEXTURE_2D, p[i].pname, f);
        glGetTexParameteriv(GL_TEXTURE_2D, p[i].pname, v);
        printf("%s.f", p[i].name);
        for (k = 0; k < p[i].n; k++)
            print_float(f[k]);
        printf("\n%s.i", p[i].name);
        for (k = 0; k < p[i].n; k++)
            printf(" %d", v[k]);
        printf("\n");
        show_error(p[i].name);
    }
    SHOW_GET(GL_TEXTURE_BINDING_2D, 1);
    SHOW_ENABLED(GL_TEXTURE_2D);
}

static void show_level(const char *name, GLenum target, int level)
{
    static const struct {
        const char *name;
        GLenum pname;
    } p[] = {
        {"width", GL_TEXTURE_WIDTH},
        {"height", GL_TEXTURE_HEIGHT},
        {"internal", GL_TEXTURE_INTERNAL_FORMAT},
        {"border", GL_TEXTURE_BORDER},
        {"red", GL_TEXTURE_RED_SIZE},
        {"alpha", GL_TEXTURE_ALPHA_SIZE},
        {"luminance", GL_TEXTURE_LUMINANCE_SIZE},
        {"intensity", GL_TEXTURE_INTENSITY_SIZE},
    };
    unsigned i;
    printf("%s level %d:", name, level);
    for (i = 0; i < sizeof p / sizeof p[0]; i++) {
        GLint v = -7;
        GLfloat f = -7;
        glGetTexLevelParameteriv(target, level, p[i].pname, &v);
        glGetTexLevelParameterfv(target, level, p[i].pname, &f);
        printf(" %s=%d/%g", p[i].name, v, f);
    }
    printf("\n");
    show_error(name);
}

int main(void)
{
    static const GLfloat border[4] = {0.25f, 1.5f, -0.5f, 0.75f};
    static const GLint border_i[4] = {0x7fffffff, 0, 0x40000000, -0x7fffffff};
    static const GLfloat env[4] = {0.1f, 0.2f, 2.0f, -1.0f};
    GLubyte image[4 * 4 * 4], out[256];
    GLfloat fout[64];
    GLuint names[3], more[2];
    GLboolean resident[3] = {7, 7, 7};
    GLclampf prio[2] = {0.5f, 3.0f};
    int i;
    begin_state_test();
    for (i = 0; i < 64; i++)
        image[i] = (GLubyte)(i * 4 + 1);

    SHOW_GET(GL_MAX_TEXTURE_SIZE, 1);
    show_params("defaults");
    glGenTextures(3, names);
    printf("names %u %u %u\n", names[0], names[1], names[2]);
    printf("is_texture before bind %d\n", glIsTexture(names[0]));
    glBindTexture(GL_TEXTURE_2D, names[1]);
    printf("is_texture after bind %d %d %d\n", glIsTexture(names[1]), glIsTexture(0), glIsTexture(999));
    glGenTextures(2, more);
    printf("more names %u %u\n", more[0], more[1]);
    glEnable(GL_TEXTURE_2D);

    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 0.25f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -2.5f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 7.25f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 5);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 0.5f);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    show_error("set params");
    show_params("set");
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border_i);
    show_params("integer border colour");

    /* Errors of glTexParameter. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    show_error("mag filter mipmap");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_LINEAR);
    show_error("wrap bad");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1);
    show_error("base level -1");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, -1);
    show_error("max level -1");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    show_error("bad pname");
    glTexParameteri(GL_LINEAR, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    show_error("bad target");
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, (GLint *)out);
    show_error("get bad pname");

    /* Images: level parameters, the proxy, errors. */
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_FALSE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
    show_error("teximage rgba");
    show_level("2d", GL_TEXTURE_2D, 0);
    show_level("2d", GL_TEXTURE_2D, 1);
    glTexImage2D(GL_TEXTURE_2D, 1, GL_LUMINANCE8_ALPHA8, 2, 2, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, image);
    glTexImage2D(GL_TEXTURE_2D, 2, 3, 1, 1, 0, GL_RGB, GL_FLOAT, NULL);
    glTexImage2D(GL_TEXTURE_2D, 3, GL_ALPHA, 2, 2, 0, GL_ALPHA, GL_UNSIGNED_BYTE, image);
    glTexImage2D(GL_TEXTURE_2D, 4, GL_INTENSITY, 2, 2, 0, GL_RED, GL_UNSIGNED_BYTE, image);
    show_error("teximage levels");
    show_level("2d", GL_TEXTURE_2D, 1);
    show_level("2d", GL_TEXTURE_2D, 2);
    show_level("2d", GL_TEXTURE_2D, 3);
    show_level("2d", GL_TEXTURE_2D, 4);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 64, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    show_level("proxy", GL_PROXY_TEXTURE_2D, 0);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 1 << 20, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    show_error("proxy too big");
    show_level("proxy", GL_PROXY_TEXTURE_2D, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1 << 20, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    show_error("teximage too big");
    glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
    show_error("teximage level -1");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
    show_error("teximage width -4");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, image);
    show_error("teximage border 2");
    glTexImage2D(GL_TEXTURE_2D, 0, 5, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
    show_error("teximage internal 5");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_TEXTURE_2D, GL_UNSIGNED_BYTE, image);
    show_error("teximage bad format");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_TEXTURE_2D, image);
    show_error("teximage bad type");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, image);
    show_error("teximage packed mismatch");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, image);
    show_error("teximage depth into colour");
    glTexImage2D(GL_LINEAR, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
    show_error("teximage bad target");

    /* Sub-images and read-back. */
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 2, 2, GL_RGB, GL_UNSIGNED_BYTE, image + 32);
    show_error("subimage");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 3, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, image);
    show_error("subimage outside");
    glTexSubImage2D(GL_TEXTURE_2D, 6, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, image);
    show_error("subimage no level");
    memset(out, 0, sizeof out);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    show_error("gettexteximage");
    printf("rgba");
    for (i = 0; i < 64; i++)
        printf(" %d", out[i]);
    printf("\n");
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 1, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, out);
    printf("la");
    for (i = 0; i < 8; i++)
        printf(" %d", out[i]);
    printf("\n");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_BGR, GL_FLOAT, fout);
    printf("bgr float");
    for (i = 0; i < 6; i++)
        print_float(fout[i]);
    printf("\n");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, out);
    printf("4444");
    for (i = 0; i < 8; i++)
        printf(" %d", out[i]);
    printf("\n");
    show_error("gettexteximage others");

    /* The environment. */
    {
        GLint mode = 0;
        GLfloat c[4], bias = 9;
        GLint ci[4];
        glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
        printf("env mode default 0x%04x\n", mode);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env);
        glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 1.5f);
        glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
        glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
        glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, ci);
        glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &bias);
        printf("env mode 0x%04x color %g %g %g %g int %d %d %d %d bias %g\n", mode, c[0], c[1], c[2], c[3], ci[0],
               ci[1], ci[2], ci[3], bias);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR);
        show_error("env bad mode");
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        show_error("env bad pname");
        glTexEnvi(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        show_error("env bad target");
    }

    /* The attribute stack. */
    glPushAttrib(GL_TEXTURE_BIT);
    glBindTexture(GL_TEXTURE_2D, names[2]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glDisable(GL_TEXTURE_2D);
    glPopAttrib();
    show_params("after pop");
    {
        GLint mode = 0;
        glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
        printf("env mode after pop 0x%04x\n", mode);
    }

    /* Residence and priorities; deleting a bound texture. */
    printf("resident %d\n", glAreTexturesResident(2, names + 1, resident));
    printf("residences %d %d\n", resident[0], resident[1]);
    glAreTexturesResident(3, names, resident);
    show_error("resident unbound name");
    glAreTexturesResident(-1, names, resident);
    show_error("resident -1");
    glPrioritizeTextures(2, names + 1, prio);
    show_error("prioritize");
    show_params("prioritized");
    glPrioritizeTextures(-1, names, prio);
    show_error("prioritize -1");
    glGenTextures(-1, more);
    show_error("gen -1");
    glDeleteTextures(-1, names);
    show_error("delete -1");
    glDeleteTextures(1, names + 1);
    printf("after delete is_texture %d\n", glIsTexture(names[1]));
    SHOW_GET(GL_TEXTURE_BINDING_2D, 1);
    glBindTexture(GL_LINEAR, 1);
    show_error("bind bad target");
    glBegin(GL_TRIANGLES);
    glBindTexture(GL_TEXTURE_2D, names[2]);
    glEnd();
    show_error("bind in begin");
    return end_state_test();
}
