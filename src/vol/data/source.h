#pragma once
// Opens a data source named on the command line.
#include <cstdint>
#include <string>

#include "vol/data/table.h"

namespace vol {

struct SourceSpec {
    std::string data;       // "" or "2sphere": the generator; a .csv/.tsv file; an SQLite file
    std::string table;      // SQLite: table name
    std::string query;      // SQLite: SELECT query
    std::size_t records = 1000;  // generator: record count
    std::uint64_t seed = 1;      // generator: seed
};

/// Loads the table the spec names. @throws InputError / ParseError.
Table openSource(const SourceSpec& spec);

}  // namespace vol
