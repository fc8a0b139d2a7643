/* GL test: strips, fans, quads, quad strips and polygons in six panels; SHADE is GL_FLAT or GL_SMOOTH. */
#include "gltest.h"
#include <math.h>

#ifndef SHADE
#define SHADE GL_SMOOTH
#endif

/* A distinct colour for every vertex, so that flat shading shows which vertex provokes. */
static void colour(int i) {
  static const float c[8][3] = {{0.9f, 0.1f, 0.1f}, {0.1f, 0.8f, 0.2f}, {0.2f, 0.3f, 0.95f}, {0.95f, 0.85f, 0.1f},
                                {0.8f, 0.2f, 0.8f}, {0.1f, 0.85f, 0.85f}, {0.95f, 0.55f, 0.1f}, {0.6f, 0.6f, 0.6f}};
  glColor3fv(c[i % 8]);
}

static void panel(int column, int row, float angle) {
  glLoadIdentity();
  glTranslatef(-1.35f + 1.35f * column, 0.72f - 1.44f * row, -5.0f);
  glScalef(0.8f, 0.8f, 0.8f);
  glRotatef(angle, 0.0f, 0.0f, 1.0f);
  glRotatef(25.0f, 1.0f, 0.3f, 0.0f);
}

int main(int argc, char **argv) {
  const char *out = gltest_output(argc, argv);
  gltest t = gltest_open(320, 240, 16);
  glViewport(0, 0, t.width, t.height);
  glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(SHADE);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.45, 0.45, 1.5, 20.0);
  glMatrixMode(GL_MODELVIEW);

  panel(0, 0, 5.0f); /* a triangle strip: a wavy ribbon */
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i < 10; ++i) {
    float x = -0.9f + 0.2f * i;
    colour(i);
    glVertex3f(x, (i & 1) ? -0.35f : 0.35f + 0.15f * sinf(x * 3.0f), 0.1f * (float)(i & 1));
  }
  glEnd();

  panel(1, 0, -8.0f); /* a fan: an irregular octagon around its centre */
  glBegin(GL_TRIANGLE_FAN);
  colour(7);
  glVertex3f(0.0f, 0.0f, 0.2f);
  for (int i = 0; i <= 8; ++i) {
    float a = 6.2831853f * (float)i / 8.0f, r = (i & 1) ? 0.55f : 0.75f;
    colour(i);
    glVertex3f(r * cosf(a), r * sinf(a), 0.0f);
  }
  glEnd();

  panel(2, 0, 12.0f); /* separate quads: two non-planar-looking tiles */
  glBegin(GL_QUADS);
  for (int q = 0; q < 2; ++q) {
    float x = -0.85f + 0.9f * q;
    colour(4 * q + 0), glVertex3f(x, -0.5f, 0.0f);
    colour(4 * q + 1), glVertex3f(x + 0.75f, -0.45f, 0.0f);
    colour(4 * q + 2), glVertex3f(x + 0.7f, 0.55f, 0.0f);
    colour(4 * q + 3), glVertex3f(x + 0.05f, 0.4f, 0.0f);
  }
  glEnd();

  panel(0, 1, -4.0f); /* a quad strip: a curved band */
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i < 7; ++i) {
    float a = 3.1415926f * (0.15f + 0.7f * (float)i / 6.0f);
    colour(2 * i);
    glVertex3f(0.8f * cosf(a), 0.8f * sinf(a) - 0.4f, 0.0f);
    colour(2 * i + 1);
    glVertex3f(0.4f * cosf(a), 0.4f * sinf(a) - 0.4f, 0.0f);
  }
  glEnd();

  panel(1, 1, 20.0f); /* a convex polygon of seven vertices */
  glBegin(GL_POLYGON);
  for (int i = 0; i < 7; ++i) {
    float a = 6.2831853f * (float)i / 7.0f;
    colour(i);
    glVertex3f(0.7f * cosf(a), 0.6f * sinf(a), 0.0f);
  }
  glEnd();

  panel(2, 1, -15.0f); /* triangles and a strip sharing edges: watertight seams */
  glBegin(GL_TRIANGLES);
  colour(0), glVertex3f(-0.8f, -0.5f, 0.0f);
  colour(1), glVertex3f(0.0f, -0.5f, 0.0f);
  colour(2), glVertex3f(-0.4f, 0.5f, 0.0f);
  colour(3), glVertex3f(0.0f, -0.5f, 0.0f);
  colour(4), glVertex3f(0.4f, 0.5f, 0.0f);
  colour(5), glVertex3f(-0.4f, 0.5f, 0.0f);
  glEnd();
  glBegin(GL_TRIANGLE_STRIP);
  colour(6), glVertex3f(0.0f, -0.5f, 0.0f);
  colour(7), glVertex3f(0.8f, -0.5f, 0.0f);
  colour(0), glVertex3f(0.4f, 0.5f, 0.0f);
  colour(1), glVertex3f(0.9f, 0.3f, 0.0f);
  glEnd();
  gltest_check("primitives");
  return gltest_close(&t, out);
}
