#include "jsonparser.h"

#include "core/text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace lpg::json {

std::string ParseError::toString() const {
    if (location.line <= 0)
        return message;
    return substitute(translate("Json", "line %1, column %2: %3"),
                      {std::to_string(location.line), std::to_string(location.column), message});
}

namespace {

//! Length of the valid UTF-8 sequence starting at s[i], or 0 if it is invalid.
std::size_t utf8SequenceLength(std::string_view s, std::size_t i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80)
        return 1;
    std::size_t len = 0;
    unsigned min = 0;
    unsigned cp = 0;
    if ((c & 0xE0) == 0xC0) {
        len = 2;
        cp = c & 0x1F;
        min = 0x80;
    } else if ((c & 0xF0) == 0xE0) {
        len = 3;
        cp = c & 0x0F;
        min = 0x800;
    } else if ((c & 0xF8) == 0xF0) {
        len = 4;
        cp = c & 0x07;
        min = 0x10000;
    } else {
        return 0;
    }
    if (i + len > s.size())
        return 0;
    for (std::size_t k = 1; k < len; ++k) {
        const auto cc = static_cast<unsigned char>(s[i + k]);
        if ((cc & 0xC0) != 0x80)
            return 0;
        cp = (cp << 6) | (cc & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
        return 0;
    return len;
}

void appendUtf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
        out += static_cast<char>(cp);
    } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    }
}

struct Failure {
    ParseError error;
};

class Parser {
public:
    Parser(std::string_view text, Syntax syntax, ParseLimits limits)
        : s_(text)
        , syntax_(syntax)
        , limits_(limits) {}

    Value parseDocument() {
        checkUtf8();
        skipBom();
        skipSpace();
        if (atEnd())
            fail(translate("Json", "the file is empty"));
        Value v = parseValue(0);
        skipSpace();
        if (!atEnd())
            fail(substitute(translate("Json", "unexpected text after the end of the document: %1"),
                            {describeHere()}));
        return v;
    }

    Value parseListingDocument(std::string* prefixName) {
        checkUtf8();
        skipBom();
        skipSpace();
        if (atEnd())
            fail(translate("Json", "the listing is empty"));
        // Optional prefix: `identifier =` or `'name':` (the paper prints both forms).
        const std::size_t save = pos_;
        std::string name;
        if (isIdentStart(peek())) {
            name = readIdentifier();
            skipSpace();
            if (peek() == '=' && peekAt(1) != '=') {
                ++pos_;
            } else {
                pos_ = save;
                name.clear();
            }
        } else if (peek() == '\'' || peek() == '"') {
            Value key = parseString();
            skipSpace();
            if (peek() == ':') {
                ++pos_;
                name = key.toString();
            } else {
                pos_ = save;
            }
        }
        if (prefixName)
            *prefixName = name;
        skipSpace();
        if (atEnd())
            fail(substitute(translate("Json", "expected a list of task dicts after '%1'"), {name}));
        Value v = parseValue(0);
        skipSpace();
        if (peek() == ',') { // a listing copied out of a dict ends with a comma
            ++pos_;
            skipSpace();
        }
        if (!atEnd())
            fail(substitute(translate("Json", "unexpected text after the listing: %1 (a listing "
                                              "holds one list of task dicts and no Python "
                                              "statements)"),
                            {describeHere()}));
        return v;
    }

private:
    [[noreturn]] void fail(std::string message) const { failAt(pos_, std::move(message)); }

    [[noreturn]] void failAt(std::size_t offset, std::string message) const {
        throw Failure{ParseError{locationOf(offset, true), std::move(message)}};
    }

