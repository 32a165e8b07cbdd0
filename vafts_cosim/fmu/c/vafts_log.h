/* The failure message of both FMU cores, "function: reason": vafts_core.c (the co-simulation FMUs) and
 * vafts_me_core.c (the Model Exchange plant) format it here, into one bound. Header-only (a static
 * function), so each FMU's sources/ compile standalone with no file more to list in <SourceFiles>. */
#ifndef VAFTS_LOG_H
#define VAFTS_LOG_H

#include <stdarg.h>
#include <stdio.h>

/* the size of a message handed to an importer's logger, its terminating NUL included */
#define VAFTS_MESSAGE_SIZE 1024

/* Write "function: " (nothing for a NULL function) and then `format` with `ap` into message,
 * truncated to VAFTS_MESSAGE_SIZE and always NUL-terminated. */
static void vafts_format(char message[VAFTS_MESSAGE_SIZE], const char *function, const char *format, va_list ap) {
    int n = function ? snprintf(message, VAFTS_MESSAGE_SIZE, "%s: ", function) : 0;
    if (n < 0) {
        n = 0;
        message[0] = '\0';
    }
    if (n >= VAFTS_MESSAGE_SIZE - 1) return; /* the function's name alone fills it (terminated by snprintf) */
    if (vsnprintf(message + n, VAFTS_MESSAGE_SIZE - (size_t)n, format, ap) < 0) message[n] = '\0';
}

#endif
