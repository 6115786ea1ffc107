// SQLite source: by table and by query, NULL as missing, kind inference, and the errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>

#include "support/temp_dir.h"
#include "vol/base/error.h"
#include "vol/data/source.h"
#include "vol/data/sqlite_source.h"

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using vol::ColumnKind;
using vol::Table;

namespace {

void exec(sqlite3* db, const char* sql) {
    char* err = nullptr;
    if (sqlite3_exec(db, sql, nullptr, nullptr, &err) != SQLITE_OK) {
        std::string message = err ? err : "?";
        sqlite3_free(err);
        throw std::runtime_error(std::string("sqlite: ") + message + " in " + sql);
    }
}

// A database with table t (integers, reals, text, NULLs), an empty table u, a view v and a BLOB table.
class SqliteSource : public ::testing::Test {
protected:
    void SetUp() override {
        path_ = dir_.file("test.db");
        sqlite3* db = nullptr;
        ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
        exec(db, "PRAGMA journal_mode = OFF; PRAGMA synchronous = OFF;");  // a scratch file: no fsync needed
        exec(db,
             "CREATE TABLE t (i INTEGER, r REAL, s TEXT, n NUMERIC);"
             "INSERT INTO t VALUES (1, 0.5, 'a', NULL);"
             "INSERT INTO t VALUES (2, NULL, 'b', '3.5');"
             "INSERT INTO t VALUES (NULL, 2.5, NULL, 4);"
             "INSERT INTO t VALUES (3, 1.25, 'a', 'NA');"
             "CREATE TABLE u (x INTEGER);"
             "CREATE VIEW v AS SELECT i, s FROM t WHERE i IS NOT NULL;"
             "CREATE TABLE blobs (k INTEGER, b BLOB);"
             "INSERT INTO blobs VALUES (1, NULL);"
             "INSERT INTO blobs VALUES (2, x'00ff');"
             "CREATE TABLE infs (v REAL);"
             "INSERT INTO infs VALUES (1.0);"
             "INSERT INTO infs VALUES (1e999);");
        sqlite3_close(db);
    }
    std::string path() const { return path_.string(); }
    Table readTable(const std::string& table) const { return vol::readSqlite(path_, {.table = table, .query = {}}); }
    Table readQuery(const std::string& query) const { return vol::readSqlite(path_, {.table = {}, .query = query}); }
    std::string errorOf(const vol::SqliteRequest& request) const {
        try {
            (void)vol::readSqlite(path_, request);
        } catch (const vol::InputError& e) {
            return e.what();
        }
        ADD_FAILURE() << "expected an InputError";
        return {};
    }

    vol::test::TempDir dir_;
    std::filesystem::path path_;
};

}  // namespace

TEST_F(SqliteSource, ReadsATable) {
    const Table t = readTable("t");
    EXPECT_EQ(t.rows(), 4u);
    EXPECT_THAT(t.columnNames(), ElementsAre("i", "r", "s", "n"));
    EXPECT_EQ(t.source(), path() + ":t");

    const vol::Column& i = t.column(0);
    EXPECT_EQ(i.kind, ColumnKind::Quantitative);  // integers 1, 2, 3: three rows are too few for ordinal
    EXPECT_EQ(i.missing, (std::vector<std::uint8_t>{0, 0, 1, 0}));
    EXPECT_EQ(i.values[0], 1.0);
    EXPECT_EQ(i.values[3], 3.0);
    EXPECT_TRUE(std::isnan(i.values[2]));

    const vol::Column& r = t.column(1);
    EXPECT_EQ(r.kind, ColumnKind::Quantitative);
    EXPECT_EQ(r.missingCount(), 1u);
    EXPECT_TRUE(r.isMissing(1));
    EXPECT_EQ(r.values[3], 1.25);

    const vol::Column& s = t.column(2);
    EXPECT_EQ(s.kind, ColumnKind::Nominal);
    EXPECT_THAT(s.categories, ElementsAre("a", "b"));
    EXPECT_EQ(s.missing, (std::vector<std::uint8_t>{0, 0, 1, 0}));
    EXPECT_EQ(s.rawText(3), "a");

    // NUMERIC affinity: '3.5' is stored as a real, 'NA' stays text and is a missing marker
    const vol::Column& n = t.column(3);
    EXPECT_EQ(n.kind, ColumnKind::Quantitative);
    EXPECT_EQ(n.missing, (std::vector<std::uint8_t>{1, 0, 0, 1}));
    EXPECT_EQ(n.values[1], 3.5);
    EXPECT_EQ(n.values[2], 4.0);
}

