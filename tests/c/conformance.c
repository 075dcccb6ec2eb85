/* An independent FMI 2.0 importer, written in C against the official headers, that checks
 * an FMU's behaviour where the standard prescribes it: every symbol, the call-sequence state
 * machine, argument checks (NULL pointers, NaN, bounds, foreign handles), FMU state save,
 * restore and serialization bit for bit, two instances, reset, Discard and Model Exchange.
 *
 * usage: conformance BINARY GUID RESOURCE_URI name=vr...
 * The value references come from the model description (the Rust driver reads them).
 * Prints one line per check and exits with the number of failed checks.
 */
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2FunctionTypes.h"

/* ---- the FMU's functions ---- */
typedef struct {
    fmi2GetTypesPlatformTYPE *getTypesPlatform;
    fmi2GetVersionTYPE *getVersion;
    fmi2SetDebugLoggingTYPE *setDebugLogging;
    fmi2InstantiateTYPE *instantiate;
    fmi2FreeInstanceTYPE *freeInstance;
    fmi2SetupExperimentTYPE *setupExperiment;
    fmi2EnterInitializationModeTYPE *enterInit;
    fmi2ExitInitializationModeTYPE *exitInit;
    fmi2TerminateTYPE *terminate;
    fmi2ResetTYPE *reset;
    fmi2GetRealTYPE *getReal;
    fmi2GetIntegerTYPE *getInteger;
    fmi2GetBooleanTYPE *getBoolean;
    fmi2GetStringTYPE *getString;
    fmi2SetRealTYPE *setReal;
    fmi2SetIntegerTYPE *setInteger;
    fmi2SetBooleanTYPE *setBoolean;
    fmi2SetStringTYPE *setString;
    fmi2GetFMUstateTYPE *getFMUstate;
    fmi2SetFMUstateTYPE *setFMUstate;
    fmi2FreeFMUstateTYPE *freeFMUstate;
    fmi2SerializedFMUstateSizeTYPE *serializedSize;
    fmi2SerializeFMUstateTYPE *serialize;
    fmi2DeSerializeFMUstateTYPE *deserialize;
    fmi2GetDirectionalDerivativeTYPE *getDirectionalDerivative;
    fmi2EnterEventModeTYPE *enterEventMode;
    fmi2NewDiscreteStatesTYPE *newDiscreteStates;
    fmi2EnterContinuousTimeModeTYPE *enterContinuousTimeMode;
    fmi2CompletedIntegratorStepTYPE *completedIntegratorStep;
    fmi2SetTimeTYPE *setTime;
    fmi2SetContinuousStatesTYPE *setContinuousStates;
    fmi2GetDerivativesTYPE *getDerivatives;
    fmi2GetEventIndicatorsTYPE *getEventIndicators;
    fmi2GetContinuousStatesTYPE *getContinuousStates;
    fmi2GetNominalsOfContinuousStatesTYPE *getNominals;
    fmi2SetRealInputDerivativesTYPE *setRealInputDerivatives;
    fmi2GetRealOutputDerivativesTYPE *getRealOutputDerivatives;
    fmi2DoStepTYPE *doStep;
    fmi2CancelStepTYPE *cancelStep;
    fmi2GetStatusTYPE *getStatus;
    fmi2GetRealStatusTYPE *getRealStatus;
    fmi2GetIntegerStatusTYPE *getIntegerStatus;
    fmi2GetBooleanStatusTYPE *getBooleanStatus;
    fmi2GetStringStatusTYPE *getStringStatus;
} Api;

static Api api;
static const char *GUID;
static const char *RESOURCES;
static int failures = 0;

/* ---- value references by name, from the command line ---- */
#define MAX_VARS 64
static const char *var_names[MAX_VARS];
static fmi2ValueReference var_refs[MAX_VARS];
static int n_vars = 0;

static fmi2ValueReference vr(const char *name) {
    for (int i = 0; i < n_vars; i++)
        if (strcmp(var_names[i], name) == 0) return var_refs[i];
    fprintf(stderr, "conformance: no value reference given for %s\n", name);
    exit(100);
}

/* ---- logger: records the last message and the environment it came with ---- */
typedef struct {
    int count;
    void *last_env;
    char last_name[128];
    char last_category[64];
    char last_message[1024];
    fmi2Status last_status;
    int saw_trim;
} LogRecord;
static LogRecord logrec;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    va_list ap;
    va_start(ap, message);
    logrec.count++;
    logrec.last_env = env;
    logrec.last_status = status;
    snprintf(logrec.last_name, sizeof logrec.last_name, "%s", name ? name : "");
    snprintf(logrec.last_category, sizeof logrec.last_category, "%s", category ? category : "");
    vsnprintf(logrec.last_message, sizeof logrec.last_message, message, ap);
    if (strcmp(logrec.last_category, "logTrim") == 0) logrec.saw_trim = 1;
    va_end(ap);
}

