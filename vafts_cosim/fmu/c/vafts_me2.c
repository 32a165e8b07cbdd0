/* FMI 2.0 Model Exchange API of the plant (VaftsOmniPlantME) over the core of vafts_me_core.c (vafts_me.h):
 * the integrator is the importer's. Only the life cycle (instantiate, initialize, event and continuous-time
 * modes) and the FMI 2.0 names are here; there are no discrete states, no FMU states, no co-simulation. */
#include <string.h>

#include "fmi2Functions.h"
#include "vafts_me.h"

typedef struct {
    MeInstance core; /* first: an MeInstance * is the instance */
    fmi2CallbackFunctions cb;
    char name[128];
} Instance;

static void log_error(MeInstance *core, const char *message) {
    Instance *s = (Instance *)core;
    if (s->cb.logger) s->cb.logger(s->cb.componentEnvironment, s->name, fmi2Error, "logStatusError", "%s", message);
}

#define CORE(c) (&((Instance *)(c))->core)
#define STATUS(call) ((call) ? fmi2Error : fmi2OK)

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String resources,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible, fmi2Boolean logging) {
    Instance *s;
    (void)resources, (void)visible, (void)logging;
    if (!functions || !functions->allocateMemory || !functions->freeMemory || !name || !*name) return NULL;
    if (type != fmi2ModelExchange || !guid || strcmp(guid, ME_GUID) != 0) {
        if (functions->logger)
            functions->logger(functions->componentEnvironment, name, fmi2Error, "logStatusError", "fmi2Instantiate: %s",
                              type != fmi2ModelExchange ? "fmuType is not fmi2ModelExchange"
                                                        : "the GUID does not match this FMU's");
        return NULL;
    }
    if (!(s = functions->allocateMemory(1, sizeof(Instance)))) return NULL;
    s->cb = *functions;
    strncpy(s->name, name, sizeof s->name - 1);
    if (me_init(&s->core, log_error, "fmi2Instantiate")) {
        functions->freeMemory(s);
        return NULL;
    }
    return s;
}

void fmi2FreeInstance(fmi2Component c) {
    if (c) ((Instance *)c)->cb.freeMemory(c);
}

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String categories[]) {
    (void)on, (void)n, (void)categories;
    return c ? fmi2OK : fmi2Error;
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tolDefined, fmi2Real tol, fmi2Real t0,
                               fmi2Boolean stopDefined, fmi2Real stop) {
    (void)tolDefined, (void)tol, (void)stopDefined, (void)stop;
    if (!c) return fmi2Error;
    if (CORE(c)->started) return STATUS(me_fail(CORE(c), "fmi2SetupExperiment", "not allowed after initialization"));
    me_set_time(CORE(c), t0);
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) { return c ? fmi2OK : fmi2Error; }

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    if (!c) return fmi2Error;
    CORE(c)->started = 1;
    return STATUS(me_compute(CORE(c), "fmi2ExitInitializationMode"));
}

fmi2Status fmi2Terminate(fmi2Component c) { return c ? fmi2OK : fmi2Error; }

fmi2Status fmi2Reset(fmi2Component c) { return c ? STATUS(me_init(CORE(c), log_error, "fmi2Reset")) : fmi2Error; }

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real value[]) {
    return c ? STATUS(me_get(CORE(c), "fmi2GetReal", vr, n, value)) : fmi2Error;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real value[]) {
    return c ? STATUS(me_set(CORE(c), "fmi2SetReal", vr, n, value)) : fmi2Error;
}

