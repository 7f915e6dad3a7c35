/* The native decoder's answers, for the WebAssembly tests and benchmarks to compare with:
 * for each stream, every ready level's counts and FNV-1a 64 hashes (positions as float32,
 * then as float64, each followed by the uint32 indices, all little-endian: the golden
 * manifest's hash is the float64 one), then the status and the C library's message.
 *   native_decode FILE...              one report per file
 *   native_decode --bench N FILE       decodes FILE N times: "bench ms_per_decode triangles"
 * Links semiwave_decoder only. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "codec/decoder/semiwave_decoder.h"

static unsigned long long fnv1a(const void* data, size_t size, unsigned long long h) {
  const unsigned char* p = (const unsigned char*)data;
  for (size_t i = 0; i < size; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}

static unsigned char* read_file(const char* path, size_t* size) {
  FILE* f = fopen(path, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  const long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  unsigned char* bytes = (unsigned char*)malloc(n > 0 ? (size_t)n : 1);
  *size = bytes ? fread(bytes, 1, (size_t)n, f) : 0;
  fclose(f);
  return bytes;
}

static void report_level(const swv_decoder* d, int level) {
  size_t v = 0, t = 0;
  swv_decoder_mesh(d, level, NULL, 0, NULL, 0, &v, &t);
  float* xyz = (float*)malloc(3 * v * sizeof(float) + 1);
  double* xyz64 = (double*)malloc(3 * v * sizeof(double) + 1);
  uint32_t* idx = (uint32_t*)malloc(3 * t * sizeof(uint32_t) + 1);
  if (!xyz || !xyz64 || !idx) exit(3);
  swv_decoder_mesh(d, level, xyz, v, idx, 3 * t, NULL, NULL);
  swv_decoder_mesh_double(d, level, xyz64, v, NULL, 0, NULL, NULL);
  const unsigned long long basis = 0xcbf29ce484222325ull;
  const unsigned long long h32 = fnv1a(idx, 12 * t, fnv1a(xyz, 12 * v, basis));
  const unsigned long long h64 = fnv1a(idx, 12 * t, fnv1a(xyz64, 24 * v, basis));
  printf("level %d %zu %zu %016llx %016llx\n", level, v, t, h32, h64);
  free(xyz);
  free(xyz64);
  free(idx);
}

static double now_ms(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

/* Decodes the whole stream `runs` times, as a viewer would: feed, then every level copied
 * out as float32 (the copy the wasm side also makes). */
static int bench(const unsigned char* bytes, size_t size, int runs) {
  size_t triangles = 0;
  double best = 1e300;
  for (int r = 0; r < runs; ++r) {
    const double t0 = now_ms();
    swv_decoder* d = swv_decoder_create(NULL);
    if (!d || swv_decoder_feed(d, bytes, size) != SWV_OK) return 2;
    triangles = 0;
    for (int k = 0; k < swv_decoder_levels_ready(d); ++k) {
      size_t v = 0, t = 0;
      swv_decoder_mesh(d, k, NULL, 0, NULL, 0, &v, &t);
      float* xyz = (float*)malloc(12 * v + 1);
      uint32_t* idx = (uint32_t*)malloc(12 * t + 1);
      swv_decoder_mesh(d, k, xyz, v, idx, 3 * t, NULL, NULL);
      free(xyz);
      free(idx);
      triangles += t;
    }
    swv_decoder_destroy(d);
    const double ms = now_ms() - t0;
    if (ms < best) best = ms;
  }
  printf("bench %.3f %zu\n", best, triangles);
  return 0;
}

int main(int argc, char** argv) {
  if (argc >= 4 && strcmp(argv[1], "--bench") == 0) {
    size_t size = 0;
    unsigned char* bytes = read_file(argv[3], &size);
    if (!bytes) return 1;
    const int rc = bench(bytes, size, atoi(argv[2]));
    free(bytes);
    return rc;
  }
  if (argc < 2) {
    fprintf(stderr, "usage: %s FILE... | --bench N FILE\n", argv[0]);
    return 2;
  }
  for (int i = 1; i < argc; ++i) {
    size_t size = 0;
    unsigned char* bytes = read_file(argv[i], &size);
    if (!bytes) return 1;
    swv_decoder* d = swv_decoder_create(NULL);
    if (!d) return 3;
    swv_status s = swv_decoder_feed(d, bytes, size);
    if (s == SWV_OK) s = swv_decoder_finish(d);
    printf("file %s\n", argv[i]);
    for (int k = 0; k < swv_decoder_levels_ready(d); ++k) report_level(d, k);
    printf("status %d %s\n", (int)s, swv_decoder_error_message(d));
    swv_decoder_destroy(d);
    free(bytes);
  }
  return 0;
}
