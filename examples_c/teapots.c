/* teapots.c -- twenty-four teapots that differ only in their material.
 *
 * Lecture 19, "Shading in OpenGL": the same Utah teapot (glutSolidTeapot)
 * under the same white directional light, seen the same way, six rows of
 * four. Only glMaterialfv changes between them: the ambient, diffuse and
 * specular reflection coefficients and the shininess exponent. In
 * reading order: six gems (emerald ... turquoise), six metals (brass ...
 * silver), six plastics and six rubbers.
 * Metals have a coloured specular highlight, plastics a white one, rubbers
 * hardly any. Each teapot is labelled with glutBitmapString.
 *
 *   r / R   turn the teapots by 15 degrees
 *   l       light from the other side
 *
 * softgl-demo: --size 480x720
 * softgl-demo turned: --size 480x720 --events "key:r key:r key:r key:l"
 */

#include <stdlib.h>
#include <GL/glut.h>

#define COLS 4
#define ROWS 6

struct material {
    char *name;
    GLfloat ambient[4], diffuse[4], specular[4];
    GLfloat shininess; /* as a fraction of 128 */
};

/* The usual table of measured-looking materials (values as published for
 * OpenGL course work). */
struct material materials[COLS * ROWS] = {
    {"emerald", {0.0215, 0.1745, 0.0215, 1}, {0.07568, 0.61424, 0.07568, 1}, {0.633, 0.727811, 0.633, 1}, 0.6},
    {"jade", {0.135, 0.2225, 0.1575, 1}, {0.54, 0.89, 0.63, 1}, {0.316228, 0.316228, 0.316228, 1}, 0.1},
    {"obsidian", {0.05375, 0.05, 0.06625, 1}, {0.18275, 0.17, 0.22525, 1}, {0.332741, 0.328634, 0.346435, 1}, 0.3},
    {"pearl", {0.25, 0.20725, 0.20725, 1}, {1.0, 0.829, 0.829, 1}, {0.296648, 0.296648, 0.296648, 1}, 0.088},
    {"ruby", {0.1745, 0.01175, 0.01175, 1}, {0.61424, 0.04136, 0.04136, 1}, {0.727811, 0.626959, 0.626959, 1}, 0.6},
    {"turquoise", {0.1, 0.18725, 0.1745, 1}, {0.396, 0.74151, 0.69102, 1}, {0.297254, 0.30829, 0.306678, 1}, 0.1},
    {"brass", {0.329412, 0.223529, 0.027451, 1}, {0.780392, 0.568627, 0.113725, 1},
     {0.992157, 0.941176, 0.807843, 1}, 0.21794872},
    {"bronze", {0.2125, 0.1275, 0.054, 1}, {0.714, 0.4284, 0.18144, 1}, {0.393548, 0.271906, 0.166721, 1}, 0.2},
    {"chrome", {0.25, 0.25, 0.25, 1}, {0.4, 0.4, 0.4, 1}, {0.774597, 0.774597, 0.774597, 1}, 0.6},
    {"copper", {0.19125, 0.0735, 0.0225, 1}, {0.7038, 0.27048, 0.0828, 1}, {0.256777, 0.137622, 0.086014, 1}, 0.1},
    {"gold", {0.24725, 0.1995, 0.0745, 1}, {0.75164, 0.60648, 0.22648, 1}, {0.628281, 0.555802, 0.366065, 1}, 0.4},
    {"silver", {0.19225, 0.19225, 0.19225, 1}, {0.50754, 0.50754, 0.50754, 1}, {0.508273, 0.508273, 0.508273, 1}, 0.4},
    {"black plastic", {0.0, 0.0, 0.0, 1}, {0.01, 0.01, 0.01, 1}, {0.5, 0.5, 0.5, 1}, 0.25},
    {"cyan plastic", {0.0, 0.1, 0.06, 1}, {0.0, 0.50980392, 0.50980392, 1}, {0.50196078, 0.50196078, 0.50196078, 1},
     0.25},
    {"green plastic", {0.0, 0.0, 0.0, 1}, {0.1, 0.35, 0.1, 1}, {0.45, 0.55, 0.45, 1}, 0.25},
    {"red plastic", {0.0, 0.0, 0.0, 1}, {0.5, 0.0, 0.0, 1}, {0.7, 0.6, 0.6, 1}, 0.25},
    {"white plastic", {0.0, 0.0, 0.0, 1}, {0.55, 0.55, 0.55, 1}, {0.7, 0.7, 0.7, 1}, 0.25},
    {"yellow plastic", {0.0, 0.0, 0.0, 1}, {0.5, 0.5, 0.0, 1}, {0.6, 0.6, 0.5, 1}, 0.25},
    {"black rubber", {0.02, 0.02, 0.02, 1}, {0.01, 0.01, 0.01, 1}, {0.4, 0.4, 0.4, 1}, 0.078125},
    {"cyan rubber", {0.0, 0.05, 0.05, 1}, {0.4, 0.5, 0.5, 1}, {0.04, 0.7, 0.7, 1}, 0.078125},
    {"green rubber", {0.0, 0.05, 0.0, 1}, {0.4, 0.5, 0.4, 1}, {0.04, 0.7, 0.04, 1}, 0.078125},
    {"red rubber", {0.05, 0.0, 0.0, 1}, {0.5, 0.4, 0.4, 1}, {0.7, 0.04, 0.04, 1}, 0.078125},
    {"white rubber", {0.05, 0.05, 0.05, 1}, {0.5, 0.5, 0.5, 1}, {0.7, 0.7, 0.7, 1}, 0.078125},
    {"yellow rubber", {0.05, 0.05, 0.0, 1}, {0.5, 0.5, 0.4, 1}, {0.7, 0.7, 0.04, 1}, 0.078125},
};

