/* Experiment: the 16-bit depth buffer's stored values against window depth, with glDepthRange:
 * columns of constant NDC z and a sloped plane, read raw through OSMesaGetDepthBuffer. */
#include "../programs/gltest.h"
#include <math.h>

enum { W = 256, H = 4 };

static unsigned short *depth_buffer(void) {
  GLint w, h, bytes;
  void *buffer;
  if (!OSMesaGetDepthBuffer(OSMesaGetCurrentContext(), &w, &h, &bytes, &buffer) || bytes != 2) {
    fprintf(stderr, "exp_depth: no 16-bit depth buffer (%d bytes a value)\n", (int)bytes);
    exit(2);
  }
  return (unsigned short *)buffer;
}

/* Column x gets NDC z = -1 + 2 * (x + frac) / W, as a 1-pixel-wide quad; returns how many columns
 * match each candidate mapping of window depth zw = n + (f - n) * (z + 1) / 2 to 16 bits. */
static void columns(double n, double f, double frac) {
  glDepthRange(n, f);
  glClear(GL_DEPTH_BUFFER_BIT);
  glBegin(GL_QUADS);
  for (int x = 0; x < W; ++x) {
    double z = -1.0 + 2.0 * (x + frac) / W;
    glVertex3d(x, 0, -z), glVertex3d(x + 1, 0, -z), glVertex3d(x + 1, H, -z), glVertex3d(x, H, -z);
  }
  glEnd();
  glFinish();
  const unsigned short *d = depth_buffer();
  int round_match = 0, floor_match = 0, x65536 = 0;
  int worst = 0;
  for (int x = 0; x < W; ++x) {
    double z = -1.0 + 2.0 * (x + frac) / W, zw = n + (f - n) * (z + 1.0) / 2.0;
    int got = d[2 * W + x];
    round_match += got == (int)floor(zw * 65535.0 + 0.5);
    floor_match += got == (int)floor(zw * 65535.0);
    x65536 += got == (int)fmin(floor(zw * 65536.0), 65535.0);
    int e = abs(got - (int)floor(zw * 65535.0 + 0.5));
    if (e > worst) worst = e;
  }
  printf("glDepthRange(%g, %g), z offset %.2f: of %d columns, round(zw*65535) matches %d, floor(zw*65535) %d, "
         "min(floor(zw*65536), 65535) %d; worst |got - round| %d\n", n, f, frac, W, round_match, floor_match, x65536, worst);
  printf("  samples (NDC z -> zw -> stored):");
  for (int x = 0; x < W; x += 51) {
    double z = -1.0 + 2.0 * (x + frac) / W;
    printf(" %.4f->%.6f->%u", z, n + (f - n) * (z + 1.0) / 2.0, d[2 * W + x]);
  }
  printf("\n");
}

int main(void) {
  gltest t = gltest_open(W, H, 16);
  glViewport(0, 0, W, H);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, W, 0.0, H, -1.0, 1.0); /* object z = -NDC z */
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glFinish();
  printf("cleared to 1.0: stored %u; ", depth_buffer()[0]);
  glClearDepth(0.5);
  glClear(GL_DEPTH_BUFFER_BIT);
  glFinish();
  printf("cleared to 0.5: stored %u\n", depth_buffer()[0]);
  columns(0.0, 1.0, 0.5), columns(0.0, 1.0, 0.0), columns(0.0, 1.0, 0.37);
  columns(0.25, 0.75, 0.5), columns(1.0, 0.0, 0.5);
  /* A sloped plane: z from -0.9 at x = 0 to 0.9 at x = W, read at pixel centres. */
  glDepthRange(0.0, 1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glBegin(GL_QUADS);
  glVertex3d(0, 0, 0.9), glVertex3d(W, 0, -0.9), glVertex3d(W, H, -0.9), glVertex3d(0, H, 0.9);
  glEnd();
  glFinish();
  const unsigned short *d = depth_buffer();
  int hist[7] = {0};
  for (int x = 0; x < W; ++x) {
    double z = -0.9 + 1.8 * (x + 0.5) / W, zw = (z + 1.0) / 2.0;
    int e = d[2 * W + x] - (int)floor(zw * 65535.0 + 0.5);
    hist[e < -3 ? 0 : e > 3 ? 6 : e + 3]++;
  }
  printf("sloped plane, stored - round(zw*65535) at the pixel centre, columns with each:");
  for (int i = 0; i < 7; ++i) printf(" %s%d: %d", i == 0 ? "<=" : i == 6 ? ">=" : "", i - 3, hist[i]);
  printf("\n");
  return gltest_close(&t, "/dev/null");
}
