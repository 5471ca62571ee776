/*
 * A minimal FMI 2.0 co-simulation host in plain C, for the hydroservo FMU.
 *
 * Built two ways by tests/python/test_c_host.py:
 *
 *   gcc -std=c11 -Wall -Wextra -pedantic -Werror -I<fmpy>/c-code -I<fmu>/include \
 *       -DTYPECHECK -c host.c
 *       Compile-time check only: the cbindgen header hydroservo_fmi2.h is
 *       compiled together with the official fmi2Functions.h (which declares
 *       every function with its official fmi2...TYPE), and every exported
 *       function is assigned to a pointer of its official type. A prototype
 *       that differs from the standard is a compile error. Nothing is linked.
 *
 *   gcc -std=c11 -Wall -Wextra -pedantic -Werror -I... host.c -ldl
 *       The host: loads the FMU binary with dlopen/dlsym (so it is never
 *       linked against it) and runs a scenario:
 *         host <library.so> <guid> <resourceURI> <vr_i_diff> <vr_y_spool> <vr_Q_A>
 *       setup, init, i_diff = 10 mA from t = 0.1 s, 300 doSteps of 1 ms,
 *       prints one "step <t> <y_spool> <Q_A>" line per step and a final
 *       "final <y_spool> <Q_A>" line (%.17g), terminate, free.
 *
 * -DTYPECHECK_MUST_FAIL adds one deliberately wrong assignment (negative control).
 */

#define _POSIX_C_SOURCE 200809L

#include "hydroservo_fmi2.h"

#ifdef TYPECHECK

void hydroservo_typecheck(void);