TEST_F(SqliteSource, ReadsAView) {
    const Table v = readTable("v");
    EXPECT_EQ(v.rows(), 3u);
    EXPECT_THAT(v.columnNames(), ElementsAre("i", "s"));
}

TEST_F(SqliteSource, ReadsAQuery) {
    const Table q = readQuery("SELECT i, r * 2 AS twice FROM t WHERE i >= 2 ORDER BY i");
    EXPECT_EQ(q.rows(), 2u);
    EXPECT_THAT(q.columnNames(), ElementsAre("i", "twice"));
    EXPECT_EQ(q.column(0).values, (std::vector<double>{2, 3}));
    EXPECT_TRUE(q.column(1).isMissing(0));  // NULL * 2 is NULL
    EXPECT_EQ(q.column(1).values[1], 2.5);
    EXPECT_EQ(q.source(), path());
}

TEST_F(SqliteSource, EmptyTable) {
    const Table u = readTable("u");
    EXPECT_EQ(u.rows(), 0u);
    EXPECT_THAT(u.columnNames(), ElementsAre("x"));
}

TEST_F(SqliteSource, MissingTableListsTablesPresent) {
    const std::string m = errorOf({.table = "nope", .query = {}});
    EXPECT_THAT(m, HasSubstr("no table named \"nope\""));
    EXPECT_THAT(m, HasSubstr("tables present: blobs, infs, t, u, v"));
    EXPECT_THAT(m, HasSubstr(path()));
}

TEST_F(SqliteSource, TableNameIsQuotedNotInjected) {
    const std::string m = errorOf({.table = "t; DROP TABLE t", .query = {}});
    EXPECT_THAT(m, HasSubstr("no table named"));
    EXPECT_EQ(readTable("t").rows(), 4u);
}

TEST_F(SqliteSource, NonSelectStatementRejected) {
    for (const char* sql : {"DELETE FROM t", "INSERT INTO u VALUES (1)", "DROP TABLE t", "CREATE TABLE w (a)",
                            "UPDATE t SET i = 0"}) {
        const std::string m = errorOf({.table = {}, .query = sql});
        EXPECT_FALSE(m.empty()) << sql;
    }
    EXPECT_THAT(errorOf({.table = {}, .query = "UPDATE t SET i = 0"}), HasSubstr("read-only SELECT"));
    // nothing was changed
    EXPECT_EQ(readTable("t").rows(), 4u);
    EXPECT_EQ(readTable("t").column(0).values[0], 1.0);
    EXPECT_EQ(readTable("u").rows(), 0u);
}

TEST_F(SqliteSource, SqlErrorReported) {
    EXPECT_THAT(errorOf({.table = {}, .query = "SELECT nosuchcolumn FROM t"}), HasSubstr("SQL error"));
}

TEST_F(SqliteSource, BlobRejectedNamingRowAndColumn) {
    const std::string m = errorOf({.table = "blobs", .query = {}});
    EXPECT_THAT(m, HasSubstr("row 2"));
    EXPECT_THAT(m, HasSubstr("column \"b\""));
    EXPECT_THAT(m, HasSubstr("BLOB"));
}

