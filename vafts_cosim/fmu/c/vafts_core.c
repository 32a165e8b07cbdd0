/* The FMI-version-independent core of the plant, controller and wall FMUs.
 *
 * It owns the calling-sequence state machine, variable access, lazy outputs, logging, stepping and
 * the FMU state (get/set/serialize, each restored state validated); the model behind it is
 * VAFTS_MODEL (model_*.c), its variables VAFTS_VARIABLES (generated vafts_model.h), and the API of
 * an FMI version is mapped onto it by vafts_fmi2.c or vafts_fmi3.c. Rules of FMI 2.0 cited below
 * are sections of the FMI 2.0.4 specification.
 *
 * Every illegal call (wrong state, NULL pointer, unknown value reference, bad value) returns
 * VAFTS_ERROR, says why through the logger callback and leaves the instance in the Error state, from
 * which a reset, setting an FMU state or freeing recover (FMI 2.0 section 2.1.3: "If one of the
 * functions returns fmi2Error, it can be tried to restart the simulation from a formerly stored
 * FMU state by calling fmi2SetFMUstate"). A call that fails changes nothing else.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "vafts_fmu.h"
#include "vafts_log.h"

static const Variable VARIABLES[VAFTS_NV] = {VAFTS_VARIABLES};

#define N_OUTPUTS (VAFTS_NV - VR_OUTPUT)
/* states in which outputs are computed on demand (elsewhere the last computed values are returned) */
#define COMPUTABLE (STATE_INITIALIZATION_MODE | STATE_STEP_COMPLETE | STATE_STEP_FAILED | STATE_TERMINATED)

#define SERIAL_MAGIC 0x56414654u /* "VAFT" */
#define SERIAL_VERSION 2u

/* Header of every FMU state, in memory and serialized: checked before anything else is read, so a
 * state of another FMU (or not a state at all, as far as 56 bytes tell) is refused. */
typedef struct {
    unsigned magic;
    unsigned version;
    unsigned data_size;
    char guid[44];
} StateHeader;

struct SavedState {
    StateHeader header;
    InstanceData d;
    Instance *owner; /* the instance that allocated it, whose list it is in */
    SavedState *next;
};

#define SERIAL_SIZE (sizeof(StateHeader) + sizeof(InstanceData))

static const char *state_name(State s) {
    switch (s) {
    case STATE_INSTANTIATED: return "instantiated";
    case STATE_INITIALIZATION_MODE: return "initializationMode";
    case STATE_STEP_COMPLETE: return "stepComplete";
    case STATE_STEP_FAILED: return "stepFailed";
    case STATE_STEP_CANCELED: return "stepCanceled";
    case STATE_TERMINATED: return "terminated";
    case STATE_ERROR: return "error";
    default: return "fatal";
    }
}

/* ---- logging ---------------------------------------------------------------------------------- */

/* "function: reason" (no prefix for a NULL function) to the importer's logger, formatted by vafts_log.h */
static void log_message(const Instance *inst, Status status, const char *category, const char *function,
                        const char *format, va_list ap) {
    char message[VAFTS_MESSAGE_SIZE];
    if (!inst->emit) return;
    vafts_format(message, function, format, ap);
    inst->emit(inst, status, category, message);
}

int vafts_fail(Instance *inst, const char *format, ...) {
    va_list ap;
    va_start(ap, format);
    if (!inst->capture) log_message(inst, VAFTS_ERROR, "logStatusError", NULL, format, ap);
    else if (!inst->reason[0]) vsnprintf(inst->reason, sizeof inst->reason, format, ap); /* the first reason */
    va_end(ap);
    return 1;
}

/* Collect the reason of the hooks called until release() (see Instance.reason). */
static void capture(Instance *inst) {
    inst->capture = 1;
    inst->reason[0] = '\0';
}

static int release(Instance *inst, int failed) {
    inst->capture = 0;
    return failed;
}

static void log_call(Instance *inst, const char *format, ...) {
    va_list ap;
    if (!inst->log_calls) return;
    va_start(ap, format);
    log_message(inst, VAFTS_OK, "logCalls", NULL, format, ap);
    va_end(ap);
}

Status vafts_error(Instance *inst, const char *function, const char *format, ...) {
    va_list ap;
    va_start(ap, format);
    log_message(inst, VAFTS_ERROR, "logStatusError", function, format, ap);
    va_end(ap);
    inst->d.state = STATE_ERROR;
    return VAFTS_ERROR;
}

