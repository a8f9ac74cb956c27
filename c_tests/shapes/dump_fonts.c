/* Prints the glyphs of freeglut's bitmap and stroke fonts, read from the
 * installed libglut, in the text format of softgl's font data files
 * (src/glut/font_data/). tests/shapes.rs compares its output with those
 * files, so the fonts are checked to be freeglut's own, glyph for glyph.
 *
 *   cc dump_fonts.c -lglut && ./a.out bitmap > bitmap_fonts.txt
 *                               ./a.out stroke > stroke_fonts.txt
 *
 * Format, one line each:
 *   bitmap NAME QUANTITY HEIGHT XORIG YORIG
 *   c CODE WIDTH HEX          (HEIGHT rows of ceil(WIDTH/8) bytes, bottom row first)
 *   stroke NAME QUANTITY HEIGHT
 *   c CODE RIGHT STRIPS X,Y X,Y ... | X,Y ...   ("c CODE none" for a missing glyph)
 * The structures are freeglut's (fg_internal.h); these symbols are exported
 * by libglut.so.3.
 */
#include <stdio.h>
#include <string.h>
#include <GL/gl.h>

typedef struct {
    char *Name;
    int Quantity;
    int Height;
    const GLubyte **Characters;
    float xorig, yorig;
} SFG_Font;

typedef struct {
    GLfloat X, Y;
} SFG_StrokeVertex;

typedef struct {
    int Number;
    const SFG_StrokeVertex *Vertices;
} SFG_StrokeStrip;

typedef struct {
    GLfloat Right;
    int Number;
    const SFG_StrokeStrip *Strips;
} SFG_StrokeChar;

typedef struct {
    char *Name;
    int Quantity;
    GLfloat Height;
    const SFG_StrokeChar **Characters;
} SFG_StrokeFont;

extern SFG_Font fgFontFixed8x13, fgFontFixed9x15, fgFontHelvetica10, fgFontHelvetica12, fgFontHelvetica18,
    fgFontTimesRoman10, fgFontTimesRoman24;
extern SFG_StrokeFont fgStrokeRoman, fgStrokeMonoRoman;

static void bitmap_font(const char *name, const SFG_Font *f)
{
    int c, i;
    printf("bitmap %s %d %d %.9g %.9g\n", name, f->Quantity, f->Height, f->xorig, f->yorig);
    for (c = 0; c < f->Quantity; c++) {
        const GLubyte *g = f->Characters[c];
        if (!g) {
            printf("c %d none\n", c);
            continue;
        }
        printf("c %d %d ", c, g[0]);
        for (i = 0; i < f->Height * ((g[0] + 7) / 8); i++)
            printf("%02x", g[1 + i]);
        printf("\n");
    }
}

static void stroke_font(const char *name, const SFG_StrokeFont *f)
{
    int c, s, v;
    printf("stroke %s %d %.9g\n", name, f->Quantity, f->Height);
    for (c = 0; c < f->Quantity; c++) {
        const SFG_StrokeChar *g = f->Characters[c];
        if (!g) {
            printf("c %d none\n", c);
            continue;
        }
        printf("c %d %.9g %d", c, g->Right, g->Number);
        for (s = 0; s < g->Number; s++) {
            if (s > 0)
                printf(" |");
            for (v = 0; v < g->Strips[s].Number; v++)
                printf(" %.9g,%.9g", g->Strips[s].Vertices[v].X, g->Strips[s].Vertices[v].Y);
        }
        printf("\n");
    }
}

int main(int argc, char **argv)
{
    const char *what = argc > 1 ? argv[1] : "bitmap";
    if (strcmp(what, "bitmap") == 0) {
        bitmap_font("8_BY_13", &fgFontFixed8x13);
        bitmap_font("9_BY_15", &fgFontFixed9x15);
        bitmap_font("TIMES_ROMAN_10", &fgFontTimesRoman10);
        bitmap_font("TIMES_ROMAN_24", &fgFontTimesRoman24);
        bitmap_font("HELVETICA_10", &fgFontHelvetica10);
        bitmap_font("HELVETICA_12", &fgFontHelvetica12);
        bitmap_font("HELVETICA_18", &fgFontHelvetica18);
    } else {
        stroke_font("ROMAN", &fgStrokeRoman);
        stroke_font("MONO_ROMAN", &fgStrokeMonoRoman);
    }
    return 0;
}