GLfloat light_position[4] = {1.0, 3.0, 3.0, 0.0};
GLfloat turn = 0.0;
int win_w = 480, win_h = 720;

void init(void)
{
    GLfloat white[4] = {1.0, 1.0, 1.0, 1.0};
    GLfloat scene_ambient[4] = {0.2, 0.2, 0.2, 1.0};

    glClearColor(0.1, 0.1, 0.12, 1.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_AMBIENT, white);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, scene_ambient);
    /* the teapot is scaled below: keep its normals unit length */
    glEnable(GL_NORMALIZE);
}

/* one teapot at the centre of cell (col, row) of a COLS x ROWS grid of
   unit cells; row 0 at the top */
void teapot(int col, int row, struct material *m)
{
    glPushMatrix();
    glTranslatef(col + 0.5, ROWS - row - 0.45, 0.0);
    glRotatef(turn, 0.0, 1.0, 0.0);
    glMaterialfv(GL_FRONT, GL_AMBIENT, m->ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, m->diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, m->specular);
    glMaterialf(GL_FRONT, GL_SHININESS, m->shininess * 128.0);
    glutSolidTeapot(0.3);
    glPopMatrix();
}

void label(int col, int row, char *text)
{
    int w = glutBitmapLength(GLUT_BITMAP_HELVETICA_10, (unsigned char *)text);
    /* one pixel in grid units (the direction that fits decides) */
    GLfloat pixel = (GLfloat)COLS / win_w > (GLfloat)ROWS / win_h ? (GLfloat)COLS / win_w : (GLfloat)ROWS / win_h;

    glRasterPos2f(col + 0.5 - 0.5 * w * pixel, ROWS - row - 0.93);
    glutBitmapString(GLUT_BITMAP_HELVETICA_10, (unsigned char *)text);
}

void display(void)
{
    int i;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    for (i = 0; i < COLS * ROWS; i++)
        teapot(i % COLS, i / COLS, &materials[i]);

    glDisable(GL_LIGHTING);
    glColor3f(0.85, 0.85, 0.85);
    for (i = 0; i < COLS * ROWS; i++)
        label(i % COLS, i / COLS, materials[i].name);
    glEnable(GL_LIGHTING);

    glutSwapBuffers();
}

void reshape(int w, int h)
{
    win_w = w;
    win_h = h;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    /* the grid fills the window, centred; keep the teapots round */
    if ((GLfloat)w / h < (GLfloat)COLS / ROWS) {
        GLfloat extra = COLS * (GLfloat)h / w - ROWS;
        glOrtho(0.0, COLS, -extra / 2, ROWS + extra / 2, -10.0, 10.0);
    } else {
        GLfloat extra = ROWS * (GLfloat)w / h - COLS;
        glOrtho(-extra / 2, COLS + extra / 2, 0.0, ROWS, -10.0, 10.0);
    }
    glMatrixMode(GL_MODELVIEW);
}

void keyboard(unsigned char key, int x, int y)
{
    switch (key) {
    case 'r':
        turn += 15.0;
        break;
    case 'R':
        turn -= 15.0;
        break;
    case 'l':
        light_position[0] = -light_position[0];
        break;
    case 27:
        exit(0);
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(win_w, win_h);
    glutCreateWindow("teapots");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
