#pragma once

// A small JSON document model for plan and machine files.
//
// Why not QJsonDocument: plan files must keep the order of their keys (a saved plan reads like
// the paper's listings and round-trips byte for byte), duplicate keys must be reported instead
// of silently collapsed, every value needs its line and column for error messages, and the
// computation core stays free of Qt.

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace lpg::json {

//! Position of a value in its source text (1-based; 0 = not from a file).
struct Location {
    int line = 0;   //!< line number [-]
    int column = 0; //!< column, counted in bytes [-]
};

class Value;
using Array = std::vector<Value>;
using Member = std::pair<std::string, Value>;
using Object = std::vector<Member>; //!< members in source order

enum class Type { Null, Bool, Number, String, Array, Object };

//! A JSON value. Numbers are doubles; objects keep their members in order.
class Value {
public:
    Value() = default;
    Value(std::nullptr_t) {}
    Value(bool b)
        : data_(b) {}
    Value(double d)
        : data_(d) {}
    Value(int i)
        : data_(static_cast<double>(i)) {}
    Value(std::string s)
        : data_(std::move(s)) {}
    Value(const char* s)
        : data_(std::string(s)) {}
    Value(Array a)
        : data_(std::move(a)) {}
    Value(Object o)
        : data_(std::move(o)) {}

    Type type() const { return static_cast<Type>(data_.index()); }
    bool isNull() const { return type() == Type::Null; }
    bool isBool() const { return type() == Type::Bool; }
    bool isNumber() const { return type() == Type::Number; }
    bool isString() const { return type() == Type::String; }
    bool isArray() const { return type() == Type::Array; }
    bool isObject() const { return type() == Type::Object; }

    bool toBool() const { return std::get<bool>(data_); }
    double toNumber() const { return std::get<double>(data_); }
    const std::string& toString() const { return std::get<std::string>(data_); }
    const Array& toArray() const { return std::get<Array>(data_); }
    Array& toArray() { return std::get<Array>(data_); }
    const Object& toObject() const { return std::get<Object>(data_); }
    Object& toObject() { return std::get<Object>(data_); }

    //! Member of an object by key, or nullptr (also for non-objects).
    const Value* find(std::string_view key) const;
    Value* find(std::string_view key);
    //! Sets (or appends) an object member; the value must be an object.
    void set(std::string_view key, Value v);
    //! Removes an object member if present.
    void remove(std::string_view key);

    Location location() const { return loc_; }
    void setLocation(Location loc) { loc_ = loc; }

    //! Structural equality (numbers compared exactly, member order ignored).
    friend bool operator==(const Value& a, const Value& b);

private:
    std::variant<std::monostate, bool, double, std::string, Array, Object> data_;
    Location loc_;
};

//! Name of a type as used in messages ("a number", "an object", ...), translated.
std::string typeName(Type t);

//! A value as error messages quote it: a number in its shortest form, a string in quotes,
//! otherwise its type name ("object", "array").
std::string describe(const Value& v);

//! Recursively merges `overlay` into `base`: objects merge member by member, every other value
//! (arrays included) replaces the base value whole.
void deepMerge(Value& base, const Value& overlay);

//! The members of `value` that differ from `base` (objects recursively, everything else whole);
//! an empty object when they are equal. Inverse of deepMerge for objects with the same keys.
Value diff(const Value& value, const Value& base);

} // namespace lpg::json
