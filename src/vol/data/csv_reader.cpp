#include "vol/data/csv_reader.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "vol/base/error.h"
#include "vol/base/input_file.h"
#include "vol/base/limits.h"
#include "vol/base/text.h"
#include "vol/data/column_builder.h"

namespace vol {

namespace {

// A push parser: feed() it chunks of any size, then finish(). Keeps its state between chunks.
class CsvParser {
public:
    CsvParser(std::string name, const CsvOptions& options) : name_(std::move(name)), options_(options) {}

    void feed(const char* data, std::size_t size) {
        const char delimiter = options_.delimiter;
        for (std::size_t i = 0; i < size;) {
            if (state_ == State::Unquoted && bomPos_ >= 3) {
                // Inside an unquoted field: the run of ordinary bytes up to the next delimiter, quote, CR,
                // LF or NUL at once (each of those goes through step(), as before).
                std::size_t j = i;
                unsigned char high = 0;
                while (j < size) {
                    const char c = data[j];
                    if (c == delimiter || c == '\n' || c == '\r' || c == '"' || c == '\0') break;
                    high |= static_cast<unsigned char>(c);
                    ++j;
                }
                if (j > i) {
                    appendRun(data + i, j - i, (high & 0x80) != 0);
                    i = j;
                    continue;
                }
            }
            step(data[i++]);
        }
    }

    Table finish() {
        if (bomPos_ > 0 && bomPos_ < 3) fail(1, 1, kBrokenBom);
        if (state_ == State::Quoted)
            fail(quoteLine_, column_ + 1, "unterminated quoted field (the quote opened here is never closed)");
        if (state_ == State::AfterCR) state_ = State::FieldStart;
        if (state_ != State::FieldStart || column_ > 0 || !field_.empty()) endRecord();
        if (!headerDone_) throw ParseError(name_, 0, 0, "empty file: expected a header row naming the columns");
        std::vector<Column> columns;
        columns.reserve(builders_.size());
        for (ColumnBuilder& b : builders_) columns.push_back(std::move(b).finish());
        return Table(name_, std::move(columns));
    }

private:
    enum class State { FieldStart, Unquoted, Quoted, QuoteInQuoted, AfterCR };

    [[noreturn]] void fail(std::size_t line, std::size_t column, const std::string& message) const {
        if (headerDone_ && column >= 1 && column <= names_.size())
            throw ParseError(name_, line, column, fmt::format("({}) {}", quotedText(names_[column - 1]), message));
        throw ParseError(name_, line, column, message);
    }

    // Not a byte order mark after all. When c continues the UTF-8 sequence the bytes matched so far
    // began (EF also starts valid characters such as U+FF21), they are data and are parsed as such.
    void endBomCheck(char c) {
        const int matched = bomPos_;
        bomPos_ = 3;
        if (matched == 0) return;
        if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) fail(1, 1, kBrokenBom);
        for (int k = 0; k < matched; ++k) step(static_cast<char>(kBom[k]));
    }

    // What append() does for each byte of a run with no NUL.
    void appendRun(const char* p, std::size_t n, bool high) {
        if (field_.size() + n > options_.maxFieldBytes)
            fail(line_, column_ + 1, fmt::format("field longer than {} bytes", options_.maxFieldBytes));
        highBit_ = highBit_ || high;
        field_.append(p, n);
    }

    void append(char c) {
        if (field_.size() >= options_.maxFieldBytes)
            fail(line_, column_ + 1, fmt::format("field longer than {} bytes", options_.maxFieldBytes));
        if (c == '\0') fail(line_, column_ + 1, "NUL byte in the data (is this a binary file?)");
        if (static_cast<unsigned char>(c) >= 0x80) highBit_ = true;
        field_.push_back(c);
    }

    void step(char c) {
        if (bomPos_ < 3) {
            if (static_cast<unsigned char>(c) == kBom[bomPos_]) {
                ++bomPos_;
                return;
            }
            endBomCheck(c);
        }
        switch (state_) {
            case State::AfterCR:
                state_ = State::FieldStart;
                if (c == '\n') return;  // CRLF: the record already ended at CR
                [[fallthrough]];
            case State::FieldStart:
                if (c == '"') {
                    state_ = State::Quoted;
                    quoteLine_ = line_;
                    quoted_ = true;
                    return;
                }
                state_ = State::Unquoted;
                [[fallthrough]];
            case State::Unquoted:
                if (c == options_.delimiter) endField();
                else if (c == '\n') endRecord(), ++line_, state_ = State::FieldStart;
                else if (c == '\r') endRecord(), ++line_, state_ = State::AfterCR;
                else if (c == '"') fail(line_, column_ + 1, "quote inside an unquoted field (quote the whole field and double the quote)");
                else append(c);
                return;
            case State::Quoted:
                if (c == '"') state_ = State::QuoteInQuoted;
                else {
                    if (c == '\n') ++line_;
                    append(c);
                }
                return;
            case State::QuoteInQuoted:
                if (c == '"') {
                    append('"');
                    state_ = State::Quoted;
                } else if (c == options_.delimiter) {
                    endField();
                    state_ = State::FieldStart;
                } else if (c == '\n') {
                    endRecord(), ++line_, state_ = State::FieldStart;
                } else if (c == '\r') {
                    endRecord(), ++line_, state_ = State::AfterCR;
                } else {
                    const auto u = static_cast<unsigned char>(c);
                    const std::string shown = u >= 0x20 && u < 0x7F ? fmt::format("'{}'", c) : fmt::format("byte 0x{:02X}", u);
                    fail(line_, column_ + 1, fmt::format("unexpected {} after a closing quote (expected a delimiter or the end of the line)", shown));
                }
                return;
        }
    }

