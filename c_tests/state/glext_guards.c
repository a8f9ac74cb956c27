/* <GL/glext.h> as a program of the era uses it: each extension's tokens
 * under its `#ifdef GL_<extension>` guard, so that a header missing the
 * guard makes the program print "missing" instead of the state the tokens
 * set. Every guard here is an extension GL_EXTENSIONS lists; the program
 * prints whether it is listed, and the state its tokens reach. */
#include "../common.h"
#include <GL/glext.h>

/* From the string of names GL_EXTENSIONS returns: whether `name` is one. */
static int listed(const char *name)
{
    const char *all = (const char *)glGetString(GL_EXTENSIONS);
    size_t n = strlen(name);
    const char *p = all;
    while (p && (p = strstr(p, name)) != NULL) {
        if ((p == all || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
            return 1;
        p += n;
    }
    return 0;
}

#define GUARD(ext) printf("%s defined listed %d\n", #ext, listed(#ext))
#define MISSING(ext) printf("%s missing\n", #ext)

static void show_tex_param(const char *name, GLenum target, GLenum pname)
{
    GLint v = SENTINEL_I;
    glGetTexParameteriv(target, pname, &v);
    printf("%s 0x%x\n", name, (unsigned)v);
    show_error(name);
}

/* Extension functions, from OSMesaGetProcAddress (Mesa's libOSMesa does
 * not export them). */
static void (*ProvokingVertexEXT)(GLenum mode);
static void (*ActiveStencilFaceEXT)(GLenum face);
static void (*StencilFuncSeparateATI)(GLenum frontfunc, GLenum backfunc, GLint ref, GLuint mask);
static void (*StencilOpSeparateATI)(GLenum face, GLenum sfail, GLenum dpfail, GLenum dppass);

int main(void)
{
    GLuint tex;
    test_stencil_bits = 8;
    begin_state_test();
    ProvokingVertexEXT = (void (*)(GLenum))OSMesaGetProcAddress("glProvokingVertexEXT");
    ActiveStencilFaceEXT = (void (*)(GLenum))OSMesaGetProcAddress("glActiveStencilFaceEXT");
    StencilFuncSeparateATI = (void (*)(GLenum, GLenum, GLint, GLuint))OSMesaGetProcAddress("glStencilFuncSeparateATI");
    StencilOpSeparateATI = (void (*)(GLenum, GLenum, GLenum, GLenum))OSMesaGetProcAddress("glStencilOpSeparateATI");
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);

#ifdef GL_EXT_packed_depth_stencil
    GUARD(GL_EXT_packed_depth_stencil);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8_EXT, 4, 4, 0, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT,
                 NULL);
    show_error("glTexImage2D(GL_DEPTH24_STENCIL8_EXT)");
    {
        GLint v = SENTINEL_I;
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_STENCIL_SIZE_EXT, &v);
        printf("GL_TEXTURE_STENCIL_SIZE_EXT %d\n", v);
        show_error("GL_TEXTURE_STENCIL_SIZE_EXT");
    }
#else
    MISSING(GL_EXT_packed_depth_stencil);
#endif
#ifdef GL_NV_packed_depth_stencil
    GUARD(GL_NV_packed_depth_stencil);
    {
        GLuint v = 0;
        glClearDepth(0.5);
        glClearStencil(0x5a);
        glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        glReadPixels(0, 0, 1, 1, GL_DEPTH_STENCIL_NV, GL_UNSIGNED_INT_24_8_NV, &v);
        printf("read.GL_DEPTH_STENCIL_NV stencil 0x%02x depth_high 0x%02x\n", v & 0xff, v >> 24);
        show_error("read.GL_DEPTH_STENCIL_NV");
    }
#else
    MISSING(GL_NV_packed_depth_stencil);
#endif

#ifdef GL_ARB_depth_clamp
    GUARD(GL_ARB_depth_clamp);
    glEnable(GL_DEPTH_CLAMP);
    SHOW_ENABLED(GL_DEPTH_CLAMP);
#else
    MISSING(GL_ARB_depth_clamp);
#endif
#ifdef GL_NV_depth_clamp
    GUARD(GL_NV_depth_clamp);
    SHOW_ENABLED(GL_DEPTH_CLAMP_NV);
    glDisable(GL_DEPTH_CLAMP_NV);
    SHOW_ENABLED(GL_DEPTH_CLAMP_NV);
