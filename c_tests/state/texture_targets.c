/* The texture targets' state: limits, bindings per target (and binding an
 * object to a second target), the level parameters of 1D, 3D and cube map
 * images and of every proxy (sizes that fit, that do not, the memory
 * limit, a non-square cube face), the component sizes of every sized
 * internal format, the parameters of each target (depth comparison
 * included), glGetTexImage of 1D, 3D and cube map levels, the copies from
 * the framebuffer, and the errors of each command. */
#include "../common.h"

#ifndef GL_TEXTURE_COMPARE_MODE
#define GL_TEXTURE_COMPARE_MODE 0x884C
#define GL_TEXTURE_COMPARE_FUNC 0x884D
#define GL_COMPARE_R_TO_TEXTURE 0x884E
#define GL_DEPTH_TEXTURE_MODE 0x884B
#define GL_TEXTURE_DEPTH_SIZE 0x884A
#endif
#ifndef GL_DEPTH_COMPONENT16
#define GL_DEPTH_COMPONENT16 0x81A5
#define GL_DEPTH_COMPONENT24 0x81A6
#define GL_DEPTH_COMPONENT32 0x81A7
#endif

static void show_level(const char *name, GLenum target, int level)
{
    static const struct {
        const char *name;
        GLenum pname;
    } q[] = {
        {"width", GL_TEXTURE_WIDTH},
        {"height", GL_TEXTURE_HEIGHT},
        {"depth", GL_TEXTURE_DEPTH},
        {"border", GL_TEXTURE_BORDER},
        {"internal", GL_TEXTURE_INTERNAL_FORMAT},
        {"red", GL_TEXTURE_RED_SIZE},
        {"green", GL_TEXTURE_GREEN_SIZE},
        {"blue", GL_TEXTURE_BLUE_SIZE},
        {"alpha", GL_TEXTURE_ALPHA_SIZE},
        {"luminance", GL_TEXTURE_LUMINANCE_SIZE},
        {"intensity", GL_TEXTURE_INTENSITY_SIZE},
        {"depthsize", GL_TEXTURE_DEPTH_SIZE},
        {"compressed", GL_TEXTURE_COMPRESSED},
    };
    unsigned i;
    printf("%s.level%d", name, level);
    for (i = 0; i < sizeof q / sizeof q[0]; i++) {
        GLint v = -7;
        GLfloat f = -7;
        glGetTexLevelParameteriv(target, level, q[i].pname, &v);
        glGetTexLevelParameterfv(target, level, q[i].pname, &f);
        printf(" %s=%d/%g", q[i].name, v, f);
    }
    printf("\n");
    show_error(name);
}

static void show_params(const char *name, GLenum target)
{
    static const GLenum p[] = {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T,
                               GL_TEXTURE_WRAP_R, GL_TEXTURE_MIN_LOD, GL_TEXTURE_MAX_LOD, GL_TEXTURE_BASE_LEVEL,
                               GL_TEXTURE_MAX_LEVEL, GL_TEXTURE_COMPARE_MODE, GL_TEXTURE_COMPARE_FUNC,
                               GL_DEPTH_TEXTURE_MODE, GL_TEXTURE_PRIORITY, GL_TEXTURE_RESIDENT};
    unsigned i;
    printf("%s.params", name);
    for (i = 0; i < sizeof p / sizeof p[0]; i++) {
        GLint v = -7;
        GLfloat f = -7;
        glGetTexParameteriv(target, p[i], &v);
        glGetTexParameterfv(target, p[i], &f);
        printf(" %d/%g", v, f);
    }
    printf("\n");
    show_error(name);
}

static void show_bytes(const char *name, const GLubyte *b, int n)
{
    int i;
    printf("%s", name);
    for (i = 0; i < n; i++)
        printf(" %d", b[i]);
    printf("\n");
}

