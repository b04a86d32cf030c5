#pragma once

#include <QStringList>

namespace gs::cli {

/// `gaitswarm-cli solve ...`: one IK-PSO solve. Returns the exit code.
int runSolve(const QStringList& arguments);
/// `gaitswarm-cli demo ...`: the default robot's swing foot along one step, frame by frame.
int runDemo(const QStringList& arguments);

}  // namespace gs::cli
