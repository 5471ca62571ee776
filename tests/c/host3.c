/*
 * A minimal FMI 3.0 co-simulation host in plain C, for the hydroservo FMU.
 *
 * Built by tests/python/test_c_host.py against the cbindgen header
 * hydroservo_fmi3.h, which includes the official fmi3Functions.h:
 *
 *   gcc -std=c11 -Wall -Wextra -pedantic -Werror -I<fmu>/include -I<fmpy>/c-code host3.c -ldl
 *
 * It loads the FMU binary with dlopen/dlsym into pointers of the official
 * fmi3...TYPE function types and runs, for
 *
 *   host3 <library.so> <token> <resourcePath> <vr_i_diff> <vr_y_spool> <vr_Q_A> <vr_p_A>
 *
 * a ServoValve co-simulation with eventModeUsed and earlyReturnAllowed:
 * Event Mode after initialisation (update, enter Step Mode), i_diff = 10 mA
 * from t = 0.1 s, 300 fmi3DoStep of 1 ms (an event asks for Event Mode and
 * is handled), one "step <t> <y_spool> <Q_A>" line per step (%.17g),
 * "dQdp <dQ_A/dp_A>" from fmi3GetDirectionalDerivative, a refused call
 * (a step from the wrong time) through the log callback, terminate, free,
 * "done".
 */

#define _POSIX_C_SOURCE 200809L

#include "hydroservo_fmi3.h"

#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void log_message(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                        fmi3String message)
{
    (void)env;
    printf("log [%d|%s] %s\n", (int)status, category ? category : "", message ? message : "");
    fflush(stdout);
}

#include "dl_load.h"

#define CHECK(call)                                                          \
    do {                                                                     \
        fmi3Status st_ = (call);                                             \
        if (st_ != fmi3OK) {                                                 \
            fprintf(stderr, "%s returned %d (line %d)\n", #call, (int)st_,   \
                    __LINE__);                                               \
            return 2;                                                        \
        }                                                                    \
    } while (0)

static int update_and_step(fmi3UpdateDiscreteStatesTYPE *update, fmi3EnterStepModeTYPE *step_mode,
                           fmi3Instance s)
{
    fmi3Boolean need = fmi3True, terminate = fmi3False, nominals = fmi3False, values = fmi3False,
                defined = fmi3False;
    fmi3Float64 next = 0.0;
    while (need) {
        CHECK(update(s, &need, &terminate, &nominals, &values, &defined, &next));
        if (terminate) {
            return 3;
        }
    }
    CHECK(step_mode(s));
    return 0;
}

