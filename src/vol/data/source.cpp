#include "vol/data/source.h"

#include <fmt/format.h>

#include <cstring>
#include <filesystem>
#include <span>
#include <vector>

#include "vol/base/error.h"
#include "vol/base/input_file.h"
#include "vol/base/text.h"
#include "vol/data/column_builder.h"
#include "vol/data/csv_reader.h"
#include "vol/data/postgres_source.h"
#include "vol/data/sqlite_source.h"
#include "vol/data/two_sphere.h"

namespace vol {

namespace {

// The generator's columns, read again under the kinds --kind gives them: each value through a
// builder of that kind, as the text it is written as (numbers in shortest round-trip form).
Table withKinds(Table table, std::span<const KindOverride> kinds) {
    if (kinds.empty()) return table;
    const std::vector<std::string> names = table.columnNames();
    const std::vector<const KindOverride*> forced = matchKindOverrides(kinds, names, table.source());
    std::vector<Column> columns = table.columns();
    for (std::size_t c = 0; c < columns.size(); ++c) {
        if (!forced[c]) continue;
        ColumnBuilder b(names[c], {.forced = forced[c]});
        for (std::size_t r = 0; r < columns[c].size(); ++r) {
            if (columns[c].isMissing(r)) {
                b.addMissing();
                continue;
            }
            if (b.addText(columns[c].rawText(r), true) != ColumnBuilder::Result::Ok)
                throw InputError(fmt::format("{}: row {}, column {}: {}", table.source(), r + 1, quotedText(names[c]), b.error()));
        }
        columns[c] = std::move(b).finish();
    }
    return Table(table.source(), std::move(columns));
}

Table load(const SourceSpec& spec, const std::vector<KindOverride>& kinds) {
    if (spec.data.empty() || spec.data == "2sphere") {
        if (!spec.table.empty() || !spec.query.empty())
            throw InputError("--table and --query need a database given with --data");
        return withKinds(generateTwoSphere({.records = spec.records, .seed = spec.seed}), kinds);
    }
    if (isPostgresUrl(spec.data)) return readPostgres(spec.data, {.table = spec.table, .query = spec.query, .kinds = kinds});
    // Opened once: a pipe's first bytes tell CSV from SQLite and then go on to the CSV parser.
    InputFile in = InputFile::open(spec.data, "a data file");
    char head[16] = {};
    const std::size_t n = in.readFully(head, sizeof head);
    if (n == sizeof head && std::memcmp(head, "SQLite format 3", sizeof head) == 0) {
        if (!in.isRegular())
            throw InputError(fmt::format("{}: an SQLite database must be a regular file, not {}", shownText(spec.data, 256),
                                         describeFileKind(in.kind())));
        return readSqlite(spec.data, {.table = spec.table, .query = spec.query, .kinds = kinds});
    }
    if (!spec.table.empty() || !spec.query.empty())
        throw InputError(fmt::format("{}: --table and --query apply to databases; this is not an SQLite file", shownText(spec.data, 256)));
    return readCsv(in, {.kinds = kinds}, std::string_view(head, n));
}
}  // namespace

Table openSource(const SourceSpec& spec) {
    const std::vector<KindOverride> kinds = parseKindOverrides(spec.kinds);  // before any data is read
    Table table = load(spec, kinds);
    // A header row, an empty query result or -n 0: nothing to map or draw, and an empty table
    // makes every later step (ranges, normalization, templates) degenerate. Say so here, once.
    if (table.rows() == 0)
        throw InputError(fmt::format("{}: no records: {} column{} but no rows of data", table.source(),
                                     table.columnCount(), table.columnCount() == 1 ? "" : "s"));
    return table;
}

}  // namespace vol
