#pragma once
// The pieces of the extension volumetrics._core, each binding its part (module.cpp calls them).
#include <pybind11/pybind11.h>

#include <mutex>

namespace vol::python {

void bindTable(pybind11::module_& m);    // Table, and tables from numpy arrays (table_py.cpp)
void bindPicture(pybind11::module_& m);  // Picture: an RgbaImage as numpy, PNG (picture_py.cpp)
void bindCommands(pybind11::module_& m); // render, describe, pick, info, load, flags (commands_py.cpp)

/// Held while a command runs: the resource limits and glyph types the flags set are the process's,
/// so commands from several Python threads take turns (each with the GIL released meanwhile).
std::mutex& commandMutex();
/// commandMutex() taken, waited for without the GIL (another command may hold it while drawing).
std::unique_lock<std::mutex> lockCommands();

}  // namespace vol::python
