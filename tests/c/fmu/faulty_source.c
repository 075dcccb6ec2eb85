/* faulty_source: a failing sensor, as an FMI 2.0 Co-Simulation FMU (the variables are declared
 * in faulty_source.modelDescription.xml next to this file).
 *
 *   y      = value            while time <  t_fail
 *   y      = NaN              once  time >= t_fail
 *   failed = (time >= t_fail)
 *
 * "time >= t_fail" tolerates 1e-9 * max(1, |t_fail|), so that a master's rounding of its
 * communication grid t0 + n h does not postpone the failure by a whole step. The failure
 * makes no call fail: the sensor goes on stepping and delivers NaN (with fmi2OK), and what an
 * importer or a downstream FMU does with that is what this FMU exists to test.
 *
 * The sensor has no state besides time: fmi2DoStep advances time and the outputs are
 * evaluated whenever they are read. All 44 FMI 2.0 functions are exported under their plain
 * names. Model Exchange and the optional Co-Simulation capabilities the model description does
 * not declare (input and output derivatives, asynchronous steps, FMU state, directional
 * derivatives) log an error and return fmi2Error. Calls out of the order of the standard's
 * state machine return fmi2Error, and so do unknown value references and NULL arrays.
 *
 * Compiled with -DFAULTY_SOURCE_WITHOUT_DO_STEP the binary does not export fmi2DoStep (an
 * FMU an importer must refuse at load time). Compiled with -DFAULTY_SOURCE_CRASH it calls
 * abort() in the step at which the sensor fails: an FMU that crashes its importer's process.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "unsupported.h"

#define GUID "{9d4c2b7e-3f1a-4e85-b6d0-5a8c1e2f7b93}"

/* Value references, as in the model description (unique across types). */
enum { VR_Y, VR_VALUE, VR_T_FAIL, N_REALS };
enum { VR_FAILED = 3 };

static const fmi2Real START[N_REALS] = {0, 0, 1.0};

typedef enum { INSTANTIATED, INIT_MODE, STEP_COMPLETE, TERMINATED } Mode;
static const char *const MODE_NAME[] = {"Instantiated", "Initialization Mode", "Step Complete",
                                        "Terminated"};
#define IN(mode) (1u << (mode))
#define ANY_MODE (IN(INSTANTIATED) | IN(INIT_MODE) | IN(STEP_COMPLETE) | IN(TERMINATED))
#define READABLE (IN(INIT_MODE) | IN(STEP_COMPLETE) | IN(TERMINATED))
#define WRITABLE (IN(INSTANTIATED) | IN(INIT_MODE) | IN(STEP_COMPLETE))
#define PARAMETER_WRITABLE (IN(INSTANTIATED) | IN(INIT_MODE))

/* Log categories of the model description; errors are logged whatever is enabled. */
#define LOG_EVENTS 1u
#define LOG_STATUS_ERROR 2u

typedef struct {
    fmi2Real v[N_REALS];
    fmi2Real time, stop_time;
    fmi2Boolean stop_time_defined, experiment_set;
    Mode mode;
    unsigned log_mask;
    char *name;
    fmi2CallbackLogger logger;
    fmi2ComponentEnvironment env;
} Instance;

#if defined(__GNUC__)
#define PRINTF_LIKE(f, a) __attribute__((format(printf, f, a)))
#else
#define PRINTF_LIKE(f, a)
#endif

/* Formats a message and hands it to the logger, which reads it as a printf format: a '%' in
 * the text (an instance name, say) is doubled. */
static void vlog(fmi2CallbackLogger logger, fmi2ComponentEnvironment env, fmi2String name,
                 fmi2Status status, fmi2String category, const char *fmt, va_list args) {
    char text[512], escaped[1024];
    size_t j = 0;
    if (!logger) return;
    vsnprintf(text, sizeof text, fmt, args);
    for (size_t i = 0; text[i] != '\0' && j + 2 < sizeof escaped; i++) {
        if (text[i] == '%') escaped[j++] = '%';
        escaped[j++] = text[i];
    }
    escaped[j] = '\0';
    logger(env, name, status, category, escaped);
}

PRINTF_LIKE(3, 4)
static void log_early(const fmi2CallbackFunctions *f, fmi2String name, const char *fmt, ...) {
    va_list args;
    va_start(args, fmt);
    vlog(f->logger, f->componentEnvironment, name ? name : "", fmi2Error, "logStatusError", fmt,
         args);
    va_end(args);
}