    //! Line and column of a byte offset. Columns count characters for error messages
    //! (`exact`) and bytes for the locations stored in values, so that reading a long
    //! one-line file stays linear.
    Location locationOf(std::size_t offset, bool exact = false) const {
        if (lineStarts_.empty()) {
            lineStarts_.push_back(0);
            for (std::size_t i = 0; i < s_.size(); ++i)
                if (s_[i] == '\n')
                    lineStarts_.push_back(i + 1);
        }
        offset = std::min(offset, s_.size());
        const auto it = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset) - 1;
        Location loc{static_cast<int>(it - lineStarts_.begin()) + 1, 1};
        if (!exact) {
            loc.column = static_cast<int>(std::min<std::size_t>(offset - *it + 1, INT32_MAX));
            return loc;
        }
        for (std::size_t i = *it; i < offset; ++i)
            if ((static_cast<unsigned char>(s_[i]) & 0xC0) != 0x80)
                ++loc.column;
        return loc;
    }

    void checkUtf8() const {
        for (std::size_t i = 0; i < s_.size();) {
            const std::size_t len = utf8SequenceLength(s_, i);
            if (len == 0)
                failAt(i,
                       substitute(translate("Json",
                                            "the file is not valid UTF-8 (byte 0x%1 at offset %2)"),
                                  {hexByte(s_[i]), std::to_string(i)}));
            if (s_[i] == '\0')
                failAt(i, translate("Json", "the file contains a NUL byte (is it a binary file?)"));
            i += len;
        }
    }

    static std::string hexByte(char c) {
        static const char digits[] = "0123456789ABCDEF";
        const auto u = static_cast<unsigned char>(c);
        return {digits[u >> 4], digits[u & 0xF]};
    }

    void skipBom() {
        if (s_.substr(0, 3) == "\xEF\xBB\xBF")
            pos_ = 3;
    }

    bool atEnd() const { return pos_ >= s_.size(); }
    char peek() const { return atEnd() ? '\0' : s_[pos_]; }
    char peekAt(std::size_t k) const { return pos_ + k < s_.size() ? s_[pos_ + k] : '\0'; }

    static bool isIdentStart(char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    }
    static bool isIdentChar(char c) { return isIdentStart(c) || (c >= '0' && c <= '9'); }

    std::string readIdentifier() {
        const std::size_t b = pos_;
        while (!atEnd() && isIdentChar(peek()))
            ++pos_;
        return std::string(s_.substr(b, pos_ - b));
    }

    void skipSpace() {
        while (!atEnd()) {
            const char c = peek();
            if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
                ++pos_;
            } else if (syntax_ == Syntax::PythonLiteral && c == '#') {
                while (!atEnd() && peek() != '\n')
                    ++pos_;
            } else if (syntax_ == Syntax::PythonLiteral && c == '\\' && peekAt(1) == '\n') {
                pos_ += 2; // explicit line continuation
            } else {
                break;
            }
        }
    }

    std::string describeHere() const {
        if (atEnd())
            return translate("Json", "end of file");
        std::size_t len = 0;
        while (pos_ + len < s_.size() && len < 16 && s_[pos_ + len] != '\n')
            ++len;
        std::string out(1, '\'');
        out.append(s_.substr(pos_, len));
        out += '\'';
        return out;
    }

    void countValue() {
        if (++values_ > limits_.max_values)
            fail(substitute(translate("Json", "the document has more than %1 values"),
                            {std::to_string(limits_.max_values)}));
    }

    Value parseValue(int depth) {
        countValue();
        const std::size_t start = pos_;
        Value v;
        const char c = peek();
        if (c == '{') {
            v = parseObject(depth + 1);
        } else if (c == '[' || (syntax_ == Syntax::PythonLiteral && c == '(')) {
            v = parseArray(depth + 1);
        } else if (c == '"' || (syntax_ == Syntax::PythonLiteral && c == '\'')) {
            v = parseString();
        } else if (c == '-' || c == '+' || c == '.' || (c >= '0' && c <= '9')) {
            v = parseNumber();
        } else if (isIdentStart(c)) {
            v = parseWord();
        } else if (atEnd()) {
            fail(translate("Json", "unexpected end of file: a value is missing"));
        } else {
            fail(substitute(translate("Json", "expected a value, found %1"), {describeHere()}));
        }
        v.setLocation(locationOf(start));
        return v;
    }

    Value parseWord() {
        const std::size_t start = pos_;
        const std::string w = readIdentifier();
        if (syntax_ == Syntax::Json) {
            if (w == "true")
                return Value(true);
            if (w == "false")
                return Value(false);
            if (w == "null")
                return Value(nullptr);
            if (w == "NaN" || w == "nan" || w == "Infinity" || w == "inf")
                failAt(
                    start,
                    substitute(
                        translate("Json", "'%1' is not a valid JSON number; values must be finite"),
                        {w}));
            if (w == "True" || w == "False" || w == "None")
                failAt(start, substitute(translate("Json", "'%1' is Python syntax; JSON uses true, "
                                                           "false and null (use Import paper "
                                                           "listing for Python-style text)"),
                                         {w}));
            failAt(start, substitute(translate("Json", "expected a value, found '%1'"), {w}));
        }
        if (w == "True")
            return Value(true);
        if (w == "False")
            return Value(false);
        if (w == "None")
            return Value(nullptr);
        if (w == "nan" || w == "inf" || w == "float")
            failAt(
                start,
                substitute(translate("Json", "'%1' is not allowed: values must be finite numbers"),
                           {w}));
        failAt(start, substitute(translate("Json", "'%1' is not a literal value (a listing may "
                                                   "contain only numbers, strings, lists and "
                                                   "dicts, not variables or code)"),
                                 {w}));
    }

    Value parseNumber() {
        const std::size_t start = pos_;
        bool plus = false;
        if (peek() == '+') {
            if (syntax_ == Syntax::Json)
                fail(translate("Json", "a JSON number cannot start with '+'"));
            plus = true;
            ++pos_;
        } else if (peek() == '-') {
            ++pos_;
        }
        bool sawDigit = false;
        bool sawDot = false;
        bool sawExp = false;
        while (!atEnd()) {
            const char c = peek();
            if (c >= '0' && c <= '9') {
                sawDigit = true;
                ++pos_;
            } else if (c == '.' && !sawDot && !sawExp) {
                sawDot = true;
                ++pos_;
            } else if ((c == 'e' || c == 'E') && sawDigit && !sawExp) {
                sawExp = true;
                ++pos_;
                if (peek() == '+' || peek() == '-')
                    ++pos_;
                if (!(peek() >= '0' && peek() <= '9'))
                    fail(translate("Json", "malformed number: digits expected after the exponent"));
            } else if (c == '_' && syntax_ == Syntax::PythonLiteral && sawDigit) {
                ++pos_;
            } else {
                break;
            }
        }
        if (!sawDigit)
            failAt(start, substitute(translate("Json", "malformed number %1"),
                                     {std::string(s_.substr(start, pos_ - start + 1))}));
        if (isIdentChar(peek()))
            fail(substitute(translate("Json", "malformed number: unexpected '%1'"),
                            {std::string(1, peek())}));
        std::string text(s_.substr(start + (plus ? 1 : 0), pos_ - start - (plus ? 1 : 0)));
        if (syntax_ == Syntax::Json) {
            // RFC 8259: no leading zeros, digits on both sides of the point.
            const std::size_t d = text[0] == '-' ? 1 : 0;
            if (text.size() > d + 1 && text[d] == '0' && text[d + 1] >= '0' && text[d + 1] <= '9')
                failAt(start,
                       substitute(
                           translate("Json", "malformed number %1: leading zeros are not allowed"),
                           {text}));
            if (text[d] == '.' || text.find(".e") != std::string::npos ||
                text.find(".E") != std::string::npos || text.back() == '.')
                failAt(start,
                       substitute(
                           translate("Json", "malformed number %1: digits are required around '.'"),
                           {text}));
        } else {
            std::erase(text, '_');
        }
        double value = 0;
        const char* b = text.data();
        const char* e = text.data() + text.size();
        // from_chars does not accept a leading '+', and "5." / ".5" need no special casing.
        auto [ptr, ec] = std::from_chars(b, e, value);
        if (ec == std::errc::result_out_of_range) {
            failAt(start, substitute(translate("Json",
                                               "number %1 is out of range (values must be finite)"),
                                     {text}));
        }
        if (ec != std::errc() || ptr != e)
            failAt(start, substitute(translate("Json", "malformed number %1"), {text}));
        if (!std::isfinite(value))
            failAt(start, substitute(translate("Json",
                                               "number %1 is out of range (values must be finite)"),
                                     {text}));
        return Value(value);
    }

    Value parseString() {
        const char quote = peek();
        const std::size_t start = pos_;
        ++pos_;
        std::string out;
        while (true) {
            if (atEnd())
                failAt(start,
                       substitute(translate("Json", "unterminated string (missing closing %1)"),
                                  {std::string(1, quote)}));
            const char c = s_[pos_];
            if (c == quote) {
                ++pos_;
                break;
            }
            if (c == '\n')
                failAt(start,
                       translate("Json", "unterminated string (line break inside a string)"));
            if (static_cast<unsigned char>(c) < 0x20)
                fail(translate("Json", "control character in a string"));
            if (c != '\\') {
                out += c;
                ++pos_;
                continue;
            }
            ++pos_;
            if (atEnd())
                failAt(start, translate("Json", "unterminated string"));
            const char esc = s_[pos_++];
            switch (esc) {
            case '"':
                out += '"';
                break;
            case '\'':
                if (syntax_ == Syntax::Json)
                    fail(translate("Json", "invalid escape \\' in a JSON string"));
                out += '\'';
                break;
            case '\\':
                out += '\\';
                break;
            case '/':
                out += '/';
                break;
            case 'b':
                out += '\b';
                break;
            case 'f':
                out += '\f';
                break;
            case 'n':
                out += '\n';
                break;
            case 'r':
                out += '\r';
                break;
            case 't':
                out += '\t';
                break;
            case 'u': {
                unsigned cp = readHex4();
                if (cp >= 0xD800 && cp <= 0xDBFF) {
                    if (peek() != '\\' || peekAt(1) != 'u')
                        fail(translate("Json", "unpaired surrogate in \\u escape"));
                    pos_ += 2;
                    const unsigned lo = readHex4();
                    if (lo < 0xDC00 || lo > 0xDFFF)
                        fail(translate("Json", "invalid surrogate pair in \\u escape"));
                    cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
                } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
                    fail(translate("Json", "unpaired surrogate in \\u escape"));
                }
                if (cp == 0)
                    fail(translate("Json", "\\u0000 is not allowed in a string"));
                appendUtf8(out, cp);
                break;
            }
            default:
                fail(substitute(translate("Json", "invalid escape \\%1 in a string"),
                                {std::string(1, esc)}));
            }
        }
        return Value(std::move(out));
    }

    unsigned readHex4() {
        unsigned v = 0;
        for (int k = 0; k < 4; ++k) {
            const char c = peek();
            unsigned d = 0;
            if (c >= '0' && c <= '9')
                d = static_cast<unsigned>(c - '0');
            else if (c >= 'a' && c <= 'f')
                d = static_cast<unsigned>(c - 'a' + 10);
            else if (c >= 'A' && c <= 'F')
                d = static_cast<unsigned>(c - 'A' + 10);
            else
                fail(translate("Json", "invalid \\u escape: four hex digits expected"));
            v = v * 16 + d;
            ++pos_;
        }
        return v;
    }

    void checkDepth(int depth) const {
        if (depth > limits_.max_depth)
            fail(substitute(translate("Json", "nesting is deeper than %1 levels"),
                            {std::to_string(limits_.max_depth)}));
    }

    Value parseArray(int depth) {
        checkDepth(depth);
        const char open = peek();
        const char close = open == '(' ? ')' : ']';
        const std::size_t start = pos_;
        ++pos_;
        Array arr;
        skipSpace();
        if (peek() == close) {
            ++pos_;
            return Value(std::move(arr));
        }
        while (true) {
            skipSpace();
            if (atEnd())
                failAt(start,
                       substitute(translate("Json", "unexpected end of file: the list opened "
                                                    "here is not closed with '%1'"),
                                  {std::string(1, close)}));
            if (arr.size() >= limits_.max_array)
                fail(substitute(translate("Json", "a list has more than %1 entries"),
                                {std::to_string(limits_.max_array)}));
            arr.push_back(parseValue(depth));
            skipSpace();
            if (peek() == ',') {
                ++pos_;
                skipSpace();
                if (peek() == close) {
                    if (syntax_ == Syntax::Json)
                        fail(substitute(translate("Json", "trailing comma before '%1'"),
                                        {std::string(1, close)}));
                    ++pos_;
                    break;
                }
                continue;
            }
            if (peek() == close) {
                ++pos_;
                break;
            }
            if (atEnd())
                failAt(start,
                       substitute(translate("Json", "unexpected end of file: the list opened "
                                                    "here is not closed with '%1'"),
                                  {std::string(1, close)}));
            fail(substitute(translate("Json", "expected ',' or '%1' in a list, found %2"),
                            {std::string(1, close), describeHere()}));
        }
        return Value(std::move(arr));
    }

    Value parseObject(int depth) {
        checkDepth(depth);
        const std::size_t start = pos_;
        ++pos_;
        Value obj{Object{}};
        skipSpace();
        if (peek() == '}') {
            ++pos_;
            return obj;
        }
        while (true) {
            skipSpace();
            if (atEnd())
                failAt(start, translate("Json", "unexpected end of file: the object opened here is "
                                                "not closed with '}'"));
            const char q = peek();
            if (!(q == '"' || (syntax_ == Syntax::PythonLiteral && q == '\''))) {
                if (syntax_ == Syntax::Json && q == '\'')
                    fail(translate("Json", "keys must be in double quotes in JSON (use Import "
                                           "paper listing for Python-style text)"));
                fail(substitute(translate("Json", "expected a quoted key, found %1"),
                                {describeHere()}));
            }
            const std::size_t keyPos = pos_;
            Value key = parseString();
            skipSpace();
            if (peek() != ':')
                fail(substitute(translate("Json", "expected ':' after the key \"%1\", found %2"),
                                {key.toString(), describeHere()}));
            ++pos_;
            skipSpace();
            if (obj.find(key.toString()))
                failAt(keyPos,
                       substitute(translate("Json", "duplicate key \"%1\""), {key.toString()}));
            countValue();
            Value v = parseValue(depth);
            obj.toObject().emplace_back(key.toString(), std::move(v));
            skipSpace();
            if (peek() == ',') {
                ++pos_;
                skipSpace();
                if (peek() == '}') {
                    if (syntax_ == Syntax::Json)
                        fail(translate("Json", "trailing comma before '}'"));
                    ++pos_;
                    break;
                }
                continue;
            }
            if (peek() == '}') {
                ++pos_;
                break;
            }
            if (atEnd())
                failAt(start, translate("Json", "unexpected end of file: the object opened here is "
                                                "not closed with '}'"));
            fail(substitute(
                translate("Json", "expected ',' or '}' after the value of \"%1\", found %2"),
                {key.toString(), describeHere()}));
        }
        return obj;
    }

    std::string_view s_;
    Syntax syntax_;
    ParseLimits limits_;
    std::size_t pos_ = 0;
    std::size_t values_ = 0;
    mutable std::vector<std::size_t> lineStarts_; //!< offsets of line starts, built on first use
};

} // namespace

ParseResult parse(std::string_view text, Syntax syntax, ParseLimits limits) {
    ParseResult r;
    try {
        Parser p(text, syntax, limits);
        r.value = p.parseDocument();
    } catch (const Failure& f) {
        r.value = Value();
        r.error = f.error;
    }
    return r;
}

ParseResult parseListing(std::string_view text, std::string* prefixName) {
    ParseResult r;
    try {
        Parser p(text, Syntax::PythonLiteral, ParseLimits{});
        r.value = p.parseListingDocument(prefixName);
    } catch (const Failure& f) {
        r.value = Value();
        r.error = f.error;
    }
    return r;
}

} // namespace lpg::json
