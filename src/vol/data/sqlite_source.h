#pragma once
// Reads a table, or the result of a SELECT query, from an SQLite database file, read-only.
// SQL NULL is a missing value; integers and reals are numbers; text goes through the same
// inference as CSV fields.
#include <filesystem>
#include <string>

#include "vol/data/table.h"

namespace vol {

struct SqliteRequest {
    std::string table;  // a table or view name (quoted as an identifier), or
    std::string query;  // a SELECT statement; exactly one of the two is set
};

/// @throws InputError for a missing file, a missing table (listing those present), an SQL error,
///         or a BLOB value (naming the row and column).
Table readSqlite(const std::filesystem::path& path, const SqliteRequest& request);

/// True when the file is a regular file that starts with the SQLite header.
bool looksLikeSqlite(const std::filesystem::path& path);

}  // namespace vol
