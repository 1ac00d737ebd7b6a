#pragma once
// Always-on invariant checks: a broken invariant is a bug in xquad, not bad input. It aborts with where and why
// (exit code 70 is reserved for internal errors caught by main; an abort here is louder on purpose).

#include <cstdio>
#include <cstdlib>

/// Aborts with file:line and `msg` when `cond` is false, in every build type.
#define XQ_DEMAND(cond, msg)                                                                             \
  do {                                                                                                   \
    if (!(cond)) {                                                                                       \
      std::fprintf(stderr, "xquad: internal error at %s:%d: %s (%s)\n", __FILE__, __LINE__, msg, #cond); \
      std::abort();                                                                                      \
    }                                                                                                    \
  } while (false)
