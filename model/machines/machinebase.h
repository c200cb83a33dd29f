#pragma once

// MachineBase<Derived, Params>: implements the generic parameter access of Machine from a
// table that binds each ParamSpec to one member of the machine's typed parameter struct.

#include "machines/machine.h"

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace lpg {

template <class P>
struct ParamBinding {
    ParamSpec spec;
    double& (*number)(P&) = nullptr;                   //!< Number parameters
    std::string (*getChoice)(const P&) = nullptr;      //!< Choice parameters
    void (*setChoice)(P&, std::string_view) = nullptr; //!< Choice parameters
    std::vector<Box>& (*boxes)(P&) = nullptr;          //!< Boxes parameters
};

//! The parameters every DOF has, after the machine's own: "a_max.<id>" for each DOF, then
//! "default_pose.<id>" for each (one set of ranges, units from the DOF's kind).
std::vector<ParamSpec> dofParameterSpecs(std::span<const DofInfo> dofs);

//! `Derived` provides `static const std::vector<ParamBinding<P>>& bindings()` and implements
//! the rest of Machine (type, DOFs, tasks, mechanics). The DOF parameters of
//! dofParameterSpecs() follow the bound ones; their values live in Machine.
template <class Derived, class P>
class MachineBase : public Machine {
public:
    explicit MachineBase(const MachineType& type)
        : type_(&type) {}

    P params; //!< the typed parameter values (every P has `operating_mass` [kg])

    const MachineType& type() const override { return *type_; }
    double operatingMass() const override { return params.operating_mass; }

    std::unique_ptr<Machine> clone() const override {
        return std::make_unique<Derived>(static_cast<const Derived&>(*this));
    }

    std::span<const ParamSpec> parameterSpecs() const override {
        static const std::vector<ParamSpec> specs = [this] {
            std::vector<ParamSpec> s;
            for (const auto& b : Derived::bindings())
                s.push_back(b.spec);
            for (ParamSpec& d : dofParameterSpecs(dofs()))
                s.push_back(std::move(d));
            return s;
        }();
        return specs;
    }

    double number(std::size_t i) const override {
        if (double* v = const_cast<MachineBase*>(this)->dofSlot(i))
            return *v;
        const auto& b = Derived::bindings().at(i);
        return b.number ? b.number(const_cast<P&>(params)) : 0.0;
    }
    void setNumber(std::size_t i, double v) override {
        if (double* slot = dofSlot(i)) {
            *slot = v;
            return;
        }
        const auto& b = Derived::bindings().at(i);
        if (b.number)
            b.number(params) = v;
    }
    std::string choice(std::size_t i) const override {
        const auto& b = Derived::bindings().at(i);
        return b.getChoice ? b.getChoice(params) : std::string();
    }
    void setChoice(std::size_t i, std::string_view v) override {
        const auto& b = Derived::bindings().at(i);
        if (b.setChoice)
            b.setChoice(params, v);
    }
    std::vector<Box> boxes(std::size_t i) const override {
        const auto& b = Derived::bindings().at(i);
        return b.boxes ? b.boxes(const_cast<P&>(params)) : std::vector<Box>{};
    }
    void setBoxes(std::size_t i, std::vector<Box> v) override {
        const auto& b = Derived::bindings().at(i);
        if (b.boxes)
            b.boxes(params) = std::move(v);
    }

private:
    const MachineType* type_;

    //! The storage of parameter i if it is a DOF parameter, else nullptr.
    double* dofSlot(std::size_t i) {
        const std::size_t bound = Derived::bindings().size();
        if (i < bound)
            return nullptr;
        const std::size_t n = dofs().size();
        const std::size_t g = i - bound;
        if (g >= 2 * n)
            throw std::out_of_range("parameter index");
        accel_limit_.resize(n, 0.0);
        default_pose_.resize(n, 0.0);
        return g < n ? &accel_limit_[g] : &default_pose_[g - n];
    }
};

//! What every machine type class declares (its parameter table, DOFs, tasks, channels,
//! mechanics, drawing, cross-parameter checks and actuator ports); write it first in the class.
#define LPG_MACHINE_DECLARATIONS(P)                                                                \
public:                                                                                            \
    using MachineBase::MachineBase;                                                                \
    static const std::vector<::lpg::ParamBinding<P>>& bindings();                                  \
    std::span<const ::lpg::DofInfo> dofs() const override;                                         \
    std::span<const ::lpg::TaskKind> taskKinds() const override;                                   \
    std::vector<::lpg::ChannelSpec> channels() const override;                                     \
    std::unique_ptr<::lpg::MachineEvaluator> prepare(const ::lpg::Plan& plan) const override;      \
    ::lpg::PoseDrawing poseDrawing(std::span<const double> q, double payload_kg) const override;   \
                                                                                                   \
protected:                                                                                         \
    void validateExtra(::lpg::Messages& out) const override;                                       \
    std::vector<::lpg::ActuatorPort> actuatorPorts() const override;                               \
                                                                                                   \
public:

//! Binds a Number parameter: LPG_NUMBER(Params, boom_cylinder.l_AB, specExpression).
#define LPG_NUMBER(P, member, ...)                                                                 \
    ::lpg::ParamBinding<P> {                                                                       \
        __VA_ARGS__, [](P& p) -> double& { return p.member; }                                      \
    }

//! Helpers that build the common kinds of ParamSpec.
namespace spec {
ParamSpec length(std::string_view key, std::string_view group, std::string_view label,
                 std::string_view symbol, std::string_view help);
ParamSpec coordinate(std::string_view key, std::string_view group, std::string_view label,
                     std::string_view symbol, std::string_view help);
ParamSpec mass(std::string_view key, std::string_view group, std::string_view label,
               std::string_view symbol, std::string_view help);
ParamSpec count(std::string_view key, std::string_view group, std::string_view label,
                std::string_view help);
ParamSpec diameter(std::string_view key, std::string_view group, std::string_view label,
                   std::string_view symbol, std::string_view help);
ParamSpec number(std::string_view key, std::string_view group, std::string_view label,
                 std::string_view symbol, std::string_view unit, double min, double max,
                 bool minOpen, ScaleLaw law, std::string_view help);
ParamSpec choice(std::string_view key, std::string_view group, std::string_view label,
                 std::vector<std::string_view> choices, std::string_view help);
ParamSpec boxes(std::string_view key, std::string_view group, std::string_view label,
                std::string_view help);
} // namespace spec

} // namespace lpg