void hydroservo_typecheck(void)
{
    /* common functions */
    fmi2GetTypesPlatformTYPE *p_gettypesplatform = fmi2GetTypesPlatform;
    fmi2GetVersionTYPE *p_getversion = fmi2GetVersion;
    fmi2SetDebugLoggingTYPE *p_setdebuglogging = fmi2SetDebugLogging;
    fmi2InstantiateTYPE *p_instantiate = fmi2Instantiate;
    fmi2FreeInstanceTYPE *p_freeinstance = fmi2FreeInstance;
    fmi2SetupExperimentTYPE *p_setupexperiment = fmi2SetupExperiment;
    fmi2EnterInitializationModeTYPE *p_enterinitializationmode = fmi2EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *p_exitinitializationmode = fmi2ExitInitializationMode;
    fmi2TerminateTYPE *p_terminate = fmi2Terminate;
    fmi2ResetTYPE *p_reset = fmi2Reset;
    fmi2GetRealTYPE *p_getreal = fmi2GetReal;
    fmi2GetIntegerTYPE *p_getinteger = fmi2GetInteger;
    fmi2GetBooleanTYPE *p_getboolean = fmi2GetBoolean;
    fmi2GetStringTYPE *p_getstring = fmi2GetString;
    fmi2SetRealTYPE *p_setreal = fmi2SetReal;
    fmi2SetIntegerTYPE *p_setinteger = fmi2SetInteger;
    fmi2SetBooleanTYPE *p_setboolean = fmi2SetBoolean;
    fmi2SetStringTYPE *p_setstring = fmi2SetString;
    fmi2GetFMUstateTYPE *p_getfmustate = fmi2GetFMUstate;
    fmi2SetFMUstateTYPE *p_setfmustate = fmi2SetFMUstate;
    fmi2FreeFMUstateTYPE *p_freefmustate = fmi2FreeFMUstate;
    fmi2SerializedFMUstateSizeTYPE *p_serializedfmustatesize = fmi2SerializedFMUstateSize;
    fmi2SerializeFMUstateTYPE *p_serializefmustate = fmi2SerializeFMUstate;
    fmi2DeSerializeFMUstateTYPE *p_deserializefmustate = fmi2DeSerializeFMUstate;
    fmi2GetDirectionalDerivativeTYPE *p_getdirectionalderivative = fmi2GetDirectionalDerivative;
    /* co-simulation functions */
    fmi2SetRealInputDerivativesTYPE *p_setrealinputderivatives = fmi2SetRealInputDerivatives;
    fmi2GetRealOutputDerivativesTYPE *p_getrealoutputderivatives = fmi2GetRealOutputDerivatives;
    fmi2DoStepTYPE *p_dostep = fmi2DoStep;
    fmi2CancelStepTYPE *p_cancelstep = fmi2CancelStep;
    fmi2GetStatusTYPE *p_getstatus = fmi2GetStatus;
    fmi2GetRealStatusTYPE *p_getrealstatus = fmi2GetRealStatus;
    fmi2GetIntegerStatusTYPE *p_getintegerstatus = fmi2GetIntegerStatus;
    fmi2GetBooleanStatusTYPE *p_getbooleanstatus = fmi2GetBooleanStatus;
    fmi2GetStringStatusTYPE *p_getstringstatus = fmi2GetStringStatus;
    /* Model Exchange functions */
    fmi2EnterEventModeTYPE *p_entereventmode = fmi2EnterEventMode;
    fmi2NewDiscreteStatesTYPE *p_newdiscretestates = fmi2NewDiscreteStates;
    fmi2EnterContinuousTimeModeTYPE *p_entercontinuoustimemode = fmi2EnterContinuousTimeMode;
    fmi2CompletedIntegratorStepTYPE *p_completedintegratorstep = fmi2CompletedIntegratorStep;
    fmi2SetTimeTYPE *p_settime = fmi2SetTime;
    fmi2SetContinuousStatesTYPE *p_setcontinuousstates = fmi2SetContinuousStates;
    fmi2GetDerivativesTYPE *p_getderivatives = fmi2GetDerivatives;
    fmi2GetEventIndicatorsTYPE *p_geteventindicators = fmi2GetEventIndicators;
    fmi2GetContinuousStatesTYPE *p_getcontinuousstates = fmi2GetContinuousStates;
    fmi2GetNominalsOfContinuousStatesTYPE *p_getnominalsofcontinuousstates = fmi2GetNominalsOfContinuousStates;
#ifdef TYPECHECK_MUST_FAIL
    /* negative control: SetReal takes const fmi2Real*, GetReal fmi2Real* */
    fmi2GetRealTYPE *p_wrong = fmi2SetReal;
    (void)p_wrong;
#endif

    (void)p_gettypesplatform;
    (void)p_getversion;
    (void)p_setdebuglogging;
    (void)p_instantiate;
    (void)p_freeinstance;
    (void)p_setupexperiment;
    (void)p_enterinitializationmode;
    (void)p_exitinitializationmode;
    (void)p_terminate;
    (void)p_reset;
    (void)p_getreal;
    (void)p_getinteger;
    (void)p_getboolean;
    (void)p_getstring;
    (void)p_setreal;
    (void)p_setinteger;
    (void)p_setboolean;
    (void)p_setstring;
    (void)p_getfmustate;
    (void)p_setfmustate;
    (void)p_freefmustate;
    (void)p_serializedfmustatesize;
    (void)p_serializefmustate;
    (void)p_deserializefmustate;
    (void)p_getdirectionalderivative;
    (void)p_setrealinputderivatives;
    (void)p_getrealoutputderivatives;
    (void)p_dostep;
    (void)p_cancelstep;
    (void)p_getstatus;
    (void)p_getrealstatus;
    (void)p_getintegerstatus;
    (void)p_getbooleanstatus;
    (void)p_getstringstatus;
    (void)p_entereventmode;
    (void)p_newdiscretestates;
    (void)p_entercontinuoustimemode;
    (void)p_completedintegratorstep;
    (void)p_settime;
    (void)p_setcontinuousstates;
    (void)p_getderivatives;
    (void)p_geteventindicators;
    (void)p_getcontinuousstates;
    (void)p_getnominalsofcontinuousstates;
}

#else /* the runtime host */

#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void logger(fmi2ComponentEnvironment env, fmi2String instanceName, fmi2Status status,
                   fmi2String category, fmi2String message, ...)
{
    va_list ap;
    (void)env;
    printf("log [%s|%d|%s] ", instanceName ? instanceName : "", (int)status,
           category ? category : "");
    va_start(ap, message);
    vprintf(message, ap);
    va_end(ap);
    printf("\n");
    fflush(stdout);
}

#include "dl_load.h"

