#include "sankeylayout.h"

#include "powertrain/powertrain.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

namespace lpg::ui {

namespace {

constexpr std::string_view kCarriers[] = {"diesel", "hvo", "h2", "battery", "grid"};
constexpr std::string_view kConverters[] = {"engine", "fuel_cell", "inverter", "shaft", "bus",
                                            "pump",   "units",     "traction", "pto",   "valves"};

//! Adds an axis-parallel polyline to `path` (lineTo from its current point) with its corners
//! rounded: radius radii[i] at point i (at most half of the adjacent segments).
void addRounded(QPainterPath& path, const std::vector<QPointF>& pts,
                const std::vector<double>& radii) {
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
        const QLineF in(pts[i - 1], pts[i]);
        const QLineF out(pts[i], pts[i + 1]);
        const double rr = std::min({radii[i], in.length() / 2, out.length() / 2});
        if (rr <= 1e-9) {
            path.lineTo(pts[i]);
            continue;
        }
        const QPointF dIn = (pts[i] - pts[i - 1]) / in.length();
        const QPointF dOut = (pts[i + 1] - pts[i]) / out.length();
        path.lineTo(pts[i] - dIn * rr);
        path.quadTo(pts[i], pts[i] + dOut * rr);
    }
    path.lineTo(pts.back());
}

//! The outline of a band `w` wide along an axis-parallel centre line of right-angle turns: the
//! two sides offset by ±w/2, the outer side of each turn rounded by `r` + w/2, the inner by
//! `r` − w/2 (at least 1).
QPainterPath bandAlong(const std::vector<QPointF>& raw, double w, double r) {
    std::vector<QPointF> pts;
    for (const QPointF& p : raw)
        if (pts.empty() || QLineF(pts.back(), p).length() > 1e-6)
            pts.push_back(p);
    QPainterPath path;
    if (pts.size() < 2)
        return path;
    const std::size_t n = pts.size();
    auto dir = [&](std::size_t k) { // unit direction of segment k (pts[k] → pts[k + 1])
        return (pts[k + 1] - pts[k]) / QLineF(pts[k], pts[k + 1]).length();
    };
    auto normal = [&](std::size_t k) { // its left normal
        const QPointF d = dir(k);
        return QPointF(-d.y(), d.x());
    };
    std::vector<QPointF> side[2];
    std::vector<double> radii[2];
    for (int s = 0; s < 2; ++s) {
        const double sign = s == 0 ? 1 : -1;
        for (std::size_t i = 0; i < n; ++i) {
            QPointF offset;
            double radius = 0;
            if (i == 0) {
                offset = normal(0);
            } else if (i + 1 == n) {
                offset = normal(n - 2);
            } else {
                offset = normal(i - 1) + normal(i);
                const QPointF a = dir(i - 1), b = dir(i);
                const double turn = a.x() * b.y() - a.y() * b.x(); // > 0: towards the left
                radius = sign * turn > 0 ? std::max(1.0, r - w / 2) : r + w / 2;
            }
            side[s].push_back(pts[i] + offset * (sign * w / 2));
            radii[s].push_back(radius);
        }
    }
    std::reverse(side[1].begin(), side[1].end());
    std::reverse(radii[1].begin(), radii[1].end());
    path.moveTo(side[0].front());
    addRounded(path, side[0], radii[0]);
    path.lineTo(side[1].front());
    addRounded(path, side[1], radii[1]);
    path.closeSubpath();
    return path;
}

} // namespace

SankeyNodeKind SankeyLayout::kindOf(std::string_view id) {
    if (std::find(std::begin(kCarriers), std::end(kCarriers), id) != std::end(kCarriers))
        return SankeyNodeKind::Carrier;
    if (std::find(std::begin(kConverters), std::end(kConverters), id) != std::end(kConverters))
        return SankeyNodeKind::Converter;
    if (id == "work")
        return SankeyNodeKind::Work;
    if (id == "aux")
        return SankeyNodeKind::Aux;
    if (id == "load")
        return SankeyNodeKind::Load;
    if (id.substr(0, 5) == "loss:")
        return SankeyNodeKind::Loss;
    return SankeyNodeKind::Actuator;
}

