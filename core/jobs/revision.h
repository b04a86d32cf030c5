#pragma once
// Provenance of a background result: what it was computed from. The owners of the inputs keep one counter per
// kind of input and advance it whenever that input changes (in the designer, the project model the project and walk
// counters, the IK controller the playground's problem); every request carries the counters as they were when it
// was made, its result comes back with them (JobTicket), and the owner accepts the result only when the counter it
// depends on is still the same. A result of an older project, IK model or walk is never shown, whatever the lanes'
// timing.

#include <QtGlobal>

namespace gs {

struct Revision {
    quint64 project = 0;  ///< advances with every change of the project: an edit, an undo or redo, a load
    quint64 ikModel = 0;  ///< the IK playground's problem: its model (robot, chain), solver settings and goal kind
    quint64 walk = 0;     ///< the walk's inputs: the robot and the gait parameters (a walk, and what is made of it)
    bool operator==(const Revision&) const = default;
};

/// A job as its reports name it: the lane's id for it (superseding, discarding) and the revision it was made from
/// (provenance, checked by the owner).
struct JobTicket {
    quint64 id = 0;
    Revision from;
};

}  // namespace gs
