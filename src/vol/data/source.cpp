#include "vol/data/source.h"

#include <fmt/format.h>

#include <cstring>
#include <filesystem>

#include "vol/base/error.h"
#include "vol/base/input_file.h"
#include "vol/base/text.h"
#include "vol/data/csv_reader.h"
#include "vol/data/postgres_source.h"
#include "vol/data/sqlite_source.h"
#include "vol/data/two_sphere.h"

namespace vol {

namespace {
Table load(const SourceSpec& spec) {
    if (spec.data.empty() || spec.data == "2sphere") {
        if (!spec.table.empty() || !spec.query.empty())
            throw InputError("--table and --query need a database given with --data");
        return generateTwoSphere({.records = spec.records, .seed = spec.seed});
    }
    if (isPostgresUrl(spec.data)) return readPostgres(spec.data, {.table = spec.table, .query = spec.query});
    // Opened once: a pipe's first bytes tell CSV from SQLite and then go on to the CSV parser.
    InputFile in = InputFile::open(spec.data, "a data file");
    char head[16] = {};
    const std::size_t n = in.readFully(head, sizeof head);
    if (n == sizeof head && std::memcmp(head, "SQLite format 3", sizeof head) == 0) {
        if (!in.isRegular())
            throw InputError(fmt::format("{}: an SQLite database must be a regular file, not {}", shownText(spec.data, 256),
                                         describeFileKind(in.kind())));
        return readSqlite(spec.data, {.table = spec.table, .query = spec.query});
    }
    if (!spec.table.empty() || !spec.query.empty())
        throw InputError(fmt::format("{}: --table and --query apply to databases; this is not an SQLite file", shownText(spec.data, 256)));
    return readCsv(in, {}, std::string_view(head, n));
}
}  // namespace

Table openSource(const SourceSpec& spec) {
    Table table = load(spec);
    // A header row, an empty query result or -n 0: nothing to map or draw, and an empty table
    // makes every later step (ranges, normalization, templates) degenerate. Say so here, once.
    if (table.rows() == 0)
        throw InputError(fmt::format("{}: no records: {} column{} but no rows of data", table.source(),
                                     table.columnCount(), table.columnCount() == 1 ? "" : "s"));
    return table;
}

}  // namespace vol
