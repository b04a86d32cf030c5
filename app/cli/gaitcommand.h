#pragma once

#include <QStringList>

namespace gs::cli {

/// `gaitswarm-cli gait ...`: generate a walk, write it, print the quality report. Returns the exit code.
int runGait(const QStringList& arguments);
/// `gaitswarm-cli demo`: the default project's walk, printed frame by frame (nothing written).
int runDemo(const QStringList& arguments);

}  // namespace gs::cli
