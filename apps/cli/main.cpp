// volumetrics: 3D visual data mining with volume-rendered glyphs.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "commands.h"
#include "vol/base/error.h"

int main(int argc, char** argv) {
    CLI::App app{"Volumetrics: maps the dimensions of a table to volume-rendered glyphs in a 3D scatter plot"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "volumetrics 0.1.0");
    vol::cli::addInfoCommand(app);
    vol::cli::addGenerateCommand(app);
    vol::cli::addVolumeCommand(app);
    vol::cli::addRenderCommand(app);
    vol::cli::addPickCommand(app);
#ifdef VOL_HAVE_VIEWER
    vol::cli::addViewCommand(app);
#endif
    vol::cli::addBenchCommand(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const vol::InputError& e) {
        std::fprintf(stderr, "volumetrics: error: %s\n", e.what());
        return 2;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "volumetrics: error: out of memory\n");
        return 3;
    }
    return 0;
}
