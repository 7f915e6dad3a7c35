/* cos for the wasm module, correctly rounded: wasi-libc's binary128 cosl rounded to double.
 * The butterfly and Loop weights at irregular vertices come from cos (codec/common/
 * wavelet.cpp), and musl's cos differs from glibc's in the last bit for 2 % of the angles
 * they use (2746 of 136335 for valences 3..300), which breaks bit-identity with the native
 * decoder. glibc's cos equals the correctly rounded value at every one of those angles up to
 * valence 51 (89 differ in all, the first at valence 52; ctest wasm_cos_agreement), so this one
 * agrees with glibc wherever a real base mesh goes. Overrides libc's cos at link time. */
#include <math.h>

double cos(double x) { return (double)cosl((long double)x); }
