/* GL test: a checker-textured floor to the horizon under a sky quad; FILTER picks NEAREST or LINEAR. */
#include "gltest.h"

#ifndef FILTER
#define FILTER GL_NEAREST
#endif

int main(int argc, char **argv) {
  const char *out = gltest_output(argc, argv);
  gltest t = gltest_open(320, 240, 16);
  /* An 8x8 checker of two colours, 64x64 texels, with a red border line on one edge. */
  static unsigned char texels[64][64][3];
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      int on = ((x / 8) ^ (y / 8)) & 1;
      texels[y][x][0] = on ? 230 : 40;
      texels[y][x][1] = on ? 220 : 60;
      texels[y][x][2] = on ? 200 : 120;
      if (y == 0) texels[y][x][0] = 255, texels[y][x][1] = texels[y][x][2] = 0;
    }
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, FILTER);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, FILTER);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);

  glViewport(0, 0, t.width, t.height);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.8, 0.8, -0.6, 0.6, 1.0, 400.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glRotatef(12.0f, 1.0f, 0.0f, 0.0f);
  glTranslatef(0.0f, -1.5f, 0.0f);

  /* The sky: a smooth gradient quad far away, untextured. */
  glShadeModel(GL_SMOOTH);
  glBegin(GL_QUADS);
  glColor3f(0.9f, 0.6f, 0.4f);
  glVertex3f(-300.0f, -1.0f, -250.0f);
  glVertex3f(300.0f, -1.0f, -250.0f);
  glColor3f(0.2f, 0.3f, 0.8f);
  glVertex3f(300.0f, 200.0f, -250.0f);
  glVertex3f(-300.0f, 200.0f, -250.0f);
  glEnd();
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);

  /* The floor, 400 units deep: texture repeats every 4 units, darker far away; turned 30 degrees. */
  glEnable(GL_TEXTURE_2D);
  glBegin(GL_QUADS);
  glColor3f(1.0f, 1.0f, 1.0f);
  glTexCoord2f(-25.0f, 0.0f);
  glVertex3f(-100.0f, 0.0f, 2.0f);
  glTexCoord2f(25.0f, 0.0f);
  glVertex3f(100.0f, 0.0f, 2.0f);
  glColor3f(0.5f, 0.6f, 0.7f);
  glTexCoord2f(25.0f, 100.0f);
  glVertex3f(100.0f, 0.0f, -398.0f);
  glTexCoord2f(-25.0f, 100.0f);
  glVertex3f(-100.0f, 0.0f, -398.0f);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  gltest_check("perspective_texture");
  glDeleteTextures(1, &tex);
  return gltest_close(&t, out);
}
