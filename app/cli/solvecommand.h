#pragma once

#include <QStringList>

namespace gs::cli {

/// `gaitswarm-cli solve ...`: one IK-PSO solve. Returns the exit code.
int runSolve(const QStringList& arguments);

}  // namespace gs::cli
