#include "vol/data/csv_writer.h"

#include <fmt/format.h>

#include <cctype>
#include <stdexcept>
#include <string>

#include "vol/base/atomic_file.h"
#include "vol/base/error.h"
#include "vol/base/output_path.h"
#include "vol/base/text.h"

namespace vol {

namespace {
void appendField(std::string& out, const std::string& field, bool onlyField) {
    // Also quoted: a lone empty field (its line would be blank, and blank lines are skipped), and
    // a field starting with a UTF-8 byte order mark (at the start of the file it would be taken for one).
    const bool quote = field.find_first_of(",\"\r\n\t") != std::string::npos ||
                       (!field.empty() && (field.front() == ' ' || field.back() == ' ')) ||
                       (onlyField && field.empty()) || field.starts_with("\xEF\xBB\xBF");
    if (!quote) {
        out += field;
        return;
    }
    out += '"';
    for (char c : field) {
        if (c == '"') out += '"';
        out += c;
    }
    out += '"';
}
}  // namespace

namespace {
std::string formatHeader(const Table& table, char delimiter) {
    std::string out;
    const bool one = table.columnCount() == 1;
    for (std::size_t c = 0; c < table.columnCount(); ++c) {
        if (c) out += delimiter;
        appendField(out, table.column(c).name, one);
    }
    out += '\n';
    return out;
}
void appendRow(std::string& out, const Table& table, std::size_t r, char delimiter) {
    const bool one = table.columnCount() == 1;
    for (std::size_t c = 0; c < table.columnCount(); ++c) {
        if (c) out += delimiter;
        appendField(out, table.column(c).rawText(r), one);
    }
    out += '\n';
}
}  // namespace

std::string formatCsv(const Table& table, char delimiter) {
    std::string out = formatHeader(table, delimiter);
    for (std::size_t r = 0; r < table.rows(); ++r) appendRow(out, table, r, delimiter);
    return out;
}

std::string formatCsvRows(const Table& table, std::span<const std::size_t> rows, char delimiter) {
    std::string out = formatHeader(table, delimiter);
    for (std::size_t r : rows) {
        if (r >= table.rows()) throw std::out_of_range(fmt::format("formatCsvRows: row {} of a table of {}", r, table.rows()));
        appendRow(out, table, r, delimiter);
    }
    return out;
}

void checkCsvOutputPath(const std::filesystem::path& path, std::string_view flag) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".csv" && ext != ".tsv")
        throw InputError(fmt::format("{}{}{}: expected a file name ending in .csv or .tsv", flag, flag.empty() ? "" : " ", shownText(path.string(), 256)));
    checkOutputPath(path, flag);
}

void writeCsvRows(const std::filesystem::path& path, const Table& table, std::span<const std::size_t> rows) {
    writeBytesAtomically(path, formatCsvRows(table, rows, path.extension() == ".tsv" ? '\t' : ','));
}

void writeCsv(const std::filesystem::path& path, const Table& table) {
    // readCsv reads a .tsv file as tab-separated: write it the same way.
    writeBytesAtomically(path, formatCsv(table, path.extension() == ".tsv" ? '\t' : ','));
}

}  // namespace vol
