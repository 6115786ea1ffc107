#include "vol/data/filter.h"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>

#include "vol/base/error.h"
#include "vol/base/text.h"
#include "vol/data/time.h"

namespace vol {

namespace {

// @row: the record's row number (0 first), a column of whole numbers that is never missing.
constexpr std::size_t kRowColumn = SIZE_MAX;

enum class Tok : std::uint8_t { Name, Row, String, Number, Op, LParen, RParen, DotDot, And, Or, Not, In, End };

struct Token {
    Tok kind = Tok::End;
    std::size_t pos = 0;  // byte offset in the text
    std::size_t length = 0;
    std::string text;     // Name: the column name (quotes removed); String: the string
    double number = 0;
    RecordFilter::Op op = RecordFilter::Op::Eq;
    bool quoted = false;  // Name: written in quotes
    char quote = 0;       // Name: the quote character
};

bool nameStart(unsigned char c) { return std::isalpha(c) || c == '_' || c >= 0x80; }
bool nameChar(unsigned char c) { return std::isalnum(c) || c == '_' || c == '.' || c >= 0x80; }
bool digit(char c) { return c >= '0' && c <= '9'; }

bool keyword(std::string_view word, std::string_view kw) {
    if (word.size() != kw.size()) return false;
    for (std::size_t i = 0; i < word.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(word[i])) != kw[i]) return false;
    return true;
}

RecordFilter::Op flipped(RecordFilter::Op op) {
    using Op = RecordFilter::Op;
    switch (op) {
        case Op::Lt: return Op::Gt;
        case Op::Le: return Op::Ge;
        case Op::Gt: return Op::Lt;
        case Op::Ge: return Op::Le;
        default: return op;
    }
}

template <typename T>
bool compare(const T& a, RecordFilter::Op op, const T& b) {
    using Op = RecordFilter::Op;
    switch (op) {
        case Op::Lt: return a < b;
        case Op::Le: return a <= b;
        case Op::Gt: return a > b;
        case Op::Ge: return a >= b;
        case Op::Eq: return a == b;
        case Op::Ne: return a != b;
    }
    return false;
}

bool numericKind(ColumnKind k) { return k != ColumnKind::Nominal; }

}  // namespace

class FilterParser {
public:
    FilterParser(std::string_view text, const Table& table, std::string_view flag) : text_(text), table_(table), flag_(flag) {}

    RecordFilter run() {
        if (text_.size() > kMaxFilterBytes)
            throw InputError(fmt::format("{} {}: longer than {} bytes", flag_, quotedText(text_), kMaxFilterBytes));
        lex();
        f_.text_ = std::string(text_);
        f_.root_ = parseOr(0);
        if (peek().kind == Tok::Op) fail(peek(), "and, or or the end (a range is written COLUMN in LO..HI)");
        if (peek().kind != Tok::End) fail(peek(), "and, or or the end");
        f_.comparisons_ = comparisons_;
        return std::move(f_);
    }

private:
    using Node = RecordFilter::Node;
    using Op = RecordFilter::Op;

    [[noreturn]] void error(std::size_t pos, const std::string& what) const {
        throw InputError(fmt::format("{} {}: at position {}: {}", flag_, quotedText(text_), pos + 1, what));
    }

    std::string found(const Token& t) const {
        if (t.kind == Tok::End) return "the end";
        return fmt::format("'{}'", shownText(text_.substr(t.pos, t.length), 32));
    }

    [[noreturn]] void fail(const Token& t, std::string_view expected) const {
        error(t.pos, fmt::format("expected {}, found {}", expected, found(t)));
    }

