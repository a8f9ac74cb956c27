/* Reads right after drawing tens of thousands of triangles (c_tests/grid.h:
 * several full scenes, the last ones possibly still being shaded on another
 * thread when the read comes) see every triangle drawn before them:
 * glReadPixels, the OSMesa buffer after glFinish, glCopyPixels, glAccum's
 * GL_LOAD and GL_RETURN, glCopyTexImage2D (read back with glGetTexImage),
 * an occlusion query's sample count; a texture replaced, updated and
 * deleted while triangles drawn with it are unshaded leaves each triangle
 * with the texture it was drawn with; a context destroyed with triangles
 * unshaded, and a new one drawn in. Each line: drawn pixels and a hash. */
#define GL_GLEXT_PROTOTYPES 1
#include "../common.h"
#include "../grid.h"

static GLubyte tex_pixels[256 * 256 * 4];

/* Unit 0's texture `name` becomes one texel of colour (r, g, b). */
static void one_texel(GLuint name, GLubyte r, GLubyte g, GLubyte b, int sub)
{
    GLubyte texel[4] = {r, g, b, 255};
    glBindTexture(GL_TEXTURE_2D, name);
    if (sub)
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    else
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
}

int main(void)
{
    GLuint query = 0, samples = 0, tex = 0;
    OSMesaContext old_ctx;
    GLubyte *old_buffer;

    make_test_context(GRID_W, GRID_H, 16);
    grid_projection();
    glClearColor(0, 0, 0, 0);

    glClear(GL_COLOR_BUFFER_BIT);
    draw_grid(0);
    grid_read();
    show_image("read_pixels", grid_pixels, GRID_W, GRID_H);

    glClear(GL_COLOR_BUFFER_BIT);
    draw_grid(1);
    glFinish();
    show_image("osmesa_buffer", test_buffer, GRID_W, GRID_H);

    /* The bottom half copied over the top half. */
    glClear(GL_COLOR_BUFFER_BIT);
    draw_grid(2);
    glRasterPos2i(0, GRID_H / 2);
    glCopyPixels(0, 0, GRID_W, GRID_H / 2, GL_COLOR);
    grid_read();
    show_image("copy_pixels", grid_pixels, GRID_W, GRID_H);

    /* Loaded from one grid, returned over the next. */
    glClear(GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
    draw_grid(3);
    glAccum(GL_LOAD, 1.0f);
    draw_grid(4);
    glAccum(GL_RETURN, 1.0f);
    grid_read();
    show_image("accum_return", grid_pixels, GRID_W, GRID_H);

    glClear(GL_COLOR_BUFFER_BIT);
    draw_grid(5);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 256, 256, 0);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_pixels);
    show_image("copy_tex_image", tex_pixels, 256, 256);

    glGenQueries(1, &query);
    glClear(GL_COLOR_BUFFER_BIT);
    glBeginQuery(GL_SAMPLES_PASSED, query);
    draw_grid(6);
    glEndQuery(GL_SAMPLES_PASSED);
    glGetQueryObjectuiv(query, GL_QUERY_RESULT, &samples);
    printf("occlusion_samples %u\n", samples);
    glDeleteQueries(1, &query);

    /* Thirds of the grid textured red (glTexImage2D), then green
     * (glTexSubImage2D), then blue (a new glTexImage2D); the texture is
     * deleted right after the last third is drawn. */
    glGenTextures(1, &tex);
    one_texel(tex, 255, 0, 0, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glTexCoord2f(0.5f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    draw_grid_rows(7, 0, 43);
    one_texel(tex, 0, 255, 0, 1);
    draw_grid_rows(7, 43, 86);
    one_texel(tex, 0, 0, 255, 0);
    draw_grid_rows(7, 86, GRID_ROWS);
    glDeleteTextures(1, &tex);
    grid_read();
    show_image("textures_changed", grid_pixels, GRID_W, GRID_H);
    printf("textures_changed.red %d %d %d\n", grid_pixels[0], grid_pixels[1], grid_pixels[2]);
    printf("textures_changed.green %d %d %d\n", grid_pixels[(100 * GRID_W) * 4],
           grid_pixels[(100 * GRID_W) * 4 + 1], grid_pixels[(100 * GRID_W) * 4 + 2]);
    printf("textures_changed.blue %d %d %d\n", grid_pixels[(GRID_H - 1) * GRID_W * 4],
           grid_pixels[(GRID_H - 1) * GRID_W * 4 + 1], grid_pixels[(GRID_H - 1) * GRID_W * 4 + 2]);
    glDisable(GL_TEXTURE_2D);
    show_error("textures_changed.error");

    /* Destroyed with a grid unshaded, after another context is made
     * current (Mesa cannot destroy its current context with rendering
     * pending); the new one draws a grid. */
    glClear(GL_COLOR_BUFFER_BIT);
    draw_grid(8);
    old_ctx = test_ctx;
    old_buffer = test_buffer;
    make_test_context(GRID_W, GRID_H, 0);
    OSMesaDestroyContext(old_ctx);
    free(old_buffer);
    grid_projection();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    draw_grid(9);
    grid_read();
    show_image("after_destroy", grid_pixels, GRID_W, GRID_H);
    return end_state_test();
}
