/* Depth textures and shadow comparison (ARB_shadow, GL 1.4): a diamond
 * drawn at depth 0.3 into a 32×32 corner of a cleared (1.0) depth buffer
 * is copied with glCopyTexImage2D(GL_DEPTH_COMPONENT) and compared with
 * r = 0.6 across magnified panels: GL_LEQUAL under GL_NEAREST and under
 * GL_LINEAR (the share of passing texels), GL_GEQUAL with
 * GL_DEPTH_TEXTURE_MODE GL_INTENSITY under GL_LINEAR, and no comparison
 * (the depth values as luminance). GL_MODULATE over a pale colour. */
#include "../common.h"

#ifndef GL_TEXTURE_COMPARE_MODE
#define GL_TEXTURE_COMPARE_MODE 0x884C
#define GL_TEXTURE_COMPARE_FUNC 0x884D
#define GL_COMPARE_R_TO_TEXTURE 0x884E
#define GL_DEPTH_TEXTURE_MODE 0x884B
#endif

static void panel_quad(float x, float y, float r)
{
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, r);
    glVertex2f(x, y);
    glTexCoord3f(1, 0, r);
    glVertex2f(x + 64, y);
    glTexCoord3f(1, 1, r);
    glVertex2f(x + 64, y + 64);
    glTexCoord3f(0, 1, r);
    glVertex2f(x, y + 64);
    glEnd();
}

int main(int argc, char **argv)
{
    GLuint tex;
    begin_test(argc, argv, 140, 140);
    /* The light's view: a diamond at depth 0.3. */
    glViewport(0, 0, 32, 32);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 1, 0, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glBegin(GL_QUADS);
    glVertex3f(0.5f, 0.1f, 0.4f);
    glVertex3f(0.9f, 0.5f, 0.4f);
    glVertex3f(0.5f, 0.9f, 0.4f);
    glVertex3f(0.1f, 0.5f, 0.4f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 32, 32, 0);

    /* The panels. */
    glViewport(0, 0, 140, 140);
    glClearColor(0.2f, 0.1f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 140, 0, 140, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glColor3f(1.0f, 0.9f, 0.7f);
    glEnable(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    panel_quad(4, 4, 0.6f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    panel_quad(72, 4, 0.6f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
    panel_quad(4, 72, 0.6f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    panel_quad(72, 72, 0.6f);
    return end_test();
}
