/* The host's fmi2CallbackLogger. The logger is variadic (printf-style), which
 * stable Rust cannot define, so this C function formats the message with
 * vsnprintf and hands the finished text to the Rust side
 * (hydroservo_host_log_sink in viewer/src/fmi2/mod.rs). */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

void hydroservo_host_log_sink(void *env, const char *instance, int status,
                              const char *category, const char *message);

void hydroservo_host_logger(void *env, const char *instance, int status,
                            const char *category, const char *message, ...) {
    char small[1024];
    char *text = small;
    va_list ap;
    if (message == NULL) {
        message = "";
    }
    va_start(ap, message);
    int n = vsnprintf(small, sizeof small, message, ap);
    va_end(ap);
    if (n < 0) {
        /* an invalid format: pass it on unformatted */
        hydroservo_host_log_sink(env, instance, status, category, message);
        return;
    }
    if ((size_t)n >= sizeof small) {
        char *big = malloc((size_t)n + 1);
        if (big != NULL) {
            va_start(ap, message);
            vsnprintf(big, (size_t)n + 1, message, ap);
            va_end(ap);
            text = big;
        }
    }
    hydroservo_host_log_sink(env, instance, status, category, text);
    if (text != small) {
        free(text);
    }
}
