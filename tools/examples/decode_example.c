/* Minimal C viewer loop over the Semiwave decoder: reads a .swv file in 4 KiB pieces as a
 * download would arrive, reports each level as soon as it is ready, then prints the finest
 * level's size and bounding box. Links against semiwave_decoder only (C API, no Eigen, no
 * OpenMesh). Usage: decode_example STREAM.swv */
#include <stdio.h>
#include <stdlib.h>

#include "codec/decoder/semiwave_decoder.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: %s STREAM.swv\n", argv[0]);
    return 2;
  }
  FILE* f = fopen(argv[1], "rb");
  if (!f) {
    fprintf(stderr, "cannot open %s\n", argv[1]);
    return 1;
  }
  swv_decoder* d = swv_decoder_create(NULL);
  if (!d) {
    fclose(f);
    return 3;
  }
  unsigned char piece[4096];
  size_t n;
  int shown = 0;
  swv_status s = SWV_OK;
  while (s == SWV_OK && (n = fread(piece, 1, sizeof piece, f)) > 0) {
    s = swv_decoder_feed(d, piece, n);
    while (shown < swv_decoder_levels_ready(d)) {
      size_t v = 0, t = 0;
      swv_decoder_mesh(d, shown, NULL, 0, NULL, 0, &v, &t);
      printf("level %d ready: %zu vertices, %zu triangles\n", shown, v, t);
      ++shown;
    }
  }
  fclose(f);
  if (s == SWV_OK) s = swv_decoder_finish(d);
  if (s != SWV_OK) {
    fprintf(stderr, "error: %s (%s)\n", swv_decoder_error_message(d), swv_decoder_error_name(s));
  }
  const int ready = swv_decoder_levels_ready(d);
  printf("levels ready: %d of %d\n", ready, swv_decoder_level_count(d));
  if (ready > 0) {
    size_t v = 0, t = 0;
    swv_decoder_mesh(d, ready - 1, NULL, 0, NULL, 0, &v, &t);
    float* xyz = (float*)malloc(3 * v * sizeof(float));
    uint32_t* idx = (uint32_t*)malloc(3 * t * sizeof(uint32_t));
    if (xyz && idx && swv_decoder_mesh(d, ready - 1, xyz, v, idx, 3 * t, NULL, NULL) == SWV_OK) {
      float lo[3] = {xyz[0], xyz[1], xyz[2]}, hi[3] = {xyz[0], xyz[1], xyz[2]};
      for (size_t i = 0; i < v; ++i) {
        for (int k = 0; k < 3; ++k) {
          const float c = xyz[3 * i + k];
          if (c < lo[k]) lo[k] = c;
          if (c > hi[k]) hi[k] = c;
        }
      }
      printf("finest level %d: bbox [%g %g %g] - [%g %g %g]\n", ready - 1, lo[0], lo[1], lo[2],
             hi[0], hi[1], hi[2]);
    }
    free(xyz);
    free(idx);
  }
  swv_decoder_destroy(d);
  return s == SWV_OK ? 0 : 2;
}
