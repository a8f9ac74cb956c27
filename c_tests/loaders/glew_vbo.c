/* A GLEW program: glewInit, then the version and extension flags GLEW
 * derived, then draw_scene() through GLEW's function pointers.
 *
 * Built with -DREFERENCE_OSMESA for the Mesa reference: Mesa's OSMesa has no
 * GLX, and GLEW fetches functions with glXGetProcAddressARB, so that build
 * defines glXGetProcAddressARB as OSMesa's loader (the program's definition
 * comes first in symbol lookup). On softgl, GLEW uses softgl's own. */
#include <GL/glew.h>
/* glew.h takes these away; osmesa.h needs them. */
#ifndef GLAPI
#define GLAPI extern
#endif
#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene.h"

#ifdef REFERENCE_OSMESA
void (*glXGetProcAddressARB(const GLubyte *name))(void)
{
    return (void (*)(void))OSMesaGetProcAddress((const char *)name);
}
#endif

int main(int argc, char **argv)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    GLubyte *pixels = calloc(128 * 128, 4);
    GLenum r;
    if (argc < 2 || !ctx || !pixels || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, 128, 128))
        return 1;
    /* glewInit loads the GL part (versions, extensions, functions) and then
     * the GLX part, which finds no X display with an OSMesa context (on
     * Mesa's as on softgl's): GLEW_ERROR_NO_GLX_DISPLAY then says the GL
     * part succeeded. */
    r = glewInit();
    printf("glewInit %s\n", r == GLEW_OK || r == GLEW_ERROR_NO_GLX_DISPLAY ? "gl-loaded" : (const char *)glewGetErrorString(r));
    if (r != GLEW_OK && r != GLEW_ERROR_NO_GLX_DISPLAY)
        return 1;
    show_flag("GL_VERSION_1_1", GLEW_VERSION_1_1);
    show_flag("GL_VERSION_1_2", GLEW_VERSION_1_2);
    show_flag("GL_VERSION_1_3", GLEW_VERSION_1_3);
    show_flag("GL_VERSION_1_4", GLEW_VERSION_1_4);
    show_flag("GL_VERSION_1_5", GLEW_VERSION_1_5);
    show_flag("GL_VERSION_2_0", GLEW_VERSION_2_0);
    show_flag("GL_VERSION_2_1", GLEW_VERSION_2_1);
    show_flag("GL_ARB_vertex_buffer_object", GLEW_ARB_vertex_buffer_object);
    show_flag("GL_ARB_window_pos", GLEW_ARB_window_pos);
    show_flag("GL_ARB_transpose_matrix", GLEW_ARB_transpose_matrix);
    show_flag("GL_EXT_blend_minmax", GLEW_EXT_blend_minmax);
    show_flag("GL_EXT_blend_subtract", GLEW_EXT_blend_subtract);
    show_flag("GL_EXT_blend_color", GLEW_EXT_blend_color);
    show_flag("GL_EXT_blend_func_separate", GLEW_EXT_blend_func_separate);
    show_flag("GL_EXT_multi_draw_arrays", GLEW_EXT_multi_draw_arrays);
    show_flag("GL_EXT_rescale_normal", GLEW_EXT_rescale_normal);
    show_flag("GL_EXT_separate_specular_color", GLEW_EXT_separate_specular_color);
    show_flag("GL_ARB_occlusion_query", GLEW_ARB_occlusion_query);
    show_flag("GL_ARB_point_parameters", GLEW_ARB_point_parameters);
    show_flag("GL_EXT_fog_coord", GLEW_EXT_fog_coord);
    show_flag("GL_EXT_secondary_color", GLEW_EXT_secondary_color);
    if (!GLEW_ARB_vertex_buffer_object || !GLEW_EXT_blend_minmax || !GLEW_EXT_blend_func_separate ||
        !GLEW_EXT_blend_color || !GLEW_EXT_multi_draw_arrays) {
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