/* FMI 2.0 section 2.1.3: with fmi2Discard "function logger was called in the FMU"; whether it shows
 * the message is the importer's choice (debug mode), so it is always called. */
Status vafts_discard(Instance *inst, const char *function, const char *format, ...) {
    va_list ap;
    va_start(ap, format);
    log_message(inst, VAFTS_DISCARD, "logStatusDiscard", function, format, ap);
    va_end(ap);
    return VAFTS_DISCARD;
}

int vafts_allowed(Instance *inst, const char *function, unsigned mask) {
    if (!inst) return 0; /* a NULL instance: nobody to log to; the caller returns VAFTS_ERROR */
    log_call(inst, "%s (state %s)", function, state_name(inst->d.state));
    if (inst->d.state & mask) return 1;
    vafts_error(inst, function, "not allowed in state %s", state_name(inst->d.state));
    return 0;
}

int vafts_call(Instance *inst, const CasadiFunction *fn, const double **arg, double **res) {
    if (fn->eval(arg, res, inst->iw, inst->w, 0) != 0) return vafts_fail(inst, "CasADi function %s failed", fn->name);
    return 0;
}

/* ---- values ----------------------------------------------------------------------------------- */

static void load_start_values(Instance *inst) {
    int i;
    memset(&inst->d, 0, sizeof inst->d);
    for (i = 0; i < VAFTS_NV; i++) inst->d.v[i] = VARIABLES[i].start;
    inst->d.state = STATE_INSTANTIATED;
}

/* 0 if `value` can be the value of variable vr (finite, in [min, max], integral for an Integer);
 * otherwise 1, with the reason in why[]. */
static int bad_value(int vr, double value, char *why, size_t size) {
    const Variable *var = &VARIABLES[vr];
    if (!isfinite(value)) snprintf(why, size, "value of %s is not finite (%g)", var->name, value);
    else if (value < var->min || value > var->max)
        snprintf(why, size, "value %g of %s is outside [%g, %g]", value, var->name, var->min, var->max);
    else if (var->type == VAR_INTEGER && value != floor(value))
        snprintf(why, size, "value %g of %s is not an integer", value, var->name);
    else return 0;
    return 1;
}

/* Recompute the outputs from the current state and inputs if anything changed since the last time.
 * They are written only when all are finite, so v[] never holds a non-finite output. */
static int compute_outputs(Instance *inst) {
    double y[N_OUTPUTS];
    int i;
    if (inst->d.state == STATE_INITIALIZATION_MODE && VAFTS_MODEL.start(inst)) return 1;
    if (VAFTS_MODEL.outputs(inst, y)) return 1;
    for (i = 0; i < N_OUTPUTS; i++)
        if (!isfinite(y[i]))
            return vafts_fail(inst, "output %s is not finite (%g)", VARIABLES[VR_OUTPUT + i].name, y[i]);
    memcpy(inst->d.v + VR_OUTPUT, y, sizeof y);
    inst->d.outputs_valid = 1;
    return 0;
}

/* Recompute the outputs if anything changed since the last time (a reason in inst->reason if not). */
static int update_outputs(Instance *inst) {
    if (inst->d.outputs_valid || !(inst->d.state & COMPUTABLE)) return 0;
    capture(inst);
    return release(inst, compute_outputs(inst));
}

/* Check a value reference for a getter/setter of `type`; fails `function` if it is invalid. */
static int valid_reference(Instance *inst, const char *function, unsigned vr, VarType type) {
    if (vr == VR_TIME && inst->time_variable && type == VAR_REAL) return 1;
    if (vr >= VAFTS_NV) {
        vafts_error(inst, function, "value reference %u does not exist (valid: 0..%d)", vr, VAFTS_NV - 1);
        return 0;
    }
    if (VARIABLES[vr].type != type) {
        vafts_error(inst, function, "variable %s (value reference %u) is not of this type", VARIABLES[vr].name, vr);
        return 0;
    }
    return 1;
}

/* states in which values may be read (FMI 2.0 section 4.2.4; in error "for debugging only") */
#define GETTABLE                                                                                                \
    (STATE_INITIALIZATION_MODE | STATE_STEP_COMPLETE | STATE_STEP_FAILED | STATE_STEP_CANCELED |              \
     STATE_TERMINATED | STATE_ERROR)