int main(void)
{
    static GLubyte data[4 * 4 * 4 * 4], out[512];
    static const GLenum sized[] = {GL_ALPHA4, GL_ALPHA8, GL_ALPHA12, GL_ALPHA16, GL_LUMINANCE4, GL_LUMINANCE8,
                                   GL_LUMINANCE12, GL_LUMINANCE16, GL_LUMINANCE4_ALPHA4, GL_LUMINANCE6_ALPHA2,
                                   GL_LUMINANCE8_ALPHA8, GL_LUMINANCE12_ALPHA4, GL_LUMINANCE12_ALPHA12,
                                   GL_LUMINANCE16_ALPHA16, GL_INTENSITY4, GL_INTENSITY8, GL_INTENSITY12,
                                   GL_INTENSITY16, GL_R3_G3_B2, GL_RGB4, GL_RGB5, GL_RGB8, GL_RGB10, GL_RGB12,
                                   GL_RGB16, GL_RGBA2, GL_RGBA4, GL_RGB5_A1, GL_RGBA8, GL_RGB10_A2, GL_RGBA12,
                                   GL_RGBA16, 1, 2, 3, 4};
    GLuint tex[6];
    unsigned i;
    int f;
    for (i = 0; i < sizeof data; i++)
        data[i] = (GLubyte)(i * 37 + 11);
    begin_state_test();
    SHOW_GET(GL_MAX_TEXTURE_SIZE, 1);
    SHOW_GET(GL_MAX_3D_TEXTURE_SIZE, 1);
    /* GL_MAX_CUBE_MAP_TEXTURE_SIZE: llvmpipe 16384, softpipe 4096. */
    SHOW_ENABLED(GL_TEXTURE_1D);
    SHOW_ENABLED(GL_TEXTURE_3D);
    SHOW_ENABLED(GL_TEXTURE_CUBE_MAP);

    /* Bindings. */
    glGenTextures(6, tex);
    glBindTexture(GL_TEXTURE_1D, tex[0]);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glBindTexture(GL_TEXTURE_3D, tex[2]);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[3]);
    SHOW_GET(GL_TEXTURE_BINDING_1D, 1);
    SHOW_GET(GL_TEXTURE_BINDING_2D, 1);
    SHOW_GET(GL_TEXTURE_BINDING_3D, 1);
    SHOW_GET(GL_TEXTURE_BINDING_CUBE_MAP, 1);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    show_error("bind 1D object to 2D");
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[2]);
    show_error("bind 3D object to cube map");
    glBindTexture(GL_TEXTURE_CUBE_MAP_POSITIVE_X, tex[3]);
    show_error("bind a cube face");
    SHOW_GET(GL_TEXTURE_BINDING_2D, 1);
    glEnable(GL_TEXTURE_3D);
    SHOW_ENABLED(GL_TEXTURE_3D);
    glDisable(GL_TEXTURE_3D);

    /* Images of each target. */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    glTexImage1D(GL_TEXTURE_1D, 1, GL_RGBA8, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, data);
    show_level("1d", GL_TEXTURE_1D, 0);
    show_level("1d", GL_TEXTURE_1D, 1);
    show_level("1d", GL_TEXTURE_1D, 2);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB5, 4, 2, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    show_level("3d", GL_TEXTURE_3D, 0);
    glTexImage3D(GL_TEXTURE_3D, 1, GL_LUMINANCE_ALPHA, 4, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, data);
    show_level("3d", GL_TEXTURE_3D, 1);
    for (f = 0; f < 6; f++)
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGB, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, data + 16 * f);
    show_level("cube+x", GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0);
    show_level("cube-z", GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0);
    show_level("cube itself", GL_TEXTURE_CUBE_MAP, 0);

    /* glGetTexImage of each. */
    memset(out, 0, sizeof out);
    glGetTexImage(GL_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    show_bytes("get 1d", out, 16);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    memset(out, 0, sizeof out);
    glGetTexImage(GL_TEXTURE_3D, 0, GL_RGB, GL_UNSIGNED_BYTE, out);
    show_bytes("get 3d", out, 4 * 2 * 3 * 3);
    memset(out, 0, sizeof out);
    glGetTexImage(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    show_bytes("get cube-y", out, 16);
    glGetTexImage(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    show_error("get cube map itself");
    glTexSubImage3D(GL_TEXTURE_3D, 0, 1, 1, 1, 2, 1, 2, GL_RGBA, GL_UNSIGNED_BYTE, data + 100);
    show_error("sub 3d");
    memset(out, 0, sizeof out);
    glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    show_bytes("get 3d after sub", out, 4 * 2 * 3 * 4);

    /* Proxies. */
    glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_RGBA, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    show_level("proxy1d 16384", GL_PROXY_TEXTURE_1D, 0);
    glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_RGBA, 16386, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    show_level("proxy1d 16384+border", GL_PROXY_TEXTURE_1D, 0);
    glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_RGBA, 16385, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    show_level("proxy1d 16385", GL_PROXY_TEXTURE_1D, 0);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 3, GL_RGBA, 2048, 2048, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    show_level("proxy2d 2048 at level 3", GL_PROXY_TEXTURE_2D, 3);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 3, GL_RGBA, 2049, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    show_level("proxy2d 2049 at level 3", GL_PROXY_TEXTURE_2D, 3);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA16, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    show_level("proxy2d 2GiB", GL_PROXY_TEXTURE_2D, 0);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_LUMINANCE8, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    show_level("proxy2d luminance 256MiB", GL_PROXY_TEXTURE_2D, 0);
    glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA8, 512, 512, 512, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    show_level("proxy3d 512", GL_PROXY_TEXTURE_3D, 0);
    glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA8, 2048, 2048, 2048, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    show_level("proxy3d 2048", GL_PROXY_TEXTURE_3D, 0);
    glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA8, 4096, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    show_level("proxy3d 4096", GL_PROXY_TEXTURE_3D, 0);
    glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, NULL);
    show_level("proxycube 64", GL_PROXY_TEXTURE_CUBE_MAP, 0);
    glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGB, 64, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, NULL);
    show_error("proxycube 64x32");
    show_level("proxycube 64x32", GL_PROXY_TEXTURE_CUBE_MAP, 0);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 8, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, NULL);
    show_level("proxy depth24", GL_PROXY_TEXTURE_2D, 0);

    /* Component sizes of the sized formats. */
    for (i = 0; i < sizeof sized / sizeof sized[0]; i++) {
        char name[32];
        sprintf(name, "format 0x%04x", sized[i]);
        glTexImage2D(GL_PROXY_TEXTURE_2D, 0, sized[i], 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        show_level(name, GL_PROXY_TEXTURE_2D, 0);
    }
    {
        static const GLenum depths[] = {GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24,
                                        GL_DEPTH_COMPONENT32};
        for (i = 0; i < 4; i++) {
            char name[32];
            sprintf(name, "depth 0x%04x", depths[i]);
            glTexImage2D(GL_PROXY_TEXTURE_2D, 0, depths[i], 1, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT, NULL);
            show_level(name, GL_PROXY_TEXTURE_2D, 0);
        }
    }

    /* Parameters of each target. */
    show_params("1d", GL_TEXTURE_1D);
    show_params("3d", GL_TEXTURE_3D);
    show_params("cube", GL_TEXTURE_CUBE_MAP);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_COMPARE_FUNC, GL_GREATER);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
    glTexParameterf(GL_TEXTURE_1D, GL_TEXTURE_MIN_LOD, 1.5f);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAX_LEVEL, 3);
    show_params("3d set", GL_TEXTURE_3D);
    show_params("cube set", GL_TEXTURE_CUBE_MAP);
    show_params("1d set", GL_TEXTURE_1D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_LEQUAL);
    show_error("compare mode GL_LEQUAL");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_RGBA);
    show_error("compare func GL_RGBA");
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_RGB);
    show_error("depth texture mode GL_RGB");
    glTexParameteri(GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    show_error("parameter of a cube face");
    glTexParameteri(GL_PROXY_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    show_error("parameter of a proxy");

    /* Copies from the framebuffer (16×16, cleared). */
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClearDepth(0.25);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 4, 4, 0);
    show_level("copy 2d", GL_TEXTURE_2D, 0);
    memset(out, 0, sizeof out);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    show_bytes("copy 2d texel", out, 4);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 0, 0, 2, 2, 0);
    memset(out, 0, sizeof out);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    show_bytes("copy luminance texel", out, 4);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 2, 2, 0);
    show_level("copy depth", GL_TEXTURE_2D, 0);
    {
        GLfloat d[4] = {-1, -1, -1, -1};
        glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d);
        /* Two decimals: depth textures are read back with 8 bits. */
        printf("copy depth value %.2f\n", d[0]);
        show_error("copy depth value");
    }
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 0, 0, 4, 4);
    show_error("copy sub beyond the image");
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 0, 0, 2, 2);
    show_error("copy sub inside");
    glCopyTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0);
    show_error("copy to a proxy");
    glCopyTexImage2D(GL_TEXTURE_2D, 0, 0x1234, 0, 0, 4, 4, 0);
    show_error("copy bad internal format");
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 2);
    show_error("copy border 2");
    glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGBA, 0, 0, 4, 2, 0);
    show_error("copy non-square cube face");
    glBindTexture(GL_TEXTURE_1D, tex[0]);
    glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 0, 0, 8, 0);
    show_level("copy 1d", GL_TEXTURE_1D, 0);
    glBindTexture(GL_TEXTURE_3D, tex[2]);
    glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 2, 0, 0, 4, 2);
    show_error("copy sub 3d");
    glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 3, 0, 0, 4, 2);
    show_error("copy sub 3d beyond the slices");
    glBindTexture(GL_TEXTURE_2D, tex[4]);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 1, 1);
    show_error("copy sub without an image");

    /* Errors of the image commands. */
    glTexImage1D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    show_error("teximage1d on 2d");
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, -1, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    show_error("teximage3d negative depth");
    glTexImage3D(GL_TEXTURE_3D, 12, GL_RGBA, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    show_error("teximage3d level 12");
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4096, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    show_error("teximage3d 4096");
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, data);
    show_error("teximage3d border 2");
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    show_error("cube face not square");
    glTexImage2D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    show_error("teximage2d on the cube map");
    glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, data);
    show_error("subimage3d without an image");
    glTexSubImage1D(GL_TEXTURE_1D, 0, 6, 4, GL_RGBA, GL_UNSIGNED_BYTE, data);
    show_error("subimage1d beyond");
    glGetTexLevelParameteriv(GL_TEXTURE_1D, 15, GL_TEXTURE_WIDTH, (GLint *)out);
    show_error("level parameter level 15");
    glGetTexLevelParameteriv(GL_TEXTURE_3D, 12, GL_TEXTURE_WIDTH, (GLint *)out);
    show_error("3d level parameter level 12");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    show_error("depth format with colour data");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, data);
    show_error("colour format with depth data");
    return end_state_test();
}