    // --- tokens ---------------------------------------------------------------------------------
    void lex() {
        std::size_t i = 0;
        const std::size_t n = text_.size();
        while (true) {
            while (i < n && (text_[i] == ' ' || text_[i] == '\t' || text_[i] == '\n' || text_[i] == '\r')) ++i;
            Token t;
            t.pos = i;
            if (i >= n) {
                tokens_.push_back(t);
                return;
            }
            const char c = text_[i];
            auto two = [&](char next) { return i + 1 < n && text_[i + 1] == next; };
            if (c == '(' || c == ')') {
                t.kind = c == '(' ? Tok::LParen : Tok::RParen, t.length = 1;
            } else if (c == '.' && two('.')) {
                t.kind = Tok::DotDot, t.length = 2;
            } else if (c == '<' || c == '>' || c == '=' || c == '!') {
                t.kind = Tok::Op;
                if (c == '!' && !two('=')) error(i, "expected != (negation is written `not`)");
                t.length = two('=') ? 2 : 1;
                t.op = c == '<' ? (t.length == 2 ? Op::Le : Op::Lt) : c == '>' ? (t.length == 2 ? Op::Ge : Op::Gt) : c == '=' ? Op::Eq : Op::Ne;
                if (c == '<' && two('>')) t.op = Op::Ne, t.length = 2;  // SQL's <>
            } else if (c == '"' || c == '`' || c == '\'') {
                std::size_t j = i + 1;
                std::string s;
                bool closed = false;
                while (j < n) {
                    if (text_[j] == c) {
                        if (j + 1 < n && text_[j + 1] == c) {
                            s += c, j += 2;
                            continue;
                        }
                        closed = true;
                        ++j;
                        break;
                    }
                    s += text_[j++];
                }
                if (!closed)
                    error(i, fmt::format("{} not closed (expected {} before the end)", c == '\'' ? "a string" : "a quoted column name", c));
                t.kind = c == '\'' ? Tok::String : Tok::Name;
                t.quoted = c != '\'';
                t.quote = c;
                t.text = std::move(s);
                t.length = j - i;
            } else if (digit(c) || ((c == '-' || c == '+' || c == '.') && i + 1 < n && (digit(text_[i + 1]) || (text_[i + 1] == '.' && c != '.' && i + 2 < n && digit(text_[i + 2]))))) {
                std::size_t j = i;
                if (text_[j] == '-' || text_[j] == '+') ++j;
                while (j < n && digit(text_[j])) ++j;
                if (j + 1 < n && text_[j] == '.' && digit(text_[j + 1])) {
                    ++j;
                    while (j < n && digit(text_[j])) ++j;
                }
                if (j < n && (text_[j] == 'e' || text_[j] == 'E')) {
                    std::size_t k = j + 1;
                    if (k < n && (text_[k] == '+' || text_[k] == '-')) ++k;
                    if (k < n && digit(text_[k])) {
                        while (k < n && digit(text_[k])) ++k;
                        j = k;
                    }
                }
                std::size_t from = i + (text_[i] == '+' ? 1 : 0);
                double v = 0;
                const auto [end, ec] = std::from_chars(text_.data() + from, text_.data() + j, v);
                if (ec != std::errc() || end != text_.data() + j || !std::isfinite(v))
                    error(i, fmt::format("the number {} is out of range", shownText(text_.substr(i, j - i), 32)));
                t.kind = Tok::Number, t.number = v, t.length = j - i;
            } else if (c == '@') {
                std::size_t j = i + 1;
                while (j < n && nameChar(static_cast<unsigned char>(text_[j])) && text_[j] != '.') ++j;
                if (!keyword(text_.substr(i + 1, j - i - 1), "row"))
                    error(i, fmt::format("unknown {}: the one name with @ is @row (the record's row, 0 first)", shownText(text_.substr(i, j - i), 32)));
                t.kind = Tok::Row, t.length = j - i, t.text = "@row";
            } else if (nameStart(static_cast<unsigned char>(c))) {
                std::size_t j = i;
                while (j < n && nameChar(static_cast<unsigned char>(text_[j]))) {
                    if (text_[j] == '.' && j + 1 < n && text_[j + 1] == '.') break;
                    ++j;
                }
                t.length = j - i;
                t.text = std::string(text_.substr(i, j - i));
                t.kind = keyword(t.text, "and") ? Tok::And : keyword(t.text, "or") ? Tok::Or : keyword(t.text, "not") ? Tok::Not
                         : keyword(t.text, "in") ? Tok::In : Tok::Name;
            } else {
                error(i, fmt::format("unexpected character '{}'", shownText(text_.substr(i, 1))));
            }
            i += t.length;
            tokens_.push_back(std::move(t));
        }
    }

    const Token& peek() const { return tokens_[at_]; }
    const Token& next() { return tokens_[at_ < tokens_.size() - 1 ? at_++ : at_]; }

