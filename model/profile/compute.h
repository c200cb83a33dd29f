#pragma once

// The computation: validate → schedule → sample → mechanics → totals, in blocks of samples so
// the same code fills a full in-memory profile, streams a CSV, or only accumulates a summary.

#include "core/messages.h"
#include "plan/plan.h"
#include "powertrain/powertrain.h"
#include "profile/profile.h"
#include "profile/summary.h"
#include "schedule/scheduler.h"

#include <memory>
#include <vector>

namespace lpg {

//! Receives the evaluated blocks in grid order.
class BlockSink {
public:
    virtual ~BlockSink() = default;
    //! Called once before the first block.
    virtual void begin(const ChannelLayout& layout, const Schedule& schedule) {
        (void)layout, (void)schedule;
    }
    //! `columns[c]` points at `n` SI values of channel c for samples k0 … k0+n−1.
    virtual void consume(std::size_t k0, std::size_t n,
                         const std::vector<const double*>& columns) = 0;

    //! True if the sink wants prepare(): thread-safe work on a block (formatting) that runs in
    //! parallel before the block is handed, in order, to consumePrepared().
    virtual bool prepares() const { return false; }
    virtual std::shared_ptr<void> prepare(std::size_t k0, std::size_t n,
                                          const std::vector<const double*>& columns) const {
        (void)k0, (void)n, (void)columns;
        return nullptr;
    }
    virtual void consumePrepared(std::size_t k0, std::size_t n,
                                 const std::vector<const double*>& columns,
                                 std::shared_ptr<void> prepared) {
        (void)prepared;
        consume(k0, n, columns);
    }
};

//! Samples per block when only the summary is wanted: every channel of a block stays in the
//! core's L1/L2 cache (43 channels × 256 × 8 B = 88 kB).
inline constexpr std::size_t kSummaryBlockSize = 256;
//! Samples per work item of the summary-only computation (consecutive blocks of one thread).
inline constexpr std::size_t kSummaryChunkSamples = 32768;

struct ComputeOptions {
    ScheduleOptions schedule;   //!< --dt / --repeat overrides
    bool keep_profile = true;   //!< keep every channel in memory (GUI, tests)
    unsigned threads = 0;       //!< worker threads, 0 = all cores
    std::size_t block_size = 0; //!< samples per block, 0 = automatic
    Profile* recycle = nullptr; //!< a previous profile whose column memory may be reused
    //! Powertrain variants evaluated on the same mechanics (powertrain.md); the first one's
    //! §3.1 channels are appended to the profile. Empty: actuator level only.
    std::vector<pt::PowertrainConfig> powertrains;
    //! Summary only (no profile, no sink): if set, receives the total demand of every sample
    //! [W] (the ensembles' load-duration curves and bands); resized to the sample count.
    std::vector<double>* total_demand = nullptr;
};

struct Computation {
    Messages messages; //!< validation, schedule and plan-check messages, in that order
    Schedule schedule; //!< empty if validation failed
    Profile profile;   //!< columns empty unless keep_profile (and no errors)
    Summary summary;   //!< per actuator, per task, per plan
    std::vector<pt::VariantResult> powertrain; //!< one per ComputeOptions::powertrains entry
    bool evaluated = false; //!< the mechanics ran (no validation or schedule errors)
    bool ok() const { return !messages.hasErrors(); }
};

//! Runs the whole computation. With a sink, every block is handed to it in order.
Computation compute(const Plan& plan, const ComputeOptions& options = {},
                    BlockSink* sink = nullptr);

class MachineEvaluator;
struct EvalEvent;

//! Evaluates one block of samples into `columns` (one pointer per layout channel). The
//! cumulative energy starts at 0 in each block; compute() adds the running offset.
void evaluateBlock(const MachineEvaluator& machine, const Schedule& schedule,
                   const ChannelLayout& layout, std::size_t k0, std::size_t n,
                   const std::vector<double*>& columns, std::vector<EvalEvent>* events = nullptr,
                   bool cumulativeEnergy = true);

} // namespace lpg
