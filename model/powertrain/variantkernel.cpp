#include "powertrain/variantkernel.h"

#include "core/simd.h"
#include "powertrain/components.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace lpg::pt::detail {

Variant::Variant(const PowertrainConfig& c, const Sizing& sz, std::span<const ActuatorPort> p,
                 std::size_t n, double step)
    : m(makeModel(c, sz, p))
    , ports(p)
    , flows(m, p)
    , N(n)
    , dt(step) {
    specs = channelsOf(m.c, p, ix);
}

namespace {

//! Samples per pass: the columns of a pass stay in the core's cache.
constexpr std::size_t kSub = 128;
using Col = std::array<double, kSub>;

const Col& zeros() {
    static const Col z{};
    return z;
}

//! A stretch of samples within the run: its times and trapezoid weights (the run's first and
//! last sample count half).
struct Stretch {
    std::size_t m = 0;
    Col w, t;
};

void stretchOf(Stretch& S, const Variant& v, const double* time, std::size_t off, std::size_t k,
               std::size_t m) {
    S.m = m;
    for (std::size_t i = 0; i < m; ++i) {
        S.w[i] = v.dt;
        S.t[i] = time ? time[off + i] : static_cast<double>(k + i) * v.dt;
    }
    if (v.N > 1 && k == 0)
        S.w[0] = 0.5 * v.dt;
    if (v.N > 1 && k + m == v.N)
        S.w[m - 1] = 0.5 * v.dt;
}

LPG_HOT_CLONES double maxOf(const double* x, std::size_t m) {
    constexpr std::size_t L = 8;
    double lane[L];
    for (std::size_t l = 0; l < L; ++l)
        lane[l] = 0;
    std::size_t k = 0;
    for (; k + L <= m; k += L)
        for (std::size_t l = 0; l < L; ++l)
            lane[l] = x[k + l] > lane[l] ? x[k + l] : lane[l];
    double r = 0;
    for (std::size_t l = 0; l < L; ++l)
        r = std::max(r, lane[l]);
    for (; k < m; ++k)
        r = std::max(r, x[k]);
    return r;
}

//! The samples with flag ≠ 0 (`count` of them) count; the first one's time and value are kept.
void hits(Warning& w, double count, const Col& flag, const Col& value, const Col& t,
          std::size_t m) {
    if (count == 0)
        return;
    for (std::size_t k = 0; k < m; ++k)
        if (flag[k] != 0)
            w.hit(t[k], value[k]);
}

//! Stage A's columns of one pass: sums over the ports, then the supply.
struct ColsA {
    // over the ports
    Col work, rec, moving, portLoss, meterout; // every supply
    Col Q, pMax, hydIn;                        // valve supply
    Col tr, pto;                               // traction and PTO shaft power
    Col unitEl, unitLoss, emUnits, recovered, over, overV, emOver;
    // the supply and the consumers
    Col pp, Qp, thr, byp, ploss, pumpShaft, pumpIn, emPump, sat, satV;
    Col shaft, emA, resA;
    Col port;        //!< a port's own values (EH: the unit's shaft power)
    Col trEl, ptoEl; //!< electric power of the traction and PTO machines (bus drives)
};

//! Clears the columns the ports add to (a loop, not memset: 1 kB each, many per pass): those
//! of the valve supply, or (`EH`) those of the units.
template <bool EH>
[[gnu::always_inline]] inline void clearPortSumsBody(ColsA& c, std::size_t m) {
    LPG_IVDEP
    for (std::size_t k = 0; k < m; ++k) {
        c.work[k] = c.rec[k] = c.moving[k] = c.portLoss[k] = c.tr[k] = c.pto[k] = 0;
        c.recovered[k] = c.over[k] = c.overV[k] = c.emOver[k] = 0;
        if constexpr (EH)
            c.unitEl[k] = c.unitLoss[k] = c.emUnits[k] = 0;
        else
            c.meterout[k] = c.Q[k] = c.pMax[k] = c.hydIn[k] = 0;
    }
}

LPG_HOT_CLONES void clearPortSums(ColsA& c, std::size_t m, bool eh) {
    if (eh)
        clearPortSumsBody<true>(c, m);
    else
        clearPortSumsBody<false>(c, m);
}

//! Electric power of a machine at mechanical power P (+ motoring) and load P·invRated.
//! `ideal` is 1.0 (η = 1) or 0.0: a blend, not a select on a loop-invariant bool (GCC does
//! not vectorize those).
inline double electric(double P, double invRated, double minus, double ideal) {
    const double eta = eMachineEfficiency(P * invRated, minus);
    const double e = eta + ideal * (1 - eta);
    return P * (P >= 0 ? 1 / e : e);
}

//! x where c holds, else 0 (a mask product: GCC vectorizes sums of these, not of selects).
inline double when(bool c, double x) {
    return (c ? 1.0 : 0.0) * x;
}

//! The areas a port is filled through: v > 0 (or F ≥ 0) and v < 0 (F < 0).
struct Areas {
    double pos = 0, neg = 0;
};
Areas areasOf(const ActuatorPort& p) {
    if (p.kind == ActuatorKind::Rotary)
        return {p.D_eff, p.D_eff};
    return {p.A_p, p.single_acting ? p.A_p : p.A_a};
}

//! What one port adds to its flows over a pass [J]; the meaning of a..e depends on the port.
struct PortSums {
    double work = 0, load = 0, a = 0, b = 0, c = 0, d = 0, e = 0, f = 0;
};

//! A hydraulic port on valve supply (§1.1, §1.3a/b): driving, overrunning (filled at p_back,
//! the load burnt in the meter-out orifice), holding (no flow).
//! Sums: a supplied, b friction, c fill, d meter-out.
LPG_HOT_CLONES PortSums valvePort(ColsA& c, const Stretch& S, std::size_t k0, std::size_t k1,
                                  Areas a, double pBack, double etaA, const double* V,
                                  const double* P, const double* D, const double* R) {
    const double invEta = 1 / etaA;
    const double invPb = pBack > 0 ? 1 / pBack : 0.0;
    const bool fillAtPb = pBack > 0;
    double sW = 0, sR = 0, sH = 0, sF = 0, sFill = 0, sMo = 0;
    LPG_IVDEP
    for (std::size_t k = k0; k < k1; ++k) {
        const double v = V[k], w = S.w[k];
        const bool mv = v != 0;
        const double work = P[k] > 0 ? P[k] : 0.0;
        const bool drv = P[k] >= 0;
        const double Qd = (v > 0 ? a.pos : a.neg) * std::fabs(v);
        // §6.2: the fill flow is D/p_back (LPG's demand holds p_back in the filling chamber).
        const double Qo = fillAtPb ? D[k] * invPb : Qd;
        const double Q = mv ? (drv ? Qd : Qo) : 0.0;
        const double H = mv ? (drv ? D[k] * invEta : D[k]) : 0.0;
        const double p = Q > 0 ? std::fabs(H) / Q : 0.0;
        const bool ov = mv && !drv;
        // The fill is lost; the load's energy is burnt in the meter-out orifice (η_a·R) and in
        // friction ((1 − η_a)·R).
        // (A mask product, not a nested select in a sum: GCC vectorizes that.)
        const double fric = (mv ? 1.0 : 0.0) * (drv ? H - work : R[k] - etaA * R[k]);
        const double fill = ov ? H : 0.0;
        const double mo = ov ? etaA * R[k] : 0.0;
        c.Q[k] += Q;
        c.pMax[k] = std::max(c.pMax[k], p);
        c.hydIn[k] += H;
        c.moving[k] = mv ? 1.0 : c.moving[k];
        c.work[k] += work;
        c.rec[k] += R[k];
        c.portLoss[k] += mv ? (drv ? H - work : R[k] + H) : 0.0; // fric + fill + mo
        c.meterout[k] += mo;
        sW += work * w;
        sR += R[k] * w;
        sH += H * w;
        sF += fric * w;
        sFill += fill * w;
        sMo += mo * w;
    }
    return {sW, sR, sH, sF, sFill, sMo};
}

//! A hydraulic port with its own 4-quadrant unit and e-machine (§1.3c): the unit's loss
//! (§1.2, fixed displacement at variable speed), the machine's electric power; overrunning,
//! η_a·R goes back to the unit. `Port`: c.port receives the unit's shaft power (its channel).
//! Sums: a supplied, b friction, c back to the units, d electric into the units, e out of them,
//! f the units' shaft power.
template <bool Port>
[[gnu::always_inline]] inline PortSums
ehPortBody(ColsA& c, const Stretch& S, std::size_t k0, std::size_t k1, Areas a, double etaA,
           const HydraulicUnit& u, double Pem, double minus, bool isIdeal, const double* V,
           const double* F, const double* P, const double* D, const double* R) {
    // Every constant in a local: the loop stores through `c`, which could alias a reference.
    const double leak = u.p_r > 0 ? u.C_s * u.Q_r / u.p_r : 0.0;
    const double invQr = u.Q_r > 0 ? 1 / u.Q_r : 0.0;
    const double invPr = u.p_r > 0 ? 1 / u.p_r : 0.0;
    const double QPr = u.Q_r > 0 && u.p_r > 0 ? u.Q_r * u.p_r : 0.0;
    const double Cs = u.C_s, Cv = u.C_v, Cf = u.C_f * (u.phi0 + (1 - u.phi0)); // x = 1
    const double invPem = Pem > 0 ? 1 / Pem : 0.0;
    const double emLimit = isIdeal ? std::numeric_limits<double>::infinity() : Pem * (1 + 1e-9);
    const double lossOn = isIdeal ? 0.0 : 1.0, ideal = isIdeal ? 1.0 : 0.0;
    const double invEta = 1 / etaA;
    const double pos = a.pos, neg = a.neg;
    const double* W = S.w.data();
    double sW = 0, sR = 0, sSup = 0, sF = 0, sTo = 0, sPos = 0, sNeg = 0, sShaft = 0;
    LPG_IVDEP
    for (std::size_t k = k0; k < k1; ++k) {
        const double v = V[k], w = W[k];
        const bool mv = v != 0;
        const double mvf = mv ? 1.0 : 0.0;
        const double work = P[k] > 0 ? P[k] : 0.0;
        const bool drv = P[k] >= 0;
        const double area = drv ? (v > 0 ? pos : neg) : (F[k] >= 0 ? pos : neg);
        const double Q = mvf * area * std::fabs(v);
        const double H = mvf * (drv ? D[k] * invEta : P[k] * etaA);
        const double p = Q > 0 ? std::fabs(H) / Q : 0.0;
        // The unit: as a pump Q_geo = Q + Q_L, as a motor Q − Q_L; ŝ = Q_geo/Q_r.
        const double QL = leak * p;
        const double Qgeo = H >= 0 ? Q + QL : std::max(0.0, Q - QL);
        const double s = std::max(0.0, Qgeo * invQr);
        const double ph = p * invPr;
        const double ploss = mvf * lossOn * QPr * (Cs * ph * ph + Cf * ph * s + Cv * s * s);
        const double shaft = mvf * (H + ploss);
        const double el = electric(shaft, invPem, minus, ideal);
        const double over = mvf * (s > 1 + 1e-12 ? 1.0 : 0.0);
        // (Mask products, not nested selects inside sums: GCC vectorizes those.)
        const double fric = mvf * (drv ? H - work : R[k] + H);
        const double elPos = when(el >= 0, el), elNeg = when(el < 0, -el);
        const double ov = drv ? 0.0 : 1.0;
        c.moving[k] = std::max(c.moving[k], mvf);
        c.work[k] += work;
        c.rec[k] += R[k];
        c.portLoss[k] += fric;
        c.unitEl[k] += el;
        c.unitLoss[k] += ploss;
        c.emUnits[k] += el - shaft;
        c.recovered[k] += ov * elNeg;
        c.over[k] = std::max(c.over[k], over);
        c.overV[k] = std::max(c.overV[k], over * s);
        c.emOver[k] = std::max(c.emOver[k], std::fabs(shaft) > emLimit ? 1.0 : 0.0);
        if constexpr (Port)
            c.port[k] = shaft;
        sW += work * w;
        sR += R[k] * w;
        sSup += (1 - ov) * H * w;
        sF += fric * w;
        sTo += -ov * H * w;
        sPos += elPos * w;
        sNeg += elNeg * w;
        sShaft += shaft * w;
    }
    return {sW, sR, sSup, sF, sTo, sPos, sNeg, sShaft};
}

LPG_HOT_CLONES PortSums ehPort(ColsA& c, const Stretch& S, std::size_t k0, std::size_t k1, Areas a,
                               double etaA, const HydraulicUnit& u, double Pem, double minus,
                               bool isIdeal, bool port, const double* V, const double* F,
                               const double* P, const double* D, const double* R) {
    return port ? ehPortBody<true>(c, S, k0, k1, a, etaA, u, Pem, minus, isIdeal, V, F, P, D, R)
                : ehPortBody<false>(c, S, k0, k1, a, etaA, u, Pem, minus, isIdeal, V, F, P, D, R);
}

//! Traction or PTO (§1.4): D/η from the shaft or bus; braking energy back to an electric
//! traction drive (η·R), else into the brakes.
//! Sums: a supplied, b transmission, c back, d brakes.
LPG_HOT_CLONES PortSums mechPort(ColsA& c, const Stretch& S, std::size_t k0, std::size_t k1,
                                 bool traction, bool back, double etaX, const double* P,
                                 const double* D, const double* R) {
    Col& to = traction ? c.tr : c.pto;
    const double invEta = 1 / etaX;
    double sW = 0, sR = 0, sIn = 0, sT = 0, sB = 0, sBr = 0;
    LPG_IVDEP
    for (std::size_t k = k0; k < k1; ++k) {
        const double w = S.w[k];
        const double work = P[k] > 0 ? P[k] : 0.0;
        const bool dPos = D[k] > 0, rPos = R[k] > 0;
        const double Pin = dPos ? D[k] * invEta : 0.0;
        const double b = rPos && back ? R[k] * etaX : 0.0;
        const double brake = rPos && !back ? R[k] : 0.0;
        const double trans = (dPos ? Pin - work : 0.0) + (rPos && back ? R[k] - b : 0.0);
        to[k] += Pin - b;
        c.moving[k] = dPos || rPos ? 1.0 : c.moving[k];
        c.work[k] += work;
        c.rec[k] += R[k];
        c.portLoss[k] += trans + brake;
        sW += work * w;
        sR += R[k] * w;
        sIn += Pin * w;
        sT += trans * w;
        sB += b * w;
        sBr += brake * w;
    }
    return {sW, sR, sIn, sT, sB, sBr};
}

//! What the supply and the consumers add over a pass [J] (and the warning counts).
struct SupplySums {
    double ploss = 0, thr = 0, byp = 0, emPump = 0, hyd = 0, pumpIn = 0, pumpShaft = 0, sat = 0;
    double emTr = 0, trPos = 0, trNeg = 0, emPto = 0, ptoEl = 0, tr = 0, pto = 0;
    double work = 0, rec = 0, standby = 0, shaft = 0, unitLoss = 0, emUnits = 0, unitShaft = 0;
    double over = 0, emOver = 0, time = 0;
    double shaftSum = 0; //!< Σ shaft or bus power, unweighted
};

//! The constants of the valve supply and the consumers, in locals (the loops store through
//! references that could alias a member). Loop-invariant choices are template parameters of
//! the loop bodies or 0/1 blends: GCC does not vectorize a select on an invariant bool.
struct SupplyConsts {
    bool bus, ls, fixed, valve;
    double ideal, qrPos;
    double leak, invPr, QPr, Cs, Cf, phi0, Cv, invQr, sP, invSQ, Qbl, dpLS, pSb, Qfull, fSbQ, invBp,
        dpOC, pN, invQfull, invSat, satLimit, emLimit, invPem, minus, Pnl;
    double invTr, invPto, trLimit, aux;
    explicit SupplyConsts(const Model& M) {
        const PowertrainConfig& cfg = M.c;
        const HydraulicUnit& u = M.pump;
        const double inf = std::numeric_limits<double>::infinity();
        bus = M.bus;
        ls = cfg.supply == Supply::LoadSensing;
        fixed = ls && cfg.pump.drive == PumpDrive::VariableSpeed;
        valve = !M.eh;
        ideal = M.ideal ? 1.0 : 0.0;
        qrPos = u.Q_r > 0 ? 1.0 : 0.0;
        leak = u.p_r > 0 ? u.C_s * u.Q_r / u.p_r : 0.0;
        invPr = u.p_r > 0 ? 1 / u.p_r : 0.0;
        QPr = u.Q_r > 0 && u.p_r > 0 && !M.ideal ? u.Q_r * u.p_r : 0.0;
        Cs = u.C_s;
        Cf = u.C_f;
        phi0 = u.phi0;
        Cv = u.C_v;
        invQr = u.Q_r > 0 ? 1 / u.Q_r : 0.0;
        sP = M.sPump;
        invSQ = sP > 0 && u.Q_r > 0 ? 1 / (sP * u.Q_r) : 0.0;
        Qbl = cfg.ls.bleed_fraction * u.Q_r;
        dpLS = cfg.ls.dp_bar * kBar;
        pSb = cfg.ls.p_standby_bar * kBar;
        Qfull = sP * u.Q_r;
        fSbQ = cfg.oc.f_sb >= 1 ? Qfull : cfg.oc.f_sb * Qfull;
        invBp = 1 / (1 - cfg.oc.f_bp);
        dpOC = cfg.oc.dp_bar * kBar;
        pN = cfg.oc.p_neutral_bar * kBar;
        invQfull = Qfull > 0 ? 1 / Qfull : 0.0;
        invSat = 1 / std::max(Qfull, 1e-300);
        satLimit = ls ? inf : Qfull * (1 + 1e-12);
        emLimit = M.ideal ? inf : M.P_em * (1 + 1e-9);
        invPem = M.P_em > 0 ? 1 / M.P_em : 0.0;
        minus = M.minus;
        Pnl = M.ideal ? 0.0 : M.P_nl;
        invTr = M.P_tr_em > 0 ? 1 / M.P_tr_em : 0.0;
        invPto = M.P_em > 0 ? 1 / M.P_em : 0.0;
        trLimit = M.ideal ? inf : M.P_tr_em * (1 + 1e-9);
        aux = M.P_aux;
    }
};

//! Valve supply (§1.3a, b): one pump for every hydraulic actuator. `LS`: load sensing, else
//! open centre; `Fixed`: a fixed-displacement pump at variable speed; `Bus`: an e-pump.
template <bool Bus, bool LS, bool Fixed>
[[gnu::always_inline]] inline void valveSupplyBody(ColsA& c, const Stretch& S,
                                                   const SupplyConsts& K, SupplySums& r) {
    const SupplyConsts k0 = K;
    const std::size_t m = S.m;
    const double* W = S.w.data();
    double sLoss = 0, sThr = 0, sByp = 0, sEm = 0, sHyd = 0, sIn = 0, sShaft = 0, nSat = 0;
    LPG_IVDEP
    for (std::size_t k = 0; k < m; ++k) {
        const double w = W[k];
        const double Qs = c.Q[k];
        const bool mv = Qs > 0;
        double pp, Qp, byp;
        if constexpr (LS) {
            // p_p = p_max + Δp_LS (standby without flow), Q_p = Q_Σ + Q_bl
            pp = mv ? c.pMax[k] + k0.dpLS : k0.pSb;
            Qp = Qs + k0.Qbl;
            byp = pp * k0.Qbl;
        } else {
            // Q_p = min(Q_full, max(f_sb·Q_full, Q_Σ/(1 − f_bp))), at least Q_Σ
            Qp = std::max(std::min(k0.Qfull, std::max(k0.fSbQ, Qs * k0.invBp)), Qs);
            const double rq = Qp * k0.invQfull;
            pp = mv ? c.pMax[k] + k0.dpOC : k0.pN * rq * rq;
            byp = pp * (Qp - Qs);
        }
        const double sat = Qs > k0.satLimit ? 1.0 : 0.0;
        // The pump (§1.2): fixed displacement at variable speed (floor 0.1, fixedUnit) or
        // variable displacement at the speed fraction sP (variablePump).
        const double Qgeo = Qp + k0.leak * pp;
        double s, x, over;
        if constexpr (Fixed) {
            s = k0.qrPos * std::max(0.1, Qgeo * k0.invQr);
            x = 1;
            over = s > 1 + 1e-12 ? 1.0 : 0.0;
        } else {
            s = k0.sP;
            x = Qgeo * k0.invSQ;
            // An open-centre pump delivers at most its flow: `sat`.
            over = LS && x > 1 + 1e-12 ? 1.0 : 0.0;
        }
        const double xl = std::min(x, 1.0);
        const double ph = pp * k0.invPr;
        const double ploss =
            k0.QPr *
            (k0.Cs * ph * ph + k0.Cf * ph * s * (k0.phi0 + (1 - k0.phi0) * xl) + k0.Cv * s * s);
        // Energy without flow (a motor without displacement) is throttled too.
        const double thr = when(mv, pp * Qs) - c.hydIn[k];
        const double hyd = pp * Qp;
        const double shaft = hyd + ploss;
        double in = shaft, em = 0;
        if constexpr (Bus) {
            const double el = electric(shaft, k0.invPem, k0.minus, k0.ideal) + k0.Pnl;
            c.emOver[k] = std::max(c.emOver[k], shaft > k0.emLimit ? 1.0 : 0.0);
            em = el - shaft;
            in = el;
        }
        c.pp[k] = pp;
        c.Qp[k] = Qp;
        c.thr[k] = thr;
        c.byp[k] = byp;
        c.ploss[k] = ploss;
        c.pumpShaft[k] = shaft;
        c.pumpIn[k] = in;
        c.emPump[k] = em;
        c.sat[k] = sat;
        c.satV[k] = sat * Qs * k0.invSat;
        c.over[k] = std::max(c.over[k], over);
        c.overV[k] = std::max(c.overV[k], over * std::max(x, s));
        sLoss += ploss * w;
        sThr += thr * w;
        sByp += byp * w;
        sEm += em * w;
        sHyd += hyd * w;
        sIn += in * w;
        sShaft += shaft * w;
        nSat += sat;
    }
    r.ploss = sLoss;
    r.thr = sThr;
    r.byp = sByp;
    r.emPump = sEm;
    r.hyd = sHyd;
    r.pumpIn = sIn;
    r.pumpShaft = sShaft;
    r.sat = nSat;
}

LPG_HOT_CLONES void valveSupply(ColsA& c, const Stretch& S, const SupplyConsts& K, SupplySums& r) {
    if (K.bus) {
        if (!K.ls)
            valveSupplyBody<true, false, false>(c, S, K, r);
        else if (K.fixed)
            valveSupplyBody<true, true, true>(c, S, K, r);
        else
            valveSupplyBody<true, true, false>(c, S, K, r);
    } else {
        if (!K.ls)
            valveSupplyBody<false, false, false>(c, S, K, r);
        else if (K.fixed)
            valveSupplyBody<false, true, true>(c, S, K, r);
        else
            valveSupplyBody<false, true, false>(c, S, K, r);
    }
}

//! Electric traction and PTO on the bus (§2.2), and the shaft or bus power of every sample.
//! `Valve`: valve supply (one pump), else a unit per actuator.
template <bool Bus, bool Valve>
[[gnu::always_inline]] inline void consumersBody(ColsA& c, const Stretch& S, const SupplyConsts& K,
                                                 SupplySums& r) {
    const SupplyConsts k0 = K;
    const std::size_t m = S.m;
    const double* W = S.w.data();
    double sEmTr = 0, sTrPos = 0, sTrNeg = 0, sEmPto = 0, sPto = 0, sTr = 0, sPtoM = 0;
    double sWork = 0, sRec = 0, sSb = 0, sShaft = 0, sUL = 0, sUE = 0, nOver = 0, nEm = 0, sT = 0,
           sPlain = 0;
    LPG_IVDEP
    for (std::size_t k = 0; k < m; ++k) {
        const double w = W[k];
        const double Ptr = c.tr[k], Ppto = c.pto[k];
        double shaft, emA = 0;
        if constexpr (Bus) {
            const double elTr = c.trEl[k], elPto = c.ptoEl[k];
            const double trNeg = when(elTr < 0, -elTr);
            c.emOver[k] = std::max(c.emOver[k], std::fabs(Ptr) > k0.trLimit ? 1.0 : 0.0);
            c.recovered[k] += trNeg;
            if constexpr (Valve) {
                shaft = c.pumpIn[k] + elTr + elPto + k0.aux;
                emA = c.emPump[k] + (elTr - Ptr) + (elPto - Ppto);
            } else {
                shaft = c.unitEl[k] + elTr + elPto + k0.aux;
                emA = c.emUnits[k] + (elTr - Ptr) + (elPto - Ppto);
            }
            sEmTr += (elTr - Ptr) * w;
            sTrPos += when(elTr >= 0, elTr) * w;
            sTrNeg += trNeg * w;
            sEmPto += (elPto - Ppto) * w;
            sPto += elPto * w;
        } else {
            shaft = c.pumpShaft[k] + Ptr + Ppto + k0.aux;
        }
        double supply;
        if constexpr (Valve)
            supply = c.thr[k] + c.byp[k] + c.ploss[k];
        else
            supply = c.unitLoss[k];
        const double lossA = c.portLoss[k] + supply + emA;
        c.shaft[k] = shaft;
        c.emA[k] = emA;
        // Stage A closes: what the shaft or bus delivers + recoverable = work + aux + losses.
        c.resA[k] = std::fabs(shaft + c.rec[k] - c.work[k] - k0.aux - lossA) /
                    std::max(std::fabs(shaft) + c.rec[k], 1.0);
        sTr += Ptr * w;
        sPtoM += Ppto * w;
        sWork += c.work[k] * w;
        sRec += c.rec[k] * w;
        sSb += (1 - c.moving[k]) * lossA * w;
        sShaft += shaft * w;
        sPlain += shaft;
        if constexpr (!Valve) {
            sUL += c.unitLoss[k] * w;
            sUE += c.emUnits[k] * w;
        }
        nOver += c.over[k];
        nEm += c.emOver[k];
        sT += w;
    }
    r.emTr = sEmTr;
    r.trPos = sTrPos;
    r.trNeg = sTrNeg;
    r.emPto = sEmPto;
    r.ptoEl = sPto;
    r.tr = sTr;
    r.pto = sPtoM;
    r.work = sWork;
    r.rec = sRec;
    r.standby = sSb;
    r.shaft = sShaft;
    r.unitLoss = sUL;
    r.emUnits = sUE;
    r.over = nOver;
    r.emOver = nEm;
    r.time = sT;
    r.shaftSum = sPlain;
}

//! The traction and PTO machines on the bus (§2.2): their electric power.
LPG_HOT_CLONES void electricDrives(ColsA& c, const Stretch& S, const SupplyConsts& K) {
    const SupplyConsts k0 = K;
    const std::size_t m = S.m;
    LPG_IVDEP
    for (std::size_t k = 0; k < m; ++k) {
        c.trEl[k] = electric(c.tr[k], k0.invTr, k0.minus, k0.ideal);
        c.ptoEl[k] = electric(c.pto[k], k0.invPto, k0.minus, k0.ideal);
    }
}

//! `drives`: a traction or PTO actuator works in this pass (else their power is 0).
LPG_HOT_CLONES void consumers(ColsA& c, const Stretch& S, const SupplyConsts& K, bool drives,
                              SupplySums& r) {
    if (K.bus && drives) {
        electricDrives(c, S, K);
    } else if (K.bus) {
        std::fill_n(c.trEl.begin(), S.m, 0.0);
        std::fill_n(c.ptoEl.begin(), S.m, 0.0);
    }
    if (K.bus) {
        if (K.valve)
            consumersBody<true, true>(c, S, K, r);
        else
            consumersBody<true, false>(c, S, K, r);
    } else {
        consumersBody<false, true>(c, S, K, r); // a shaft drive has valve supply
    }
}

//! Stage B's columns: engines, diesel-electric, grid.
struct ColsB {
    Col Pe, n, torque, Pf, genLoss, curt, recovered, resB, over, j;
};

//! What stage B adds over a pass [J].
struct EngineSums {
    double Pf = 0, engLoss = 0, pePos = 0, eNeg = 0, curtE = 0, curtBus = 0, genLoss = 0,
           busPos = 0, recovered = 0, Pe = 0, grid = 0, invLoss = 0, curt = 0;
};

//! The engine (§2.1) on the shaft, or behind the generator (`DE`, diesel-electric): the
//! Willans line, fuel cut in overrun (the engine absorbs up to P_0·η_i, the rest is
//! curtailed), the speed (constant or `Droop`). Ideal: P_0 = 0 and η = 1 (constants).
//! `Ch`: the columns only the channels need (torque, fuel, losses) are written too.
template <bool DE, bool Droop, bool Ch>
[[gnu::always_inline]] inline EngineSums engineBody(ColsB& b, const Stretch& S, const Model& M,
                                                    const ColsA& a) {
    const EngineParams& e = M.c.engine;
    const double ideal = M.ideal ? 1.0 : 0.0;
    const double Pr = e.P_r_kW * 1e3;
    const double invPr = Pr > 0 ? 1 / Pr : 0.0;
    const double nR = e.n_r_rpm, nWork = e.n_work_rpm;
    const double invNr = nR > 0 ? 1 / nR : 0.0;
    const double nHi = 1.07 * nR;
    const double invPem = M.P_em > 0 ? 1 / M.P_em : 0.0;
    const double a0 = M.ideal ? 0.0 : Pr * e.a0, a1 = M.ideal ? 0.0 : Pr * e.a1;
    const double invEtaI = M.ideal ? 1.0 : 1 / e.eta_i, etaI = M.ideal ? 1.0 : e.eta_i;
    const double omegaC = nWork * (std::numbers::pi / 30);
    const double invOmegaC = omegaC > 0 ? 1 / omegaC : 0.0;
    const std::size_t m = S.m;
    const double* W = S.w.data();
    double sPf = 0, sEL = 0, sPos = 0, sNeg = 0, sCE = 0, sCB = 0, sGen = 0, sBus = 0, sRec = 0,
           sPe = 0;
    LPG_IVDEP
    for (std::size_t k = 0; k < m; ++k) {
        const double w = W[k];
        const double Pin = a.shaft[k];
        double Pe = Pin, curtBus = 0, genLoss = 0, busPos = 0;
        if constexpr (DE) { // no storage: the surplus goes to the brake resistor
            busPos = std::max(Pin, 0.0);
            curtBus = std::max(-Pin, 0.0);
            const double eta = eMachineEfficiency(busPos * invPem);
            Pe = busPos / (eta + ideal * (1 - eta));
            genLoss = Pe - busPos;
        }
        double n;
        if constexpr (Droop)
            n = nHi - (nHi - nR) * std::clamp(Pe * invPr, 0.0, 1.0);
        else
            n = nWork;
        const double P0 = a0 + a1 * (n * invNr);
        const bool pos = Pe >= 0;
        const double Pf = when(pos, std::max(0.0, P0 + Pe * invEtaI));
        const double eAbs = when(!pos, std::min(-Pe, P0 * etaI));
        const double curtE = when(!pos, -Pe - eAbs);
        const double engLoss = pos ? Pf - Pe : eAbs;
        const double curt = curtE + curtBus;
        const double lossB = engLoss + curt + genLoss;
        const double recovered = std::max(0.0, a.recovered[k] - curt);
        if constexpr (Ch) {
            if constexpr (Droop)
                b.torque[k] = Pe / (n * (std::numbers::pi / 30));
            else
                b.torque[k] = Pe * invOmegaC;
            b.Pf[k] = Pf;
            b.genLoss[k] = genLoss;
            b.curt[k] = curt;
            b.recovered[k] = recovered;
        }
        b.Pe[k] = Pe;
        b.n[k] = n;
        // Stage B closes: carrier = what the bus or shaft needs + its own losses.
        b.resB[k] = std::fabs(Pf - Pin - lossB) / std::max(std::fabs(Pf) + std::fabs(Pin), 1.0);
        b.j[k] = std::max(0.0, std::floor(S.t[k] + 1e-9));
        sPf += Pf * w;
        sEL += engLoss * w;
        sPos += when(pos, Pe) * w;
        sNeg += eAbs * w;
        sCE += curtE * w;
        sCB += curtBus * w;
        sGen += genLoss * w;
        sBus += busPos * w;
        sRec += recovered * w;
        sPe += Pe * w;
    }
    EngineSums r;
    r.Pf = sPf;
    r.engLoss = sEL;
    r.pePos = sPos;
    r.eNeg = sNeg;
    r.curtE = sCE;
    r.curtBus = sCB;
    r.genLoss = sGen;
    r.busPos = sBus;
    r.recovered = sRec;
    r.Pe = sPe;
    r.curt = sCE + sCB;
    return r;
}

template <bool Ch>
[[gnu::always_inline]] inline EngineSums engineOf(ColsB& b, const Stretch& S, const Model& M,
                                                  const ColsA& a) {
    const bool de = M.c.drive == Drive::DieselElectric;
    if (M.c.engine.speed == EngineSpeed::Droop)
        return de ? engineBody<true, true, Ch>(b, S, M, a)
                  : engineBody<false, true, Ch>(b, S, M, a);
    return de ? engineBody<true, false, Ch>(b, S, M, a) : engineBody<false, false, Ch>(b, S, M, a);
}

//! `ch`: the channels are written (else only the columns the sums and warnings need).
LPG_HOT_CLONES EngineSums enginePass(ColsB& b, const Stretch& S, const Model& M, const ColsA& a,
                                     bool ch) {
    return ch ? engineOf<true>(b, S, M, a) : engineOf<false>(b, S, M, a);
}

//! The lug curve (§2.1): constant speed, one limit; on the droop line T_max(n)·ω per sample.
//! Returns the number of overloaded samples.
double lugCheck(ColsB& b, std::size_t m, const Model& M) {
    const EngineParams& e = M.c.engine;
    double count = 0;
    if (M.ideal)
        return 0;
    if (e.speed != EngineSpeed::Droop) {
        const double limit =
            maxTorque(e, e.n_work_rpm) * e.n_work_rpm * (std::numbers::pi / 30) * (1 + 1e-9);
        for (std::size_t k = 0; k < m; ++k) {
            b.over[k] = b.Pe[k] > limit ? 1.0 : 0.0;
            count += b.over[k];
        }
        return count;
    }
    for (std::size_t k = 0; k < m; ++k) {
        const double omega = b.n[k] * (std::numbers::pi / 30);
        b.over[k] = b.Pe[k] > maxTorque(e, b.n[k]) * omega * (1 + 1e-9) ? 1.0 : 0.0;
        count += b.over[k];
    }
    return count;
}

//! Cable supply (grid → inverter → bus): no storage, the surplus is curtailed.
LPG_HOT_CLONES EngineSums gridPass(ColsB& b, const Stretch& S, const Model& M, const ColsA& a) {
    const double invEta = M.ideal ? 1.0 : 1 / kEtaGrid;
    double sGrid = 0, sInv = 0, sBus = 0, sCurt = 0, sRec = 0;
    LPG_IVDEP
    for (std::size_t k = 0; k < S.m; ++k) {
        const double w = S.w[k];
        const double Pin = a.shaft[k];
        const double busPos = Pin > 0 ? Pin : 0.0;
        const double curt = Pin < 0 ? -Pin : 0.0;
        const double grid = busPos * invEta;
        const double recovered = std::max(0.0, a.recovered[k] - curt);
        b.curt[k] = curt;
        b.recovered[k] = recovered;
        b.resB[k] = std::fabs(grid - Pin - (grid - busPos) - curt) /
                    std::max(std::fabs(grid) + std::fabs(Pin), 1.0);
        sGrid += grid * w;
        sInv += (grid - busPos) * w;
        sBus += busPos * w;
        sCurt += curt * w;
        sRec += recovered * w;
    }
    EngineSums r;
    r.grid = sGrid;
    r.invLoss = sInv;
    r.busPos = sBus;
    r.curt = sCurt;
    r.recovered = sRec;
    return r;
}

//! Engine seconds (1-s means for the NRTC export): the sums of each second j, in grid order.
void engineSeconds(Acc& acc, const ColsB& b, std::size_t m) {
    std::size_t k = 0;
    while (k < m) {
        const double j = b.j[k];
        const std::size_t end = static_cast<std::size_t>(
            std::upper_bound(b.j.begin() + k, b.j.begin() + m, j) - b.j.begin());
        double sp = 0, sn = 0;
        for (std::size_t i = k; i < end; ++i) {
            sp += b.Pe[i];
            sn += b.n[i];
        }
        acc.second(static_cast<std::size_t>(j), sp, sn, static_cast<double>(end - k));
        k = end;
    }
}

//! What the battery's stateless part adds over a pass [J].
struct BatterySums {
    double chem = 0, loss = 0, curt = 0, Pt = 0, recovered = 0, pos = 0, neg = 0, peak = 0;
};

//! The battery drive (§2.3) without its state: the charge limit (what the battery cannot take
//! is curtailed), the loss r_1C·P_t²/P_1C, the chemical power, the C-rate. They depend on the
//! bus power alone, so they run in parallel; storageBlock() integrates the state of energy.
//! `bus` receives the chemical power and the C-rate of each sample.
//! `Ch`: the columns only the channels need (terminal power, curtailed, recovered) too.
template <bool Ch>
[[gnu::always_inline]] inline BatterySums batteryBody(ColsB& b, const Stretch& S, const Model& M,
                                                      const ColsA& a, double* bus) {
    const double limit = -M.chem.c_charge * M.P_1C;
    const double r = M.P_1C > 0 ? M.chem.r_1C / M.P_1C : 0.0;
    const double invP1C = M.P_1C > 0 ? 1 / M.P_1C : 0.0;
    const double cPeakLimit =
        M.P_1C > 0 ? M.chem.c_peak * (1 + 1e-9) : std::numeric_limits<double>::infinity();
    const std::size_t m = S.m;
    const double* W = S.w.data();
    double sChem = 0, sLoss = 0, sCurt = 0, sPt = 0, sRec = 0, sPos = 0, sNeg = 0, nPeak = 0;
    LPG_IVDEP
    for (std::size_t k = 0; k < m; ++k) {
        const double w = W[k];
        const double P = a.shaft[k];
        const double curt = std::max(limit - P, 0.0);
        const double Pt = std::max(P, limit);
        const double loss = r * Pt * Pt;
        const double chem = Pt + loss;
        const double cr = std::fabs(Pt) * invP1C;
        const double recovered = std::max(0.0, a.recovered[k] - curt);
        const double peak = cr > cPeakLimit ? 1.0 : 0.0;
        if constexpr (Ch) {
            b.Pe[k] = Pt;
            b.curt[k] = curt;
            b.recovered[k] = recovered;
        }
        b.n[k] = cr;
        b.over[k] = peak;
        b.resB[k] =
            std::fabs(chem - P - (loss + curt)) / std::max(std::fabs(chem) + std::fabs(P), 1.0);
        bus[2 * k] = chem;
        bus[2 * k + 1] = cr;
        sChem += chem * w;
        sLoss += loss * w;
        sCurt += curt * w;
        sPt += Pt * w;
        sRec += recovered * w;
        sPos += std::max(Pt, 0.0) * w;
        sNeg += std::max(-Pt, 0.0) * w;
        nPeak += peak;
    }
    return {sChem, sLoss, sCurt, sPt, sRec, sPos, sNeg, nPeak};
}

LPG_HOT_CLONES BatterySums batteryPass(ColsB& b, const Stretch& S, const Model& M, const ColsA& a,
                                       double* bus, bool ch) {
    return ch ? batteryBody<true>(b, S, M, a, bus) : batteryBody<false>(b, S, M, a, bus);
}

struct Scratch {
    Stretch S;
    ColsA a;
    ColsB b;
};

//! Not inlined: the callers see a plain reference. A thread-local's address in PIC code is a
//! call (__tls_get_addr) that clobbers every vector register; propagated into the passes it
//! would be repeated in their loops, with every value spilled around it.
[[gnu::noipa]] Scratch& scratch() {
    thread_local Scratch s;
    return s;
}

void add(Acc& acc, int flow, double v) {
    if (flow >= 0)
        acc.flows[static_cast<std::size_t>(flow)] += v;
}

double& lossOf(Ledger& L, Loss l) {
    return L.loss[static_cast<std::size_t>(l)];
}

//! Writes x·scale into a channel (if the variant has it).
void put(std::span<double* const> ch, int chan, std::size_t off, const double* x, std::size_t m,
         double scale = 1) {
    if (chan < 0 || ch.empty())
        return;
    double* out = ch[static_cast<std::size_t>(chan)] + off;
    for (std::size_t k = 0; k < m; ++k)
        out[k] = x[k] * scale;
}

//! Widens [lo, hi) to the samples of x (m of them) that are not at rest (|x| ≥ the smallest
//! denormal, as in simd::countBelowAbs). Outside [lo, hi) an actuator at rest adds exactly
//! nothing to any column or sum, so its passes run over [lo, hi) only.
void widenActive(const double* x, std::size_t m, std::size_t& lo, std::size_t& hi) {
    const double tiny = std::numeric_limits<double>::denorm_min();
    const std::size_t rest = simd::countBelowAbs(x, m, tiny);
    if (rest == m)
        return;
    if (rest == 0) {
        lo = 0;
        hi = m;
        return;
    }
    auto on = [&](std::size_t k) { return std::fabs(x[k]) >= tiny; };
    std::size_t a = 0;
    while (a < lo && !on(a))
        ++a;
    lo = std::min(lo, a);
    std::size_t b = m;
    while (b > hi && !on(b - 1))
        --b;
    hi = std::max(hi, b);
}

//! Stage A of one pass: every port, the supply, the consumers; sums into acc.
void stageA(const Variant& v, Acc& acc, ColsA& c, const Stretch& S, std::size_t off,
            std::span<const PortSamples> samples, std::span<double* const> ch) {
    const Model& M = v.m;
    const Flows& fl = v.flows;
    Ledger& L = acc.L;
    const std::size_t m = S.m;
    clearPortSums(c, m, M.eh);
    double unitShaft = 0; // Σ of the units' shaft power (EH)
    auto col = [&](const double* x) { return x ? x + off : zeros().data(); };
    // An actuator at rest in the whole pass (no speed, power, demand or recoverable power)
    // adds nothing: skipped (in a work cycle most actuators wait most of the time).

    bool tractionOn = false, ptoOn = false;
    for (std::size_t i = 0; i < v.ports.size(); ++i) {
        const ActuatorPort& port = v.ports[i];
        const PortSamples& s = samples[i];
        const PortIds& d = fl.port[i];
        const int ehChannel = i < v.ix.eh.size() ? v.ix.eh[i] : -1;
        std::size_t lo = m, hi = 0; // the samples where the actuator works
        for (const double* x : {s.speed, s.power, s.demand, s.recoverable})
            if (x && (lo > 0 || hi < m)) // (once the whole pass, the rest need no look)
                widenActive(x + off, m, lo, hi);
        if (lo >= hi) {
            if (ehChannel >= 0 && !ch.empty())
                std::fill_n(ch[static_cast<std::size_t>(ehChannel)] + off, m, 0.0);
            continue;
        }
        const double* P = col(s.power);
        const double* D = col(s.demand);
        const double* R = col(s.recoverable);
        PortSums p;
        if (isHydraulic(port)) {
            const double etaA = port.kind == ActuatorKind::Rotary ? M.etaMot : M.etaCyl;
            if (!M.eh) {
                p = valvePort(c, S, lo, hi, areasOf(port), port.p_back, etaA, col(s.speed), P, D,
                              R);
                add(acc, d.supplied, p.a);
                add(acc, d.friction, p.b);
                add(acc, d.fillLoss, p.c);
                add(acc, d.meterout, p.d);
                lossOf(L, Loss::ActuatorFriction) += p.b;
                lossOf(L, Loss::Fill) += p.c;
                lossOf(L, Loss::MeterOut) += p.d;
            } else {
                const bool keep = ehChannel >= 0 && !ch.empty();
                p = ehPort(c, S, lo, hi, areasOf(port), etaA, M.units[i], M.unitPem[i], M.minus,
                           M.ideal, keep, col(s.speed), col(s.effort), P, D, R);
                if (keep) {
                    std::fill_n(c.port.begin(), lo, 0.0);
                    std::fill_n(c.port.begin() + static_cast<std::ptrdiff_t>(hi), m - hi, 0.0);
                    put(ch, ehChannel, off, c.port.data(), m);
                }
                unitShaft += p.f;
                add(acc, d.supplied, p.a);
                add(acc, d.friction, p.b);
                add(acc, d.toUnits, p.c);
                add(acc, fl.units, p.d);
                add(acc, fl.unitsBus, p.e);
                lossOf(L, Loss::ActuatorFriction) += p.b;
            }
        } else {
            const bool traction = port.kind == ActuatorKind::Traction;
            (traction ? tractionOn : ptoOn) = true;
            p = mechPort(c, S, lo, hi, traction, traction && M.bus, traction ? M.etaTr : M.etaPto,
                         P, D, R);
            add(acc, d.supplied, p.a);
            add(acc, d.transmission, p.b);
            add(acc, d.back, p.c);
            add(acc, d.brakes, p.d);
            lossOf(L, Loss::Transmission) += p.b;
            lossOf(L, Loss::Brakes) += p.d;
        }
        add(acc, d.work, p.work);
        add(acc, d.load, p.load);
    }

    SupplySums r;
    const SupplyConsts K(M);
    if (!M.eh) {
        valveSupply(c, S, K, r);
        add(acc, fl.pumpLoss, r.ploss);
        add(acc, fl.pumpValves, r.hyd);
        add(acc, fl.throttling, r.thr);
        add(acc, fl.bypass, r.byp);
        add(acc, fl.pumpEm, r.emPump);
        add(acc, fl.pump, r.pumpIn);
        lossOf(L, Loss::Pump) += r.ploss;
        lossOf(L, Loss::Throttling) += r.thr;
        lossOf(L, Loss::BypassBleed) += r.byp;
        lossOf(L, Loss::EMachine) += r.emPump;
        L.pump_hydraulic += r.hyd;
        L.pump_shaft += r.pumpShaft;
    }
    consumers(c, S, K, tractionOn || ptoOn, r);
    r.unitShaft = unitShaft;
    if (M.eh) {
        add(acc, fl.unitsLoss, r.unitLoss);
        add(acc, fl.unitsEm, r.emUnits);
        lossOf(L, Loss::Pump) += r.unitLoss;
        lossOf(L, Loss::EMachine) += r.emUnits;
        L.pump_shaft += r.unitShaft;
    }
    const double aux = M.P_aux * r.time;
    add(acc, fl.aux, aux);
    L.aux += aux;
    L.work += r.work;
    L.recoverable += r.rec;
    L.standby += r.standby;
    acc.shaftSum += r.shaftSum;
    L.traction += r.tr;
    L.pto += r.pto;
    if (M.bus) {
        add(acc, fl.tractionEm, r.emTr);
        add(acc, fl.traction, r.trPos);
        add(acc, fl.tractionBus, r.trNeg);
        add(acc, fl.ptoEm, r.emPto);
        add(acc, fl.pto, r.ptoEl);
        lossOf(L, Loss::EMachine) += r.emTr + r.emPto;
    } else {
        add(acc, fl.traction, r.tr);
        add(acc, fl.pto, r.pto);
    }
    acc.residualA = std::max(acc.residualA, maxOf(c.resA.data(), m));
    if (!M.fuelDrive) {
        L.prime_mover += r.shaft;
        acc.peakPm = std::max(acc.peakPm, maxOf(c.shaft.data(), m));
    }
    hits(acc.flow, r.over, c.over, c.overV, S.t, m);
    hits(acc.saturated, r.sat, c.sat, c.satV, S.t, m);
    hits(acc.emOver, r.emOver, c.emOver, c.shaft, S.t, m);

    if (ch.empty())
        return;
    const OutIndex& ix = v.ix;
    if (!M.eh) {
        put(ch, ix.pump_pressure, off, c.pp.data(), m);
        put(ch, ix.pump_flow, off, c.Qp.data(), m);
        put(ch, ix.pump_shaft, off, c.pumpShaft.data(), m);
        put(ch, ix.throttling, off, c.thr.data(), m);
        put(ch, ix.bypass, off, c.byp.data(), m);
        put(ch, ix.pump_loss, off, c.ploss.data(), m);
        put(ch, ix.meterout, off, c.meterout.data(), m);
    } else {
        put(ch, ix.pump_loss, off, c.unitLoss.data(), m);
    }
    put(ch, ix.em_loss, off, c.emA.data(), m);
    if (ix.aux >= 0)
        std::fill_n(ch[static_cast<std::size_t>(ix.aux)] + off, m, M.P_aux);
    if (!M.fuelDrive)
        put(ch, ix.prime_mover, off, c.shaft.data(), m);
    put(ch, ix.bus, off, c.shaft.data(), m);
}

//! Stage B of one pass for the drives without a state.
void stageB(const Variant& v, Acc& acc, const ColsA& a, ColsB& b, const Stretch& S, std::size_t off,
            std::span<double* const> ch) {
    const Model& M = v.m;
    const Flows& fl = v.flows;
    Ledger& L = acc.L;
    const std::size_t m = S.m;
    const OutIndex& ix = v.ix;
    if (M.c.drive == Drive::Grid) {
        const EngineSums r = gridPass(b, S, M, a);
        L.carrier += r.grid;
        L.grid += r.grid;
        lossOf(L, Loss::Inverter) += r.invLoss;
        lossOf(L, Loss::Curtailed) += r.curt;
        L.recovered += r.recovered;
        add(acc, fl.grid, r.grid);
        add(acc, fl.inverterLoss, r.invLoss);
        add(acc, fl.inverterBus, r.busPos);
        add(acc, fl.busCurtailed, r.curt);
        acc.residualB = std::max(acc.residualB, maxOf(b.resB.data(), m));
        put(ch, ix.recovered, off, b.recovered.data(), m);
        put(ch, ix.curtailed, off, b.curt.data(), m);
        return;
    }
    const EngineSums r = enginePass(b, S, M, a, !ch.empty());
    L.carrier += r.Pf;
    (M.c.drive == Drive::H2Engine ? L.h2_kg : L.fuel_kg) += r.Pf / M.fuel.LHV_J_kg;
    lossOf(L, Loss::Engine) += r.engLoss;
    lossOf(L, Loss::Curtailed) += r.curt;
    lossOf(L, Loss::EMachine) += r.genLoss;
    L.recovered += r.recovered;
    L.prime_mover += r.Pe;
    acc.peakPm = std::max(acc.peakPm, maxOf(b.Pe.data(), m));
    add(acc, fl.fuel, r.Pf);
    add(acc, fl.engineLoss, r.engLoss);
    add(acc, fl.engineShaft, r.pePos);
    add(acc, fl.shaftEngine, r.eNeg);
    add(acc, fl.shaftCurtailed, r.curtE);
    add(acc, fl.busCurtailed, r.curtBus);
    add(acc, fl.genLoss, r.genLoss);
    add(acc, fl.shaftBus, r.busPos);
    acc.residualB = std::max(acc.residualB, maxOf(b.resB.data(), m));
    hits(acc.overload, lugCheck(b, m, M), b.over, b.Pe, S.t, m);
    engineSeconds(acc, b, m);
    if (ch.empty())
        return;
    const double invLHV = 1 / M.fuel.LHV_J_kg;
    const double lps = M.fuel.rho_kg_l > 0 ? invLHV / M.fuel.rho_kg_l : 0.0;
    put(ch, ix.prime_mover, off, b.Pe.data(), m);
    put(ch, ix.engine_speed, off, b.n.data(), m);
    put(ch, ix.engine_torque, off, b.torque.data(), m);
    put(ch, ix.fuel_g_s, off, b.Pf.data(), m, invLHV);
    put(ch, ix.fuel_l_h, off, b.Pf.data(), m, lps * kHour);
    put(ch, ix.co2_g_s, off, b.Pf.data(), m, lps * M.fuel.co2_fossil_kg_l);
    if (M.c.drive == Drive::H2Engine)
        put(ch, ix.h2, off, b.Pf.data(), m, invLHV);
    put(ch, ix.recovered, off, b.recovered.data(), m);
    put(ch, ix.curtailed, off, b.curt.data(), m);
    if (ix.em_loss >= 0) {
        double* out = ch[static_cast<std::size_t>(ix.em_loss)] + off;
        for (std::size_t k = 0; k < m; ++k)
            out[k] += b.genLoss[k];
    }
}

//! Stage B of one pass for the battery drive: all but the state of energy.
void batteryB(const Variant& v, Acc& acc, const ColsA& a, ColsB& b, const Stretch& S,
              std::size_t off, std::span<double* const> ch, double* bus) {
    const Flows& fl = v.flows;
    Ledger& L = acc.L;
    const std::size_t m = S.m;
    const BatterySums r = batteryPass(b, S, v.m, a, bus, !ch.empty());
    L.carrier += r.chem;
    L.battery_terminal += r.Pt;
    L.battery_chemical += r.chem;
    L.recovered += r.recovered;
    lossOf(L, Loss::Battery) += r.loss;
    lossOf(L, Loss::Curtailed) += r.curt;
    add(acc, fl.batteryLoss, r.loss);
    add(acc, fl.batteryBus, r.pos);
    add(acc, fl.busBattery, r.neg);
    add(acc, fl.busCurtailed, r.curt);
    acc.residualB = std::max(acc.residualB, maxOf(b.resB.data(), m));
    hits(acc.cPeak, r.peak, b.over, b.n, S.t, m);
    const OutIndex& ix = v.ix;
    put(ch, ix.battery, off, b.Pe.data(), m);
    put(ch, ix.c_rate, off, b.n.data(), m);
    put(ch, ix.recovered, off, b.recovered.data(), m);
    put(ch, ix.curtailed, off, b.curt.data(), m);
}

std::span<double* const> channelsOrNone(const Variant& v, std::span<double* const> channels) {
    return !channels.empty() && channels.size() >= v.specs.size() ? channels
                                                                  : std::span<double* const>{};
}

struct Cols {
    Stretch S;
    Col Pt, soc, cr, fc, h2, curt, recovered, resB;
};

//! storageBlock()'s columns (not inlined: see scratch()).
[[gnu::noipa]] Cols& storageScratch() {
    thread_local Cols s;
    return s;
}

//! The battery's state over m samples (chemical power and C-rate in b, 2 per sample): the same
//! operations in the same order as Storage::rate(), on locals (registers), in a function of
//! its own (noipa: no thread-local address propagated into the loop, whose access in PIC code
//! is a call that spills every register). Returns the samples with SoC < 0.
struct SocState {
    double E, socMin, peakC, wSum, c60;
    std::size_t at;
};
[[gnu::noipa]] double socPass(SocState& z, const double* b, std::size_t m, double dt, double invE,
                              double invW, double* win, std::size_t W, double* socOut) {
    double E = z.E, socMin = z.socMin, peakC = z.peakC, wSum = z.wSum, c60 = z.c60;
    std::size_t at = z.at;
    double nEmpty = 0;
    for (std::size_t k = 0; k < m; ++k) {
        const double cr = b[2 * k + 1];
        E -= b[2 * k] * dt;
        const double soc = E * invE;
        socOut[k] = soc;
        socMin = std::min(socMin, soc);
        peakC = std::max(peakC, cr);
        wSum += cr - win[at];
        win[at] = cr;
        at = at + 1 == W ? 0 : at + 1;
        c60 = std::max(c60, wSum * invW);
        nEmpty += soc < 0 ? 1.0 : 0.0;
    }
    z = {E, socMin, peakC, wSum, c60, at};
    return nEmpty;
}

} // namespace

