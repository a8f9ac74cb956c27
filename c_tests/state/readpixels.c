/* glReadPixels of a known 5x3 pattern (drawn as points) in GL_RGBA and
 * GL_RGB, as GL_UNSIGNED_BYTE and GL_FLOAT, with pack alignments 1, 2, 4 and
 * 8, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_PIXELS/ROWS, and a read partly outside
 * the window. Bytes the read must not touch are preset to 0xAA, and every
 * byte of each destination is printed. */
#include "../common.h"

static GLubyte dest[512];

static void dump(const char *name, int count)
{
    int i;
    printf("%s", name);
    for (i = 0; i < count; i++)
        printf(" %02x", dest[i]);
    printf("\n");
}

static void read_ub(const char *name, GLenum format, int align)
{
    char label[64];
    memset(dest, 0xAA, sizeof dest);
    glPixelStorei(GL_PACK_ALIGNMENT, align);
    glReadPixels(1, 1, 5, 3, format, GL_UNSIGNED_BYTE, dest);
    sprintf(label, "%s.align%d", name, align);
    show_error(label);
    dump(label, 3 * 5 * 4 + 3 * 8);
}

int main(void)
{
    int x, y, align;
    GLfloat fv[5 * 3 * 4 + 4];
    begin_state_test();
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 16, 0, 16, -1, 1);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    for (y = 0; y < 16; y++) {
        for (x = 0; x < 16; x++) {
            glColor4f(x / 15.0f, y / 15.0f, ((x + y) % 3) / 2.0f, (x * y % 5) / 4.0f);
            glVertex2f(x + 0.5f, y + 0.5f);
        }
    }
    glEnd();
    for (align = 1; align <= 8; align *= 2) {
        read_ub("rgba_ub", GL_RGBA, align);
        read_ub("rgb_ub", GL_RGB, align);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    for (x = 0; x < 5 * 3 * 4 + 4; x++)
        fv[x] = -7.0f;
    glReadPixels(1, 1, 5, 3, GL_RGBA, GL_FLOAT, fv);
    show_error("rgba_float");
    printf("rgba_float");
    for (x = 0; x < 5 * 3 * 4 + 4; x++)
        print_float(fv[x]);
    printf("\n");
    for (x = 0; x < 5 * 3 * 4 + 4; x++)
        fv[x] = -7.0f;
    glReadPixels(1, 1, 5, 3, GL_RGB, GL_FLOAT, fv);
    show_error("rgb_float");
    printf("rgb_float");
    for (x = 0; x < 5 * 3 * 3 + 4; x++)
        print_float(fv[x]);
    printf("\n");
    /* Row length and skips: read 2x2 at (3, 4) into a 7-pixel-wide image at
     * pixel (1, 2). */
    memset(dest, 0xAA, sizeof dest);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 7);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_PACK_SKIP_ROWS, 2);
    glReadPixels(3, 4, 2, 2, GL_RGB, GL_UNSIGNED_BYTE, dest);
    show_error("row_length_skip");
    dump("row_length_skip", 7 * 3 * 5);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    /* A read inside the window, touching its top-right corner. */
    memset(dest, 0xAA, sizeof dest);
    glReadPixels(14, 14, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, dest);
    show_error("corner");
    dump("corner", 20);
    /* Clear colour round trip: 0.5 is stored as 128 (round to nearest). */
    glClearColor(0.5f, 0.25f, 0.75f, 0.2f);
    glClear(GL_COLOR_BUFFER_BIT);
    memset(dest, 0xAA, sizeof dest);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, dest);
    dump("clear", 8);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, fv);
    printf("clear_float");
    print_float(fv[0]); print_float(fv[1]); print_float(fv[2]); print_float(fv[3]);
    printf("\n");
    return end_state_test();
}