#define CHECK(call)                                                          \
    do {                                                                     \
        fmi2Status st_ = (call);                                             \
        if (st_ != fmi2OK) {                                                 \
            fprintf(stderr, "%s returned %d (line %d)\n", #call, (int)st_,   \
                    __LINE__);                                               \
            return 2;                                                        \
        }                                                                    \
    } while (0)

int main(int argc, char **argv)
{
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
    fmi2SetRealInputDerivativesTYPE *setRealInputDerivatives;
    fmi2GetRealOutputDerivativesTYPE *getRealOutputDerivatives;
    fmi2DoStepTYPE *doStep;
    fmi2CancelStepTYPE *cancelStep;
    fmi2GetStatusTYPE *getStatus;
    fmi2GetRealStatusTYPE *getRealStatus;
    fmi2GetIntegerStatusTYPE *getIntegerStatus;
    fmi2GetBooleanStatusTYPE *getBooleanStatus;
    fmi2GetStringStatusTYPE *getStringStatus;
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
    int ok = 1;

    fmi2CallbackFunctions callbacks;
    fmi2Component c;
    fmi2ValueReference vr_i, vr_out[2];
    fmi2Real out[2] = {0.0, 0.0};
    fmi2Real i_step = 10e-3;
    const fmi2Real h = 1e-3;
    const fmi2String categories[1] = {"logEvents"};
    int k;

    if (argc != 7) {
        fprintf(stderr,
                "usage: %s <library.so> <guid> <resourceURI> <vr_i_diff> <vr_y_spool> <vr_Q_A>\n",
                argv[0]);
        return 1;
    }
    vr_i = (fmi2ValueReference)strtoul(argv[4], NULL, 10);
    vr_out[0] = (fmi2ValueReference)strtoul(argv[5], NULL, 10);
    vr_out[1] = (fmi2ValueReference)strtoul(argv[6], NULL, 10);

    lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "dlopen %s: %s\n", argv[1], dlerror());
        return 1;
    }
    LOAD(getTypesPlatform, fmi2GetTypesPlatform);
    LOAD(getVersion, fmi2GetVersion);
    LOAD(setDebugLogging, fmi2SetDebugLogging);
    LOAD(instantiate, fmi2Instantiate);
    LOAD(freeInstance, fmi2FreeInstance);
    LOAD(setupExperiment, fmi2SetupExperiment);
    LOAD(enterInit, fmi2EnterInitializationMode);
    LOAD(exitInit, fmi2ExitInitializationMode);
    LOAD(terminate, fmi2Terminate);
    LOAD(reset, fmi2Reset);
    LOAD(getReal, fmi2GetReal);
    LOAD(getInteger, fmi2GetInteger);
    LOAD(getBoolean, fmi2GetBoolean);
    LOAD(getString, fmi2GetString);
    LOAD(setReal, fmi2SetReal);
    LOAD(setInteger, fmi2SetInteger);
    LOAD(setBoolean, fmi2SetBoolean);
    LOAD(setString, fmi2SetString);
    LOAD(getFMUstate, fmi2GetFMUstate);
    LOAD(setFMUstate, fmi2SetFMUstate);
    LOAD(freeFMUstate, fmi2FreeFMUstate);
    LOAD(serializedSize, fmi2SerializedFMUstateSize);
    LOAD(serialize, fmi2SerializeFMUstate);
    LOAD(deserialize, fmi2DeSerializeFMUstate);
    LOAD(getDirectionalDerivative, fmi2GetDirectionalDerivative);
    LOAD(setRealInputDerivatives, fmi2SetRealInputDerivatives);
    LOAD(getRealOutputDerivatives, fmi2GetRealOutputDerivatives);
    LOAD(doStep, fmi2DoStep);
    LOAD(cancelStep, fmi2CancelStep);
    LOAD(getStatus, fmi2GetStatus);
    LOAD(getRealStatus, fmi2GetRealStatus);
    LOAD(getIntegerStatus, fmi2GetIntegerStatus);
    LOAD(getBooleanStatus, fmi2GetBooleanStatus);
    LOAD(getStringStatus, fmi2GetStringStatus);
    LOAD(enterEventMode, fmi2EnterEventMode);
    LOAD(newDiscreteStates, fmi2NewDiscreteStates);
    LOAD(enterContinuousTimeMode, fmi2EnterContinuousTimeMode);
    LOAD(completedIntegratorStep, fmi2CompletedIntegratorStep);
    LOAD(setTime, fmi2SetTime);
    LOAD(setContinuousStates, fmi2SetContinuousStates);
    LOAD(getDerivatives, fmi2GetDerivatives);
    LOAD(getEventIndicators, fmi2GetEventIndicators);
    LOAD(getContinuousStates, fmi2GetContinuousStates);
    LOAD(getNominals, fmi2GetNominalsOfContinuousStates);
    if (!ok)
        return 1;
    printf("symbols 44\n");
    printf("version %s\n", getVersion());
    printf("platform %s\n", getTypesPlatform());

    callbacks.logger = logger;
    callbacks.allocateMemory = calloc;
    callbacks.freeMemory = free;
    callbacks.stepFinished = NULL;
    callbacks.componentEnvironment = NULL;

    c = instantiate("chost", fmi2CoSimulation, argv[2], argv[3], &callbacks, fmi2False, fmi2False);
    if (!c) {
        fprintf(stderr, "fmi2Instantiate failed\n");
        return 3;
    }
    CHECK(setDebugLogging(c, fmi2True, 1, categories));
    CHECK(setupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 0.3));
    CHECK(enterInit(c));
    CHECK(exitInit(c));

    /* the logger is variadic: a refused call must come back formatted */
    if (doStep(c, 1.0, h, fmi2True) != fmi2Error) {
        fprintf(stderr, "doStep at the wrong time was accepted\n");
        return 4;
    }

    for (k = 0; k < 300; k++) {
        fmi2Real t = k * h;
        if (k == 100)
            CHECK(setReal(c, &vr_i, 1, &i_step));
        CHECK(doStep(c, t, h, fmi2True));
        CHECK(getReal(c, vr_out, 2, out));
        printf("step %.17g %.17g %.17g\n", t + h, out[0], out[1]);
    }
    printf("final %.17g %.17g\n", out[0], out[1]);

    CHECK(terminate(c));
    freeInstance(c);

    /* Model Exchange: explicit Euler over 1 ms from the steady state at
     * i_diff = 10 mA (the valve has 7 continuous states, 7 event indicators) */
    {
        enum { NX = 7, NZ = 7 };
        fmi2Real x[NX], dx[NX], nominal[NX], z[NZ], tm = 0.0;
        int engaged = 0;
        fmi2EventInfo info;
        fmi2Boolean enter = fmi2True, stop = fmi2True;
        int j, s;
        c = instantiate("chost_me", fmi2ModelExchange, argv[2], argv[3], &callbacks, fmi2False, fmi2False);
        if (!c) {
            fprintf(stderr, "fmi2Instantiate (Model Exchange) failed\n");
            return 3;
        }
        CHECK(setupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0));
        CHECK(setReal(c, &vr_i, 1, &i_step));
        CHECK(enterInit(c));
        CHECK(exitInit(c));
        CHECK(newDiscreteStates(c, &info));
        CHECK(enterContinuousTimeMode(c));
        CHECK(getNominals(c, nominal, NX));
        CHECK(getEventIndicators(c, z, NZ));
        for (j = 0; j < NZ; j++)
            engaged += z[j] < 0.0;
        for (s = 0; s < 1000; s++) {
            CHECK(getContinuousStates(c, x, NX));
            CHECK(getDerivatives(c, dx, NX));
            for (j = 0; j < NX; j++)
                x[j] += 1e-6 * dx[j];
            tm += 1e-6;
            CHECK(setTime(c, tm));
            CHECK(setContinuousStates(c, x, NX));
            CHECK(completedIntegratorStep(c, fmi2True, &enter, &stop));
        }
        CHECK(enterEventMode(c));
        CHECK(getReal(c, vr_out, 2, out));
        printf("me %.17g %.17g %d %d %g %d\n", out[0], out[1], (int)enter, (int)stop, nominal[2], engaged);
        CHECK(terminate(c));
        freeInstance(c);
    }
    if (dlclose(lib) != 0) {
        fprintf(stderr, "dlclose: %s\n", dlerror());
        return 5;
    }
    printf("done\n");
    return 0;
}

#endif /* TYPECHECK */
