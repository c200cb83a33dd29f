#include "compute.h"

#include "core/memory.h"
#include "core/numberformat.h"
#include "core/parallel.h"
#include "core/text.h"
#include "machines/machine.h"
#include "plan/planvalidator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <set>

namespace lpg {

namespace {

//! Warns where a paper context angle (boom_fin_ang, ang_arm …) disagrees with the tracked pose.
void checkContextAngles(const Plan& plan, const Schedule& s, Messages& out) {
    const Machine& m = *plan.machine.machine;
    const auto keys = m.contextKeys();
    if (keys.empty())
        return;
    for (std::size_t i = 0; i < plan.tasks.size(); ++i) {
        const Task& t = plan.tasks[i];
        for (const TaskParam& e : t.extra) {
            const ContextKey* key = nullptr;
            for (const ContextKey& k : keys)
                if (k.key == e.key)
                    key = &k;
            const double* value = std::get_if<double>(&e.value);
            if (!key || !value)
                continue;
            const DofTimeline& tl = s.timelines[static_cast<std::size_t>(key->dof)];
            const ScheduledTask& st = s.tasks[i];
            const double a = st.first_start_s;
            const double b = st.last_end_s;
            // The tracked value is piecewise monotone: its extremes in [a, b] lie at a, b or at
            // segment boundaries inside.
            std::vector<double> times{a, b};
            for (const Segment& seg : tl.segments) {
                if (seg.start_s > b)
                    break;
                if (seg.start_s >= a)
                    times.push_back(seg.start_s);
                if (seg.end_s >= a && seg.end_s <= b)
                    times.push_back(seg.end_s);
            }
            double worst = 0;
            double worstValue = *value;
            double worstTime = a;
            for (double tt : times) {
                const double q = tl.valueAt(tt);
                if (std::fabs(q - *value) > worst) {
                    worst = std::fabs(q - *value);
                    worstValue = q;
                    worstTime = tt;
                }
            }
            if (worst > 0.5) {
                const DofInfo& dof = m.dofs()[static_cast<std::size_t>(key->dof)];
                out.add(
                    {Severity::Warning,
                     taskLabel(static_cast<int>(i), t.name) + ": " +
                         substitute(translate("Check",
                                              "\"%1\" says the %2 is at %3 %4, but it is at %5 %4 "
                                              "(t = %6 s); LPG uses the tracked pose"),
                                    {e.key, dof.id, formatRounded(*value), dofUnit(dof.kind),
                                     formatRounded(worstValue), formatRounded(worstTime)}),
                     static_cast<int>(i), e.key, worstTime, "check.context"});
            }
        }
    }
}

} // namespace

void evaluateBlock(const MachineEvaluator& machine, const Schedule& s, const ChannelLayout& layout,
                   std::size_t k0, std::size_t n, const std::vector<double*>& cols,
                   std::vector<EvalEvent>* events, bool cumulativeEnergy) {
    double* time = cols[layout.time];
    for (std::size_t i = 0; i < n; ++i)
        time[i] = static_cast<double>(k0 + i) * s.dt;
    // Per-thread block whose pointer lists keep their memory (no allocation per block).
    thread_local SampleBlock block;
    block.q.clear();
    block.qd.clear();
    block.qdd.clear();
    block.dof_task.clear();
    block.dof_last_task.clear();
    block.out.clear();
    block.first = k0;
    block.size = n;
    block.dt = s.dt;
    block.time = time;
    block.events = events;
    // Per-thread scratch for the governing-task indices (no allocation per block).
    thread_local std::vector<std::int32_t> taskScratch;
    taskScratch.resize(2 * s.timelines.size() * n);
    for (std::size_t d = 0; d < s.timelines.size(); ++d) {
        std::int32_t* tasks = taskScratch.data() + 2 * d * n;
        std::int32_t* last = tasks + n;
        double* q = cols[layout.first_dof + 3 * d];
        double* qd = cols[layout.first_dof + 3 * d + 1];
        double* qdd = cols[layout.first_dof + 3 * d + 2];
        s.timelines[d].sample(k0, n, s.dt, q, qd, qdd, tasks, last);
        block.q.push_back(q);
        block.qd.push_back(qd);
        block.qdd.push_back(qdd);
        block.dof_task.push_back(tasks);
        block.dof_last_task.push_back(last);
    }
    block.payload = cols[layout.payload];
    s.payload.sample(k0, n, s.dt, block.payload);
    for (std::size_t c = 0; c < layout.machine_count; ++c)
        block.out.push_back(cols[layout.first_machine + c]);
    machine.evaluate(block);
    if (!layout.hasTotals())
        return;
    double* dem = cols[layout.total_demand];
    double* rec = cols[layout.total_recoverable];
    std::fill(dem, dem + n, 0.0);
    std::fill(rec, rec + n, 0.0);
    for (std::size_t c : layout.demands) {
        const double* p = cols[c];
        for (std::size_t i = 0; i < n; ++i)
            dem[i] += p[i];
    }
    for (std::size_t c : layout.recoverables) {
        const double* p = cols[c];
        for (std::size_t i = 0; i < n; ++i)
            rec[i] += p[i];
    }
    if (!cumulativeEnergy)
        return;
    double* e = cols[layout.energy];
    e[0] = 0;
    const double h = 0.5 * s.dt;
    for (std::size_t i = 1; i < n; ++i)
        e[i] = e[i - 1] + h * (dem[i - 1] + dem[i]);
}

namespace {

//! Merges the events of one block into the running list (first occurrence, total count).
void mergeEvents(std::vector<EvalEvent>& all, const std::vector<EvalEvent>& block) {
    for (const EvalEvent& e : block) {
        auto it = std::find_if(all.begin(), all.end(), [&](const EvalEvent& x) {
            return x.code == e.code && x.actuator == e.actuator;
        });
        if (it == all.end())
            all.push_back(e);
        else
            it->count += e.count;
    }
}

void eventsToMessages(const std::vector<EvalEvent>& events, const Plan& plan, const Schedule& s,
                      Messages& out) {
    for (const EvalEvent& e : events) {
        // The later-starting task governs an instant where one ends and the next starts (§3).
        int task = -1;
        double latest = -std::numeric_limits<double>::infinity();
        for (const TaskInstance& in : s.instances)
            if (in.start_s <= e.time_s + kTimeEps && e.time_s <= in.end_s + kTimeEps &&
                in.start_s > latest) {
                task = in.task;
                latest = in.start_s;
            }
        std::string text =
            substitute(translate("Check", "at t = %1 s: %2"), {formatRounded(e.time_s), e.text});
        if (task >= 0)
            text = taskLabel(task, plan.tasks[static_cast<std::size_t>(task)].name) + ": " + text;
        if (e.count > 1)
            text += substitute(translate("Check", " (%1 samples)"), {std::to_string(e.count)});
        out.add({e.severity, text, task, e.actuator, e.time_s, e.code});
    }
}

} // namespace

//! The powertrain variants of a computation (powertrain.md): sized on one cycle of the plan,
//! then evaluated block by block on the same mechanics; the first variant's channels are
//! appended to the layout.
class PowertrainStages {
public:
    using Sums = pt::VariantStage::Sums;

