#pragma once

#include <string>

namespace lpg {

//! Appends the shortest decimal text that reads back as exactly `value` ("0.7", "3", "-1e-07").
//! Negative zero is written as "0". `value` must be finite.
void appendShortest(std::string& out, double value);

//! Shortest round-trip text of a finite number; "nan"/"inf" are spelled out for messages.
std::string formatNumber(double value);

//! A number for messages, rounded to `significant` digits and without trailing zeros
//! ("4.1667", "15.1515", "0.5").
std::string formatRounded(double value, int significant = 6);

} // namespace lpg
