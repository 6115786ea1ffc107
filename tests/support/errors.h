#pragma once
// The message of the InputError a call throws, for tests of error messages.
#include <string>
#include <utility>

#include "vol/base/error.h"

namespace vol::test {

/// What `f()` says in its InputError, or "(no InputError thrown)".
template <class F>
std::string messageOf(F&& f) {
    try {
        std::forward<F>(f)();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError thrown)";
}

}  // namespace vol::test
