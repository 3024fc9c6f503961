#pragma once
// Whether plugins run their vectorised loops (the default) or the scalar loops they keep as the
// reference. The vectorised loops dispatch at run time to the best instruction set the processor
// has (Google Highway: SSE4, AVX2, AVX-512; a portable build stays -march=x86-64).
namespace crackle {

// True unless switched off: CRACKLE_VECTOR_LOOPS=0 in the environment, or setVectorLoops(false)
// (crackle bench's *_scalar cases).
bool vectorLoops();
void setVectorLoops(bool on);
// The instruction set the vectorised loops run with on this processor ("AVX3", "AVX2", "SSE4" ...).
const char* vectorTarget();

}  // namespace crackle