int main(int argc, char **argv)
{
    fmi3GetVersionTYPE *getVersion;
    fmi3InstantiateCoSimulationTYPE *instantiate;
    fmi3FreeInstanceTYPE *freeInstance;
    fmi3EnterInitializationModeTYPE *enterInit;
    fmi3ExitInitializationModeTYPE *exitInit;
    fmi3UpdateDiscreteStatesTYPE *updateDiscreteStates;
    fmi3EnterStepModeTYPE *enterStepMode;
    fmi3EnterEventModeTYPE *enterEventMode;
    fmi3DoStepTYPE *doStep;
    fmi3GetFloat64TYPE *getFloat64;
    fmi3SetFloat64TYPE *setFloat64;
    fmi3GetDirectionalDerivativeTYPE *getDirectionalDerivative;
    fmi3TerminateTYPE *terminate;
    int ok = 1;

    if (argc != 8) {
        fprintf(stderr, "usage: %s lib.so token resourcePath vr_i vr_y vr_q vr_pa\n", argv[0]);
        return 1;
    }
    lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return 1;
    }
    LOAD(getVersion, fmi3GetVersion);
    LOAD(instantiate, fmi3InstantiateCoSimulation);
    LOAD(freeInstance, fmi3FreeInstance);
    LOAD(enterInit, fmi3EnterInitializationMode);
    LOAD(exitInit, fmi3ExitInitializationMode);
    LOAD(updateDiscreteStates, fmi3UpdateDiscreteStates);
    LOAD(enterStepMode, fmi3EnterStepMode);
    LOAD(enterEventMode, fmi3EnterEventMode);
    LOAD(doStep, fmi3DoStep);
    LOAD(getFloat64, fmi3GetFloat64);
    LOAD(setFloat64, fmi3SetFloat64);
    LOAD(getDirectionalDerivative, fmi3GetDirectionalDerivative);
    LOAD(terminate, fmi3Terminate);
    if (!ok) {
        return 1;
    }
    printf("version %s\n", getVersion());

    const fmi3ValueReference vr_i = (fmi3ValueReference)strtoul(argv[4], NULL, 10);
    const fmi3ValueReference vr_y = (fmi3ValueReference)strtoul(argv[5], NULL, 10);
    const fmi3ValueReference vr_q = (fmi3ValueReference)strtoul(argv[6], NULL, 10);
    const fmi3ValueReference vr_pa = (fmi3ValueReference)strtoul(argv[7], NULL, 10);

    fmi3Instance s = instantiate("chost3", argv[2], argv[3], fmi3False, fmi3False,
                                 fmi3True /* eventModeUsed */, fmi3True /* earlyReturnAllowed */,
                                 NULL, 0, NULL, log_message, NULL);
    if (!s) {
        fprintf(stderr, "instantiate failed\n");
        return 1;
    }
    CHECK(enterInit(s, fmi3False, 0.0, 0.0, fmi3False, 0.0));
    CHECK(exitInit(s));
    if (update_and_step(updateDiscreteStates, enterStepMode, s)) {
        return 2;
    }

    fmi3Float64 t = 0.0;
    const fmi3Float64 h = 1e-3;
    int events = 0;
    for (int k = 0; k < 300; k++) {
        const fmi3Float64 target = (k + 1) * h;
        if (k == 100) { /* the step at t = 0.1 s, set once as a host sets a changed input */
            const fmi3Float64 i = 10e-3;
            CHECK(setFloat64(s, &vr_i, 1, &i, 1));
        }
        /* the communication step as fmpy makes it (k·h, h); after an early
           return, the rest of it from where the FMU stopped */
        fmi3Float64 from = k * h, size = h;
        for (;;) {
            fmi3Boolean event = fmi3False, stop = fmi3False, early = fmi3False;
            CHECK(doStep(s, from, size, fmi3True, &event, &stop, &early, &t));
            if (event) {
                events++;
                CHECK(enterEventMode(s));
                if (update_and_step(updateDiscreteStates, enterStepMode, s)) {
                    return 2;
                }
            }
            if (!early || t >= target - 1e-12) {
                break;
            }
            from = t;
            size = target - t;
        }
        fmi3Float64 y = 0.0, q = 0.0;
        CHECK(getFloat64(s, &vr_y, 1, &y, 1));
        CHECK(getFloat64(s, &vr_q, 1, &q, 1));
        printf("step %.17g %.17g %.17g\n", t, y, q);
    }
    printf("events %d\n", events);

    const fmi3Float64 seed = 1.0;
    fmi3Float64 dq = 0.0;
    CHECK(getDirectionalDerivative(s, &vr_q, 1, &vr_pa, 1, &seed, 1, &dq, 1));
    printf("dQdp %.17g\n", dq);

    /* a step from a time that is not the current one is refused, with the reason logged */
    {
        fmi3Boolean event = fmi3False, stop = fmi3False, early = fmi3False;
        fmi3Float64 last = 0.0;
        if (doStep(s, 1.0, h, fmi3True, &event, &stop, &early, &last) != fmi3Error) {
            fprintf(stderr, "a step from the wrong time was accepted\n");
            return 2;
        }
        /* FMI 3.0 §2.3.1: after an fmi3Error the instance is Terminated: even
           the valid next step is refused (fmi3Reset or fmi3FreeInstance remain) */
        if (doStep(s, t, h, fmi3True, &event, &stop, &early, &last) != fmi3Error) {
            fprintf(stderr, "the instance stepped on after an fmi3Error\n");
            return 2;
        }
    }
    freeInstance(s);
    dlclose(lib);
    printf("done\n");
    return 0;
}