static int environment_token;
static fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, &environment_token};

/* ---- reporting ---- */
static void check(int ok, const char *what, const char *fmt, ...) {
    if (ok) {
        printf("ok - %s\n", what);
        return;
    }
    failures++;
    printf("FAIL - %s", what);
    if (fmt) {
        va_list ap;
        va_start(ap, fmt);
        printf(": ");
        vprintf(fmt, ap);
        va_end(ap);
    }
    printf(" (last log: %s)\n", logrec.last_message);
}

#define EXPECT(call, status, what) \
    do { \
        fmi2Status s_ = (call); \
        check(s_ == (status), what, "returned %d, expected %d", (int)s_, (int)(status)); \
    } while (0)

static int contains(const char *haystack, const char *needle) { return strstr(haystack, needle) != NULL; }

/* ---- helpers ---- */
static fmi2Component make(const char *name, fmi2Type type) {
    return api.instantiate(name, type, GUID, RESOURCES, &callbacks, fmi2False, fmi2False);
}

static fmi2Status set1(fmi2Component c, const char *name, double v) {
    fmi2ValueReference r = vr(name);
    return api.setReal(c, &r, 1, &v);
}

static double get1(fmi2Component c, const char *name) {
    fmi2ValueReference r = vr(name);
    double v = NAN;
    api.getReal(c, &r, 1, &v);
    return v;
}

/* An initialized Co-Simulation instance trimmed at `speed` with optional noise. */
static fmi2Component ready(const char *name, double speed, double w20, double noise, int seed) {
    fmi2Component c = make(name, fmi2CoSimulation);
    if (!c) return NULL;
    api.setupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
    set1(c, "trim_speed", speed);
    set1(c, "turbulence_W20", w20);
    set1(c, "sensor_noise", noise);
    fmi2ValueReference rs = vr("seed");
    fmi2Integer iseed = seed;
    api.setInteger(c, &rs, 1, &iseed);
    if (api.enterInit(c) != fmi2OK || api.exitInit(c) != fmi2OK) {
        api.freeInstance(c);
        return NULL;
    }
    return c;
}

#define N_OBS 6
static const char *observed[N_OBS] = {"phi", "q", "ax", "truth.u", "truth.r", "Omega"};

/* Steps n times of 0.02 s from time t, writing the observed outputs after each step. */
static int run(fmi2Component c, double t0, int n, double *out) {
    fmi2ValueReference refs[N_OBS];
    for (int i = 0; i < N_OBS; i++) refs[i] = vr(observed[i]);
    for (int k = 0; k < n; k++) {
        double lat = (k % 25 < 12) ? 0.01 : -0.01;
        set1(c, "delta_lat", lat);
        if (api.doStep(c, t0 + 0.02 * k, 0.02, fmi2True) != fmi2OK) return 0;
        if (api.getReal(c, refs, N_OBS, out + (size_t)k * N_OBS) != fmi2OK) return 0;
    }
    return 1;
}

/* ---- the checks ---- */
static void symbols_and_constants(void) {
    check(strcmp(api.getVersion(), "2.0") == 0, "fmi2GetVersion is \"2.0\"", "%s", api.getVersion());
    check(strcmp(api.getTypesPlatform(), "default") == 0, "fmi2GetTypesPlatform is \"default\"", NULL);
}

static void instantiate_refusals(void) {
    logrec.count = 0;
    fmi2Component c = api.instantiate("x", fmi2CoSimulation, "{not-the-guid}", RESOURCES, &callbacks, 0, 0);
    check(c == NULL, "a wrong GUID is refused", NULL);
    check(logrec.count > 0 && contains(logrec.last_message, "GUID"), "the refusal names the GUID", NULL);
    check(logrec.last_env == &environment_token, "the logger gets the importer's componentEnvironment", NULL);
    check(api.instantiate(NULL, fmi2CoSimulation, GUID, RESOURCES, &callbacks, 0, 0) == NULL,
          "a NULL instance name is refused", NULL);
    check(api.instantiate("", fmi2CoSimulation, GUID, RESOURCES, &callbacks, 0, 0) == NULL,
          "an empty instance name is refused", NULL);
    check(api.instantiate("x", (fmi2Type)7, GUID, RESOURCES, &callbacks, 0, 0) == NULL,
          "an invalid fmuType is refused", NULL);
    check(api.instantiate("x", fmi2CoSimulation, NULL, RESOURCES, &callbacks, 0, 0) == NULL,
          "a NULL GUID is refused", NULL);
    fmi2CallbackFunctions silent = {NULL, NULL, NULL, NULL, NULL};
    c = api.instantiate("quiet", fmi2CoSimulation, GUID, RESOURCES, &silent, 0, 0);
    check(c != NULL, "the logger is optional", NULL);
    if (c) {
        fmi2ValueReference r = vr("delta_lat");
        double nan = NAN;
        EXPECT(api.setReal(c, &r, 1, &nan), fmi2Error, "an error without a logger is still an error");
        api.freeInstance(c);
    }
    c = api.instantiate("uri", fmi2CoSimulation, GUID, "file:/tmp/some%20dir/resources", &callbacks, 0, 0);
    check(c != NULL, "a file:/ resource location is accepted", NULL);
    api.freeInstance(c);
}

