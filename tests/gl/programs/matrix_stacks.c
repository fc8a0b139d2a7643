/* GL test: a jointed arm drawn through the modelview stack, on tiles textured through the texture matrix. */
#include "gltest.h"

static void box(float r, float g, float b) { /* a unit cube's three visible-ish faces and the rest */
  static const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  static const int f[6][4] = {{4, 5, 6, 7}, {1, 0, 3, 2}, {5, 1, 2, 6}, {0, 4, 7, 3}, {7, 6, 2, 3}, {0, 1, 5, 4}};
  static const float shade[6] = {1.0f, 0.45f, 0.8f, 0.6f, 0.9f, 0.5f};
  glBegin(GL_QUADS);
  for (int i = 0; i < 6; ++i) {
    glColor3f(r * shade[i], g * shade[i], b * shade[i]);
    for (int k = 0; k < 4; ++k) glVertex3fv(v[f[i][k]]);
  }
  glEnd();
}

static void segment(float length, float r, float g, float b) { /* along +x from the joint */
  glPushMatrix();
  glTranslatef(length * 0.5f, 0.0f, 0.0f);
  glScalef(length * 0.5f, 0.15f, 0.15f);
  box(r, g, b);
  glPopMatrix();
}

int main(int argc, char **argv) {
  const char *out = gltest_output(argc, argv);
  gltest t = gltest_open(256, 256, 16);
  static unsigned char stripes[32][32][3];
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      int on = ((x + y) / 4) & 1;
      stripes[y][x][0] = on ? 250 : 30, stripes[y][x][1] = on ? 200 : 90, stripes[y][x][2] = on ? 60 : 160;
    }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, stripes);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

  glViewport(0, 0, t.width, t.height);
  glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, -0.3f, -5.0f);
  glRotatef(25.0f, 1.0f, 0.0f, 0.0f);

  /* Four floor tiles, each with its own texture matrix (pushed and popped on that stack). */
  glEnable(GL_TEXTURE_2D);
  for (int i = 0; i < 4; ++i) {
    glMatrixMode(GL_TEXTURE);
    glPushMatrix();
    glTranslatef(0.5f, 0.5f, 0.0f);
    glRotatef(30.0f * i, 0.0f, 0.0f, 1.0f);
    glScalef(1.0f + i, 1.0f + 0.5f * i, 1.0f);
    glTranslatef(-0.5f, -0.5f, 0.0f);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glTranslatef((i & 1) ? 1.05f : -1.05f, -1.0f, (i & 2) ? 1.05f : -1.05f);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 1.0f, 1.0f);
    glTexCoord2f(0, 0), glVertex3f(-1.0f, 0.0f, 1.0f);
    glTexCoord2f(1, 0), glVertex3f(1.0f, 0.0f, 1.0f);
    glTexCoord2f(1, 1), glVertex3f(1.0f, 0.0f, -1.0f);
    glTexCoord2f(0, 1), glVertex3f(-1.0f, 0.0f, -1.0f);
    glEnd();
    glPopMatrix();
    glMatrixMode(GL_TEXTURE);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
  }
  glDisable(GL_TEXTURE_2D);

  /* The arm: base, upper arm, forearm and two fingers, each relative to its parent. */
  glPushMatrix();
  glTranslatef(-0.6f, -0.8f, 0.0f);
  glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
  glPushMatrix();
  glScalef(0.4f, 0.2f, 0.4f);
  box(0.5f, 0.5f, 0.5f);
  glPopMatrix();
  glRotatef(60.0f, 0.0f, 0.0f, 1.0f);
  segment(1.4f, 0.9f, 0.3f, 0.2f);
  glTranslatef(1.4f, 0.0f, 0.0f);
  glRotatef(-75.0f, 0.0f, 0.0f, 1.0f);
  segment(1.1f, 0.2f, 0.7f, 0.9f);
  glTranslatef(1.1f, 0.0f, 0.0f);
  for (int k = -1; k <= 1; k += 2) {
    glPushMatrix();
    glRotatef(25.0f * k, 0.0f, 0.0f, 1.0f);
    glTranslatef(0.0f, 0.0f, 0.08f * k);
    glScalef(0.5f, 0.4f, 0.4f);
    segment(0.8f, 0.9f, 0.9f, 0.3f);
    glPopMatrix();
  }
  glPopMatrix();
  gltest_check("matrix_stacks");
  GLint depth;
  glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
  if (depth != 1) fprintf(stderr, "matrix_stacks: modelview stack depth %d, not 1\n", depth);
  return gltest_close(&t, out);
}