void evaluateBlock(const Variant& v, Acc& acc, std::size_t k0, std::size_t n,
                   std::span<const PortSamples> ports, const double* time,
                   std::span<double* const> channels, double* bus) {
    Scratch& s = scratch();
    const std::span<double* const> ch = channelsOrNone(v, channels);
    for (std::size_t off = 0; off < n; off += kSub) {
        const std::size_t m = std::min(kSub, n - off);
        stretchOf(s.S, v, time, off, k0 + off, m);
        stageA(v, acc, s.a, s.S, off, ports, ch);
        if (v.m.c.drive == Drive::Battery) {
            batteryB(v, acc, s.a, s.b, s.S, off, ch, bus + 2 * off);
            continue;
        }
        if (v.m.storage) {
            // The fuel cell and its buffer follow in grid order (storageBlock()).
            for (std::size_t k = 0; k < m; ++k) {
                bus[2 * (off + k)] = s.a.shaft[k];
                bus[2 * (off + k) + 1] = s.a.recovered[k];
            }
            continue;
        }
        stageB(v, acc, s.a, s.b, s.S, off, ch);
    }
}

void storageBlock(const Variant& v, Acc& acc, Storage& st, std::size_t k0, std::size_t n,
                  const double* bus, const double* time, std::span<double* const> channels) {
    const Model& M = v.m;
    const PowertrainConfig& c = M.c;
    const Flows& fl = v.flows;
    Ledger& L = acc.L;
    Cols& s = storageScratch();
    const std::span<double* const> ch = channelsOrNone(v, channels);
    const bool fuelCell = c.drive == Drive::FuelCell;
    const double dt = v.dt;
    if (!st.started) {
        st.started = true;
        const double soc0 = fuelCell ? c.fuel_cell.soc_ref : c.battery.soc0;
        st.E = soc0 * M.E_nom;
        st.lpf = M.meanBus;
        st.fcPrev = std::clamp(M.meanBus, 0.05 * M.P_fc, M.P_fc);
        st.socMin = soc0;
        st.window.assign(std::max<std::size_t>(1, static_cast<std::size_t>(60 / dt + 0.5)), 0.0);
        st.head.reserve(st.window.size());
    }
    const double invE = M.E_nom > 0 ? 1 / M.E_nom : 0.0;
    const double invW = 1 / static_cast<double>(st.window.size());
    if (!fuelCell) {
        // The battery: evaluateBlock() left the chemical power and the C-rate; the state of
        // energy, its minimum and the 60-s mean C-rate follow the samples in order.
        const bool canEmpty = M.E_nom > 0;
        const std::size_t W = st.window.size();
        SocState z{st.E, st.socMin, st.peakC, st.windowSum, st.c60, st.windowAt};
        for (std::size_t off = 0; off < n; off += kSub) {
            const std::size_t m = std::min(kSub, n - off);
            const double* b = bus + 2 * off;
            for (std::size_t k = 0; k < m && st.head.size() < W; ++k)
                st.head.push_back(b[2 * k + 1]);
            const double nEmpty =
                socPass(z, b, m, dt, invE, invW, st.window.data(), W, s.soc.data()) *
                (canEmpty ? 1.0 : 0.0);
            if (nEmpty > 0) {
                stretchOf(s.S, v, time, off, k0 + off, m);
                for (std::size_t k = 0; k < m; ++k)
                    if (s.soc[k] < 0)
                        acc.empty.hit(s.S.t[k], s.soc[k]);
            }
            put(ch, v.ix.soc, off, s.soc.data(), m);
        }
        st.E = z.E;
        st.socMin = z.socMin;
        st.peakC = z.peakC;
        st.windowSum = z.wSum;
        st.c60 = z.c60;
        st.windowAt = z.at;
        if (k0 + n == v.N)
            st.closeWindow(v.N, invW);
        return;
    }
    const double limit = -M.chem.c_charge * M.P_1C; // what the battery cannot take is curtailed
    const double r = M.P_1C > 0 ? M.chem.r_1C / M.P_1C : 0.0;
    const double invP1C = M.P_1C > 0 ? 1 / M.P_1C : 0.0;
    const double cPeakLimit =
        M.P_1C > 0 ? M.chem.c_peak * (1 + 1e-9) : std::numeric_limits<double>::infinity();
    const bool canEmpty = M.E_nom > 0;
    const double alpha = dt / (c.fuel_cell.tau_s + dt);
    const double ramp = 0.1 * M.P_fc * dt;
    const double invPfc = M.P_fc > 0 ? 1 / M.P_fc : 0.0;
    const double Pmin = 0.05 * M.P_fc;
    for (std::size_t off = 0; off < n; off += kSub) {
        const std::size_t m = std::min(kSub, n - off);
        stretchOf(s.S, v, time, off, k0 + off, m);
        const double* b = bus + 2 * off;
        double sChem = 0, sLoss = 0, sCurt = 0, sH2 = 0, sFc = 0, sPt = 0, sRec = 0, sPos = 0,
               sNeg = 0, nPeak = 0, nEmpty = 0;
        for (std::size_t k = 0; k < m; ++k) {
            const double w = s.S.w[k];
            const double P = b[2 * k];
            double Pt = P, fc = 0, Ph2 = 0;
            if (fuelCell) {
                // §2.4: P_FC = clamp(LPF(P_bus) + K_soc·(SoC_ref − SoC)·P_1C, P_min, P_FC,r),
                // ramp ≤ 0.1·P_FC,r per second.
                st.lpf += (P - st.lpf) * alpha;
                const double soc = st.E * invE;
                double cmd = st.lpf + c.fuel_cell.K_soc * (c.fuel_cell.soc_ref - soc) * M.P_1C;
                cmd = std::clamp(cmd, Pmin, M.P_fc);
                cmd = std::clamp(cmd, st.fcPrev - ramp, st.fcPrev + ramp);
                st.fcPrev = cmd;
                fc = cmd;
                Ph2 = M.ideal ? cmd : cmd / fuelCellEfficiency(cmd * invPfc);
                Pt = P - cmd;
            }
            const double curt = Pt < limit ? limit - Pt : 0.0;
            Pt = Pt < limit ? limit : Pt;
            const double loss = r * Pt * Pt;
            const double chem = Pt + loss;
            st.E -= chem * dt;
            const double soc = st.E * invE;
            const double cr = std::fabs(Pt) * invP1C;
            st.socMin = std::min(st.socMin, soc);
            st.peakC = std::max(st.peakC, cr);
            st.rate(cr, invW); // the 60-s mean C-rate
            const double carrier = Ph2 + chem;
            const double lossB = (Ph2 - fc) + loss + curt;
            const double recovered = std::max(0.0, b[2 * k + 1] - curt);
            s.Pt[k] = Pt;
            s.soc[k] = soc;
            s.cr[k] = cr;
            s.fc[k] = fc;
            s.h2[k] = Ph2;
            s.curt[k] = curt;
            s.recovered[k] = recovered;
            s.resB[k] =
                std::fabs(carrier - P - lossB) / std::max(std::fabs(carrier) + std::fabs(P), 1.0);
            sChem += chem * w;
            sLoss += loss * w;
            sCurt += curt * w;
            sH2 += Ph2 * w;
            sFc += fc * w;
            sPt += Pt * w;
            sRec += recovered * w;
            sPos += (Pt >= 0 ? Pt : 0.0) * w;
            sNeg += (Pt < 0 ? -Pt : 0.0) * w;
            nPeak += cr > cPeakLimit ? 1.0 : 0.0;
            nEmpty += canEmpty && soc < 0 ? 1.0 : 0.0;
        }
        L.carrier += sChem + sH2;
        L.battery_terminal += sPt;
        L.battery_chemical += sChem;
        L.h2_kg += sH2 / kH2LHV;
        L.fc_out += sFc;
        L.recovered += sRec;
        lossOf(L, Loss::Battery) += sLoss;
        lossOf(L, Loss::Curtailed) += sCurt;
        lossOf(L, Loss::FuelCell) += sH2 - sFc;
        add(acc, fl.batteryLoss, sLoss);
        add(acc, fl.batteryBus, sPos);
        add(acc, fl.busBattery, sNeg);
        add(acc, fl.busCurtailed, sCurt);
        add(acc, fl.h2, sH2);
        add(acc, fl.fcLoss, sH2 - sFc);
        add(acc, fl.fcBus, sFc);
        acc.residualB = std::max(acc.residualB, maxOf(s.resB.data(), m));
        if (nPeak > 0)
            for (std::size_t k = 0; k < m; ++k)
                if (s.cr[k] > cPeakLimit)
                    acc.cPeak.hit(s.S.t[k], s.cr[k]);
        if (nEmpty > 0)
            for (std::size_t k = 0; k < m; ++k)
                if (s.soc[k] < 0)
                    acc.empty.hit(s.S.t[k], s.soc[k]);
        if (ch.empty())
            continue;
        const OutIndex& ix = v.ix;
        put(ch, ix.battery, off, s.Pt.data(), m);
        put(ch, ix.soc, off, s.soc.data(), m);
        put(ch, ix.c_rate, off, s.cr.data(), m);
        put(ch, ix.fc, off, s.fc.data(), m);
        put(ch, ix.h2, off, s.h2.data(), m, 1 / kH2LHV);
        put(ch, ix.recovered, off, s.recovered.data(), m);
        put(ch, ix.curtailed, off, s.curt.data(), m);
    }
    if (k0 + n == v.N)
        st.closeWindow(v.N, invW);
}

} // namespace lpg::pt::detail
