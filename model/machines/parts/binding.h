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

//! A keyword of a Choice parameter and the enum value it stands for.
template <class E>
struct Keyword {
    std::string_view name;
    E value;
};

//! Binds a Choice parameter to an enum field: `Field(p)` returns it, `Names()` its keywords
//! (an unknown keyword sets the first). The keywords become the spec's choices.
template <class P, auto Field, auto Names>
ParamBinding<P> choiceBinding(ParamSpec spec) {
    spec.type = ParamType::Choice;
    spec.choices.clear();
    for (const auto& k : Names())
        spec.choices.push_back(k.name);
    ParamBinding<P> b;
    b.spec = std::move(spec);
    b.getChoice = [](const P& p) -> std::string {
        for (const auto& k : Names())
            if (k.value == Field(const_cast<P&>(p)))
                return std::string(k.name);
        return std::string(Names()[0].name);
    };
    b.setChoice = [](P& p, std::string_view v) {
        Field(p) = Names()[0].value;
        for (const auto& k : Names())
            if (k.name == v)
                Field(p) = k.value;
    };
    return b;
}

} // namespace lpg::parts

//! Binds member `field` of the part at member pointer `M` of P (inside a fragment template).
#define LPG_PART_NUMBER(P, M, field, ...)                                                          \
    ::lpg::ParamBinding<P> {                                                                       \
        __VA_ARGS__, [](P& p) -> double& { return (p.*M).field; }                                  \
    }
