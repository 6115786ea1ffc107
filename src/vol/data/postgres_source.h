#pragma once
// Reads a table, or the result of a SELECT query, from a PostgreSQL server through libpq, read-only.
// The data string is a libpq connection URI: postgresql://USER[:PASSWORD]@HOST[:PORT]/DB[?PARAM=...]
// (postgres:// too). SQL NULL is a missing value; int2/int4/int8, float4/float8, numeric, oid and
// bool (0/1) are numbers; every other type goes through the same text inference as CSV fields
// (column_builder.h); bytea is refused.
//
// Safety: everything runs inside BEGIN READ ONLY ... ROLLBACK, a query is sent with the extended
// protocol (one statement only, so "SELECT 1; COMMIT; DELETE ..." cannot smuggle a write), table
// names are quoted with PQescapeIdentifier, the connection has connect_timeout=5 unless the URI
// sets its own, and no message ever contains the password.
#include <string>
#include <string_view>

#include <vector>

#include "vol/data/column_builder.h"
#include "vol/data/table.h"

namespace vol {

struct PostgresRequest {
    std::string table;  // a table or view in the current schema, or "schema.table"; or
    std::string query;  // a SELECT statement; exactly one of the two is set
    std::vector<KindOverride> kinds;  // --kind COLUMN=KIND: a column's kind, not inferred
};

/// True when the data string names a PostgreSQL database (starts with postgresql:// or postgres://).
bool isPostgresUrl(std::string_view data);

/// The URI with any password (in the user info or a password= parameter) replaced by "***".
std::string redactPostgresUrl(std::string_view url);

/// @throws InputError naming the server and database (never the password) for a bad URI, a failed
///         connection (with libpq's message), a missing table (listing the tables present), an SQL
///         error, a write attempt, a bytea or infinite value (naming the row and column).
Table readPostgres(const std::string& url, const PostgresRequest& request);

}  // namespace vol
