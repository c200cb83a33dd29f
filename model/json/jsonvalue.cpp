#include "jsonvalue.h"

#include "core/numberformat.h"
#include "core/text.h"

#include <algorithm>

namespace lpg::json {

const Value* Value::find(std::string_view key) const {
    if (!isObject())
        return nullptr;
    for (const auto& [k, v] : toObject())
        if (k == key)
            return &v;
    return nullptr;
}

Value* Value::find(std::string_view key) {
    return const_cast<Value*>(static_cast<const Value*>(this)->find(key));
}

void Value::set(std::string_view key, Value v) {
    if (Value* existing = find(key)) {
        *existing = std::move(v);
        return;
    }
    toObject().emplace_back(std::string(key), std::move(v));
}

void Value::remove(std::string_view key) {
    if (!isObject())
        return;
    auto& obj = toObject();
    obj.erase(
        std::remove_if(obj.begin(), obj.end(), [&](const Member& m) { return m.first == key; }),
        obj.end());
}

bool operator==(const Value& a, const Value& b) {
    if (a.type() != b.type())
        return false;
    switch (a.type()) {
    case Type::Null:
        return true;
    case Type::Bool:
        return a.toBool() == b.toBool();
    case Type::Number:
        return a.toNumber() == b.toNumber();
    case Type::String:
        return a.toString() == b.toString();
    case Type::Array:
        return a.toArray() == b.toArray();
    case Type::Object: {
        const auto& ao = a.toObject();
        const auto& bo = b.toObject();
        if (ao.size() != bo.size())
            return false;
        for (const auto& [k, v] : ao) {
            const Value* other = b.find(k);
            if (!other || !(*other == v))
                return false;
        }
        return true;
    }
    }
    return false;
}

std::string typeName(Type t) {
    switch (t) {
    case Type::Null:
        return "null";
    case Type::Bool:
        return translate("Json", "a boolean");
    case Type::Number:
        return translate("Json", "a number");
    case Type::String:
        return translate("Json", "a string");
    case Type::Array:
        return translate("Json", "a list");
    case Type::Object:
        return translate("Json", "an object");
    }
    return "?";
}

void deepMerge(Value& base, const Value& overlay) {
    if (!base.isObject() || !overlay.isObject()) {
        base = overlay;
        return;
    }
    for (const auto& [key, value] : overlay.toObject()) {
        if (Value* target = base.find(key); target && target->isObject() && value.isObject())
            deepMerge(*target, value);
        else
            base.set(key, value);
    }
}

Value diff(const Value& value, const Value& base) {
    Value out{Object{}};
    if (!value.isObject() || !base.isObject())
        return value == base ? out : value;
    for (const auto& [key, v] : value.toObject()) {
        const Value* b = base.find(key);
        if (!b) {
            out.set(key, v);
        } else if (v.isObject() && b->isObject()) {
            Value d = diff(v, *b);
            if (!d.toObject().empty())
                out.set(key, std::move(d));
        } else if (!(v == *b)) {
            out.set(key, v);
        }
    }
    return out;
}

std::string describe(const Value& v) {
    switch (v.type()) {
    case Type::Number:
        return formatNumber(v.toNumber());
    case Type::String:
        return "\"" + v.toString() + "\"";
    default:
        return typeName(v.type());
    }
}

} // namespace lpg::json
