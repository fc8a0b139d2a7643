/* GL test: a forest of trees compiled once into display lists (nested, with state), drawn by
 * glCallList and glCallLists with a list base and ubyte offsets. */
#include "gltest.h"
#include <math.h>

int main(int argc, char **argv) {
  const char *out = gltest_output(argc, argv);
  gltest t = gltest_open(320, 240, 16);
  glViewport(0, 0, t.width, t.height);
  glClearColor(0.55f, 0.7f, 0.9f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.8, 0.8, -0.6, 0.6, 1.5, 40.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, -1.2f, -6.0f);
  glRotatef(18.0f, 1.0f, 0.0f, 0.0f);

  GLuint base = glGenLists(4); /* trunk, crown, tree (calls both), ground */
  glNewList(base + 0, GL_COMPILE);
  glShadeModel(GL_FLAT);
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= 6; ++i) {
    float a = 6.2831853f * (float)i / 6;
    glColor3f(0.35f + 0.1f * (i & 1), 0.2f, 0.1f);
    glVertex3f(0.08f * cosf(a), 0.0f, 0.08f * sinf(a));
    glVertex3f(0.08f * cosf(a), 0.5f, 0.08f * sinf(a));
  }
  glEnd();
  glEndList();
  glNewList(base + 1, GL_COMPILE);
  glShadeModel(GL_SMOOTH);
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(0.5f, 0.9f, 0.4f), glVertex3f(0.0f, 1.5f, 0.0f);
  for (int i = 0; i <= 8; ++i) {
    float a = 6.2831853f * (float)i / 8;
    glColor3f(0.05f, 0.3f + 0.05f * (i % 3), 0.1f), glVertex3f(0.4f * cosf(a), 0.4f, 0.4f * sinf(a));
  }
  glEnd();
  glEndList();
  glNewList(base + 2, GL_COMPILE);
  glCallList(base + 0);
  glCallList(base + 1);
  glEndList();
  glNewList(base + 3, GL_COMPILE_AND_EXECUTE); /* drawn now and again later */
  glShadeModel(GL_SMOOTH);
  glBegin(GL_QUADS);
  glColor3f(0.3f, 0.5f, 0.2f), glVertex3f(-6.0f, 0.0f, 3.0f);
  glColor3f(0.3f, 0.5f, 0.2f), glVertex3f(6.0f, 0.0f, 3.0f);
  glColor3f(0.5f, 0.6f, 0.3f), glVertex3f(6.0f, 0.0f, -12.0f);
  glColor3f(0.5f, 0.6f, 0.3f), glVertex3f(-6.0f, 0.0f, -12.0f);
  glEnd();
  glEndList();

  /* A grid of trees through glCallList, each with its own transform. */
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 6; ++j) {
      glPushMatrix();
      glTranslatef(-2.5f + 1.0f * j + 0.3f * (float)(i & 1), 0.0f, 1.0f - 2.0f * i);
      glScalef(1.0f, 0.8f + 0.1f * (float)((i * 7 + j * 3) % 4), 1.0f);
      glCallList(base + 2);
      glPopMatrix();
    }
  /* Trunks only, then crowns only, through glCallLists with a list base and byte offsets:
   * a row of felled trees (trunks) and bushes (crowns, squashed). */
  glListBase(base);
  static const GLubyte trunks[4] = {0, 0, 0, 0}, crowns[3] = {1, 1, 1};
  glPushMatrix();
  glTranslatef(-2.0f, 0.0f, 2.0f);
  for (int k = 0; k < 4; ++k) {
    glPushMatrix();
    glTranslatef(1.2f * k, 0.08f, 0.0f);
    glRotatef(90.0f, 0.0f, 0.0f, 1.0f);
    glCallLists(1, GL_UNSIGNED_BYTE, &trunks[k]);
    glPopMatrix();
  }
  glTranslatef(0.6f, -0.3f, 0.4f);
  glScalef(1.0f, 0.5f, 1.0f);
  for (int k = 0; k < 3; ++k) {
    glCallLists(1, GL_UNSIGNED_BYTE, &crowns[k]);
    glTranslatef(1.2f, 0.0f, 0.0f);
  }
  glPopMatrix();
  glListBase(0);
  if (!glIsList(base + 3)) fprintf(stderr, "display_lists: list %u missing\n", base + 3);
  glDeleteLists(base, 4);
  gltest_check("display_lists");
  return gltest_close(&t, out);
}
