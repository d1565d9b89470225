// Whether this CPU can run the lane implementation the library was built with.
#pragma once

namespace specula {

// True when the CPU supports everything the configured lanes use (AVX2 and FMA for the avx2
// build; always true for the scalar build). Safe to call on any x86-64 CPU: its translation
// unit is compiled without AVX, so nothing here can raise SIGILL.
bool cpu_supports_lanes();

// "avx2" or "scalar": the lane implementation compiled in.
const char* lane_isa_name();

}  // namespace specula
