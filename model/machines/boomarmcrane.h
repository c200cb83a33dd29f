#pragma once

// Boom–arm crane on a slewing upper carriage with a travel drive: the material handler and the
// forest forwarder's loader crane (model.md §4). Both machine types share these equations; they
// differ in their presets (arm-cylinder layout, upper-carriage boxes, bearing friction).

#include "machines/machinebase.h"

#include <vector>

namespace lpg {

enum class ArmLayout {
    Direct, //!< arm pin on the arm beyond D, angle B'DC' = θ2 (material handler)
    Lever   //!< arm pin on a lever behind D, angle 180° − θ2 (forwarder, paper Eq. 34)
};

enum class Undercarriage { Wheels, Tracks };

struct BoomCylinderParams {
    double l_AB = 0;    //!< boom pin B's distance from the boom foot A [m]
    double x_c = 0;     //!< base pin C, horizontal from A (forward +) [m]
    double y_c = 0;     //!< base pin C, vertical from A (below A < 0) [m]
    double n = 1;       //!< number of cylinders [-]
    double bore_mm = 0; //!< piston diameter D [mm]
    double rod_mm = 0;  //!< rod diameter d [mm]
};

struct ArmCylinderParams {
    ArmLayout layout = ArmLayout::Direct;
    double l_BD = 0;    //!< base pin B' on the boom, distance from the boom tip D [m]
    double l_DC = 0;    //!< arm pin C' distance from D [m]
    double n = 1;       //!< number of cylinders [-]
    double bore_mm = 0; //!< piston diameter [mm]
    double rod_mm = 0;  //!< rod diameter [mm]
};

struct JointValues {
    double boom = 0;   //!< θ1 [deg | deg/s²]
    double arm = 0;    //!< θ2 [deg | deg/s²]
    double swing = 0;  //!< ψ [deg | deg/s²]
    double travel = 0; //!< x [m | m/s²]
};

struct BoomArmParams {
    double operating_mass = 0; //!< whole machine [kg]
    double L_boom = 0;         //!< boom length A–D [m]
    double L_arm = 0;          //!< arm length D–E [m]
    double r_A = 0;            //!< slew axis to boom foot A, horizontal [m]
    double m_boom = 0;         //!< [kg]
    double m_arm = 0;          //!< [kg]
    double m_grapple = 0;      //!< grapple / tool at E [kg]
    BoomCylinderParams boom_cylinder;
    ArmCylinderParams arm_cylinder;
    std::vector<Box> boxes;  //!< rigid upper-carriage blocks (frame, counterweight …)
    double mu = 0;           //!< slewing-ring friction coefficient [-]
    double D_L = 0;          //!< slewing-ring raceway diameter [m]
    double p_back_bar = 2.5; //!< pressure held while lowering [bar]
    double p_max_bar = 0;    //!< relief pressure, plan check limit [bar]
    JointValues a_max;       //!< acceleration limits [deg/s², travel m/s²], 0 = none
    Undercarriage undercarriage = Undercarriage::Wheels;
    double delta = 1.05;      //!< rotating-mass factor δ [-]
    double eta_drive = 0.85;  //!< driveline efficiency [-]
    double c_dA = 0;          //!< drag area [m²]
    double f = 0;             //!< default rolling-resistance coefficient [-]
    JointValues default_pose; //!< [deg, travel m]
};

class BoomArmCrane final : public MachineBase<BoomArmCrane, BoomArmParams> {
public:
    explicit BoomArmCrane(const MachineType& type)
        : type_(&type) {}

    static const std::vector<ParamBinding<BoomArmParams>>& bindings();

    const MachineType& type() const override { return *type_; }
    std::span<const DofInfo> dofs() const override;
    std::span<const TaskKind> taskKinds() const override;
    std::span<const ContextKey> contextKeys() const override;
    double operatingMass() const override { return params.operating_mass; }

    std::vector<ChannelSpec> channels() const override;
    std::unique_ptr<MachineEvaluator> prepare(const Plan& plan) const override;
    PoseDrawing poseDrawing(std::span<const double> q, double payload_kg) const override;

    enum Dof { Boom = 0, Arm = 1, Swing = 2, Travel = 3 };

protected:
    void validateExtra(Messages& out) const override;

private:
    const MachineType* type_;
};

} // namespace lpg
