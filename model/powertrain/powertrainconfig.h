#pragma once

// One powertrain variant (powertrain.md §1–§2, §6.1): the hydraulic supply, the prime mover and
// its energy carrier, and every parameter of their loss models, with the plan-file keys, units,
// ranges and help of each (a parameter table like a machine's, so that the file reader, the
// writer and the GUI editor need no list of their own).

#include "machines/parameters.h"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lpg::pt {

//! §1.3: how the hydraulic actuators are supplied.
enum class Supply {
    OpenCentre,      //!< one pump, open-centre valves (negative flow control or a gear pump)
    LoadSensing,     //!< one pump, load-sensing control
    ElectroHydraulic //!< a 4-quadrant unit and e-machine per actuator on a DC bus
};

//! §2: the prime mover and its energy carrier.
enum class Drive {
    Diesel,         //!< combustion engine on diesel (or gas oil)
    Hvo,            //!< combustion engine on HVO
    H2Engine,       //!< hydrogen combustion engine
    DieselElectric, //!< diesel engine + generator feeding a DC bus
    Battery,        //!< battery on the DC bus
    Grid,           //!< cable-fed DC bus
    FuelCell        //!< fuel cell with a buffer battery on the DC bus
};

enum class Fuel { Diesel, GasOil, Hvo, H2 };
enum class EngineSpeed { Constant, Droop };
enum class PumpDrive { ConstantSpeed, VariableSpeed };
enum class Chemistry { Lfp, Nmc, LeadAcid };

std::string_view supplyName(Supply s); //!< "open_centre", "load_sensing", "electro_hydraulic"
std::string_view driveName(Drive d);   //!< "diesel", … "fuel_cell"
std::span<const Supply> allSupplies();
std::span<const Drive> allDrives();
bool parseSupply(std::string_view s, Supply& out);
bool parseDrive(std::string_view s, Drive& out);
//! True for the drives whose shaft is turned by a combustion engine (diesel, HVO, H₂ engine).
bool isEngineDrive(Drive d);
//! True for the drives with a DC bus (diesel-electric, battery, grid, fuel cell).
bool isBusDrive(Drive d);

//! §2.1 Willans line and speed; a lug curve of the generic shape.
struct EngineParams {
    double P_r_kW = 140;      //!< rated power [kW]
    double n_r_rpm = 1800;    //!< rated speed [rpm]
    double n_work_rpm = 1700; //!< working speed with `constant` [rpm]
    double n_idle_rpm = 800;  //!< low idle [rpm]
    EngineSpeed speed = EngineSpeed::Constant;
    double eta_i = 0.42; //!< indicated efficiency of the Willans line [-]
    double a0 = 0.05;    //!< friction power at n̂ = 0 / P_r [-]
    double a1 = 0.07;    //!< friction power per n̂ / P_r [-]
};

//! §1.2 pump (or the hydraulic units of an EH supply).
struct PumpParams {
    double Q_r_l_min = 500; //!< rated flow D_max·ω_r [l/min]
    double p_r_bar = 350;   //!< rated pressure [bar]
    double C_s = 0.04;      //!< laminar leakage coefficient [-]
    double C_f = 0.04;      //!< Coulomb friction coefficient [-]
    double phi0 = 0.3;      //!< friction share at zero displacement [-]
    double C_v = 0.01;      //!< viscous drag coefficient [-]
    PumpDrive drive = PumpDrive::ConstantSpeed;
};

struct LsParams {
    double dp_bar = 20;           //!< load-sensing margin Δp_LS [bar]
    double p_standby_bar = 25;    //!< standby pressure p_sb [bar]
    double bleed_fraction = 0.01; //!< bleed flow Q_bl / Q_r [-]
};

struct OcParams {
    double dp_bar = 30;        //!< Δp_OC above the highest load [bar]
    double p_neutral_bar = 15; //!< neutral circulation pressure at full flow p_n [bar]
    double f_bp = 0.15;        //!< bypass share while moving [-]
    double f_sb = 0.25;        //!< standby flow share (negative flow control); 1 = gear pump [-]
};