TEST_F(SqliteSource, InfinityRejected) {
    const std::string m = errorOf({.table = "infs", .query = {}});
    EXPECT_THAT(m, HasSubstr("row 2"));
    EXPECT_THAT(m, HasSubstr("column \"v\""));
}

// A result whose names repeat cannot say which column a flag or a feature means: refused, naming both.
// (It was taken, the second column hidden behind the first's name.)
TEST_F(SqliteSource, AResultWithARepeatedColumnNameIsRefused) {
    const std::string m = errorOf({.table = {}, .query = "SELECT i, r, i FROM t"});
    EXPECT_THAT(m, HasSubstr("column 3: duplicate column name \"i\" (also column 1)"));
    EXPECT_THAT(errorOf({.table = {}, .query = "SELECT i AS a, r AS a FROM t"}), HasSubstr("duplicate column name \"a\""));
    EXPECT_EQ(readQuery("SELECT i, i AS j FROM t").columnCount(), 2u);  // named apart: read
    // a column with an empty name is called by its place, as in a CSV file
    EXPECT_EQ(readQuery("SELECT i AS \"\", r FROM t").column(0).name, "column 1");
}

// Text that reads as an infinite number is a category in a text column, and refused in a numeric one
// with its row (a REAL infinity is refused as before).
TEST_F(SqliteSource, InfinityAsTextIsACategoryInATextColumn) {
    const Table t = readQuery("SELECT 'Infinity' AS w UNION ALL SELECT 'Bob' UNION ALL SELECT 'inf'");
    EXPECT_EQ(t.column(0).kind, ColumnKind::Nominal);
    EXPECT_THAT(t.column(0).categories, ElementsAre("Bob", "Infinity", "inf"));
    const std::string m = errorOf({.table = {}, .query = "SELECT 'Infinity' AS w UNION ALL SELECT '3'"});
    EXPECT_THAT(m, HasSubstr("row 1, column \"w\": expected a finite number or NULL, got \"Infinity\""));
}

TEST_F(SqliteSource, TableXorQuery) {
    EXPECT_FALSE(errorOf({.table = {}, .query = {}}).empty());
    EXPECT_FALSE(errorOf({.table = "t", .query = "SELECT * FROM t"}).empty());
}

TEST_F(SqliteSource, MissingDatabaseFile) {
    EXPECT_THROW((void)vol::readSqlite(dir_.file("absent.db"), {.table = "t", .query = {}}), vol::InputError);
}

TEST_F(SqliteSource, LooksLikeSqlite) {
    EXPECT_TRUE(vol::looksLikeSqlite(path_));
    EXPECT_FALSE(vol::looksLikeSqlite(dir_.write("a.csv", "a,b\n1,2\n")));
    EXPECT_FALSE(vol::looksLikeSqlite(dir_.file("absent.db")));
}

TEST_F(SqliteSource, OpenSourceDispatchesOnContent) {
    const Table fromDb = vol::openSource({.data = path(), .table = "t", .query = {}, .records = 0, .seed = 0});
    EXPECT_EQ(fromDb.rows(), 4u);
    const auto csv = dir_.write("a.csv", "a,b\n1,2\n");
    const Table fromCsv = vol::openSource({.data = csv.string(), .table = {}, .query = {}, .records = 0, .seed = 0});
    EXPECT_EQ(fromCsv.rows(), 1u);
    // --table on a CSV file is an error
    EXPECT_THROW((void)vol::openSource({.data = csv.string(), .table = "t", .query = {}, .records = 0, .seed = 0}),
                 vol::InputError);
    EXPECT_THROW((void)vol::openSource({.data = dir_.file("nothing.csv").string(), .table = {}, .query = {}, .records = 0, .seed = 0}),
                 vol::InputError);
    const Table generated = vol::openSource({.data = "2sphere", .table = {}, .query = {}, .records = 25, .seed = 1});
    EXPECT_EQ(generated.rows(), 25u);
}
