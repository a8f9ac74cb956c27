/* glReadPixels with the GL 1.2 packed types and the BGR/BGRA formats: a
 * 4x2 block of a known pattern (drawn as points, with colours whose
 * conversion to fewer bits rounds differently from truncation), every byte
 * printed, and the format/type mismatches GL_INVALID_OPERATION. */
#include "../common.h"

static GLubyte dest[128];

static void read_as(const char *name, GLenum format, GLenum type, int bytes)
{
    int i;
    memset(dest, 0xAA, sizeof dest);
    glReadPixels(2, 3, 4, 2, format, type, dest);
    show_error(name);
    printf("%s", name);
    for (i = 0; i < bytes + 4; i++)
        printf(" %02x", dest[i]);
    printf("\n");
}

#define READ(format, type, bytes) read_as(#format "." #type, format, type, bytes)

int main(void)
{
    int x, y;
    begin_state_test();
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 16, 0, 16, -1, 1);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    for (y = 0; y < 16; y++) {
        for (x = 0; x < 16; x++) {
            glColor4ub((GLubyte)(15 + 37 * x), (GLubyte)(7 + 61 * y), (GLubyte)(250 - 29 * (x + y)),
                       (GLubyte)(9 + 45 * ((x * y) % 6)));
            glVertex2f(x + 0.5f, y + 0.5f);
        }
    }
    glEnd();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    READ(GL_BGR, GL_UNSIGNED_BYTE, 24);
    READ(GL_BGRA, GL_UNSIGNED_BYTE, 32);
    READ(GL_RGB, GL_UNSIGNED_BYTE_3_3_2, 8);
    READ(GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, 8);
    READ(GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 16);
    READ(GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, 16);
    READ(GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, 16);
    READ(GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV, 16);
    READ(GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4, 16);
    READ(GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, 16);
    READ(GL_RGBA, GL_UNSIGNED_SHORT_1_5_5_5_REV, 16);
    READ(GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, 16);
    READ(GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, 32);
    READ(GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV, 32);
    READ(GL_BGRA, GL_UNSIGNED_INT_8_8_8_8, 32);
    READ(GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, 32);
    READ(GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, 32);
    READ(GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, 32);
    /* Mismatched format and type. */
    READ(GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, 0);
    READ(GL_BGR, GL_UNSIGNED_SHORT_5_6_5, 0);
    READ(GL_RGB, GL_UNSIGNED_INT_8_8_8_8, 0);
    READ(GL_LUMINANCE, GL_UNSIGNED_SHORT_4_4_4_4, 0);
    /* Alignment 4 with 16-bit pixels: rows of 3 pixels are padded. */
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    memset(dest, 0xAA, sizeof dest);
    glReadPixels(2, 3, 3, 2, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, dest);
    show_error("565.align4");
    printf("565.align4");
    for (x = 0; x < 20; x++)
        printf(" %02x", dest[x]);
    printf("\n");
    return end_state_test();
}
