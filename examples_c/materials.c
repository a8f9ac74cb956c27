/* materials.c -- sixteen tori that differ only in their material.
 *
 * Lecture 19, "Example" of the modified Phong (Blinn) model: the objects
 * are the same shape, under the same light and seen the same way; only
 * the material's ambient, diffuse and specular colours and its shininess
 * (the exponent beta in (n . h)^beta) change:
 *   top row:     red plastic, shininess 5, 20, 60, 128
 *   second row:  green, specular 0, 0.25, 0.5, 1 (shininess 40)
 *   third row:   blue, ambient 0, 0.3, 0.6, 1 (under a strong ambient)
 *   bottom row:  brass, chrome, copper, black rubber
 * The torus is tessellated by the program; one directional light.
 *
 *   arrow keys   turn the tori
 *
 * softgl-demo: --size 600x600
 * softgl-demo turned: --size 600x600 --events "special:RIGHT special:RIGHT special:RIGHT special:UP"
 */

#include <math.h>
#include <GL/glut.h>

#define PI 3.14159265358979

GLfloat rot_x = 55.0, rot_y = -20.0;

struct material {
    GLfloat ambient[4], diffuse[4], specular[4], shininess;
};

struct material materials[16] = {
    /* shininess */
    {{0.2, 0.0, 0.0, 1}, {0.7, 0.1, 0.1, 1}, {0.8, 0.8, 0.8, 1}, 5.0},
    {{0.2, 0.0, 0.0, 1}, {0.7, 0.1, 0.1, 1}, {0.8, 0.8, 0.8, 1}, 20.0},
    {{0.2, 0.0, 0.0, 1}, {0.7, 0.1, 0.1, 1}, {0.8, 0.8, 0.8, 1}, 60.0},
    {{0.2, 0.0, 0.0, 1}, {0.7, 0.1, 0.1, 1}, {0.8, 0.8, 0.8, 1}, 128.0},
    /* specular */
    {{0.0, 0.15, 0.0, 1}, {0.1, 0.6, 0.2, 1}, {0.0, 0.0, 0.0, 1}, 40.0},
    {{0.0, 0.15, 0.0, 1}, {0.1, 0.6, 0.2, 1}, {0.25, 0.25, 0.25, 1}, 40.0},
    {{0.0, 0.15, 0.0, 1}, {0.1, 0.6, 0.2, 1}, {0.5, 0.5, 0.5, 1}, 40.0},
    {{0.0, 0.15, 0.0, 1}, {0.1, 0.6, 0.2, 1}, {1.0, 1.0, 1.0, 1}, 40.0},
    /* ambient */
    {{0.0, 0.0, 0.0, 1}, {0.2, 0.3, 0.7, 1}, {0.5, 0.5, 0.5, 1}, 30.0},
    {{0.0, 0.0, 0.3, 1}, {0.2, 0.3, 0.7, 1}, {0.5, 0.5, 0.5, 1}, 30.0},
    {{0.0, 0.0, 0.6, 1}, {0.2, 0.3, 0.7, 1}, {0.5, 0.5, 0.5, 1}, 30.0},
    {{0.0, 0.0, 1.0, 1}, {0.2, 0.3, 0.7, 1}, {0.5, 0.5, 0.5, 1}, 30.0},
    /* brass, chrome, copper, black rubber */
    {{0.33, 0.22, 0.03, 1}, {0.78, 0.57, 0.11, 1}, {0.99, 0.94, 0.81, 1}, 28.0},
    {{0.25, 0.25, 0.25, 1}, {0.4, 0.4, 0.4, 1}, {0.77, 0.77, 0.77, 1}, 77.0},
    {{0.19, 0.07, 0.02, 1}, {0.7, 0.27, 0.08, 1}, {0.26, 0.14, 0.09, 1}, 13.0},
    {{0.02, 0.02, 0.02, 1}, {0.01, 0.01, 0.01, 1}, {0.4, 0.4, 0.4, 1}, 10.0}
};

/* torus around the z axis: ring radius R, tube radius r */
void torus(GLfloat R, GLfloat r, int rings, int sides)
{
    int i, j, k;
    double u, v;

    for (i = 0; i < rings; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= sides; j++) {
            v = 2.0 * PI * j / sides;
            for (k = 1; k >= 0; k--) {
                u = 2.0 * PI * (i + k) / rings;
                glNormal3f(cos(v) * cos(u), cos(v) * sin(u), sin(v));
                glVertex3f((R + r * cos(v)) * cos(u), (R + r * cos(v)) * sin(u),
                           r * sin(v));
            }
        }
        glEnd();
    }
}

void display(void)
{
    int row, col;
    struct material *m;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (row = 0; row < 4; row++)
        for (col = 0; col < 4; col++) {
            m = &materials[row * 4 + col];
            glMaterialfv(GL_FRONT, GL_AMBIENT, m->ambient);
            glMaterialfv(GL_FRONT, GL_DIFFUSE, m->diffuse);
            glMaterialfv(GL_FRONT, GL_SPECULAR, m->specular);
            glMaterialf(GL_FRONT, GL_SHININESS, m->shininess);
            glPushMatrix();
            glTranslatef(-3.0 + 2.0 * col, 3.0 - 2.0 * row, 0.0);
            glRotatef(rot_y, 0.0, 1.0, 0.0);
            glRotatef(rot_x, 1.0, 0.0, 0.0);
            torus(0.6, 0.28, 48, 24);
            glPopMatrix();
        }
    glutSwapBuffers();
}

void special(int key, int x, int y)
{
    if (key == GLUT_KEY_LEFT) rot_y -= 10.0;
    if (key == GLUT_KEY_RIGHT) rot_y += 10.0;
    if (key == GLUT_KEY_UP) rot_x -= 10.0;
    if (key == GLUT_KEY_DOWN) rot_x += 10.0;
    glutPostRedisplay();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-4.0, 4.0, -4.0 * (GLfloat) h / (GLfloat) w,
                4.0 * (GLfloat) h / (GLfloat) w, -10.0, 10.0);
    else
        glOrtho(-4.0 * (GLfloat) w / (GLfloat) h,
                4.0 * (GLfloat) w / (GLfloat) h, -4.0, 4.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void init(void)
{
    GLfloat light_dir[] = {-1.0, 1.0, 1.0, 0.0};
    GLfloat white[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat grey[] = {0.4, 0.4, 0.4, 1.0};
    GLfloat scene_ambient[] = {0.3, 0.3, 0.3, 1.0};

    /* the modelview is the identity here, so this direction is in eye space */
    glLightfv(GL_LIGHT0, GL_POSITION, light_dir);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT0, GL_AMBIENT, grey);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, scene_ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.5, 0.5, 0.5, 1.0);
}

void main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(600, 600);
    glutCreateWindow("materials");
    init();
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutSpecialFunc(special);
    glutMainLoop();
}
