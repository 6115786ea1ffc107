#pragma once
// Opens a data source named on the command line.
#include <cstdint>
#include <string>

#include "vol/data/table.h"

namespace vol {

struct SourceSpec {
    std::string data;       // "" or "2sphere": the generator; a .csv/.tsv file; an SQLite file;
                            // a postgresql:// or postgres:// URI (postgres_source.h)
    std::string table;      // SQLite / PostgreSQL: table name
    std::string query;      // SQLite / PostgreSQL: SELECT query
    std::size_t records = 1000;  // generator: record count
    std::uint64_t seed = 1;      // generator: seed
};

/// Loads the table the spec names. @throws InputError / ParseError, and InputError for a source
/// with no rows (a header only, an empty query result, -n 0).
Table openSource(const SourceSpec& spec);

}  // namespace vol
