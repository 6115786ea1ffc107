// volumetrics._core's commands: render, describe, pick, info and load, each parsing its arguments
// with the command line's own CLI11 definitions (apps/cli: render_options.h, pick.h,
// scene_options.h), so that names, defaults, checks and messages are the CLI's.
#include <pybind11/stl.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "bindings.h"
#include "describe.h"
#include "info_table.h"
#include "pick.h"
#include "render_options.h"
#include "vol/base/error.h"
#include "vol/base/limits.h"

namespace py = pybind11;

namespace vol::python {

namespace {

// The flags as the command line gets them: "volumetrics COMMAND ARGS...". The limits the flags set
// (--memory-budget, --timeout, --max-rows) hold for this call only.
class Parsed {
public:
    Parsed(const std::string& command, const std::function<void(CLI::App&)>& addOptions) : limits_(resourceLimits()) {
        cmd_ = app_.add_subcommand(command);
        addOptions(*cmd_);
        cli::refuseEmptyValues(app_);
    }
    ~Parsed() { setResourceLimits(limits_); }
    Parsed(const Parsed&) = delete;
    Parsed& operator=(const Parsed&) = delete;

    void parse(const std::string& command, const std::vector<std::string>& args) {
        std::vector<std::string> words{"volumetrics", command};
        words.insert(words.end(), args.begin(), args.end());
        std::vector<char*> argv;
        for (std::string& w : words) argv.push_back(w.data());
        app_.parse(static_cast<int>(argv.size()), argv.data());
    }
    const CLI::App& cmd() const { return *cmd_; }

    /// Refuses a flag Python gives otherwise: "--out: FUNCTION returns the picture; WHAT".
    void refuse(const char* flag, const std::string& why) const {
        if (cli::flagGiven(*cmd_, flag)) throw InputError(fmt::format("{}: {}; leave it out", flag, why));
    }

private:
    ResourceLimits limits_;
    CLI::App app_{"volumetrics"};
    CLI::App* cmd_ = nullptr;
};

struct Rendered {
    std::shared_ptr<RgbaImage> picture;
    std::string description;  // describe(): the JSON render --describe writes
};

Rendered renderCommand(std::shared_ptr<Table> table, const std::vector<std::string>& args, bool describe) {
    const std::unique_lock lock = lockCommands();
    cli::RenderOptions o;
    Parsed parsed("render", [&](CLI::App& cmd) { cli::addRenderOptions(cmd, o); });
    parsed.parse("render", args);
    const char* function = describe ? "describe() returns what the picture shows" : "render() returns the picture";
    parsed.refuse("--out", std::string(function) + "; save it with picture.save(PATH)");
    parsed.refuse("--orbit", std::string(function) + " from one camera; turn it with azimuth=");
    parsed.refuse("--describe", "describe() returns the description as a dict");
    o.scene.table = std::move(table);
    const StereoSettings pair = cli::checkRenderFlags(parsed.cmd(), o);
    if (describe && pair.mode != StereoMode::Off) throw InputError("--stereo: describe() describes one view and --stereo draws two; leave it out");
    py::gil_scoped_release unlocked;
    cli::BuiltScene b = cli::buildScene(o.scene);
    cli::refuseUnmappedScales(b, o.scene);
    if (!o.exportPath.empty()) cli::checkExportRecordsPath(o.exportPath);
    cli::exportRecords(b, o.exportPath, "render");
    cli::requireRenderMemory(o, pair);
    GlyphResources resources(b.scene.prefs.resolution, b.scene.prefs.templateLevels);
    std::unique_ptr<FrameBackend> drawer = cli::makeRenderBackend(o);
    FrameList frame;
    Rendered r{std::make_shared<RgbaImage>(cli::renderFrame(b, o, pair, *drawer, resources, 0, frame)), {}};
    if (describe) r.description = cli::describeFrame(frame, b, "").dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
    return r;
}

std::string pickCommand(std::shared_ptr<Table> table, const std::vector<std::string>& args) {
    const std::unique_lock lock = lockCommands();
    cli::PickOptions o;
    Parsed parsed("pick", [&](CLI::App& cmd) { cli::addPickOptions(cmd, o); });
    parsed.parse("pick", args);
    o.scene.table = std::move(table);
    o.json = true;
    cli::checkPickFlags(parsed.cmd(), o);
    py::gil_scoped_release unlocked;
    return cli::runPick(parsed.cmd(), o);
}

std::shared_ptr<Table> loadCommand(const std::vector<std::string>& args) {
    const std::unique_lock lock = lockCommands();
    SourceSpec spec;
    Parsed parsed("load", [&](CLI::App& cmd) { cli::addSourceOptions(cmd, spec); });
    parsed.parse("load", args);
    py::gil_scoped_release unlocked;
    return std::make_shared<Table>(cli::loadSource(spec));
}

// Per column what info prints: name, kind, the range (numbers; text), missing, categories.
py::list infoRows(const Table& t) {
    py::list rows;
    for (const Column& c : t.columns()) {
        const auto r = c.range();
        py::dict row;
        row["name"] = c.name;
        row["kind"] = std::string(kindName(c.kind));
        row["min"] = r && c.kind != ColumnKind::Nominal ? py::cast(r->first) : py::none();
        row["max"] = r && c.kind != ColumnKind::Nominal ? py::cast(r->second) : py::none();
        row["missing"] = c.missingCount();
        row["range"] = cli::describeRange(c);
        row["categories"] = cli::describeCategories(c);
        rows.append(row);
    }
    return rows;
}

// Each flag of a command: its names, whether it takes a value, and the delimiter that splits one
// value into several (--at PX,PY), so that Python can write lists as the CLI reads them.
py::list flagsOf(const std::string& command) {
    cli::RenderOptions r;
    cli::PickOptions p;
    SourceSpec s;
    Parsed parsed(command, [&](CLI::App& cmd) {
        if (command == "render") cli::addRenderOptions(cmd, r);
        else if (command == "pick") cli::addPickOptions(cmd, p);
        else if (command == "load") cli::addSourceOptions(cmd, s);
        else throw InputError(fmt::format("unknown command {} (render, pick or load)", command));
    });
    py::list flags;
    for (const CLI::Option* opt : parsed.cmd().get_options()) {
        if (opt->get_lnames().empty() && opt->get_snames().empty()) continue;
        const char delimiter = opt->get_delimiter();
        flags.append(py::make_tuple(opt->get_lnames(), opt->get_snames(), opt->get_type_size_max() > 0,
                                    delimiter ? std::string(1, delimiter) : std::string()));
    }
    return flags;
}

}  // namespace

void bindCommands(py::module_& m) {
    m.def(
        "_render",
        [](std::shared_ptr<Table> table, const std::vector<std::string>& args) { return renderCommand(std::move(table), args, false).picture; },
        py::arg("table").none(true), py::arg("args"));
    m.def(
        "_describe",
        [](std::shared_ptr<Table> table, const std::vector<std::string>& args) { return renderCommand(std::move(table), args, true).description; },
        py::arg("table").none(true), py::arg("args"));
    m.def("_pick", &pickCommand, py::arg("table").none(true), py::arg("args"));
    m.def("_load", &loadCommand, py::arg("args"));
    m.def("_info_rows", &infoRows, py::arg("table"));
    m.def("_info_text", &cli::infoText, py::arg("table"));
    m.def("_flags", &flagsOf, py::arg("command"));
}

}  // namespace vol::python
