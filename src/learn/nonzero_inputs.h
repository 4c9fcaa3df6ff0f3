#pragma once
// The indices of a row's nonzero floats, in order: what the sparse readout of a GNN adds up
// (most of its inputs are relu zeros). NaN counts as nonzero, -0 as zero.
//
// Internal linkage on purpose: the inference (gnn_network.cc) is compiled for the build
// machine's vector units and inlines the AVX-512 path; a file compiled without them gets
// the scalar one. Shared inline functions would be one definition chosen by the linker.
#include <cstdint>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace fleetplay {

constexpr int kNonzeroSlack = 16;  // room `out` needs past n (the vector path stores 16 at a time)

// Any machine. Branchless: which inputs are zero is unpredictable, and a branch per input
// mispredicted often enough to cost as much as the sums it spared. Indices start at `first`.
static inline int nonzero_indices_scalar(const float* z, int n, int32_t* out, int first = 0) {
  int count = 0;
  for (int k = 0; k < n; ++k) {
    out[count] = first + k;
    count += z[k] != 0.0f;
  }
  return count;
}

// The same list, sixteen floats a step where this file is compiled for AVX-512: compare,
// compress into a register, store all sixteen lanes (the next step overwrites those past the
// count). Not the compress *to memory*: Zen 4 microcodes it, ~10x slower. `out` needs
// n + kNonzeroSlack indices.
static inline int nonzero_indices_fast(const float* z, int n, int32_t* out, int first = 0) {
#if defined(__AVX512F__)
  const __m512i lane = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const __m512 zero = _mm512_setzero_ps();
  int count = 0, k = 0;
  for (; k + 16 <= n; k += 16) {
    const __mmask16 m = _mm512_cmp_ps_mask(_mm512_loadu_ps(z + k), zero, _CMP_NEQ_UQ);  // unordered: NaN kept
    _mm512_storeu_si512(out + count, _mm512_maskz_compress_epi32(m, _mm512_add_epi32(_mm512_set1_epi32(first + k), lane)));
    count += __builtin_popcount(static_cast<unsigned>(m));
  }
  return count + nonzero_indices_scalar(z + k, n - k, out + count, first + k);
#else
  return nonzero_indices_scalar(z, n, out, first);
#endif
}

// nonzero_indices_fast as the inference is compiled (nonzero_inputs.cc; for its test).
int nonzero_indices(const float* z, int n, int32_t* out);

}  // namespace fleetplay
