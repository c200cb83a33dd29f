// Tractor mechanics (machines.md §3): field work with the D497 draft and the tractive
// efficiency, road and headland drive (S5), the three-point hitch, the PTO with the implement of
// the last pto task, the adhesion and rated-power checks, the actuator ports and the drawing.

#include "machines/tractor.h"

#include "core/numberformat.h"
#include "core/text.h"
#include "machines/parts/channels.h"
#include "machines/parts/drawing.h"
#include "machines/parts/events.h"
#include "plan/plan.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lpg {

using parts::kG;
using parts::signum;

// --- mechanics ----------------------------------------------------------------------------

namespace {

enum Channel : std::size_t {
    HitchSpeed,
    HitchForce,
    HitchPressure,
    HitchPower,
    HitchDemand,
    HitchRecoverable,
    PtoTorque,
    PtoPower,
    PtoDemand,
    PtoRecoverable,
    DraftForce,
    DriveForce,
    DrawbarPower,
    AxlePower,
    DriveDemand,
    DriveRecoverable,
    ChannelCount
};

class TractorEvaluator final : public MachineEvaluator {
public:
    TractorEvaluator(const Tractor& machine, const Plan& plan)
        : p_(machine.params)
        , hitch_(p_.hitch) {
        settings_.reserve(plan.tasks.size());
        for (std::size_t i = 0; i < plan.tasks.size(); ++i)
            settings_.push_back(machine.resolveTask(plan.tasks[i], static_cast<int>(i), nullptr));
        implementDefault_ = std::none_of(plan.tasks.begin(), plan.tasks.end(),
                                         [](const Task& t) { return t.load_kg.has_value(); });
        omegaN_ = p_.pto.n_rated_rpm * std::numbers::pi / 30;
    }

    void evaluate(const SampleBlock& b) const override;

private:
    const Tractor::TaskSetting* setting(std::int32_t task) const {
        return task >= 0 && static_cast<std::size_t>(task) < settings_.size()
                   ? &settings_[static_cast<std::size_t>(task)]
                   : nullptr;
    }

    TractorParams p_;
    parts::CylinderAreas hitch_;
    std::vector<Tractor::TaskSetting> settings_;
    bool implementDefault_ = false; //!< the plan sets no load: the mounted implement is carried
    double omegaN_ = 0;             //!< rated PTO speed [rad/s]
};

void TractorEvaluator::evaluate(const SampleBlock& b) const {
    using D = Tractor::Dof;
    const std::size_t n = b.size;
    double* payload = b.payload;
    if (implementDefault_)
        std::fill(payload, payload + n, p_.implement.mass);
    const double* xd = b.qd[D::Travel];
    const double* xdd = b.qdd[D::Travel];
    const double* zd = b.qd[D::Hitch];
    const double* w = b.q[D::Pto];
    const double* wd = b.qd[D::Pto];
    const std::int32_t* xTask = b.dof_task.empty() ? nullptr : b.dof_task[D::Travel];
    const std::int32_t* ptoTask = b.dof_last_task.empty() ? nullptr : b.dof_last_task[D::Pto];
    double* const* out = b.out.data();
    const double pBack = p_.hydraulics.p_back();
    const double eta = p_.drive.eta_drive;
    for (std::size_t i = 0; i < n; ++i) {
        const double mImpl = payload[i];
        const double m = p_.operating_mass + mImpl;

        // Three-point hitch: generalised force m_impl·g, cylinder F = m_impl·g·i_h, v = ż/i_h.
        parts::writeCylinder<false, false>(
            out, HitchSpeed, i, parts::hitchSample(p_.hitch, hitch_, mImpl, zd[i], pBack));

        // PTO: the implement of the last pto task.
        {
            const Tractor::TaskSetting* s = setting(ptoTask ? ptoTask[i] : -1);
            const double T = s && s->kind == Tractor::TaskSetting::Pto && omegaN_ > 0
                                 ? parts::ptoTorque(s->P_ss_W, omegaN_, s->J, w[i], wd[i])
                                 : 0.0;
            parts::writePto(out, PtoTorque, i, T, w[i]);
        }

        // Travel: field work with D497 draft and TE, or road/headland drive (S5).
        {
            const Tractor::TaskSetting* s = setting(xTask ? xTask[i] : -1);
            const double v = xd[i];
            double draftF = 0, F = 0, Pdb = 0, Paxle = 0, demand = 0, recoverable = 0;
            if (s && s->kind == Tractor::TaskSetting::Draft) {
                draftF = signum(v) * s->draft(3.6 * std::fabs(v));
                F = draftF + p_.drive.delta * m * xdd[i] + m * kG * s->drive.sin_a;
                Pdb = F * v;
                if (Pdb >= 0) {
                    Paxle = Pdb / s->TE;
                    demand = Paxle / eta;
                } else {
                    Paxle = Pdb;
                    recoverable = -Pdb;
                }
            } else if (s && s->kind == Tractor::TaskSetting::Drive) {
                F = parts::driveForce(s->drive, p_.drive, m, v, xdd[i]);
                Pdb = F * v;
                Paxle = Pdb;
                demand = Pdb >= 0 ? Pdb / eta : 0.0;
                recoverable = Pdb < 0 ? -Pdb * eta : 0.0;
            }
            out[DraftForce][i] = draftF;
            out[DriveForce][i] = F;
            out[DrawbarPower][i] = Pdb;
            out[AxlePower][i] = Paxle;
            out[DriveDemand][i] = demand;
            out[DriveRecoverable][i] = recoverable;
        }
    }

    // Plan checks: adhesion limit and rated power.
    parts::checkAdhesion(b, out[DriveForce], p_.adhesion, p_.operating_mass);
    const double rated = p_.P_rated_kW * 1e3;
    auto engine = [&](std::size_t i) {
        return out[DriveDemand][i] + out[HitchDemand][i] + out[PtoDemand][i];
    };
    parts::recordFirst(
        b, Severity::Warning, "check.rated_power", "drive",
        [&](std::size_t i) { return engine(i) > rated * (1 + 1e-12); },
        [&](std::size_t i) { return engine(i); },
        [&](std::size_t i) {
            return substitute(
                translate("Check", "the tractor needs %1 kW (drive %2, PTO %3, hitch %4 kW) at "
                                   "%5 km/h, above its rated power of %6 kW"),
                {formatRounded(engine(i) * 1e-3, 4), formatRounded(out[DriveDemand][i] * 1e-3, 4),
                 formatRounded(out[PtoDemand][i] * 1e-3, 4),
                 formatRounded(out[HitchDemand][i] * 1e-3, 4),
                 formatRounded(3.6 * std::fabs(xd[i]), 3), formatRounded(p_.P_rated_kW, 4)});
        });
}

} // namespace

