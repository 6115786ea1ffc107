#include "vol/data/postgres_source.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <libpq-fe.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "vol/base/error.h"
#include "vol/base/interrupt.h"
#include "vol/base/limits.h"
#include "vol/base/text.h"
#include "vol/data/column_builder.h"

namespace vol {

namespace {

// Type OIDs from the server's catalog (pg_type.dat); stable across versions.
constexpr Oid kBoolOid = 16, kByteaOid = 17, kInt8Oid = 20, kInt2Oid = 21, kInt4Oid = 23, kOidOid = 26,
              kFloat4Oid = 700, kFloat8Oid = 701, kNumericOid = 1700;

using Conn = std::unique_ptr<PGconn, decltype(&PQfinish)>;
using Result = std::unique_ptr<PGresult, decltype(&PQclear)>;

bool startsWith(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

void replaceAll(std::string& s, std::string_view what, std::string_view with) {
    if (what.empty()) return;
    for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + with.size()))
        s.replace(p, what.size(), with);
}

// What libpq reports, on one line, with the password scrubbed out (libpq does not echo passwords,
// but a message quoting the connection string must not leak one either).
std::string cleanMessage(std::string message, const std::string& password) {
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
    replaceAll(message, "\n\t", " ");
    replaceAll(message, "\n", "; ");
    if (password.size() >= 3) replaceAll(message, password, "***");
    return message;
}

// The parsed connection options that messages and defaults need.
struct ConnInfo {
    std::string password;
    bool hasConnectTimeout = false;
    bool hasClientEncoding = false;
};

ConnInfo parseConnInfo(const std::string& url, const std::string& where) {
    char* err = nullptr;
    PQconninfoOption* opts = PQconninfoParse(url.c_str(), &err);
    if (!opts) {
        std::string message = err ? err : "out of memory";
        if (err) PQfreemem(err);
        throw InputError(fmt::format("{}: not a valid PostgreSQL connection URI: {}", where, cleanMessage(message, "")));
    }
    ConnInfo info;
    for (PQconninfoOption* o = opts; o->keyword; ++o) {
        if (!o->val) continue;
        const std::string_view key = o->keyword;
        if (key == "password") info.password = o->val;
        else if (key == "connect_timeout") info.hasConnectTimeout = true;
        else if (key == "client_encoding") info.hasClientEncoding = true;
    }
    PQconninfoFree(opts);
    return info;
}

class Session {
public:
    Session(PGconn* conn, std::string where, std::string password)
        : conn_(conn, &PQfinish), where_(std::move(where)), password_(std::move(password)) {}
    Session(Session&&) = default;
    ~Session() {
        // Left in the middle of a query (an error, a limit): cancel it, so that the server does not
        // go on computing rows no one will read.
        if (conn_ && PQtransactionStatus(conn_.get()) == PQTRANS_ACTIVE) {
            if (PGcancel* cancel = PQgetCancel(conn_.get())) {
                char message[256];
                PQcancel(cancel, message, sizeof message);
                PQfreeCancel(cancel);
            }
        }
    }

    PGconn* get() const { return conn_.get(); }
    const std::string& where() const { return where_; }

    /// Runs one statement (extended protocol: exactly one statement) with text parameters.
    Result exec(const std::string& sql, const std::vector<std::string>& params = {}) const {
        std::vector<const char*> values;
        for (const std::string& p : params) values.push_back(p.c_str());
        Result r(PQexecParams(conn_.get(), sql.c_str(), static_cast<int>(values.size()), nullptr,
                              values.empty() ? nullptr : values.data(), nullptr, nullptr, 0),
                 &PQclear);
        const ExecStatusType s = r ? PQresultStatus(r.get()) : PGRES_FATAL_ERROR;
        if (s != PGRES_COMMAND_OK && s != PGRES_TUPLES_OK) fail(r.get());
        return r;
    }

