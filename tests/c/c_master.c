/* A minimal FMI 2.0 Co-Simulation master, written against the FMI 2.0 headers, that
 * steps an FMU as any C host would: dlopen the binary, resolve the functions, instantiate,
 * initialise, step at a fixed communication step and print outputs at full precision.
 *
 *   c_master <unzipdir> <modelIdentifier> <guid> run <stop> <step> <vr,vr,...> [rvr=value ...]
 *       prints "time,out1,out2,..." rows (%.17g) to stdout; rvr=value sets a Real before init
 *   c_master <unzipdir> <modelIdentifier> <guid> me <stop> <output interval> <euler step> <nx> <vr,...>
 *       Model Exchange: the FMU's states integrated here by explicit Euler with event
 *       iteration at initialisation and at the FMU's time events, fmi2CompletedIntegratorStep
 *       after every step; the same rows as "run" at every output interval
 *   c_master <unzipdir> <modelIdentifier> <guid> cycles <n> <steps>
 *       n × (instantiate, initialise, <steps> steps, get/serialise/free state, terminate, free)
 *       for leak checking under valgrind
 *   c_master <unzipdir> <modelIdentifier> <guid> state <stop> <step> <vr,vr,...> [rvr=value ...]
 *       the rows of "run", then the FMU state saved at the middle of the run is restored
 *       (fmi2SetFMUstate) and, serialised and deserialised, restored again; the second half is
 *       run after each and must repeat the first run's outputs bit for bit: "#state ..." lines
 *   c_master <unzipdir> <modelIdentifier> <guid> panic <vr of mode>
 *       GlueProbe's panic firewall: mode := 1, fmi2DoStep must return fmi2Fatal with the panic
 *       logged, the instance then refuse a step, and a new instance step again: "#panic ..."
 *
 * The same source builds for every platform the FMUs carry (tests/tests/cross_platform.rs):
 * LoadLibrary/GetProcAddress on Windows, dlopen/dlsym elsewhere; the binary is read from
 * binaries/<FMI_PLATFORM>/ (default linux64, win64 on Windows).
 */
#include <stdio.h>
#ifdef _WIN32
#include <windows.h>
typedef HMODULE lib_t;
static lib_t lib_open(const char *p) { return LoadLibraryA(p); }
static void *lib_sym(lib_t l, const char *n) { return (void *)GetProcAddress(l, n); }
static void lib_close(lib_t l) { FreeLibrary(l); }
static const char *lib_error(void) {
    static char b[64];
    snprintf(b, sizeof b, "LoadLibrary error %lu", (unsigned long)GetLastError());
    return b;
}
#define LIB_EXT ".dll"
#ifndef FMI_PLATFORM
#define FMI_PLATFORM "win64"
#endif
#else
#include <dlfcn.h>
typedef void *lib_t;
static lib_t lib_open(const char *p) { return dlopen(p, RTLD_NOW | RTLD_LOCAL); }
static void *lib_sym(lib_t l, const char *n) { return dlsym(l, n); }
static void lib_close(lib_t l) { dlclose(l); }
static const char *lib_error(void) { return dlerror(); }
#define LIB_EXT ".so"
#ifndef FMI_PLATFORM
#define FMI_PLATFORM "linux64"
#endif
#endif
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

/* the last message logged with a status other than fmi2OK */
static char last_message[2048];

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env;
    char buf[2048];
    va_list ap;
    va_start(ap, message);
    vsnprintf(buf, sizeof buf, message, ap);
    va_end(ap);
    if (status != fmi2OK) {
        fprintf(stderr, "[%s %d %s] %s\n", name, status, category, buf);
        snprintf(last_message, sizeof last_message, "%s", buf);
    }
}

/* The value references of a comma-separated list, in a buffer of their own (any number);
 * *n receives the count. */
static fmi2ValueReference *parse_vrs(char *list, size_t *n) {
    size_t cap = 1;
    for (const char *p = list; *p; p++) cap += *p == ',';
    fmi2ValueReference *vr = calloc(cap, sizeof *vr);
    *n = 0;
    for (char *t = strtok(list, ","); t && *n < cap; t = strtok(NULL, ",")) vr[(*n)++] = (fmi2ValueReference)atoi(t);
    return vr;
}

