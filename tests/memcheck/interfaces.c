/*
 * interfaces.c -- the memory and thread checks of docs/robustness.md for the interfaces that
 * driver.c (FMI 2.0 Co-Simulation) does not drive: FMI 2.0 Model Exchange, FMI 3.0
 * Co-Simulation and FMI 3.0 Model Exchange. A small importer in C: it dlopens the FMU's
 * shared library and runs one check.
 *
 *   interfaces KIND cycles  LIB TOKEN RESDIR N STEPS H IN OUT NX
 *       N cycles of instantiate, initialize, STEPS steps of H s (inputs set, outputs read;
 *       Model Exchange: explicit Euler on the FMU's states and derivatives, the importer's
 *       own solver, with one event iteration half-way), one FMU state saved, serialized,
 *       deserialized, restored and freed, refused calls, terminate, free. Meant for valgrind.
 *   interfaces KIND threads LIB TOKEN RESDIR NTHREADS STEPS H IN OUT NX
 *       NTHREADS instances, each with its own input signal, run alone one after the other and
 *       then all at once in NTHREADS threads: every output of every step must be identical
 *       to the bit between the two runs.
 *
 * KIND: me2 (FMI 2.0 Model Exchange), cs3 (FMI 3.0 Co-Simulation), me3 (FMI 3.0 Model
 * Exchange). TOKEN: the GUID (FMI 2.0) or the instantiationToken (FMI 3.0). RESDIR: the
 * unpacked FMU's resources folder (a file URI for FMI 2.0, a path ending in '/' for FMI 3.0,
 * as the standards ask). IN and OUT: comma-separated value references of Real / Float64
 * inputs and outputs, each optionally with ":count" for an FMI 3.0 array ("-" for none). NX:
 * the number of continuous states (0 for cs3).
 * Exit status 0 when the check holds, 1 when it does not, 2 on a usage or setup error.
 *
 * Uses only this project's include/fmi2.h and include/fmi3.h.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <inttypes.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2.h"
#include "fmi3.h"

#define MAX_VALUES 64
#define MAX_THREADS 64
/* Amplitude of the test input signals: inside [-1, 1], the range of the saturating inputs. */
#define INPUT_AMPLITUDE 0.8
/* Angular frequency of the test input signals, rad per step. */
#define INPUT_RATE 0.01

static void *symbol(void *handle, const char *name) {
    void *f = dlsym(handle, name);
    if (f == NULL) {
        fprintf(stderr, "interfaces: %s not found: %s\n", name, dlerror());
        exit(2);
    }
    return f;
}
#define BIND(fmu, field, name) ((fmu)->field = symbol((fmu)->handle, name))

