#pragma once

// Boom–arm crane on a slewing upper carriage with a travel drive: the material handler and the
// forest forwarder's loader crane (model.md §4). Both machine types share these equations; they
// differ in their presets (arm-cylinder layout, upper-carriage boxes, bearing friction).

#include "machines/machinebase.h"
#include "machines/parts/cylinder.h"
#include "machines/parts/drive.h"
#include "machines/parts/hydraulics.h"
#include "machines/parts/swing.h"

#include <vector>

namespace lpg {

enum class ArmLayout {
    Direct, //!< arm pin on the arm beyond D, angle B'DC' = θ2 (material handler)
    Lever   //!< arm pin on a lever behind D, angle 180° − θ2 (forwarder, paper Eq. 34)
};

enum class Undercarriage { Wheels, Tracks };

struct BoomCylinderParams : parts::CylinderBore {
    double l_AB = 0; //!< boom pin B's distance from the boom foot A [m]
    double x_c = 0;  //!< base pin C, horizontal from A (forward +) [m]
    double y_c = 0;  //!< base pin C, vertical from A (below A < 0) [m]
};

struct ArmCylinderParams : parts::CylinderBore {
    ArmLayout layout = ArmLayout::Direct;
    double l_BD = 0; //!< base pin B' on the boom, distance from the boom tip D [m]
    double l_DC = 0; //!< arm pin C' distance from D [m]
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
    std::vector<Box> boxes;           //!< rigid upper-carriage blocks (frame, counterweight …)
    parts::SlewingRingParams slewing; //!< μ, D_L
    parts::HydraulicLimits hydraulics;
    Undercarriage undercarriage = Undercarriage::Wheels;
    parts::DriveParams drive; //!< δ, η_drive, c_dA
    double f = 0;             //!< default rolling-resistance coefficient [-]
};

class BoomArmCrane final : public MachineBase<BoomArmCrane, BoomArmParams> {
    LPG_MACHINE_DECLARATIONS(BoomArmParams)

    std::span<const ContextKey> contextKeys() const override;

    enum Dof { Boom = 0, Arm = 1, Swing = 2, Travel = 3 };
};

} // namespace lpg