/* Sets the "vr=value" arguments argv[from..] as Reals; returns the first status worse than
 * fmi2Warning, else fmi2OK. */
static fmi2Status set_inputs(fmi2SetRealTYPE *set, fmi2Component c, int argc, char **argv, int from) {
    for (int i = from; i < argc; i++) {
        fmi2ValueReference r = (fmi2ValueReference)atoi(argv[i]);
        char *eq = strchr(argv[i], '=');
        if (!eq) continue;
        fmi2Real v = atof(eq + 1);
        fmi2Status s = set(c, &r, 1, &v);
        if (s > fmi2Warning) return s;
    }
    return fmi2OK;
}

#define RESOLVE(T, f) T *f = (T *)lib_sym(lib, #f); if (!f) { fprintf(stderr, "missing %s\n", #f); return 2; }
#define CHECK(x) do { fmi2Status s_ = (x); if (s_ > fmi2Warning) { fprintf(stderr, "%s failed: %d\n", #x, s_); return 3; } } while (0)

/* The Model Exchange loop (mode "me"). */
static int run_me(lib_t lib, char **argv, const fmi2CallbackFunctions *cb) {
    RESOLVE(fmi2InstantiateTYPE, fmi2Instantiate)
    RESOLVE(fmi2FreeInstanceTYPE, fmi2FreeInstance)
    RESOLVE(fmi2SetupExperimentTYPE, fmi2SetupExperiment)
    RESOLVE(fmi2EnterInitializationModeTYPE, fmi2EnterInitializationMode)
    RESOLVE(fmi2ExitInitializationModeTYPE, fmi2ExitInitializationMode)
    RESOLVE(fmi2TerminateTYPE, fmi2Terminate)
    RESOLVE(fmi2GetRealTYPE, fmi2GetReal)
    RESOLVE(fmi2NewDiscreteStatesTYPE, fmi2NewDiscreteStates)
    RESOLVE(fmi2EnterContinuousTimeModeTYPE, fmi2EnterContinuousTimeMode)
    RESOLVE(fmi2EnterEventModeTYPE, fmi2EnterEventMode)
    RESOLVE(fmi2CompletedIntegratorStepTYPE, fmi2CompletedIntegratorStep)
    RESOLVE(fmi2SetTimeTYPE, fmi2SetTime)
    RESOLVE(fmi2SetContinuousStatesTYPE, fmi2SetContinuousStates)
    RESOLVE(fmi2GetContinuousStatesTYPE, fmi2GetContinuousStates)
    RESOLVE(fmi2GetDerivativesTYPE, fmi2GetDerivatives)
    double stop = atof(argv[5]), interval = atof(argv[6]), h = atof(argv[7]);
    size_t nx = (size_t)atoi(argv[8]);
    size_t n = 0;
    fmi2ValueReference *vr = parse_vrs(argv[9], &n);
    char resources[4200];
    snprintf(resources, sizeof resources, "file://%s/resources", argv[1]);
    fmi2Component c = fmi2Instantiate("c_master_me", fmi2ModelExchange, argv[3], resources, cb, fmi2False, fmi2False);
    if (!c) { fprintf(stderr, "instantiate failed\n"); return 3; }
    CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, stop));
    CHECK(fmi2EnterInitializationMode(c));
    CHECK(fmi2ExitInitializationMode(c));
    fmi2EventInfo ev = {fmi2True, fmi2False, fmi2False, fmi2False, fmi2False, 0.0};
    while (ev.newDiscreteStatesNeeded) CHECK(fmi2NewDiscreteStates(c, &ev));
    CHECK(fmi2EnterContinuousTimeMode(c));
    double *x = calloc(nx + 1, sizeof *x), *dx = calloc(nx + 1, sizeof *dx);
    fmi2Real *out = calloc(n + 1, sizeof *out);
    double t = 0.0;
    long rows = (long)(stop / interval + 0.5), per = (long)(interval / h + 0.5);
    CHECK(fmi2GetReal(c, vr, n, out));
    printf("%.17g", 0.0);
    for (size_t i = 0; i < n; i++) printf(",%.17g", out[i]);
    printf("\n");
    for (long r = 1; r <= rows; r++) {
        for (long k = 0; k < per; k++) {
            double t1 = ((r - 1) * per + k + 1) * h;
            int time_event = ev.nextEventTimeDefined && ev.nextEventTime <= t1;
            if (time_event) t1 = ev.nextEventTime;
            CHECK(fmi2GetContinuousStates(c, x, nx));
            CHECK(fmi2GetDerivatives(c, dx, nx));
            for (size_t i = 0; i < nx; i++) x[i] += (t1 - t) * dx[i];
            t = t1;
            CHECK(fmi2SetTime(c, t));
            CHECK(fmi2SetContinuousStates(c, x, nx));
            fmi2Boolean enter = fmi2False, term = fmi2False;
            CHECK(fmi2CompletedIntegratorStep(c, fmi2True, &enter, &term));
            if (term) { fprintf(stderr, "the FMU ended the run at %g\n", t); return 4; }
            if (time_event || enter) {
                CHECK(fmi2EnterEventMode(c));
                ev.newDiscreteStatesNeeded = fmi2True;
                while (ev.newDiscreteStatesNeeded) CHECK(fmi2NewDiscreteStates(c, &ev));
                CHECK(fmi2EnterContinuousTimeMode(c));
                if (time_event) k--; /* the regular grid point is still ahead */
            }
        }
        CHECK(fmi2GetReal(c, vr, n, out));
        printf("%.17g", t);
        for (size_t i = 0; i < n; i++) printf(",%.17g", out[i]);
        printf("\n");
    }
    CHECK(fmi2Terminate(c));
    fmi2FreeInstance(c);
    free(x);
    free(dx);
    return 0;
}

