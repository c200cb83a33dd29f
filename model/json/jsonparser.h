#pragma once

#include "jsonvalue.h"

#include <optional>
#include <string>
#include <string_view>

namespace lpg::json {

//! Which literal syntax a text uses.
enum class Syntax {
    Json,         //!< strict RFC 8259 JSON
    PythonLiteral //!< Python literals as printed in the paper: '...' strings, True/False/None,
                  //!< trailing commas, # comments, tuples read as lists
};

struct ParseError {
    Location location;   //!< where the problem is
    std::string message; //!< what is wrong, without the location prefix
    //! "line 3, column 7: <message>"
    std::string toString() const;
};

struct ParseResult {
    Value value;                     //!< the document (null on error)
    std::optional<ParseError> error; //!< set when the text could not be read
    explicit operator bool() const { return !error; }
};

//! Limits that keep a hostile or broken file from exhausting the machine.
struct ParseLimits {
    int max_depth = 64;                                   //!< deepest nesting of lists/objects [-]
    std::size_t max_values = 20'000'000;                  //!< total number of values [-]
    std::size_t max_array = static_cast<std::size_t>(-1); //!< entries of one list [-]
};

//! Parses one complete document; trailing text other than whitespace is an error.
ParseResult parse(std::string_view text, Syntax syntax = Syntax::Json, ParseLimits limits = {});

//! Parses a paper listing: an optional `name =` or `'name':` prefix followed by one literal
//! (`task_list = [ {...}, ... ]`). `prefixName` receives the prefix's name (empty if none).
ParseResult parseListing(std::string_view text, std::string* prefixName = nullptr);

} // namespace lpg::json