std::vector<ChannelSpec> Tractor::channels() const {
    std::vector<ChannelSpec> c;
    c.reserve(ChannelCount);
    parts::CylinderChannels hitch;
    hitch.torque = false;
    hitch.length = false;
    hitch.p_max_Pa = params.hydraulics.p_max();
    parts::appendCylinderChannels(c, "hitch", "Hitch", hitch);
    parts::appendPtoChannels(c);
    auto drive = [&](const char* name, const char* label, const char* unit, ChannelRole role) {
        c.push_back(parts::channel(name, label, unit, 1e-3, role, "drive"));
    };
    drive("draft_force_kN", "Implement draft", "kN", ChannelRole::Other);
    drive("drive_force_kN", "Traction force", "kN", ChannelRole::Force);
    drive("drawbar_power_kW", "Drawbar power", "kW", ChannelRole::Power);
    drive("drive_axle_power_kW", "Axle power", "kW", ChannelRole::Other);
    drive("drive_demand_kW", "Drive demand", "kW", ChannelRole::Demand);
    drive("drive_recoverable_kW", "Drive recoverable", "kW", ChannelRole::Recoverable);
    return c;
}

std::vector<ActuatorPort> Tractor::actuatorPorts() const {
    const auto d = dofs();
    return {parts::cylinderPort("hitch", "Hitch", d[Hitch].id, params.hitch,
                                params.hydraulics.p_back()),
            parts::ptoPort(d[Pto]), parts::drivePort(d[Travel], "drawbar_power_kW")};
}

std::unique_ptr<MachineEvaluator> Tractor::prepare(const Plan& plan) const {
    return std::make_unique<TractorEvaluator>(*this, plan);
}

// --- pose drawing -------------------------------------------------------------------------

