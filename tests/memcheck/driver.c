/*
 * driver.c -- a small FMI 2.0 Co-Simulation importer in C for the robustness checks of
 * docs/robustness.md: it dlopens an FMU's shared library and runs one of four checks.
 *
 *   driver cycles  LIB GUID RESDIR N STEPS H IN OUT [PANIC_VR]
 *       N cycles of instantiate, setup, initialize, STEPS steps of H s (inputs set, outputs
 *       read, one FMU state saved, serialized, deserialized, restored and freed, a few refused
 *       calls), terminate, free. Meant for valgrind memcheck. With PANIC_VR (a Boolean input
 *       that makes the model panic, FirstOrder's trigger_panic), every tenth cycle also ends
 *       in a caught panic (fmi2Fatal) before the instance is freed.
 *   driver growth  LIB GUID RESDIR STEPS1 STEPS2 H IN OUT MAX_HEAP_B MAX_RSS_KB
 *       One instance stepped STEPS1 then STEPS2 steps in all; the heap in use (mallinfo2) and
 *       the resident set (/proc/self/statm) after STEPS1 and after STEPS2 must not differ by
 *       more than MAX_HEAP_B bytes and MAX_RSS_KB KiB.
 *   driver threads LIB GUID RESDIR NTHREADS STEPS H IN OUT
 *       NTHREADS instances, each with its own input signal, run alone one after the other
 *       and then all at once in NTHREADS threads: every output of every step must be
 *       bit-identical between the two runs.
 *   driver longrun LIB GUID RESDIR STEPS H MAX_ULPS
 *       STEPS steps of H s with currentCommunicationPoint = k * H (a product, not a sum):
 *       every fmi2DoStep must return fmi2OK, and fmi2GetRealStatus(fmi2LastSuccessfulTime)
 *       must be STEPS * H within MAX_ULPS ulps.
 *
 * DRIVER_DLCLOSE=1 in the environment: dlclose the library before exit.
 * DRIVER_VERBOSE=1: print every message of the logger to stderr.
 *
 * IN and OUT are comma-separated value references of Real inputs and outputs ("-" for none).
 * Exit status 0 when the check holds, 1 when it does not, 2 on a usage or setup error.
 *
 * Uses only this project's include/fmi2.h (FMI 2.0 sections 2.1 and 4.2).
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <inttypes.h>
#include <malloc.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fmi2.h"

#define MAX_VRS 64
#define MAX_THREADS 64
/* Amplitude of the test input signals: inside [-1, 1], the range of the saturating inputs. */
#define INPUT_AMPLITUDE 0.8
/* Angular frequency of the test input signals, rad per step. */
#define INPUT_RATE 0.01

/* ---- The FMU's functions -------------------------------------------------------------- */

typedef struct {
    void *handle;
    fmi2InstantiateTYPE *instantiate;
    fmi2FreeInstanceTYPE *free_instance;
    fmi2SetupExperimentTYPE *setup_experiment;
    fmi2EnterInitializationModeTYPE *enter_initialization_mode;
    fmi2ExitInitializationModeTYPE *exit_initialization_mode;
    fmi2TerminateTYPE *terminate;
    fmi2GetRealTYPE *get_real;
    fmi2SetRealTYPE *set_real;
    fmi2SetBooleanTYPE *set_boolean;
    fmi2DoStepTYPE *do_step;
    fmi2GetRealStatusTYPE *get_real_status;
    fmi2GetFMUstateTYPE *get_fmu_state;
    fmi2SetFMUstateTYPE *set_fmu_state;
    fmi2FreeFMUstateTYPE *free_fmu_state;
    fmi2SerializedFMUstateSizeTYPE *serialized_size;
    fmi2SerializeFMUstateTYPE *serialize;
    fmi2DeSerializeFMUstateTYPE *deserialize;
} Fmu;

static void *symbol(void *handle, const char *name) {
    void *f = dlsym(handle, name);
    if (f == NULL) {
        fprintf(stderr, "driver: %s not found: %s\n", name, dlerror());
        exit(2);
    }
    return f;
}

