#include "vol/data/sqlite_source.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sqlite3.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "vol/base/error.h"
#include "vol/base/input_file.h"
#include "vol/base/interrupt.h"
#include "vol/base/limits.h"
#include "vol/base/text.h"
#include "vol/data/column_builder.h"

namespace vol {

namespace {

using Db = std::unique_ptr<sqlite3, int (*)(sqlite3*)>;
using Stmt = std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt*)>;


Stmt prepare(sqlite3* db, const std::string& sql, const std::string& where) {
    sqlite3_stmt* raw = nullptr;
    const char* tail = nullptr;
    if (sqlite3_prepare_v2(db, sql.c_str(), static_cast<int>(sql.size()), &raw, &tail) != SQLITE_OK)
        throw InputError(fmt::format("{}: SQL error: {}", where, shownText(sqlite3_errmsg(db), 512)));
    if (!raw) throw InputError(fmt::format("{}: the query is empty", where));
    Stmt st(raw, &sqlite3_finalize);
    // SQLite prepares the first statement and leaves the rest: anything but blanks, comments and
    // semicolons after it is a second statement, refused rather than silently ignored.
    const char* const end = sql.c_str() + sql.size();
    for (const char* rest = tail; rest && rest < end;) {
        sqlite3_stmt* next = nullptr;
        const char* after = nullptr;
        const int rc = sqlite3_prepare_v2(db, rest, static_cast<int>(end - rest), &next, &after);
        if (next) sqlite3_finalize(next);
        if (rc != SQLITE_OK || next)
            throw InputError(fmt::format("{}: only one SQL statement is accepted; the query goes on after character {}: {}", where,
                                         tail - sql.c_str(), quotedText(std::string_view(tail, static_cast<std::size_t>(end - tail)))));
        if (!after || after <= rest) break;
        rest = after;
    }
    return st;
}

// Ends a running statement when the timeout passes or SIGINT/SIGTERM arrives (a non-zero return
// makes the step fail with SQLITE_INTERRUPT).
struct QueryWatch {
    std::chrono::steady_clock::time_point deadline;
    bool limited = false;
    bool expired() const { return limited && std::chrono::steady_clock::now() > deadline; }
};
extern "C" int onSqliteProgress(void* arg) {
    const auto* w = static_cast<const QueryWatch*>(arg);
    return interruptSignal() != 0 || w->expired() ? 1 : 0;
}
void noCancel(void*) {}  // the progress handler notices the signal

std::vector<std::string> listTables(sqlite3* db, const std::string& where) {
    Stmt st = prepare(db, "SELECT name FROM sqlite_master WHERE type IN ('table','view') ORDER BY name", where);
    std::vector<std::string> names;
    while (sqlite3_step(st.get()) == SQLITE_ROW)
        names.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(st.get(), 0)));
    return names;
}

// The database as an SQLite URI, read-only. Reading leaves its folder as it was: a database that no
// connection holds (no -shm file) and whose changes are all in it (no -wal file, or an empty one) is
// opened immutable, so that SQLite makes no -shm and -wal beside a WAL database (it did, and left
// them). One that a connection holds, or with changes still in its WAL, is read through SQLite's
// shared index as any reader would.
std::string databaseUri(const std::string& path) {
    std::string uri = "file:";
    for (unsigned char c : path) {
        if (std::isalnum(c) || c == '/' || c == '.' || c == '_' || c == '-' || c == '~') uri += static_cast<char>(c);
        else uri += fmt::format("%{:02X}", c);
    }
    uri += "?mode=ro";
    std::error_code ec;
    const bool held = std::filesystem::exists(path + "-shm", ec);
    ec.clear();
    const auto walBytes = std::filesystem::file_size(path + "-wal", ec);
    if (!held && (ec || walBytes == 0)) uri += "&immutable=1";
    return uri;
}

}  // namespace

bool looksLikeSqlite(const std::filesystem::path& path) {
    if (fileKindOf(path.string()) != FileKind::Regular) return false;  // an SQLite database is a regular file; a FIFO would block
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return false;
    char header[16] = {};
    std::size_t n = std::fread(header, 1, sizeof header, f);
    std::fclose(f);
    return n == sizeof header && std::memcmp(header, "SQLite format 3", 16) == 0;
}