static void call_sequence_co_simulation(void) {
    fmi2Component c = make("sequence", fmi2CoSimulation);
    check(c != NULL, "instantiate for Co-Simulation", NULL);
    if (!c) return;
    fmi2ValueReference r_phi = vr("phi");
    double v;
    logrec.count = 0;
    EXPECT(api.doStep(c, 0.0, 0.02, 1), fmi2Error, "fmi2DoStep before initialization is refused");
    check(contains(logrec.last_message, "illegal call sequence") && contains(logrec.last_message, "fmi2DoStep") &&
              contains(logrec.last_message, "instantiated"),
          "the refusal says illegal call sequence, names the function and the state", NULL);
    check(strcmp(logrec.last_category, "logStatusError") == 0 && logrec.last_status == fmi2Error,
          "refusals are logged as errors", "%s", logrec.last_category);
    check(strcmp(logrec.last_name, "sequence") == 0, "messages carry the instance name", NULL);
    EXPECT(api.getReal(c, &r_phi, 1, &v), fmi2Error, "fmi2GetReal before initialization is refused");
    EXPECT(api.exitInit(c), fmi2Error, "fmi2ExitInitializationMode before entering is refused");
    EXPECT(api.terminate(c), fmi2Error, "fmi2Terminate before initialization is refused");
    EXPECT(api.setTime(c, 0.0), fmi2Error, "a Model Exchange function on a CS instance is refused");
    EXPECT(api.cancelStep(c), fmi2Error, "fmi2CancelStep with no pending step is refused");
    EXPECT(api.setupExperiment(c, fmi2False, 0, 0.0, fmi2True, 100.0), fmi2OK, "fmi2SetupExperiment");
    EXPECT(set1(c, "trim_speed", 10.0), fmi2OK, "a fixed parameter can be set when instantiated");
    EXPECT(api.enterInit(c), fmi2OK, "fmi2EnterInitializationMode");
    EXPECT(api.enterInit(c), fmi2Error, "entering initialization twice is refused");
    EXPECT(api.setupExperiment(c, fmi2False, 0, 0.0, fmi2False, 0.0), fmi2Error,
           "fmi2SetupExperiment in initialization mode is refused");
    EXPECT(api.doStep(c, 0.0, 0.02, 1), fmi2Error, "fmi2DoStep in initialization mode is refused");
    fmi2ValueReference r_trim = vr("trim.theta");
    EXPECT(api.getReal(c, &r_trim, 1, &v), fmi2OK, "a calculated parameter can be read in initialization mode");
    check(v < -0.02 && v > -0.2, "the trim is computed on demand during initialization", "trim.theta = %g", v);
    EXPECT(api.exitInit(c), fmi2OK, "fmi2ExitInitializationMode");
    EXPECT(set1(c, "trim_speed", 0.0), fmi2Error, "a fixed parameter cannot be set after initialization");
    EXPECT(set1(c, "trim.theta", 0.0), fmi2Error, "a calculated parameter can never be set");
    EXPECT(set1(c, "phi", 0.0), fmi2Error, "an output can never be set");
    EXPECT(set1(c, "delta_lon", 0.01), fmi2OK, "an input can be set after initialization");
    EXPECT(api.doStep(c, 0.0, 0.02, 1), fmi2OK, "fmi2DoStep");
    EXPECT(api.doStep(c, 0.0, 0.02, 1), fmi2Error, "a communication point behind the FMU's time is refused");
    EXPECT(api.doStep(c, 0.02, 0.0, 1), fmi2Error, "a zero step is refused");
    EXPECT(api.doStep(c, 0.02, -0.02, 1), fmi2Error, "a negative step is refused");
    EXPECT(api.doStep(c, 0.02, 200.0, 1), fmi2Error, "a step beyond the stop time is refused");
    EXPECT(api.doStep(c, 0.02, NAN, 1), fmi2Error, "a NaN step is refused");
    EXPECT(api.doStep(c, 0.02, 0.03, 1), fmi2OK, "after refused steps the next valid step works");
    double t = 0;
    EXPECT(api.getRealStatus(c, fmi2LastSuccessfulTime, &t), fmi2OK, "fmi2GetRealStatus(LastSuccessfulTime)");
    check(fabs(t - 0.05) < 1e-12, "the last successful time is the end of the last step", "%g", t);
    fmi2Status st = fmi2Fatal;
    EXPECT(api.getStatus(c, fmi2DoStepStatus, &st), fmi2OK, "fmi2GetStatus(DoStepStatus)");
    check(st == fmi2OK, "the last step's status is OK", NULL);
    fmi2Boolean term = 1;
    EXPECT(api.getBooleanStatus(c, fmi2Terminated, &term), fmi2OK, "fmi2GetBooleanStatus(Terminated)");
    check(term == fmi2False, "a healthy FMU does not ask to terminate", NULL);
    fmi2Integer ist;
    EXPECT(api.getIntegerStatus(c, fmi2DoStepStatus, &ist), fmi2Error, "there is no Integer status");
    fmi2String sst;
    EXPECT(api.getStringStatus(c, fmi2PendingStatus, &sst), fmi2Error, "there is no pending status");
    EXPECT(api.getRealStatus(c, (fmi2StatusKind)9, &t), fmi2Error, "an invalid status kind is refused");
    EXPECT(api.setRealInputDerivatives(c, &r_phi, 0, NULL, NULL), fmi2Error,
           "input derivatives are refused (canInterpolateInputs=false)");
    EXPECT(api.getRealOutputDerivatives(c, &r_phi, 0, NULL, NULL), fmi2Error,
           "output derivatives are refused (maxOutputDerivativeOrder=0)");
    EXPECT(api.enterInit(c), fmi2Error, "re-entering initialization after it ended is refused");
    EXPECT(api.terminate(c), fmi2OK, "fmi2Terminate");
    EXPECT(api.doStep(c, 0.05, 0.02, 1), fmi2Error, "fmi2DoStep after termination is refused");
    EXPECT(api.getReal(c, &r_phi, 1, &v), fmi2OK, "outputs can be read after termination");
    EXPECT(set1(c, "delta_lon", 0.0), fmi2Error, "inputs cannot be set after termination");
    EXPECT(api.reset(c), fmi2OK, "fmi2Reset");
    EXPECT(api.getReal(c, &r_phi, 1, &v), fmi2Error, "after reset the instance is instantiated again");
    api.freeInstance(c);
}