PRINTF_LIKE(2, 3)
static void log_error(const Instance *c, const char *fmt, ...) {
    va_list args;
    va_start(args, fmt);
    vlog(c->logger, c->env, c->name, fmi2Error, "logStatusError", fmt, args);
    va_end(args);
}

PRINTF_LIKE(2, 3)
static void log_event(const Instance *c, const char *fmt, ...) {
    va_list args;
    if (!(c->log_mask & LOG_EVENTS)) return;
    va_start(args, fmt);
    vlog(c->logger, c->env, c->name, fmi2OK, "logEvents", fmt, args);
    va_end(args);
}

/* The instance behind c if the call fn is allowed in its mode, else NULL (logged). */
static Instance *allowed(fmi2Component c, const char *fn, unsigned modes) {
    Instance *inst = (Instance *)c;
    if (!inst) return NULL;
    if (!(modes & IN(inst->mode))) {
        log_error(inst, "%s: not allowed in %s", fn, MODE_NAME[inst->mode]);
        return NULL;
    }
    return inst;
}

static int arrays_given(const Instance *c, const char *fn, size_t n, const void *a,
                        const void *b) {
    if (n > 0 && (!a || !b)) {
        log_error(c, "%s: NULL pointer where %zu values are expected", fn, n);
        return 0;
    }
    return 1;
}

static int has_failed(const Instance *c) {
    fmi2Real t_fail = c->v[VR_T_FAIL];
    fmi2Real tolerance = 1e-9 * (fabs(t_fail) > 1 ? fabs(t_fail) : 1);
    return c->time >= t_fail - tolerance;
}

static void compute_outputs(Instance *c) {
    c->v[VR_Y] = has_failed(c) ? (fmi2Real)NAN : c->v[VR_VALUE];
}

static void restart(Instance *c) {
    memcpy(c->v, START, sizeof START);
    c->time = c->stop_time = 0;
    c->stop_time_defined = c->experiment_set = fmi2False;
    c->mode = INSTANTIATED;
}

/* ---- Common functions ---- */

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
    Instance *inst = allowed(c, "fmi2SetDebugLogging", ANY_MODE);
    unsigned mask = nCategories == 0 ? (LOG_EVENTS | LOG_STATUS_ERROR) : 0;
    if (!inst || !arrays_given(inst, "fmi2SetDebugLogging", nCategories, categories, categories))
        return fmi2Error;
    for (size_t i = 0; i < nCategories; i++) {
        if (categories[i] && strcmp(categories[i], "logEvents") == 0) {
            mask |= LOG_EVENTS;
        } else if (categories[i] && strcmp(categories[i], "logStatusError") == 0) {
            mask |= LOG_STATUS_ERROR;
        } else {
            log_error(inst, "fmi2SetDebugLogging: unknown log category %s",
                      categories[i] ? categories[i] : "(NULL)");
            return fmi2Error;
        }
    }
    inst->log_mask = loggingOn ? (inst->log_mask | mask) : (inst->log_mask & ~mask);
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible,
                              fmi2Boolean loggingOn) {
    Instance *c;
    char *name;
    (void)fmuResourceLocation; /* no resources */
    (void)visible;             /* no user interface */
    if (!functions) return NULL;
    if (!instanceName || instanceName[0] == '\0') {
        log_early(functions, instanceName, "fmi2Instantiate: no instance name");
        return NULL;
    }
    if (fmuType != fmi2CoSimulation) {
        log_early(functions, instanceName,
                  "fmi2Instantiate: faulty_source supports Co-Simulation only");
        return NULL;
    }
    if (!fmuGUID || strcmp(fmuGUID, GUID) != 0) {
        log_early(functions, instanceName,
                  "fmi2Instantiate: GUID %s does not match this binary's %s",
                  fmuGUID ? fmuGUID : "(NULL)", GUID);
        return NULL;
    }
    c = calloc(1, sizeof *c);
    name = malloc(strlen(instanceName) + 1);
    if (!c || !name) {
        free(c);
        free(name);
        log_early(functions, instanceName, "fmi2Instantiate: out of memory");
        return NULL;
    }
    strcpy(name, instanceName);
    c->name = name;
    c->logger = functions->logger;
    c->env = functions->componentEnvironment;
    c->log_mask = loggingOn ? (LOG_EVENTS | LOG_STATUS_ERROR) : 0;
    restart(c);
    log_event(c, "fmi2Instantiate: Co-Simulation instance created");
    return c;
}