static void load(Fmu *fmu, const char *path) {
    fmu->handle = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (fmu->handle == NULL) {
        fprintf(stderr, "driver: dlopen(%s): %s\n", path, dlerror());
        exit(2);
    }
    fmu->instantiate = symbol(fmu->handle, "fmi2Instantiate");
    fmu->free_instance = symbol(fmu->handle, "fmi2FreeInstance");
    fmu->setup_experiment = symbol(fmu->handle, "fmi2SetupExperiment");
    fmu->enter_initialization_mode = symbol(fmu->handle, "fmi2EnterInitializationMode");
    fmu->exit_initialization_mode = symbol(fmu->handle, "fmi2ExitInitializationMode");
    fmu->terminate = symbol(fmu->handle, "fmi2Terminate");
    fmu->get_real = symbol(fmu->handle, "fmi2GetReal");
    fmu->set_real = symbol(fmu->handle, "fmi2SetReal");
    fmu->set_boolean = symbol(fmu->handle, "fmi2SetBoolean");
    fmu->do_step = symbol(fmu->handle, "fmi2DoStep");
    fmu->get_real_status = symbol(fmu->handle, "fmi2GetRealStatus");
    fmu->get_fmu_state = symbol(fmu->handle, "fmi2GetFMUstate");
    fmu->set_fmu_state = symbol(fmu->handle, "fmi2SetFMUstate");
    fmu->free_fmu_state = symbol(fmu->handle, "fmi2FreeFMUstate");
    fmu->serialized_size = symbol(fmu->handle, "fmi2SerializedFMUstateSize");
    fmu->serialize = symbol(fmu->handle, "fmi2SerializeFMUstate");
    fmu->deserialize = symbol(fmu->handle, "fmi2DeSerializeFMUstate");
}

/* ---- The logger: C-variadic (spec 2.1.5), formatted with vsnprintf -------------------- */

static atomic_long messages_seen;
static int verbose_log;

static void logger(fmi2ComponentEnvironment env, fmi2String instance_name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    char text[1024];
    va_list args;
    (void)env;
    va_start(args, message);
    vsnprintf(text, sizeof text, message, args);
    va_end(args);
    atomic_fetch_add(&messages_seen, 1);
    if (verbose_log) {
        fprintf(stderr, "[%s] %d %s: %s\n", instance_name ? instance_name : "(null)",
                (int)status, category ? category : "(null)", text);
    }
}

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

/* ---- Arguments ------------------------------------------------------------------------ */

typedef struct {
    fmi2ValueReference vr[MAX_VRS];
    size_t n;
} VrList;

static VrList parse_vrs(const char *text) {
    VrList list = {.n = 0};
    if (strcmp(text, "-") == 0) {
        return list;
    }
    const char *p = text;
    while (*p != '\0' && list.n < MAX_VRS) {
        char *end;
        list.vr[list.n++] = (fmi2ValueReference)strtoul(p, &end, 10);
        p = (*end == ',') ? end + 1 : end;
        if (end == p && *p != '\0') {
            break;
        }
    }
    return list;
}

typedef struct {
    const char *guid;
    char resource_uri[4096];
    VrList in;
    VrList out;
    double h;
} Setup;

static void check(fmi2Status status, fmi2Status at_most, const char *what) {
    if (status > at_most) {
        fprintf(stderr, "driver: %s returned status %d\n", what, (int)status);
        exit(1);
    }
}

/* The input signal of instance `id` at step `k`: a sine of its own phase. */
static double input_value(int id, size_t j, uint64_t k) {
    return INPUT_AMPLITUDE * sin(INPUT_RATE * (double)k + 0.37 * (id + 1) + 0.11 * (double)j);
}

static fmi2Component start(const Fmu *fmu, const Setup *s, const char *name) {
    fmi2Component c = fmu->instantiate(name, fmi2CoSimulation, s->guid, s->resource_uri,
                                       &callbacks, fmi2False, fmi2False);
    if (c == NULL) {
        fprintf(stderr, "driver: fmi2Instantiate(%s) returned NULL\n", name);
        exit(1);
    }
    check(fmu->setup_experiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK, "setup");
    check(fmu->enter_initialization_mode(c), fmi2OK, "enter initialization");
    check(fmu->exit_initialization_mode(c), fmi2OK, "exit initialization");
    return c;
}