#else
    MISSING(GL_NV_depth_clamp);
#endif

#ifdef GL_ATI_separate_stencil
    GUARD(GL_ATI_separate_stencil);
    StencilFuncSeparateATI(GL_NEVER, GL_LESS, 3, 0x0f);
    StencilOpSeparateATI(GL_BACK, GL_INCR, GL_DECR, GL_INVERT);
    show_error("ATI_separate_stencil");
    SHOW_GET(GL_STENCIL_BACK_FUNC_ATI, 1);
    SHOW_GET(GL_STENCIL_BACK_FAIL_ATI, 1);
    SHOW_GET(GL_STENCIL_BACK_PASS_DEPTH_FAIL_ATI, 1);
    SHOW_GET(GL_STENCIL_BACK_PASS_DEPTH_PASS_ATI, 1);
#else
    MISSING(GL_ATI_separate_stencil);
#endif
#ifdef GL_EXT_stencil_two_side
    GUARD(GL_EXT_stencil_two_side);
    glEnable(GL_STENCIL_TEST_TWO_SIDE_EXT);
    ActiveStencilFaceEXT(GL_BACK);
    SHOW_ENABLED(GL_STENCIL_TEST_TWO_SIDE_EXT);
    SHOW_GET(GL_ACTIVE_STENCIL_FACE_EXT, 1);
    ActiveStencilFaceEXT(GL_FRONT);
    glDisable(GL_STENCIL_TEST_TWO_SIDE_EXT);
#else
    MISSING(GL_EXT_stencil_two_side);
#endif
#ifdef GL_EXT_stencil_wrap
    GUARD(GL_EXT_stencil_wrap);
    glStencilOp(GL_INCR_WRAP_EXT, GL_DECR_WRAP_EXT, GL_KEEP);
    SHOW_GET(GL_STENCIL_FAIL, 1);
    SHOW_GET(GL_STENCIL_PASS_DEPTH_FAIL, 1);
#else
    MISSING(GL_EXT_stencil_wrap);
#endif

#ifdef GL_EXT_provoking_vertex
    GUARD(GL_EXT_provoking_vertex);
    ProvokingVertexEXT(GL_FIRST_VERTEX_CONVENTION_EXT);
    show_error("glProvokingVertexEXT");
    SHOW_GET(GL_PROVOKING_VERTEX_EXT, 1);
    SHOW_GET(GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION_EXT, 1);
    ProvokingVertexEXT(GL_LAST_VERTEX_CONVENTION_EXT);
    SHOW_GET(GL_PROVOKING_VERTEX_EXT, 1);
#else
    MISSING(GL_EXT_provoking_vertex);
#endif

#ifdef GL_ARB_texture_cube_map
    GUARD(GL_ARB_texture_cube_map);
    glBindTexture(GL_TEXTURE_CUBE_MAP_ARB, 7);
    SHOW_GET(GL_TEXTURE_BINDING_CUBE_MAP_ARB, 1);
    glTexParameteri(GL_TEXTURE_CUBE_MAP_ARB, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    show_tex_param("cube.GL_TEXTURE_WRAP_S", GL_TEXTURE_CUBE_MAP_ARB, GL_TEXTURE_WRAP_S);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP_ARB);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP_ARB);
    show_error("glTexGeni(GL_REFLECTION_MAP_ARB, GL_NORMAL_MAP_ARB)");
    glBindTexture(GL_TEXTURE_2D, tex);
#else
    MISSING(GL_ARB_texture_cube_map);
#endif
#ifdef GL_ARB_multitexture
    GUARD(GL_ARB_multitexture);
    glActiveTextureARB(GL_TEXTURE1_ARB);
    SHOW_GET(GL_ACTIVE_TEXTURE_ARB, 1);
    glActiveTextureARB(GL_TEXTURE0_ARB);
#else
    MISSING(GL_ARB_multitexture);
#endif
#ifdef GL_ARB_depth_texture
    GUARD(GL_ARB_depth_texture);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE_ARB, GL_ALPHA);
    show_tex_param("GL_DEPTH_TEXTURE_MODE_ARB", GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE_ARB);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24_ARB, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, NULL);
    show_error("glTexImage2D(GL_DEPTH_COMPONENT24_ARB)");
#else
    MISSING(GL_ARB_depth_texture);
