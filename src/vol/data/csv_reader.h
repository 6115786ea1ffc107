#pragma once
// CSV reader: RFC 4180 quoting (delimiters, quotes and newlines inside quoted fields, "" for a quote),
// LF or CRLF line ends, an optional UTF-8 byte order mark, a header row, per-column kind inference
// and missing values (see column_builder.h). Streams the file in fixed-size chunks, so memory stays
// close to the size of the parsed columns. The calling thread splits the fields into blocks; each
// block is converted column by column in parallel (oneTBB) while the next one is split. A column
// sees its values in row order, and the error reported is the earliest bad field in the file,
// whether the splitting or a column found it: the result is that of reading value by value.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "vol/data/column_builder.h"
#include "vol/data/table.h"

namespace vol {

class InputFile;

struct CsvOptions {
    char delimiter = ',';                          // ',' ; readCsv picks '\t' for a .tsv file
    std::size_t maxFieldBytes = 64u << 20;         // a longer field is an error, not an allocation
    std::size_t maxColumns = 100000;               // a wider header is an error (each column costs memory)
    std::size_t chunkBytes = 1u << 20;             // read size while streaming
    std::vector<KindOverride> kinds;               // --kind COLUMN=KIND: a column's kind, not inferred
};

/// Reads a CSV file with a header row (opened under the input policy, input_file.h: a regular file,
/// or a pipe or FIFO read once). Unquoted fields lose their surrounding blanks; quoted fields are
/// taken as written.
/// @throws ParseError naming the file, line and column for malformed input (unterminated quote,
///         ragged row, bad UTF-8, NUL byte, infinite number, duplicate header, too many columns),
///         InputError when unreadable, not a file, or past --max-rows or the memory budget.
Table readCsv(const std::filesystem::path& path, CsvOptions options = {});

/// Reads CSV from an opened input whose first bytes, `alreadyRead`, were taken off it already (to
/// tell a CSV file from an SQLite database without reading a pipe twice).
Table readCsv(InputFile& in, CsvOptions options, std::string_view alreadyRead);

/// Parses CSV text held in memory; `name` stands for the file in messages.
Table parseCsv(std::string_view text, const std::string& name, const CsvOptions& options = {});

}  // namespace vol
