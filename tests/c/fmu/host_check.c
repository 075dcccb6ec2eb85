/* A C host of pd_attitude, linked against its shared library, for what the Rust and Python
 * importers cannot show: instantiation refusals, the component environment handed back to
 * the logger, '%' in messages, NULL arguments, atomic fmi2SetReal, the status functions, two
 * independent instances, and that every unsupported function logs and returns fmi2Error.
 *
 * usage: host_check GUID
 * Prints one line per check and exits with the number of failed checks.
 */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "fmi2Functions.h"

static int failures;
static int log_count;
static void *last_env;
static fmi2Status last_status;
static char last_category[64], last_message[512];

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list args;
    (void)name;
    va_start(args, message);
    vsnprintf(last_message, sizeof last_message, message, args);
    va_end(args);
    snprintf(last_category, sizeof last_category, "%s", category);
    last_env = env;
    last_status = status;
    log_count++;
}

static void check(int ok, const char *what) {
    printf("%s %s\n", ok ? "ok  " : "FAIL", what);
    if (!ok) failures++;
}

static char env_tag; /* its address is the component environment */
static const fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, &env_tag};

/* The call returned fmi2Error and logged exactly one error with our environment. */
static int logged_error(fmi2Status status, int logs_before) {
    return status == fmi2Error && log_count == logs_before + 1 && last_env == &env_tag &&
           last_status == fmi2Error && strcmp(last_category, "logStatusError") == 0;
}

