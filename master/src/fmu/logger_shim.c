/* The importer side of FMI 2.0's variadic logger callback.
 *
 * cosim_fill_callbacks fills an fmi2CallbackFunctions (five pointers, in the standard's
 * order) with a logger that formats the FMU's printf-style message and passes the text,
 * with the instance name, status and category, to the non-variadic Rust function held in
 * the environment; memory callbacks are calloc and free.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*cosim_receive_fn)(void *user, const char *instance, int status, const char *category,
                                 const char *message);

/* What componentEnvironment points to (owned by Rust). */
typedef struct {
    cosim_receive_fn receive;
    void *user;
} cosim_environment;

/* fmi2CallbackFunctions, field for field. */
typedef struct {
    void (*logger)(void *, const char *, int, const char *, const char *, ...);
    void *(*allocate_memory)(size_t, size_t);
    void (*free_memory)(void *);
    void (*step_finished)(void *, int);
    void *component_environment;
} cosim_callbacks;

static void cosim_logger(void *env, const char *instance, int status, const char *category, const char *message,
                         ...) {
    char text[4096];
    va_list args;
    cosim_environment *e = (cosim_environment *)env;
    if (!e || !e->receive) return;
    va_start(args, message);
    if (message) {
        vsnprintf(text, sizeof text, message, args);
    } else {
        text[0] = '\0';
    }
    va_end(args);
    e->receive(e->user, instance ? instance : "", status, category ? category : "", text);
}

void cosim_fill_callbacks(cosim_callbacks *callbacks, cosim_environment *environment) {
    callbacks->logger = cosim_logger;
    callbacks->allocate_memory = calloc;
    callbacks->free_memory = free;
    callbacks->step_finished = NULL;
    callbacks->component_environment = environment;
}
