/* GL test: 40 distinct 256x256 RGB textures (7.5 MB as RGB8, 5 MB as RGB555) on a wall of tiles,
 * drawn in two passes in different orders, so that a texture cache must evict and reload. */
#include "gltest.h"
#include <math.h>

enum { COUNT = 40, SIZE = 256, COLUMNS = 8, ROWS = 5 };

/* Texture k: a smooth two-colour gradient with k % 5 + 2 bands of checks, unique per k. */
static void make_texture(int k, unsigned char *p) {
  float hue = 6.2831853f * (float)k / COUNT;
  int cells = k % 5 + 2;
  for (int y = 0; y < SIZE; ++y)
    for (int x = 0; x < SIZE; ++x) {
      int check = ((x * cells / SIZE) + (y * cells / SIZE)) & 1;
      float g = (float)(x + y) / (2.0f * SIZE);
      float r = 0.5f + 0.5f * cosf(hue), gr = 0.5f + 0.5f * cosf(hue - 2.1f), b = 0.5f + 0.5f * cosf(hue + 2.1f);
      float s = check ? 1.0f : 0.45f + 0.3f * g;
      p[0] = (unsigned char)(255.0f * r * s), p[1] = (unsigned char)(255.0f * gr * s), p[2] = (unsigned char)(255.0f * b * s);
      if (x < 3 || y < 3) p[0] = p[1] = p[2] = (unsigned char)(k * 6); /* a frame whose grey names k */
      p += 3;
    }
}

static void tile(GLuint tex, int slot) {
  float x = -1.0f + 2.0f * (float)(slot % COLUMNS) / COLUMNS, y = -1.0f + 2.0f * (float)(slot / COLUMNS) / ROWS;
  float w = 2.0f / COLUMNS * 0.92f, h = 2.0f / ROWS * 0.92f;
  glBindTexture(GL_TEXTURE_2D, tex);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0), glVertex3f(x, y, 0.0f);
  glTexCoord2f(1, 0), glVertex3f(x + w, y, 0.0f);
  glTexCoord2f(1, 1), glVertex3f(x + w, y + h, -0.2f);
  glTexCoord2f(0, 1), glVertex3f(x, y + h, -0.2f);
  glEnd();
}

int main(int argc, char **argv) {
  const char *out = gltest_output(argc, argv);
  gltest t = gltest_open(512, 384, 16);
  static unsigned char texels[SIZE * SIZE * 3];
  GLuint tex[COUNT];
  glGenTextures(COUNT, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int k = 0; k < COUNT; ++k) {
    make_texture(k, texels);
    glBindTexture(GL_TEXTURE_2D, tex[k]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, SIZE, SIZE, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
  }
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glViewport(0, 0, t.width, t.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.55, 0.55, -0.55, 0.55, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -1.9f);
  glRotatef(-12.0f, 0.0f, 1.0f, 0.0f);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);

  /* Pass 1, a frame of its own: every texture once, in order, dimmed. */
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glColor3f(0.5f, 0.5f, 0.5f);
  for (int k = 0; k < COUNT; ++k) tile(tex[k], k);
  glFinish();
  /* Pass 2, the frame written: a stride-7 order through all 40, then ten again, tinted,
   * over themselves with LEQUAL. */
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  for (int n = 0; n < COUNT + 10; ++n) {
    int k = (n * 7) % COUNT;
    glColor3f(n < COUNT ? 1.0f : 0.7f, 1.0f, n < COUNT ? 1.0f : 0.8f);
    if (n >= COUNT) glDepthFunc(GL_LEQUAL);
    tile(tex[k], k);
  }
  glDisable(GL_TEXTURE_2D);
  gltest_check("texture_overflow");
  glDeleteTextures(COUNT, tex);
  return gltest_close(&t, out);
}