    PowertrainStages(const Plan& plan, const ComputeOptions& options, const Schedule& s,
                     ChannelLayout& layout) {
        if (options.powertrains.empty())
            return;
        // Sizing (EH units, fuel-cell rating, battery energy, the FC filter's start) on one
        // cycle: the cycles of a plan repeat, so it stands for the shift.
        ComputeOptions one = options;
        one.powertrains.clear();
        one.keep_profile = true;
        one.recycle = nullptr;
        one.schedule.cycle_repeats = 1;
        const Computation c = compute(plan, one);
        std::vector<const double*> cols;
        for (const auto& col : c.profile.columns)
            cols.push_back(col.data());
        const pt::PowertrainRun run(c.profile.layout, cols, c.profile.size, c.profile.dt, 1);
        first_ = layout.specs.size();
        for (std::size_t v = 0; v < options.powertrains.size(); ++v) {
            const pt::PowertrainConfig& cfg = options.powertrains[v];
            stages_.push_back(std::make_unique<pt::VariantStage>(cfg, run.size(cfg),
                                                                 layout.actuators, s.samples, s.dt,
                                                                 static_cast<double>(s.cycles)));
        }
        for (const ChannelSpec& spec : stages_.front()->channels())
            layout.specs.push_back(spec);
        count_ = stages_.front()->channels().size();
        ports_ = pt::portColumnsOf(layout.actuators, layout);
        time_ = layout.time;
        storage_ = false;
        for (const auto& st : stages_)
            storage_ = storage_ || st->hasStorage();
    }

