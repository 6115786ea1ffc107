#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <memory>
#include <numeric>

#include "distributed.h"
#include "commands.h"
#include "info_table.h"
#include "vol/base/error.h"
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
    struct Suggest {
        bool on = false, json = false;
        std::string glyph = kDefaultGlyphType;
    };
    auto suggest = std::make_shared<Suggest>();
    cmd->add_flag("--suggest", suggest->on,
                  "Propose a mapping: the dimensions ranked (spread, distinct values, missing share; near-duplicates passed over) "
                  "onto the features by strength (position > colour > size > shape > texture), one line of reasons each");
    cmd->add_flag("--json", suggest->json, "With --suggest: the proposal as JSON");
    cmd->add_option("--glyph", suggest->glyph, "With --suggest: the glyph type to map")->capture_default_str();
    cmd->callback([spec, suggest] {
        requireOneProcess("info");
        if (!suggest->on && (suggest->json || suggest->glyph != kDefaultGlyphType))
            throw InputError(suggest->json ? "info --json: only with --suggest" : "info --glyph: only with --suggest");
        const GlyphType* type = findGlyphType(suggest->glyph);
        if (!type) throw InputError(fmt::format("info --glyph {}: unknown glyph type; expected one of: {}", shownText(suggest->glyph), glyphTypeNames()));
        const Table table = loadSource(*spec);
        if (!suggest->on) fmt::print("{}", infoText(table));
        else fmt::print("{}", suggest->json ? suggestionJson(table, *type) : suggestionText(table, *type));
    });
}

}  // namespace vol::cli