#endif
#ifdef GL_ARB_shadow
    GUARD(GL_ARB_shadow);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE_ARB, GL_COMPARE_R_TO_TEXTURE_ARB);
    show_tex_param("GL_TEXTURE_COMPARE_MODE_ARB", GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE_ARB);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC_ARB, GL_GEQUAL);
    show_tex_param("GL_TEXTURE_COMPARE_FUNC_ARB", GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC_ARB);
#else
    MISSING(GL_ARB_shadow);
#endif
#ifdef GL_ARB_texture_border_clamp
    GUARD(GL_ARB_texture_border_clamp);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER_ARB);
    show_tex_param("GL_CLAMP_TO_BORDER_ARB", GL_TEXTURE_2D, GL_TEXTURE_WRAP_S);
#else
    MISSING(GL_ARB_texture_border_clamp);
#endif
#ifdef GL_ARB_texture_mirrored_repeat
    GUARD(GL_ARB_texture_mirrored_repeat);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT_ARB);
    show_tex_param("GL_MIRRORED_REPEAT_ARB", GL_TEXTURE_2D, GL_TEXTURE_WRAP_T);
#else
    MISSING(GL_ARB_texture_mirrored_repeat);
#endif
#ifdef GL_SGIS_texture_edge_clamp
    GUARD(GL_SGIS_texture_edge_clamp);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE_SGIS);
    show_tex_param("GL_CLAMP_TO_EDGE_SGIS", GL_TEXTURE_2D, GL_TEXTURE_WRAP_T);
#else
    MISSING(GL_SGIS_texture_edge_clamp);
#endif
#ifdef GL_SGIS_generate_mipmap
    GUARD(GL_SGIS_generate_mipmap);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP_SGIS, GL_TRUE);
    show_tex_param("GL_GENERATE_MIPMAP_SGIS", GL_TEXTURE_2D, GL_GENERATE_MIPMAP_SGIS);
    glHint(GL_GENERATE_MIPMAP_HINT_SGIS, GL_NICEST);
    SHOW_GET(GL_GENERATE_MIPMAP_HINT_SGIS, 1);
#else
    MISSING(GL_SGIS_generate_mipmap);
#endif
#ifdef GL_SGIS_texture_lod
    GUARD(GL_SGIS_texture_lod);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL_SGIS, 3);
    show_tex_param("GL_TEXTURE_MAX_LEVEL_SGIS", GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL_SGIS);
#else
    MISSING(GL_SGIS_texture_lod);
#endif
#ifdef GL_EXT_texture_lod_bias
    GUARD(GL_EXT_texture_lod_bias);
    {
        GLfloat bias = 0.0f;
        glTexEnvf(GL_TEXTURE_FILTER_CONTROL_EXT, GL_TEXTURE_LOD_BIAS_EXT, 0.5f);
        glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL_EXT, GL_TEXTURE_LOD_BIAS_EXT, &bias);
        printf("GL_TEXTURE_LOD_BIAS_EXT %g\n", bias);
        show_error("GL_TEXTURE_LOD_BIAS_EXT");
    }
#else
    MISSING(GL_EXT_texture_lod_bias);
#endif
#ifdef GL_EXT_texture3D
    GUARD(GL_EXT_texture3D);
    glPixelStorei(GL_PACK_IMAGE_HEIGHT_EXT, 4);
    SHOW_GET(GL_PACK_IMAGE_HEIGHT_EXT, 1);
    glPixelStorei(GL_PACK_IMAGE_HEIGHT_EXT, 0);
#else
    MISSING(GL_EXT_texture3D);
#endif

#ifdef GL_EXT_bgra
    GUARD(GL_EXT_bgra);
    {
        GLubyte px[4] = {0, 0, 0, 0};
        glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glReadPixels(0, 0, 1, 1, GL_BGRA_EXT, GL_UNSIGNED_BYTE, px);
        printf("read.GL_BGRA_EXT %u %u %u %u\n", px[0], px[1], px[2], px[3]);
        show_error("read.GL_BGRA_EXT");
    }
#else
    MISSING(GL_EXT_bgra);
#endif
#ifdef GL_EXT_packed_pixels
    GUARD(GL_EXT_packed_pixels);
    {
        GLuint v = 0;
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_EXT, &v);
        printf("read.GL_UNSIGNED_INT_8_8_8_8_EXT 0x%08x\n", v);
        show_error("read.GL_UNSIGNED_INT_8_8_8_8_EXT");
    }