    bool empty() const { return stages_.empty(); }
    bool hasStorage() const { return storage_; }
    std::size_t variants() const { return stages_.size(); }

    //! Sums per variant for one block or chunk.
    std::vector<pt::VariantStage::SumsPtr> newSums() const {
        std::vector<pt::VariantStage::SumsPtr> v;
        for (const auto& st : stages_)
            v.push_back(st->newSums());
        return v;
    }

    //! The block k0 … k0 + n − 1 (its layout columns `cols`); `bus(v)` the storage variants'
    //! bus buffer for this block (2·n values), or null. `write`: the first variant's channels
    //! into `cols` (the summary alone needs none of them: they are not summarised).
    template <class Bus>
    void evaluate(std::vector<pt::VariantStage::SumsPtr>& sums, std::size_t k0, std::size_t n,
                  const std::vector<double*>& cols, Bus bus, bool write = true) const {
        thread_local std::vector<pt::PortSamples> samples;
        thread_local std::vector<const double*> ccols;
        ccols.assign(cols.begin(), cols.end());
        pt::portSamplesAt(ports_, ccols, samples);
        for (std::size_t v = 0; v < stages_.size(); ++v) {
            const std::span<double* const> ch =
                v == 0 && write ? std::span<double* const>(cols.data() + first_, count_)
                                : std::span<double* const>{};
            stages_[v]->evaluate(*sums[v], k0, n, samples, cols[time_], ch, bus(v));
        }
    }

    //! The storage part of block k0 … k0 + n − 1, in grid order.
    template <class Bus>
    void storage(std::vector<pt::VariantStage::SumsPtr>& sums, std::size_t k0, std::size_t n,
                 const std::vector<double*>* cols, Bus bus) {
        for (std::size_t v = 0; v < stages_.size(); ++v)
            if (stages_[v]->hasStorage()) {
                const std::span<double* const> ch =
                    v == 0 && cols ? std::span<double* const>(cols->data() + first_, count_)
                                   : std::span<double* const>{};
                stages_[v]->storage(*sums[v], k0, n, bus(v), cols ? (*cols)[time_] : nullptr, ch);
            }
    }

    void merge(std::vector<pt::VariantStage::SumsPtr>& into,
               const std::vector<pt::VariantStage::SumsPtr>& next) const {
        for (std::size_t v = 0; v < stages_.size(); ++v)
            stages_[v]->merge(*into[v], *next[v]);
    }

    //! The results (savings against the first) and their warnings into `messages`.
    std::vector<pt::VariantResult> finish(const std::vector<pt::VariantStage::SumsPtr>& total,
                                          Messages& messages) const {
        std::vector<pt::VariantResult> out;
        for (std::size_t v = 0; v < stages_.size(); ++v) {
            out.push_back(stages_[v]->finish(*total[v]));
            messages.append(out.back().messages);
        }
        pt::fillSavings(out);
        return out;
    }

