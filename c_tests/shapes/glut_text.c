/* Text with every GLUT font: bitmap strings and characters at raster
 * positions (one font per line, a centred line measured with
 * glutBitmapLength), and stroke text scaled into place. Rendered by
 * softgl's GLUT and by freeglut (tests/shapes.rs compares the pictures);
 * also built against the system's freeglut and run on softgl through
 * LD_LIBRARY_PATH, as a prebuilt binary would be. The program's own unpack
 * modes (least significant bit first, rows of 2 bytes) must survive the
 * text: a bitmap drawn with them after it shows whether they did.
 */
#include <GL/glut.h>
#include <GL/freeglut.h>
#include <string.h>

static void *const fonts[] = {GLUT_BITMAP_8_BY_13,        GLUT_BITMAP_9_BY_15,      GLUT_BITMAP_TIMES_ROMAN_10,
                              GLUT_BITMAP_TIMES_ROMAN_24, GLUT_BITMAP_HELVETICA_10, GLUT_BITMAP_HELVETICA_12,
                              GLUT_BITMAP_HELVETICA_18};
static const char *const names[] = {"8 by 13", "9 by 15", "Times Roman 10", "Times Roman 24", "Helvetica 10",
                                    "Helvetica 12", "Helvetica 18"};

static int width = 400, height = 320;

static void display(void)
{
    const unsigned char *centred = (const unsigned char *)"Centred: glutBitmapLength";
    const char *mono = "Mono 0123";
    int i, y = height - 28;

    static const GLubyte flag[8 * 2] = {0x01, 0, 0x03, 0, 0x07, 0, 0x0f, 0, 0x1f, 0, 0x01, 0, 0x01, 0, 0x01, 0};

    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, width, 0, height);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    for (i = 0; i < 7; i++) {
        glColor3f(1.0f, 1.0f - 0.1f * i, 0.4f + 0.08f * i);
        glRasterPos2i(8, y);
        glutBitmapString(fonts[i], (const unsigned char *)names[i]);
        glutBitmapString(fonts[i], (const unsigned char *)": The quick brown fox");
        y -= glutBitmapHeight(fonts[i]) + 2;
    }

    /* Every printable character, one call each. */
    glColor3f(0.5f, 1.0f, 0.5f);
    glRasterPos2i(4, y);
    for (i = 32; i < 127; i++) {
        if (i == 80)
            glRasterPos2i(4, y - 15);
        glutBitmapCharacter(GLUT_BITMAP_8_BY_13, i);
    }
    y -= 34;

    /* Two lines in one string, centred by the longest. */
    glColor3f(0.6f, 0.8f, 1.0f);
    glRasterPos2i((width - glutBitmapLength(GLUT_BITMAP_HELVETICA_12, centred)) / 2, y);
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, centred);
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, (const unsigned char *)"\nsecond line");

    /* Stroke text. */
    glColor3f(1.0f, 0.6f, 0.3f);
    glPushMatrix();
    glTranslatef(10, 40, 0);
    glScalef(0.2f, 0.2f, 0.2f);
    glutStrokeString(GLUT_STROKE_ROMAN, (const unsigned char *)"Stroke Roman!");
    glPopMatrix();
    glLineWidth(2.0f);
    glColor3f(0.3f, 1.0f, 1.0f);
    glPushMatrix();
    glTranslatef(width - 10 - 0.15f * glutStrokeLength(GLUT_STROKE_MONO_ROMAN, (const unsigned char *)mono), 10, 0);
    glScalef(0.15f, 0.15f, 0.15f);
    for (i = 0; mono[i]; i++)
        glutStrokeCharacter(GLUT_STROKE_MONO_ROMAN, mono[i]);
    glPopMatrix();
    glLineWidth(1.0f);

    /* A flag drawn with the unpack modes set above. */
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos2i(width - 24, height - 24);
    glBitmap(8, 8, 0, 0, 0, 0, flag);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    width = w;
    height = h;
    glViewport(0, 0, w, h);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
    glutInitWindowSize(width, height);
    glutCreateWindow("GLUT text");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glClearColor(0.08f, 0.08f, 0.12f, 1.0f);
    glutMainLoop();
    return 0;
}
