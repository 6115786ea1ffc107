#include "vol/data/csv_writer.h"

#include <fmt/format.h>

#include <string>

#include "vol/base/atomic_file.h"

namespace vol {

namespace {
void appendField(std::string& out, const std::string& field) {
    const bool quote = field.find_first_of(",\"\r\n") != std::string::npos ||
                       (!field.empty() && (field.front() == ' ' || field.back() == ' '));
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

void writeCsv(const std::filesystem::path& path, const Table& table) {
    std::string out;
    for (std::size_t c = 0; c < table.columnCount(); ++c) {
        if (c) out += ',';
        appendField(out, table.column(c).name);
    }
    out += '\n';
    for (std::size_t r = 0; r < table.rows(); ++r) {
        for (std::size_t c = 0; c < table.columnCount(); ++c) {
            if (c) out += ',';
            appendField(out, table.column(c).rawText(r));
        }
        out += '\n';
    }
    writeBytesAtomically(path, out);
}

}  // namespace vol
