#pragma once
// Reads a table, or the result of a SELECT query, from an SQLite database file, read-only.
// SQL NULL is a missing value; integers and reals are numbers; text goes through the same
// inference as CSV fields. A column's declared type is honoured (column_builder.h, DeclaredType):
// a TEXT column (VARCHAR, CHAR, CLOB) stays text even when its values are digits ("1776"); an
// INTEGER or REAL column is numeric (REAL never ordinal). A query's computed columns have no
// declared type and are inferred.
#include <filesystem>
#include <string>

#include <vector>

#include "vol/data/column_builder.h"
#include "vol/data/table.h"

namespace vol {

struct SqliteRequest {
    std::string table;  // a table or view name (quoted as an identifier), or
    std::string query;  // a SELECT statement; exactly one of the two is set
    std::vector<KindOverride> kinds;  // --kind COLUMN=KIND: a column's kind, not inferred
};

/// @throws InputError for a missing file, a missing table (listing those present), an SQL error,
///         or a BLOB value (naming the row and column).
Table readSqlite(const std::filesystem::path& path, const SqliteRequest& request);

/// True when the file is a regular file that starts with the SQLite header.
bool looksLikeSqlite(const std::filesystem::path& path);

}  // namespace vol
