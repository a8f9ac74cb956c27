/* Records what the GLUT font functions send to the GL (trace.h) and what
 * the metric functions answer, for every glyph of every font, for
 * comparison of softgl's GLUT with freeglut. The first display writes the
 * record to $TRACE_OUT and exits.
 *
 *   cc glut_fonts_trace.c -rdynamic -lglut -lGL -lm -ldl
 */
#include "trace.h"
#include <GL/freeglut.h>

static void *const bitmap_fonts[] = {GLUT_BITMAP_8_BY_13,        GLUT_BITMAP_9_BY_15,   GLUT_BITMAP_TIMES_ROMAN_10,
                                     GLUT_BITMAP_TIMES_ROMAN_24, GLUT_BITMAP_HELVETICA_10, GLUT_BITMAP_HELVETICA_12,
                                     GLUT_BITMAP_HELVETICA_18};
static const char *const bitmap_names[] = {"8_BY_13",      "9_BY_15",      "TIMES_ROMAN_10", "TIMES_ROMAN_24",
                                           "HELVETICA_10", "HELVETICA_12", "HELVETICA_18"};
static void *const stroke_fonts[] = {GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN};
static const char *const stroke_names[] = {"ROMAN", "MONO_ROMAN"};

static const unsigned char text[] = "Hello, GLUT!\nSecond line: 0123456789 {}[]~\n\tend\xe9\xff";

static void note_int(const char *what, int v)
{
    char line[128];
    snprintf(line, sizeof line, "%s %d", what, v);
    trace_note(line);
}

static void note_float(const char *what, float v)
{
    char line[128];
    snprintf(line, sizeof line, "%s %.9g", what, v);
    trace_note(line);
}

static void display(void)
{
    char label[128];
    int f, c;

    glClear(GL_COLOR_BUFFER_BIT);
    trace_open("glut_fonts.trace");
    for (f = 0; f < 7; f++) {
        snprintf(label, sizeof label, "bitmap %s characters", bitmap_names[f]);
        trace_section(label);
        glRasterPos2i(0, 0);
        for (c = -1; c <= 256; c++)
            glutBitmapCharacter(bitmap_fonts[f], c);
        trace_stop();
        snprintf(label, sizeof label, "bitmap %s string", bitmap_names[f]);
        trace_section(label);
        glRasterPos2i(0, 0);
        glutBitmapString(bitmap_fonts[f], text);
        glutBitmapString(bitmap_fonts[f], (const unsigned char *)"");
        trace_stop();
        note_int("height", glutBitmapHeight(bitmap_fonts[f]));
        note_int("length", glutBitmapLength(bitmap_fonts[f], text));
        note_int("length of nothing", glutBitmapLength(bitmap_fonts[f], (const unsigned char *)""));
        for (c = -1; c <= 256; c++)
            note_int("width", glutBitmapWidth(bitmap_fonts[f], c));
    }
    for (f = 0; f < 2; f++) {
        snprintf(label, sizeof label, "stroke %s characters", stroke_names[f]);
        trace_section(label);
        for (c = -1; c <= 129; c++)
            glutStrokeCharacter(stroke_fonts[f], c);
        trace_stop();
        snprintf(label, sizeof label, "stroke %s characters without join dots", stroke_names[f]);
        glutSetOption(GLUT_STROKE_FONT_DRAW_JOIN_DOTS, GL_FALSE);
        trace_section(label);
        for (c = 32; c < 48; c++)
            glutStrokeCharacter(stroke_fonts[f], c);
        trace_stop();
        glutSetOption(GLUT_STROKE_FONT_DRAW_JOIN_DOTS, GL_TRUE);
        snprintf(label, sizeof label, "stroke %s string", stroke_names[f]);
        trace_section(label);
        glutStrokeString(stroke_fonts[f], text);
        trace_stop();
        note_float("height", glutStrokeHeight(stroke_fonts[f]));
        note_int("length", glutStrokeLength(stroke_fonts[f], text));
        note_float("lengthf", glutStrokeLengthf(stroke_fonts[f], text));
        for (c = -1; c <= 129; c++) {
            note_int("width", glutStrokeWidth(stroke_fonts[f], c));
            note_float("widthf", glutStrokeWidthf(stroke_fonts[f], c));
        }
    }
    trace_close();
    exit(0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE);
    glutInitWindowSize(64, 64);
    glutCreateWindow("fonts trace");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