/* states in which inputs may be set (FMI 2.0 section 4.2.4); parameters only in `parameters_in` */
#define SETTABLE (STATE_INSTANTIATED | STATE_INITIALIZATION_MODE | STATE_STEP_COMPLETE)

Status vafts_get(Instance *inst, const char *function, const unsigned vr[], size_t nvr, VarType type, void *values) {
    size_t i;
    int outputs = 0;
    if (!vafts_allowed(inst, function, GETTABLE)) return VAFTS_ERROR;
    /* FMI 2.0 section 2.1.7: vr[] and value[] are arrays of nvr elements */
    if (nvr > 0 && (!vr || !values))
        return vafts_error(inst, function, "vr or value is NULL for nvr = %lu", (unsigned long)nvr);
    for (i = 0; i < nvr; i++) {
        if (!valid_reference(inst, function, vr[i], type)) return VAFTS_ERROR;
        outputs |= vr[i] < VAFTS_NV && VARIABLES[vr[i]].causality == CAUSALITY_OUTPUT;
    }
    if (outputs && update_outputs(inst))
        return vafts_error(inst, function, "cannot compute the outputs at t = %.17g: %s", inst->d.time, inst->reason);
    for (i = 0; i < nvr; i++) {
        if (vr[i] == VR_TIME) ((double *)values)[i] = inst->d.time; /* valid_reference: only with time_variable */
        else if (type == VAR_REAL) ((double *)values)[i] = inst->d.v[vr[i]];
        else ((int *)values)[i] = (int)inst->d.v[vr[i]]; /* integral and in [min, max] (bad_value) */
    }
    return VAFTS_OK;
}

/* All values are checked before any is written, so a refused call changes nothing (and the
 * outputs computed before it stay consistent with the inputs). */
Status vafts_set(Instance *inst, const char *function, const unsigned vr[], size_t nvr, VarType type,
                 const void *values, unsigned parameters_in) {
    size_t i;
    if (!vafts_allowed(inst, function, SETTABLE)) return VAFTS_ERROR;
    if (nvr > 0 && (!vr || !values))
        return vafts_error(inst, function, "vr or value is NULL for nvr = %lu", (unsigned long)nvr);
    for (i = 0; i < nvr; i++) {
        const Variable *var;
        char why[200];
        double value = type == VAR_REAL ? ((const double *)values)[i] : (double)((const int *)values)[i];
        if (!valid_reference(inst, function, vr[i], type)) return VAFTS_ERROR;
        if (vr[i] == VR_TIME) return vafts_error(inst, function, "time is the independent variable: only doStep moves it");
        var = &VARIABLES[vr[i]];
        if (var->causality == CAUSALITY_OUTPUT) return vafts_error(inst, function, "%s is an output", var->name);
        if (var->causality == CAUSALITY_PARAMETER && !(inst->d.state & parameters_in))
            return vafts_error(inst, function, "%s is a fixed parameter: set it before initialization mode ends",
                               var->name);
        if (bad_value((int)vr[i], value, why, sizeof why)) return vafts_error(inst, function, "%s", why);
    }
    for (i = 0; i < nvr; i++)
        inst->d.v[vr[i]] = type == VAR_REAL ? ((const double *)values)[i] : (double)((const int *)values)[i];
    if (nvr > 0) inst->d.outputs_valid = 0;
    return VAFTS_OK;
}

/* ---- creation, destruction, logging ----------------------------------------------------------- */

static void *allocate(Instance *inst, size_t n, size_t size) { return inst->allocate_memory(n ? n : 1, size); }

static void free_instance(Instance *inst) {
    void (*release)(void *) = inst->free_memory;
    while (inst->states) {
        SavedState *s = inst->states;
        inst->states = s->next;
        release(s);
    }
    release((void *)inst->arg);
    release(inst->res);
    release(inst->iw);
    release(inst->w);
    release(inst->instance_name);
    release(inst);
}

/* FMI 2.0 section 2.1.5: instanceName "must not be the null pointer and must be non-empty (at least
 * one character that is no white space)". */
static int blank(const char *s) {
    if (!s) return 1;
    for (; *s; s++)
        if (*s != ' ' && *s != '\t' && *s != '\n' && *s != '\r') return 0;
    return 1;
}