int main(int argc, char **argv) {
    const char *guid = argc > 1 ? argv[1] : "";
    fmi2ValueReference vr[2] = {0, 6}; /* phi, delta_lat */
    fmi2Real x[2] = {0, 0}, t = -1;
    fmi2Boolean b = fmi2True;
    fmi2Integer i = 0;
    fmi2Status st = fmi2OK;
    fmi2FMUstate state = NULL;
    size_t size = 0;
    fmi2EventInfo info;
    int n;

    check(strcmp(fmi2GetVersion(), "2.0") == 0, "fmi2GetVersion is 2.0");
    check(strcmp(fmi2GetTypesPlatform(), "default") == 0, "fmi2GetTypesPlatform is default");
    check(!fmi2Instantiate("a", fmi2CoSimulation, guid, "", NULL, 0, 0), "no callbacks: NULL");
    n = log_count;
    check(!fmi2Instantiate("a", fmi2CoSimulation, "{wr%song}", "", &callbacks, 0, 0) &&
              log_count == n + 1 && last_env == &env_tag && strstr(last_message, "{wr%song}"),
          "wrong GUID: NULL, logged with the component environment, '%' kept");
    check(!fmi2Instantiate("a", fmi2ModelExchange, guid, "", &callbacks, 0, 0),
          "Model Exchange: NULL");
    check(!fmi2Instantiate(NULL, fmi2CoSimulation, guid, "", &callbacks, 0, 0),
          "no instance name: NULL");

    fmi2Component c = fmi2Instantiate("pd", fmi2CoSimulation, guid, "", &callbacks, 0, 0);
    fmi2Component d = fmi2Instantiate("other", fmi2CoSimulation, guid, "", &callbacks, 0, 0);
    check(c && d && c != d, "two instances");
    if (!c || !d) return failures;
    n = log_count;
    check(logged_error(fmi2DoStep(c, 0, 0.1, fmi2True), n), "fmi2DoStep before initialization");
    check(strstr(last_message, "Instantiated") != NULL, "the message names the mode");
    n = log_count;
    check(fmi2Reset(c) == fmi2OK && log_count == n, "fmi2Reset; no log with logging off");
    n = log_count;
    check(logged_error(fmi2EnterInitializationMode(c), n), "initialization before setup");
    check(logged_error(fmi2SetupExperiment(c, 0, 0, 1, 1, 0.5), n + 1), "stop before start");
    check(fmi2SetDebugLogging(c, 1, 1, (const fmi2String[]){"logEvents"}) == fmi2OK,
          "enable logEvents");
    n = log_count;
    check(logged_error(fmi2SetDebugLogging(c, 1, 1, (const fmi2String[]){"noSuch"}), n),
          "unknown log category");
    n = log_count;
    check(fmi2SetupExperiment(c, 0, 0, 0, 1, 1) == fmi2OK &&
              fmi2EnterInitializationMode(c) == fmi2OK && log_count == n + 1 &&
              last_status == fmi2OK && strcmp(last_category, "logEvents") == 0,
          "setup and initialization, the mode change logged");
    check(fmi2SetDebugLogging(c, 0, 0, NULL) == fmi2OK, "logging off");

    n = log_count;
    check(logged_error(fmi2GetReal(c, NULL, 1, x), n), "fmi2GetReal with a NULL array");
    check(fmi2GetReal(c, NULL, 0, NULL) == fmi2OK, "fmi2GetReal of nothing");
    x[0] = 0.25;
    x[1] = 1;
    n = log_count;
    check(logged_error(fmi2SetReal(c, vr, 2, x), n), "setting an output");
    check(fmi2GetReal(c, vr, 1, x) == fmi2OK && x[0] == 0, "a refused fmi2SetReal changes nothing");
    check(logged_error(fmi2SetInteger(c, vr, 1, (const fmi2Integer[]){1}), n + 1),
          "no Integer variables");
    check(fmi2SetBoolean(c, NULL, 0, NULL) == fmi2OK, "fmi2SetBoolean of nothing");
    x[0] = 0.25;
    check(fmi2SetReal(c, vr, 1, x) == fmi2OK && fmi2GetReal(c, vr, 2, x) == fmi2OK &&
              x[1] == 0.02 * (0 - 0.25),
          "direct feedthrough in Initialization Mode");
    check(fmi2ExitInitializationMode(c) == fmi2OK, "fmi2ExitInitializationMode");
    check(fmi2GetReal(d, vr, 1, x) != fmi2OK, "the other instance is still Instantiated");

    check(fmi2DoStep(c, 0, 0.5, fmi2True) == fmi2OK && fmi2DoStep(c, 0.5, 0.5, fmi2True) == fmi2OK,
          "two steps to the stop time");
    check(fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &t) == fmi2OK && t == 1.0,
          "fmi2LastSuccessfulTime");
    check(fmi2GetBooleanStatus(c, fmi2Terminated, &b) == fmi2OK && b == fmi2False,
          "fmi2Terminated is false");
    n = log_count;
    check(logged_error(fmi2DoStep(c, 1, 0.5, fmi2True), n), "a step past the stop time");
    check(logged_error(fmi2GetStatus(c, fmi2DoStepStatus, &st), n + 1), "fmi2GetStatus");
    check(logged_error(fmi2GetIntegerStatus(c, fmi2DoStepStatus, &i), n + 2),
          "fmi2GetIntegerStatus");
    n = log_count;
    check(logged_error(fmi2GetStringStatus(c, fmi2PendingStatus, &(fmi2String){NULL}), n),
          "fmi2GetStringStatus");

    /* Every unsupported function, on a valid instance: fmi2Error and one logged error. */
    n = log_count;
    int refused =
        (fmi2GetFMUstate(c, &state) == fmi2Error) + (fmi2SetFMUstate(c, state) == fmi2Error) +
        (fmi2FreeFMUstate(c, &state) == fmi2Error) +
        (fmi2SerializedFMUstateSize(c, state, &size) == fmi2Error) +
        (fmi2SerializeFMUstate(c, state, NULL, 0) == fmi2Error) +
        (fmi2DeSerializeFMUstate(c, NULL, 0, &state) == fmi2Error) +
        (fmi2GetDirectionalDerivative(c, vr, 1, vr, 1, x, x) == fmi2Error) +
        (fmi2EnterEventMode(c) == fmi2Error) + (fmi2NewDiscreteStates(c, &info) == fmi2Error) +
        (fmi2EnterContinuousTimeMode(c) == fmi2Error) +
        (fmi2CompletedIntegratorStep(c, 1, &b, &b) == fmi2Error) +
        (fmi2SetTime(c, 0) == fmi2Error) + (fmi2SetContinuousStates(c, x, 0) == fmi2Error) +
        (fmi2GetDerivatives(c, x, 0) == fmi2Error) +
        (fmi2GetEventIndicators(c, x, 0) == fmi2Error) +
        (fmi2GetContinuousStates(c, x, 0) == fmi2Error) +
        (fmi2GetNominalsOfContinuousStates(c, x, 0) == fmi2Error) +
        (fmi2SetRealInputDerivatives(c, vr, 1, (const fmi2Integer[]){1}, x) == fmi2Error) +
        (fmi2GetRealOutputDerivatives(c, vr, 1, (const fmi2Integer[]){1}, x) == fmi2Error) +
        (fmi2CancelStep(c) == fmi2Error);
    check(refused == 20 && log_count == n + 20, "20 unsupported functions: fmi2Error, logged");
    check(strcmp(last_message, "fmi2CancelStep is not supported by pd_attitude") == 0,
          "the message is plain text");

    check(fmi2Terminate(c) == fmi2OK && fmi2GetReal(c, vr, 2, x) == fmi2OK,
          "fmi2Terminate, values still readable");
    n = log_count;
    check(logged_error(fmi2Terminate(c), n), "fmi2Terminate twice");
    check(fmi2DoStep(NULL, 0, 1, fmi2True) == fmi2Error && fmi2GetReal(NULL, vr, 1, x) == fmi2Error,
          "a NULL instance");
    fmi2FreeInstance(NULL);
    fmi2FreeInstance(c);
    fmi2FreeInstance(d);
    printf("%d failed\n", failures);
    return failures;
}