int SankeyLayout::find(std::string_view id) const {
    for (std::size_t i = 0; i < nodes.size(); ++i)
        if (nodes[i].id == id)
            return static_cast<int>(i);
    return -1;
}

int SankeyLayout::nodeAt(QPointF p) const {
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        QRectF r = nodes[i].rect.adjusted(-2, 0, 2, 0);
        if (r.height() < 4)
            r.adjust(0, -(4 - r.height()) / 2, 0, (4 - r.height()) / 2);
        if (r.contains(p))
            return static_cast<int>(i);
    }
    return -1;
}

int SankeyLayout::bandAt(QPointF p) const {
    // Loops are drawn over the ribbons: they are hit first.
    for (bool loops : {true, false})
        for (std::size_t i = bands.size(); i-- > 0;)
            if (bands[i].loop == loops && bands[i].path.contains(p))
                return static_cast<int>(i);
    return -1;
}

SankeyLayout SankeyLayout::compute(const std::vector<pt::Flow>& flows, const QRectF& area,
                                   const SankeyMetrics& m) {
    SankeyLayout L;
    auto nodeOf = [&](const std::string& id) {
        const int i = L.find(id);
        if (i >= 0)
            return i;
        SankeyNode n;
        n.id = id;
        n.kind = kindOf(id);
        L.nodes.push_back(std::move(n));
        return static_cast<int>(L.nodes.size()) - 1;
    };
    for (std::size_t i = 0; i < flows.size(); ++i) {
        const pt::Flow& f = flows[i];
        if (!(f.value > 0) || f.from == f.to)
            continue;
        SankeyBand b;
        b.flow = i;
        b.from = nodeOf(f.from);
        b.to = nodeOf(f.to);
        b.value = f.value;
        L.nodes[static_cast<std::size_t>(b.from)].out += f.value;
        L.nodes[static_cast<std::size_t>(b.to)].in += f.value;
        L.bands.push_back(std::move(b));
    }
    const std::size_t n = L.nodes.size();
    if (n == 0)
        return L;
    auto node = [&](int i) -> SankeyNode& { return L.nodes[static_cast<std::size_t>(i)]; };
    auto isLoad = [&](int i) { return node(i).kind == SankeyNodeKind::Load; };

    // The carriers, largest net output first, then whatever has no input.
    for (const SankeyNode& x : L.nodes)
        if (x.kind == SankeyNodeKind::Carrier)
            L.carrier += x.out - x.in;
    std::vector<int> roots;
    for (std::size_t i = 0; i < n; ++i)
        if (L.nodes[i].kind == SankeyNodeKind::Carrier)
            roots.push_back(static_cast<int>(i));
    std::stable_sort(roots.begin(), roots.end(), [&](int a, int b) {
        return node(a).out - node(a).in > node(b).out - node(b).in;
    });
    const bool anyCarrier = !roots.empty();
    for (std::size_t i = 0; i < n; ++i)
        if (L.nodes[i].kind != SankeyNodeKind::Carrier && L.nodes[i].in == 0 &&
            !isLoad(static_cast<int>(i))) {
            roots.push_back(static_cast<int>(i));
            if (!anyCarrier)
                L.carrier += L.nodes[i].out;
        }

    // Depth-first from the roots: a flow to a node on the stack closes a cycle and becomes a
    // loop; so does every flow out of "load".
    std::vector<std::vector<std::size_t>> outBands(n);
    for (std::size_t b = 0; b < L.bands.size(); ++b) {
        outBands[static_cast<std::size_t>(L.bands[b].from)].push_back(b);
        if (isLoad(L.bands[b].from))
            L.bands[b].loop = true;
    }
    enum class State { New, Open, Done };
    std::vector<State> state(n, State::New);
    std::vector<int> postorder;
    std::function<void(int)> visit = [&](int u) {
        state[static_cast<std::size_t>(u)] = State::Open;
        for (std::size_t b : outBands[static_cast<std::size_t>(u)]) {
            SankeyBand& band = L.bands[b];
            const auto v = static_cast<std::size_t>(band.to);
            if (state[v] == State::Open)
                band.loop = true;
            else if (state[v] == State::New && !isLoad(band.to))
                visit(band.to);
        }
        state[static_cast<std::size_t>(u)] = State::Done;
        postorder.push_back(u);
    };
    for (int r : roots)
        if (state[static_cast<std::size_t>(r)] == State::New)
            visit(r);
    for (std::size_t i = 0; i < n; ++i) // cycles that no root reaches
        if (state[i] == State::New && !isLoad(static_cast<int>(i))) {
            roots.push_back(static_cast<int>(i));
            visit(static_cast<int>(i));
        }

    // Columns: the longest path over the forward flows; the sinks and "load" on the right.
    std::vector<int> rank(n, 0);
    std::vector<bool> forwardOut(n, false);
    for (const SankeyBand& b : L.bands)
        if (!b.loop)
            forwardOut[static_cast<std::size_t>(b.from)] = true;
    for (auto it = postorder.rbegin(); it != postorder.rend(); ++it)
        for (std::size_t b : outBands[static_cast<std::size_t>(*it)])
            if (!L.bands[b].loop) {
                const auto v = static_cast<std::size_t>(L.bands[b].to);
                rank[v] = std::max(rank[v], rank[static_cast<std::size_t>(*it)] + 1);
            }
    auto isSink = [&](std::size_t i) { return isLoad(static_cast<int>(i)) || !forwardOut[i]; };
    int sinkColumn = 0;
    bool anyInner = false;
    for (std::size_t i = 0; i < n; ++i)
        if (!isSink(i)) {
            sinkColumn = std::max(sinkColumn, rank[i] + 1);
            anyInner = true;
        }
    if (!anyInner)
        sinkColumn = 0;
    for (std::size_t i = 0; i < n; ++i)
        L.nodes[i].column = isSink(i) ? sinkColumn : rank[i];
    L.columns = sinkColumn + 1;

    // The scale: the tallest column (each node at least a label high) and the loops over the
    // top fit the area.
    std::vector<std::vector<int>> columns(static_cast<std::size_t>(L.columns));
    for (std::size_t i = 0; i < n; ++i)
        columns[static_cast<std::size_t>(L.nodes[i].column)].push_back(static_cast<int>(i));
    double loopSum = 0;
    int loopCount = 0;
    for (const SankeyBand& b : L.bands)
        if (b.loop) {
            loopSum += b.value;
            ++loopCount;
        }
    auto heightAt = [&](double s) {
        double tallest = 0;
        for (const auto& c : columns) {
            double h = c.empty() ? 0 : m.gap * static_cast<double>(c.size() - 1);
            for (int i : c)
                h += std::max(s * node(i).throughput(), m.labelHeight);
            tallest = std::max(tallest, h);
        }
        const double loops = loopCount > 0 ? s * loopSum + m.loopGap * (loopCount + 1) : 0;
        return tallest + loops;
    };
    double maxThroughput = 0;
    for (const SankeyNode& x : L.nodes)
        maxThroughput = std::max(maxThroughput, x.throughput());
    double lo = 0, hi = maxThroughput > 0 ? area.height() / maxThroughput : 0;
    if (heightAt(hi) <= area.height()) {
        lo = hi;
    } else {
        for (int it = 0; it < 60; ++it) {
            const double mid = (lo + hi) / 2;
            (heightAt(mid) <= area.height() ? lo : hi) = mid;
        }
    }
    L.scale = lo;
    for (SankeyBand& b : L.bands)
        b.width = b.value * L.scale;
    double loopMargin = 0;
    if (loopCount > 0)
        loopMargin = L.scale * loopSum + m.loopGap * (loopCount + 1);
    L.diagramTop = area.top() + loopMargin;

    // Horizontal positions; loops into the first column need room left of it for their legs
    // (at most this: the loops below, side by side, and the turn).
    double left = m.leftMargin;
    {
        double legs = 0, widest = 0;
        for (const SankeyBand& b : L.bands)
            if (b.loop && node(b.to).column == 0) {
                legs += b.width + m.loopGap / 2;
                widest = std::max(widest, b.width);
            }
        if (legs > 0)
            left += legs + 6 + widest;
    }
    const double usable = area.width() - left - m.rightMargin - m.nodeWidth;
    const double pitch = L.columns > 1 ? std::max(0.0, usable) / (L.columns - 1) : 0;
    auto columnX = [&](int c) { return area.left() + left + c * pitch; };

    // Vertical order and positions, column by column.
    auto centreY = [&](int i) { return node(i).rect.center().y(); };
    auto place = [&](std::vector<int>& c) {
        double y = L.diagramTop;
        for (std::size_t k = 0; k < c.size(); ++k) {
            SankeyNode& x = node(c[k]);
            const double h = L.scale * x.throughput();
            const double slot = std::max(h, m.labelHeight);
            x.order = static_cast<int>(k);
            x.rect = QRectF(columnX(x.column), y + (slot - h) / 2, m.nodeWidth, h);
            y += slot + m.gap;
        }
    };
    //! Weighted mean centre of the forward sources of a node (placed columns only).
    auto barycentre = [&](int i) {
        double sum = 0, weight = 0;
        for (const SankeyBand& b : L.bands)
            if (!b.loop && b.to == i && node(b.from).column < node(i).column) {
                sum += centreY(b.from) * b.value;
                weight += b.value;
            }
        return weight > 0 ? sum / weight : 0.0;
    };
    for (int c = 0; c < L.columns; ++c) {
        std::vector<int>& col = columns[static_cast<std::size_t>(c)];
        if (c == 0 && c != sinkColumn) {
            std::stable_sort(col.begin(), col.end(), [&](int a, int b) {
                const auto ia = std::find(roots.begin(), roots.end(), a) - roots.begin();
                const auto ib = std::find(roots.begin(), roots.end(), b) - roots.begin();
                return ia < ib;
            });
        } else if (c != sinkColumn) {
            std::vector<std::pair<double, int>> keyed;
            for (int i : col)
                keyed.emplace_back(barycentre(i), i);
            std::stable_sort(keyed.begin(), keyed.end(),
                             [](const auto& a, const auto& b) { return a.first < b.first; });
            for (std::size_t k = 0; k < col.size(); ++k)
                col[k] = keyed[k].second;
        } else {
            // "load", "work", then the sinks fed latest first.
            auto rankOf = [&](int i) {
                const SankeyNode& x = node(i);
                if (x.kind == SankeyNodeKind::Load)
                    return 0;
                if (x.kind == SankeyNodeKind::Work)
                    return 1;
                return 2;
            };
            auto fedFrom = [&](int i) {
                int column = -1;
                double largest = -1;
                for (const SankeyBand& b : L.bands)
                    if (!b.loop && b.to == i && b.value > largest) {
                        largest = b.value;
                        column = node(b.from).column;
                    }
                return column;
            };
            std::stable_sort(col.begin(), col.end(), [&](int a, int b) {
                if (rankOf(a) != rankOf(b))
                    return rankOf(a) < rankOf(b);
                const int fa = fedFrom(a), fb = fedFrom(b);
                if (fa != fb)
                    return fa > fb;
                return barycentre(a) < barycentre(b);
            });
        }
        place(col);
    }

    // Loop levels: the shortest span innermost; equal spans by the heights of their ends.
    std::vector<std::size_t> loops;
    for (std::size_t b = 0; b < L.bands.size(); ++b)
        if (L.bands[b].loop)
            loops.push_back(b);
    auto exitX = [&](const SankeyBand& b) {
        const QRectF& r = node(b.from).rect;
        return isLoad(b.from) ? r.left() : r.right();
    };
    auto span = [&](const SankeyBand& b) { return exitX(b) - node(b.to).rect.left(); };
    std::stable_sort(loops.begin(), loops.end(), [&](std::size_t a, std::size_t b) {
        const SankeyBand& x = L.bands[a];
        const SankeyBand& y = L.bands[b];
        if (std::abs(span(x) - span(y)) > 1e-6)
            return span(x) < span(y);
        if (centreY(x.from) != centreY(y.from))
            return centreY(x.from) < centreY(y.from);
        return centreY(x.to) < centreY(y.to);
    });
    std::vector<int> level(L.bands.size(), -1);
    for (std::size_t k = 0; k < loops.size(); ++k)
        level[loops[k]] = static_cast<int>(k);

    // Slots: each side of a bar top down — the loops, then the ribbons in the order of the
    // heights of their other ends.
    std::vector<std::vector<std::size_t>> rightSide(n), leftSide(n);
    for (std::size_t b = 0; b < L.bands.size(); ++b) {
        const SankeyBand& band = L.bands[b];
        (isLoad(band.from) ? leftSide : rightSide)[static_cast<std::size_t>(band.from)].push_back(
            b);
        leftSide[static_cast<std::size_t>(band.to)].push_back(b);
    }
    for (std::size_t i = 0; i < n; ++i) {
        const int self = static_cast<int>(i);
        auto otherY = [&](const SankeyBand& b) {
            return b.from == self ? centreY(b.to) : centreY(b.from);
        };
        auto sorter = [&](bool outerFirst) {
            return [&, outerFirst](std::size_t a, std::size_t b) {
                const SankeyBand& x = L.bands[a];
                const SankeyBand& y = L.bands[b];
                if (x.loop != y.loop)
                    return x.loop;
                if (x.loop)
                    return outerFirst ? level[a] > level[b] : level[a] < level[b];
                return otherY(x) < otherY(y);
            };
        };
        std::stable_sort(rightSide[i].begin(), rightSide[i].end(), sorter(false));
        std::stable_sort(leftSide[i].begin(), leftSide[i].end(), sorter(isLoad(self)));
        double y = L.nodes[i].rect.top();
        for (std::size_t b : rightSide[i]) {
            L.bands[b].y0 = y;
            y += L.bands[b].width;
        }
        y = L.nodes[i].rect.top();
        for (std::size_t b : leftSide[i]) {
            SankeyBand& band = L.bands[b];
            (band.from == self ? band.y0 : band.y1) = y;
            y += band.width;
        }
    }

    // Ribbons.
    for (SankeyBand& b : L.bands) {
        if (b.loop)
            continue;
        const double x0 = node(b.from).rect.right();
        const double x1 = node(b.to).rect.left();
        const double xm = (x0 + x1) / 2;
        QPainterPath p;
        p.moveTo(x0, b.y0);
        p.cubicTo(xm, b.y0, xm, b.y1, x1, b.y1);
        p.lineTo(x1, b.y1 + b.width);
        p.cubicTo(xm, b.y1 + b.width, xm, b.y0 + b.width, x0, b.y0 + b.width);
        p.closeSubpath();
        b.path = p;
    }

    // Loops: up from the source, left over the top at their level, down into the target.
    const double g = m.loopGap / 2;
    const double maxEx = std::max(4.0, 0.45 * pitch);
    double levelBottom = L.diagramTop - m.loopGap;
    for (std::size_t k = 0; k < loops.size(); ++k) {
        SankeyBand& b = L.bands[loops[k]];
        const double w = b.width;
        const double levelCentre = levelBottom - w / 2;
        levelBottom -= w + m.loopGap;
        const double r = 6 + w / 2; // the legs clear the outer radius of the turns
        const bool fromLoad = isLoad(b.from);
        // How far out the vertical legs run: past the inner loops of the same column side.
        double exS = r, exT = r;
        for (std::size_t j : loops) {
            const SankeyBand& o = L.bands[j];
            if (&o == &b)
                continue;
            const bool inner = level[j] < static_cast<int>(k);
            if (fromLoad ? (isLoad(o.from) && !inner)
                         : (!isLoad(o.from) && node(o.from).column == node(b.from).column && inner))
                exS += o.width + g;
            if (node(o.to).column == node(b.to).column && inner)
                exT += o.width + g;
        }
        exS = std::min(exS, maxEx);
        exT = std::min(exT, maxEx);
        const double xs = exitX(b);
        const double xLegS = fromLoad ? xs - exS : xs + exS;
        const double xt = node(b.to).rect.left();
        const double ys = b.y0 + w / 2;
        const double yt = b.y1 + w / 2;
        b.path = bandAlong({{xs, ys},
                            {xLegS, ys},
                            {xLegS, levelCentre},
                            {xt - exT, levelCentre},
                            {xt - exT, yt},
                            {xt, yt}},
                           std::max(w, 0.5), 6);
        b.path.setFillRule(Qt::WindingFill);
    }
    return L;
}

} // namespace lpg::ui