struct BatteryParams {
    Chemistry chemistry = Chemistry::Lfp;
    double E_nom_kWh = 0; //!< nominal energy [kWh]; 0 = "auto" (sized per shift)
    double soc0 = 0.95;   //!< state of charge at the start [-]
};

struct FuelCellParams {
    double P_r_kW = 0;      //!< rated net power [kW]; 0 = "auto" (1.25 × mean bus power)
    double buffer_kWh = 30; //!< buffer battery (NMC, high-power cells) [kWh]
    double tau_s = 60;      //!< low-pass time constant of the controller [s]
    double K_soc = 0.5;     //!< state-of-charge feedback gain [-]
    double soc_ref = 0.6;   //!< state of charge the controller holds [-]
};

struct EMachineParams {
    double P_r_kW = 140;        //!< rated power of the e-machine driving the pump [kW]
    double traction_P_r_kW = 0; //!< a traction motor of its own [kW]; 0 = the same machine
    bool low_voltage = false;   //!< low-voltage forklift motors: efficiency table − 0.03
};

struct ShiftParams {
    double hours = 8;        //!< shift length [h]
    double work_share = 1.0; //!< share of the shift the cycle repeats; the rest is idle [-]
};

//! One variant. Numbers as in the plan file (kW, bar, l/min, rpm); the model converts to SI.
struct PowertrainConfig {
    std::string id = "default"; //!< variant id (the first of a comparison is the reference)
    Supply supply = Supply::LoadSensing;
    Drive drive = Drive::Diesel;
    EngineParams engine;
    Fuel fuel = Fuel::Diesel;
    PumpParams pump;
    LsParams ls;
    OcParams oc;
    BatteryParams battery;
    FuelCellParams fuel_cell;
    EMachineParams e_machine;
    double aux_kW = 3;          //!< auxiliaries (fan, alternator, controls) [kW]
    double hvac_kW = 0;         //!< air conditioning [kW]
    double eta_traction = 1.0;  //!< transmission from LPG's drive demand to the shaft or bus [-]
    double eta_cylinder = 0.95; //!< η_a of hydraulic cylinders [-]
    double eta_motor = 0.90;    //!< η_a of hydraulic motors (swing) [-]
    double eta_pto = 0.95;      //!< PTO transmission [-]
    double break_charge_kW = 0; //!< charging power during breaks [kW]
    double break_h = 0;         //!< break time per shift with charging [h]
    ShiftParams shift;
    bool ideal = false; //!< every efficiency 1, no losses, margins, standby or auxiliaries
};

//! The fuel an engine drive burns: hydrogen for `h2_engine` and HVO for `hvo` whatever the
//! `fuel` key says (it chooses between diesel and gas oil for `diesel` and `diesel_electric`).
inline Fuel burnedFuel(const PowertrainConfig& c) {
    return c.drive == Drive::H2Engine ? Fuel::H2 : c.drive == Drive::Hvo ? Fuel::Hvo : c.fuel;
}

//! The parameter table of a variant (keys as powertrain.md §6.1, "engine.P_r_kW" …).
struct PowertrainParam {
    ParamSpec spec;
    double* (*number)(PowertrainConfig&) = nullptr;              //!< Number parameters
    std::string (*getChoice)(const PowertrainConfig&) = nullptr; //!< Choice parameters
    bool (*setChoice)(PowertrainConfig&, std::string_view) = nullptr;
};
std::span<const PowertrainParam> powertrainParams();
//! Index into powertrainParams() by key, or −1.
int findPowertrainParam(std::string_view key);

//! Applies `ideal` (§6.1): every efficiency 1, loss coefficients, margins, standby, bleed and
//! auxiliaries 0, the battery's charge and C-rate limits lifted.
PowertrainConfig idealised(PowertrainConfig c);

} // namespace lpg::pt
