#include "vol/base/json_document.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "vol/base/error.h"
#include "vol/base/text.h"

namespace vol {

const JsonPosition* JsonPosition::member(std::string_view key) const {
    for (std::size_t n = 0; n < keys.size(); ++n)
        if (keys[n] == key) return &children[n];
    return nullptr;
}

std::size_t JsonPosition::keyOffset(std::string_view key) const {
    for (std::size_t n = 0; n < keys.size(); ++n)
        if (keys[n] == key) return keyOffsets[n];
    return offset;
}

LineColumn lineColumnAt(std::string_view text, std::size_t offset) {
    offset = std::min(offset, text.size());
    LineColumn lc;
    for (std::size_t n = 0; n < offset; ++n) {
        if (text[n] == '\n') {
            ++lc.line;
            lc.column = 1;
        } else {
            ++lc.column;
        }
    }
    return lc;
}

std::size_t findNestingBeyond(std::string_view text, int maxDepth) {
    int depth = 0;
    bool inString = false;
    for (std::size_t n = 0; n < text.size(); ++n) {
        const char ch = text[n];
        if (inString) {
            if (ch == '\\') ++n;  // skips the escaped character, so \" does not end the string
            else if (ch == '"') inString = false;
        } else if (ch == '"') {
            inString = true;
        } else if (ch == '[' || ch == '{') {
            if (++depth > maxDepth) return n;
        } else if (ch == ']' || ch == '}') {
            --depth;
        }
    }
    return std::string_view::npos;
}

namespace {

// A recursive descent over valid JSON: it only needs to find where values start and end.
class Scanner {
public:
    Scanner(std::string_view text, std::size_t start) : text_(text), pos_(start) {}
    std::size_t duplicate = std::string_view::npos;
    std::string duplicateKey;

    JsonPosition value() {
        skipSpace();
        JsonPosition p;
        p.offset = pos_;
        if (pos_ >= text_.size()) return p;
        const char ch = text_[pos_];
        if (ch == '{') {
            ++pos_;
            std::set<std::string> seen;
            for (;;) {
                skipSpace();
                if (pos_ >= text_.size() || text_[pos_] == '}') break;
                if (text_[pos_] == ',') { ++pos_; continue; }
                const std::size_t keyAt = pos_;
                std::string key = decodedString();
                if (!seen.insert(key).second && duplicate == std::string_view::npos) duplicate = keyAt, duplicateKey = key;
                skipSpace();
                if (pos_ < text_.size() && text_[pos_] == ':') ++pos_;
                p.keys.push_back(std::move(key));
                p.keyOffsets.push_back(keyAt);
                p.children.push_back(value());
            }
            ++pos_;
        } else if (ch == '[') {
            ++pos_;
            for (;;) {
                skipSpace();
                if (pos_ >= text_.size() || text_[pos_] == ']') break;
                if (text_[pos_] == ',') { ++pos_; continue; }
                p.children.push_back(value());
            }
            ++pos_;
        } else if (ch == '"') {
            skipString();
        } else {  // a number, true, false or null
            while (pos_ < text_.size() && !isDelimiter(text_[pos_])) ++pos_;
        }
        return p;
    }

private:
    static bool isDelimiter(char ch) { return ch == ',' || ch == ']' || ch == '}' || ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r'; }
    void skipSpace() {
        while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\n' || text_[pos_] == '\r')) ++pos_;
    }
    void skipString() {
        ++pos_;  // the opening quote
        while (pos_ < text_.size() && text_[pos_] != '"') pos_ += text_[pos_] == '\\' ? 2 : 1;
        ++pos_;
    }
    // Keys may hold escapes; nlohmann decodes the raw string exactly as it decoded the key.
    std::string decodedString() {
        const std::size_t start = pos_;
        skipString();
        const std::string_view raw = text_.substr(start, std::min(pos_, text_.size()) - start);
        try {
            return nlohmann::json::parse(raw).get<std::string>();
        } catch (const nlohmann::json::exception&) {
            return std::string(raw);  // not reached for a text nlohmann accepted
        }
    }

    std::string_view text_;
    std::size_t pos_;
};

}  // namespace

JsonPosition scanJsonPositions(std::string_view text, std::size_t& duplicate, std::string* duplicateKey) {
    // nlohmann skips a UTF-8 byte order mark at the start; offsets still count from the file's first byte.
    Scanner s(text, text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0);
    JsonPosition root = s.value();
    duplicate = s.duplicate;
    if (duplicateKey) *duplicateKey = s.duplicateKey;
    return root;
}

namespace {

// nlohmann reports a number too large for a double ("1e400") without its position: find the literal
// (outside strings) to name its line.
std::size_t findLiteral(std::string_view text, std::string_view literal) {
    bool inString = false;
    for (std::size_t n = 0; n < text.size(); ++n) {
        const char ch = text[n];
        if (inString) {
            if (ch == '\\') ++n;
            else if (ch == '"') inString = false;
        } else if (ch == '"') {
            inString = true;
        } else if (!literal.empty() && text.substr(n, literal.size()) == literal) {
            return n;
        }
    }
    return 0;
}

// "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error ..." -> "syntax error ..."
std::string withoutPrefix(std::string_view what) {
    const std::size_t column = what.find("column ");
    const std::size_t colon = what.find(": ", column == std::string_view::npos ? 0 : column);
    if (colon != std::string_view::npos) what.remove_prefix(colon + 2);
    else if (what.starts_with("[json.exception.") && what.find("] ") != std::string_view::npos) what.remove_prefix(what.find("] ") + 2);
    return shownText(what, 300);
}

}  // namespace

void failAt(std::string_view text, const std::string& file, std::size_t offset, const std::string& what) {
    const LineColumn lc = lineColumnAt(text, offset);
    throw ParseError(shownText(file, 256), lc.line, lc.column, what);
}

JsonDocument parseJsonDocument(std::string_view text, const std::string& file, int maxDepth) {
    using nlohmann::json;
    // Depth first: the position scan below recurses once per level.
    if (const std::size_t deep = findNestingBeyond(text, maxDepth); deep != std::string_view::npos)
        failAt(text, file, deep, fmt::format("JSON nested deeper than {} levels", maxDepth));
    JsonDocument doc;
    try {
        doc.value = json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        failAt(text, file, e.byte > 0 ? e.byte - 1 : 0, "not valid JSON: " + withoutPrefix(e.what()));
    } catch (const json::exception& e) {  // out_of_range 406: a number beyond a double
        const std::string what = e.what();
        const std::size_t q = what.find('\''), q2 = what.rfind('\'');
        const std::string literal = q != std::string::npos && q2 > q ? what.substr(q + 1, q2 - q - 1) : "";
        failAt(text, file, findLiteral(text, literal), "not valid JSON: " + withoutPrefix(what));
    }
    std::size_t duplicate = std::string_view::npos;
    std::string key;
    doc.positions = scanJsonPositions(text, duplicate, &key);
    if (duplicate != std::string_view::npos) failAt(text, file, duplicate, fmt::format("key {} appears twice in its object", quotedText(key)));
    return doc;
}

}  // namespace vol
