// volumetrics._core.Picture: a rendered picture, as numpy (H x W x 4 uint8, no copy) or a PNG file.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <fmt/format.h>

#include "bindings.h"
#include "vol/base/image.h"
#include "vol/base/output_path.h"
#include "vol/io/png.h"

namespace py = pybind11;

namespace vol::python {

void bindPicture(py::module_& m) {
    py::class_<RgbaImage, std::shared_ptr<RgbaImage>>(m, "Picture", "A rendered picture: 8-bit RGBA, rows top to bottom")
        .def_readonly("width", &RgbaImage::width)
        .def_readonly("height", &RgbaImage::height)
        .def(
            "to_numpy",
            [](const std::shared_ptr<RgbaImage>& self) {
                // a read-only view of the picture's pixels, which it keeps alive
                const auto w = static_cast<py::ssize_t>(self->width), h = static_cast<py::ssize_t>(self->height);
                py::array_t<std::uint8_t> a({h, w, py::ssize_t{4}}, {w * 4, py::ssize_t{4}, py::ssize_t{1}}, self->pixels.data(), py::cast(self));
                py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
                return a;
            },
            "The pixels as a read-only numpy array of shape (height, width, 4), dtype uint8 (RGBA), without a copy")
        .def(
            "save",
            [](const RgbaImage& self, const std::filesystem::path& path) {
                checkOutputFormat(path, "save", ".png", "save writes PNG pictures");
                checkOutputPath(path, "save");
                py::gil_scoped_release unlocked;
                writePng(path, self);
            },
            py::arg("path"), "Writes the picture as PNG (atomically: a temporary name, then renamed), the bytes render -o writes")
        .def("__repr__", [](const RgbaImage& p) { return fmt::format("<volumetrics.Picture {}x{}>", p.width, p.height); });
}

}  // namespace vol::python
