/* ctest wasm_cos_agreement: the wasm module replaces musl's cos by a correctly rounded one
 * (codec/decoder/wasm/correctly_rounded_cos.c) to stay bit-identical with the native decoder.
 * That holds where glibc's cos is correctly rounded too: checked here, against MPFR, for every
 * angle the irregular-vertex weights use (codec/common/wavelet.cpp: 2 pi j / k, twice that, and
 * 2 pi / k) at valences 3..51. Prints the first valence where glibc differs, if any, up to 300. */
#include <math.h>
#include <mpfr.h>
#include <stdio.h>

static const double kPi = 3.14159265358979323846;

static int correctly_rounded(double x, mpfr_t m) {
  mpfr_set_d(m, x, MPFR_RNDN);
  mpfr_cos(m, m, MPFR_RNDN);
  return cos(x) == mpfr_get_d(m, MPFR_RNDN);
}

int main(void) {
  mpfr_t m;
  mpfr_init2(m, 53);
  int first_bad = 0;
  long checked = 0;
  for (int k = 3; k <= 300 && !first_bad; ++k) {
    for (int j = 0; j <= k; ++j) {
      const double x = 2.0 * kPi * j / k;
      checked += 3;
      if (!correctly_rounded(x, m) || !correctly_rounded(2.0 * x, m) ||
          !correctly_rounded(2.0 * kPi / k, m)) {
        first_bad = k;
        break;
      }
    }
  }
  mpfr_clear(m);
  printf("glibc cos against MPFR, %ld angles checked; first valence not correctly rounded: %d\n",
         checked, first_bad);
  return first_bad != 0 && first_bad <= 51 ? 1 : 0;
}