    void endField() {
        if (highBit_) {
            std::size_t bad = findInvalidUtf8(field_);
            if (bad != std::string_view::npos)
                fail(line_, column_ + 1, fmt::format("invalid UTF-8 (byte {} of the field is 0x{:02X})", bad + 1,
                                                     static_cast<unsigned char>(field_[bad])));
        }
        if (!headerDone_) {
            std::string_view n = field_;
            if (!quoted_) {  // a quoted name is taken as written
                while (!n.empty() && (n.front() == ' ' || n.front() == '\t')) n.remove_prefix(1);
                while (!n.empty() && (n.back() == ' ' || n.back() == '\t')) n.remove_suffix(1);
            }
            std::string name = n.empty() ? fmt::format("column {}", column_ + 1) : std::string(n);
            if (names_.size() >= options_.maxColumns)
                fail(line_, column_ + 1, fmt::format("more than {} columns in the header", options_.maxColumns));
            // A hash lookup, not a scan: a header of a million fields must not take quadratic time.
            auto [it, inserted] = nameIndex_.try_emplace(name, names_.size());
            if (!inserted)
                fail(line_, column_ + 1, fmt::format("duplicate column name {} (also column {})", quotedText(name), it->second + 1));
            names_.push_back(name);
        } else {
            if (column_ >= builders_.size())
                fail(line_, column_ + 1, fmt::format("row has more fields than the header's {}", builders_.size()));
            // A quoted field is taken as written: its blanks are part of the value.
            switch (builders_[column_].addText(field_, quoted_)) {
                case ColumnBuilder::Result::Ok: break;
                case ColumnBuilder::Result::NonFinite:
                    fail(line_, column_ + 1, fmt::format("expected a finite number or a missing value, got {}", quotedText(field_)));
                case ColumnBuilder::Result::Mismatch: fail(line_, column_ + 1, builders_[column_].error());
            }
        }
        field_.clear();
        highBit_ = false;
        quoted_ = false;
        ++column_;
        state_ = State::FieldStart;
    }

    void endRecord() {
        if (column_ == 0 && field_.empty() && state_ != State::QuoteInQuoted) {
            state_ = State::FieldStart;  // blank line: skipped
            return;
        }
        endField();
        if (!headerDone_) {
            headerDone_ = true;
            // --kind: every column it names must be in the header (said before any row is read)
            const std::vector<const KindOverride*> forced = matchKindOverrides(options_.kinds, names_, name_);
            builders_.reserve(names_.size());
            for (std::size_t c = 0; c < names_.size(); ++c) builders_.emplace_back(names_[c], ColumnOptions{.forced = forced[c]});
            rows_.emplace(name_, names_.size());
        } else if (column_ != builders_.size()) {
            // The column named is the first one the row lacks.
            fail(line_, column_ + 1, fmt::format("row has {} field{}, expected {} as in the header", column_,
                                                 column_ == 1 ? "" : "s", builders_.size()));
        } else {
            rows_->add();
        }
        column_ = 0;
    }

    std::string name_;
    CsvOptions options_;
    State state_ = State::FieldStart;
    std::string field_;
    bool highBit_ = false;
    bool quoted_ = false;  // the current field was quoted
    static constexpr unsigned char kBom[3] = {0xEF, 0xBB, 0xBF};
    static constexpr const char* kBrokenBom = "invalid UTF-8 at the start of the file (broken byte order mark)";
    int bomPos_ = 0;  // bytes of the byte order mark matched so far; 3 once decided
    std::size_t line_ = 1;       // physical line of the current character
    std::size_t quoteLine_ = 0;  // line where the open quoted field began
    std::size_t column_ = 0;     // 0-based field index in the current record
    bool headerDone_ = false;
    std::vector<std::string> names_;
    std::unordered_map<std::string, std::size_t> nameIndex_;  // header name -> 0-based column
    std::vector<ColumnBuilder> builders_;
    std::optional<RowLimiter> rows_;  // once the header is read
};

}  // namespace

Table parseCsv(std::string_view text, const std::string& name, const CsvOptions& options) {
    CsvParser parser(name, options);
    parser.feed(text.data(), text.size());
    return parser.finish();
}

Table readCsv(InputFile& in, CsvOptions options, std::string_view alreadyRead) {
    if (std::filesystem::path(in.path()).extension() == ".tsv") options.delimiter = '\t';
    CsvParser parser(in.path(), options);
    parser.feed(alreadyRead.data(), alreadyRead.size());
    std::vector<char> buffer(options.chunkBytes);
    while (const std::size_t n = in.read(buffer.data(), buffer.size())) {
        parser.feed(buffer.data(), n);
        // what the columns hold so far (long fields and categories included) is in the process's memory
        requireWithinMemoryBudget(0, fmt::format("reading {}", shownText(in.path(), 256)), "read a smaller file, or fewer rows (--max-rows)");
    }
    return parser.finish();
}

Table readCsv(const std::filesystem::path& path, CsvOptions options) {
    InputFile in = InputFile::open(path.string(), "a data file");
    return readCsv(in, options, {});
}

}  // namespace vol
