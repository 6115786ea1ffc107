// PostgreSQL source against a real server. scripts/test.sh starts a private server, loads
// tests/robustness/postgres_fixture.sql and exports VOL_TEST_PG_URL; without it every test here
// FAILS (it does not skip), so a CI run can never pass without having exercised the server.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <csignal>
#include <string>
#include <thread>

#include "support/errors.h"
#include "support/process.h"
#include "vol/base/error.h"
#include "vol/base/limits.h"
#include "vol/data/csv_reader.h"
#include "vol/data/postgres_source.h"
#include "vol/data/source.h"

namespace vol {
namespace {

using test::runCli;

using test::messageOf;

class Postgres : public ::testing::Test {
protected:
    void SetUp() override {
        const char* url = std::getenv("VOL_TEST_PG_URL");
        ASSERT_TRUE(url && *url) << "VOL_TEST_PG_URL is not set: run the suite with scripts/test.sh, which starts a "
                                    "private PostgreSQL server and exports it";
        url_ = url;
        // the password, to check that no message prints it
        const auto scheme = url_.find("://"), at = url_.rfind('@');
        const auto colon = url_.find(':', scheme + 3);
        ASSERT_TRUE(colon != std::string::npos && at != std::string::npos && colon < at) << "expected USER:PASSWORD@ in " << url_;
        password_ = url_.substr(colon + 1, at - colon - 1);
        ASSERT_GE(password_.size(), 8u);
    }
    Table table(const std::string& name) const { return readPostgres(url_, {.table = name, .query = {}}); }
    Table query(const std::string& sql) const { return readPostgres(url_, {.table = {}, .query = sql}); }
    double count(const std::string& tableSql) const {
        return query("SELECT count(*) AS n FROM " + tableSql).column(0).values.front();
    }
    void expectNoPassword(const std::string& text) const {
        EXPECT_EQ(text.find(password_), std::string::npos) << "the password leaked into: " << text;
    }
    std::string url_, password_;
};

TEST_F(Postgres, ServerIsReachable) {
    const Table t = query("SELECT 1 AS one");
    ASSERT_EQ(t.rows(), 1u);
    EXPECT_EQ(t.column(0).values[0], 1.0);
}

TEST_F(Postgres, ReadsATableByName) {
    const Table t = table("points");
    ASSERT_EQ(t.rows(), 5u);
    ASSERT_EQ(t.columnCount(), 9u);
    EXPECT_EQ(t.columnNames(), (std::vector<std::string>{"id", "x", "y", "z", "big", "small", "label", "flag", "numtext"}));
    const Column& id = t.column(*t.find("id"));
    EXPECT_EQ(id.kind, ColumnKind::Quantitative);  // 5 distinct integers in 5 rows: not ordinal
    const Column& x = t.column(*t.find("x"));
    EXPECT_EQ(x.kind, ColumnKind::Quantitative);
    EXPECT_DOUBLE_EQ(x.values[0], 0.5);
    const Column& z = t.column(*t.find("z"));  // numeric
    EXPECT_EQ(z.kind, ColumnKind::Quantitative);
    EXPECT_DOUBLE_EQ(z.values[1], 20.25);
    const Column& big = t.column(*t.find("big"));  // int8
    EXPECT_DOUBLE_EQ(big.values[0], 9000000000.0);
    const Column& small = t.column(*t.find("small"));  // int2, 3 levels
    EXPECT_EQ(small.kind, ColumnKind::Quantitative);  // 3 levels, too few rows per level for ordinal
    const Column& label = t.column(*t.find("label"));
    EXPECT_EQ(label.kind, ColumnKind::Nominal);
    EXPECT_EQ(label.categories, (std::vector<std::string>{"alpha", "beta", "gamma"}));
    const Column& flag = t.column(*t.find("flag"));  // bool: 0/1
    EXPECT_EQ(flag.kind, ColumnKind::Quantitative);  // a 0/1 code
    EXPECT_EQ(flag.values[0], 1.0);
    EXPECT_EQ(flag.values[1], 0.0);
    EXPECT_NE(t.source().find("points"), std::string::npos);
    expectNoPassword(t.source());
}

TEST_F(Postgres, KindOverridesTakeTheServersTexts) {
    const Table t = readPostgres(url_, {.table = "points", .query = {}, .kinds = parseKindOverrides(std::vector<std::string>{
                                                                          "z=nominal", "flag=nominal", "small=ordinal", "label=nominal"})});
    const Column& z = t.column(*t.find("z"));  // numeric(10, 3): as the server writes it
    EXPECT_EQ(z.kind, ColumnKind::Nominal);
    EXPECT_EQ(z.rawText(0), "10.125");
    EXPECT_EQ(z.rawText(4), "50.000");
    const Column& flag = t.column(*t.find("flag"));
    EXPECT_EQ(flag.kind, ColumnKind::Nominal);
    EXPECT_EQ(flag.categories, (std::vector<std::string>{"false", "true"}));
    EXPECT_EQ(t.column(*t.find("small")).kind, ColumnKind::Ordinal);
    const std::string m = messageOf([&] {
        (void)readPostgres(url_, {.table = "points", .query = {}, .kinds = parseKindOverrides(std::vector<std::string>{"label=time"})});
    });
    EXPECT_NE(m.find("row 1, column \"label\": expected a date"), std::string::npos) << m;
    EXPECT_NE(m.find("--kind label=time"), std::string::npos) << m;
    const std::string u = messageOf([&] {
        (void)readPostgres(url_, {.table = "points", .query = {}, .kinds = parseKindOverrides(std::vector<std::string>{"nope=time"})});
    });
    EXPECT_NE(u.find("--kind nope=time: no column \"nope\""), std::string::npos) << u;
    expectNoPassword(u);
}

TEST_F(Postgres, ReadsAQuery) {
    const Table t = query("SELECT x * 2 AS twice, label FROM points WHERE id <= 3 ORDER BY id");
    ASSERT_EQ(t.rows(), 3u);
    EXPECT_EQ(t.columnNames(), (std::vector<std::string>{"twice", "label"}));
    EXPECT_DOUBLE_EQ(t.column(0).values[1], 3.0);
    EXPECT_TRUE(t.column(0).isMissing(2));
}

TEST_F(Postgres, ReadsAViewAndAMaterializedView) {
    EXPECT_EQ(table("points_view").rows(), 2u);
    EXPECT_EQ(table("points_matview").rows(), 5u);
}

TEST_F(Postgres, NullIsMissing) {
    const Table t = table("points");
    const Column& y = t.column(*t.find("y"));
    EXPECT_TRUE(y.isMissing(1));
    EXPECT_TRUE(std::isnan(y.values[1]));
    EXPECT_EQ(y.missingCount(), 1u);
    EXPECT_EQ(t.column(*t.find("label")).missingCount(), 1u);
    EXPECT_EQ(t.column(*t.find("flag")).missingCount(), 1u);
    EXPECT_EQ(t.column(*t.find("big")).missingCount(), 1u);
    // A query whose column is all NULL: a column of missing values, not an error.
    const Table n = query("SELECT NULL::float8 AS nothing FROM points");
    EXPECT_EQ(n.column(0).missingCount(), 5u);
}

TEST_F(Postgres, KindInferenceMatchesCsv) {
    // The same values as CSV text: every column must get the same kind, values and missing flags.
    const Table pg = query("SELECT id, x, label, numtext FROM points ORDER BY id");
    const Table csv = parseCsv("id,x,label,numtext\n1,0.5,alpha,1.5\n2,1.5,beta,2.5\n3,,,NA\n4,2.5,alpha,4\n5,3.5,gamma,\n",
                               "same.csv");
    ASSERT_EQ(pg.columnCount(), csv.columnCount());
    for (std::size_t c = 0; c < pg.columnCount(); ++c) {
        SCOPED_TRACE(pg.column(c).name);
        EXPECT_EQ(pg.column(c).kind, csv.column(c).kind);
        EXPECT_EQ(pg.column(c).missing, csv.column(c).missing);
        EXPECT_EQ(pg.column(c).categories, csv.column(c).categories);
        for (std::size_t r = 0; r < pg.rows(); ++r)
            if (!pg.column(c).isMissing(r)) {
                EXPECT_DOUBLE_EQ(pg.column(c).values[r], csv.column(c).values[r]);
            }
    }
}

TEST_F(Postgres, NaNIsMissingTinyIsZeroInfinityIsRefused) {
    const Table s = table("specials");
    EXPECT_TRUE(s.column(0).isMissing(0));  // float8 NaN
    EXPECT_TRUE(s.column(1).isMissing(0));  // numeric NaN
    EXPECT_EQ(s.column(1).values[2], 0.0);  // 1e-400 underflows to 0
    const std::string m = messageOf([&] { table("infinite"); });
    EXPECT_NE(m.find("row 2"), std::string::npos) << m;
    EXPECT_NE(m.find("\"v\""), std::string::npos) << m;
    EXPECT_NE(m.find("finite"), std::string::npos) << m;
    const std::string h = messageOf([&] { table("huge_numeric"); });  // numeric beyond double range
    EXPECT_NE(h.find("row 2"), std::string::npos) << h;
    EXPECT_NE(h.find("finite"), std::string::npos) << h;
}

TEST_F(Postgres, ByteaIsRefused) {
    const std::string m = messageOf([&] { table("binary_data"); });
    EXPECT_NE(m.find("bytea"), std::string::npos) << m;
}

TEST_F(Postgres, ManyCategoriesAndDates) {
    const Table t = table("categories");
    ASSERT_EQ(t.rows(), 2000u);
    EXPECT_EQ(t.column(0).kind, ColumnKind::Nominal);
    EXPECT_EQ(t.column(0).categories.size(), 2000u);
    EXPECT_EQ(t.column(1).kind, ColumnKind::Time);  // the server's ISO dates, recognised as in CSV
    EXPECT_EQ(t.column(1).rawText(0), "2020-01-02");
}

TEST_F(Postgres, QuotesIdentifiers) {
    const Table space = table("with space");
    EXPECT_EQ(space.rows(), 2u);
    EXPECT_EQ(space.column(1).categories, (std::vector<std::string>{"one", "two"}));
    const Table quote = table("quo\"te");
    EXPECT_EQ(quote.rows(), 2u);
    EXPECT_DOUBLE_EQ(quote.column(0).values[1], 0.75);
    const Table injection = table("x; DROP TABLE points; --");
    EXPECT_EQ(injection.rows(), 3u);
    EXPECT_EQ(count("points"), 5.0);  // still there
}

TEST_F(Postgres, SchemaQualifiedTable) {
    const Table t = table("other.hidden");
    EXPECT_EQ(t.rows(), 2u);
}

TEST_F(Postgres, MissingTableListsTheTablesPresent) {
    const std::string m = messageOf([&] { table("no_such_table"); });
    EXPECT_NE(m.find("no table named \"no_such_table\""), std::string::npos) << m;
    EXPECT_NE(m.find("schema \"public\""), std::string::npos) << m;
    for (const char* t : {"points", "with space", "quo\"te", "empty_table", "points_view"})
        EXPECT_NE(m.find(t), std::string::npos) << t << " missing from: " << m;
    EXPECT_NE(m.find("127.0.0.1"), std::string::npos) << m;
    expectNoPassword(m);
}

TEST_F(Postgres, BadSqlIsReportedWithTheServersMessage) {
    std::string m = messageOf([&] { query("SELEC x FROM points"); });
    EXPECT_NE(m.find("SQL error"), std::string::npos) << m;
    EXPECT_NE(m.find("syntax error"), std::string::npos) << m;
    EXPECT_NE(m.find("/voltest"), std::string::npos) << m;  // names the database
    expectNoPassword(m);
    m = messageOf([&] { query("SELECT nope FROM points"); });
    EXPECT_NE(m.find("column \"nope\" does not exist"), std::string::npos) << m;
    m = messageOf([&] { query("SELECT 1/0 AS boom"); });
    EXPECT_NE(m.find("division by zero"), std::string::npos) << m;
    m = messageOf([&] { query("   "); });
    EXPECT_NE(m.find("empty"), std::string::npos) << m;
    m = messageOf([&] { readPostgres(url_, {}); });
    EXPECT_NE(m.find("--table"), std::string::npos) << m;
}

TEST_F(Postgres, WritesAreRefusedAndLeaveTheDataUnchanged) {
    const char* writes[] = {
        "DELETE FROM points",
        "DELETE FROM points RETURNING *",
        "UPDATE points SET x = 0 RETURNING x",
        "INSERT INTO points (id) VALUES (99) RETURNING id",
        "WITH gone AS (DELETE FROM points RETURNING id) SELECT * FROM gone",
        "CREATE TABLE intruder (a int)",
        "DROP TABLE points",
        "TRUNCATE points",
        "SELECT nextval('counter')",
        "SELECT * FROM points FOR UPDATE",
        // several statements: the extended protocol takes exactly one, so a COMMIT cannot end the
        // read-only transaction and let a write through
        "SELECT 1; COMMIT; DELETE FROM points",
        "COMMIT",
        "COPY points TO STDOUT",
    };
    for (const char* sql : writes) {
        SCOPED_TRACE(sql);
        const std::string m = messageOf([&] { query(sql); });
        EXPECT_NE(m, "(no InputError thrown)");
        EXPECT_EQ(m.find("(no InputError"), std::string::npos);
        expectNoPassword(m);
    }
    EXPECT_NE(messageOf([&] { query("DELETE FROM points"); }).find("read-only"), std::string::npos);
    EXPECT_EQ(count("points"), 5.0);
    EXPECT_EQ(query("SELECT sum(x) AS s FROM points").column(0).values[0], 8.0);
    EXPECT_EQ(query("SELECT count(*) AS n FROM pg_class WHERE relname = 'intruder'").column(0).values[0], 0.0);
    EXPECT_EQ(query("SELECT last_value AS v FROM counter").column(0).values[0], 1.0);  // never advanced
    EXPECT_EQ(query("SELECT is_called::int AS c FROM counter").column(0).values[0], 0.0);
}

TEST_F(Postgres, EmptyTableLoadsButOpenSourceRefusesIt) {
    EXPECT_EQ(table("empty_table").rows(), 0u);
    const std::string m = messageOf([&] { openSource({.data = url_, .table = "empty_table"}); });
    EXPECT_NE(m.find("no records"), std::string::npos) << m;
}

TEST_F(Postgres, WrongPasswordIsAClearErrorWithoutThePassword) {
    std::string bad = url_;
    const std::string wrong = "WrongPassword42";
    bad.replace(bad.find(password_), password_.size(), wrong);
    const std::string m = messageOf([&] { readPostgres(bad, {.table = "points", .query = {}}); });
    EXPECT_NE(m.find("cannot connect"), std::string::npos) << m;
    EXPECT_NE(m.find("password authentication failed"), std::string::npos) << m;
    EXPECT_EQ(m.find(wrong), std::string::npos) << m;
    expectNoPassword(m);
}

TEST_F(Postgres, MissingDatabaseIsAClearError) {
    std::string bad = url_.substr(0, url_.rfind('/')) + "/no_such_db";
    const std::string m = messageOf([&] { readPostgres(bad, {.table = "points", .query = {}}); });
    EXPECT_NE(m.find("no_such_db"), std::string::npos) << m;
    expectNoPassword(m);
}

TEST_F(Postgres, CliInfoByTableAndByQuery) {
    auto r = runCli({"info", "--data", url_, "--table", "points"});
    EXPECT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_NE(r.out.find("rows: 5"), std::string::npos) << r.describe();
    EXPECT_NE(r.out.find("label"), std::string::npos) << r.describe();
    expectNoPassword(r.out + r.err);
    r = runCli({"info", "--data", url_, "--query", "SELECT x, y, z FROM points"});
    EXPECT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_NE(r.out.find("rows: 5"), std::string::npos) << r.describe();
    // postgres:// works too
    std::string alt = "postgres://" + url_.substr(url_.find("://") + 3);
    r = runCli({"info", "--data", alt, "--table", "with space"});
    EXPECT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_NE(r.out.find("rows: 2"), std::string::npos) << r.describe();
}

TEST_F(Postgres, CliVolumeTemplatesFromTheServer) {
    auto r = runCli({"volume", "--templates", "-d", "16", "--data", url_, "--table", "points", "--map", "x=x", "--map",
                     "y=y", "--map", "z=z", "--map", "shape=small"});
    EXPECT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_NE(r.out.find("templates for 5 hourglass glyphs"), std::string::npos) << r.describe();
}

TEST_F(Postgres, CliErrorsExitNonZeroWithoutThePassword) {
    for (const std::vector<std::string>& args : {
             std::vector<std::string>{"info", "--data", url_, "--table", "nope"},
             std::vector<std::string>{"info", "--data", url_, "--query", "DELETE FROM points"},
             std::vector<std::string>{"info", "--data", url_, "--query", "SELEC 1"},
             std::vector<std::string>{"info", "--data", url_, "--table", "empty_table"},
         }) {
        auto r = runCli(args);
        EXPECT_EQ(r.exitCode, 2) << args.back() << "\n" << r.describe();
        EXPECT_NE(r.err.find("volumetrics: error:"), std::string::npos) << r.describe();
        expectNoPassword(r.out + r.err);
    }
    EXPECT_EQ(count("points"), 5.0);
}

TEST_F(Postgres, UnreachableServerFailsFastAndClearly) {
    // Nothing listens on port 1; connect_timeout bounds a host that never answers.
    const std::string unreachable = "postgresql://voltest:" + password_ + "@127.0.0.1:1/voltest";
    const auto t0 = std::chrono::steady_clock::now();
    const std::string m = messageOf([&] { readPostgres(unreachable, {.table = "points", .query = {}}); });
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(s, 10.0);
    EXPECT_NE(m.find("cannot connect"), std::string::npos) << m;
    EXPECT_NE(m.find("127.0.0.1"), std::string::npos) << m;
    EXPECT_NE(m.find("port 1"), std::string::npos) << m;
    expectNoPassword(m);
    auto r = runCli({"info", "--data", unreachable, "--table", "points"}, 30.0);
    EXPECT_EQ(r.exitCode, 2) << r.describe();
    EXPECT_FALSE(r.timedOut);
    EXPECT_NE(r.err.find("cannot connect"), std::string::npos) << r.describe();
    expectNoPassword(r.out + r.err);
}

// Active statements on the server that contain `marker` (other than this very query).
double activeWith(const std::string& url, const std::string& marker) {
    return readPostgres(url, {.table = {},
                              .query = "SELECT count(*) AS n FROM pg_stat_activity WHERE state = 'active' AND pid <> pg_backend_pid() "
                                       "AND position('" + marker + "' in query) > 0"})
        .column(0)
        .values.front();
}

// Polls until no statement with the marker runs on the server; returns the seconds that took (or -1).
double secondsUntilGone(const std::string& url, const std::string& marker, double limit) {
    const auto t0 = std::chrono::steady_clock::now();
    for (;;) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (activeWith(url, marker) == 0.0) return s;
        if (s > limit) return -1.0;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
}

TEST_F(Postgres, OnlyOneStatementIsAccepted) {
    for (const char* sql : {"SELECT 1; SELECT garbage", "SELECT 1 AS a; SELECT 2 AS b", "SELECT x FROM points; DELETE FROM points"}) {
        SCOPED_TRACE(sql);
        const std::string m = messageOf([&] { query(sql); });
        EXPECT_NE(m.find("only one SQL statement is accepted"), std::string::npos) << m;
        expectNoPassword(m);
        const auto r = runCli({"info", "--data", url_, "--query", sql});
        EXPECT_EQ(r.exitCode, 2) << r.describe();
        EXPECT_NE(r.err.find("only one SQL statement is accepted"), std::string::npos) << r.describe();
    }
    EXPECT_EQ(query("SELECT 1 AS a;").rows(), 1u);  // one statement and its semicolon
    EXPECT_EQ(count("points"), 5.0);
}

TEST_F(Postgres, StatementTimeoutStopsALongQueryOnTheServer) {
    const auto r = runCli({"info", "--data", url_, "--query", "SELECT pg_sleep(30) AS s, 'vol-timeout-1' AS m", "--timeout", "1"}, 30.0);
    EXPECT_EQ(r.exitCode, 2) << r.describe();
    EXPECT_NE(r.err.find("the query ran longer than 1 s (--timeout) and the server stopped it"), std::string::npos) << r.describe();
    EXPECT_LT(r.seconds, 5.0) << r.describe();
    expectNoPassword(r.out + r.err);
    EXPECT_EQ(activeWith(url_, "vol-timeout-1"), 0.0);
}

TEST_F(Postgres, AKilledClientsQueryEndsAtTheTimeout) {
    // SIGKILL leaves no chance to cancel; statement_timeout ends the statement on the server anyway
    // (it used to run pg_sleep(3600) to the end).
    test::CliOptions o;
    o.timeoutSeconds = 30.0;
    o.signal = SIGKILL;
    o.signalAfterSeconds = 1.0;
    const auto r = runCli({"info", "--data", url_, "--query", "SELECT pg_sleep(3600) AS s, 'vol-killed-2' AS m", "--timeout", "3"}, o);
    EXPECT_EQ(r.signal, SIGKILL) << r.describe();
    const double gone = secondsUntilGone(url_, "vol-killed-2", 10.0);
    EXPECT_GE(gone, 0.0) << "the server still runs the killed client's query";
}

TEST_F(Postgres, SigintAndSigtermCancelTheQueryOnTheServer) {
    for (int sig : {SIGINT, SIGTERM}) {
        const std::string marker = "vol-cancel-" + std::to_string(sig);
        test::CliOptions o;
        o.timeoutSeconds = 60.0;
        o.signal = sig;
        o.signalAfterSeconds = 1.0;
        const auto r = runCli({"info", "--data", url_, "--query", "SELECT pg_sleep(600) AS s, '" + marker + "' AS m", "--timeout", "0"}, o);
        EXPECT_EQ(r.exitCode, 128 + sig) << r.describe();
        EXPECT_NE(r.err.find("interrupted by"), std::string::npos) << r.describe();
        EXPECT_LT(r.seconds, 4.0) << r.describe();
        // cancelled on the server, not left running after the client is gone
        const double gone = secondsUntilGone(url_, marker, 3.0);
        EXPECT_GE(gone, 0.0) << "the server still runs the interrupted query";
        EXPECT_LT(gone, 1.0);
    }
}

TEST_F(Postgres, MaxRowsCutsAnEndlessQuery) {
    // a recursive query streams its rows (generate_series would first materialize them all)
    const auto r = runCli({"info", "--data", url_, "--query",
                           "WITH RECURSIVE c(x) AS (SELECT 1 UNION ALL SELECT x + 1 FROM c) SELECT x, 'vol-rows-3' AS m FROM c",
                           "--max-rows", "1000"},
                          60.0);
    EXPECT_EQ(r.exitCode, 2) << r.describe();
    EXPECT_NE(r.err.find("more than 1000 rows (--max-rows 1000)"), std::string::npos) << r.describe();
    EXPECT_LT(r.seconds, 10.0) << r.describe();
    EXPECT_GE(secondsUntilGone(url_, "vol-rows-3", 10.0), 0.0);
    const std::string m = messageOf([&] {
        const ResourceLimits saved = resourceLimits();
        ResourceLimits l = saved;
        l.maxRows = 3;
        setResourceLimits(l);
        try {
            table("points");
        } catch (...) {
            setResourceLimits(saved);
            throw;
        }
        setResourceLimits(saved);
    });
    EXPECT_NE(m.find("points: more than 3 rows"), std::string::npos) << m;
}

// These need no server, but live here with the rest of the PostgreSQL source.
TEST(PostgresUrl, Recognized) {
    EXPECT_TRUE(isPostgresUrl("postgresql://u@h/db"));
    EXPECT_TRUE(isPostgresUrl("postgres://h/db"));
    EXPECT_FALSE(isPostgresUrl("data.csv"));
    EXPECT_FALSE(isPostgresUrl("postgresql:/x"));
}

TEST(PostgresUrl, RedactsPasswords) {
    EXPECT_EQ(redactPostgresUrl("postgresql://u:secret@h:5432/db"), "postgresql://u:***@h:5432/db");
    EXPECT_EQ(redactPostgresUrl("postgresql://u@h/db"), "postgresql://u@h/db");
    EXPECT_EQ(redactPostgresUrl("postgresql://u:p%40ss@h/db?sslmode=disable"), "postgresql://u:***@h/db?sslmode=disable");
    EXPECT_EQ(redactPostgresUrl("postgresql://h/db?user=u&password=secret&port=1"),
              "postgresql://h/db?user=u&password=***&port=1");
    EXPECT_EQ(redactPostgresUrl("postgresql://h/db?password=secret"), "postgresql://h/db?password=***");
}

TEST(PostgresUrl, BadUriIsAClearErrorWithoutThePassword) {
    std::string m = messageOf([] { readPostgres("postgresql://u:topsecret@h/db?nonsense=1", {.table = "t", .query = {}}); });
    EXPECT_NE(m.find("not a valid PostgreSQL connection URI"), std::string::npos) << m;
    EXPECT_EQ(m.find("topsecret"), std::string::npos) << m;
    m = messageOf([] { readPostgres("postgresql://u:topsecret@127.0.0.1:1/db?password=alsosecret", {.table = "t", .query = {}}); });
    EXPECT_EQ(m.find("topsecret"), std::string::npos) << m;
    EXPECT_EQ(m.find("alsosecret"), std::string::npos) << m;
}

}  // namespace
}  // namespace vol
