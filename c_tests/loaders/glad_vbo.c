/* A glad program (the GL 1.5 compatibility loader in glad/): gladLoadGL,
 * then the version and extension flags glad derived, then draw_scene()
 * through glad's function pointers.
 *
 * On softgl, gladLoadGL() opens libGL.so.1 and fetches every function with
 * its glXGetProcAddressARB. Built with -DREFERENCE_OSMESA for the Mesa
 * reference, it loads with OSMesaGetProcAddress instead (Mesa's OSMesa has
 * no GLX). */
#define GL_GLEXT_LEGACY 1
#include "glad/glad.h"
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene.h"

int main(int argc, char **argv)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    GLubyte *pixels = calloc(128 * 128, 4);
    int ok;
    if (argc < 2 || !ctx || !pixels || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, 128, 128))
        return 1;
#ifdef REFERENCE_OSMESA
    ok = gladLoadGLLoader((GLADloadproc)OSMesaGetProcAddress);
#else
    ok = gladLoadGL();
#endif
    printf("gladLoadGL %d\n", ok);
    if (!ok)
        return 1;
    show_flag("GL_VERSION_1_1", GLAD_GL_VERSION_1_1);
    show_flag("GL_VERSION_1_2", GLAD_GL_VERSION_1_2);
    show_flag("GL_VERSION_1_3", GLAD_GL_VERSION_1_3);
    show_flag("GL_VERSION_1_4", GLAD_GL_VERSION_1_4);
    show_flag("GL_VERSION_1_5", GLAD_GL_VERSION_1_5);
    show_flag("GL_ARB_vertex_buffer_object", GLAD_GL_ARB_vertex_buffer_object);
    show_flag("GL_EXT_blend_minmax", GLAD_GL_EXT_blend_minmax);
    show_flag("GL_EXT_blend_func_separate", GLAD_GL_EXT_blend_func_separate);
    show_flag("GL_EXT_blend_color", GLAD_GL_EXT_blend_color);
    show_flag("GL_EXT_multi_draw_arrays", GLAD_GL_EXT_multi_draw_arrays);
    if (!GLAD_GL_ARB_vertex_buffer_object || !GLAD_GL_EXT_blend_minmax || !GLAD_GL_EXT_blend_func_separate ||
        !GLAD_GL_EXT_blend_color || !GLAD_GL_EXT_multi_draw_arrays) {
        printf("missing an extension the scene needs\n");
        return 1;
    }
    glGetError(); /* what the loader's own queries may have left */
    draw_scene();
    {
        GLenum e = glGetError();
        if (e != GL_NO_ERROR) {
            printf("GL error 0x%04x\n", e);
            return 1;
        }
    }
    if (!write_pam(argv[1], pixels))
        return 1;
    OSMesaDestroyContext(ctx);
    free(pixels);
    return 0;
}
