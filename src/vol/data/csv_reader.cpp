#include "vol/data/csv_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <exception>
#include <cstring>
#include <memory>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include "vol/base/error.h"
#include "vol/base/input_file.h"
#include "vol/base/limits.h"
#include "vol/base/text.h"
#include "vol/data/column_builder.h"

namespace vol {

namespace {

// Fields of consecutive records, split by the tokenizer but not yet converted to values. The
// tokenizer fills one block while the columns convert the one before it, column by column in
// parallel: each column still sees its values in row order, so what it infers, and the first error
// it meets, are what reading the values one by one would give.
struct FieldBlock {
    static constexpr std::uint64_t kQuoted = std::uint64_t{1} << 63;

    std::string text;  // the fields' texts, one after another
    // Per field, where its text ends in `text`, with kQuoted set for a quoted field.
    std::vector<std::uint64_t> ends;
    // (first field, line) where the physical line of the fields' ends changes.
    std::vector<std::pair<std::size_t, std::size_t>> lines;
    std::size_t firstColumn = 0;  // the column of the first field (a block may start mid-row)

    std::size_t size() const { return ends.size(); }
    static std::size_t endOf(std::uint64_t e) { return static_cast<std::size_t>(e & ~kQuoted); }
    std::string_view field(std::size_t k) const {
        const std::size_t begin = k == 0 ? 0 : endOf(ends[k - 1]);
        return std::string_view(text).substr(begin, endOf(ends[k]) - begin);
    }
    void add(std::size_t line, bool quoted) {
        if (lines.empty() || lines.back().second != line) lines.emplace_back(ends.size(), line);
        ends.push_back(text.size() | (quoted ? kQuoted : 0));
    }
    // The physical line field k ended on.
    std::size_t lineOf(std::size_t k) const {
        auto it = std::upper_bound(lines.begin(), lines.end(), k, [](std::size_t f, const auto& l) { return f < l.first; });
        return std::prev(it)->second;
    }
    void clear() {
        text.clear(), ends.clear(), lines.clear();
        firstColumn = 0;
    }
};

// A block is handed to the columns when it holds this many fields or bytes of text.
constexpr std::size_t kBlockFields = std::size_t{1} << 14;
constexpr std::size_t kBlockBytes = std::size_t{256} << 10;
// Below this many fields a block is converted on the calling thread alone.
constexpr std::size_t kParallelFields = 4096;

// A push parser: feed() it chunks of any size, then finish(). Keeps its state between chunks.
class CsvParser {
public:
    CsvParser(std::string name, const CsvOptions& options) : name_(std::move(name)), options_(options) {
        for (unsigned char c : {static_cast<unsigned char>(options_.delimiter), static_cast<unsigned char>('\n'),
                                static_cast<unsigned char>('\r'), static_cast<unsigned char>('"'), static_cast<unsigned char>('\0')})
            endsUnquotedRun_[c] = true;
        for (unsigned char c : {static_cast<unsigned char>('\n'), static_cast<unsigned char>('"'), static_cast<unsigned char>('\0')})
            endsQuotedRun_[c] = true;
    }
    CsvParser(const CsvParser&) = delete;
    CsvParser& operator=(const CsvParser&) = delete;
    ~CsvParser() {
        if (inFlight_) try {
                tasks_.wait();
            } catch (...) {  // an error is already on its way out
            }
    }

    void feed(const char* data, std::size_t size) {
        try {
            tokenize(data, size);
        } catch (...) {
            if (conversionFailed_) throw;
            failAfterEarlierFields(std::current_exception());
        }
    }

    Table finish() {
        try {
            endOfInput();
        } catch (...) {
            if (conversionFailed_) throw;
            failAfterEarlierFields(std::current_exception());
        }
        drain();
        convert(current_, true);
        // An infinite number given as text in a column that stayed numeric: refused where it was read.
        for (std::size_t c = 0; c < builders_.size(); ++c)
            if (builders_[c].unresolvedNonFinite())
                fail(deferred_[c].line, c + 1, fmt::format("expected a finite number or a missing value, got {}", quotedText(deferred_[c].text)));
        std::vector<Column> columns(builders_.size());
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, builders_.size(), 1), [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t c = r.begin(); c != r.end(); ++c) columns[c] = std::move(builders_[c]).finish();
        });
        return Table(name_, std::move(columns));
    }