    [[noreturn]] void fail(const PGresult* r) const {
        if (!r) throw InputError(fmt::format("{}: {}", where_, cleanMessage(PQerrorMessage(conn_.get()), password_)));
        const char* state = PQresultErrorField(r, PG_DIAG_SQLSTATE);
        const char* primary = PQresultErrorField(r, PG_DIAG_MESSAGE_PRIMARY);
        std::string message = primary ? primary : PQresultErrorMessage(r);
        if (const char* detail = PQresultErrorField(r, PG_DIAG_MESSAGE_DETAIL)) message += fmt::format(" ({})", detail);
        if (const char* hint = PQresultErrorField(r, PG_DIAG_MESSAGE_HINT)) message += fmt::format(" (hint: {})", hint);
        if (const char* pos = PQresultErrorField(r, PG_DIAG_STATEMENT_POSITION))
            message += fmt::format(" at character {} of the query", pos);
        message = cleanMessage(message, password_);
        // 42601 syntax_error, for the extended protocol's one statement: said in this tool's words
        if (state && std::string_view(state) == "42601" && primary && std::string_view(primary).find("multiple commands") != std::string_view::npos)
            throw InputError(fmt::format("{}: only one SQL statement is accepted; the query holds more ({})", where_, message));
        // 25006 read_only_sql_transaction: the statement tried to write.
        if (state && std::string_view(state) == "25006")
            throw InputError(fmt::format("{}: only a read-only SELECT query is accepted; the server refused: {}", where_, message));
        throw InputError(fmt::format("{}: SQL error: {}", where_, message));
    }

    std::string escapeIdentifier(const std::string& name) const {
        char* q = PQescapeIdentifier(conn_.get(), name.c_str(), name.size());
        if (!q) throw InputError(fmt::format("{}: cannot quote the name \"{}\": {}", where_, name,
                                             cleanMessage(PQerrorMessage(conn_.get()), password_)));
        std::string s(q);
        PQfreemem(q);
        return s;
    }

private:
    Conn conn_;
    std::string where_;
    std::string password_;
};

Session connect(const std::string& url) {
    const std::string where = redactPostgresUrl(url);
    const ConnInfo info = parseConnInfo(url, where);
    // "dbname" with expand_dbname = 1 takes the whole URI; the keywords after it add defaults the
    // URI did not set (a later keyword overrides an earlier one, so only add what is absent).
    std::vector<const char*> keys = {"dbname", "fallback_application_name"};
    std::vector<const char*> values = {url.c_str(), "volumetrics"};
    if (!info.hasConnectTimeout) keys.push_back("connect_timeout"), values.push_back("5");
    if (!info.hasClientEncoding) keys.push_back("client_encoding"), values.push_back("UTF8");
    keys.push_back(nullptr);
    values.push_back(nullptr);
    PGconn* conn = PQconnectdbParams(keys.data(), values.data(), 1);
    if (!conn) throw InputError(fmt::format("{}: cannot connect: out of memory", where));
    Session session(conn, where, info.password);
    if (PQstatus(conn) != CONNECTION_OK)
        throw InputError(fmt::format("{}: cannot connect to the database \"{}\": {}", where, PQdb(conn) ? PQdb(conn) : "",
                                     cleanMessage(PQerrorMessage(conn), info.password)));
    return session;
}

// The SELECT that reads a table by name: a table or view of the current schema, else "schema.table".
std::string tableQuery(const Session& s, const std::string& table) {
    Result schema = s.exec("SELECT current_schema()");
    const std::string current = PQgetisnull(schema.get(), 0, 0) ? std::string() : PQgetvalue(schema.get(), 0, 0);
    // tables, views, materialized views, foreign and partitioned tables
    static const std::string kRelations =
        "SELECT c.relname::text FROM pg_catalog.pg_class c JOIN pg_catalog.pg_namespace n ON n.oid = c.relnamespace "
        "WHERE n.nspname = $1 AND c.relkind IN ('r', 'v', 'm', 'f', 'p')";
    Result list = s.exec(kRelations + " ORDER BY 1", {current});
    std::vector<std::string> tables;
    for (int r = 0; r < PQntuples(list.get()); ++r) tables.emplace_back(PQgetvalue(list.get(), r, 0));
    if (std::find(tables.begin(), tables.end(), table) != tables.end())
        return "SELECT * FROM " + s.escapeIdentifier(current) + "." + s.escapeIdentifier(table);
    if (const auto dot = table.find('.'); dot != std::string::npos) {
        const std::string sch = table.substr(0, dot), name = table.substr(dot + 1);
        Result found = s.exec(kRelations + " AND c.relname = $2", {sch, name});
        if (PQntuples(found.get()) > 0) return "SELECT * FROM " + s.escapeIdentifier(sch) + "." + s.escapeIdentifier(name);
    }
    throw InputError(fmt::format("{}: no table named \"{}\" in schema \"{}\"; tables present: {}", s.where(), table, current,
                                 tables.empty() ? std::string("(none)") : fmt::format("{}", fmt::join(tables, ", "))));
}

// Called from the SIGINT/SIGTERM handler (interrupt.h): PQcancel is async-signal-safe.
void cancelQuery(void* arg) {
    char message[256];
    PQcancel(static_cast<PGcancel*>(arg), message, sizeof message);
}

enum class ValueKind { Number, Bool, Text };

ValueKind valueKind(Oid type) {
    switch (type) {
        case kInt2Oid: case kInt4Oid: case kInt8Oid: case kOidOid: case kFloat4Oid: case kFloat8Oid: case kNumericOid:
            return ValueKind::Number;
        case kBoolOid: return ValueKind::Bool;
        default: return ValueKind::Text;
    }
}

// A number in the server's text output: digits, or NaN / Infinity / -Infinity.
std::optional<double> parseServerNumber(std::string_view t) {
    if (t == "NaN") return std::numeric_limits<double>::quiet_NaN();
    if (t == "Infinity") return std::numeric_limits<double>::infinity();
    if (t == "-Infinity") return -std::numeric_limits<double>::infinity();
    double v = 0.0;
    auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ptr != t.data() + t.size()) return std::nullopt;
    if (ec == std::errc::result_out_of_range) {  // a numeric beyond double: infinite; a tiny one: zero
        v = std::strtod(std::string(t).c_str(), nullptr);  // from_chars leaves v unset: which was it?
        return std::abs(v) < 1.0 ? 0.0 : std::numeric_limits<double>::infinity();
    }
    if (ec != std::errc()) return std::nullopt;
    return v;
}

}  // namespace

