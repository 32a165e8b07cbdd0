/* The Model Exchange plant's core (vafts_me.h): the same CasADi model as the co-simulation plant
 * (vafts_cosim/models/omni.py forward_dynamics and plant_output), generated into casadi_plant_me.c by
 * vafts_cosim/fmu/me.py with its Jacobian d[x'; y]/d[x; u] and the end stops' event indicators. The variables
 * and their offsets are in the generated vafts_me_model.h: parameters, minor_tol, inputs u = [tau, force], the
 * continuous states x = [q, qd], the outputs [ee_position, ee_velocity] and the locals der(qd). Values are
 * computed lazily from (t, x, u, p); M(q) must stay positive definite (docs/model.md D18). */
#include <math.h>
#include <stdarg.h>
#include <string.h>

#include "vafts_log.h"
#include "vafts_me.h"

typedef int (*Generated)(const casadi_real **, casadi_real **, casadi_int *, casadi_real *, int);
typedef int (*Work)(casadi_int *, casadi_int *, casadi_int *, casadi_int *);

int me_fail(MeInstance *s, const char *function, const char *fmt, ...) {
    char message[VAFTS_MESSAGE_SIZE];
    va_list ap;
    va_start(ap, fmt);
    vafts_format(message, function, fmt, ap); /* "function: reason", as the co-simulation core's */
    va_end(ap);
    s->log(s, message);
    return ME_ERROR;
}

static int call(MeInstance *s, Generated f, const double **arg, double **res) { return f(arg, res, s->iw, s->w, 0); }

static void changed(MeInstance *s) { s->computed = s->jac_computed = 0; }

int me_init(MeInstance *s, MeLog log, const char *function) {
    const Work work[] = {plant_me_ode_work, plant_me_output_work, plant_me_jac_work, plant_me_events_work,
                         plant_me_minors_work};
    casadi_int sz_arg, sz_res, sz_iw, sz_w;
    size_t i;
    s->log = log;
    memcpy(s->v, START, sizeof START);
    s->time = 0;
    s->started = 0;
    changed(s);
    for (i = 0; i < sizeof work / sizeof work[0]; i++) {
        work[i](&sz_arg, &sz_res, &sz_iw, &sz_w);
        if (sz_arg > WORK_ARGS || sz_res > WORK_ARGS || sz_iw > WORK_INTS || sz_w > WORK_REALS)
            return me_fail(s, function, "the generated functions need larger work arrays");
    }
    return ME_OK;
}

int me_compute(MeInstance *s, const char *function) {
    const double *x = s->v + VR_X, *u = s->v + VR_U, *p = s->v + VR_P;
    const double *arg_xp[2] = {x, p}, *arg_txup[4] = {&s->time, x, u, p};
    double minors[3], *res_minors[1] = {minors}, *res_xdot[1] = {s->xdot}, *res_y[1] = {s->y};
    int i;
    if (s->computed) return ME_OK;
    if (call(s, plant_me_minors, arg_xp, res_minors)) return me_fail(s, function, "the minors failed");
    for (i = 0; i < 3; i++)
        if (!(minors[i] > s->v[VR_MINOR_TOL]))
            return me_fail(s, function, "M(q) is not positive definite at t = %.17g: leading minor %d = %g <= minor_tol = %g",
                           s->time, i + 1, minors[i], s->v[VR_MINOR_TOL]);
    if (call(s, plant_me_ode, arg_txup, res_xdot) || call(s, plant_me_output, arg_xp, res_y))
        return me_fail(s, function, "the model functions failed");
    for (i = 0; i < N_X; i++)
        if (!isfinite(s->xdot[i])) return me_fail(s, function, "the derivative x'[%d] = %g is not finite", i + 1, s->xdot[i]);
    memcpy(s->v + VR_EE, s->y + N_X, (N_Y - N_X) * sizeof(double));
    memcpy(s->v + VR_DER_QD, s->xdot + 3, 3 * sizeof(double));
    if (me_indicators(s, function, s->v + VR_Z, N_Z)) return ME_ERROR;
    s->computed = 1;
    return ME_OK;
}

int me_get(MeInstance *s, const char *function, const unsigned *vr, size_t n, double *value) {
    size_t i;
    if (n && (!vr || !value)) return me_fail(s, function, "vr or value is NULL for nvr = %zu", n);
    for (i = 0; i < n; i++) {
        if (vr[i] >= N_VARS) return me_fail(s, function, "value reference %u does not exist", vr[i]);
        if (vr[i] >= VR_EE && s->started && me_compute(s, function)) return ME_ERROR;
        value[i] = s->v[vr[i]];
    }
    return ME_OK;
}

