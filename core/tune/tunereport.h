#pragma once
// A tuning run's report, as `gaitswarm-cli tune` prints it (text, or one JSON object with --json): the tuned walk
// against the walk it started from, side by side (docs/tuning.md). The designer's tuning dialog lays the same
// TuneResult out in a table of its own (widgets/tunedialog.cpp) and takes scoreUnit() from here.

#include "tune/tuner.h"

#include <QJsonObject>
#include <QString>

namespace gs {

/// "m/s" for speed, "" for the shares.
QString scoreUnit(TuneObjective o);

/// {ok, objective, score, score_unit, start_score, feasible_start, constraints: [{name, value, limit, unit, kind,
/// met, detail}], start_constraints, parameters: {path: {before, after, lo, hi}}, worlds: [...], evaluations,
/// time_s, threads, seed, steps, stop_reason, cancelled}.
QJsonObject tuneReportToJson(const TuneResult& r);
/// The same as lines of text.
QString tuneReportText(const TuneResult& r);

}  // namespace gs
