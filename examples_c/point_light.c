/* point_light.c -- a point light source and its distance terms.
 *
 * Lecture 19, "Distance Terms": the light from a point source falls off with
 * distance; OpenGL multiplies the diffuse and specular terms by
 * 1 / (a + b*d + c*d*d) with GL_CONSTANT_, GL_LINEAR_ and
 * GL_QUADRATIC_ATTENUATION. The same scene -- a floor and a row of spheres
 * lit by one point light (w = 1), marked by a yellow dot -- three times:
 *   left:   a = 1, b = 0, c = 0      (the default: no fall-off)
 *   middle: a = 0.5, b = 0.5, c = 0  (linear: softened)
 *   right:  a = 0.5, b = 0, c = 0.5  (quadratic: the inverse-square law)
 * All three give a factor of 1 at distance 1. The floor is finely divided
 * because lighting is computed at the vertices only.
 *
 *   left / right arrow   move the light along x
 *   up / down arrow      raise / lower the light
 *
 * softgl-demo: --size 900x300
 * softgl-demo moved: --size 900x300 --events "special:RIGHT special:RIGHT special:RIGHT special:UP"
 */

#include <math.h>
#include <GL/glut.h>

#define PI 3.14159265358979

GLfloat light_x = -2.4, light_y = 1.2;
int win_w = 900, win_h = 300;

GLfloat attenuation[3][3] = {
    {1.0, 0.0, 0.0},
    {0.5, 0.5, 0.0},
    {0.5, 0.0, 0.5}
};

/* a latitude/longitude sphere, normals pointing out */
void ball(GLfloat r, int slices, int stacks)
{
    int i, j;
    double t0, t1, p;

    for (i = 0; i < stacks; i++) {
        t0 = PI * (-0.5 + (double) i / stacks);
        t1 = PI * (-0.5 + (double) (i + 1) / stacks);
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            p = 2.0 * PI * j / slices;
            glNormal3f(cos(t0) * cos(p), sin(t0), cos(t0) * sin(p));
            glVertex3f(r * cos(t0) * cos(p), r * sin(t0), r * cos(t0) * sin(p));
            glNormal3f(cos(t1) * cos(p), sin(t1), cos(t1) * sin(p));
            glVertex3f(r * cos(t1) * cos(p), r * sin(t1), r * cos(t1) * sin(p));
        }
        glEnd();
    }
}

/* the floor y = 0 from -4 to 4, in n x n quads */
void floor_grid(int n)
{
    int i, j;
    GLfloat x, z0, z1, step = 8.0 / n;

    glNormal3f(0.0, 1.0, 0.0);
    for (i = 0; i < n; i++) {
        z0 = -4.0 + i * step;
        z1 = z0 + step;
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= n; j++) {
            x = -4.0 + j * step;
            glVertex3f(x, 0.0, z1);
            glVertex3f(x, 0.0, z0);
        }
        glEnd();
    }
}

void scene(int k)
{
    GLfloat pos[4];
    GLfloat floor_diffuse[] = {0.8, 0.8, 0.8, 1.0};
    GLfloat ball_diffuse[] = {0.9, 0.4, 0.2, 1.0};
    GLfloat white[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat none[] = {0.0, 0.0, 0.0, 1.0};
    GLfloat shine[] = {40.0};
    int i;

    pos[0] = light_x;
    pos[1] = light_y;
    pos[2] = 0.0;
    pos[3] = 1.0;

    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.5, 5.0, 9.0, 0.5, 0.0, 0.0, 0.0, 1.0, 0.0);

    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, attenuation[k][0]);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, attenuation[k][1]);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, attenuation[k][2]);

    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, floor_diffuse);
    glMaterialfv(GL_FRONT, GL_AMBIENT, floor_diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, none);
    floor_grid(64);

    glMaterialfv(GL_FRONT, GL_DIFFUSE, ball_diffuse);
    glMaterialfv(GL_FRONT, GL_AMBIENT, ball_diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_SHININESS, shine);
    for (i = 0; i < 4; i++) {
        glPushMatrix();
        glTranslatef(-1.2 + 1.4 * i, 0.4, 0.0);
        ball(0.4, 24, 16);
        glPopMatrix();
    }

    /* where the light is */
    glDisable(GL_LIGHTING);
    glPointSize(6.0);
    glColor3f(1.0, 1.0, 0.0);
    glBegin(GL_POINTS);
    glVertex3f(light_x, light_y, 0.0);
    glEnd();
}

void display(void)
{
    int k, w = win_w / 3;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (k = 0; k < 3; k++) {
        glViewport(k * w, 0, w, win_h);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(45.0, (GLfloat) w / (GLfloat) win_h, 1.0, 50.0);
        scene(k);
    }
    glutSwapBuffers();
}

void special(int key, int x, int y)
{
    if (key == GLUT_KEY_LEFT) light_x -= 0.5;
    if (key == GLUT_KEY_RIGHT) light_x += 0.5;
    if (key == GLUT_KEY_UP) light_y += 0.25;
    if (key == GLUT_KEY_DOWN && light_y > 0.25) light_y -= 0.25;
    glutPostRedisplay();
}

void reshape(int w, int h)
{
    win_w = w;
    win_h = h;
}

int main(int argc, char **argv)
{
    GLfloat white[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat dim[] = {0.1, 0.1, 0.1, 1.0};

    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(900, 300);
    glutCreateWindow("point light: distance terms");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutSpecialFunc(special);

    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT0, GL_AMBIENT, dim);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.05, 0.05, 0.1, 1.0);
    glutMainLoop();
    return 0;
}
