/* FMI 3.0 Model Exchange API of the plant (VaftsOmniPlantME) over the core of vafts_me_core.c (vafts_me.h).
 * The same model and life cycle as vafts_me2.c under the FMI 3.0 names; the six event indicators are also the
 * local variables event_indicator[1..6] that <EventIndicator> names. Every other FMI 3.0 function (other
 * variable types, FMU states, clocks, co-simulation, scheduled execution) is in the generated vafts_me3_stubs.c
 * and returns fmi3Error with a message. */
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"
#include "vafts_me.h"

typedef struct {
    MeInstance core; /* first: an MeInstance * is the instance */
    fmi3InstanceEnvironment env;
    fmi3LogMessageCallback log;
} Instance;

static void log_error(MeInstance *core, const char *message) {
    Instance *s = (Instance *)core;
    if (s->log) s->log(s->env, fmi3Error, "logStatusError", message);
}

/* used by the generated stubs */
fmi3Status vafts_me3_unsupported(fmi3Instance c, const char *function) {
    if (c) me_fail(&((Instance *)c)->core, function, "not supported by this FMU (see the capability flags)");
    return fmi3Error;
}

#define CORE(c) (&((Instance *)(c))->core)
#define STATUS(call) ((call) ? fmi3Error : fmi3OK)

const char *fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance c, fmi3Boolean on, size_t n, const fmi3String categories[]) {
    (void)on, (void)n, (void)categories;
    return c ? fmi3OK : fmi3Error;
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String name, fmi3String token, fmi3String resources, fmi3Boolean visible,
                                          fmi3Boolean logging, fmi3InstanceEnvironment env,
                                          fmi3LogMessageCallback logMessage) {
    Instance *s;
    (void)resources, (void)visible, (void)logging;
    if (!name || !*name) return NULL;
    if (!token || strcmp(token, ME_GUID) != 0) {
        if (logMessage) logMessage(env, fmi3Error, "logStatusError", "fmi3InstantiateModelExchange: the instantiation token does not match this FMU's");
        return NULL;
    }
    if (!(s = calloc(1, sizeof(Instance)))) return NULL;
    s->env = env;
    s->log = logMessage;
    if (me_init(&s->core, log_error, "fmi3InstantiateModelExchange")) {
        free(s);
        return NULL;
    }
    return s;
}

void fmi3FreeInstance(fmi3Instance c) { free(c); }

fmi3Status fmi3EnterInitializationMode(fmi3Instance c, fmi3Boolean tolDefined, fmi3Float64 tol, fmi3Float64 t0,
                                       fmi3Boolean stopDefined, fmi3Float64 stop) {
    (void)tolDefined, (void)tol, (void)stopDefined, (void)stop;
    if (!c) return fmi3Error;
    if (CORE(c)->started) return STATUS(me_fail(CORE(c), "fmi3EnterInitializationMode", "not allowed after initialization"));
    me_set_time(CORE(c), t0);
    return fmi3OK;
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance c) {
    if (!c) return fmi3Error;
    CORE(c)->started = 1;
    return STATUS(me_compute(CORE(c), "fmi3ExitInitializationMode"));
}

fmi3Status fmi3EnterEventMode(fmi3Instance c) { return c ? fmi3OK : fmi3Error; }
fmi3Status fmi3Terminate(fmi3Instance c) { return c ? fmi3OK : fmi3Error; }
fmi3Status fmi3Reset(fmi3Instance c) { return c ? STATUS(me_init(CORE(c), log_error, "fmi3Reset")) : fmi3Error; }

fmi3Status fmi3GetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t n, fmi3Float64 values[], size_t nValues) {
    if (!c) return fmi3Error;
    if (nValues != n) return STATUS(me_fail(CORE(c), "fmi3GetFloat64", "nValues %zu is not nvr %zu", nValues, n));
    return STATUS(me_get(CORE(c), "fmi3GetFloat64", vr, n, values));
}

