#pragma once

// Internal to the powertrain stage: one variant's constants in SI (Model), the ids of its Sankey
// flows (Flows), the §3.1 output channels (OutIndex), and what a stretch of samples adds up to
// (Acc). powertrain.cpp builds and finishes a variant with them; variantkernel.cpp evaluates the
// samples block by block.

#include "powertrain/components.h"
#include "powertrain/powertrain.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lpg::pt::detail {

constexpr double kLpm = 1.0 / 60000; // l/min → m³/s
constexpr double kBar = 1e5;         // bar → Pa
constexpr double kHour = 3600;       // s

bool isHydraulic(const ActuatorPort& p);

//! The channel indices of the §3.1 outputs (−1 = the variant has none).
struct OutIndex {
    int pump_pressure = -1, pump_flow = -1, pump_shaft = -1, throttling = -1, bypass = -1,
        pump_loss = -1, meterout = -1;
    std::vector<int> eh; //!< per port
    int em_loss = -1, aux = -1, prime_mover = -1, engine_speed = -1, engine_torque = -1;
    int fuel_g_s = -1, fuel_l_h = -1, co2_g_s = -1;
    int bus = -1, battery = -1, soc = -1, c_rate = -1, fc = -1, h2 = -1;
    int recovered = -1, curtailed = -1;
};

//! Builds the channel list and, in the same order, the indices.
std::vector<ChannelSpec> channelsOf(const PowertrainConfig& c, std::span<const ActuatorPort> ports,
                                    OutIndex& ix);

//! The variant's constants in SI, ideal applied.
struct Model {
    PowertrainConfig c;
    bool ideal = false;
    bool eh = false, engineShaft = false, bus = false;
    bool fuelDrive = false; //!< an engine burns fuel (engine on the shaft or diesel-electric)
    bool storage = false;   //!< battery or fuel cell: a state from sample to sample
    HydraulicUnit pump;
    double sPump = 1; //!< pump speed fraction (constant speed)
    std::vector<HydraulicUnit> units;
    std::vector<double> unitPem;
    double P_aux = 0;
    double P_em = 0, P_nl = 0, P_tr_em = 0, minus = 0;
    double etaTr = 1, etaPto = 1, etaCyl = 1, etaMot = 1;
    // storage
    ChemistryData chem;
    double E_nom = 0, P_1C = 0, P_fc = 0, meanBus = 0;
    FuelData fuel;
};

Model makeModel(const PowertrainConfig& cfg, const Sizing& sz, std::span<const ActuatorPort> ports);

//! Electric power of a machine with mechanical power P_m (eMachinePower; P_m when ideal).
double emPower(const Model& m, double P_m, double P_r, double P_nl);

//! The flow ids of one port.
struct PortIds {
    int load = -1, supplied = -1, work = -1, friction = -1, meterout = -1, fillLoss = -1,
        toUnits = -1, brakes = -1, transmission = -1, back = -1;
};

//! The Sankey flows of a variant: every (from, to) pair registered once, with its id.
struct Flows {
    Flows(const Model& m, std::span<const ActuatorPort> ports);
    std::vector<Flow> names;
    std::vector<PortIds> port;
    int fuel = -1, engineLoss = -1, engineShaft = -1, shaftEngine = -1, shaftCurtailed = -1,
        shaftBus = -1, genLoss = -1;
    int grid = -1, inverterLoss = -1, inverterBus = -1;
    int h2 = -1, fcLoss = -1, fcBus = -1;
    int batteryBus = -1, busBattery = -1, batteryLoss = -1, busCurtailed = -1;
    int aux = -1, pump = -1, pumpLoss = -1, pumpEm = -1, pumpValves = -1, throttling = -1,
        bypass = -1;
    int units = -1, unitsBus = -1, unitsLoss = -1, unitsEm = -1;
    int traction = -1, tractionBus = -1, tractionEm = -1, pto = -1, ptoEm = -1;

private:
    int id(const std::string& from, const std::string& to);
};

//! Records the first sample of a condition and the count as one warning.
struct Warning {
    const char* code = "";
    std::size_t count = 0;
    double time = 0;
    double value = 0;
    void hit(double t, double v) {
        if (count++ == 0) {
            time = t;
            value = v;
        }
    }
};

//! What a stretch of samples adds up to: the ledger's sums, the flows, the warnings' first times.
struct Acc {
    Ledger L;
    std::vector<double> flows;
    //! Engines: per second j (samples with j ≤ t < j + 1) the sums of P_e and n, and the count.
    std::size_t secFirst = 0;
    std::vector<double> secP, secN, secC;
    double peakPm = 0;
    double residualA = 0, residualB = 0;
    double shaftSum = 0; //!< Σ shaft or bus power of stage A, unweighted (its mean starts the FC)
    Warning flow{"powertrain.flow"}, saturated{"powertrain.saturated"},
        overload{"powertrain.overload"}, emOver{"powertrain.e_machine"}, cPeak{"powertrain.c_rate"},
        empty{"powertrain.soc"};
    //! Adds the sums of second j (samples of a stretch in grid order).
    void second(std::size_t j, double P, double n, double count);
};

//! Folds a later stretch into `into` (sums add, first times stay).
void mergeAcc(Acc& into, const Acc& next);

//! Battery and fuel-cell state carried from sample to sample.
struct Storage {
    double E = 0;      //!< battery energy [J]
    double lpf = 0;    //!< the fuel cell's filtered bus power [W]
    double fcPrev = 0; //!< fuel-cell power of the previous sample [W]
    bool started = false;
    double socMin = 1;
    double peakC = 0;
    std::vector<double> window; //!< C-rates of the last 60 s (a ring)
    std::vector<double> head;   //!< the run's first C-rates (as many as the window holds)
    std::size_t windowAt = 0;
    double windowSum = 0;
    double c60 = 0;

    //! One sample's C-rate into the 60-s window: c60 is the largest window mean.
    void rate(double cr, double invW) {
        if (head.size() < window.size())
            head.push_back(cr);
        windowSum += cr - window[windowAt];
        window[windowAt] = cr;
        windowAt = windowAt + 1 == window.size() ? 0 : windowAt + 1;
        c60 = std::max(c60, windowSum * invW);
    }
    //! After the run's last of N samples: the run repeats over the shift, so the windows across
    //! its end go on with its start (the period is N − 1 samples: the last closes the cycle).
    void closeWindow(std::size_t N, double invW) {
        if (N < 2)
            return;
        const std::size_t period = N - 1;
        for (std::size_t j = 1; j < window.size(); ++j)
            rate(head[j % period], invW);
    }
};

//! Port flow Q [m³/s], port pressure p [Pa] and hydraulic power H [W] of a hydraulic actuator
//! (§1.1). `valve`: valve supply (an overrunning actuator is filled at p_back), else pump
//! control (an overrunning actuator hands η_a·R back to its unit).
struct PortFlow {
    double Q = 0, p = 0, H = 0;
    bool driving = false;
};
PortFlow portFlow(const ActuatorPort& port, const PortSamples& s, std::size_t k, double etaA,
                  bool valve);

} // namespace lpg::pt::detail