Instance *vafts_instantiate(const char *function, const char *name, const char *token, const char *refusal,
                            EmitFunction emit,
                            void (*logger)(void), void *environment, void *(*allocate_memory)(size_t, size_t),
                            void (*free_memory)(void *), int logging_on) {
    /* until the instance exists, messages go out through this one, named as the caller named it */
    Instance early, *inst;
    long long n_arg = 0, n_res = 0, n_iw = 0, n_w = 0;
    int i;
    memset(&early, 0, sizeof early);
    early.instance_name = (char *)(name ? name : "");
    early.emit = logger ? emit : NULL;
    early.logger = logger;
    early.environment = environment;
    if (refusal) {
        vafts_fail(&early, "%s: %s", function, refusal);
        return NULL;
    }
    if (!allocate_memory || !free_memory) {
        vafts_fail(&early, "%s: the memory callbacks must not be NULL", function);
        return NULL;
    }
    if (blank(name)) {
        vafts_fail(&early, "%s: the instance name must not be NULL or blank", function);
        return NULL;
    }
    if (!token || strcmp(token, VAFTS_GUID) != 0) {
        vafts_fail(&early, "%s: GUID/instantiation token '%s' does not match this FMU's %s", function,
                   token ? token : "(null)", VAFTS_GUID);
        return NULL;
    }
    inst = (Instance *)allocate_memory(1, sizeof(Instance));
    if (!inst) {
        vafts_fail(&early, "%s: out of memory", function);
        return NULL;
    }
    memset(inst, 0, sizeof *inst);
    inst->emit = early.emit;
    inst->logger = logger;
    inst->environment = environment;
    inst->allocate_memory = allocate_memory;
    inst->free_memory = free_memory;
    inst->log_calls = logging_on != 0;
    for (i = 0; i < VAFTS_MODEL.n_functions; i++) {
        long long a, r, iw, w;
        VAFTS_MODEL.functions[i].work(&a, &r, &iw, &w);
        n_arg = a > n_arg ? a : n_arg;
        n_res = r > n_res ? r : n_res;
        n_iw = iw > n_iw ? iw : n_iw;
        n_w = w > n_w ? w : n_w;
    }
    inst->instance_name = (char *)allocate(inst, strlen(name) + 1, 1);
    inst->arg = (const double **)allocate(inst, (size_t)n_arg, sizeof(double *));
    inst->res = (double **)allocate(inst, (size_t)n_res, sizeof(double *));
    inst->iw = (long long *)allocate(inst, (size_t)n_iw, sizeof(long long));
    inst->w = (double *)allocate(inst, (size_t)n_w, sizeof(double));
    if (!inst->instance_name || !inst->arg || !inst->res || !inst->iw || !inst->w) {
        vafts_fail(&early, "%s: out of memory", function);
        free_instance(inst);
        return NULL;
    }
    strcpy(inst->instance_name, name);
    load_start_values(inst);
    log_call(inst, "%s (%s, GUID %s)", function, VAFTS_MODEL_IDENTIFIER, VAFTS_GUID);
    return inst;
}

/* FMI 2.0 section 2.1.5: fmi2FreeInstance "frees all the allocated memory", FMU states included. */
void vafts_free_instance(Instance *inst, const char *function) {
    if (!vafts_allowed(inst, function, ANY_STATE_BUT_FATAL)) return;
    free_instance(inst);
}

static int known_category(const char *category) {
    return strcmp(category, "logCalls") == 0 || strcmp(category, "logStatusError") == 0 ||
           strcmp(category, "logStatusDiscard") == 0;
}

/* FMI 2.0 section 2.1.5: nCategories = 0 switches all categories; otherwise categories[] holds
 * nCategories names declared in <LogCategories>. Errors and discards are always reported. */
Status vafts_set_debug_logging(Instance *inst, const char *function, int on, size_t n, const char *const categories[]) {
    size_t i;
    if (!vafts_allowed(inst, function, ANY_STATE_BUT_FATAL)) return VAFTS_ERROR;
    if (n > 0 && !categories)
        return vafts_error(inst, function, "categories is NULL for nCategories = %lu", (unsigned long)n);
    for (i = 0; i < n; i++)
        if (!categories[i] || !known_category(categories[i]))
            return vafts_error(inst, function,
                               "unknown log category '%.80s' (valid: logStatusError, logStatusDiscard, logCalls)",
                               categories[i] ? categories[i] : "(null)");
    if (n == 0) inst->log_calls = on;
    for (i = 0; i < n; i++)
        if (strcmp(categories[i], "logCalls") == 0) inst->log_calls = on;
    return VAFTS_OK;
}

