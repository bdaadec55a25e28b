/*
 * check.h -- the pass/fail count of the C tests (selftest.c, unit_*.c): CHECK(cond, fmt, ...)
 * counts a pass, or counts a failure and prints "FAIL file:line: message" to stderr.  Each test
 * program includes it once and ends with its own "N passed, M failed" line from n_pass, n_fail.
 */
#ifndef SCOURSPH_TESTS_CHECK_H
#define SCOURSPH_TESTS_CHECK_H

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static int n_pass, n_fail;

static void check(int ok, const char *file, int line, const char *fmt, ...)
{
    if (ok) { n_pass++; return; }
    n_fail++;
    const char *base = strrchr(file, '/');
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "FAIL %s:%d: ", base ? base + 1 : file, line);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}
#define CHECK(cond, ...) check((cond) != 0, __FILE__, __LINE__, __VA_ARGS__)

#endif
