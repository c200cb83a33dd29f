#pragma once

// The motion profile of one task (model.md §2; paper Exp. 1, Eq. 2, Eq. 3).
//
// A trapezoidal velocity profile: constant acceleration for Ta, constant velocity, constant
// deceleration for Ta. Units are those of the degree of freedom (deg or m); time in s.

#include <optional>
#include <vector>

namespace lpg {

//! What the plan asks of one motion.
struct MotionRequest {
    double duration_s = 0;      //!< set duration D [s], > 0
    double distance = 0;        //!< signed S = value_fin − value_ini [deg or m]
    double velocity_max = 0;    //!< set peak speed v [deg/s or m/s], > 0
    std::optional<double> ramp; //!< set ramp fraction r of D for each ramp, 0 < r ≤ 0.5
    double default_ramp = 0.25; //!< plan default_ramp, used when the set values are unreachable
    double a_max = 0;           //!< acceleration limit [deg/s² or m/s²], 0 = none
};

//! Which rule of §2 shaped the profile.
enum class MotionRule {
    Hold,             //!< S = 0: the joint holds for D
    AsSet,            //!< r given and v·D·(1−r) = |S|
    DerivedRamp,      //!< r not given: r = 1 − |S|/(v·D) in (0, 0.5]
    Extended,         //!< r given, v·D·(1−r) < |S|: D' = |S|/(v·(1−r))   (paper Eq. 2)
    SlowedDown,       //!< r given, v·D·(1−r) > |S|: v' = |S|/(D·(1−r))   (paper Eq. 3)
    Triangle,         //!< r not given and r > 0.5: r = 0.5, v' = 2|S|/D
    Unreachable,      //!< r not given and r ≤ 0: r = default_ramp, D' = |S|/(v·(1−r))
    DistanceFromSpeed //!< drive without end values: S = v·D·(1−r)
};

//! A change LPG made to a set value, with the set and the effective value.
struct MotionAdjustment {
    enum class Field { Duration, Velocity, Ramp };
    Field field;          //!< which value changed
    double set = 0;       //!< value in the plan (ramp: NaN when the plan gave none)
    double effective = 0; //!< value used
};

//! An evaluated trapezoid. Invariant: |S| = v·(D − Ta), a = v/Ta.
struct MotionProfile {
    double duration_s = 0; //!< effective duration D' [s]
    double ramp_s = 0;     //!< acceleration (= deceleration) time Ta [s]
    double velocity = 0;   //!< effective peak speed v' ≥ 0 [unit/s]
    double accel = 0;      //!< |acceleration| during the ramps a = v/Ta [unit/s²]
    double distance = 0;   //!< signed S [unit]

    //! Ta / D' (0 for a hold).
    double rampFraction() const { return duration_s > 0 ? ramp_s / duration_s : 0.0; }

    //! Position relative to value_ini, velocity and acceleration at local time τ ∈ [0, D'].
    //! τ outside the interval is clamped (the joint holds before and after).
    void evaluate(double tau, double& pos, double& vel, double& acc) const;
    double position(double tau) const;
};

struct MotionResult {
    MotionProfile profile;
    MotionRule rule = MotionRule::AsSet;
    bool accel_limited = false; //!< the a_max rule lengthened the ramps
    double ramp_used = 0;       //!< ramp fraction after the §2 rules, before a_max
    double accel_unlimited = 0; //!< ramp acceleration before the a_max rule [unit/s²]
    std::vector<MotionAdjustment> adjustments; //!< every set value that was changed
};

//! Applies every feasibility rule of §2 (Eq. 2, Eq. 3, derived ramp, triangle, unreachable,
//! a_max). The request must be valid (D > 0, v > 0, r in (0, 0.5] when given).
MotionResult planMotion(const MotionRequest& request);

//! The duration a move of `distance` takes at peak speed `velocity` with ramp fraction `ramp`
//! of the duration for each ramp: D = |S|/(v·(1−r)) (paper Eq. 2) [s]. Velocity > 0, ramp < 1.
double motionDuration(double distance, double velocity, double ramp);

//! A drive task without value_ini/value_fin: distance v·D·(1−r), no adjustment.
MotionResult planDistanceFromSpeed(double duration_s, double velocity, double ramp);

} // namespace lpg