static void error_state_and_recovery(void) {
    fmi2Component c = make("error", fmi2CoSimulation);
    if (!c) return;
    set1(c, "trim_speed", 25.0);
    set1(c, "P_eng_max", 1500.0);
    api.enterInit(c);
    EXPECT(api.exitInit(c), fmi2Error, "an impossible trim fails initialization");
    check(contains(logrec.last_message, "trim") && contains(logrec.last_message, "throttle"),
          "the message says why no trim exists", NULL);
    EXPECT(api.doStep(c, 0.0, 0.02, 1), fmi2Error, "nothing can step in the error state");
    EXPECT(api.reset(c), fmi2OK, "an instance in the error state can be reset");
    set1(c, "trim_speed", 10.0);
    EXPECT(api.enterInit(c), fmi2OK, "and initialized again");
    EXPECT(api.exitInit(c), fmi2OK, "with a possible trim");
    EXPECT(api.doStep(c, 0.0, 0.02, 1), fmi2OK, "and stepped");
    api.freeInstance(c);
}

static void bad_values(void) {
    fmi2Component c = ready("values", 0.0, 0.0, 0.0, 1);
    if (!c) return;
    double nan = NAN, inf = INFINITY;
    fmi2ValueReference r_lat = vr("delta_lat"), r_lon = vr("delta_lon");
    set1(c, "delta_lat", 0.01);
    EXPECT(api.setReal(c, &r_lat, 1, &nan), fmi2Error, "NaN is refused");
    EXPECT(api.setReal(c, &r_lat, 1, &inf), fmi2Error, "infinity is refused");
    check(get1(c, "delta_lat") == 0.01, "a refused value leaves the old one", "%g", get1(c, "delta_lat"));
    EXPECT(set1(c, "delta_lat", 1.0), fmi2Error, "a value above max is refused");
    check(contains(logrec.last_message, "max"), "the message names the bound", NULL);
    fmi2ValueReference both[2] = {r_lon, r_lat};
    double values[2] = {0.02, NAN};
    EXPECT(api.setReal(c, both, 2, values), fmi2Error, "a batch with one bad value is refused");
    check(get1(c, "delta_lon") == 0.0, "and nothing of it is applied", "%g", get1(c, "delta_lon"));
    fmi2ValueReference bogus = 999999;
    double one = 1.0;
    EXPECT(api.setReal(c, &bogus, 1, &one), fmi2Error, "an unknown value reference is refused");
    EXPECT(api.getReal(c, &bogus, 1, &one), fmi2Error, "reading an unknown value reference is refused");
    fmi2ValueReference r_seed = vr("seed");
    fmi2Integer neg = -5;
    EXPECT(api.setInteger(c, &r_seed, 1, &neg), fmi2Error, "an Integer below min is refused");
    fmi2String str;
    EXPECT(api.getString(c, &r_seed, 1, &str), fmi2Error, "a String read of a non-String is refused");
    EXPECT(api.doStep(c, 0.0, 0.02, 1), fmi2OK, "the instance still steps after refused sets");
    api.freeInstance(c);
}

