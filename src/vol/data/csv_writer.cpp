#include "vol/data/csv_writer.h"

#include <fmt/format.h>

#include <string>

#include "vol/base/atomic_file.h"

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

std::string formatCsv(const Table& table, char delimiter) {
    std::string out;
    const bool one = table.columnCount() == 1;
    for (std::size_t c = 0; c < table.columnCount(); ++c) {
        if (c) out += delimiter;
        appendField(out, table.column(c).name, one);
    }
    out += '\n';
    for (std::size_t r = 0; r < table.rows(); ++r) {
        for (std::size_t c = 0; c < table.columnCount(); ++c) {
            if (c) out += delimiter;
            appendField(out, table.column(c).rawText(r), one);
        }
        out += '\n';
    }
    return out;
}

void writeCsv(const std::filesystem::path& path, const Table& table) {
    // readCsv reads a .tsv file as tab-separated: write it the same way.
    writeBytesAtomically(path, formatCsv(table, path.extension() == ".tsv" ? '\t' : ','));
}

}  // namespace vol
