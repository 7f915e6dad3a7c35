// Forced into the decoder's own sources in the wasm build (-include): Debian's wasm32
// libc++ is built without exceptions, so the C API's try/catch guards become plain blocks.
// Nothing throws there: libc++ aborts instead (a trap the JS wrapper turns into an error),
// and the decoder checks every size against its limits before allocating.
#pragma once
#pragma clang diagnostic ignored "-Wkeyword-macro"
// `catch(...)` must stay a function-like macro:
// clang-format off
#define try if (true)
#define catch(...) else if (false)
// clang-format on