Table readSqlite(const std::filesystem::path& path, const SqliteRequest& request) {
    const std::string where = path.string();
    if (request.table.empty() == request.query.empty())
        throw InputError(fmt::format("{}: give either a table name (--table) or a query (--query)", where));
    {
        // The input policy's checks and messages (a missing file, a directory, a pipe...), and the
        // file remembered as an input so that no output replaces it.
        InputFile in = InputFile::open(path.string(), "an SQLite database file");
        if (!in.isRegular())
            throw InputError(fmt::format("{}: an SQLite database must be a regular file, not {}", where, describeFileKind(in.kind())));
        // The files SQLite reads with it: an output named so would change the database.
        registerInputCompanions(path.string(), {"-wal", "-shm", "-journal"}, "an SQLite database");
    }
    sqlite3* raw = nullptr;
    int rc = sqlite3_open_v2(databaseUri(where).c_str(), &raw, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr);
    Db db(raw, &sqlite3_close);
    if (rc != SQLITE_OK)
        throw InputError(fmt::format("{}: cannot open as SQLite: {}", where, raw ? sqlite3_errmsg(raw) : "out of memory"));

    std::string sql = request.query;
    std::string source = where;
    if (!request.table.empty()) {
        std::vector<std::string> tables = listTables(db.get(), where);
        if (std::find(tables.begin(), tables.end(), request.table) == tables.end())
            throw InputError(fmt::format("{}: no table named \"{}\"; tables present: {}", where, request.table,
                                         tables.empty() ? std::string("(none)") : fmt::format("{}", fmt::join(tables, ", "))));
        sql = "SELECT * FROM " + doubleQuotedName(request.table);
        source += ":" + request.table;
    }
    Stmt st = prepare(db.get(), sql, where);
    if (sqlite3_stmt_readonly(st.get()) == 0)
        throw InputError(fmt::format("{}: only a read-only SELECT query is accepted", where));
    const int n = sqlite3_column_count(st.get());
    if (n == 0) throw InputError(fmt::format("{}: the query returns no columns", where));
    std::vector<ColumnBuilder> builders;
    std::vector<std::string> names;
    for (int c = 0; c < n; ++c) {
        const char* nm = sqlite3_column_name(st.get(), c);
        names.emplace_back(nm && *nm ? std::string(nm) : fmt::format("column {}", c + 1));
        if (const std::string bad = describeInvalidUtf8(names.back(), "name"); !bad.empty())
            throw InputError(fmt::format("{}: column {}: {}", where, c + 1, bad));
    }
    checkDistinctColumnNames(names, where);
    // --kind: every column it names must be in the result (said before any row is read)
    const std::vector<const KindOverride*> forced = matchKindOverrides(request.kinds, names, source);
    for (int c = 0; c < n; ++c)
        builders.emplace_back(names[c], ColumnOptions{.declared = sqliteDeclaredType(sqlite3_column_decltype(st.get(), c)),
                                                      .forced = forced[static_cast<std::size_t>(c)]});
    const double timeout = resourceLimits().timeoutSeconds;
    QueryWatch watch{std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                            std::chrono::duration<double>(timeout > 0 ? timeout : 0.0)),
                     timeout > 0};
    CancellableSection section(&noCancel, nullptr);
    sqlite3_progress_handler(db.get(), 1000, &onSqliteProgress, &watch);
    RowLimiter rows(source, static_cast<std::size_t>(n));
    std::size_t row = 0;
    while ((rc = sqlite3_step(st.get())) == SQLITE_ROW) {
        ++row;
        rows.add();
        for (int c = 0; c < n; ++c) {
            ColumnBuilder::Result r = ColumnBuilder::Result::Ok;
            int type = sqlite3_column_type(st.get(), c);
            // A TEXT column (or --kind nominal) takes its numbers as SQLite writes them: an INTEGER exactly.
            if ((type == SQLITE_INTEGER || type == SQLITE_FLOAT) && builders[c].wantsText()) type = SQLITE_TEXT;
            switch (type) {
                case SQLITE_NULL: builders[c].addMissing(); break;
                case SQLITE_INTEGER: r = builders[c].addNumber(static_cast<double>(sqlite3_column_int64(st.get(), c))); break;
                case SQLITE_FLOAT: r = builders[c].addNumber(sqlite3_column_double(st.get(), c)); break;
                case SQLITE_TEXT: {
                    const auto* t = reinterpret_cast<const char*>(sqlite3_column_text(st.get(), c));
                    const std::string_view text(t, static_cast<std::size_t>(sqlite3_column_bytes(st.get(), c)));
                    // SQLite stores whatever bytes it was given; text that is not UTF-8 is refused as in CSV.
                    if (const std::string bad = describeInvalidUtf8(text); !bad.empty())
                        throw InputError(fmt::format("{}: row {}, column {}: {}", where, row, quotedText(names[c]), bad));
                    r = builders[c].addText(text);
                    break;
                }
                default:
                    throw InputError(fmt::format("{}: row {}, column {}: a BLOB value; expected a number, text or NULL",
                                                 where, row, quotedText(names[c])));
            }
            if (r == ColumnBuilder::Result::NonFinite)
                throw InputError(fmt::format("{}: row {}, column {}: expected a finite number or NULL, got infinity",
                                             where, row, quotedText(names[c])));
            if (r == ColumnBuilder::Result::Mismatch)
                throw InputError(fmt::format("{}: row {}, column {}: {}", where, row, quotedText(names[c]), builders[c].error()));
        }
    }
    sqlite3_progress_handler(db.get(), 0, nullptr, nullptr);
    if (rc == SQLITE_INTERRUPT) {
        section.throwIfInterrupted();
        if (watch.expired())
            throw InputError(fmt::format("{}: the query ran longer than {} s (--timeout) and was stopped", where, timeout));
    }
    if (rc != SQLITE_DONE) throw InputError(fmt::format("{}: SQL error: {}", where, shownText(sqlite3_errmsg(db.get()), 512)));
    refuseUnresolvedNonFinite(builders, names, where);
    std::vector<Column> columns;
    for (ColumnBuilder& b : builders) columns.push_back(std::move(b).finish());
    return Table(source, std::move(columns));
}

}  // namespace vol
