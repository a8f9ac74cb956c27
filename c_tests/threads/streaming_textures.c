/* softgl only (not compared with Mesa): a program that streams a new
 * texture image for every quad it draws, as a video player does.
 *
 * Each of 1000 quads gets its own 512x512 RGBA image (1 MiB) through
 * glTexImage2D. A binned triangle keeps its texture's image alive until it
 * is shaded, so a scene that waited for its 8,192 triangles would hold
 * every image at once (about 1 GiB here); softgl shades a scene once its
 * states hold 64 MiB of texels. Prints the peak resident size check and the
 * colour of the last quad (which must be the last image's). */
#include <sys/resource.h>
#include "../common.h"

#define SIZE 512
#define QUADS 1000

int main(void)
{
    static GLubyte image[SIZE * SIZE * 4];
    GLubyte pixel[4] = {0, 0, 0, 0};
    struct rusage usage;
    long peak_mib;
    int i;

    make_test_context(64, 64, 0);
    glEnable(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    for (i = 0; i < QUADS; i++) {
        memset(image, i % 251, sizeof image);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, SIZE, SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0); glVertex2f(-1, -1);
        glTexCoord2f(1, 0); glVertex2f(1, -1);
        glTexCoord2f(1, 1); glVertex2f(1, 1);
        glTexCoord2f(0, 1); glVertex2f(-1, 1);
        glEnd();
    }
    glReadPixels(32, 32, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    printf("last_quad %d %d %d %d (want %d)\n", pixel[0], pixel[1], pixel[2], pixel[3], (QUADS - 1) % 251);
    getrusage(RUSAGE_SELF, &usage);
    peak_mib = usage.ru_maxrss / 1024;
    /* 64 MiB in the scene being binned, as much in the one being shaded,
     * the current image and the program's own copy, and the library. */
    printf("peak_resident %s\n", peak_mib < 400 ? "ok" : "too large");
    if (peak_mib >= 400)
        fprintf(stderr, "peak resident size %ld MiB\n", peak_mib);
    OSMesaDestroyContext(test_ctx);
    return 0;
}
