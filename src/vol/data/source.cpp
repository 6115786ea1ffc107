#include "vol/data/source.h"

#include <fmt/format.h>

#include <filesystem>

#include "vol/base/error.h"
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
    const std::filesystem::path path(spec.data);
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(fmt::format("{}: no such file", spec.data));
    if (std::filesystem::is_directory(path, ec)) throw InputError(fmt::format("{}: is a directory, expected a data file", spec.data));
    if (looksLikeSqlite(path)) return readSqlite(path, {.table = spec.table, .query = spec.query});
    if (!spec.table.empty() || !spec.query.empty())
        throw InputError(fmt::format("{}: --table and --query apply to databases; this is not an SQLite file", spec.data));
    return readCsv(path);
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
