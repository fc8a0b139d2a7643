/* GL test: a simple scene drawn between invalid calls; each must set the spec's error, be
 * otherwise ignored, and leave the picture right. Exits 4 if any error differs from the spec. */
#include "gltest.h"

static int mismatches = 0;

static const char *name(GLenum e) {
  switch (e) {
  case GL_NO_ERROR: return "GL_NO_ERROR";
  case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
  case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
  case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
  case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
  case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
  case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
  default: return "(unknown)";
  }
}

/* Reads the error flag, which must hold `want`, and then no further error. */
static void expect(GLenum want, const char *what) {
  GLenum got = glGetError(), after = glGetError();
  printf("%-46s %-22s %s\n", what, name(got), got == want && after == GL_NO_ERROR ? "ok" : "WRONG");
  if (got != want || after != GL_NO_ERROR) {
    if (after != GL_NO_ERROR) printf("  and then %s\n", name(after));
    ++mismatches;
  }
}

int main(int argc, char **argv) {
  const char *out = gltest_output(argc, argv);
  gltest t = gltest_open(256, 256, 16);
  expect(GL_NO_ERROR, "a fresh context");
  glViewport(0, 0, t.width, t.height);
  glViewport(0, 0, -5, 10);
  expect(GL_INVALID_VALUE, "glViewport with a negative width");
  glClearColor(0.2f, 0.2f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(0x1234);
  expect(GL_INVALID_ENUM, "glEnable(0x1234)");
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_FLAT);
  expect(GL_INVALID_ENUM, "glDepthFunc(GL_FLAT)");
  glShadeModel(GL_LINE);
  expect(GL_INVALID_ENUM, "glShadeModel(GL_LINE)");
  glShadeModel(GL_SMOOTH);
  glMatrixMode(GL_TEXTURE_2D);
  expect(GL_INVALID_ENUM, "glMatrixMode(GL_TEXTURE_2D)");
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glPopMatrix();
  expect(GL_STACK_UNDERFLOW, "glPopMatrix on a depth-1 modelview stack");

  GLint max_projection = 0;
  glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, &max_projection);
  glMatrixMode(GL_PROJECTION);
  for (int i = 1; i < max_projection; ++i) glPushMatrix();
  expect(GL_NO_ERROR, "glPushMatrix up to the projection stack's max");
  glPushMatrix();
  expect(GL_STACK_OVERFLOW, "glPushMatrix beyond it");
  for (int i = 1; i < max_projection; ++i) glPopMatrix();
  glMatrixMode(GL_MODELVIEW);

  /* A strip with a nested glBegin in it: ignored, the strip goes on. */
  glBegin(GL_TRIANGLE_STRIP);
  glColor3f(0.9f, 0.2f, 0.2f), glVertex2f(-0.9f, -0.9f);
  glColor3f(0.9f, 0.9f, 0.2f), glVertex2f(-0.9f, 0.1f);
  glBegin(GL_TRIANGLES);
  glColor3f(0.2f, 0.9f, 0.2f), glVertex2f(0.1f, -0.8f);
  glColor3f(0.2f, 0.2f, 0.9f), glVertex2f(0.0f, 0.2f);
  glEnd();
  expect(GL_INVALID_OPERATION, "glBegin inside glBegin");
  glEnd();
  expect(GL_INVALID_OPERATION, "glEnd without glBegin");
  glBegin(0x20);
  expect(GL_INVALID_ENUM, "glBegin(0x20)");
  glEnd();
  expect(GL_INVALID_OPERATION, "glEnd after that refused glBegin");

  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glNewList(list + 1, GL_COMPILE);
  expect(GL_INVALID_OPERATION, "glNewList inside glNewList");
  glBegin(GL_TRIANGLES);
  glColor3f(0.2f, 0.8f, 0.9f), glVertex2f(0.2f, 0.2f);
  glColor3f(0.2f, 0.8f, 0.9f), glVertex2f(0.9f, 0.3f);
  glColor3f(0.9f, 0.3f, 0.9f), glVertex2f(0.5f, 0.9f);
  glEnd();
  glEndList();
  glEndList();
  expect(GL_INVALID_OPERATION, "glEndList without glNewList");
  glNewList(0, GL_COMPILE);
  expect(GL_INVALID_VALUE, "glNewList(0)");
  glNewList(list, 0x4444);
  expect(GL_INVALID_ENUM, "glNewList with a bad mode");
  glCallList(list);

  static const float cutoff = 100.0f;
  glLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, &cutoff);
  expect(GL_INVALID_VALUE, "glLightfv(GL_SPOT_CUTOFF, 100)");
  GLuint tex;
  glGenTextures(-1, &tex);
  expect(GL_INVALID_VALUE, "glGenTextures(-1)");
  static const unsigned char texel[3] = {255, 255, 255};
  glTexImage2D(GL_TEXTURE_2D, -1, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, texel);
  expect(GL_INVALID_VALUE, "glTexImage2D at level -1");
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT);
  expect(GL_INVALID_ENUM, "glTexParameteri(MIN_FILTER, GL_REPEAT)");

  /* A last quad, drawn after every error: the state must be as if none had happened. */
  glBegin(GL_QUADS);
  glColor3f(1.0f, 1.0f, 1.0f), glVertex2f(0.3f, -0.9f);
  glColor3f(0.5f, 0.5f, 0.5f), glVertex2f(0.9f, -0.9f);
  glColor3f(0.2f, 0.2f, 0.2f), glVertex2f(0.9f, -0.3f);
  glColor3f(0.5f, 0.5f, 0.5f), glVertex2f(0.3f, -0.3f);
  glEnd();
  expect(GL_NO_ERROR, "a valid quad after all of them");
  int code = gltest_close(&t, out);
  printf("bad_calls: %d of the errors differ from the spec\n", mismatches);
  return code ? code : (mismatches ? 4 : 0);
}
