#pragma once

// Wheel loader (machines.md §2): travel x, lift arm θ1 at the frame pin A, bucket attitude ψ
// with parallel lift (the tilt cylinder follows θ_rel = ψ − θ1); penetration into the pile
// while digging, breakout while curling in the pile. Parameters, tasks and checks:
// wheelloader.cpp; mechanics and drawing: wheelloadermechanics.cpp; preset:
// resources/machines/wheel_loader_19t.json.

#include "machines/machinebase.h"
#include "machines/parts/cylinder.h"
#include "machines/parts/drive.h"
#include "machines/parts/hydraulics.h"

#include <vector>

namespace lpg {

struct WheelLoaderParams {
    double operating_mass = 0;  //!< m₀ [kg]
    double engine_power_kW = 0; //!< rated engine power (for comparison with the demand) [kW]
    double L_arm = 0;           //!< lift arm A–E, L [m]
    double L_bucket = 0;        //!< bucket hinge E to cutting edge T, L_k [m]
    double pin_height = 0;      //!< lift-arm pin A above ground [m]
    double m_arm = 0;           //!< lift arm, centre of mass at E/2 [kg]
    double m_bucket = 0;        //!< empty bucket m_k, with the payload at (E + T)/2 [kg]
    parts::PinCylinderParams lift_cylinder;
    parts::ConstantArmCylinderParams tilt_cylinder;
    parts::HydraulicLimits hydraulics;
    struct {
        double volume = 0;    //!< heaped capacity [m³]
        double width = 0;     //!< b [m]
        double rho_loose = 0; //!< loose density of the material [kg/m³]
    } bucket;
    double K_p_gravel_kN_m2 = 0; //!< penetration resistance, gravel [kN/m²]
    double K_p_rock_kN_m2 = 0;   //!< penetration resistance, blasted rock [kN/m²]
    double k_c_pile_kPa = 0;     //!< cutting resistance of the pile during breakout [kPa]
    double h_bo = 0;             //!< chip thickness during breakout [m]
    double f_pen = 0;            //!< fill fraction reached by penetration [-]
    double adhesion = 0;         //!< traction limit / weight (plan check) [-]
    parts::DriveParams drive;    //!< δ, η_d (axles and final drives), c_dA
    double f = 0;                //!< rolling resistance [-]

    //! m_max = V·ρ_loose [kg].
    double maxPayload() const { return bucket.volume * bucket.rho_loose; }
};

class WheelLoader final : public MachineBase<WheelLoader, WheelLoaderParams> {
    LPG_MACHINE_DECLARATIONS(WheelLoaderParams)

    void validateTask(const Task& task, int index, Messages& out) const override;

    enum Dof { Travel = 0, Lift = 1, Bucket = 2 };
};

} // namespace lpg
