#pragma once
// The designer's command line: `gaitswarm [PROJECT.json] [--mode ik|gait] ...` and the screenshot options, parsed
// with QCommandLineParser and checked, each refusal naming the option and its value.

#include "ikcontroller.h"
#include "projectmodel.h"

#include <QSize>
#include <QString>
#include <QStringList>

#include <optional>

namespace gs {

struct DesignerOptions {
    QString project;  ///< empty: the built-in project
    DesignMode mode = DesignMode::Ik;
    std::optional<IkChain> chain;
    std::optional<Eigen::Vector2d> target;  ///< m
    int trace = 0;                          ///< poses along the swing arc (0: none)
    // --screenshot and what it shows
    QString screenshot;  ///< empty: open the window
    QSize size{1280, 800};
    bool viewOnly = false;
    int frame = -1;  ///< the gait designer's frame (-1: as it is)
    bool physics = false;
    int swarm = -1;  ///< the stepped swarm after this many iterations (-1: none)
};

struct DesignerCommandLine {
    std::optional<DesignerOptions> options;  ///< none: exit with `exitCode` after printing `output` or `error`
    QString output;                          ///< --help, --version: for stdout
    QString error;                           ///< bad input: for stderr, naming the option and the value
    int exitCode = 0;
};

/// Parses `arguments` (the program's name first). Call after QApplication exists (for the version).
DesignerCommandLine parseDesignerCommandLine(const QStringList& arguments);

}  // namespace gs
