/* ----------------------------------------------------------------------
   liggghts-flexnet: FLEXNET_VECTOR_VARIANTS marks a loop function that is
   compiled once per instruction set on x86-64 with GCC (AVX-512, AVX2 and
   the baseline), the dynamic loader picking the best the processor has when
   the program starts. The build never contracts a*b+c into a fused
   multiply-add (-ffp-contract=off, CMakeLists.txt), so every variant gives
   the same bits, on any machine and any number of MPI ranks.
------------------------------------------------------------------------- */

#ifndef FLEXNET_VECTOR_VARIANTS_H
#define FLEXNET_VECTOR_VARIANTS_H

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
#define FLEXNET_VECTOR_VARIANTS __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define FLEXNET_VECTOR_VARIANTS
#endif

#endif