    std::uint32_t add(Node n) {
        f_.nodes_.push_back(std::move(n));
        return static_cast<std::uint32_t>(f_.nodes_.size() - 1);
    }

    // --- grammar --------------------------------------------------------------------------------
    std::uint32_t parseOr(int depth) {
        std::vector<std::uint32_t> parts{parseAnd(depth)};
        while (peek().kind == Tok::Or) {
            next();
            parts.push_back(parseAnd(depth));
        }
        if (parts.size() == 1) return parts[0];
        Node n;
        n.kind = Node::Kind::Or;
        n.children = std::move(parts);
        return add(std::move(n));
    }

    std::uint32_t parseAnd(int depth) {
        std::vector<std::uint32_t> parts{parseNot(depth)};
        while (peek().kind == Tok::And) {
            next();
            parts.push_back(parseNot(depth));
        }
        if (parts.size() == 1) return parts[0];
        Node n;
        n.kind = Node::Kind::And;
        n.children = std::move(parts);
        return add(std::move(n));
    }

    std::uint32_t parseNot(int depth) {
        const Token& t = peek();
        if (t.kind == Tok::Not || t.kind == Tok::LParen) {
            if (depth >= kMaxFilterDepth) error(t.pos, fmt::format("nested more than {} levels deep", kMaxFilterDepth));
        }
        if (t.kind == Tok::Not) {
            next();
            Node n;
            n.kind = Node::Kind::Not;
            n.children = {parseNot(depth + 1)};
            return add(std::move(n));
        }
        if (t.kind == Tok::LParen) {
            next();
            const std::uint32_t inner = parseOr(depth + 1);
            if (peek().kind != Tok::RParen) fail(peek(), "')', and or or");
            next();
            return inner;
        }
        return parseComparison();
    }

    struct Operand {
        enum class Kind { Column, Number, Text } kind = Kind::Number;
        std::size_t column = 0;
        double number = 0;
        std::string text;
        const Token* token = nullptr;
    };

    Operand parseOperand(std::string_view expected) {
        const Token& t = peek();
        Operand o;
        o.token = &t;
        switch (t.kind) {
            case Tok::Number:
                o.kind = Operand::Kind::Number, o.number = t.number;
                break;
            case Tok::String:
                o.kind = Operand::Kind::Text, o.text = t.text;
                break;
            case Tok::Row:
                o.kind = Operand::Kind::Column, o.column = kRowColumn;
                break;
            case Tok::Name: {
                o.kind = Operand::Kind::Column;
                const auto c = table_.find(t.text);
                if (!c) unknownColumn(t);
                o.column = *c;
                break;
            }
            default:
                fail(t, expected);
        }
        next();
        return o;
    }

    [[noreturn]] void unknownColumn(const Token& t) const {
        std::string names;
        for (const std::string& n : table_.columnNames()) names += (names.empty() ? "" : ", ") + n;
        std::string hint;
        if (t.quote == '"') hint = fmt::format(" (a string is written in single quotes: '{}')", shownText(t.text, 32));
        else if (!t.quoted)
            hint = fmt::format(" (a string is written in single quotes: '{}'; a name with spaces or other signs in double quotes or backquotes)",
                               shownText(t.text, 32));
        throw InputError(fmt::format("{} {}: at position {}: unknown column {}{}; columns: {}", flag_, quotedText(text_), t.pos + 1,
                                     quotedText(t.text), hint, shownText(names, 300)));
    }

    const Column& col(std::size_t c) const {
        static const Column rowColumn = [] {
            Column r;
            r.name = "@row";
            r.kind = ColumnKind::Ordinal;
            return r;
        }();
        return c == kRowColumn ? rowColumn : table_.column(c);
    }

    std::string columnKindText(const Column& c) const {
        return c.kind == ColumnKind::Nominal ? "text" : c.kind == ColumnKind::Time ? "dates" : "numbers";
    }

