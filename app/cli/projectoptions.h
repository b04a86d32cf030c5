#pragma once
// The project a command works on: --project FILE (or the built-in project) with --robot FILE over its robot, and
// its gait checked against that robot, each refusal naming where the bad value lives.

#include "io/projectfile.h"

#include <QCommandLineParser>

namespace gs::cli {

/// Adds --project FILE.
void addProjectOption(QCommandLineParser& p);
/// The project of --project (or the built-in one) with the robot of --robot, unchecked. A project that starts from
/// the --robot (no --project) has the built-in walk's settings sized to it (io/projectsizing.h); `sizedNote` then
/// says how.
Project projectOptionFrom(const QCommandLineParser& p, QString* sizedNote = nullptr);
/// BadInput naming the --robot file, the project or the option for every problem of `gait` on `robot`.
void checkGaitFor(const QCommandLineParser& p, const GaitParameters& gait, const RobotDescription& robot);

}  // namespace gs::cli