/* ---- initialization, termination, reset (FMI 2.0 section 2.1.6) ------------------------------- */

Status vafts_setup(Instance *inst, const char *function, double start_time, int stop_defined, double stop_time) {
    if (!vafts_allowed(inst, function, STATE_INSTANTIATED)) return VAFTS_ERROR;
    if (!isfinite(start_time)) return vafts_error(inst, function, "startTime %g is not finite", start_time);
    if (stop_defined && !(stop_time >= start_time))
        return vafts_error(inst, function, "stopTime %g is before startTime %g", stop_time, start_time);
    inst->d.start_time = start_time;
    inst->d.time = start_time;
    return VAFTS_OK;
}

Status vafts_enter_initialization(Instance *inst, const char *function) {
    if (!vafts_allowed(inst, function, STATE_INSTANTIATED)) return VAFTS_ERROR;
    inst->d.time = inst->d.start_time;
    inst->d.state = STATE_INITIALIZATION_MODE;
    inst->d.outputs_valid = 0;
    return VAFTS_OK;
}

/* 1 if every element of the internal state of `d` is finite; otherwise logs the first that is not. */
static int state_finite(Instance *inst, const InstanceData *d) {
    int i;
    for (i = 0; i < VAFTS_NX; i++)
        if (!isfinite(d->x[i])) {
            vafts_fail(inst, "internal state x[%d] is not finite (%g) at t = %.17g", i, d->x[i], d->time);
            return 0;
        }
    return 1;
}

Status vafts_exit_initialization(Instance *inst, const char *function) {
    if (!vafts_allowed(inst, function, STATE_INITIALIZATION_MODE)) return VAFTS_ERROR;
    capture(inst);
    if (release(inst, VAFTS_MODEL.start(inst) || !state_finite(inst, &inst->d)))
        return vafts_error(inst, function, "the start state is invalid: %s", inst->reason);
    inst->d.state = STATE_STEP_COMPLETE;
    inst->d.outputs_valid = 0;
    return VAFTS_OK;
}

Status vafts_terminate(Instance *inst, const char *function, unsigned allowed_in) {
    if (!vafts_allowed(inst, function, allowed_in)) return VAFTS_ERROR;
    inst->d.state = STATE_TERMINATED;
    return VAFTS_OK;
}

Status vafts_reset(Instance *inst, const char *function) {
    if (!vafts_allowed(inst, function, ANY_STATE_BUT_FATAL)) return VAFTS_ERROR;
    load_start_values(inst);
    return VAFTS_OK;
}

/* ---- stepping (FMI 2.0 section 4.2.2) --------------------------------------------------------- */

Status vafts_do_step(Instance *inst, const char *function, double t, double h, int keep_partial) {
    double x_before[VAFTS_NX], reached = t;
    StepResult result;
    if (!vafts_allowed(inst, function, STATE_STEP_COMPLETE)) return VAFTS_ERROR;
    if (!(h > 0) || !isfinite(h))
        return vafts_error(inst, function, "communicationStepSize must be finite and > 0, got %g", h);
    /* t is the FMU's time up to rounding: 1e-9 relative to the FMU's own clock (FMI 2.0 section 4.2.2:
     * currentCommunicationPoint handles "a potential mismatch" of the time representations) */
    if (!(fabs(t - inst->d.time) <= 1e-9 * (fabs(inst->d.time) > 1.0 ? fabs(inst->d.time) : 1.0)))
        return vafts_error(inst, function, "currentCommunicationPoint %.17g differs from the FMU time %.17g", t,
                           inst->d.time);
    /* the step must move the clock: t + h finite and, in doubles, after t */
    if (!isfinite(t + h) || !(t + h > t))
        return vafts_error(inst, function, "t + h = %.17g + %g is not a time after t (out of range or below its "
                           "resolution)", t, h);
    inst->d.time = t;
    memcpy(x_before, inst->d.x, sizeof x_before);
    capture(inst);
    result = VAFTS_MODEL.step(inst, h, &reached);
    release(inst, 0);
    switch (result) {
    case STEP_DONE:
        inst->d.time = t + h;
        inst->d.outputs_valid = 0;
        return VAFTS_OK;
    case STEP_PARTIAL:
        /* FMI 2.0 section 4.2.2: fmi2Discard "if the slave computed successfully only a subinterval of
         * the communication step"; the master may set a stored FMU state and retry with a smaller
         * step (section 4.2.4: state stepFailed). FMI 3.0 (fmi3DoStep): fmi3Discard "if the FMU is in
         * the same state as before the call". */
        inst->d.outputs_valid = 0;
        if (keep_partial) {
            inst->d.time = reached;
            inst->d.state = STATE_STEP_FAILED;
            return vafts_discard(inst, function,
                                 "step from t = %.17g over h = %g failed at t = %.17g, the state is kept there "
                                 "(fmi2LastSuccessfulTime): %s",
                                 t, h, reached, inst->reason);
        }
        memcpy(inst->d.x, x_before, sizeof x_before);
        return vafts_discard(inst, function,
                             "step from t = %.17g over h = %g failed at t = %.17g, the state is back at t: %s", t, h,
                             reached, inst->reason);
    default:
        memcpy(inst->d.x, x_before, sizeof x_before);
        return vafts_error(inst, function, "step from t = %.17g over h = %g refused: %s", t, h, inst->reason);
    }
}

