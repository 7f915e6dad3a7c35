/* The wasm module's own translation unit: everything it exports is the decoder's C API
 * (semiwave_decoder.h) and libc's malloc/free, listed in CMakeLists.txt. */
#include "codec/decoder/semiwave_decoder.h"