void fmi2FreeInstance(fmi2Component c) {
    Instance *inst = (Instance *)c;
    if (!inst) return;
    free(inst->name);
    free(inst);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined,
                               fmi2Real tolerance, fmi2Real startTime,
                               fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    Instance *inst = allowed(c, "fmi2SetupExperiment", IN(INSTANTIATED));
    (void)toleranceDefined; /* nothing is integrated */
    (void)tolerance;
    if (!inst) return fmi2Error;
    if (!isfinite(startTime)) {
        log_error(inst, "fmi2SetupExperiment: start time %g is not finite", startTime);
        return fmi2Error;
    }
    if (stopTimeDefined && !(stopTime >= startTime)) {
        log_error(inst, "fmi2SetupExperiment: stop time %g before start time %g", stopTime,
                  startTime);
        return fmi2Error;
    }
    inst->time = startTime;
    inst->stop_time = stopTime;
    inst->stop_time_defined = stopTimeDefined ? fmi2True : fmi2False;
    inst->experiment_set = fmi2True;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    Instance *inst = allowed(c, "fmi2EnterInitializationMode", IN(INSTANTIATED));
    if (!inst) return fmi2Error;
    if (!inst->experiment_set) {
        log_error(inst, "fmi2EnterInitializationMode: fmi2SetupExperiment was not called");
        return fmi2Error;
    }
    inst->mode = INIT_MODE;
    log_event(inst, "entered Initialization Mode at t = %g", inst->time);
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Instance *inst = allowed(c, "fmi2ExitInitializationMode", IN(INIT_MODE));
    if (!inst) return fmi2Error;
    inst->mode = STEP_COMPLETE;
    log_event(inst, "left Initialization Mode");
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) {
    Instance *inst = allowed(c, "fmi2Terminate", IN(STEP_COMPLETE));
    if (!inst) return fmi2Error;
    inst->mode = TERMINATED;
    log_event(inst, "terminated at t = %g", inst->time);
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
    Instance *inst = allowed(c, "fmi2Reset", ANY_MODE);
    if (!inst) return fmi2Error;
    restart(inst);
    log_event(inst, "reset");
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[]) {
    Instance *inst = allowed(c, "fmi2GetReal", READABLE);
    if (!inst || !arrays_given(inst, "fmi2GetReal", nvr, vr, value)) return fmi2Error;
    compute_outputs(inst);
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] >= N_REALS) {
            log_error(inst, "fmi2GetReal: no Real variable has value reference %u", vr[i]);
            return fmi2Error;
        }
        value[i] = inst->v[vr[i]];
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[]) {
    Instance *inst = allowed(c, "fmi2SetReal", WRITABLE);
    if (!inst || !arrays_given(inst, "fmi2SetReal", nvr, vr, value)) return fmi2Error;
    for (size_t i = 0; i < nvr; i++) { /* check all before changing any */
        if (vr[i] >= N_REALS) {
            log_error(inst, "fmi2SetReal: no Real variable has value reference %u", vr[i]);
            return fmi2Error;
        }
        if (vr[i] == VR_Y) {
            log_error(inst, "fmi2SetReal: output y cannot be set");
            return fmi2Error;
        }
        if (!(PARAMETER_WRITABLE & IN(inst->mode))) {
            log_error(inst, "fmi2SetReal: fixed parameter %u cannot be set after initialization",
                      vr[i]);
            return fmi2Error;
        }
        if (vr[i] == VR_T_FAIL && isnan(value[i])) {
            log_error(inst, "fmi2SetReal: t_fail must be a time, not NaN");
            return fmi2Error;
        }
    }
    for (size_t i = 0; i < nvr; i++) inst->v[vr[i]] = value[i];
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[]) {
    Instance *inst = allowed(c, "fmi2GetBoolean", READABLE);
    if (!inst || !arrays_given(inst, "fmi2GetBoolean", nvr, vr, value)) return fmi2Error;
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] != VR_FAILED) {
            log_error(inst, "fmi2GetBoolean: no Boolean variable has value reference %u", vr[i]);
            return fmi2Error;
        }
        value[i] = has_failed(inst) ? fmi2True : fmi2False;
    }
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[]) {
    Instance *inst = allowed(c, "fmi2SetBoolean", WRITABLE);
    if (!inst || !arrays_given(inst, "fmi2SetBoolean", nvr, vr, value)) return fmi2Error;
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] == VR_FAILED) {
            log_error(inst, "fmi2SetBoolean: output failed cannot be set");
        } else {
            log_error(inst, "fmi2SetBoolean: no Boolean variable has value reference %u", vr[i]);
        }
        return fmi2Error;
    }
    return fmi2OK;
}

