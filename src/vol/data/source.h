#pragma once
// Opens a data source named on the command line.
#include <cstdint>
#include <string>
#include <vector>

#include "vol/data/table.h"

namespace vol {

struct SourceSpec {
    std::string data;       // "" or "2sphere": the generator; a .csv/.tsv file; an SQLite file;
                            // a postgresql:// or postgres:// URI (postgres_source.h)
    std::string table;      // SQLite / PostgreSQL: table name
    std::string query;      // SQLite / PostgreSQL: SELECT query
    std::size_t records = 1000;  // generator: record count
    std::uint64_t seed = 1;      // generator: seed
    std::vector<std::string> kinds;  // --kind COLUMN=KIND, as given: the kinds that override inference
};

/// Loads the table the spec names, each column of the kind `kinds` gives it or else of the kind
/// inferred (column_builder.h). @throws InputError / ParseError, InputError for a source with no rows
/// (a header only, an empty query result, -n 0), and InputError naming the --kind flag for an unknown
/// kind or column, or a value its kind cannot take (with the file and line, or row, of the value).
Table openSource(const SourceSpec& spec);

}  // namespace vol