int me_set(MeInstance *s, const char *function, const unsigned *vr, size_t n, const double *value) {
    size_t i;
    if (n && (!vr || !value)) return me_fail(s, function, "vr or value is NULL for nvr = %zu", n);
    for (i = 0; i < n; i++) {
        const int input = vr[i] >= VR_U && vr[i] < VR_U + N_U;
        if (vr[i] >= N_VARS) return me_fail(s, function, "value reference %u does not exist", vr[i]);
        if (vr[i] >= VR_EE) return me_fail(s, function, "value reference %u is an output or a local", vr[i]);
        if (!input && s->started)
            return me_fail(s, function, "value reference %u is a parameter or start value: set it before initialization ends", vr[i]);
        if (!isfinite(value[i])) return me_fail(s, function, "the value of %u is not finite", vr[i]);
    }
    for (i = 0; i < n; i++) s->v[vr[i]] = value[i];
    changed(s);
    return ME_OK;
}

/* row of an unknown in d[x'; y]/d[x; u]: der(qd) -> x'[3..5]; q, qd -> y[0..5]; ee -> y[6..11] (qd = x'[0..2]) */
static int row_of(unsigned vr) {
    if (vr >= VR_DER_QD && vr < VR_DER_QD + 3) return 3 + (int)(vr - VR_DER_QD);
    if (vr >= VR_X && vr < VR_X + N_X) return N_X + (int)(vr - VR_X);
    if (vr >= VR_EE && vr < VR_EE + 6) return 2 * N_X + (int)(vr - VR_EE);
    return -1;
}

static int col_of(unsigned vr) {
    if (vr >= VR_X && vr < VR_X + N_X) return (int)(vr - VR_X);
    if (vr >= VR_U && vr < VR_U + N_U) return N_X + (int)(vr - VR_U);
    return -1;
}

int me_directional(MeInstance *s, const char *function, const unsigned *unknown, size_t n_unknown,
                   const unsigned *known, size_t n_known, const double *seed, double *sensitivity) {
    size_t i, j;
    if ((n_unknown && (!unknown || !sensitivity)) || (n_known && (!known || !seed)))
        return me_fail(s, function, "an array is NULL");
    if (me_compute(s, function)) return ME_ERROR;
    if (!s->jac_computed) {
        const double *arg[4] = {&s->time, s->v + VR_X, s->v + VR_U, s->v + VR_P};
        double *res[1] = {s->jac};
        if (call(s, plant_me_jac, arg, res)) return me_fail(s, function, "the Jacobian failed");
        s->jac_computed = 1;
    }
    for (i = 0; i < n_unknown; i++) {
        const int row = row_of(unknown[i]);
        if (row < 0) return me_fail(s, function, "unknown %u is not a derivative or an output", unknown[i]);
        sensitivity[i] = 0;
        for (j = 0; j < n_known; j++) {
            const int col = col_of(known[j]);
            if (col < 0) return me_fail(s, function, "known %u is not a continuous state or an input", known[j]);
            sensitivity[i] += s->jac[col * N_ROWS + row] * seed[j];
        }
    }
    return ME_OK;
}

void me_set_time(MeInstance *s, double t) {
    s->time = t;
    changed(s);
}

int me_states(MeInstance *s, const char *function, double *x, size_t nx, int set) {
    if (!x || nx != N_X) return me_fail(s, function, "the states array is NULL or its size %zu is not 6", nx);
    if (set) {
        memcpy(s->v + VR_X, x, N_X * sizeof(double));
        changed(s);
    } else {
        memcpy(x, s->v + VR_X, N_X * sizeof(double));
    }
    return ME_OK;
}

int me_derivatives(MeInstance *s, const char *function, double *dx, size_t nx) {
    if (!dx || nx != N_X) return me_fail(s, function, "the derivatives array is NULL or its size %zu is not 6", nx);
    if (me_compute(s, function)) return ME_ERROR;
    memcpy(dx, s->xdot, N_X * sizeof(double));
    return ME_OK;
}

int me_indicators(MeInstance *s, const char *function, double *z, size_t nz) {
    const double *arg[2] = {s->v + VR_X, s->v + VR_P};
    double *res[1] = {z};
    if (!z || nz != N_Z) return me_fail(s, function, "the indicators array is NULL or its size %zu is not 6", nz);
    return call(s, plant_me_events, arg, res) ? me_fail(s, function, "the event indicators failed") : ME_OK;
}

int me_nominals(MeInstance *s, const char *function, double *nominal, size_t nx) {
    if (!nominal || nx != N_X) return me_fail(s, function, "the nominals array is NULL or its size %zu is not 6", nx);
    memcpy(nominal, NOMINAL, sizeof NOMINAL); /* the states' nominal attributes (vafts_me_model.h) */
    return ME_OK;
}
