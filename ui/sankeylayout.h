#pragma once

// The layout of an energy-flow (Sankey) diagram, pure: from a variant's flows of
// powertrain.md §3.3 (pt::sankeyFlows: {from, to, value} per cycle) to node rectangles and
// band outlines in a given area. No widgets and no physics: the view (sankeyview.h) draws
// and labels what this places.
//
// - Columns by the longest path from the energy carriers over the forward flows. A flow back
//   against the direction of the DFS from the carriers (an actuator feeding its unit, the units
//   the bus, the bus the battery) is a *loop*; so is every flow out of "load", the recoverable
//   energy coming back from the actuators. The sinks (work, aux and every loss) and "load"
//   form the rightmost column.
// - Node heights ∝ throughput (max of what comes in and what goes out), one scale for the
//   whole diagram, each node at least a label high (labelHeight) so no labels overlap.
// - Column 0 holds the carriers (largest net output first); other columns are ordered by the
//   weighted mean height of what feeds them; the sink column has "load" on top, then "work",
//   then the sinks by the column of what feeds them, latest first (the losses of the engine at
//   the bottom), so the main chain runs along the top and the losses branch off downwards.
// - Forward bands are ribbons from the source's right edge to the target's left edge; loops
//   run over the top of the diagram, nested by their span (the longest outermost), leaving
//   the source's right edge ("load": its left edge) and entering the target's left edge.

#include <QPainterPath>
#include <QPointF>
#include <QRectF>

#include <string>
#include <string_view>
#include <vector>

namespace lpg::pt {
struct Flow;
}

namespace lpg::ui {

enum class SankeyNodeKind {
    Carrier,   //!< diesel, hvo, h2, battery, grid
    Converter, //!< engine, fuel cell, inverter, shaft, bus, pump, units, traction, PTO, valves
    Actuator,  //!< an actuator id
    Work,      //!< "work"
    Aux,       //!< "aux"
    Loss,      //!< "loss:<name>"
    Load       //!< "load": the recoverable energy coming back from the actuators
};

struct SankeyNode {
    std::string id;
    SankeyNodeKind kind = SankeyNodeKind::Converter;
    int column = 0;
    int order = 0;  //!< top to bottom within the column
    double in = 0;  //!< Σ of the flows into it [J]
    double out = 0; //!< Σ of the flows out of it [J]
    QRectF rect;    //!< the bar
    double throughput() const { return in > out ? in : out; }
};

struct SankeyBand {
    std::size_t flow = 0; //!< index into the flows given
    int from = 0, to = 0; //!< node indices
    double value = 0;     //!< [J]
    bool loop = false;    //!< drawn back over the top (recovery, charging)
    double width = 0;     //!< [px]
    double y0 = 0;        //!< top of the band at the source [px]
    double y1 = 0;        //!< top of the band at the target [px]
    QPainterPath path;    //!< the filled outline
};

//! Sizes the layout works with [px].
struct SankeyMetrics {
    double nodeWidth = 12;
    double labelHeight = 16; //!< the least height a node takes in its column (its label)
    double gap = 6;          //!< between the nodes of a column
    double loopGap = 8;      //!< between the loops over the top, and above the nodes
    double leftMargin = 4;
    double rightMargin = 160; //!< room for the sink column's labels
};

class SankeyLayout {
public:
    //! The kind of a node by its name (powertrain.md §6.3).
    static SankeyNodeKind kindOf(std::string_view id);

    //! Lays out `flows` (flows of value ≤ 0 are left out) in `area`.
    static SankeyLayout compute(const std::vector<pt::Flow>& flows, const QRectF& area,
                                const SankeyMetrics& metrics = {});

    std::vector<SankeyNode> nodes;
    std::vector<SankeyBand> bands;
    int columns = 0;
    //! The net energy drawn from the carriers [J] (storing is negative): Σ over the carrier
    //! nodes of out − in; the reference of every share.
    double carrier = 0;
    double scale = 0;      //!< [px per J]
    double diagramTop = 0; //!< the top of the columns, under the loops [px]

    //! Index of the node called `id`, or −1.
    int find(std::string_view id) const;
    //! The node whose bar (or label slot) contains `p`, else −1.
    int nodeAt(QPointF p) const;
    //! The band under `p` (the topmost: loops over ribbons), else −1.
    int bandAt(QPointF p) const;
};

} // namespace lpg::ui
