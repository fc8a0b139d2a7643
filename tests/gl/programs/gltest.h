/* Shared by the GL test programs: an OSMesa RGBA context with its buffer, and the P6 writer. */
#ifndef TAILOR_GLTEST_H
#define TAILOR_GLTEST_H

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct {
  OSMesaContext ctx;
  unsigned char *pixels; /* width * height * 4 bytes, bottom row first */
  int width, height;
} gltest;

/* Creates the context (OSMESA_RGBA, depth_bits of depth, no stencil or accumulation) and makes
 * it current on a GL_UNSIGNED_BYTE buffer; exits with 2 on failure. */
static inline gltest gltest_open(int width, int height, int depth_bits) {
  gltest t;
  t.width = width;
  t.height = height;
  t.ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth_bits, 0, 0, NULL);
  t.pixels = (unsigned char *)calloc((size_t)width * height, 4);
  if (!t.ctx || !t.pixels) {
    fprintf(stderr, "gltest: no OSMesa context\n");
    exit(2);
  }
  if (!OSMesaMakeCurrent(t.ctx, t.pixels, GL_UNSIGNED_BYTE, width, height)) {
    fprintf(stderr, "gltest: OSMesaMakeCurrent failed\n");
    exit(2);
  }
  return t;
}

/* Prints any pending GL error with a label (programs that are not about errors call this). */
static inline void gltest_check(const char *where) {
  GLenum e;
  while ((e = glGetError()) != GL_NO_ERROR) fprintf(stderr, "gltest: GL error 0x%04x at %s\n", e, where);
}

/* glFinish, then writes the buffer as binary PPM, top row first; destroys the context.
 * Returns the exit code: 0, or 3 if the file cannot be written. */
static inline int gltest_close(gltest *t, const char *path) {
  glFinish();
  FILE *f = fopen(path, "wb");
  if (!f) {
    fprintf(stderr, "gltest: cannot write %s\n", path);
    return 3;
  }
  fprintf(f, "P6\n%d %d\n255\n", t->width, t->height);
  for (int y = t->height - 1; y >= 0; --y)
    for (int x = 0; x < t->width; ++x) fwrite(t->pixels + ((size_t)y * t->width + x) * 4, 1, 3, f);
  int bad = ferror(f);
  fclose(f);
  OSMesaDestroyContext(t->ctx);
  free(t->pixels);
  return bad ? 3 : 0;
}

/* The output path from the command line; exits with 1 and the usage otherwise. */
static inline const char *gltest_output(int argc, char **argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: %s <output.ppm>\n", argv[0]);
    exit(1);
  }
  return argv[1];
}

#endif