    bool storageOf(std::size_t v) const { return stages_[v]->hasStorage(); }

private:
    std::vector<std::unique_ptr<pt::VariantStage>> stages_;
    std::vector<pt::PortColumns> ports_;
    std::size_t first_ = 0, count_ = 0, time_ = 0;
    bool storage_ = false;
};

//! The storage variants' bus power over the whole run (2 values per sample), left for the
//! battery and fuel cell that follow in grid order: uninitialised (evaluate() writes every
//! value first), on huge pages (46 MB for an 8-hour shift at 10 ms). The buffers are kept for
//! the next computation (at most kKept): fresh pages would be faulted in and zeroed by the
//! kernel every time (~15 ms of CPU for an 8-hour shift, a third of a battery variant).
class BusBuffers {
public:
    BusBuffers(const PowertrainStages& pts, std::size_t N)
        : bufs_(pts.variants()) {
        for (std::size_t v = 0; v < bufs_.size(); ++v)
            if (pts.storageOf(v))
                bufs_[v] = take(2 * N);
    }
    ~BusBuffers() {
        for (Buffer& b : bufs_)
            if (b.data)
                give(std::move(b));
    }
    BusBuffers(const BusBuffers&) = delete;
    BusBuffers& operator=(const BusBuffers&) = delete;
    //! Variant v's values from sample k0 (null for a variant without storage).
    double* at(std::size_t v, std::size_t k0) const {
        return bufs_[v].data ? bufs_[v].data.get() + 2 * k0 : nullptr;
    }

private:
    struct Buffer {
        std::unique_ptr<double[]> data;
        std::size_t size = 0;
    };
    static constexpr std::size_t kKept = 2;
    static std::mutex& poolMutex() {
        static std::mutex m;
        return m;
    }
    static std::vector<Buffer>& pool() {
        static std::vector<Buffer> p;
        return p;
    }
    static Buffer take(std::size_t n) {
        {
            const std::lock_guard<std::mutex> lock(poolMutex());
            std::vector<Buffer>& p = pool();
            for (std::size_t i = 0; i < p.size(); ++i)
                if (p[i].size >= n) {
                    Buffer b = std::move(p[i]);
                    p.erase(p.begin() + static_cast<std::ptrdiff_t>(i));
                    return b;
                }
        }
        Buffer b{std::unique_ptr<double[]>(new double[n]), n};
        adviseHugePages(b.data.get(), n * sizeof(double));
        return b;
    }
    static void give(Buffer b) {
        const std::lock_guard<std::mutex> lock(poolMutex());
        std::vector<Buffer>& p = pool();
        p.push_back(std::move(b));
        if (p.size() > kKept) { // the smallest goes
            auto small = std::min_element(p.begin(), p.end(), [](const Buffer& x, const Buffer& y) {
                return x.size < y.size;
            });
            p.erase(small);
        }
    }
    std::vector<Buffer> bufs_;
};

Computation compute(const Plan& plan, const ComputeOptions& options, BlockSink* sink) {
    Computation out;
    out.messages = validatePlan(plan);
    if (options.schedule.sample_interval_s) {
        const double dt = *options.schedule.sample_interval_s;
        if (!std::isfinite(dt) || dt < 1e-4 || dt > 1)
            out.messages.add(
                {Severity::Error,
                 substitute(
                     translate("Plan", "the sample interval must be in [0.0001, 1] s, got %1"),
                     {formatNumber(dt)}),
                 -1, "sample_interval_s", std::nullopt, "plan.range"});
    }
    if (options.schedule.cycle_repeats &&
        (*options.schedule.cycle_repeats < 1 || *options.schedule.cycle_repeats > 1'000'000))
        out.messages.add(
            {Severity::Error,
             substitute(translate("Plan", "the number of cycles must be in [1, 1000000], got %1"),
                        {std::to_string(*options.schedule.cycle_repeats)}),
             -1, "cycle_repeats", std::nullopt, "plan.range"});
    if (out.messages.hasErrors())
        return out;
    out.schedule = schedulePlan(plan, options.schedule);
    out.messages.append(out.schedule.messages);
    if (out.messages.hasErrors())
        return out;

    const Machine& machine = *plan.machine.machine;
    const std::unique_ptr<MachineEvaluator> evaluator = machine.prepare(plan);
    const Schedule& s = out.schedule;
    const std::size_t N = s.samples;
    // A summary-only block (every channel, per-thread scratch) fits the core's L2 cache.
    const std::size_t B = std::max<std::size_t>(
        64, options.block_size ? options.block_size
                               : (options.keep_profile || sink ? 8192 : kSummaryBlockSize));
    const std::size_t blocks = (N + B - 1) / B;
    // The workers start now, while this thread prepares the rest: a new thread can take
    // milliseconds to get a core of its own (a fresh process on a VM).
    const unsigned threads = evaluator->sequential() ? 1 : workerCount(blocks, options.threads);
    ThreadPool pool(threads);

    checkContextAngles(plan, out.schedule, out.messages);
    ChannelLayout layout = channelLayout(machine);
    PowertrainStages pts(plan, options, s, layout);
    const std::size_t channels = layout.specs.size();
    SummaryAccumulator summary(plan, s, layout);
    std::vector<EvalEvent> events;
    if (sink)
        sink->begin(layout, s);
    out.evaluated = true;
    Messages ptMessages; // the variants' warnings follow the plan check

    if (options.keep_profile) {
        Profile& p = out.profile;
        p.dt = s.dt;
        p.size = N;
        if (options.recycle && options.recycle->columns.size() == channels)
            p.columns =
                std::move(options.recycle->columns); // reuse the memory of a previous result
        p.columns.resize(channels);
        for (auto& c : p.columns)
            resizeColumn(c, static_cast<Eigen::Index>(N));
        std::vector<BlockStats> stats(blocks);
        std::vector<std::vector<EvalEvent>> blockEvents(blocks);
        std::vector<std::vector<pt::VariantStage::SumsPtr>> ptSums(pts.empty() ? 0 : blocks);
        const BusBuffers ptBus(pts, N);
        pool.run(blocks, [&](std::size_t b) {
            const std::size_t k0 = b * B;
            const std::size_t n = std::min(B, N - k0);
            std::vector<double*> cols(channels);
            std::vector<const double*> ccols(channels);
            for (std::size_t c = 0; c < channels; ++c)
                ccols[c] = cols[c] = p.columns[c].data() + k0;
            evaluateBlock(*evaluator, s, layout, k0, n, cols, &blockEvents[b]);
            if (!pts.empty()) {
                ptSums[b] = pts.newSums();
                pts.evaluate(ptSums[b], k0, n, cols,
                             [&](std::size_t v) { return ptBus.at(v, k0); });
            }
            summary.reduce(k0, n, ccols, stats[b]);
        });
        for (std::size_t b = 0; b < blocks; ++b) {
            summary.merge(stats[b]);
            mergeEvents(events, blockEvents[b]);
        }
        if (!pts.empty()) {
            auto total = pts.newSums();
            for (std::size_t b = 0; b < blocks; ++b)
                pts.merge(total, ptSums[b]);
            std::vector<double*> cols(channels);
            for (std::size_t c = 0; c < channels; ++c)
                cols[c] = p.columns[c].data();
            pts.storage(total, 0, N, &cols, [&](std::size_t v) { return ptBus.at(v, 0); });
            out.powertrain = pts.finish(total, ptMessages);
        }
        if (layout.hasTotals()) {
            // Join the per-block cumulative energies.
            double* e = p.columns[layout.energy].data();
            const double* dem = p.columns[layout.total_demand].data();
            for (std::size_t b = 1; b < blocks; ++b) {
                const std::size_t k0 = b * B;
                const std::size_t n = std::min(B, N - k0);
                const double offset = e[k0 - 1] + 0.5 * s.dt * (dem[k0 - 1] + dem[k0]);
                for (std::size_t i = 0; i < n; ++i)
                    e[k0 + i] += offset;
            }
        }
        eventsToMessages(events, plan, s, out.messages);
        out.summary = summary.finish(out.messages); // before the layout it refers to moves
        out.messages.append(ptMessages);
        p.active = s.activeTasks();
        p.layout = std::move(layout);
        if (sink) {
            std::vector<const double*> cols(channels);
            for (std::size_t b = 0; b < blocks; ++b) {
                const std::size_t k0 = b * B;
                for (std::size_t c = 0; c < channels; ++c)
                    cols[c] = p.columns[c].data() + k0;
                sink->consume(k0, std::min(B, N - k0), cols);
            }
        }
        return out;
    }

    if (!sink) {
        // Summary only: chunks of consecutive blocks, one chunk per work item. A thread
        // evaluates a chunk's blocks one after another on its own scratch, small enough to stay
        // in the core's cache, and folds their stats into the chunk's; the chunks are merged in
        // grid order. The chunk size is fixed in samples, so the sums do not depend on the
        // number of threads.
        const std::size_t perChunk = std::max<std::size_t>(1, kSummaryChunkSamples / B);
        const std::size_t chunks = (blocks + perChunk - 1) / perChunk;
        std::vector<BlockStats> stats(chunks);
        std::vector<std::vector<EvalEvent>> chunkEvents(chunks);
        std::vector<std::vector<pt::VariantStage::SumsPtr>> ptSums(pts.empty() ? 0 : chunks);
        const BusBuffers ptBus(pts, N);
        if (!pts.empty())
            for (auto& x : ptSums)
                x = pts.newSums();
        double* totalOut = nullptr;
        if (options.total_demand) {
            options.total_demand->assign(N, 0.0);
            if (layout.hasTotals())
                totalOut = options.total_demand->data();
        }
        pool.run(chunks, [&](std::size_t ch) {
            thread_local PageScratch scratch; // pages of its own: see PageScratch
            thread_local std::vector<double*> cols;
            thread_local std::vector<const double*> ccols;
            thread_local BlockStats one;
            // The chunk's stats are folded here and copied out once: stats[ch] of the chunks
            // that other threads fold at the same time are its neighbours in memory.
            thread_local BlockStats chunk;
            thread_local std::vector<EvalEvent> ev;
            chunk.n = 0; // empty: the first append copies (into the memory it holds)
            double* const buffer = scratch.get(channels * B);
            cols.resize(channels);
            ccols.resize(channels);
            for (std::size_t c = 0; c < channels; ++c)
                ccols[c] = cols[c] = buffer + c * B;
            const std::size_t bEnd = std::min(blocks, (ch + 1) * perChunk);
            for (std::size_t b = ch * perChunk; b < bEnd; ++b) {
                const std::size_t k0 = b * B;
                const std::size_t n = std::min(B, N - k0);
                ev.clear();
                evaluateBlock(*evaluator, s, layout, k0, n, cols, &ev, false);
                if (totalOut)
                    std::copy_n(ccols[layout.total_demand], n, totalOut + k0);
                if (!pts.empty())
                    pts.evaluate(
                        ptSums[ch], k0, n, cols, [&](std::size_t v) { return ptBus.at(v, k0); },
                        false);
                summary.reduce(k0, n, ccols, one);
                chunk.append(one);
                mergeEvents(chunkEvents[ch], ev);
            }
            stats[ch] = chunk;
        });
        for (std::size_t ch = 0; ch < chunks; ++ch) {
            summary.merge(stats[ch]);
            mergeEvents(events, chunkEvents[ch]);
        }
        if (!pts.empty()) {
            auto total = pts.newSums();
            for (std::size_t ch = 0; ch < chunks; ++ch)
                pts.merge(total, ptSums[ch]);
            pts.storage(total, 0, N, nullptr, [&](std::size_t v) { return ptBus.at(v, 0); });
            out.powertrain = pts.finish(total, ptMessages);
        }
    } else {
        // Streaming to a sink: groups of blocks are evaluated (and prepared) in parallel, then
        // handed over in grid order with the running cumulative energy.
        const std::size_t G = 2 * static_cast<std::size_t>(threads);
        // Uninitialised (every value of a block is written before it is read), on huge pages.
        const std::size_t slot = channels * B;
        std::unique_ptr<double[]> scratchMemory(new double[G * slot]);
        adviseHugePages(scratchMemory.get(), G * slot * sizeof(double));
        auto scratchOf = [&](std::size_t g) { return scratchMemory.get() + g * slot; };
        std::vector<BlockStats> stats(G);
        std::vector<std::vector<EvalEvent>> blockEvents(G);
        std::vector<std::shared_ptr<void>> prepared(G);
        // Powertrain: sums per group slot, folded in grid order; storage variants' bus buffers.
        std::vector<std::vector<pt::VariantStage::SumsPtr>> ptSums(pts.empty() ? 0 : G);
        std::vector<std::vector<double>> ptBus(pts.variants());
        for (std::size_t v = 0; v < pts.variants(); ++v)
            if (pts.storageOf(v))
                ptBus[v].resize(2 * G * B);
        auto ptTotal = pts.newSums();
        auto columnsOf = [&](std::size_t g) {
            std::vector<const double*> cols(channels);
            for (std::size_t c = 0; c < channels; ++c)
                cols[c] = scratchOf(g) + c * B;
            return cols;
        };
        double lastDemand = 0;
        double lastEnergy = 0;
        for (std::size_t b0 = 0; b0 < blocks; b0 += G) {
            const std::size_t group = std::min(G, blocks - b0);
            pool.run(group, [&](std::size_t g) {
                const std::size_t k0 = (b0 + g) * B;
                const std::size_t n = std::min(B, N - k0);
                std::vector<double*> cols(channels);
                for (std::size_t c = 0; c < channels; ++c)
                    cols[c] = scratchOf(g) + c * B;
                blockEvents[g].clear();
                evaluateBlock(*evaluator, s, layout, k0, n, cols, &blockEvents[g], true);
                if (!pts.empty()) {
                    ptSums[g] = pts.newSums();
                    pts.evaluate(ptSums[g], k0, n, cols, [&](std::size_t v) {
                        return ptBus[v].empty() ? nullptr : ptBus[v].data() + 2 * g * B;
                    });
                }
                summary.reduce(k0, n, columnsOf(g), stats[g]);
            });
            for (std::size_t g = 0; g < group && layout.hasTotals(); ++g) {
                const std::size_t k0 = (b0 + g) * B;
                const std::size_t n = std::min(B, N - k0);
                double* e = scratchOf(g) + layout.energy * B;
                const double* dem = scratchOf(g) + layout.total_demand * B;
                const double offset =
                    k0 > 0 ? lastEnergy + 0.5 * s.dt * (lastDemand + dem[0]) : 0.0;
                for (std::size_t i = 0; i < n; ++i)
                    e[i] += offset;
                lastEnergy = e[n - 1];
                lastDemand = dem[n - 1];
            }
            for (std::size_t g = 0; g < group && !pts.empty(); ++g) {
                // In grid order: the battery and the fuel cell carry their state.
                const std::size_t k0 = (b0 + g) * B;
                pts.merge(ptTotal, ptSums[g]);
                std::vector<double*> cols(channels);
                for (std::size_t c = 0; c < channels; ++c)
                    cols[c] = scratchOf(g) + c * B;
                pts.storage(ptTotal, k0, std::min(B, N - k0), &cols,
                            [&](std::size_t v) { return ptBus[v].data() + 2 * g * B; });
            }
            if (sink->prepares())
                pool.run(group, [&](std::size_t g) {
                    const std::size_t k0 = (b0 + g) * B;
                    prepared[g] = sink->prepare(k0, std::min(B, N - k0), columnsOf(g));
                });
            for (std::size_t g = 0; g < group; ++g) {
                const std::size_t k0 = (b0 + g) * B;
                summary.merge(stats[g]);
                mergeEvents(events, blockEvents[g]);
                sink->consumePrepared(k0, std::min(B, N - k0), columnsOf(g),
                                      std::move(prepared[g]));
            }
        }
        if (!pts.empty())
            out.powertrain = pts.finish(ptTotal, ptMessages);
    }
    eventsToMessages(events, plan, s, out.messages);
    out.summary = summary.finish(out.messages);
    out.messages.append(ptMessages);
    out.profile.dt = s.dt;
    out.profile.size = N;
    out.profile.layout = std::move(layout);
    out.profile.active = s.activeTasks();
    return out;
}

} // namespace lpg
