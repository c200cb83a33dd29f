#pragma once

// Building the parameter table of a machine from fragments: a part declares its parameters once
// (keys, units, ranges, help) and every machine that has the part gets them with its own key
// prefix and label. Generated texts need a home for the life of the program: intern().

#include "machines/machinebase.h"

#include <string>
#include <string_view>
#include <vector>

namespace lpg::parts {

//! A string with static lifetime (for generated keys, labels and help texts of ParamSpecs).
std::string_view intern(std::string text);
//! "Boom" → "boom": a label as it reads inside a sentence.
std::string lowerFirst(std::string_view label);

//! Appends a fragment to a machine's parameter table.
template <class P>
void append(std::vector<ParamBinding<P>>& table, std::vector<ParamBinding<P>> fragment) {
    for (auto& b : fragment)
        table.push_back(std::move(b));
}

} // namespace lpg::parts

//! Binds member `field` of the part at member pointer `M` of P (inside a fragment template).
#define LPG_PART_NUMBER(P, M, field, ...)                                                          \
    ::lpg::ParamBinding<P> {                                                                       \
        __VA_ARGS__, [](P& p) -> double& { return (p.*M).field; }                                  \
    }