static void null_and_foreign_pointers(void) {
    fmi2Component c = ready("pointers", 0.0, 0.0, 0.0, 1);
    if (!c) return;
    fmi2ValueReference r = vr("phi");
    double v;
    EXPECT(api.getReal(c, NULL, 1, &v), fmi2Error, "a NULL vr[] with nvr > 0 is refused");
    EXPECT(api.getReal(c, &r, 1, NULL), fmi2Error, "a NULL value[] with nvr > 0 is refused");
    EXPECT(api.getReal(c, NULL, 0, NULL), fmi2OK, "NULL arrays of length 0 are fine");
    EXPECT(api.setReal(c, NULL, 1, &v), fmi2Error, "fmi2SetReal with NULL vr[] is refused");
    EXPECT(api.doStep(NULL, 0.0, 0.02, 1), fmi2Error, "a NULL component is refused");
    double garbage[64] = {0};
    EXPECT(api.doStep((fmi2Component)garbage, 0.0, 0.02, 1), fmi2Error, "a foreign component pointer is refused");
    api.freeInstance(NULL);
    check(1, "fmi2FreeInstance(NULL) does nothing", NULL);
    EXPECT(api.getFMUstate(c, NULL), fmi2Error, "fmi2GetFMUstate with a NULL FMUstate* is refused");
    EXPECT(api.setFMUstate(c, garbage), fmi2Error, "an FMU state this instance did not issue is refused");
    fmi2FMUstate foreign = garbage;
    EXPECT(api.freeFMUstate(c, &foreign), fmi2Error, "freeing a foreign FMU state is refused");
    fmi2FMUstate none = NULL;
    EXPECT(api.freeFMUstate(c, &none), fmi2OK, "freeing a NULL FMU state does nothing");
    EXPECT(api.newDiscreteStates(c, NULL), fmi2Error, "ME functions on a CS instance are refused");
    const fmi2String unknown_category[1] = {"logNoSuchThing"};
    EXPECT(api.setDebugLogging(c, fmi2True, 1, unknown_category), fmi2Error, "an unknown log category is refused");
    EXPECT(api.setDebugLogging(c, fmi2True, 1, NULL), fmi2Error, "a NULL category list with n > 0 is refused");
    api.freeInstance(c);
}