/* One step k of instance `id`: inputs set, step done, outputs read into `out`. */
static void step(const Fmu *fmu, const Setup *s, fmi2Component c, int id, uint64_t k,
                 double *out) {
    double in[MAX_VRS];
    for (size_t j = 0; j < s->in.n; j++) {
        in[j] = input_value(id, j, k);
    }
    if (s->in.n > 0) {
        /* fmi2Warning is allowed: a saturating input may be clamped. */
        check(fmu->set_real(c, s->in.vr, s->in.n, in), fmi2Warning, "fmi2SetReal");
    }
    /* The SMRC controller warns once about a step that is not its sample period. */
    check(fmu->do_step(c, (double)k * s->h, s->h, fmi2True), fmi2Warning, "fmi2DoStep");
    if (s->out.n > 0) {
        check(fmu->get_real(c, s->out.vr, s->out.n, out), fmi2OK, "fmi2GetReal");
    }
}

/* ---- cycles ---------------------------------------------------------------------------- */

/* Saves, serializes, deserializes and restores a state, then frees both copies. */
static void state_round_trip(const Fmu *fmu, fmi2Component c) {
    fmi2FMUstate state = NULL, copy = NULL;
    size_t size = 0;
    check(fmu->get_fmu_state(c, &state), fmi2OK, "fmi2GetFMUstate");
    check(fmu->serialized_size(c, state, &size), fmi2OK, "fmi2SerializedFMUstateSize");
    fmi2Byte *bytes = malloc(size);
    check(fmu->serialize(c, state, bytes, size), fmi2OK, "fmi2SerializeFMUstate");
    check(fmu->deserialize(c, bytes, size, &copy), fmi2OK, "fmi2DeSerializeFMUstate");
    /* Refused: a truncated buffer (logged, nothing allocated). */
    fmi2FMUstate refused = NULL;
    if (fmu->deserialize(c, bytes, size / 2, &refused) != fmi2Error || refused != NULL) {
        fprintf(stderr, "driver: a truncated state was not refused\n");
        exit(1);
    }
    free(bytes);
    check(fmu->set_fmu_state(c, copy), fmi2OK, "fmi2SetFMUstate");
    check(fmu->free_fmu_state(c, &copy), fmi2OK, "fmi2FreeFMUstate");
    check(fmu->free_fmu_state(c, &state), fmi2OK, "fmi2FreeFMUstate");
}

static int run_cycles(const Fmu *fmu, const Setup *s, long cycles, uint64_t steps,
                      long panic_vr) {
    double out[MAX_VRS];
    for (long n = 0; n < cycles; n++) {
        fmi2Component c = start(fmu, s, "memcheck");
        for (uint64_t k = 0; k < steps; k++) {
            step(fmu, s, c, 0, k, out);
            if (k == steps / 2) {
                state_round_trip(fmu, c);
            }
        }
        /* Refused calls: each builds and delivers a message. */
        double nan_value = NAN;
        if (s->in.n > 0 && fmu->set_real(c, s->in.vr, 1, &nan_value) != fmi2Error) {
            fprintf(stderr, "driver: fmi2SetReal(NaN) was not refused\n");
            return 1;
        }
        if (fmu->do_step(c, -1.0, s->h, fmi2True) != fmi2Error) {
            fprintf(stderr, "driver: a wrong communication point was accepted\n");
            return 1;
        }
        if (panic_vr >= 0 && n % 10 == 9) {
            fmi2ValueReference vr = (fmi2ValueReference)panic_vr;
            fmi2Boolean on = fmi2True;
            check(fmu->set_boolean(c, &vr, 1, &on), fmi2OK, "fmi2SetBoolean(panic)");
            if (fmu->do_step(c, (double)steps * s->h, s->h, fmi2True) != fmi2Fatal) {
                fprintf(stderr, "driver: the panic hook did not give fmi2Fatal\n");
                return 1;
            }
        } else {
            check(fmu->terminate(c), fmi2OK, "fmi2Terminate");
        }
        fmu->free_instance(c);
    }
    printf("cycles: %ld cycles of %" PRIu64 " steps, %ld messages\n", cycles, steps,
           atomic_load(&messages_seen));
    return 0;
}

/* ---- growth ---------------------------------------------------------------------------- */

static long rss_kib(void) {
    long pages_total = 0, pages_resident = 0;
    FILE *f = fopen("/proc/self/statm", "r");
    if (f == NULL || fscanf(f, "%ld %ld", &pages_total, &pages_resident) != 2) {
        fprintf(stderr, "driver: cannot read /proc/self/statm\n");
        exit(2);
    }
    fclose(f);
    return pages_resident * (sysconf(_SC_PAGESIZE) / 1024);
}

