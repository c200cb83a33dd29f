#pragma once

#include <optional>
#include <string>
#include <vector>

namespace lpg {

enum class Severity {
    Info,       //!< a fact worth knowing (a derived ramp)
    Adjustment, //!< LPG changed a set value to make the task feasible
    Warning,    //!< the plan runs, but probably not as intended
    Error       //!< the plan cannot be computed
};

//! One plan-check message. `text` is complete and human-readable; the other members let the
//! GUI select the task or time the message is about.
struct Message {
    Severity severity = Severity::Error;
    std::string text;             //!< e.g. task 4 (rotate): "ramp %" must be in (0, 0.5], got 0.7
    int task = -1;                //!< 0-based index into task_list, -1 = the plan as a whole
    std::string field;            //!< offending key ("ramp %", "machine.L_boom"), may be empty
    std::optional<double> time_s; //!< time the message refers to [s]
    std::string code;             //!< stable identifier for scripts, e.g. "motion.extend"
};

//! An ordered list of messages with helpers.
class Messages {
public:
    void add(Message m) { items_.push_back(std::move(m)); }
    void append(const Messages& other);
    const std::vector<Message>& items() const { return items_; }
    bool hasErrors() const;
    std::size_t count(Severity s) const;
    bool empty() const { return items_.empty(); }

private:
    std::vector<Message> items_;
};

//! "error", "warning", "adjusted", "info" — translated.
std::string severityName(Severity s);

//! Prefix "task 4 (rotate)" for a task message — translated. `index` is 0-based.
std::string taskLabel(int index, const std::string& taskName);

} // namespace lpg