#define N_STEPS 60
static void fmu_state_round_trip(void) {
    fmi2Component c = ready("state", 10.0, 7.6, 0.05, 3);
    check(c != NULL, "initialize with turbulence and sensor noise", NULL);
    if (!c) return;
    static double a[N_STEPS * N_OBS], b[N_STEPS * N_OBS], d[N_STEPS * N_OBS], e[N_STEPS * N_OBS];
    run(c, 0.0, 50, a);
    fmi2FMUstate s = NULL;
    EXPECT(api.getFMUstate(c, &s), fmi2OK, "fmi2GetFMUstate");
    check(run(c, 1.0, N_STEPS, a), "step on from the saved state", NULL);
    EXPECT(api.setFMUstate(c, s), fmi2OK, "fmi2SetFMUstate");
    check(run(c, 1.0, N_STEPS, b), "step again from the restored state", NULL);
    check(memcmp(a, b, sizeof a) == 0, "restoring a state repeats the outputs bit for bit (noise and gusts included)",
          NULL);
    size_t size = 0;
    EXPECT(api.serializedSize(c, s, &size), fmi2OK, "fmi2SerializedFMUstateSize");
    fmi2Byte *bytes = malloc(size);
    EXPECT(api.serialize(c, s, bytes, size - 1), fmi2Error, "a buffer one byte short is refused");
    EXPECT(api.serialize(c, s, bytes, size), fmi2OK, "fmi2SerializeFMUstate");
    EXPECT(api.getFMUstate(c, &s), fmi2OK, "fmi2GetFMUstate into an existing state overwrites it");
    EXPECT(api.freeFMUstate(c, &s), fmi2OK, "fmi2FreeFMUstate");
    check(s == NULL, "fmi2FreeFMUstate sets the handle to NULL", NULL);
    fmi2FMUstate t = NULL;
    EXPECT(api.deserialize(c, bytes, size, &t), fmi2OK, "fmi2DeSerializeFMUstate");
    EXPECT(api.setFMUstate(c, t), fmi2OK, "set the deserialized state");
    check(run(c, 1.0, N_STEPS, d) && memcmp(a, d, sizeof a) == 0, "a serialized state repeats the outputs bit for bit",
          NULL);
    fmi2Component other = ready("other", 0.0, 0.0, 0.0, 9);
    fmi2FMUstate u = NULL;
    EXPECT(api.deserialize(other, bytes, size, &u), fmi2OK, "another instance deserializes the state");
    EXPECT(api.setFMUstate(other, u), fmi2OK, "and takes it");
    check(run(other, 1.0, N_STEPS, e) && memcmp(a, e, sizeof a) == 0,
          "and then continues exactly like the instance that saved it", NULL);
    bytes[0] ^= 0x5a;
    fmi2FMUstate w = NULL;
    EXPECT(api.deserialize(c, bytes, size, &w), fmi2Error, "corrupt serialized bytes are refused");
    bytes[0] ^= 0x5a;
    EXPECT(api.deserialize(c, bytes, size / 2, &w), fmi2Error, "truncated serialized bytes are refused");
    EXPECT(api.setFMUstate(other, t), fmi2Error, "a state issued by another instance is refused");
    free(bytes);
    api.freeFMUstate(c, &t);
    api.freeInstance(other);
    /* u is freed with its instance */
    api.freeInstance(c);
}

static void two_instances_and_reset(void) {
    static double solo[N_STEPS * N_OBS], mixed[N_STEPS * N_OBS], again[N_STEPS * N_OBS];
    fmi2Component a = ready("alone", 0.0, 7.6, 0.05, 5);
    run(a, 0.0, N_STEPS, solo);
    api.freeInstance(a);
    fmi2Component x = ready("x", 0.0, 7.6, 0.05, 5);
    fmi2Component y = ready("y", 20.0, 15.3, 0.05, 6);
    check(x && y, "two instances initialize side by side", NULL);
    if (!x || !y) return;
    fmi2ValueReference refs[N_OBS];
    for (int i = 0; i < N_OBS; i++) refs[i] = vr(observed[i]);
    int ok = 1;
    for (int k = 0; k < N_STEPS; k++) {
        set1(x, "delta_lat", (k % 25 < 12) ? 0.01 : -0.01);
        set1(y, "delta_lon", 0.005);
        ok &= api.doStep(y, 0.02 * k, 0.02, 1) == fmi2OK;
        ok &= api.doStep(x, 0.02 * k, 0.02, 1) == fmi2OK;
        ok &= api.getReal(x, refs, N_OBS, mixed + (size_t)k * N_OBS) == fmi2OK;
    }
    check(ok, "both step", NULL);
    check(memcmp(solo, mixed, sizeof solo) == 0, "an instance stepping beside another gives its solo result bit for bit",
          NULL);
    check(fabs(get1(y, "truth.u") - 19.25) < 1.0, "the other instance flies its own condition", "u = %g",
          get1(y, "truth.u"));
    api.freeInstance(y);
    /* FMPy's parameter sweeps reuse one instance through fmi2Reset */
    EXPECT(api.reset(x), fmi2OK, "reset after a run");
    api.setupExperiment(x, fmi2False, 0.0, 0.0, fmi2False, 0.0);
    set1(x, "turbulence_W20", 7.6);
    set1(x, "sensor_noise", 0.05);
    fmi2ValueReference rs = vr("seed");
    fmi2Integer seed = 5;
    api.setInteger(x, &rs, 1, &seed);
    api.enterInit(x);
    api.exitInit(x);
    run(x, 0.0, N_STEPS, again);
    check(memcmp(solo, again, sizeof solo) == 0, "a reset instance repeats a fresh one bit for bit", NULL);
    api.freeInstance(x);
}

