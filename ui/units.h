#pragma once

// How LPG shows numbers: always with their unit, in the user's locale, never more digits than
// a reader can use. Degrees are written "45°" and "15°/s"; other units after a space ("12 m").

#include "machines/machine.h"

#include <QString>

#include <string_view>

namespace lpg::ui {

//! UTF-8 text of the core as a QString.
QString toQString(std::string_view text);

//! A number in the user's locale, rounded to `significant` digits, without trailing zeros.
QString formatNumber(double value, int significant = 6);

//! Display spelling of a unit of the core: "deg" → "°", "deg/s" → "°/s", "m2" stays as given.
QString unitText(std::string_view unit);

//! The suffix that follows a number of this unit: "°", "°/s" (no space) or " m", " kg".
QString unitSuffix(const QString& unit);

//! "45°", "12 m", "3 s"; just the number for an empty unit.
QString formatQuantity(double value, const QString& unit, int significant = 6);

//! The translated display name of a task kind ("Boom lift" → "Ausleger heben") and its
//! one-sentence description (the core defines them as data; translations/model_strings.cpp
//! lists them for lupdate).
QString taskKindLabel(const TaskKind& kind);
//! A display text the core defines as data (context "Channel", "MachineParameter",
//! "MachineParameterGroup"), translated for the machine it belongs to: where machines name a
//! thing differently (the German word for "Bucket" depends on the machine type) the .ts has
//! an entry disambiguated by the machine type id, else the common entry applies.
QString machineText(const char* context, std::string_view text, const Machine* machine);
QString taskKindHelp(const TaskKind& kind);

//! Unit of a DOF value (derivative 0), rate (1) or acceleration (2), in display spelling.
QString dofUnitText(DofKind kind, int derivative = 0);

} // namespace lpg::ui
