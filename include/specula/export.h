// SPECULA_API marks the functions and classes of the public API: the only symbols the shared
// library exports (everything else is built with hidden visibility). It needs no definition from
// the embedder: the same header serves the static and the shared library.
#pragma once

#if defined(_WIN32)
#define SPECULA_API
#else
#define SPECULA_API __attribute__((visibility("default")))
#endif
