#pragma once
// VOL_ASSERT guards against programmer mistakes; it stays on in every build type.
#include <cstdio>
#include <cstdlib>

#define VOL_ASSERT(cond, message)                                                                 \
    do {                                                                                          \
        if (!(cond)) {                                                                            \
            std::fprintf(stderr, "%s:%d: assertion failed: %s\n", __FILE__, __LINE__, (message)); \
            std::abort();                                                                         \
        }                                                                                         \
    } while (false)