/* Integer and String: the model has no such variable. */
static fmi2Status no_variables(fmi2Component c, const char *fn, unsigned modes,
                               const fmi2ValueReference vr[], size_t nvr, const void *value) {
    Instance *inst = allowed(c, fn, modes);
    if (!inst || !arrays_given(inst, fn, nvr, vr, value)) return fmi2Error;
    if (nvr > 0) {
        log_error(inst, "%s: no variable of this type has value reference %u", fn, vr[0]);
        return fmi2Error;
    }
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[]) {
    return no_variables(c, "fmi2GetInteger", READABLE, vr, nvr, value);
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         fmi2String value[]) {
    return no_variables(c, "fmi2GetString", READABLE, vr, nvr, value);
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[]) {
    return no_variables(c, "fmi2SetInteger", WRITABLE, vr, nvr, value);
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2String value[]) {
    return no_variables(c, "fmi2SetString", WRITABLE, vr, nvr, value);
}

/* ---- What this FMU does not support ---- */

fmi2Status fmu_unsupported(fmi2Component c, const char *fn) {
    if (c) log_error((Instance *)c, "%s is not supported by faulty_source", fn);
    return fmi2Error;
}

/* The state, directional-derivative, Model Exchange and optional Co-Simulation functions
 * are in unsupported.c. */

/* ---- Co-Simulation ---- */

#ifndef FAULTY_SOURCE_WITHOUT_DO_STEP
fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    Instance *inst = allowed(c, "fmi2DoStep", IN(STEP_COMPLETE));
    fmi2Real end = currentCommunicationPoint + communicationStepSize;
    int failed_before;
    (void)noSetFMUStatePriorToCurrentPoint; /* no FMU state to discard */
    if (!inst) return fmi2Error;
    if (!(communicationStepSize > 0)) {
        log_error(inst, "fmi2DoStep: step size %g is not positive", communicationStepSize);
        return fmi2Error;
    }
    /* The master's rounding of its own time grid is tolerated at the stop time. */
    if (inst->stop_time_defined &&
        end > inst->stop_time + 1e-9 * (inst->stop_time > 1 ? inst->stop_time : 1)) {
        log_error(inst, "fmi2DoStep: step to t = %.17g past the stop time %.17g", end,
                  inst->stop_time);
        return fmi2Error;
    }
    failed_before = has_failed(inst);
    inst->time = end;
#ifdef FAULTY_SOURCE_CRASH
    /* A sensor driver that brings its process down: what a campaign must survive. */
    if (has_failed(inst)) abort();
#endif
    if (!failed_before && has_failed(inst))
        log_event(inst, "the sensor failed at t = %g: y is NaN from now on", end);
    return fmi2OK;
}
#endif

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value) {
    (void)s, (void)value;
    if (!allowed(c, "fmi2GetStatus", IN(STEP_COMPLETE) | IN(TERMINATED))) return fmi2Error;
    return fmu_unsupported(c, "fmi2GetStatus (fmi2DoStep never returns fmi2Pending)");
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value) {
    Instance *inst = allowed(c, "fmi2GetRealStatus", IN(STEP_COMPLETE) | IN(TERMINATED));
    if (!inst || !arrays_given(inst, "fmi2GetRealStatus", 1, value, value)) return fmi2Error;
    if (s != fmi2LastSuccessfulTime) return fmu_unsupported(c, "fmi2GetRealStatus of this kind");
    *value = inst->time;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value) {
    (void)s, (void)value;
    if (!allowed(c, "fmi2GetIntegerStatus", IN(STEP_COMPLETE) | IN(TERMINATED)))
        return fmi2Error;
    return fmu_unsupported(c, "fmi2GetIntegerStatus (no Integer status kind)");
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value) {
    Instance *inst = allowed(c, "fmi2GetBooleanStatus", IN(STEP_COMPLETE) | IN(TERMINATED));
    if (!inst || !arrays_given(inst, "fmi2GetBooleanStatus", 1, value, value)) return fmi2Error;
    if (s != fmi2Terminated) return fmu_unsupported(c, "fmi2GetBooleanStatus of this kind");
    *value = fmi2False; /* the sensor never asks to stop: it delivers NaN */
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value) {
    (void)s, (void)value;
    if (!allowed(c, "fmi2GetStringStatus", IN(STEP_COMPLETE) | IN(TERMINATED)))
        return fmi2Error;
    return fmu_unsupported(c, "fmi2GetStringStatus (fmi2DoStep never returns fmi2Pending)");
}
