/* GL test: a scalar field on a surface coloured through a 1D texture colour map (glTexImage1D),
 * as visualisation programs draw it, with a banded legend bar beside it. */
#include "gltest.h"
#include <math.h>

static float field(float x, float y) { return 0.5f + 0.5f * sinf(2.2f * x) * cosf(1.7f * y) * expf(-0.1f * (x * x + y * y)); }

int main(int argc, char **argv) {
  const char *out = gltest_output(argc, argv);
  gltest t = gltest_open(320, 240, 16);
  /* A 64-entry "jet"-like colour map, with ten visible bands (every sixth entry darker). */
  static unsigned char map[64][3];
  for (int i = 0; i < 64; ++i) {
    float v = (float)i / 63.0f, d = (i % 6 == 5) ? 0.6f : 1.0f;
    float r = fminf(fmaxf(1.5f - fabsf(4.0f * v - 3.0f), 0.0f), 1.0f);
    float g = fminf(fmaxf(1.5f - fabsf(4.0f * v - 2.0f), 0.0f), 1.0f);
    float b = fminf(fmaxf(1.5f - fabsf(4.0f * v - 1.0f), 0.0f), 1.0f);
    map[i][0] = (unsigned char)(255 * r * d), map[i][1] = (unsigned char)(255 * g * d), map[i][2] = (unsigned char)(255 * b * d);
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, map);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

  glViewport(0, 0, t.width, t.height);
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.8, 0.8, -0.6, 0.6, 2.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(-0.4f, -0.3f, -7.5f);
  glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(25.0f, 0.0f, 0.0f, 1.0f);

  /* The surface z = field(x, y), 30x30 cells, grey-shaded by a fake light so MODULATE shows. */
  glEnable(GL_TEXTURE_1D);
  enum { N = 30 };
  for (int i = 0; i < N; ++i) {
    glBegin(GL_TRIANGLE_STRIP);
    for (int j = 0; j <= N; ++j)
      for (int k = 1; k >= 0; --k) {
        float x = -3.0f + 6.0f * (float)j / N, y = -3.0f + 6.0f * (float)(i + k) / N, s = field(x, y);
        float shade = 0.75f + 0.25f * (field(x + 0.1f, y) - s) * 10.0f;
        glColor3f(shade, shade, shade);
        glTexCoord1f(s);
        glVertex3f(x, y, 1.2f * s);
      }
    glEnd();
  }

  /* The legend: a bar in window-aligned coordinates, s from 0 to 1 bottom to top. */
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 320.0, 0.0, 240.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glColor3f(1.0f, 1.0f, 1.0f);
  glBegin(GL_QUADS);
  glTexCoord1f(0.0f), glVertex2f(290.0f, 30.0f);
  glTexCoord1f(0.0f), glVertex2f(305.0f, 30.0f);
  glTexCoord1f(1.0f), glVertex2f(305.0f, 210.0f);
  glTexCoord1f(1.0f), glVertex2f(290.0f, 210.0f);
  glEnd();
  glDisable(GL_TEXTURE_1D);
  gltest_check("colormap_1d");
  return gltest_close(&t, out);
}
