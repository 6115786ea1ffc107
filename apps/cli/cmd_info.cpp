#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <memory>
#include <numeric>

#include "distributed.h"
#include "commands.h"
#include "info_table.h"
#include "vol/base/text.h"
#include "vol/data/time.h"
#include "vol/glyphs/glyph_type.h"
#include "vol/mapping/mapping.h"

namespace vol::cli {


void addInfoCommand(CLI::App& app) {
    auto spec = std::make_shared<SourceSpec>();
    CLI::App* cmd = app.add_subcommand("info", "Print the rows and, per column, kind, range, missing count and categories");
    cmd->add_option("source", spec->data, "CSV or SQLite file, or 2sphere (default)")
        ->check(nonEmpty("a CSV or SQLite file, a postgresql:// URI or 2sphere"));
    addSourceOptions(*cmd, *spec);
    cmd->callback([spec] {
        requireOneProcess("info");
        fmt::print("{}", infoText(loadSource(*spec)));
    });
}

}  // namespace vol::cli
