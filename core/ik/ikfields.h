#pragma once
// The IK settings' own fields (beside the PSO ones, in the same "pso" section of project and gait files).

#include "base/fieldtable.h"
#include "ik/iksettings.h"

namespace gs {

/// tolerance_m, angle_tolerance_deg, refine, refine_below, refine_starts, refine_every, refine_iterations.
FieldTable<IkSettings> ikFields();

}  // namespace gs
