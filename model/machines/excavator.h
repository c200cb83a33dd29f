#pragma once

// Excavator (machines.md §1): boom, arm and bucket on a slewing upper structure, crawler or
// wheeled undercarriage; soil cutting and payload growth while digging (S6). Mechanics,
// parameters and drawing: excavator.cpp; preset: resources/machines/excavator_20t.json.

#include "machines/machinebase.h"
#include "machines/planarmechanics.h"

#include <vector>

namespace lpg {

enum class ExcavatorUndercarriage { Crawler, Wheeled };

struct ExcavatorJoints {
    double boom = 0;   //!< θ1 [deg | deg/s²]
    double arm = 0;    //!< θ2 [deg | deg/s²]
    double bucket = 0; //!< θ3 [deg | deg/s²]
    double swing = 0;  //!< ψ_s [deg | deg/s²]
    double travel = 0; //!< x [m | m/s²]
};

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
    PinCylinderParams boom_cylinder;
    PinCylinderParams arm_cylinder;
    ConstantArmCylinderParams bucket_cylinder;
    double p_back_bar = 2.5; //!< pressure held while a load lowers itself [bar]
    double p_max_bar = 0;    //!< relief pressure [bar]
    struct {
        double mass = 0; //!< upper structure (frame + counterweight) [kg]
        double I = 0;    //!< its moment of inertia about the slew axis [kg m²]
        double x = 0;    //!< its centre of mass from the slew axis (behind < 0) [m]
    } upper_structure;
    double mu = 0;  //!< slewing-ring friction coefficient [-]
    double D_L = 0; //!< slewing-ring raceway diameter [m]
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
    double f_crawler = 0;         //!< rolling resistance, crawler on a firm site [-]
    double f_wheeled = 0;         //!< rolling resistance, wheels on road [-]
    double delta = 1;             //!< rotating-mass factor δ [-]
    double eta_drive = 1;         //!< driveline efficiency η_d [-]
    double c_dA = 0;              //!< drag area [m²]
    ExcavatorJoints a_max;        //!< acceleration limits [deg/s², travel m/s²], 0 = none
    ExcavatorJoints default_pose; //!< [deg, travel m]

    //! m_max = V_b·f_fill·ρ_bank/s_w [kg].
    double maxPayload() const {
        return bucket.volume * bucket.fill_factor * bucket.rho_bank / bucket.swell;
    }
};

class Excavator final : public MachineBase<Excavator, ExcavatorParams> {
public:
    explicit Excavator(const MachineType& type)
        : type_(&type) {}

    static const std::vector<ParamBinding<ExcavatorParams>>& bindings();

    const MachineType& type() const override { return *type_; }
    std::span<const DofInfo> dofs() const override;
    std::span<const TaskKind> taskKinds() const override;
    double operatingMass() const override { return params.operating_mass; }

    void validateTask(const Task& task, int index, Messages& out) const override;

    std::vector<ChannelSpec> channels() const override;
    std::unique_ptr<MachineEvaluator> prepare(const Plan& plan) const override;
    PoseDrawing poseDrawing(std::span<const double> q, double payload_kg) const override;

    enum Dof { Boom = 0, Arm = 1, Bucket = 2, Swing = 3, Travel = 4 };

protected:
    void validateExtra(Messages& out) const override;

private:
    const MachineType* type_;
};

} // namespace lpg
