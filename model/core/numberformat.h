#pragma once

#include <string>

namespace lpg {

//! Appends the shortest decimal text that reads back as exactly `value` ("0.7", "3", "-1e-07").
//! Negative zero is written as "0". `value` must be finite.
void appendShortest(std::string& out, double value);

//! Shortest round-trip text of a finite number for messages; "nan"/"inf" are spelled out. Uses
//! the message decimal mark.
std::string formatNumber(double value);

//! A number for messages, rounded to `significant` digits and without trailing zeros
//! ("4.1667", "15.1515", "0.5"), with the message decimal mark ("4,1667" in a German UI).
std::string formatRounded(double value, int significant = 6);

//! formatRounded() with '.' always: for identifiers and other data, never for messages.
std::string formatRoundedPoint(double value, int significant = 6);

//! The decimal mark of numbers in messages ('.' unless a UI sets its language's mark; files
//! never contain message numbers except as message text). Thread-safe.
void setMessageDecimalMark(char mark);
char messageDecimalMark();

} // namespace lpg
