/* Shared by the test FMUs of tests/c/fmu: unsupported.c defines the FMI 2.0 functions they
 * do not support, each returning what fmu_unsupported returns. */
#ifndef TEST_FMU_UNSUPPORTED_H
#define TEST_FMU_UNSUPPORTED_H

#include "fmi2Functions.h"

/* Defined by each FMU: logs "<fn> is not supported by <model>" on c (when not NULL) and
 * returns fmi2Error. Not exported (the FMUs are built with hidden visibility). */
fmi2Status fmu_unsupported(fmi2Component c, const char *fn);

#endif
