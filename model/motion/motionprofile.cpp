#include "motionprofile.h"

#include <cmath>
#include <limits>

namespace lpg {

namespace {

constexpr double kRelTol = 1e-12;

//! Builds the trapezoid from D and Ta; v follows from the invariant |S| = v·(D − Ta) so that
//! position and velocity are continuous at the phase boundaries up to rounding.
MotionProfile makeProfile(double S, double D, double Ta) {
    MotionProfile p;
    p.distance = S;
    p.duration_s = D;
    p.ramp_s = Ta;
    const double cruise = D - Ta;
    p.velocity = cruise > 0 ? std::fabs(S) / cruise : 0.0;
    p.accel = Ta > 0 ? p.velocity / Ta : 0.0;
    return p;
}

} // namespace

void MotionProfile::evaluate(double tau, double& pos, double& vel, double& acc) const {
    const double sigma = distance < 0 ? -1.0 : 1.0;
    if (tau <= 0 || duration_s <= 0) {
        pos = 0;
        vel = 0;
        acc = (duration_s > 0 && ramp_s > 0) ? sigma * accel : 0.0;
        return;
    }
    if (tau >= duration_s) {
        pos = distance;
        vel = 0;
        acc = ramp_s > 0 ? -sigma * accel : 0.0;
        return;
    }
    if (tau < ramp_s) {
        pos = sigma * accel * tau * tau * 0.5;
        vel = sigma * accel * tau;
        acc = sigma * accel;
    } else if (tau < duration_s - ramp_s) {
        pos = sigma * velocity * (tau - ramp_s * 0.5);
        vel = sigma * velocity;
        acc = 0;
    } else {
        const double rest = duration_s - tau;
        pos = sigma * (std::fabs(distance) - accel * rest * rest * 0.5);
        vel = sigma * accel * rest;
        acc = -sigma * accel;
    }
}

double MotionProfile::position(double tau) const {
    double p = 0;
    double v = 0;
    double a = 0;
    evaluate(tau, p, v, a);
    return p;
}

double motionDuration(double distance, double velocity, double ramp) {
    return std::fabs(distance) / (velocity * (1 - ramp));
}

MotionResult planMotion(const MotionRequest& req) {
    MotionResult res;
    const double D = req.duration_s;
    const double v = req.velocity_max;
    const double S = req.distance;
    const double absS = std::fabs(S);
    const double nan = std::numeric_limits<double>::quiet_NaN();

    if (absS <= 1e-12 * std::max(1.0, v * D)) {
        res.rule = MotionRule::Hold;
        res.profile = makeProfile(0.0, D, 0.0);
        res.profile.velocity = 0;
        res.ramp_used = 0;
        return res;
    }

    double Deff = D;
    double r = 0;
    if (req.ramp) {
        r = *req.ramp;
        const double cover = v * D * (1 - r);
        if (std::fabs(cover - absS) <= kRelTol * absS) {
            res.rule = MotionRule::AsSet;
        } else if (cover < absS) {
            res.rule = MotionRule::Extended;
            Deff = motionDuration(S, v, r);
            res.adjustments.push_back({MotionAdjustment::Field::Duration, D, Deff});
        } else {
            res.rule = MotionRule::SlowedDown;
            res.adjustments.push_back({MotionAdjustment::Field::Velocity, v, absS / (D * (1 - r))});
        }
    } else {
        r = 1 - absS / (v * D);
        if (r > 0.5 + kRelTol) {
            res.rule = MotionRule::Triangle;
            r = 0.5;
            res.adjustments.push_back({MotionAdjustment::Field::Ramp, nan, 0.5});
            res.adjustments.push_back({MotionAdjustment::Field::Velocity, v, 2 * absS / D});
        } else if (r > kRelTol) {
            res.rule = MotionRule::DerivedRamp;
            r = std::min(r, 0.5);
        } else {
            res.rule = MotionRule::Unreachable;
            r = req.default_ramp;
            Deff = motionDuration(S, v, r);
            res.adjustments.push_back({MotionAdjustment::Field::Ramp, nan, r});
            res.adjustments.push_back({MotionAdjustment::Field::Duration, D, Deff});
        }
    }
    res.ramp_used = r;
    res.profile = makeProfile(S, Deff, r * Deff);
    res.accel_unlimited = res.profile.accel;

    // Acceleration limit: keep v, lengthen the ramps (or fall back to a triangle).
    if (req.a_max > 0 && res.profile.accel > req.a_max * (1 + kRelTol)) {
        const double vEff = res.profile.velocity;
        res.accel_limited = true;
        double Dnew = 0;
        double Ta = 0;
        if (absS < vEff * vEff / req.a_max) {
            Dnew = 2 * std::sqrt(absS / req.a_max);
            Ta = Dnew / 2;
        } else {
            Ta = vEff / req.a_max;
            Dnew = absS / vEff + Ta;
        }
        res.profile = makeProfile(S, Dnew, Ta);
        // Report against the plan's own values, replacing earlier entries for the same field.
        auto setOf = [&](MotionAdjustment::Field f, double fallback) {
            for (auto it = res.adjustments.begin(); it != res.adjustments.end(); ++it)
                if (it->field == f) {
                    const double s = it->set;
                    res.adjustments.erase(it);
                    return s;
                }
            return fallback;
        };
        const double setD = setOf(MotionAdjustment::Field::Duration, D);
        res.adjustments.push_back({MotionAdjustment::Field::Duration, setD, Dnew});
        const double setR = setOf(MotionAdjustment::Field::Ramp, req.ramp ? *req.ramp : nan);
        res.adjustments.push_back(
            {MotionAdjustment::Field::Ramp, setR, res.profile.rampFraction()});
        if (std::fabs(res.profile.velocity - vEff) > kRelTol * vEff) {
            const double setV = setOf(MotionAdjustment::Field::Velocity, v);
            res.adjustments.push_back(
                {MotionAdjustment::Field::Velocity, setV, res.profile.velocity});
        }
    }
    return res;
}

MotionResult planDistanceFromSpeed(double duration_s, double velocity, double ramp) {
    MotionResult res;
    res.rule = MotionRule::DistanceFromSpeed;
    res.ramp_used = ramp;
    res.profile = makeProfile(velocity * duration_s * (1 - ramp), duration_s, ramp * duration_s);
    return res;
}

} // namespace lpg
