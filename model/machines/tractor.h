#pragma once

// Agricultural tractor (machines.md §3): travel with implement draft after ASABE D497 and
// tractive efficiency, road/headland drive (S5), three-point hitch, PTO. Parameters, tasks,
// model data and checks: tractor.cpp; mechanics and drawing: tractormechanics.cpp. Preset
// resources/machines/tractor_120kw.json.

#include "machines/machinebase.h"
#include "machines/parts/drive.h"
#include "machines/parts/hitch.h"
#include "machines/parts/hydraulics.h"
#include "machines/parts/pto.h"

#include <array>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace lpg {

enum class DriveType { TwoWD, MFWD, FourWD };
enum class SoilTexture { Fine, Medium, Coarse };
enum class TractionSurface { Firm, Tilled, Soft };

//! How a D497 draft coefficient is counted (Table 3.1 "unit").
enum class DraftUnit {
    WidthDepth, //!< N per m width per cm depth
    ToolDepth,  //!< N per tool per cm depth
    Width,      //!< N per m width
    Row         //!< N per row (or tool)
};

//! One row of machines.md Table 3.1 (ASABE D497 draft), model data.
struct DraftImplement {
    std::string_view key;   //!< task parameter value, e.g. "moldboard_plough"
    std::string_view label; //!< "Moldboard plough"
    double A = 0;           //!< [N per unit]
    double B = 0;           //!< [N per unit per km/h]
    double C = 0;           //!< [N per unit per (km/h)²]
    DraftUnit unit = DraftUnit::Width;
    std::array<double, 3> F{1, 1, 1}; //!< texture factor F_i, fine / medium / coarse
};

//! The D497 implements (Table 3.1); the grain drill's A depends on its width.
std::span<const DraftImplement> draftImplements();
const DraftImplement* findDraftImplement(std::string_view key);
//! Tractive efficiency TE (machines.md §3) for a drive type on a surface.
double tractiveEfficiency(DriveType drive, TractionSurface surface);

//! A PTO-driven implement: P_ss = a + b·w + c·Q (machines.md §3), model data.
struct PtoImplement {
    std::string_view key;   //!< "disk_mower", "large_round_baler" …
    std::string_view label; //!< "Disk mower"
    double a_kW = 0;        //!< [kW]
    double b_kW_m = 0;      //!< per working width [kW/m]
    double c_kWh_t = 0;     //!< per throughput [kWh/t]
};
std::span<const PtoImplement> ptoImplements();
const PtoImplement* findPtoImplement(std::string_view key);

struct MountedImplementParams {
    std::string type = "moldboard_plough"; //!< Table 3.1 key of the tractor's own implement
    double width = 0;                      //!< working width W [m] (scales ∝ m, S7)
    double tools = 0;                      //!< bottoms / tools / rows N [-]
    double depth_cm = 0;                   //!< working depth T [cm]
    double mass = 0;                       //!< [kg]
};

struct TractorParams {
    double operating_mass = 0; //!< ballasted tractor [kg]
    double P_rated_kW = 0;     //!< rated engine power [kW]
    DriveType drive_type = DriveType::MFWD;
    parts::DriveParams drive{1.10, 0.96, 0}; //!< δ, η_d (transmission), c_dA
    double f_road = 0.02;                    //!< rolling resistance on the road [-]
    double f_field = 0.08;                   //!< rolling resistance in the field (headland) [-]
    double adhesion = 0.6; //!< traction limit coefficient: warn above it·m·g [-]
    parts::HitchParams hitch;
    MountedImplementParams implement;
    parts::PtoParams pto;
    parts::HydraulicLimits hydraulics;
};

class Tractor final : public MachineBase<Tractor, TractorParams> {
    LPG_MACHINE_DECLARATIONS(TractorParams)

    void validateTask(const Task& task, int index, Messages& out) const override;
    std::vector<std::pair<const char*, std::string_view>> messageTerms() const override;

    enum Dof { Travel = 0, Hitch = 1, Pto = 2 };

    //! Per-task settings a plan's task resolves to (also used by validateTask).
    struct TaskSetting {
        enum Kind { None, Drive, Draft, Pto } kind = None;
        parts::DriveSettings drive; //!< rolling resistance (Drive) and grade
        double A = 0, B = 0, C = 0; //!< D497 coefficients [N per unit, per km/h, per (km/h)²]
        double draft_scale = 0;     //!< F_i·W·T (or F_i·N·T …) [unit count]
        double TE = 1;              //!< tractive efficiency [-]
        double P_ss_W = 0;          //!< PTO steady-state power at the rated speed [W]
        double J = 0;               //!< PTO driveline inertia [kg m²]
        //! D = F_i·(A + B·S + C·S²)·W·T [N] at S [km/h].
        double draft(double S_kmh) const {
            return draft_scale * (A + B * S_kmh + C * S_kmh * S_kmh);
        }
    };
    //! Resolves one task (index 0-based); problems (missing or contradictory params) go to `out`
    //! when it is given.
    TaskSetting resolveTask(const Task& task, int index, Messages* out) const;
    //! Table 3.1's A of an implement of width W [m] (the grain drill's size class).
    static double coefficientA(const DraftImplement& imp, double width_m);
};

} // namespace lpg