bool isPostgresUrl(std::string_view data) { return startsWith(data, "postgresql://") || startsWith(data, "postgres://"); }

std::string redactPostgresUrl(std::string_view url) {
    std::string out(url);
    const std::size_t scheme = out.find("://");
    if (scheme != std::string::npos) {
        const std::size_t start = scheme + 3;
        const std::size_t end = std::min(out.find_first_of("/?", start), out.size());
        const std::size_t at = out.rfind('@', end == 0 ? 0 : end - 1);
        if (at != std::string::npos && at >= start) {
            const std::size_t colon = out.find(':', start);
            if (colon != std::string::npos && colon < at) out.replace(colon + 1, at - colon - 1, "***");
        }
    }
    // password=... among the query parameters
    if (const std::size_t q = out.find('?'); q != std::string::npos) {
        for (std::size_t p = q; p != std::string::npos && p < out.size(); p = out.find('&', p + 1)) {
            const std::size_t key = p + 1;
            if (out.compare(key, 9, "password=") == 0) {
                const std::size_t value = key + 9;
                const std::size_t stop = std::min(out.find('&', value), out.size());
                out.replace(value, stop - value, "***");
            }
        }
    }
    return out;
}

Table readPostgres(const std::string& url, const PostgresRequest& request) {
    if (request.table.empty() == request.query.empty())
        throw InputError(fmt::format("{}: give either a table name (--table) or a query (--query)", redactPostgresUrl(url)));
    Session s = connect(url);
    const std::string& where = s.where();
    // SIGINT or SIGTERM while the server works: send it a cancel request (PQcancel is safe in a
    // signal handler), so that the query stops on the server too, then throw Interrupted.
    std::unique_ptr<PGcancel, decltype(&PQfreeCancel)> cancel(PQgetCancel(s.get()), &PQfreeCancel);
    CancellableSection section(&cancelQuery, cancel.get());
    s.exec("BEGIN READ ONLY");
    // The server ends a statement that runs past the timeout, even if this client is gone by then.
    const double timeout = resourceLimits().timeoutSeconds;
    if (timeout > 0)
        s.exec(fmt::format("SET LOCAL statement_timeout = {}", static_cast<long long>(std::ceil(timeout * 1000.0))));
    const std::string sql = request.table.empty() ? request.query : tableQuery(s, request.table);

    // Stream the rows one at a time (single-row mode), so memory stays close to the built columns.
    if (!PQsendQueryParams(s.get(), sql.c_str(), 0, nullptr, nullptr, nullptr, nullptr, 0))
        throw InputError(fmt::format("{}: cannot send the query: {}", where, cleanMessage(PQerrorMessage(s.get()), "")));
    PQsetSingleRowMode(s.get());

    std::vector<ColumnBuilder> builders;
    std::vector<std::string> names;
    std::vector<ValueKind> kinds;
    bool described = false;
    auto describe = [&](const PGresult* r) {
        const int n = PQnfields(r);
        if (n == 0) throw InputError(fmt::format("{}: the query returns no columns", where));
        for (int c = 0; c < n; ++c) {
            const char* nm = PQfname(r, c);
            names.emplace_back(nm && *nm ? nm : fmt::format("column {}", c + 1));
            if (const std::string bad = describeInvalidUtf8(names.back(), "name"); !bad.empty())
                throw InputError(fmt::format("{}: column {}: {}", where, c + 1, bad));
            if (PQftype(r, c) == kByteaOid)
                throw InputError(fmt::format("{}: column {} is bytea (binary); expected numbers, text or NULL", where,
                                             quotedText(names.back())));
            kinds.push_back(valueKind(PQftype(r, c)));
        }
        checkDistinctColumnNames(names, where);
        // --kind: every column it names must be in the result
        const std::vector<const KindOverride*> forced =
            matchKindOverrides(request.kinds, names, request.table.empty() ? where : where + ":" + request.table);
        for (std::size_t c = 0; c < names.size(); ++c) builders.emplace_back(names[c], ColumnOptions{.forced = forced[c]});
        described = true;
    };
    std::size_t row = 0;
    std::optional<RowLimiter> rows;
    for (;;) {
        Result r(PQgetResult(s.get()), &PQclear);
        if (!r) break;
        switch (PQresultStatus(r.get())) {
            case PGRES_SINGLE_TUPLE: {
                if (!described) describe(r.get());
                if (!rows) rows.emplace(request.table.empty() ? where : where + ":" + request.table, builders.size());
                ++row;
                rows->add();
                for (int c = 0; c < static_cast<int>(builders.size()); ++c) {
                    ColumnBuilder& b = builders[static_cast<std::size_t>(c)];
                    if (PQgetisnull(r.get(), 0, c)) {
                        b.addMissing();
                        continue;
                    }
                    const std::string_view text(PQgetvalue(r.get(), 0, c), static_cast<std::size_t>(PQgetlength(r.get(), 0, c)));
                    if (const std::string bad = describeInvalidUtf8(text); !bad.empty())
                        throw InputError(fmt::format("{}: row {}, column {}: {}", where, row,
                                                     quotedText(names[static_cast<std::size_t>(c)]), bad));
                    ColumnBuilder::Result added = ColumnBuilder::Result::Ok;
                    // --kind nominal takes the server's own text of a number, and true/false for a bool
                    const ValueKind kind = b.wantsText() ? ValueKind::Text : kinds[static_cast<std::size_t>(c)];
                    switch (kind) {
                        case ValueKind::Bool: added = b.addNumber(text == "t" ? 1.0 : 0.0); break;
                        case ValueKind::Number:
                            if (auto v = parseServerNumber(text)) added = b.addNumber(*v);
                            else added = b.addText(text);
                            break;
                        case ValueKind::Text:
                            added = kinds[static_cast<std::size_t>(c)] == ValueKind::Bool ? b.addText(text == "t" ? "true" : "false")
                                                                                          : b.addText(text);
                            break;
                    }
                    if (added == ColumnBuilder::Result::Mismatch)
                        throw InputError(fmt::format("{}: row {}, column {}: {}", where, row,
                                                     quotedText(names[static_cast<std::size_t>(c)]), b.error()));
                    if (added == ColumnBuilder::Result::NonFinite)
                        throw InputError(fmt::format("{}: row {}, column {}: expected a finite number or NULL, got {}",
                                                     where, row, quotedText(names[static_cast<std::size_t>(c)]), quotedText(text)));
                }
                break;
            }
            case PGRES_TUPLES_OK:  // the end of the rows (all of them, when there were none)
                if (!described) describe(r.get());
                break;
            case PGRES_COMMAND_OK:
                throw InputError(fmt::format("{}: only a read-only SELECT query is accepted; this statement returns no rows", where));
            case PGRES_EMPTY_QUERY: throw InputError(fmt::format("{}: the query is empty", where));
            case PGRES_COPY_OUT:
            case PGRES_COPY_IN:
            case PGRES_COPY_BOTH:
                throw InputError(fmt::format("{}: COPY is not accepted; give a SELECT query", where));
            default: {
                section.throwIfInterrupted();  // the cancel request that a signal sent ended the query
                const char* state = PQresultErrorField(r.get(), PG_DIAG_SQLSTATE);
                if (state && std::string_view(state) == "57014")  // query_canceled: the statement timeout
                    throw InputError(fmt::format("{}: the query ran longer than {} s (--timeout) and the server stopped it", where,
                                                 timeout));
                s.fail(r.get());
            }
        }
    }
    section.throwIfInterrupted();
    s.exec("ROLLBACK");  // nothing was written; end the read-only transaction without a commit

    refuseUnresolvedNonFinite(builders, names, where);
    std::vector<Column> columns;
    columns.reserve(builders.size());
    for (ColumnBuilder& b : builders) columns.push_back(std::move(b).finish());
    return Table(request.table.empty() ? where : where + ":" + request.table, std::move(columns));
}

}  // namespace vol