static int run_growth(const Fmu *fmu, const Setup *s, uint64_t steps1, uint64_t steps2,
                      long max_heap_b, long max_rss_kib) {
    double out[MAX_VRS];
    fmi2Component c = start(fmu, s, "growth");
    uint64_t k = 0;
    for (; k < steps1; k++) {
        step(fmu, s, c, 0, k, out);
    }
    /* RSS first: reading /proc/self/statm allocates and frees a FILE, whose chunk glibc's
     * tcache keeps and mallinfo2 then counts as in use; read it before both heap figures. */
    long rss1 = rss_kib();
    size_t heap1 = mallinfo2().uordblks;
    for (; k < steps2; k++) {
        step(fmu, s, c, 0, k, out);
    }
    long rss2 = rss_kib();
    size_t heap2 = mallinfo2().uordblks;
    fmu->free_instance(c);
    long heap_growth = (long)heap2 - (long)heap1;
    long rss_growth = rss2 - rss1;
    printf("growth: heap in use %zu B after %" PRIu64 " steps, %zu B after %" PRIu64
           " steps (%+ld B); RSS %ld KiB, %ld KiB (%+ld KiB)\n",
           heap1, steps1, heap2, steps2, heap_growth, rss1, rss2, rss_growth);
    if (heap_growth > max_heap_b || rss_growth > max_rss_kib) {
        fprintf(stderr, "driver: memory grew beyond %ld B heap / %ld KiB RSS\n", max_heap_b,
                max_rss_kib);
        return 1;
    }
    return 0;
}

/* ---- threads --------------------------------------------------------------------------- */

typedef struct {
    const Fmu *fmu;
    const Setup *s;
    int id;
    uint64_t steps;
    double *trace; /* steps * out.n outputs */
    pthread_barrier_t *barrier;
} Job;

static void *run_job(void *arg) {
    Job *job = arg;
    char name[32];
    snprintf(name, sizeof name, "thread%d", job->id);
    if (job->barrier != NULL) {
        pthread_barrier_wait(job->barrier); /* all instantiate at once */
    }
    fmi2Component c = start(job->fmu, job->s, name);
    for (uint64_t k = 0; k < job->steps; k++) {
        step(job->fmu, job->s, c, job->id, k, job->trace + k * job->s->out.n);
    }
    job->fmu->free_instance(c);
    return NULL;
}

static int run_threads(const Fmu *fmu, const Setup *s, int n, uint64_t steps) {
    if (n < 1 || n > MAX_THREADS || s->out.n == 0) {
        fprintf(stderr, "driver: threads needs 1..%d threads and outputs\n", MAX_THREADS);
        return 2;
    }
    size_t per = (size_t)steps * s->out.n;
    double *alone = calloc((size_t)n * per, sizeof(double));
    double *together = calloc((size_t)n * per, sizeof(double));
    Job jobs[MAX_THREADS];
    pthread_t threads[MAX_THREADS];
    pthread_barrier_t barrier;
    for (int i = 0; i < n; i++) {
        jobs[i] = (Job){fmu, s, i, steps, alone + (size_t)i * per, NULL};
        run_job(&jobs[i]);
    }
    pthread_barrier_init(&barrier, NULL, (unsigned)n);
    for (int i = 0; i < n; i++) {
        jobs[i] = (Job){fmu, s, i, steps, together + (size_t)i * per, &barrier};
        pthread_create(&threads[i], NULL, run_job, &jobs[i]);
    }
    for (int i = 0; i < n; i++) {
        pthread_join(threads[i], NULL);
    }
    pthread_barrier_destroy(&barrier);
    int mismatches = 0, distinct = 0;
    for (int i = 0; i < n; i++) {
        if (memcmp(alone + (size_t)i * per, together + (size_t)i * per, per * sizeof(double)) !=
            0) {
            mismatches++;
            fprintf(stderr, "driver: thread %d differs from its run alone\n", i);
        }
        if (i > 0 && memcmp(alone, alone + (size_t)i * per, per * sizeof(double)) != 0) {
            distinct++;
        }
    }
    printf("threads: %d instances x %" PRIu64 " steps x %zu outputs: %d differ from the run "
           "alone; %d of %d traces differ from thread 0's (own inputs)\n",
           n, steps, s->out.n, mismatches, distinct, n - 1);
    free(alone);
    free(together);
    return mismatches == 0 ? 0 : 1;
}

