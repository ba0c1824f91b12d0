/* A host-side FMI 2.0 logger, written in C because a variadic callback cannot be
 * defined in stable Rust. It formats like a real host (vsnprintf into a buffer, as
 * fmpy does) and hands the text to a plain Rust callback. */
#include <stdarg.h>
#include <stdio.h>

typedef void (*sink_fn)(void *ctx, const char *instance, int status,
                        const char *category, const char *message);

typedef struct {
    sink_fn sink;
    void *ctx;
} test_env;

void test_logger(void *env, const char *instance, int status,
                 const char *category, const char *message, ...) {
    char buf[2048];
    va_list args;
    va_start(args, message);
    vsnprintf(buf, sizeof buf, message, args);
    va_end(args);
    test_env *e = (test_env *)env;
    if (e && e->sink) e->sink(e->ctx, instance ? instance : "(null)", status,
                              category ? category : "(null)", buf);
}
