/*
 * Instantiate / step / free, many times over, for memcheck:
 *
 *   loop_host <library.so> <n> <recording.rrd|-> (<guid> <vr_rerun_recording>)...
 *
 * Iteration k instantiates model k mod (number of guids), sets its
 * rerun_recording parameter to the recording path (unless "-"), runs setup,
 * initialisation, 20 steps of 1 ms, takes and frees an FMU state,
 * terminates and frees the instance; after n iterations the library is
 * closed. Prints "done <n>" at the end. Any non-OK status stops it with
 * exit code 2. Built by tests/python/test_c_host.py.
 */

#define _POSIX_C_SOURCE 200809L

#include "hydroservo_fmi2.h"

#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dl_load.h"

#define CHECK(call)                                                              \
    do {                                                                         \
        fmi2Status st_ = (call);                                                 \
        if (st_ != fmi2OK) {                                                     \
            fprintf(stderr, "iteration %d: %s returned %d\n", k, #call, (int)st_); \
            return 2;                                                            \
        }                                                                        \
    } while (0)

int main(int argc, char **argv)
{
    fmi2InstantiateTYPE *instantiate;
    fmi2FreeInstanceTYPE *freeInstance;
    fmi2SetupExperimentTYPE *setupExperiment;
    fmi2EnterInitializationModeTYPE *enterInit;
    fmi2ExitInitializationModeTYPE *exitInit;
    fmi2TerminateTYPE *terminate;
    fmi2SetStringTYPE *setString;
    fmi2GetFMUstateTYPE *getFMUstate;
    fmi2FreeFMUstateTYPE *freeFMUstate;
    fmi2DoStepTYPE *doStep;
    fmi2CallbackFunctions callbacks;
    int ok = 1, n, k, models, s;
    const char *recording;
    char name[32];

    if (argc < 6 || (argc - 4) % 2 != 0) {
        fprintf(stderr, "usage: %s <library.so> <n> <recording|-> (<guid> <vr_rerun_recording>)...\n",
                argv[0]);
        return 1;
    }
    n = atoi(argv[2]);
    recording = argv[3];
    models = (argc - 4) / 2;
    lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "dlopen %s: %s\n", argv[1], dlerror());
        return 1;
    }
    LOAD(instantiate, fmi2Instantiate);
    LOAD(freeInstance, fmi2FreeInstance);
    LOAD(setupExperiment, fmi2SetupExperiment);
    LOAD(enterInit, fmi2EnterInitializationMode);
    LOAD(exitInit, fmi2ExitInitializationMode);
    LOAD(terminate, fmi2Terminate);
    LOAD(setString, fmi2SetString);
    LOAD(getFMUstate, fmi2GetFMUstate);
    LOAD(freeFMUstate, fmi2FreeFMUstate);
    LOAD(doStep, fmi2DoStep);
    if (!ok)
        return 1;

    memset(&callbacks, 0, sizeof callbacks);
    for (k = 0; k < n; k++) {
        const char *guid = argv[4 + 2 * (k % models)];
        fmi2ValueReference vr_rec = (fmi2ValueReference)strtoul(argv[5 + 2 * (k % models)], NULL, 10);
        fmi2Component c;
        fmi2FMUstate state = NULL;
        snprintf(name, sizeof name, "loop%d", k);
        c = instantiate(name, fmi2CoSimulation, guid, "", &callbacks, fmi2False, fmi2False);
        if (!c) {
            fprintf(stderr, "iteration %d: fmi2Instantiate failed\n", k);
            return 2;
        }
        if (strcmp(recording, "-") != 0)
            CHECK(setString(c, &vr_rec, 1, &recording));
        CHECK(setupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0));
        CHECK(enterInit(c));
        CHECK(exitInit(c));
        for (s = 0; s < 20; s++)
            CHECK(doStep(c, s * 1e-3, 1e-3, fmi2True));
        CHECK(getFMUstate(c, &state));
        CHECK(freeFMUstate(c, &state));
        CHECK(terminate(c));
        freeInstance(c);
    }
    dlclose(lib);
    printf("done %d\n", n);
    return 0;
}
