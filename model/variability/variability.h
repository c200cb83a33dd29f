#pragma once

// Operator variability (variability.md §1–§2): the plan's "variability" key, the operator
// presets, the seeded generator and the derivation of variant v as an expanded plan of its own.
// Exact, so that any implementation of the spec reproduces every variant.

#include "core/messages.h"
#include "plan/plan.h"
#include "json/jsonvalue.h"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lpg {
struct Schedule;
}

namespace lpg::var {

//! The resolved variability settings (§1): a preset with the plan's overrides applied.
struct Settings {
    std::string op = "average";      //!< operator preset the values started from
    std::uint64_t seed = 1;          //!< generator seed, 0 … 2^53
    double speed_median = 0.90;      //!< median speed factor, (0, 3] [-]
    double speed_sigma = 0.10;       //!< log-normal sigma of the speed factor, [0, 1] [-]
    double operator_sigma = 0;       //!< between-operator sigma (one factor per variant) [-]
    double pause_mean_s = 0.5;       //!< mean of the exponential pause before appended tasks [s]
    double payload_cv = 0.10;        //!< coefficient of variation of the payload [-]
    double position_sigma_deg = 1.0; //!< target scatter of angle joints [deg]
    double position_sigma_m = 0.02;  //!< target scatter of length joints [m]
    std::uint64_t variants = 100;    //!< N of an ensemble, variant 0 included (LPG's key)

    bool operator==(const Settings&) const = default;
};

//! The preset names in the order the GUI and --help list them: novice, average, expert.
std::span<const std::string_view> presetNames();
//! The preset `name`'s values (seed 1, operator_sigma 0); nullopt for an unknown name.
std::optional<Settings> preset(std::string_view name);

//! The most a seed may be: 2^53 (every such integer is exact in a JSON number).
inline constexpr double kMaxSeed = 9007199254740992.0;

//! Checks a plan's "variability" value: structure, unknown keys, the ranges of §1. Errors name
//! the key ("variability.speed.sigma").
void checkVariability(const json::Value& value, Messages& messages);

//! Command-line overrides (§1 "Resolution").
struct Overrides {
    std::optional<std::string> op;         //!< --operator
    std::optional<std::uint64_t> seed;     //!< --seed
    std::optional<std::uint64_t> variants; //!< --variants
};

//! Resolves the settings (§1): the preset is `overrides.op`, else the plan's "operator", else
//! "average"; the plan's other keys override it member by member; `overrides.seed` overrides
//! "seed". `planValue` may be null (no key: the average preset). Errors into `messages`.
Settings resolve(const json::Value* planValue, const Overrides& overrides, Messages& messages);

//! The resolved settings as a "variability" object (every key written).
json::Value toJson(const Settings& s);

//! The settings as a plan writes them: "operator", "seed", "variants" and only the values that
//! differ from the preset's (what the GUI saves).
json::Value toPlanJson(const Settings& s);

//! The most variants a plan's "variants" may ask for.
inline constexpr double kMaxPlanVariants = 1e6;

//! SplitMix64 (§2): the stream of variant `variant` for `seed`.
class Generator {
public:
    Generator(std::uint64_t seed, std::uint64_t variant);
    //! The next uniform in [0, 1): (z >> 11)·2^-53.
    double uniform();
    //! Box–Muller on two uniforms: sqrt(−2 ln(1 − u1))·cos(2π u2).
    double normal();
    //! The SplitMix64 finaliser.
    static std::uint64_t mix(std::uint64_t z);

private:
    std::uint64_t state_;
};

//! What variant v's derivation did (for the record and the GUI).
struct DerivedVariant {
    Plan plan; //!< expanded: one task per instance (and per pause), cycle_repeats 1
    double operator_factor = 1; //!< f_op [-]
    int pauses = 0;             //!< pause waits inserted [-]
};

//! Variant `v` of `nominal` (§2): v = 0 is the nominal plan, expanded. `nominalSchedule` is the
//! nominal plan's schedule (its instance order and start times decide which instance is "next"
//! on a joint). The plan must have passed validation and scheduling.
DerivedVariant deriveVariant(const Plan& nominal, const Schedule& nominalSchedule,
                             const Settings& settings, std::uint64_t v);

} // namespace lpg::var