#define NO_VARIABLES(fn, T)                                                                              \
    fmi2Status fn(fmi2Component c, const fmi2ValueReference vr[], size_t n, T value[]) {                  \
        (void)vr, (void)value;                                                                           \
        if (!c) return fmi2Error;                                                                        \
        return n ? STATUS(me_fail(CORE(c), #fn, "this FMU has no variables of this type")) : fmi2OK;     \
    }
NO_VARIABLES(fmi2GetInteger, fmi2Integer)
NO_VARIABLES(fmi2GetBoolean, fmi2Boolean)
NO_VARIABLES(fmi2GetString, fmi2String)
NO_VARIABLES(fmi2SetInteger, const fmi2Integer)
NO_VARIABLES(fmi2SetBoolean, const fmi2Boolean)
NO_VARIABLES(fmi2SetString, const fmi2String)

#define UNSUPPORTED(fn, ...)                                                                                 \
    fmi2Status fn(fmi2Component c, __VA_ARGS__) {                                                            \
        return c ? STATUS(me_fail(CORE(c), #fn, "not supported by this FMU (see the capability flags)")) : fmi2Error; \
    }
UNSUPPORTED(fmi2GetFMUstate, fmi2FMUstate *state)
UNSUPPORTED(fmi2SetFMUstate, fmi2FMUstate state)
UNSUPPORTED(fmi2FreeFMUstate, fmi2FMUstate *state)
UNSUPPORTED(fmi2SerializedFMUstateSize, fmi2FMUstate state, size_t *size)
UNSUPPORTED(fmi2SerializeFMUstate, fmi2FMUstate state, fmi2Byte bytes[], size_t size)
UNSUPPORTED(fmi2DeSerializeFMUstate, const fmi2Byte bytes[], size_t size, fmi2FMUstate *state)

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference unknown[], size_t n_unknown,
                                        const fmi2ValueReference known[], size_t n_known, const fmi2Real dv_known[],
                                        fmi2Real dv_unknown[]) {
    if (!c) return fmi2Error;
    return STATUS(me_directional(CORE(c), "fmi2GetDirectionalDerivative", unknown, n_unknown, known, n_known, dv_known,
                                 dv_unknown));
}

/* ---- Model Exchange ---- */

fmi2Status fmi2EnterEventMode(fmi2Component c) { return c ? fmi2OK : fmi2Error; }

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *info) {
    if (!c || !info) return fmi2Error;
    memset(info, 0, sizeof *info); /* no discrete states: an end stop's event only restarts the integration */
    return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) { return c ? fmi2OK : fmi2Error; }

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noSetPrior, fmi2Boolean *enterEventMode,
                                       fmi2Boolean *terminateSimulation) {
    (void)noSetPrior;
    if (!c || !enterEventMode || !terminateSimulation) return fmi2Error;
    *enterEventMode = *terminateSimulation = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time) {
    if (!c) return fmi2Error;
    me_set_time(CORE(c), time);
    return fmi2OK;
}

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx) {
    return c ? STATUS(me_states(CORE(c), "fmi2SetContinuousStates", (double *)x, nx, 1)) : fmi2Error;
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
    return c ? STATUS(me_states(CORE(c), "fmi2GetContinuousStates", x, nx, 0)) : fmi2Error;
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real nominal[], size_t nx) {
    return c ? STATUS(me_nominals(CORE(c), "fmi2GetNominalsOfContinuousStates", nominal, nx)) : fmi2Error;
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real dx[], size_t nx) {
    return c ? STATUS(me_derivatives(CORE(c), "fmi2GetDerivatives", dx, nx)) : fmi2Error;
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real z[], size_t nz) {
    return c ? STATUS(me_indicators(CORE(c), "fmi2GetEventIndicators", z, nz)) : fmi2Error;
}

/* ---- Co-Simulation: not this FMU's interface ---- */

UNSUPPORTED(fmi2SetRealInputDerivatives, const fmi2ValueReference vr[], size_t n, const fmi2Integer order[],
            const fmi2Real value[])
UNSUPPORTED(fmi2GetRealOutputDerivatives, const fmi2ValueReference vr[], size_t n, const fmi2Integer order[],
            fmi2Real value[])
UNSUPPORTED(fmi2DoStep, fmi2Real t, fmi2Real h, fmi2Boolean noSetPrior)
fmi2Status fmi2CancelStep(fmi2Component c) {
    return c ? STATUS(me_fail(CORE(c), "fmi2CancelStep", "not a co-simulation FMU")) : fmi2Error;
}
UNSUPPORTED(fmi2GetStatus, const fmi2StatusKind kind, fmi2Status *value)
UNSUPPORTED(fmi2GetRealStatus, const fmi2StatusKind kind, fmi2Real *value)
UNSUPPORTED(fmi2GetIntegerStatus, const fmi2StatusKind kind, fmi2Integer *value)
UNSUPPORTED(fmi2GetBooleanStatus, const fmi2StatusKind kind, fmi2Boolean *value)
UNSUPPORTED(fmi2GetStringStatus, const fmi2StatusKind kind, fmi2String *value)
