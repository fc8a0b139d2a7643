/* A GL program's frames per second: an unchanged OSMesa program that draws a scene for a
 * number of frames and times its frame loop (context creation excluded). Two scenes:
 *   vis: a geometric visualisation: lit, smooth-shaded spheres over a textured floor, depth buffer;
 *   ir:  an infrared-like fly-by: a grey, flat-shaded terrain of small triangles, no texture;
 *   ir128: the same fly-by at the ir configuration's 128x128 and within its 1,023 triangles
 *        a frame (960), for TAILOR_CONFIG=ir.
 * Usage: gl_fps vis|ir|ir128 FRAMES  (prints "<scene> <frames> frames <seconds> s <fps> fps") */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

enum { W = 320, H = 240, SMALL = 128 };

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + t.tv_nsec * 1e-9;
}

static void sphere(float r, int rings, int segments) {
  for (int i = 0; i < rings; ++i) {
    const float a0 = (float)M_PI * i / rings - (float)M_PI / 2, a1 = (float)M_PI * (i + 1) / rings - (float)M_PI / 2;
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= segments; ++j) {
      const float b = 2 * (float)M_PI * j / segments;
      glNormal3f(cosf(a1) * cosf(b), sinf(a1), cosf(a1) * sinf(b));
      glVertex3f(r * cosf(a1) * cosf(b), r * sinf(a1), r * cosf(a1) * sinf(b));
      glNormal3f(cosf(a0) * cosf(b), sinf(a0), cosf(a0) * sinf(b));
      glVertex3f(r * cosf(a0) * cosf(b), r * sinf(a0), r * cosf(a0) * sinf(b));
    }
    glEnd();
  }
}

static void vis_setup(void) {
  static unsigned char checker[64 * 64 * 3];
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const int on = ((x / 8) ^ (y / 8)) & 1;
      unsigned char *p = &checker[3 * (y * 64 + x)];
      p[0] = on ? 230 : 40, p[1] = on ? 220 : 60, p[2] = on ? 200 : 140;
    }
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
  const GLfloat light[4] = {0.4f, 1.0f, 0.6f, 0.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_DEPTH_TEST);
}

static void vis_frame(int f) {
  glClearColor(0.1f, 0.1f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -0.75, 0.75, 1.5, 60);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, -1.5f, -9);
  glRotatef(15, 1, 0, 0);
  glRotatef((float)f * 3, 0, 1, 0);
  glDisable(GL_LIGHTING);
  glEnable(GL_TEXTURE_2D);
  glColor3f(1, 1, 1);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0), glVertex3f(-12, 0, -12);
  glTexCoord2f(0, 8), glVertex3f(-12, 0, 12);
  glTexCoord2f(8, 8), glVertex3f(12, 0, 12);
  glTexCoord2f(8, 0), glVertex3f(12, 0, -12);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  glEnable(GL_LIGHTING);
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j) {
      glPushMatrix();
      glTranslatef(i * 2.2f, 0.8f, j * 2.2f);
      glColor3f(0.5f + 0.1f * i, 0.5f + 0.1f * j, 0.7f);
      sphere(0.8f, 12, 18);
      glPopMatrix();
    }
}

static float height(int x, int z) { return 0.6f * sinf(x * 0.37f) * cosf(z * 0.23f) + 0.3f * sinf((x + z) * 0.71f); }

static void ir_setup(void) {
  glShadeModel(GL_FLAT);
  glEnable(GL_DEPTH_TEST);
}

/* The terrain's rows z0 .. z1 - 1 and columns -half .. half. */
static void ir_frame_of(int f, int z0, int z1, int half) {
  glClearColor(0.05f, 0.05f, 0.05f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -0.75, 0.75, 1, 80);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, -2.5f, -(float)f * 0.3f);
  for (int z = z0; z < z1; ++z) {
    glBegin(GL_TRIANGLE_STRIP);
    for (int x = -half; x <= half; ++x) {
      const float g = 0.35f + 0.25f * sinf(x * 0.5f + z * 0.3f);
      glColor3f(g, g, g);
      glVertex3f((float)x, height(x, z), (float)z);
      glVertex3f((float)x, height(x, z + 1), (float)z + 1);
    }
    glEnd();
  }
}

static void ir_frame(int f) { ir_frame_of(f, -40, 10, 24); }
static void ir128_frame(int f) { ir_frame_of(f, -20, 0, 12); } /* 20 strips of 48 triangles */

int main(int argc, char **argv) {
  if (argc != 3 || (strcmp(argv[1], "vis") != 0 && strcmp(argv[1], "ir") != 0 && strcmp(argv[1], "ir128") != 0)) {
    fprintf(stderr, "usage: gl_fps vis|ir|ir128 FRAMES\n");
    return 2;
  }
  const int vis = strcmp(argv[1], "vis") == 0, small = strcmp(argv[1], "ir128") == 0, frames = atoi(argv[2]);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
  static unsigned char buffer[W * H * 4];
  if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, small ? SMALL : W, small ? SMALL : H)) {
    fprintf(stderr, "gl_fps: no OSMesa context\n");
    return 1;
  }
  if (vis) vis_setup();
  else ir_setup();
  const double start = now();
  for (int f = 0; f < frames; ++f) {
    if (vis) vis_frame(f);
    else if (small) ir128_frame(f);
    else ir_frame(f);
    glFinish();
  }
  const double seconds = now() - start;
  printf("%s %d frames %.3f s %.2f fps\n", argv[1], frames, seconds, frames / seconds);
  OSMesaDestroyContext(ctx);
  return 0;
}
