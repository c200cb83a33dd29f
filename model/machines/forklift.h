#pragma once

// Counterbalance forklift truck (machines.md §4): two-stage mast lift with a 2:1 chain, mast
// tilt, travel drive (S5). Parameters, tasks and checks: forklift.cpp; mechanics and drawing:
// forkliftmechanics.cpp; preset resources/machines/forklift_2_5t.json.

#include "machines/machinebase.h"
#include "machines/parts/cylinder.h"
#include "machines/parts/drive.h"
#include "machines/parts/hydraulics.h"

#include <vector>

namespace lpg {

//! The lift cylinders: two plungers by default (rod 0, single-acting rams).
struct ForkliftLiftCylinderParams : parts::CylinderBore {
    ForkliftLiftCylinderParams() { n = 2; }
};

struct ForkliftTiltCylinderParams : parts::CylinderBore {
    double rho = 0; //!< constant moment arm about the tilt pivot [m] (< 0: pulls to tilt back)
    ForkliftTiltCylinderParams() { n = 2; }
};

//! Centre-of-mass positions in mast coordinates about the tilt pivot (u forward, w up) that
//! machines.md §4 gives as numbers; parameters so that they scale with the truck.
struct MastGeometryParams {
    double carriage_du = -0.1;  //!< carriage centre behind the fork face: u = u_f + du [m]
    double carriage_dw = 0.3;   //!< carriage centre above the fork height: w = h + dw − z_p [m]
    double mast_u = 0.1;        //!< inner and outer mast centre, u [m]
    double inner_mast_dw = 1.0; //!< inner mast centre w = h/2 + dw [m]
    double outer_mast_w = 1.1;  //!< outer mast centre w [m]
};

struct ForkliftParams {
    double operating_mass = 0; //!< truck with battery, without load (m_truck) [kg]
    double capacity = 0;       //!< rated capacity at the load centre [kg]
    double load_centre = 0;    //!< c: load centre ahead of the fork face [m]
    double m_carriage = 0;     //!< m_c, carriage and forks [kg]
    double m_inner_mast = 0;   //!< m_im [kg]
    double m_outer_mast = 0;   //!< m_om [kg]
    double eta_mast = 0.85;    //!< η_m, mast and chain efficiency [-]
    ForkliftLiftCylinderParams lift_cylinder;
    ForkliftTiltCylinderParams tilt_cylinder;
    double u_f = 0; //!< fork face ahead of the tilt pivot [m]
    double z_p = 0; //!< tilt pivot above the ground [m]
    double h_L = 0; //!< load height (its centre at h + h_L/2) [m]
    MastGeometryParams mast;
    parts::DriveParams drive{1.08, 0.90, 0}; //!< δ, η_d, c_dA
    double f = 0.015;                        //!< rolling resistance [-]
    double adhesion = 0.6;                   //!< traction limit coefficient [-]
    double v_lift_laden = 0;                 //!< rated lifting speed with rated load [m/s]
    double v_lower = 0;                      //!< rated lowering speed [m/s]
    double v_travel = 0;                     //!< rated travel speed [m/s]
    parts::HydraulicLimits hydraulics;
};

class Forklift final : public MachineBase<Forklift, ForkliftParams> {
    LPG_MACHINE_DECLARATIONS(ForkliftParams)

    void validateTask(const Task& task, int index, Messages& out) const override;

    enum Dof { Travel = 0, Lift = 1, Tilt = 2 };

    //! τ_β = g·Σ mᵢ·(uᵢ·cos β − wᵢ·sin β) about the tilt pivot [N m] at fork height h [m],
    //! tilt β [rad] and load m_L [kg].
    static double tiltTorque(const ForkliftParams& p, double h, double beta, double load_kg);
    //! Q_h = (m_L + m_c)·g + m_im·g/2 [N].
    static double liftLoad(const ForkliftParams& p, double load_kg);
};

} // namespace lpg