/* ---- FMU state (FMI 2.0 section 2.1.8) -------------------------------------------------------- */

static void fill_header(StateHeader *h) {
    memset(h, 0, sizeof *h);
    h->magic = SERIAL_MAGIC;
    h->version = SERIAL_VERSION;
    h->data_size = (unsigned)sizeof(InstanceData);
    strncpy(h->guid, VAFTS_GUID, sizeof h->guid - 1);
}

static int header_ok(const StateHeader *h) {
    StateHeader mine;
    fill_header(&mine);
    return memcmp(h, &mine, sizeof mine) == 0;
}

/* Fails `function` unless `d` is data this FMU can be in: a live state, finite values within their
 * bounds, and (once started) a model state the model accepts. Serialized states come from files and
 * FMU state pointers from the importer, so neither is trusted. */
static int valid_data(Instance *inst, const char *function, const InstanceData *d) {
    int i, one_state = (d->state & ANY_STATE_BUT_FATAL) && !(d->state & (d->state - 1));
    const char *why = NULL;
    capture(inst);
    if (!one_state) why = "has no valid life-cycle state";
    else if (d->outputs_valid != 0 && d->outputs_valid != 1) why = "is corrupt (outputs flag)";
    else if (!isfinite(d->start_time) || !isfinite(d->time)) why = "has a time that is not finite";
    else if (!state_finite(inst, d) || ((d->state & STATE_STARTED) && VAFTS_MODEL.check(inst, d)))
        why = "is not a state this model can be in";
    release(inst, 0);
    if (why) {
        vafts_error(inst, function, "the FMU state %s%s%s", why, inst->reason[0] ? ": " : "", inst->reason);
        return 0;
    }
    for (i = 0; i < VAFTS_NV; i++) {
        char bad[200];
        int refused;
        if (VARIABLES[i].causality != CAUSALITY_OUTPUT) refused = bad_value(i, d->v[i], bad, sizeof bad);
        else if ((refused = !isfinite(d->v[i])))
            snprintf(bad, sizeof bad, "output %s is not finite (%g)", VARIABLES[i].name, d->v[i]);
        if (refused) {
            vafts_error(inst, function, "in the FMU state, %s", bad);
            return 0;
        }
    }
    return 1;
}

/* The FMU state behind an importer's pointer, or NULL (logged) if it is not one of this FMU's. */
static SavedState *as_state(Instance *inst, const char *function, const void *state) {
    if (!state) {
        vafts_error(inst, function, "the FMU state is NULL");
        return NULL;
    }
    if (!header_ok((const StateHeader *)state)) {
        vafts_error(inst, function, "the FMU state is not one of %s (GUID %s)", VAFTS_MODEL_IDENTIFIER, VAFTS_GUID);
        return NULL;
    }
    return (SavedState *)state;
}

