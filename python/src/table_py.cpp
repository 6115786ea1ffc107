// volumetrics._core.Table: a vol::Table made from numpy arrays, its float64 ones borrowed, not copied.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include "bindings.h"
#include "vol/base/error.h"
#include "vol/base/text.h"
#include "vol/data/memory_columns.h"
#include "vol/data/table.h"

namespace py = pybind11;

namespace vol::python {

namespace {

// Keeps a numpy array alive for as long as a column borrows its memory; the last owner may let go of
// it on a thread without the GIL (a scene built while rendering), so the release takes the GIL.
std::shared_ptr<const void> keepAlive(const py::array& array) {
    auto* held = new py::object(array);
    return std::shared_ptr<const void>(held, [](const void* p) {
        py::gil_scoped_acquire gil;
        delete static_cast<const py::object*>(p);
    });
}

// A one-dimensional float64 array as column values: its memory, borrowed.
ColumnValues borrowDoubles(const py::array& a, const std::string& name) {
    if (a.ndim() != 1 || !py::isinstance<py::array_t<double>>(a) || a.dtype().kind() != 'f' || a.itemsize() != sizeof(double))
        throw InputError(fmt::format("column {}: expected a one-dimensional float64 array", name));
    const std::ptrdiff_t stride = a.strides(0);
    if (a.shape(0) > 1 && (stride <= 0 || stride % static_cast<std::ptrdiff_t>(sizeof(double)) != 0))
        throw InputError(fmt::format("column {}: expected an array with a positive stride of whole doubles", name));
    return ColumnValues::borrow(static_cast<const double*>(a.data()), static_cast<std::size_t>(a.shape(0)),
                                a.shape(0) > 1 ? stride / static_cast<std::ptrdiff_t>(sizeof(double)) : 1, keepAlive(a));
}

// One column from (kind, name, data...): "number" (float64 array: quantitative or ordinal, NaN
// missing), "time" (float64 seconds since 1970 UTC, NaN missing), "category" (int64 codes, -1
// missing, and the category texts).
Column makeColumn(const py::tuple& spec, const std::string& where) {
    if (spec.size() < 3) throw InputError("a column is (kind, name, values[, categories])");
    const std::string kind = spec[0].cast<std::string>(), name = spec[1].cast<std::string>();
    if (kind == "category") {
        const auto codes = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(spec[2]);
        if (!codes || codes.ndim() != 1) throw InputError(fmt::format("column {}: expected one-dimensional category codes", name));
        std::vector<std::string> categories = spec[3].cast<std::vector<std::string>>();
        py::gil_scoped_release unlocked;
        return categoryColumn(name, std::span(codes.data(), static_cast<std::size_t>(codes.shape(0))), std::move(categories), where);
    }
    ColumnValues values = borrowDoubles(spec[2].cast<py::array>(), name);
    py::gil_scoped_release unlocked;  // the scan reads memory only
    if (kind == "number") return numberColumn(name, std::move(values), where);
    if (kind == "time") return timeColumn(name, std::move(values), where);
    throw InputError(fmt::format("column {}: unknown kind {} (number, time or category)", name, kind));
}

std::shared_ptr<Table> fromColumns(const std::string& source, const py::list& specs) {
    std::vector<Column> columns(specs.size());
    // the numbers of every column scanned together (numberColumns: tiles of rows across the columns)
    std::vector<std::pair<std::string, ColumnValues>> numbers;
    std::vector<std::size_t> numberAt;
    for (std::size_t i = 0; i < specs.size(); ++i) {
        const py::tuple spec = specs[i].cast<py::tuple>();
        if (spec.size() >= 3 && spec[0].cast<std::string>() == "number") {
            const std::string name = spec[1].cast<std::string>();
            numbers.emplace_back(name, borrowDoubles(spec[2].cast<py::array>(), name));
            numberAt.push_back(i);
        } else {
            columns[i] = makeColumn(spec, source);
        }
    }
    {
        py::gil_scoped_release unlocked;  // the scan reads memory only
        std::vector<Column> made = numberColumns(std::move(numbers), source);
        for (std::size_t k = 0; k < made.size(); ++k) columns[numberAt[k]] = std::move(made[k]);
    }
    for (std::size_t c = 1; c < columns.size(); ++c)
        if (columns[c].size() != columns[0].size())
            throw InputError(fmt::format("{}: column {} has {} rows and column {} has {}", source, quotedText(columns[c].name), columns[c].size(),
                                         quotedText(columns[0].name), columns[0].size()));
    if (columns.empty() || columns[0].size() == 0) throw InputError(fmt::format("{}: no rows", source));
    return std::make_shared<Table>(source, std::move(columns));
}

const Column& columnNamed(const Table& t, const std::string& name) {
    const auto c = t.find(name);
    if (!c) throw py::key_error(name);
    return t.column(*c);
}

}  // namespace

void bindTable(py::module_& m) {
    py::class_<Table, std::shared_ptr<Table>>(m, "Table", "A table of records: typed columns, missing values (volumetrics.table makes one)")
        .def_static("_from_columns", &fromColumns, py::arg("source"), py::arg("columns"))
        .def_property_readonly("source", &Table::source)
        .def_property_readonly("rows", &Table::rows)
        .def_property_readonly("columns", &Table::columnNames)
        .def("__len__", &Table::rows)
        .def("kind", [](const Table& t, const std::string& name) { return std::string(kindName(columnNamed(t, name).kind)); })
        .def("categories", [](const Table& t, const std::string& name) { return columnNamed(t, name).categories; })
        .def(
            "values",
            [](const Table& t, const std::string& name) {
                // the numbers as a copy (codes of a nominal column, seconds of a time column; NaN where missing)
                const Column& c = columnNamed(t, name);
                py::array_t<double> out(static_cast<py::ssize_t>(c.size()));
                double* p = out.mutable_data();
                for (std::size_t i = 0; i < c.size(); ++i) p[i] = c.isMissing(i) ? std::nan("") : c.values[i];
                return out;
            },
            py::arg("name"))
        .def("_borrowed", [](const Table& t, const std::string& name) { return columnNamed(t, name).values.borrowed(); })
        .def("_address", [](const Table& t, const std::string& name) { return reinterpret_cast<std::uintptr_t>(columnNamed(t, name).values.data()); })
        .def("__repr__", [](const Table& t) { return fmt::format("<volumetrics.Table {}: {} rows, {} columns>", t.source(), t.rows(), t.columnCount()); });
}

}  // namespace vol::python
