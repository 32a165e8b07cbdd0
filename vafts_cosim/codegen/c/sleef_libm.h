/* sim.math=sleef (vafts_cosim/codegen/mathlib.py): CasADi's generated C and the ensemble's scalar lanes
 * (engines/c/lane_ops.h at LANES = 1) call SLEEF's deterministic scalar functions instead of libm's, the
 * functions whose results the vector ones (Sleef_finz_*d4_u10avx2, *d8_u10avx512f) give bit for bit in
 * every lane. Included first, so that every later call of these names is SLEEF's (the operations left to
 * libm, fabs, fmax, fmin, sqrt, floor and ceil, are exact in every implementation). */
#ifndef VAFTS_SLEEF_LIBM_H
#define VAFTS_SLEEF_LIBM_H

#include <math.h>
/* sleef.h declares the scalar FMA functions only where FP_FAST_FMA is defined (it defines it under -mavx2);
 * the library calls FMA instructions itself, the code including this needs none */
#ifndef FP_FAST_FMA
#define FP_FAST_FMA
#endif
#include <sleef.h>

#define sin Sleef_finz_sind1_u10purecfma
#define cos Sleef_finz_cosd1_u10purecfma
#define exp Sleef_finz_expd1_u10purecfma
#define log Sleef_finz_logd1_u10purecfma
#define tanh Sleef_finz_tanhd1_u10purecfma
#define pow Sleef_finz_powd1_u10purecfma
#define atan2 Sleef_finz_atan2d1_u10purecfma

#endif