static void discard_at_the_euler_singularity(void) {
    fmi2Component c = ready("discard", 0.0, 0.0, 0.0, 1);
    if (!c) return;
    /* full back cyclic, with the lateral cyclic that cancels the hover roll, pitches the
       helicopter straight up into the Euler-angle singularity within a second */
    set1(c, "delta_lon", 0.3);
    set1(c, "delta_lat", -0.035);
    double t = 0.0;
    fmi2Status s = fmi2OK;
    while (t < 20.0 && (s = api.doStep(c, t, 0.02, 1)) == fmi2OK) t += 0.02;
    check(s == fmi2Discard, "a step the model cannot continue returns fmi2Discard", "status %d at t = %g", (int)s, t);
    check(contains(logrec.last_message, "Euler") && contains(logrec.last_message, "fmi2DoStep"),
          "the message names the call and says why", NULL);
    check(logrec.last_status == fmi2Discard, "the message is logged with status fmi2Discard", NULL);
    fmi2Boolean term = 0;
    EXPECT(api.getBooleanStatus(c, fmi2Terminated, &term), fmi2OK, "fmi2GetBooleanStatus after a discard");
    check(term == fmi2True, "the FMU asks to terminate", NULL);
    double last = -1;
    api.getRealStatus(c, fmi2LastSuccessfulTime, &last);
    check(fabs(last - t) < 1e-12, "the last successful time is the start of the failed step", "%g vs %g", last, t);
    double omega = get1(c, "Omega");
    check(omega == omega && omega > 0.0, "the state before the failed step is kept (no NaN)", "Omega = %g", omega);
    EXPECT(api.doStep(c, t, 0.02, 1), fmi2Error, "no step after a discard");
    EXPECT(api.terminate(c), fmi2OK, "fmi2Terminate after a discard");
    api.freeInstance(c);
}

static void model_exchange(void) {
    fmi2Component c = make("me", fmi2ModelExchange);
    check(c != NULL, "instantiate for Model Exchange", NULL);
    if (!c) return;
    api.setupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
    const fmi2String trim_category[1] = {"logTrim"};
    logrec.saw_trim = 0;
    EXPECT(api.setDebugLogging(c, fmi2True, 1, trim_category), fmi2OK, "enable the logTrim category");
    api.enterInit(c);
    EXPECT(api.exitInit(c), fmi2OK, "fmi2ExitInitializationMode (ME)");
    check(logrec.saw_trim, "enabled debug categories are logged", NULL);
    fmi2EventInfo info;
    memset(&info, 0xff, sizeof info);
    EXPECT(api.newDiscreteStates(c, &info), fmi2OK, "fmi2NewDiscreteStates");
    check(!info.newDiscreteStatesNeeded && !info.terminateSimulation && !info.nextEventTimeDefined,
          "no events", NULL);
    EXPECT(api.enterContinuousTimeMode(c), fmi2OK, "fmi2EnterContinuousTimeMode");
    double x[29], dx[29], nominal[29], z[1];
    EXPECT(api.getContinuousStates(c, x, 29), fmi2OK, "fmi2GetContinuousStates");
    EXPECT(api.getContinuousStates(c, x, 28), fmi2Error, "a wrong number of states is refused");
    EXPECT(api.getDerivatives(c, dx, 29), fmi2OK, "fmi2GetDerivatives");
    double worst = 0;
    for (int i = 0; i < 29; i++)
        if (fabs(dx[i]) > worst && i != 9 && i != 10 && i != 11) worst = fabs(dx[i]);
    check(worst < 1e-8, "the derivatives vanish at the trim", "largest %g", worst);
    EXPECT(api.getNominals(c, nominal, 29), fmi2OK, "fmi2GetNominalsOfContinuousStates");
    EXPECT(api.getEventIndicators(c, z, 0), fmi2OK, "fmi2GetEventIndicators with none");
    EXPECT(api.setTime(c, NAN), fmi2Error, "a NaN time is refused");
    EXPECT(api.setTime(c, 1.0), fmi2OK, "fmi2SetTime");
    x[0] += 1.0;
    EXPECT(api.setContinuousStates(c, x, 29), fmi2OK, "fmi2SetContinuousStates");
    check(get1(c, "truth.u") == x[0], "outputs follow the states set", NULL);
    x[1] = NAN;
    EXPECT(api.setContinuousStates(c, x, 29), fmi2Error, "a NaN state is refused");
    fmi2Boolean enter = 1, stop = 1;
    EXPECT(api.completedIntegratorStep(c, fmi2True, &enter, &stop), fmi2OK, "fmi2CompletedIntegratorStep");
    check(!enter && !stop, "no event and no stop after a step", NULL);
    EXPECT(api.completedIntegratorStep(c, fmi2True, NULL, &stop), fmi2Error, "NULL flags are refused");
    EXPECT(api.doStep(c, 0.0, 0.02, 1), fmi2Error, "fmi2DoStep on an ME instance is refused");
    EXPECT(set1(c, "trim_speed", 5.0), fmi2Error, "parameters cannot be set in continuous-time mode");
    EXPECT(api.enterEventMode(c), fmi2OK, "fmi2EnterEventMode");
    EXPECT(api.terminate(c), fmi2OK, "fmi2Terminate (ME)");
    api.freeInstance(c);
}