int main(int argc, char **argv) {
    if (argc < 5) { fprintf(stderr, "usage: see the header of c_master.c\n"); return 1; }
    char path[4096];
    snprintf(path, sizeof path, "%s/binaries/" FMI_PLATFORM "/%s" LIB_EXT, argv[1], argv[2]);
    lib_t lib = lib_open(path);
    if (!lib) { fprintf(stderr, "cannot load %s: %s\n", path, lib_error()); return 2; }
    RESOLVE(fmi2InstantiateTYPE, fmi2Instantiate)
    RESOLVE(fmi2FreeInstanceTYPE, fmi2FreeInstance)
    RESOLVE(fmi2SetupExperimentTYPE, fmi2SetupExperiment)
    RESOLVE(fmi2EnterInitializationModeTYPE, fmi2EnterInitializationMode)
    RESOLVE(fmi2ExitInitializationModeTYPE, fmi2ExitInitializationMode)
    RESOLVE(fmi2TerminateTYPE, fmi2Terminate)
    RESOLVE(fmi2DoStepTYPE, fmi2DoStep)
    RESOLVE(fmi2GetRealTYPE, fmi2GetReal)
    RESOLVE(fmi2SetRealTYPE, fmi2SetReal)
    RESOLVE(fmi2GetFMUstateTYPE, fmi2GetFMUstate)
    RESOLVE(fmi2FreeFMUstateTYPE, fmi2FreeFMUstate)
    RESOLVE(fmi2SerializedFMUstateSizeTYPE, fmi2SerializedFMUstateSize)
    RESOLVE(fmi2SerializeFMUstateTYPE, fmi2SerializeFMUstate)
    RESOLVE(fmi2DeSerializeFMUstateTYPE, fmi2DeSerializeFMUstate)
    RESOLVE(fmi2SetFMUstateTYPE, fmi2SetFMUstate)
    RESOLVE(fmi2SetIntegerTYPE, fmi2SetInteger)
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    if (strcmp(argv[4], "me") == 0 && argc >= 10) return run_me(lib, argv, &cb);
    char resources[4200];
    snprintf(resources, sizeof resources, "file://%s/resources", argv[1]);

    if (strcmp(argv[4], "run") == 0 && argc >= 8) {
        double stop = atof(argv[5]), h = atof(argv[6]);
        size_t n = 0;
        fmi2ValueReference *vr = parse_vrs(argv[7], &n);
        fmi2Component c = fmi2Instantiate("c_master", fmi2CoSimulation, argv[3], resources, &cb, fmi2False, fmi2False);
        if (!c) { fprintf(stderr, "instantiate failed\n"); return 3; }
        CHECK(set_inputs(fmi2SetReal, c, argc, argv, 8));
        CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, stop));
        CHECK(fmi2EnterInitializationMode(c));
        CHECK(fmi2ExitInitializationMode(c));
        fmi2Real *out = calloc(n + 1, sizeof *out);
        long steps = (long)(stop / h + 0.5);
        CHECK(fmi2GetReal(c, vr, n, out));
        printf("%.17g", 0.0);
        for (size_t i = 0; i < n; i++) printf(",%.17g", out[i]);
        printf("\n");
        for (long k = 0; k < steps; k++) {
            double t = k * h;
            CHECK(fmi2DoStep(c, t, h, fmi2True));
            CHECK(fmi2GetReal(c, vr, n, out));
            printf("%.17g", (k + 1) * h);
            for (size_t i = 0; i < n; i++) printf(",%.17g", out[i]);
            printf("\n");
        }
        CHECK(fmi2Terminate(c));
        fmi2FreeInstance(c);
    } else if (strcmp(argv[4], "state") == 0 && argc >= 8) {
        double stop = atof(argv[5]), h = atof(argv[6]);
        size_t n = 0;
        fmi2ValueReference *vr = parse_vrs(argv[7], &n);
        long steps = (long)(stop / h + 0.5), half = steps / 2;
        fmi2Component c = fmi2Instantiate("c_master", fmi2CoSimulation, argv[3], resources, &cb, fmi2False, fmi2False);
        if (!c) { fprintf(stderr, "instantiate failed\n"); return 3; }
        CHECK(set_inputs(fmi2SetReal, c, argc, argv, 8));
        CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, stop));
        CHECK(fmi2EnterInitializationMode(c));
        CHECK(fmi2ExitInitializationMode(c));
        /* outputs of the second half: the first run, after the restore, after the deserialised restore */
        fmi2Real *runs = calloc((size_t)(steps - half + 1) * n * 3 + 1, sizeof *runs);
        fmi2Real *out = calloc(n + 1, sizeof *out);
        fmi2FMUstate saved = NULL, thawed = NULL;
        fmi2Byte *blob = NULL;
        size_t size = 0;
        CHECK(fmi2GetReal(c, vr, n, out));
        printf("%.17g", 0.0);
        for (size_t i = 0; i < n; i++) printf(",%.17g", out[i]);
        printf("\n");
        for (int pass = 0; pass < 3; pass++) {
            if (pass == 1) CHECK(fmi2SetFMUstate(c, saved));
            if (pass == 2) {
                CHECK(fmi2DeSerializeFMUstate(c, blob, size, &thawed));
                CHECK(fmi2SetFMUstate(c, thawed));
            }
            for (long k = pass == 0 ? 0 : half; k < steps; k++) {
                if (pass == 0 && k == half) {
                    CHECK(fmi2GetFMUstate(c, &saved));
                    CHECK(fmi2SerializedFMUstateSize(c, saved, &size));
                    blob = malloc(size);
                    CHECK(fmi2SerializeFMUstate(c, saved, blob, size));
                }
                /* noSetFMUStatePriorToCurrentPoint = false: this mode goes back */
                CHECK(fmi2DoStep(c, k * h, h, fmi2False));
                CHECK(fmi2GetReal(c, vr, n, out));
                if (k >= half) memcpy(runs + ((size_t)pass * (steps - half + 1) + (size_t)(k - half)) * n, out, n * sizeof *out);
                if (pass == 0) {
                    printf("%.17g", (k + 1) * h);
                    for (size_t i = 0; i < n; i++) printf(",%.17g", out[i]);
                    printf("\n");
                }
            }
        }
        size_t len = (size_t)(steps - half) * n * sizeof *runs, stride = (size_t)(steps - half + 1) * n;
        int restored = memcmp(runs, runs + stride, len) == 0, thawed_ok = memcmp(runs, runs + 2 * stride, len) == 0;
        printf("#state saved at t=%.17g (%lu serialised bytes), %ld steps after it\n", half * h, (unsigned long)size, steps - half);
        printf("#state restored: %s\n", restored ? "identical" : "DIFFERENT");
        printf("#state deserialised: %s\n", thawed_ok ? "identical" : "DIFFERENT");
        CHECK(fmi2FreeFMUstate(c, &saved));
        CHECK(fmi2FreeFMUstate(c, &thawed));
        free(blob);
        free(runs);
        CHECK(fmi2Terminate(c));
        fmi2FreeInstance(c);
        if (!restored || !thawed_ok) return 5;
    } else if (strcmp(argv[4], "panic") == 0 && argc >= 6) {
        fmi2ValueReference mode = (fmi2ValueReference)atoi(argv[5]);
        fmi2Integer one = 1;
        fmi2Component c = fmi2Instantiate("c_master", fmi2CoSimulation, argv[3], resources, &cb, fmi2False, fmi2False);
        if (!c) { fprintf(stderr, "instantiate failed\n"); return 3; }
        CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0));
        CHECK(fmi2EnterInitializationMode(c));
        CHECK(fmi2ExitInitializationMode(c));
        CHECK(fmi2SetInteger(c, &mode, 1, &one));
        fmi2Status s = fmi2DoStep(c, 0.0, 0.1, fmi2True);
        char said[2048];
        snprintf(said, sizeof said, "%s", last_message);
        printf("#panic: fmi2DoStep returned %d, logged: %s\n", (int)s, said);
        fmi2Status again = fmi2DoStep(c, 0.0, 0.1, fmi2True);
        printf("#panic: the next fmi2DoStep returned %d\n", (int)again);
        fmi2FreeInstance(c);
        fmi2Component d = fmi2Instantiate("c_master2", fmi2CoSimulation, argv[3], resources, &cb, fmi2False, fmi2False);
        if (!d) { fprintf(stderr, "instantiate after the panic failed\n"); return 3; }
        CHECK(fmi2SetupExperiment(d, fmi2False, 0.0, 0.0, fmi2False, 0.0));
        CHECK(fmi2EnterInitializationMode(d));
        CHECK(fmi2ExitInitializationMode(d));
        fmi2Status fresh = fmi2DoStep(d, 0.0, 0.1, fmi2True);
        printf("#panic: a new instance's fmi2DoStep returned %d\n", (int)fresh);
        fmi2FreeInstance(d);
        if (s != fmi2Fatal || !strstr(said, "panic") || again == fmi2OK || fresh != fmi2OK) return 6;
    } else if (strcmp(argv[4], "cycles") == 0 && argc >= 7) {
        int cycles = atoi(argv[5]), steps = atoi(argv[6]);
        for (int i = 0; i < cycles; i++) {
            fmi2Component c = fmi2Instantiate("cycle", fmi2CoSimulation, argv[3], resources, &cb, fmi2False, fmi2False);
            if (!c) { fprintf(stderr, "instantiate failed in cycle %d\n", i); return 3; }
            CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0));
            CHECK(fmi2EnterInitializationMode(c));
            CHECK(fmi2ExitInitializationMode(c));
            for (int k = 0; k < steps; k++) CHECK(fmi2DoStep(c, k * 0.01, 0.01, fmi2True));
            fmi2FMUstate s = NULL;
            CHECK(fmi2GetFMUstate(c, &s));
            size_t size = 0;
            CHECK(fmi2SerializedFMUstateSize(c, s, &size));
            fmi2Byte *buf = malloc(size);
            CHECK(fmi2SerializeFMUstate(c, s, buf, size));
            fmi2FMUstate s2 = NULL;
            CHECK(fmi2DeSerializeFMUstate(c, buf, size, &s2));
            free(buf);
            CHECK(fmi2FreeFMUstate(c, &s));
            CHECK(fmi2FreeFMUstate(c, &s2));
            CHECK(fmi2Terminate(c));
            fmi2FreeInstance(c);
        }
        printf("%d cycles done\n", cycles);
    } else {
        fprintf(stderr, "unknown mode %s\n", argv[4]);
        return 1;
    }
    lib_close(lib);
    return 0;
}
