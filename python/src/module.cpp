// volumetrics._core: the C++ side of the Python module volumetrics (python/volumetrics/__init__.py).
// Bad input raises ValueError with the command line's message (vol::InputError, CLI11's flag errors).
#include <pybind11/pybind11.h>

#include <CLI/CLI.hpp>

#include "bindings.h"
#include "vol/base/error.h"

namespace py = pybind11;

namespace vol::python {

std::mutex& commandMutex() {
    static std::mutex mutex;
    return mutex;
}

std::unique_lock<std::mutex> lockCommands() {
    std::unique_lock lock(commandMutex(), std::defer_lock);
    py::gil_scoped_release unlocked;
    lock.lock();
    return lock;
}

}  // namespace vol::python

PYBIND11_MODULE(_core, m) {
    m.doc() = "Volumetrics: volume-rendered glyphs in a 3D scatter plot (the C++ core; use the package volumetrics)";
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const vol::InputError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const CLI::Error& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        }
    });
    vol::python::bindTable(m);
    vol::python::bindPicture(m);
    vol::python::bindCommands(m);
}