private:
    enum class State { FieldStart, Unquoted, Quoted, QuoteInQuoted, AfterCR };

    struct ConversionFailure {
        std::size_t field = 0;  // index in its block
        ColumnBuilder::Result result = ColumnBuilder::Result::Ok;
        std::string message;  // Mismatch: the builder's error
    };

    void tokenize(const char* data, std::size_t size) {
        const char delimiter = options_.delimiter;
        for (std::size_t i = 0; i < size;) {
            const bool unquoted = state_ == State::Unquoted || state_ == State::FieldStart;
            if (bomPos_ >= 3 && (unquoted || state_ == State::Quoted)) {
                // In or at the start of a field: the run of ordinary bytes up to the next byte that
                // means something (a quote opening a field stops the run at once and goes to step()).
                const bool (&ends)[256] = unquoted ? endsUnquotedRun_ : endsQuotedRun_;
                std::size_t j = i;
                unsigned char high = 0;
                while (j < size) {
                    const auto c = static_cast<unsigned char>(data[j]);
                    if (ends[c]) break;
                    high |= c;
                    ++j;
                }
                if (j > i) {
                    appendRun(data + i, j - i, (high & 0x80) != 0);
                    if (unquoted) state_ = State::Unquoted;
                    i = j;
                }
                if (i == size) break;
                // The common ends of an unquoted field, taken as step() takes them.
                if (unquoted) {
                    if (data[i] == delimiter) {
                        endField();
                        ++i;
                        continue;
                    }
                    if (data[i] == '\n') {
                        endRecord(), ++line_, state_ = State::FieldStart;
                        ++i;
                        continue;
                    }
                }
            }
            step(data[i++]);
        }
    }

    void endOfInput() {
        if (bomPos_ > 0 && bomPos_ < 3) fail(1, 1, kBrokenBom);
        if (state_ == State::Quoted)
            fail(quoteLine_, column_ + 1, "unterminated quoted field (the quote opened here is never closed)");
        if (state_ == State::AfterCR) state_ = State::FieldStart;
        if (state_ != State::FieldStart || column_ > 0 || fieldBytes() > 0) endRecord();
        if (!headerDone_) throw ParseError(name_, 0, 0, "empty file: expected a header row naming the columns");
    }

    [[noreturn]] void fail(std::size_t line, std::size_t column, const std::string& message) const {
        if (headerDone_ && column >= 1 && column <= names_.size())
            throw ParseError(name_, line, column, fmt::format("({}) {}", quotedText(names_[column - 1]), message));
        throw ParseError(name_, line, column, message);
    }

    // The tokenizer stopped at an error; the fields before it come first, as when each value was
    // converted as soon as it was read: the block being converted, then the one being filled.
    [[noreturn]] void failAfterEarlierFields(std::exception_ptr error) {
        drain();
        convert(current_, true);
        std::rethrow_exception(error);
    }

    // Waits for the block being converted, and reports its first failure.
    void drain() {
        if (!inFlight_) return;
        inFlight_ = false;
        tasks_.wait();
        raiseFirstFailure(converting_);
    }

    // Hands the filled block to the columns and goes on with an empty one.
    void flush() {
        drain();
        std::swap(current_, converting_);
        current_.clear();
        inFlight_ = true;
        tasks_.run([this] { convert(converting_, false); });
    }

    // Adds the block's fields to their columns; with `report`, throws its first failure.
    void convert(const FieldBlock& block, bool report) {
        const std::size_t columns = builders_.size();
        failures_.assign(columns, ConversionFailure{});
        if (block.size() == 0) return;
        auto convertColumn = [&](std::size_t c) {
            // Locals, not the block's members, inside the loop: the block sits beside what the
            // tokenizer writes for every field, and reading it there would share that cache line.
            ColumnBuilder& builder = builders_[c];
            const char* const text = block.text.data();
            const std::uint64_t* const ends = block.ends.data();
            const std::size_t n = block.size();
            for (std::size_t k = (c + columns - block.firstColumn) % columns; k < n; k += columns) {
                const std::size_t begin = k == 0 ? 0 : FieldBlock::endOf(ends[k - 1]), end = FieldBlock::endOf(ends[k]);
                const ColumnBuilder::Result result =
                    builder.addText(std::string_view(text + begin, end - begin), (ends[k] & FieldBlock::kQuoted) != 0);
                if (result == ColumnBuilder::Result::Deferred) {
                    deferred_[c] = {block.lineOf(k), std::string(text + begin, end - begin)};
                } else if (result != ColumnBuilder::Result::Ok) {
                    failures_[c] = {k, result, result == ColumnBuilder::Result::Mismatch ? builder.error() : std::string()};
                    return;
                }
            }
        };
        if (block.size() < kParallelFields) {
            for (std::size_t c = 0; c < columns; ++c) convertColumn(c);
        } else {
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, columns, 1), [&](const tbb::blocked_range<std::size_t>& r) {
                for (std::size_t c = r.begin(); c != r.end(); ++c) convertColumn(c);
            });
        }
        if (report) raiseFirstFailure(block);
    }

    // The failure at the block's earliest field, if any, as the error for its file, line and column.
    void raiseFirstFailure(const FieldBlock& block) {
        const ConversionFailure* first = nullptr;
        for (const ConversionFailure& f : failures_)
            if (f.result != ColumnBuilder::Result::Ok && (!first || f.field < first->field)) first = &f;
        if (!first) return;
        conversionFailed_ = true;
        const std::size_t column = (block.firstColumn + first->field) % builders_.size();
        const std::size_t line = block.lineOf(first->field);
        if (first->result == ColumnBuilder::Result::NonFinite)
            fail(line, column + 1, fmt::format("expected a finite number or a missing value, got {}", quotedText(block.field(first->field))));
        fail(line, column + 1, first->message);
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

    std::size_t fieldBytes() const { return current_.text.size() - fieldStart_; }
    std::string_view fieldText() const { return std::string_view(current_.text).substr(fieldStart_); }

    // What append() does for each byte of a run with no NUL.
    void appendRun(const char* p, std::size_t n, bool high) {
        if (fieldBytes() + n > options_.maxFieldBytes)
            fail(line_, column_ + 1, fmt::format("field longer than {} bytes", options_.maxFieldBytes));
        highBit_ = highBit_ || high;
        current_.text.append(p, n);
    }

    void append(char c) {
        if (fieldBytes() >= options_.maxFieldBytes)
            fail(line_, column_ + 1, fmt::format("field longer than {} bytes", options_.maxFieldBytes));
        if (c == '\0') fail(line_, column_ + 1, "NUL byte in the data (is this a binary file?)");
        if (static_cast<unsigned char>(c) >= 0x80) highBit_ = true;
        current_.text.push_back(c);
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
            std::size_t bad = findInvalidUtf8(fieldText());
            if (bad != std::string_view::npos)
                fail(line_, column_ + 1, fmt::format("invalid UTF-8 (byte {} of the field is 0x{:02X})", bad + 1,
                                                     static_cast<unsigned char>(fieldText()[bad])));
        }
        if (!headerDone_) {
            std::string_view n = fieldText();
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
            current_.text.resize(fieldStart_);
        } else {
            if (column_ >= builders_.size())
                fail(line_, column_ + 1, fmt::format("row has more fields than the header's {}", builders_.size()));
            // A quoted field is taken as written: its blanks are part of the value.
            if (current_.ends.empty()) current_.firstColumn = column_;
            current_.add(line_, quoted_);
            if (current_.size() >= kBlockFields || current_.text.size() >= kBlockBytes) flush();
        }
        fieldStart_ = current_.text.size();
        highBit_ = false;
        quoted_ = false;
        ++column_;
        state_ = State::FieldStart;
    }

    void endRecord() {
        if (column_ == 0 && fieldBytes() == 0 && state_ != State::QuoteInQuoted) {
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
            deferred_.assign(names_.size(), DeferredValue{});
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
    bool endsUnquotedRun_[256] = {};  // bytes that end a run of ordinary bytes in an unquoted field
    bool endsQuotedRun_[256] = {};    // ... in a quoted field
    State state_ = State::FieldStart;
    FieldBlock current_;          // being filled; the field being read is its text from fieldStart_
    std::size_t fieldStart_ = 0;
    alignas(64) FieldBlock converting_;  // being converted while inFlight_ (on a cache line of its own)
    alignas(64) bool inFlight_ = false;
    bool conversionFailed_ = false;  // the error on its way out is a conversion's: no fields come before it
    std::vector<ConversionFailure> failures_;  // per column, the last converted block's first failure
    struct DeferredValue {
        std::size_t line = 0;
        std::string text;
    };
    std::vector<DeferredValue> deferred_;  // per column, where its first infinite number (as text) was read
    tbb::task_group tasks_;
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