fmi3Status fmi3SetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t n, const fmi3Float64 values[],
                          size_t nValues) {
    if (!c) return fmi3Error;
    if (nValues != n) return STATUS(me_fail(CORE(c), "fmi3SetFloat64", "nValues %zu is not nvr %zu", nValues, n));
    return STATUS(me_set(CORE(c), "fmi3SetFloat64", vr, n, values));
}

fmi3Status fmi3GetDirectionalDerivative(fmi3Instance c, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                        const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[],
                                        size_t nSeed, fmi3Float64 sensitivity[], size_t nSensitivity) {
    if (!c) return fmi3Error;
    if (nSeed != nKnowns || nSensitivity != nUnknowns)
        return STATUS(me_fail(CORE(c), "fmi3GetDirectionalDerivative", "nSeed or nSensitivity does not match"));
    return STATUS(me_directional(CORE(c), "fmi3GetDirectionalDerivative", unknowns, nUnknowns, knowns, nKnowns, seed,
                                 sensitivity));
}

fmi3Status fmi3UpdateDiscreteStates(fmi3Instance c, fmi3Boolean *needUpdate, fmi3Boolean *terminate,
                                    fmi3Boolean *nominalsChanged, fmi3Boolean *valuesChanged, fmi3Boolean *nextDefined,
                                    fmi3Float64 *next) {
    if (!c) return fmi3Error;
    /* no discrete states: an end stop's event only restarts the integration */
    if (needUpdate) *needUpdate = fmi3False;
    if (terminate) *terminate = fmi3False;
    if (nominalsChanged) *nominalsChanged = fmi3False;
    if (valuesChanged) *valuesChanged = fmi3False;
    if (nextDefined) *nextDefined = fmi3False;
    if (next) *next = 0.0;
    return fmi3OK;
}

fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance c) { return c ? fmi3OK : fmi3Error; }

fmi3Status fmi3CompletedIntegratorStep(fmi3Instance c, fmi3Boolean noSetPrior, fmi3Boolean *enterEventMode,
                                       fmi3Boolean *terminateSimulation) {
    (void)noSetPrior;
    if (!c || !enterEventMode || !terminateSimulation) return fmi3Error;
    *enterEventMode = *terminateSimulation = fmi3False;
    return fmi3OK;
}

fmi3Status fmi3SetTime(fmi3Instance c, fmi3Float64 time) {
    if (!c) return fmi3Error;
    me_set_time(CORE(c), time);
    return fmi3OK;
}

fmi3Status fmi3SetContinuousStates(fmi3Instance c, const fmi3Float64 x[], size_t nx) {
    return c ? STATUS(me_states(CORE(c), "fmi3SetContinuousStates", (double *)x, nx, 1)) : fmi3Error;
}

fmi3Status fmi3GetContinuousStates(fmi3Instance c, fmi3Float64 x[], size_t nx) {
    return c ? STATUS(me_states(CORE(c), "fmi3GetContinuousStates", x, nx, 0)) : fmi3Error;
}

fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance c, fmi3Float64 nominal[], size_t nx) {
    return c ? STATUS(me_nominals(CORE(c), "fmi3GetNominalsOfContinuousStates", nominal, nx)) : fmi3Error;
}

fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance c, fmi3Float64 dx[], size_t nx) {
    return c ? STATUS(me_derivatives(CORE(c), "fmi3GetContinuousStateDerivatives", dx, nx)) : fmi3Error;
}

fmi3Status fmi3GetEventIndicators(fmi3Instance c, fmi3Float64 z[], size_t nz) {
    return c ? STATUS(me_indicators(CORE(c), "fmi3GetEventIndicators", z, nz)) : fmi3Error;
}

fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance c, size_t *n) {
    if (!c || !n) return fmi3Error;
    *n = N_Z;
    return fmi3OK;
}

fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance c, size_t *n) {
    if (!c || !n) return fmi3Error;
    *n = N_X;
    return fmi3OK;
}