    // A literal compared with column `c`, as the number (numeric columns) or the text (nominal).
    void literalFor(const Operand& lit, std::size_t c, double& number, std::string& text) const {
        const Column& column = col(c);
        if (column.kind == ColumnKind::Nominal) {
            if (lit.kind != Operand::Kind::Text)
                error(lit.token->pos, fmt::format("column {} holds text: compare it with a string in single quotes, e.g. '{}'",
                                                  quotedText(column.name), shownText(text_.substr(lit.token->pos, lit.token->length), 32)));
            text = lit.text;
            return;
        }
        if (lit.kind == Operand::Kind::Number) {
            // On a time column a number is read as --kind reads it: 2021 is the year, not 2021 s after 1970.
            number = column.kind == ColumnKind::Time ? timeFromNumber(lit.number) : lit.number;
            if (column.kind == ColumnKind::Time && !isCalendarTime(number))
                error(lit.token->pos, fmt::format("the time column {} holds the years 1 to 9999: expected a year, a date in quotes or seconds "
                                                  "since 1970 within them, found {}",
                                                  quotedText(column.name), shownText(text_.substr(lit.token->pos, lit.token->length), 32)));
            return;
        }
        if (column.kind == ColumnKind::Time) {
            const auto t = parseDateTime(lit.text);
            if (!t) error(lit.token->pos, fmt::format("expected a date for the time column {}, found '{}'", quotedText(column.name), shownText(lit.text, 32)));
            number = *t;
            return;
        }
        error(lit.token->pos, fmt::format("column {} holds numbers: compare it with a number, not a string", quotedText(column.name)));
    }

    void countComparison(const Token& at) {
        if (++comparisons_ > kMaxFilterComparisons) error(at.pos, fmt::format("more than {} comparisons", kMaxFilterComparisons));
    }

    void fillCategories(Node& n) const {
        const Column& c = col(n.column);
        n.byCategory.resize(c.categories.size());
        for (std::size_t k = 0; k < c.categories.size(); ++k) {
            const std::string& v = c.categories[k];
            n.byCategory[k] = n.kind == Node::Kind::Range ? (v >= n.text && v <= n.hiText) : compare(v, n.op, n.text);
        }
    }

    std::uint32_t parseComparison() {
        const Token& first = peek();
        countComparison(first);
        const Operand a = parseOperand("a comparison (a column, a number or a 'string'), 'not' or '('");
        const Token& opTok = peek();
        Node n;
        if (opTok.kind == Tok::In) {
            next();
            if (a.kind != Operand::Kind::Column) error(first.pos, "a range `in LO..HI` needs a column on its left");
            const Operand lo = parseOperand("the low end of a range LO..HI (a number or a 'string')");
            if (lo.kind == Operand::Kind::Column) error(lo.token->pos, "the ends of a range are numbers or 'strings', not columns");
            if (peek().kind != Tok::DotDot) fail(peek(), "'..' between the ends of the range");
            next();
            const Operand hi = parseOperand("the high end of a range LO..HI (a number or a 'string')");
            if (hi.kind == Operand::Kind::Column) error(hi.token->pos, "the ends of a range are numbers or 'strings', not columns");
            n.kind = Node::Kind::Range;
            n.column = a.column;
            literalFor(lo, a.column, n.number, n.text);
            literalFor(hi, a.column, n.hi, n.hiText);
            n.textual = col(a.column).kind == ColumnKind::Nominal;
            if (n.textual ? n.text > n.hiText : n.number > n.hi) error(lo.token->pos, "an empty range: its low end is above its high end");
            if (n.textual) fillCategories(n);
            return add(std::move(n));
        }
        if (opTok.kind != Tok::Op) {
            if (a.kind == Operand::Kind::Column) fail(opTok, fmt::format("a comparison (< <= > >= == != or in) after column {}", quotedText(col(a.column).name)));
            fail(opTok, "a comparison operator (< <= > >= == !=)");
        }
        next();
        const Operand b = parseOperand("a column, a number or a 'string' after the operator");
        n.kind = Node::Kind::Compare;
        n.op = opTok.op;
        if (a.kind != Operand::Kind::Column && b.kind != Operand::Kind::Column) error(first.pos, "a comparison needs a column on one side");
        if (a.kind == Operand::Kind::Column && b.kind == Operand::Kind::Column) {
            const Column &ca = col(a.column), &cb = col(b.column);
            if (numericKind(ca.kind) != numericKind(cb.kind))
                error(first.pos, fmt::format("column {} holds {} and column {} holds {}: they cannot be compared", quotedText(ca.name),
                                             columnKindText(ca), quotedText(cb.name), columnKindText(cb)));
            n.column = a.column, n.againstColumn = true, n.other = b.column;
            n.textual = ca.kind == ColumnKind::Nominal;
            return add(std::move(n));
        }
        const Operand& column = a.kind == Operand::Kind::Column ? a : b;
        const Operand& literal = a.kind == Operand::Kind::Column ? b : a;
        if (a.kind != Operand::Kind::Column) n.op = flipped(n.op);
        n.column = column.column;
        literalFor(literal, column.column, n.number, n.text);
        n.textual = col(column.column).kind == ColumnKind::Nominal;
        if (n.textual) fillCategories(n);
        return add(std::move(n));
    }

