#include "jsonwriter.h"

#include "core/numberformat.h"

namespace lpg::json {

namespace {

void writeString(std::string& out, const std::string& s) {
    out += '"';
    for (const char c : s) {
        switch (c) {
        case '"':
            out += "\\\"";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\r':
            out += "\\r";
            break;
        case '\t':
            out += "\\t";
            break;
        case '\b':
            out += "\\b";
            break;
        case '\f':
            out += "\\f";
            break;
        default:
            if (static_cast<unsigned char>(c) < 0x20) {
                static const char hex[] = "0123456789abcdef";
                out += "\\u00";
                out += hex[(c >> 4) & 0xF];
                out += hex[c & 0xF];
            } else {
                out += c;
            }
        }
    }
    out += '"';
}

void writeCompactTo(std::string& out, const Value& v) {
    switch (v.type()) {
    case Type::Null:
        out += "null";
        break;
    case Type::Bool:
        out += v.toBool() ? "true" : "false";
        break;
    case Type::Number:
        appendShortest(out, v.toNumber());
        break;
    case Type::String:
        writeString(out, v.toString());
        break;
    case Type::Array: {
        out += '[';
        bool first = true;
        for (const Value& e : v.toArray()) {
            if (!first)
                out += ", ";
            first = false;
            writeCompactTo(out, e);
        }
        out += ']';
        break;
    }
    case Type::Object: {
        out += '{';
        bool first = true;
        for (const auto& [k, e] : v.toObject()) {
            if (!first)
                out += ", ";
            first = false;
            writeString(out, k);
            out += ": ";
            writeCompactTo(out, e);
        }
        out += '}';
        break;
    }
    }
}

void writePretty(std::string& out, const Value& v, int level, const WriteOptions& o) {
    const bool container = v.isArray() || v.isObject();
    if (!container) {
        writeCompactTo(out, v);
        return;
    }
    std::string compact;
    writeCompactTo(compact, v);
    const bool empty = v.isArray() ? v.toArray().empty() : v.toObject().empty();
    if (empty ||
        (level > 0 && static_cast<int>(compact.size()) + level * o.indent <= o.inline_width)) {
        out += compact;
        return;
    }
    const std::string pad(static_cast<std::size_t>((level + 1) * o.indent), ' ');
    const std::string closePad(static_cast<std::size_t>(level * o.indent), ' ');
    if (v.isArray()) {
        out += "[\n";
        const auto& arr = v.toArray();
        for (std::size_t i = 0; i < arr.size(); ++i) {
            out += pad;
            writePretty(out, arr[i], level + 1, o);
            if (i + 1 < arr.size())
                out += ',';
            out += '\n';
        }
        out += closePad;
        out += ']';
    } else {
        out += "{\n";
        const auto& obj = v.toObject();
        for (std::size_t i = 0; i < obj.size(); ++i) {
            out += pad;
            writeString(out, obj[i].first);
            out += ": ";
            writePretty(out, obj[i].second, level + 1, o);
            if (i + 1 < obj.size())
                out += ',';
            out += '\n';
        }
        out += closePad;
        out += '}';
    }
}

} // namespace

std::string write(const Value& value, WriteOptions options) {
    std::string out;
    writePretty(out, value, 0, options);
    out += '\n';
    return out;
}

std::string writeCompact(const Value& value) {
    std::string out;
    writeCompactTo(out, value);
    return out;
}

} // namespace lpg::json
