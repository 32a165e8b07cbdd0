/* The Model Exchange plant's core, shared by its FMI 2.0 and FMI 3.0 wrappers (vafts_me2.c, vafts_me3.c): the
 * values, the lazily computed derivatives and outputs, the Jacobian, the event indicators (vafts_me_core.c).
 * Every function returns ME_OK or ME_ERROR; a failure is reported once through the wrapper's `log`. */
#ifndef VAFTS_ME_H
#define VAFTS_ME_H

#include <stddef.h>

#include "casadi_plant_me.h"
#include "vafts_me_model.h"

enum { ME_OK = 0, ME_ERROR = 3 };
enum { N_X = 6, N_U = 6, N_Y = 12, N_Z = 6, N_ROWS = N_X + N_Y, N_COLS = N_X + N_U };
enum { WORK_REALS = 8192, WORK_INTS = 256, WORK_ARGS = 16 };

typedef struct MeInstance MeInstance;
/* the wrapper's logger: one message "function: reason" (vafts_log.h) with status ME_ERROR */
typedef void (*MeLog)(MeInstance *inst, const char *message);

struct MeInstance {
    double v[N_VARS];
    double time, xdot[N_X], y[N_Y], jac[N_ROWS * N_COLS];
    int computed, jac_computed;
    int started; /* initialization mode has ended: parameters and start values are fixed */
    MeLog log;
    double w[WORK_REALS];
    casadi_int iw[WORK_INTS];
};

int me_init(MeInstance *s, MeLog log, const char *function);
int me_fail(MeInstance *s, const char *function, const char *fmt, ...);
int me_compute(MeInstance *s, const char *function);
int me_get(MeInstance *s, const char *function, const unsigned *vr, size_t n, double *value);
int me_set(MeInstance *s, const char *function, const unsigned *vr, size_t n, const double *value);
int me_directional(MeInstance *s, const char *function, const unsigned *unknown, size_t n_unknown,
                   const unsigned *known, size_t n_known, const double *seed, double *sensitivity);
void me_set_time(MeInstance *s, double t);
int me_states(MeInstance *s, const char *function, double *x, size_t nx, int set);
int me_derivatives(MeInstance *s, const char *function, double *dx, size_t nx);
int me_indicators(MeInstance *s, const char *function, double *z, size_t nz);
int me_nominals(MeInstance *s, const char *function, double *nominal, size_t nx);

#endif
