#pragma once

// What the charts draw of the profile: a min/max decimation (lpg::decimateMinMax) of the
// visible samples of every shown series to its chart's plot width, in display units, with
// each series' value range for the axes. Pure: reads the immutable profile (in parallel for
// a large window), no widgets.

#include "profile/decimate.h"

#include <QList>
#include <QPointF>

#include <cstddef>
#include <limits>
#include <vector>

namespace lpg {
class Profile;
}

namespace lpg::ui {

class ChartData {
public:
    //! A series to draw: a profile channel, its display scale and the pixel columns.
    struct Request {
        std::size_t channel = 0;
        double scale = 1;
        std::size_t columns = 50;
    };
    //! The points of a series (time [s], display value) and their value range.
    struct Points {
        QList<QPointF> points;
        double lo = std::numeric_limits<double>::infinity();
        double hi = -std::numeric_limits<double>::infinity();
    };
    //! Every request decimated over `range`, in request order.
    static std::vector<Points> decimate(const Profile& profile, SampleRange range,
                                        const std::vector<Request>& requests);
    //! Pixel columns a series is decimated to on a plot this wide: at least 50.
    static std::size_t columnsFor(int plotWidth);
};

} // namespace lpg::ui