/* *state to reuse (an FMU state of this FMU), or a new one in this instance's list (freed with it). */
static SavedState *target_state(Instance *inst, const char *function, void **state) {
    SavedState *s;
    if (!state) {
        vafts_error(inst, function, "the FMU state is NULL");
        return NULL;
    }
    if (*state) return as_state(inst, function, *state);
    if (!(s = (SavedState *)allocate(inst, 1, sizeof(SavedState)))) {
        vafts_error(inst, function, "out of memory");
        return NULL;
    }
    fill_header(&s->header);
    s->owner = inst;
    s->next = inst->states;
    inst->states = s;
    return s;
}

Status vafts_get_state(Instance *inst, const char *function, void **state) {
    SavedState *s;
    if (!vafts_allowed(inst, function, ANY_STATE_BUT_FATAL)) return VAFTS_ERROR;
    if (!(s = target_state(inst, function, state))) return VAFTS_ERROR;
    s->d = inst->d;
    *state = s;
    return VAFTS_OK;
}

Status vafts_set_state(Instance *inst, const char *function, const void *state) {
    const SavedState *s;
    if (!vafts_allowed(inst, function, ANY_STATE_BUT_FATAL)) return VAFTS_ERROR;
    if (!(s = as_state(inst, function, state)) || !valid_data(inst, function, &s->d)) return VAFTS_ERROR;
    inst->d = s->d;
    return VAFTS_OK;
}

/* FMI 2.0 section 2.1.8: fmi2FreeFMUstate frees *FMUstate and sets it to NULL; "if a null pointer is
 * provided, the call is ignored". */
Status vafts_free_state(Instance *inst, const char *function, void **state) {
    SavedState *s, **link;
    if (!vafts_allowed(inst, function, ANY_STATE_BUT_FATAL)) return VAFTS_ERROR;
    if (!state || !*state) return VAFTS_OK;
    if (!(s = as_state(inst, function, *state))) return VAFTS_ERROR;
    for (link = &s->owner->states; *link && *link != s; link = &(*link)->next) {
    }
    if (!*link) return vafts_error(inst, function, "the FMU state was already freed");
    *link = s->next;
    s->owner->free_memory(s);
    *state = NULL;
    return VAFTS_OK;
}

Status vafts_state_size(Instance *inst, const char *function, const void *state, size_t *size) {
    if (!vafts_allowed(inst, function, ANY_STATE_BUT_FATAL)) return VAFTS_ERROR;
    if (!size) return vafts_error(inst, function, "size is NULL");
    if (!as_state(inst, function, state)) return VAFTS_ERROR;
    *size = SERIAL_SIZE;
    return VAFTS_OK;
}

/* Serialized layout: the header, then the InstanceData of this platform (a copy, not portable). */
Status vafts_serialize(Instance *inst, const char *function, const void *state, unsigned char *bytes, size_t size) {
    const SavedState *s;
    if (!vafts_allowed(inst, function, ANY_STATE_BUT_FATAL)) return VAFTS_ERROR;
    if (!bytes) return vafts_error(inst, function, "the buffer is NULL");
    if (!(s = as_state(inst, function, state))) return VAFTS_ERROR;
    if (size < SERIAL_SIZE)
        return vafts_error(inst, function, "buffer of %lu bytes is too small (need %lu)", (unsigned long)size,
                           (unsigned long)SERIAL_SIZE);
    memcpy(bytes, &s->header, sizeof s->header);
    memcpy(bytes + sizeof s->header, &s->d, sizeof s->d);
    return VAFTS_OK;
}

Status vafts_deserialize(Instance *inst, const char *function, const unsigned char *bytes, size_t size, void **state) {
    StateHeader header;
    InstanceData d;
    SavedState *s;
    if (!vafts_allowed(inst, function, ANY_STATE_BUT_FATAL)) return VAFTS_ERROR;
    if (!bytes || !state) return vafts_error(inst, function, "the buffer or the FMU state pointer is NULL");
    if (size != SERIAL_SIZE)
        return vafts_error(inst, function, "serialized state has %lu bytes, expected %lu", (unsigned long)size,
                           (unsigned long)SERIAL_SIZE);
    memcpy(&header, bytes, sizeof header);
    if (!header_ok(&header))
        return vafts_error(inst, function, "serialized state is not from %s (GUID %s)", VAFTS_MODEL_IDENTIFIER,
                           VAFTS_GUID);
    memcpy(&d, bytes + sizeof header, sizeof d);
    if (!valid_data(inst, function, &d) || !(s = target_state(inst, function, state))) return VAFTS_ERROR;
    s->d = d;
    *state = s;
    return VAFTS_OK;
}