#else
    MISSING(GL_EXT_packed_pixels);
#endif

#ifdef GL_EXT_blend_minmax
    GUARD(GL_EXT_blend_minmax);
    glBlendEquation(GL_MAX_EXT);
    SHOW_GET(GL_BLEND_EQUATION_EXT, 1);
    glBlendEquation(GL_FUNC_ADD_EXT);
#else
    MISSING(GL_EXT_blend_minmax);
#endif
#ifdef GL_EXT_blend_subtract
    GUARD(GL_EXT_blend_subtract);
    glBlendEquation(GL_FUNC_REVERSE_SUBTRACT_EXT);
    SHOW_GET(GL_BLEND_EQUATION_EXT, 1);
    glBlendEquation(GL_FUNC_ADD_EXT);
#else
    MISSING(GL_EXT_blend_subtract);
#endif
#ifdef GL_EXT_blend_func_separate
    GUARD(GL_EXT_blend_func_separate);
    SHOW_GET(GL_BLEND_SRC_RGB_EXT, 1);
    SHOW_GET(GL_BLEND_DST_ALPHA_EXT, 1);
#else
    MISSING(GL_EXT_blend_func_separate);
#endif
#ifdef GL_EXT_separate_specular_color
    GUARD(GL_EXT_separate_specular_color);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL_EXT, GL_SEPARATE_SPECULAR_COLOR_EXT);
    SHOW_GET(GL_LIGHT_MODEL_COLOR_CONTROL_EXT, 1);
#else
    MISSING(GL_EXT_separate_specular_color);
#endif
#ifdef GL_EXT_rescale_normal
    GUARD(GL_EXT_rescale_normal);
    glEnable(GL_RESCALE_NORMAL_EXT);
    SHOW_ENABLED(GL_RESCALE_NORMAL_EXT);
#else
    MISSING(GL_EXT_rescale_normal);
#endif
#ifdef GL_EXT_fog_coord
    GUARD(GL_EXT_fog_coord);
    glFogi(GL_FOG_COORDINATE_SOURCE_EXT, GL_FOG_COORDINATE_EXT);
    SHOW_GET(GL_FOG_COORDINATE_SOURCE_EXT, 1);
#else
    MISSING(GL_EXT_fog_coord);
#endif
#ifdef GL_EXT_secondary_color
    GUARD(GL_EXT_secondary_color);
    SHOW_GET(GL_CURRENT_SECONDARY_COLOR_EXT, 4);
#else
    MISSING(GL_EXT_secondary_color);
#endif
#ifdef GL_ARB_point_parameters
    GUARD(GL_ARB_point_parameters);
    SHOW_GET(GL_POINT_FADE_THRESHOLD_SIZE_ARB, 1);
#else
    MISSING(GL_ARB_point_parameters);
#endif
#ifdef GL_ARB_vertex_buffer_object
    GUARD(GL_ARB_vertex_buffer_object);
    SHOW_GET(GL_ARRAY_BUFFER_BINDING_ARB, 1);
#else
    MISSING(GL_ARB_vertex_buffer_object);
#endif
#ifdef GL_EXT_vertex_array
    GUARD(GL_EXT_vertex_array);
    glEnableClientState(GL_VERTEX_ARRAY_EXT);
    SHOW_ENABLED(GL_VERTEX_ARRAY_EXT);
    glDisableClientState(GL_VERTEX_ARRAY_EXT);
#else
    MISSING(GL_EXT_vertex_array);
#endif
#ifdef GL_ARB_map_buffer_range
    GUARD(GL_ARB_map_buffer_range);
    printf("GL_MAP_WRITE_BIT|GL_MAP_INVALIDATE_RANGE_BIT 0x%x\n", GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_RANGE_BIT);
#else
    MISSING(GL_ARB_map_buffer_range);
#endif
#ifdef GL_ARB_occlusion_query
    GUARD(GL_ARB_occlusion_query);
#else
    MISSING(GL_ARB_occlusion_query);
#endif
#ifdef GL_ARB_window_pos
    GUARD(GL_ARB_window_pos);
#else
    MISSING(GL_ARB_window_pos);
#endif
#ifdef GL_MESA_window_pos
    GUARD(GL_MESA_window_pos);
#else
    MISSING(GL_MESA_window_pos);
#endif
    show_error("end");
    return end_state_test();
}