    std::string_view text_;
    const Table& table_;
    std::string_view flag_;
    std::vector<Token> tokens_;
    std::size_t at_ = 0;
    std::size_t comparisons_ = 0;
    RecordFilter f_;
};

RecordFilter RecordFilter::parse(std::string_view text, const Table& table, std::string_view flag) {
    return FilterParser(text, table, flag).run();
}

RecordFilter::Truth RecordFilter::eval(const Table& table, std::uint32_t node, std::size_t row) const {
    const Node& n = nodes_[node];
    switch (n.kind) {
        case Node::Kind::And: {
            Truth t = Truth::True;
            for (std::uint32_t c : n.children) {
                const Truth x = eval(table, c, row);
                if (x == Truth::False) return Truth::False;
                if (x == Truth::Unknown) t = Truth::Unknown;
            }
            return t;
        }
        case Node::Kind::Or: {
            Truth t = Truth::False;
            for (std::uint32_t c : n.children) {
                const Truth x = eval(table, c, row);
                if (x == Truth::True) return Truth::True;
                if (x == Truth::Unknown) t = Truth::Unknown;
            }
            return t;
        }
        case Node::Kind::Not: {
            const Truth x = eval(table, n.children[0], row);
            return x == Truth::Unknown ? x : x == Truth::True ? Truth::False : Truth::True;
        }
        case Node::Kind::Compare:
        case Node::Kind::Range: break;
    }
    // a column's value at the row (@row: the row itself), nullopt when missing
    auto valueOf = [&](std::size_t column) -> std::optional<double> {
        if (column == kRowColumn) return static_cast<double>(row);
        if (column >= table.columnCount()) return std::nullopt;
        const Column& c = table.column(column);
        if (row >= c.size() || c.isMissing(row)) return std::nullopt;
        return c.values[row];
    };
    const std::optional<double> value = valueOf(n.column);
    if (!value) return Truth::Unknown;
    const double v = *value;
    bool result = false;
    if (n.againstColumn) {
        const std::optional<double> other = valueOf(n.other);
        if (!other) return Truth::Unknown;
        if (n.textual) {
            const Column& c = table.column(n.column);
            const Column& o = table.column(n.other);
            const auto i = static_cast<std::size_t>(v), j = static_cast<std::size_t>(o.values[row]);
            if (i >= c.categories.size() || j >= o.categories.size()) return Truth::Unknown;
            result = compare(c.categories[i], n.op, o.categories[j]);
        } else {
            result = compare(v, n.op, *other);
        }
    } else if (n.textual) {
        const auto k = static_cast<std::size_t>(v);
        if (k >= n.byCategory.size()) return Truth::Unknown;
        result = n.byCategory[k] != 0;
    } else if (n.kind == Node::Kind::Range) {
        result = v >= n.number && v <= n.hi;
    } else {
        result = compare(v, n.op, n.number);
    }
    return result ? Truth::True : Truth::False;
}

bool RecordFilter::matches(const Table& table, std::size_t row) const {
    return !nodes_.empty() && row < table.rows() && eval(table, root_, row) == Truth::True;
}

std::vector<std::uint8_t> RecordFilter::evaluate(const Table& table) const {
    std::vector<std::uint8_t> out(table.rows(), 0);
    for (std::size_t r = 0; r < out.size(); ++r) out[r] = matches(table, r) ? 1 : 0;
    return out;
}

}  // namespace vol
