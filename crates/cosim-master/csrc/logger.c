/*
 * The importer's fmi2CallbackLogger (FMI 2.0 spec, section 2.1.5).
 *
 * The logger is a C variadic function: `message` is a printf format and the arguments that
 * follow it are its values. Stable Rust can not define a variadic function, so this file does
 * the one thing that needs C: format the message with vsnprintf and hand the finished text to
 * the Rust sink that the component environment names. Everything else (collecting, printing,
 * the instance name) is in Rust (src/loader/logging.rs).
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "fmi2.h"

/* Layout shared with `loader::logging::LogEnvironment` (#[repr(C)]): the component
 * environment pointer the master hands to fmi2Instantiate points to one of these. */
typedef struct {
    void (*sink)(void *context, fmi2String instance_name, fmi2Status status,
                 fmi2String category, fmi2String message);
    void *context;
} cosim_master_log_environment;

/* Messages up to this size are formatted on the stack; longer ones on the heap. */
enum { COSIM_MASTER_STACK_MESSAGE_BYTES = 1024 };

/* Has the type fmi2CallbackLogger of our header (include/fmi2.h). */
void cosim_master_logger(fmi2ComponentEnvironment component_environment,
                         fmi2String instance_name, fmi2Status status, fmi2String category,
                         fmi2String message, ...);

void cosim_master_logger(fmi2ComponentEnvironment component_environment,
                         fmi2String instance_name, fmi2Status status, fmi2String category,
                         fmi2String message, ...) {
    cosim_master_log_environment *environment = component_environment;
    if (environment == NULL || environment->sink == NULL) {
        return;
    }
    if (message == NULL) {
        environment->sink(environment->context, instance_name, status, category, "");
        return;
    }
    char stack_buffer[COSIM_MASTER_STACK_MESSAGE_BYTES];
    va_list arguments;
    va_start(arguments, message);
    int length = vsnprintf(stack_buffer, sizeof stack_buffer, message, arguments);
    va_end(arguments);
    if (length < 0) {
        /* A broken format: pass the format itself rather than lose the message. */
        environment->sink(environment->context, instance_name, status, category, message);
        return;
    }
    if ((size_t)length < sizeof stack_buffer) {
        environment->sink(environment->context, instance_name, status, category, stack_buffer);
        return;
    }
    char *heap_buffer = malloc((size_t)length + 1);
    if (heap_buffer == NULL) {
        environment->sink(environment->context, instance_name, status, category, stack_buffer);
        return;
    }
    va_start(arguments, message);
    vsnprintf(heap_buffer, (size_t)length + 1, message, arguments);
    va_end(arguments);
    environment->sink(environment->context, instance_name, status, category, heap_buffer);
    free(heap_buffer);
}

/* fmi2CallbackAllocateMemory and fmi2CallbackFreeMemory (spec 2.1.5): the C library's. */
void *cosim_master_allocate_memory(size_t count, size_t size);
void cosim_master_free_memory(void *object);

void *cosim_master_allocate_memory(size_t count, size_t size) { return calloc(count, size); }

void cosim_master_free_memory(void *object) { free(object); }

/* Checked by the compiler: these have the callback types of our header. */
const fmi2CallbackLogger cosim_master_logger_typed = cosim_master_logger;
const fmi2CallbackAllocateMemory cosim_master_allocate_memory_typed = cosim_master_allocate_memory;
const fmi2CallbackFreeMemory cosim_master_free_memory_typed = cosim_master_free_memory;
