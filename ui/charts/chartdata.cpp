#include "chartdata.h"

#include "profile/profile.h"

#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>
#include <span>

namespace lpg::ui {

namespace {

std::span<const double> columnSpan(const Profile& p, std::size_t c) {
    const Eigen::ArrayXd& col = p.columns[c];
    return {col.data(), static_cast<std::size_t>(col.size())};
}

} // namespace

std::size_t ChartData::columnsFor(int plotWidth) {
    return static_cast<std::size_t>(std::max(50, plotWidth));
}

std::vector<ChartData::Points> ChartData::decimate(const Profile& p, SampleRange range,
                                                   const std::vector<Request>& requests) {
    // One job per series, in parallel when there is much to read (the profile is immutable).
    struct Job {
        const Request* request;
        Points out;
    };
    std::vector<Job> jobs;
    jobs.reserve(requests.size());
    for (const Request& r : requests)
        jobs.push_back({&r, {}});
    const std::span<const double> time = columnSpan(p, p.layout.time);
    auto run = [&](Job& j) {
        const std::span<const double> values = columnSpan(p, j.request->channel);
        std::vector<std::size_t> kept;
        decimateMinMax(values, range, j.request->columns, kept);
        j.out.points.resize(static_cast<qsizetype>(kept.size()));
        for (std::size_t k = 0; k < kept.size(); ++k) {
            const double v = values[kept[k]] * j.request->scale;
            j.out.points[static_cast<qsizetype>(k)] = QPointF(time[kept[k]], v);
            j.out.lo = std::min(j.out.lo, v);
            j.out.hi = std::max(j.out.hi, v);
        }
    };
    if (range.size() * jobs.size() > 200000)
        QtConcurrent::blockingMap(jobs, run);
    else
        std::for_each(jobs.begin(), jobs.end(), run);
    std::vector<Points> out;
    out.reserve(jobs.size());
    for (Job& j : jobs)
        out.push_back(std::move(j.out));
    return out;
}

} // namespace lpg::ui
