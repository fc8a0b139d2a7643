/* GL test: one textured quad, 200 by 150 units with its checker repeated 25 times across
 * (3200 texels), seen from high above its near edge; under GL_REPLACE the driver sends it
 * whole, so a pixel's texel coordinate runs to thousands of texels. */
#include "gltest.h"

int main(int argc, char **argv) {
  const char *out = gltest_output(argc, argv);
  gltest t = gltest_open(320, 240, 16);
  /* A 128x128 checker of 64-texel squares (4 units): a far row of pixels is still inside one. */
  static unsigned char texels[128][128][3];
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      int on = ((x / 64) ^ (y / 64)) & 1;
      texels[y][x][0] = on ? 240 : 30;
      texels[y][x][1] = on ? 200 : 90;
      texels[y][x][2] = on ? 60 : 150;
    }
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 128, 128, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);

  glViewport(0, 0, t.width, t.height);
  glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.8, 0.8, -0.6, 0.6, 1.0, 500.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  /* 80 units up above the quad's near edge, looking down 30 degrees along it. */
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  glTranslatef(0.0f, -80.0f, 0.0f);

  glEnable(GL_TEXTURE_2D);
  glBegin(GL_QUADS);
  glTexCoord2f(0.0f, 0.0f);
  glVertex3f(-100.0f, 0.0f, 0.0f);
  glTexCoord2f(25.0f, 0.0f);
  glVertex3f(100.0f, 0.0f, 0.0f);
  glTexCoord2f(25.0f, 18.75f);
  glVertex3f(100.0f, 0.0f, -150.0f);
  glTexCoord2f(0.0f, 18.75f);
  glVertex3f(-100.0f, 0.0f, -150.0f);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  gltest_check("far_floor");
  glDeleteTextures(1, &tex);
  return gltest_close(&t, out);
}