static void fail(const char *what, int status) {
    fprintf(stderr, "interfaces: %s returned status %d\n", what, status);
    exit(1);
}
/* FMI 2.0 and 3.0 number their statuses alike: OK 0, Warning 1, Discard 2, Error 3. */
#define CHECK(call, at_most)                                                                   \
    do {                                                                                       \
        int status_ = (int)(call);                                                             \
        if (status_ > (at_most)) fail(#call, status_);                                         \
    } while (0)
#define OK 0
#define WARNING 1
#define ERROR 3

/* ---- Loggers ---------------------------------------------------------------------------- */

static atomic_long messages_seen;

static void logger2(fmi2ComponentEnvironment env, fmi2String instance_name, fmi2Status status,
                    fmi2String category, fmi2String message, ...) {
    char text[1024];
    va_list args;
    va_start(args, message);
    vsnprintf(text, sizeof text, message, args);
    va_end(args);
    (void)env, (void)instance_name, (void)status, (void)category;
    atomic_fetch_add(&messages_seen, 1);
}
static const fmi2CallbackFunctions callbacks2 = {logger2, calloc, free, NULL, NULL};

static void logger3(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                    fmi3String message) {
    /* Read the whole message, so that valgrind sees a message that is not a C string. */
    volatile size_t length = message != NULL ? strlen(message) : 0;
    (void)env, (void)status, (void)category, (void)length;
    atomic_fetch_add(&messages_seen, 1);
}

/* ---- The FMU's functions ---------------------------------------------------------------- */

typedef enum { ME2, CS3, ME3 } Kind;

typedef struct {
    Kind kind;
    void *handle;
    /* FMI 2.0 */
    fmi2InstantiateTYPE *instantiate2;
    fmi2FreeInstanceTYPE *free2;
    fmi2SetupExperimentTYPE *setup2;
    fmi2EnterInitializationModeTYPE *enter_init2;
    fmi2ExitInitializationModeTYPE *exit_init2;
    fmi2TerminateTYPE *terminate2;
    fmi2GetRealTYPE *get_real2;
    fmi2SetRealTYPE *set_real2;
    fmi2EnterEventModeTYPE *enter_event2;
    fmi2NewDiscreteStatesTYPE *new_discrete_states2;
    fmi2EnterContinuousTimeModeTYPE *enter_continuous2;
    fmi2CompletedIntegratorStepTYPE *completed2;
    fmi2SetTimeTYPE *set_time2;
    fmi2SetContinuousStatesTYPE *set_states2;
    fmi2GetContinuousStatesTYPE *get_states2;
    fmi2GetDerivativesTYPE *get_derivatives2;
    fmi2GetFMUstateTYPE *get_state2;
    fmi2SetFMUstateTYPE *set_state2;
    fmi2FreeFMUstateTYPE *free_state2;
    fmi2SerializedFMUstateSizeTYPE *size2;
    fmi2SerializeFMUstateTYPE *serialize2;
    fmi2DeSerializeFMUstateTYPE *deserialize2;
    /* FMI 3.0 */
    fmi3InstantiateCoSimulationTYPE *instantiate_cs3;
    fmi3InstantiateModelExchangeTYPE *instantiate_me3;
    fmi3FreeInstanceTYPE *free3;
    fmi3EnterInitializationModeTYPE *enter_init3;
    fmi3ExitInitializationModeTYPE *exit_init3;
    fmi3TerminateTYPE *terminate3;
    fmi3GetFloat64TYPE *get_float3;
    fmi3SetFloat64TYPE *set_float3;
    fmi3DoStepTYPE *do_step3;
    fmi3EnterEventModeTYPE *enter_event3;
    fmi3UpdateDiscreteStatesTYPE *update_discrete3;
    fmi3EnterContinuousTimeModeTYPE *enter_continuous3;
    fmi3CompletedIntegratorStepTYPE *completed3;
    fmi3SetTimeTYPE *set_time3;
    fmi3SetContinuousStatesTYPE *set_states3;
    fmi3GetContinuousStatesTYPE *get_states3;
    fmi3GetContinuousStateDerivativesTYPE *get_derivatives3;
    fmi3GetNumberOfContinuousStatesTYPE *count_states3;
    fmi3GetFMUStateTYPE *get_state3;
    fmi3SetFMUStateTYPE *set_state3;
    fmi3FreeFMUStateTYPE *free_state3;
    fmi3SerializedFMUStateSizeTYPE *size3;
    fmi3SerializeFMUStateTYPE *serialize3;
    fmi3DeserializeFMUStateTYPE *deserialize3;
} Fmu;

static void load(Fmu *fmu, const char *path) {
    fmu->handle = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (fmu->handle == NULL) {
        fprintf(stderr, "interfaces: dlopen(%s): %s\n", path, dlerror());
        exit(2);
    }
    if (fmu->kind == ME2) {
        BIND(fmu, instantiate2, "fmi2Instantiate");
        BIND(fmu, free2, "fmi2FreeInstance");
        BIND(fmu, setup2, "fmi2SetupExperiment");
        BIND(fmu, enter_init2, "fmi2EnterInitializationMode");
        BIND(fmu, exit_init2, "fmi2ExitInitializationMode");
        BIND(fmu, terminate2, "fmi2Terminate");
        BIND(fmu, get_real2, "fmi2GetReal");
        BIND(fmu, set_real2, "fmi2SetReal");
        BIND(fmu, enter_event2, "fmi2EnterEventMode");
        BIND(fmu, new_discrete_states2, "fmi2NewDiscreteStates");
        BIND(fmu, enter_continuous2, "fmi2EnterContinuousTimeMode");
        BIND(fmu, completed2, "fmi2CompletedIntegratorStep");
        BIND(fmu, set_time2, "fmi2SetTime");
        BIND(fmu, set_states2, "fmi2SetContinuousStates");
        BIND(fmu, get_states2, "fmi2GetContinuousStates");
        BIND(fmu, get_derivatives2, "fmi2GetDerivatives");
        BIND(fmu, get_state2, "fmi2GetFMUstate");
        BIND(fmu, set_state2, "fmi2SetFMUstate");
        BIND(fmu, free_state2, "fmi2FreeFMUstate");
        BIND(fmu, size2, "fmi2SerializedFMUstateSize");
        BIND(fmu, serialize2, "fmi2SerializeFMUstate");
        BIND(fmu, deserialize2, "fmi2DeSerializeFMUstate");
        return;
    }
    BIND(fmu, instantiate_cs3, "fmi3InstantiateCoSimulation");
    BIND(fmu, instantiate_me3, "fmi3InstantiateModelExchange");
    BIND(fmu, free3, "fmi3FreeInstance");
    BIND(fmu, enter_init3, "fmi3EnterInitializationMode");
    BIND(fmu, exit_init3, "fmi3ExitInitializationMode");
    BIND(fmu, terminate3, "fmi3Terminate");
    BIND(fmu, get_float3, "fmi3GetFloat64");
    BIND(fmu, set_float3, "fmi3SetFloat64");
    BIND(fmu, do_step3, "fmi3DoStep");
    BIND(fmu, enter_event3, "fmi3EnterEventMode");
    BIND(fmu, update_discrete3, "fmi3UpdateDiscreteStates");
    BIND(fmu, enter_continuous3, "fmi3EnterContinuousTimeMode");
    BIND(fmu, completed3, "fmi3CompletedIntegratorStep");
    BIND(fmu, set_time3, "fmi3SetTime");
    BIND(fmu, set_states3, "fmi3SetContinuousStates");
    BIND(fmu, get_states3, "fmi3GetContinuousStates");
    BIND(fmu, get_derivatives3, "fmi3GetContinuousStateDerivatives");
    BIND(fmu, count_states3, "fmi3GetNumberOfContinuousStates");
    BIND(fmu, get_state3, "fmi3GetFMUState");
    BIND(fmu, set_state3, "fmi3SetFMUState");
    BIND(fmu, free_state3, "fmi3FreeFMUState");
    BIND(fmu, size3, "fmi3SerializedFMUStateSize");
    BIND(fmu, serialize3, "fmi3SerializeFMUState");
    BIND(fmu, deserialize3, "fmi3DeserializeFMUState");
}

/* ---- Value references -------------------------------------------------------------------- */

typedef struct {
    unsigned int vr[MAX_VALUES];
    size_t count[MAX_VALUES]; /* values of each: 1, or an FMI 3.0 array's size */
    size_t n;                 /* value references */
    size_t values; /* values: the sum of the arrays' sizes */
} VrList;

static VrList parse_vrs(const char *text) {
    VrList list = {.n = 0, .values = 0};
    if (strcmp(text, "-") == 0) {
        return list;
    }
    const char *p = text;
    while (*p != '\0' && list.n < MAX_VALUES) {
        char *end;
        list.vr[list.n] = (unsigned int)strtoul(p, &end, 10);
        size_t count = 1;
        if (*end == ':') {
            count = strtoul(end + 1, &end, 10);
        }
        list.count[list.n++] = count;
        list.values += count;
        if (end == p || list.values > MAX_VALUES || (*end != ',' && *end != '\0')) {
            fprintf(stderr, "interfaces: bad value reference list %s\n", text);
            exit(2);
        }
        p = (*end == ',') ? end + 1 : end;
    }
    return list;
}

typedef struct {
    const Fmu *fmu;
    const char *token;
    char resources[4096];
    VrList in;
    VrList out;
    size_t nx;
    double h;
} Setup;

/* The input signal of instance `id` at step `k`: a sine of its own phase. */
static double input_value(int id, size_t j, uint64_t k) {
    return INPUT_AMPLITUDE * sin(INPUT_RATE * (double)k + 0.37 * (id + 1) + 0.11 * (double)j);
}

/* ---- One instance, whatever its interface ----------------------------------------------- */

typedef struct {
    const Setup *s;
    void *c;
    int id;
} Instance;

static Instance start(const Setup *s, int id, const char *name) {
    const Fmu *f = s->fmu;
    Instance inst = {.s = s, .c = NULL, .id = id};
    if (f->kind == ME2) {
        inst.c = f->instantiate2(name, fmi2ModelExchange, s->token, s->resources, &callbacks2,
                                 fmi2False, fmi2False);
    } else if (f->kind == CS3) {
        inst.c = f->instantiate_cs3(name, s->token, s->resources, fmi3False, fmi3False,
                                    fmi3False, fmi3False, NULL, 0, NULL, logger3, NULL);
    } else {
        inst.c = f->instantiate_me3(name, s->token, s->resources, fmi3False, fmi3False, NULL,
                                    logger3);
    }
    if (inst.c == NULL) {
        fprintf(stderr, "interfaces: instantiating %s returned NULL\n", name);
        exit(1);
    }
    if (f->kind == ME2) {
        CHECK(f->setup2(inst.c, fmi2False, 0.0, 0.0, fmi2False, 0.0), OK);
        CHECK(f->enter_init2(inst.c), OK);
        CHECK(f->exit_init2(inst.c), OK);
    } else {
        CHECK(f->enter_init3(inst.c, fmi3False, 0.0, 0.0, fmi3False, 0.0), OK);
        CHECK(f->exit_init3(inst.c), OK);
    }
    if (f->kind == ME3) {
        size_t nx = 0;
        CHECK(f->count_states3(inst.c, &nx), OK);
        if (nx != s->nx) {
            fprintf(stderr, "interfaces: %zu continuous states, the description has %zu\n", nx,
                    s->nx);
            exit(1);
        }
    }
    return inst;
}

/* Model Exchange: the event iteration (discrete states until none need an update), then
 * continuous-time mode. Called in event mode (after initialization, or after entering it). */
static void settle(const Instance *inst) {
    const Fmu *f = inst->s->fmu;
    if (f->kind == ME2) {
        fmi2EventInfo info = {.newDiscreteStatesNeeded = fmi2True};
        for (int i = 0; info.newDiscreteStatesNeeded && i < 100; i++) {
            CHECK(f->new_discrete_states2(inst->c, &info), OK);
        }
        CHECK(f->enter_continuous2(inst->c), OK);
    } else if (f->kind == ME3) {
        fmi3Boolean again = fmi3True, terminate, nominals, values, next_defined;
        fmi3Float64 next;
        for (int i = 0; again && i < 100; i++) {
            CHECK(f->update_discrete3(inst->c, &again, &terminate, &nominals, &values,
                                      &next_defined, &next),
                  OK);
        }
        CHECK(f->enter_continuous3(inst->c), OK);
    }
}

static void set_inputs(const Instance *inst, uint64_t k) {
    const Setup *s = inst->s;
    double in[MAX_VALUES];
    for (size_t j = 0; j < s->in.values; j++) {
        in[j] = input_value(inst->id, j, k);
    }
    if (s->in.n == 0) {
        return;
    }
    if (s->fmu->kind == ME2) {
        CHECK(s->fmu->set_real2(inst->c, s->in.vr, s->in.n, in), WARNING);
    } else {
        CHECK(s->fmu->set_float3(inst->c, s->in.vr, s->in.n, in, s->in.values), WARNING);
    }
}

static void get_outputs(const Instance *inst, double *out) {
    const Setup *s = inst->s;
    if (s->out.n == 0) {
        return;
    }
    if (s->fmu->kind == ME2) {
        CHECK(s->fmu->get_real2(inst->c, s->out.vr, s->out.n, out), OK);
    } else {
        CHECK(s->fmu->get_float3(inst->c, s->out.vr, s->out.n, out, s->out.values), OK);
    }
}

/* One explicit Euler step of the importer's own solver: x(t + h) = x(t) + h f(x(t), t). */
static void euler_step(const Instance *inst, double t) {
    const Setup *s = inst->s;
    const Fmu *f = s->fmu;
    double x[MAX_VALUES], dx[MAX_VALUES];
    if (f->kind == ME2) {
        fmi2Boolean enter_event = fmi2False, terminate = fmi2False;
        CHECK(f->set_time2(inst->c, t), OK);
        CHECK(f->get_states2(inst->c, x, s->nx), OK);
        CHECK(f->get_derivatives2(inst->c, dx, s->nx), OK);
        for (size_t i = 0; i < s->nx; i++) x[i] += s->h * dx[i];
        CHECK(f->set_time2(inst->c, t + s->h), OK);
        CHECK(f->set_states2(inst->c, x, s->nx), OK);
        CHECK(f->completed2(inst->c, fmi2True, &enter_event, &terminate), OK);
    } else {
        fmi3Boolean enter_event = fmi3False, terminate = fmi3False;
        CHECK(f->set_time3(inst->c, t), OK);
        CHECK(f->get_states3(inst->c, x, s->nx), OK);
        CHECK(f->get_derivatives3(inst->c, dx, s->nx), OK);
        for (size_t i = 0; i < s->nx; i++) x[i] += s->h * dx[i];
        CHECK(f->set_time3(inst->c, t + s->h), OK);
        CHECK(f->set_states3(inst->c, x, s->nx), OK);
        CHECK(f->completed3(inst->c, fmi3True, &enter_event, &terminate), OK);
    }
}

/* Step k: inputs set, the step from t = k h (the FMU's, or the importer's Euler step), outputs
 * read into `out`. */
static void step(const Instance *inst, uint64_t k, double *out) {
    const Setup *s = inst->s;
    double t = (double)k * s->h;
    set_inputs(inst, k);
    if (s->fmu->kind == CS3) {
        fmi3Boolean event = fmi3False, terminate = fmi3False, early = fmi3False;
        fmi3Float64 last = 0.0;
        CHECK(s->fmu->do_step3(inst->c, t, s->h, fmi3True, &event, &terminate, &early, &last),
              WARNING);
    } else {
        euler_step(inst, t);
    }
    get_outputs(inst, out);
}

/* Model Exchange: an event iteration at the current time, as an importer does at a time
 * event of its own (a sample of its controller). */
static void event_iteration(const Instance *inst) {
    const Fmu *f = inst->s->fmu;
    if (f->kind == ME2) {
        CHECK(f->enter_event2(inst->c), OK);
    } else if (f->kind == ME3) {
        CHECK(f->enter_event3(inst->c), OK);
    } else {
        return;
    }
    settle(inst);
}

/* Saves, serializes, deserializes and restores a state, refuses a truncated one, frees both. */
static void state_round_trip(const Instance *inst) {
    const Fmu *f = inst->s->fmu;
    void *state = NULL, *copy = NULL, *refused = NULL;
    size_t size = 0;
    unsigned char *bytes;
    if (f->kind == ME2) {
        CHECK(f->get_state2(inst->c, &state), OK);
        CHECK(f->size2(inst->c, state, &size), OK);
        bytes = malloc(size);
        CHECK(f->serialize2(inst->c, state, (fmi2Byte *)bytes, size), OK);
        CHECK(f->deserialize2(inst->c, (fmi2Byte *)bytes, size, &copy), OK);
        if (f->deserialize2(inst->c, (fmi2Byte *)bytes, size / 2, &refused) != fmi2Error ||
            refused != NULL) {
            fprintf(stderr, "interfaces: a truncated state was not refused\n");
            exit(1);
        }
        CHECK(f->set_state2(inst->c, copy), OK);
        CHECK(f->free_state2(inst->c, &copy), OK);
        CHECK(f->free_state2(inst->c, &state), OK);
    } else {
        CHECK(f->get_state3(inst->c, &state), OK);
        CHECK(f->size3(inst->c, state, &size), OK);
        bytes = malloc(size);
        CHECK(f->serialize3(inst->c, state, bytes, size), OK);
        CHECK(f->deserialize3(inst->c, bytes, size, &copy), OK);
        if (f->deserialize3(inst->c, bytes, size / 2, &refused) != fmi3Error ||
            refused != NULL) {
            fprintf(stderr, "interfaces: a truncated state was not refused\n");
            exit(1);
        }
        CHECK(f->set_state3(inst->c, copy), OK);
        CHECK(f->free_state3(inst->c, &copy), OK);
        CHECK(f->free_state3(inst->c, &state), OK);
    }
    free(bytes);
}

/* Calls the FMU must refuse with fmi2Error / fmi3Error, each building a message. */
static void refused_calls(const Instance *inst) {
    const Setup *s = inst->s;
    const Fmu *f = s->fmu;
    double nan_value[MAX_VALUES];
    for (size_t j = 0; j < MAX_VALUES; j++) nan_value[j] = NAN;
    int status;
    if (s->in.n > 0) {
        status = f->kind == ME2 ? (int)f->set_real2(inst->c, s->in.vr, 1, nan_value)
                                : (int)f->set_float3(inst->c, s->in.vr, 1, nan_value,
                                                     s->in.count[0]);
        if (status != ERROR) fail("setting a NaN input (expected an error)", status);
    }
    if (f->kind == CS3) {
        fmi3Boolean event, terminate, early;
        fmi3Float64 last;
        status = (int)f->do_step3(inst->c, -1.0, s->h, fmi3True, &event, &terminate, &early,
                                  &last);
        if (status != ERROR) fail("a step from a wrong time (expected an error)", status);
    } else {
        status = f->kind == ME2 ? (int)f->set_time2(inst->c, NAN)
                                : (int)f->set_time3(inst->c, NAN);
        if (status != ERROR) fail("setting the time to NaN (expected an error)", status);
        double x[MAX_VALUES];
        for (size_t i = 0; i < MAX_VALUES; i++) x[i] = NAN;
        status = f->kind == ME2 ? (int)f->set_states2(inst->c, x, s->nx)
                                : (int)f->set_states3(inst->c, x, s->nx);
        if (status != ERROR) fail("setting NaN states (expected an error)", status);
    }
}

static void finish(const Instance *inst) {
    const Fmu *f = inst->s->fmu;
    if (f->kind == ME2) {
        CHECK(f->terminate2(inst->c), OK);
        f->free2(inst->c);
    } else {
        CHECK(f->terminate3(inst->c), OK);
        f->free3(inst->c);
    }
}

/* ---- cycles ------------------------------------------------------------------------------ */

static int run_cycles(const Setup *s, long cycles, uint64_t steps) {
    double out[MAX_VALUES];
    for (long n = 0; n < cycles; n++) {
        Instance inst = start(s, 0, "memcheck");
        settle(&inst);
        for (uint64_t k = 0; k < steps; k++) {
            step(&inst, k, out);
            if (k == steps / 2) {
                event_iteration(&inst);
                state_round_trip(&inst);
            }
        }
        refused_calls(&inst);
        finish(&inst);
    }
    printf("cycles: %ld cycles of %" PRIu64 " steps, %ld messages\n", cycles, steps,
           atomic_load(&messages_seen));
    return 0;
}

/* ---- threads ----------------------------------------------------------------------------- */

typedef struct {
    const Setup *s;
    int id;
    uint64_t steps;
    double *trace; /* steps x out.values */
} Job;

static void *run_job(void *arg) {
    Job *job = arg;
    char name[32];
    snprintf(name, sizeof name, "thread%d", job->id);
    Instance inst = start(job->s, job->id, name);
    settle(&inst);
    for (uint64_t k = 0; k < job->steps; k++) {
        step(&inst, k, job->trace + k * job->s->out.values);
    }
    finish(&inst);
    return NULL;
}

static int run_threads(const Setup *s, int nthreads, uint64_t steps) {
    if (nthreads < 1 || nthreads > MAX_THREADS) {
        fprintf(stderr, "interfaces: 1 to %d threads\n", MAX_THREADS);
        return 2;
    }
    size_t per = steps * s->out.values;
    Job alone[MAX_THREADS], together[MAX_THREADS];
    pthread_t threads[MAX_THREADS];
    for (int i = 0; i < nthreads; i++) {
        alone[i] = (Job){s, i, steps, calloc(per, sizeof(double))};
        together[i] = (Job){s, i, steps, calloc(per, sizeof(double))};
        run_job(&alone[i]);
    }
    for (int i = 0; i < nthreads; i++) {
        if (pthread_create(&threads[i], NULL, run_job, &together[i]) != 0) {
            fprintf(stderr, "interfaces: pthread_create failed\n");
            return 2;
        }
    }
    for (int i = 0; i < nthreads; i++) pthread_join(threads[i], NULL);
    size_t differ = 0;
    int traces_differ = 0;
    for (int i = 0; i < nthreads; i++) {
        for (size_t j = 0; j < per; j++) {
            differ += memcmp(&alone[i].trace[j], &together[i].trace[j], sizeof(double)) != 0;
        }
        if (i > 0 && memcmp(alone[i].trace, alone[0].trace, per * sizeof(double)) != 0) {
            traces_differ++;
        }
    }
    printf("threads: %d instances x %" PRIu64 " steps x %zu outputs: %zu differ from the run "
           "alone; %d of %d traces differ from thread 0's\n",
           nthreads, steps, s->out.values, differ, traces_differ, nthreads - 1);
    for (int i = 0; i < nthreads; i++) {
        free(alone[i].trace);
        free(together[i].trace);
    }
    return differ == 0 ? 0 : 1;
}

int main(int argc, char **argv) {
    if (argc != 12) {
        fprintf(stderr, "usage: interfaces me2|cs3|me3 cycles|threads LIB TOKEN RESDIR N STEPS "
                        "H IN OUT NX\n");
        return 2;
    }
    Fmu fmu = {0};
    if (strcmp(argv[1], "me2") == 0) {
        fmu.kind = ME2;
    } else if (strcmp(argv[1], "cs3") == 0) {
        fmu.kind = CS3;
    } else if (strcmp(argv[1], "me3") == 0) {
        fmu.kind = ME3;
    } else {
        fprintf(stderr, "interfaces: unknown kind %s\n", argv[1]);
        return 2;
    }
    load(&fmu, argv[3]);
    Setup s = {.fmu = &fmu, .token = argv[4]};
    snprintf(s.resources, sizeof s.resources, fmu.kind == ME2 ? "file://%s" : "%s/", argv[5]);
    s.h = strtod(argv[8], NULL);
    s.in = parse_vrs(argv[9]);
    s.out = parse_vrs(argv[10]);
    s.nx = strtoul(argv[11], NULL, 10);
    if (s.nx > MAX_VALUES || (fmu.kind != CS3 && s.nx == 0)) {
        fprintf(stderr, "interfaces: NX must be 1 to %d for Model Exchange\n", MAX_VALUES);
        return 2;
    }
    long n = strtol(argv[6], NULL, 10);
    uint64_t steps = strtoull(argv[7], NULL, 10);
    int status;
    if (strcmp(argv[2], "cycles") == 0) {
        status = run_cycles(&s, n, steps);
    } else if (strcmp(argv[2], "threads") == 0) {
        status = run_threads(&s, (int)n, steps);
    } else {
        fprintf(stderr, "interfaces: unknown check %s\n", argv[2]);
        return 2;
    }
    if (getenv("DRIVER_DLCLOSE") != NULL) {
        dlclose(fmu.handle);
    }
    return status;
}
