#pragma once

// What the pose view draws, described by the machine in model coordinates so the GUI needs no
// machine-specific code: links, cylinders between their pins, bodies, wheels, the payload.

#include <string>
#include <vector>

namespace lpg {

struct Point2 {
    double x = 0; //!< [m]
    double y = 0; //!< [m]
};

enum class ShapeKind {
    Ground,   //!< ground line (polyline)
    Body,     //!< rigid body outline (closed polygon): frames, cabs, counterweights
    Link,     //!< a structural link (polyline drawn with `size` as width): boom, arm, mast
    Cylinder, //!< hydraulic cylinder between two pins (2 points: base, rod end)
    Pin,      //!< a joint (1 point), labelled
    Wheel,    //!< a wheel or track roller (1 point = centre, `size` = radius)
    Payload,  //!< the payload (closed polygon), drawn filled
    Axis      //!< an axis line (polyline, dash-dotted): the slew axis
};

struct PoseShape {
    ShapeKind kind = ShapeKind::Body;
    std::string actuator; //!< colour key shared with the charts ("boom", "swing", …), "" = neutral
    std::vector<Point2> points; //!< vertices [m]
    double size = 0;            //!< link width or wheel radius [m]
    std::string label;          //!< pin name ("A" … "E") or a short caption
};

struct PoseDrawing {
    std::vector<PoseShape>
        side; //!< side view: x forward, y up, origin at the machine's reference pin [m]
    std::vector<PoseShape> top; //!< top view: x forward, y to the left, origin on the slew axis [m]
    Point2 tip;                 //!< the tool point in the side view [m]
    bool has_top = false;       //!< the machine slews (a top view makes sense)
};

} // namespace lpg
