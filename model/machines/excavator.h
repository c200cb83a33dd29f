#pragma once

// Excavator (machines.md §1): boom, arm and bucket on a slewing upper structure, crawler or
// wheeled undercarriage; soil cutting and payload growth while digging (S6). Parameters,
// tasks and checks: excavator.cpp; mechanics and drawing: excavatormechanics.cpp; preset:
// resources/machines/excavator_20t.json.

#include "machines/machinebase.h"
#include "machines/parts/cylinder.h"
#include "machines/parts/drive.h"
#include "machines/parts/hydraulics.h"
#include "machines/parts/swing.h"

#include <vector>

namespace lpg {

enum class ExcavatorUndercarriage { Crawler, Wheeled };

struct ExcavatorParams {
    double operating_mass = 0;  //!< whole machine m [kg]
    double engine_power_kW = 0; //!< rated engine power (for comparison with the demand) [kW]
    double L_boom = 0;          //!< boom A–D, L_b [m]
    double L_arm = 0;           //!< arm D–E, L_a [m]
    double L_bucket = 0;        //!< bucket hinge E to cutting edge T, L_k [m]
    double m_boom = 0;          //!< [kg]
    double m_arm = 0;           //!< [kg]
    double m_bucket = 0;        //!< empty bucket m_k [kg]
    double pin_height = 0;      //!< boom foot pin A above ground [m]
    double r_A = 0;             //!< slew axis behind A, horizontal [m]
    parts::PinCylinderParams boom_cylinder;
    parts::PinCylinderParams arm_cylinder;
    parts::ConstantArmCylinderParams bucket_cylinder;
    parts::HydraulicLimits hydraulics;
    struct {
        double mass = 0; //!< upper structure (frame + counterweight) [kg]
        double I = 0;    //!< its moment of inertia about the slew axis [kg m²]
        double x = 0;    //!< its centre of mass from the slew axis (behind < 0) [m]
    } upper_structure;
    parts::SlewingRingParams slewing;
    struct {
        double D = 0;              //!< displacement D_sw [m³/rad]
        double torque_max_kNm = 0; //!< torque limit (plan check) [kNm]
    } swing_motor;
    struct {
        double width = 0;       //!< cutting width b [m]
        double volume = 0;      //!< heaped capacity V_b [m³]
        double fill_factor = 1; //!< f_fill [-]
        double swell = 1;       //!< swell factor s_w [-]
        double rho_bank = 0;    //!< bank density ρ_bank [kg/m³]
    } bucket;
    struct {
        double class3_kPa = 0; //!< specific cutting resistance of soil class 3 [kPa]
        double class4_kPa = 0; //!< class 4 [kPa]
        double class5_kPa = 0; //!< class 5 [kPa]
    } k_c;
    ExcavatorUndercarriage undercarriage = ExcavatorUndercarriage::Crawler;
    double f_crawler = 0;     //!< rolling resistance, crawler on a firm site [-]
    double f_wheeled = 0;     //!< rolling resistance, wheels on road [-]
    parts::DriveParams drive; //!< δ, η_d, c_dA

    //! m_max = V_b·f_fill·ρ_bank/s_w [kg].
    double maxPayload() const {
        return bucket.volume * bucket.fill_factor * bucket.rho_bank / bucket.swell;
    }
};

class Excavator final : public MachineBase<Excavator, ExcavatorParams> {
    LPG_MACHINE_DECLARATIONS(ExcavatorParams)

    void validateTask(const Task& task, int index, Messages& out) const override;

    enum Dof { Boom = 0, Arm = 1, Bucket = 2, Swing = 3, Travel = 4 };
};

} // namespace lpg