PoseDrawing Tractor::poseDrawing(std::span<const double> q, double payload_kg) const {
    (void)payload_kg; // the mounted implement is drawn whatever its mass
    const double z = q.size() > Hitch ? q[Hitch] : defaultPose(Hitch);
    // Proportions of a 120 kW tractor (drawing only), scaled with the mass like lengths.
    const double s = std::cbrt(std::max(1.0, params.operating_mass) / 8500.0);
    const double rRear = 0.90 * s;  // rear wheel radius
    const double rFront = 0.62 * s; // front wheel radius
    const double wheelbase = 2.75 * s;
    const double hitchX = -1.15 * s; // lower-link ends behind the rear axle
    PoseDrawing d;
    d.has_top = false;
    const parts::Shapes add{d.side};
    // Origin on the ground below the rear axle; x forward, y up.
    add(ShapeKind::Ground, "", {{-5.0 * s, 0}, {wheelbase + 1.8 * s, 0}});
    // Body: rear housing and cab over the rear axle, bonnet to the front.
    add(ShapeKind::Body, "",
        {{-0.45 * s, 0.55 * s},
         {wheelbase + 0.95 * s, 0.70 * s},
         {wheelbase + 0.95 * s, 1.55 * s},
         {0.55 * s, 1.65 * s},
         {0.45 * s, 2.95 * s},
         {-0.55 * s, 2.95 * s},
         {-0.65 * s, 1.60 * s},
         {-0.45 * s, 1.20 * s}});
    add(ShapeKind::Wheel, "drive", {{0, rRear}}, rRear);
    add(ShapeKind::Wheel, "drive", {{wheelbase, rFront}}, rFront);
    // Three-point hitch: lower links to z, top link above, lift arm with the lift cylinder.
    const Point2 lowerPivot{-0.30 * s, 0.55 * s};
    const Point2 hitchPt{hitchX, z};
    const Point2 topPivot{-0.55 * s, 1.30 * s};
    const double mastH = 0.65 * s; // implement mast height above the lower hitch point
    const Point2 topPt{hitchX - 0.05 * s, z + mastH};
    add(ShapeKind::Link, "hitch", {lowerPivot, hitchPt}, 0.06 * s);
    add(ShapeKind::Link, "hitch", {topPivot, topPt}, 0.05 * s);
    // Lift arm: rotates with the lower link; the lift rod hangs from its tip to mid-link.
    const Point2 armPivot{-0.40 * s, 1.45 * s};
    const double linkAngle = std::atan2(hitchPt.y - lowerPivot.y, hitchPt.x - lowerPivot.x);
    const Point2 mid{(lowerPivot.x + hitchPt.x) / 2, (lowerPivot.y + hitchPt.y) / 2};
    const double armLen = 0.55 * s;
    const double armAngle = linkAngle + 0.35;
    const Point2 armTip{armPivot.x + armLen * std::cos(armAngle),
                        armPivot.y + armLen * std::sin(armAngle)};
    add(ShapeKind::Link, "hitch", {armPivot, armTip}, 0.05 * s);
    add(ShapeKind::Link, "hitch", {armTip, mid}, 0.03 * s);
    add(ShapeKind::Cylinder, "hitch",
        {{0.05 * s, 0.95 * s},
         {armPivot.x + 0.25 * s * std::cos(armAngle), armPivot.y + 0.25 * s * std::sin(armAngle)}},
        0.05 * s);
    // The implement: headstock at the hitch, frame backwards, working tools below.
    const DraftImplement* imp = findDraftImplement(params.implement.type);
    const double length = std::clamp(params.implement.width * 1.4, 1.2 * s, 6.0 * s);
    const double frameY = z + 0.35 * s;
    add(ShapeKind::Body, "hitch",
        {{hitchX - 0.1 * s, z - 0.05 * s},
         {hitchX + 0.05 * s, z - 0.05 * s},
         {topPt.x + 0.05 * s, topPt.y + 0.05 * s},
         {topPt.x - 0.1 * s, topPt.y + 0.05 * s}});
    add(ShapeKind::Link, "hitch", {{hitchX - 0.1 * s, frameY}, {hitchX - length, frameY - 0.2 * s}},
        0.08 * s);
    const int tools = std::clamp(static_cast<int>(std::lround(params.implement.tools)), 1, 12);
    const double toolDepth =
        imp && (imp->unit == DraftUnit::WidthDepth || imp->unit == DraftUnit::ToolDepth)
            ? params.implement.depth_cm * 0.01
            : 0.05 * s;
    for (int k = 0; k < tools; ++k) {
        const double fx = tools == 1 ? 0.5 : static_cast<double>(k) / (tools - 1);
        const double x = hitchX - 0.35 * s - fx * (length - 0.5 * s);
        const double y = frameY - 0.2 * s * (x - hitchX) / (-length);
        // Tools reach the working depth when the hitch is down (z at its working height).
        const double tip = z - 0.20 * s - toolDepth;
        add(ShapeKind::Link, "hitch", {{x, y}, {x - 0.25 * s, tip}}, 0.04 * s);
    }
    // PTO shaft from the rear housing to the implement's input (when it has one: drawn always).
    add(ShapeKind::Axis, "pto", {{-0.50 * s, 0.75 * s}, {hitchX - 0.3 * s, frameY + 0.05 * s}});
    add(ShapeKind::Pin, "", {lowerPivot});
    add(ShapeKind::Pin, "", {hitchPt}, 0, "z");
    add(ShapeKind::Pin, "", {topPt});
    d.tip = hitchPt;
    return d;
}

} // namespace lpg
