/* The operations of the ensemble's lane kernels (vafts_cosim/engines/simd.py) on the lane type V.
 *
 * LANES = 1: V is double and every operation is the one CasADi's generated C performs (casadi_fmax is
 * fmax, casadi_sign is x<0 ? -1 : x>0 ? 1 : x, a select is c ? x : 0, ...), so a kernel gives CasADi's
 * numbers bit for bit. LANES = 4 (AVX2) or 8 (AVX-512): V is a GCC vector type; comparisons give -1/0
 * masks, turned into 0/1 doubles by a bit AND with 1.0; selects are bit masks (x*c would turn inf*0 into
 * NaN in a frozen lane); fmax and fmin ignore a NaN argument as C99's do; sin, cos, exp, log, pow, tanh and
 * atan2 are glibc's libmvec variants (_ZGVeN8v_sin, ...: the x86-64 vector function ABI).
 *
 * VAFTS_SLEEF = 1 (sim.math=sleef, vafts_cosim/codegen/mathlib.py): those seven are SLEEF's deterministic
 * finz functions at every width (the scalar ones through codegen/c/sleef_libm.h, as in engine=native's C),
 * which give the same bits in every lane width: a lane's numbers no longer depend on W. */
#ifndef VAFTS_LANE_OPS_H
#define VAFTS_LANE_OPS_H

#include <math.h>
#if VAFTS_SLEEF
#include "sleef_libm.h"
#endif

#if LANES == 1

typedef double V;
typedef double VU;
#define C(x) (x)
static inline V FMAX(V a, V b) { return fmax(a, b); }
static inline V FMIN(V a, V b) { return fmin(a, b); }
static inline V SIGN(V x) { return x < 0 ? -1 : x > 0 ? 1 : x; }
static inline V FABS(V a) { return fabs(a); }
static inline V LT(V a, V b) { return a < b; }
static inline V LE(V a, V b) { return a <= b; }
static inline V EQ(V a, V b) { return a == b; }
static inline V NE(V a, V b) { return a != b; }
static inline V NOT(V a) { return !a; }
static inline V AND(V a, V b) { return a && b; }
static inline V OR(V a, V b) { return a || b; }
static inline V IFZ(V c, V x) { return c ? x : 0; }
static inline V SIN(V a) { return sin(a); }
static inline V COS(V a) { return cos(a); }
static inline V EXP(V a) { return exp(a); }
static inline V LOG(V a) { return log(a); }
static inline V TANH(V a) { return tanh(a); }
static inline V POW(V a, V b) { return pow(a, b); }
static inline V ATAN2(V a, V b) { return atan2(a, b); }

#else

typedef double V __attribute__((vector_size(8 * LANES)));
/* the same vector at any address (NumPy aligns its buffers to 16 bytes only) */
typedef double VU __attribute__((vector_size(8 * LANES), aligned(8)));
typedef long M __attribute__((vector_size(8 * LANES)));

#if LANES == 8
#define C(x) ((V){(x), (x), (x), (x), (x), (x), (x), (x)})
#if VAFTS_SLEEF
#define MVEC(f) Sleef_finz_##f##d8_u10avx512f
#define MVEC2(f) Sleef_finz_##f##d8_u10avx512f
#else
#define MVEC(f) _ZGVeN8v_##f
#define MVEC2(f) _ZGVeN8vv_##f
#endif
#elif LANES == 4
#define C(x) ((V){(x), (x), (x), (x)})
#if VAFTS_SLEEF
#define MVEC(f) Sleef_finz_##f##d4_u10avx2
#define MVEC2(f) Sleef_finz_##f##d4_u10avx2
#else
#define MVEC(f) _ZGVdN4v_##f
#define MVEC2(f) _ZGVdN4vv_##f
#endif
#else
#error "LANES must be 1, 4 or 8"
#endif

#if !VAFTS_SLEEF /* SLEEF's are declared by sleef.h (through sleef_libm.h) */
V MVEC(sin)(V);
V MVEC(cos)(V);
V MVEC(exp)(V);
V MVEC(log)(V);
V MVEC(tanh)(V);
V MVEC2(pow)(V, V);
V MVEC2(atan2)(V, V);
#endif

static inline V SEL(M m, V a, V b) { return (V)((m & (M)a) | (~m & (M)b)); }
static inline V B01(M m) { return (V)(m & (M)C(1.0)); }
static inline V FMAX(V a, V b) { return SEL((a >= b) | (b != b), a, b); }
static inline V FMIN(V a, V b) { return SEL((a <= b) | (b != b), a, b); }
static inline V SIGN(V x) { return SEL(x < C(0.0), C(-1.0), SEL(x > C(0.0), C(1.0), x)); }
static inline V FABS(V a) { return (V)((M)a & ~(M)C(-0.0)); }
static inline V LT(V a, V b) { return B01(a < b); }
static inline V LE(V a, V b) { return B01(a <= b); }
static inline V EQ(V a, V b) { return B01(a == b); }
static inline V NE(V a, V b) { return B01(a != b); }
static inline V NOT(V a) { return B01(a == C(0.0)); }
static inline V AND(V a, V b) { return B01((a != C(0.0)) & (b != C(0.0))); }
static inline V OR(V a, V b) { return B01((a != C(0.0)) | (b != C(0.0))); }
static inline V IFZ(V c, V x) { return (V)((c != C(0.0)) & (M)x); }
static inline V SIN(V a) { return MVEC(sin)(a); }
static inline V COS(V a) { return MVEC(cos)(a); }
static inline V EXP(V a) { return MVEC(exp)(a); }
static inline V LOG(V a) { return MVEC(log)(a); }
static inline V TANH(V a) { return MVEC(tanh)(a); }
static inline V POW(V a, V b) { return MVEC2(pow)(a, b); }
static inline V ATAN2(V a, V b) { return MVEC2(atan2)(a, b); }

#endif

/* the same at every width: IEEE operations, exact in every lane */
static inline V ADD(V a, V b) { return a + b; }
static inline V SUB(V a, V b) { return a - b; }
static inline V MUL(V a, V b) { return a * b; }
static inline V DIV(V a, V b) { return a / b; }
static inline V NEG(V a) { return -a; }
static inline V TWICE(V a) { return C(2.) * a; }
static inline V SQ(V a) { return a * a; }
#if LANES == 1
static inline V SQRT(V a) { return sqrt(a); }
static inline V FLOOR(V a) { return floor(a); }
static inline V CEIL(V a) { return ceil(a); }
#else
/* correctly rounded in libm and in the vector instructions gcc makes of these loops alike */
static inline V SQRT(V a) {
    V r;
    for (int l = 0; l < LANES; l++) r[l] = sqrt(a[l]);
    return r;
}
static inline V FLOOR(V a) {
    V r;
    for (int l = 0; l < LANES; l++) r[l] = floor(a[l]);
    return r;
}
static inline V CEIL(V a) {
    V r;
    for (int l = 0; l < LANES; l++) r[l] = ceil(a[l]);
    return r;
}
#endif

#endif