/* ---- longrun --------------------------------------------------------------------------- */

static double ulps_between(double a, double b) {
    if (a == b) {
        return 0.0;
    }
    double ulp = nextafter(fmax(fabs(a), fabs(b)), INFINITY) - fmax(fabs(a), fabs(b));
    return fabs(a - b) / ulp;
}

static int run_longrun(const Fmu *fmu, const Setup *s, uint64_t steps, double max_ulps) {
    fmi2Component c = start(fmu, s, "longrun");
    uint64_t refused = 0;
    for (uint64_t k = 0; k < steps; k++) {
        if (fmu->do_step(c, (double)k * s->h, s->h, fmi2True) != fmi2OK) {
            if (refused++ == 0) {
                fprintf(stderr, "driver: fmi2DoStep refused at k = %" PRIu64 "\n", k);
            }
        }
    }
    double t = NAN;
    check(fmu->get_real_status(c, fmi2LastSuccessfulTime, &t), fmi2OK, "fmi2GetRealStatus");
    fmu->free_instance(c);
    double expected = (double)steps * s->h;
    double ulps = ulps_between(t, expected);
    printf("longrun: %" PRIu64 " steps of %.17g s, %" PRIu64 " refused; "
           "fmi2LastSuccessfulTime = %.17g s, expected %.17g s: %.3g ulps (%.3g s)\n",
           steps, s->h, refused, t, expected, ulps, t - expected);
    return (refused == 0 && ulps <= max_ulps) ? 0 : 1;
}

/* ---- main ------------------------------------------------------------------------------ */

static void usage(void) {
    fprintf(stderr,
            "usage: driver cycles  LIB GUID RESDIR N STEPS H IN OUT [PANIC_VR]\n"
            "       driver growth  LIB GUID RESDIR STEPS1 STEPS2 H IN OUT MAX_HEAP_B MAX_RSS_KB\n"
            "       driver threads LIB GUID RESDIR NTHREADS STEPS H IN OUT\n"
            "       driver longrun LIB GUID RESDIR STEPS H MAX_ULPS\n");
    exit(2);
}

int main(int argc, char **argv) {
    if (argc < 5) {
        usage();
    }
    verbose_log = getenv("DRIVER_VERBOSE") != NULL;
    const char *mode = argv[1];
    Fmu fmu;
    load(&fmu, argv[2]);
    Setup s = {.guid = argv[3]};
    snprintf(s.resource_uri, sizeof s.resource_uri, "file://%s", argv[4]);
    int status;
    if (strcmp(mode, "cycles") == 0 && (argc == 10 || argc == 11)) {
        s.h = strtod(argv[7], NULL);
        s.in = parse_vrs(argv[8]);
        s.out = parse_vrs(argv[9]);
        status = run_cycles(&fmu, &s, strtol(argv[5], NULL, 10), strtoull(argv[6], NULL, 10),
                            argc == 11 ? strtol(argv[10], NULL, 10) : -1);
    } else if (strcmp(mode, "growth") == 0 && argc == 12) {
        s.h = strtod(argv[7], NULL);
        s.in = parse_vrs(argv[8]);
        s.out = parse_vrs(argv[9]);
        status = run_growth(&fmu, &s, strtoull(argv[5], NULL, 10), strtoull(argv[6], NULL, 10),
                            strtol(argv[10], NULL, 10), strtol(argv[11], NULL, 10));
    } else if (strcmp(mode, "threads") == 0 && argc == 10) {
        s.h = strtod(argv[7], NULL);
        s.in = parse_vrs(argv[8]);
        s.out = parse_vrs(argv[9]);
        status = run_threads(&fmu, &s, (int)strtol(argv[5], NULL, 10),
                             strtoull(argv[6], NULL, 10));
    } else if (strcmp(mode, "longrun") == 0 && argc == 8) {
        s.h = strtod(argv[6], NULL);
        status = run_longrun(&fmu, &s, strtoull(argv[5], NULL, 10), strtod(argv[7], NULL));
    } else {
        usage();
    }
    /* With DRIVER_DLCLOSE set the library is closed as an importer may do (fmpy does):
     * whatever the FMU keeps in process-wide storage then shows as lost in valgrind's leak
     * summary. Without it the library stays loaded until exit. */
    if (getenv("DRIVER_DLCLOSE") != NULL) {
        dlclose(fmu.handle);
    }
    return status;
}
