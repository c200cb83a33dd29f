#pragma once

#include "jsonvalue.h"

#include <string>

namespace lpg::json {

struct WriteOptions {
    int indent = 2;         //!< spaces per nesting level [-]
    int inline_width = 160; //!< a list or object whose one-line form fits in this many columns
                            //!< (after its indentation) is written on one line [-]
};

//! Serialises a value as UTF-8 JSON with members in their stored order and numbers in their
//! shortest round-trip form. The result ends with a newline.
std::string write(const Value& value, WriteOptions options = {});

//! One-line form without any line breaks.
std::string writeCompact(const Value& value);

} // namespace lpg::json
