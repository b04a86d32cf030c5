#include "ik/ikfields.h"

#include "base/units.h"

namespace gs {

namespace {
using S = IkSettings;
const Field<S> kFields[] = {
    {{.key = "tolerance_m",
      .min = 1e-12,
      .max = 0.1,
      .unit = "m",
      .description = "Converged when every point goal is within this distance: an absolute length, the only one "
                     "the solver does not scale with the robot.",
      .cli = "tolerance"},
     [](const S& s) { return s.tolerance; },
     [](S& s, double v) { s.tolerance = v; }},
    {{.key = "angle_tolerance_deg",
      .min = 1e-10,
      .max = 90,
      .unit = "degrees",
      .description = "Converged when every angle goal is within this angle.",
      .scale = kRadPerDeg},
     [](const S& s) { return s.angleTolerance; },
     [](S& s, double v) { s.angleTolerance = v; }},
    {{.key = "refine",
      .type = FieldType::Boolean,
      .description = "Polish the swarm's best with bounded damped least squares; false gives pure PSO."},
     [](const S& s) { return s.refine ? 1.0 : 0.0; },
     [](S& s, double v) { s.refine = v != 0.0; }},
    {{.key = "refine_below",
      .min = 0,
      .max = 10,
      .minOpen = true,
      .description = "Refine once the swarm's best misses its targets by less than this fraction of the robot's "
                     "length (a chain's reach, a biped's leg), on average; angles by this many radians. Scale-free."},
     [](const S& s) { return s.refineBelow; },
     [](S& s, double v) { s.refineBelow = v; }},
    {{.key = "refine_starts",
      .type = FieldType::Integer,
      .min = 1,
      .max = 100000,
      .description = "When the swarm is new (first evaluation, each restart): refinements from its best particles, "
                     "best first, each apart from every local minimum found so far, until one converges."},
     [](const S& s) { return double(s.refineStarts); },
     [](S& s, double v) { s.refineStarts = int(v); }},
    {{.key = "refine_every",
      .type = FieldType::Integer,
      .min = 1,
      .max = 100000,
      .description = "At most one refinement per this many iterations."},
     [](const S& s) { return double(s.refineEvery); },
     [](S& s, double v) { s.refineEvery = int(v); }},
    {{.key = "refine_iterations",
      .type = FieldType::Integer,
      .min = 1,
      .max = 10000,
      .description = "Damped least-squares iterations of each refinement."},
     [](const S& s) { return double(s.refineMaxIterations); },
     [](S& s, double v) { s.refineMaxIterations = int(v); }},
};
}  // namespace

FieldTable<IkSettings> ikFields() { return kFields; }

}  // namespace gs