static void *load(const char *path) {
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        printf("FAIL - dlopen: %s\n", dlerror());
        exit(101);
    }
    int missing = 0;
#define LOAD(field, name) \
    do { \
        *(void **)(&api.field) = dlsym(h, name); \
        if (!api.field) { printf("FAIL - symbol %s missing\n", name); missing++; } \
    } while (0)
    LOAD(getTypesPlatform, "fmi2GetTypesPlatform");
    LOAD(getVersion, "fmi2GetVersion");
    LOAD(setDebugLogging, "fmi2SetDebugLogging");
    LOAD(instantiate, "fmi2Instantiate");
    LOAD(freeInstance, "fmi2FreeInstance");
    LOAD(setupExperiment, "fmi2SetupExperiment");
    LOAD(enterInit, "fmi2EnterInitializationMode");
    LOAD(exitInit, "fmi2ExitInitializationMode");
    LOAD(terminate, "fmi2Terminate");
    LOAD(reset, "fmi2Reset");
    LOAD(getReal, "fmi2GetReal");
    LOAD(getInteger, "fmi2GetInteger");
    LOAD(getBoolean, "fmi2GetBoolean");
    LOAD(getString, "fmi2GetString");
    LOAD(setReal, "fmi2SetReal");
    LOAD(setInteger, "fmi2SetInteger");
    LOAD(setBoolean, "fmi2SetBoolean");
    LOAD(setString, "fmi2SetString");
    LOAD(getFMUstate, "fmi2GetFMUstate");
    LOAD(setFMUstate, "fmi2SetFMUstate");
    LOAD(freeFMUstate, "fmi2FreeFMUstate");
    LOAD(serializedSize, "fmi2SerializedFMUstateSize");
    LOAD(serialize, "fmi2SerializeFMUstate");
    LOAD(deserialize, "fmi2DeSerializeFMUstate");
    LOAD(getDirectionalDerivative, "fmi2GetDirectionalDerivative");
    LOAD(enterEventMode, "fmi2EnterEventMode");
    LOAD(newDiscreteStates, "fmi2NewDiscreteStates");
    LOAD(enterContinuousTimeMode, "fmi2EnterContinuousTimeMode");
    LOAD(completedIntegratorStep, "fmi2CompletedIntegratorStep");
    LOAD(setTime, "fmi2SetTime");
    LOAD(setContinuousStates, "fmi2SetContinuousStates");
    LOAD(getDerivatives, "fmi2GetDerivatives");
    LOAD(getEventIndicators, "fmi2GetEventIndicators");
    LOAD(getContinuousStates, "fmi2GetContinuousStates");
    LOAD(getNominals, "fmi2GetNominalsOfContinuousStates");
    LOAD(setRealInputDerivatives, "fmi2SetRealInputDerivatives");
    LOAD(getRealOutputDerivatives, "fmi2GetRealOutputDerivatives");
    LOAD(doStep, "fmi2DoStep");
    LOAD(cancelStep, "fmi2CancelStep");
    LOAD(getStatus, "fmi2GetStatus");
    LOAD(getRealStatus, "fmi2GetRealStatus");
    LOAD(getIntegerStatus, "fmi2GetIntegerStatus");
    LOAD(getBooleanStatus, "fmi2GetBooleanStatus");
    LOAD(getStringStatus, "fmi2GetStringStatus");
    check(missing == 0, "all 44 FMI 2.0 functions resolve", "%d missing", missing);
    if (missing) exit(102);
    return h;
}

int main(int argc, char **argv) {
    if (argc < 4) {
        fprintf(stderr, "usage: conformance BINARY GUID RESOURCE_URI name=vr...\n");
        return 100;
    }
    GUID = argv[2];
    RESOURCES = argv[3];
    for (int i = 4; i < argc && n_vars < MAX_VARS; i++) {
        char *eq = strchr(argv[i], '=');
        if (!eq) continue;
        *eq = '\0';
        var_names[n_vars] = argv[i];
        var_refs[n_vars] = (fmi2ValueReference)strtoul(eq + 1, NULL, 10);
        n_vars++;
    }
    void *h = load(argv[1]);
    symbols_and_constants();
    instantiate_refusals();
    call_sequence_co_simulation();
    error_state_and_recovery();
    bad_values();
    null_and_foreign_pointers();
    fmu_state_round_trip();
    two_instances_and_reset();
    discard_at_the_euler_singularity();
    model_exchange();
    printf("%d failed\n", failures);
    dlclose(h);
    return failures;
}
