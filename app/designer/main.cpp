// gaitswarm: the designer window. `gaitswarm [PROJECT.json] [--mode ik|gait]`, or
// `gaitswarm --screenshot FILE.png [--mode ik|gait] [--size WxH] [PROJECT.json]` to render the window without a
// display (designeroptions.h has every option, screenshotter.h how a picture waits for its results). Exit codes: 0,
// or 2 on bad input (and when there is no display to open a window on).

#include "designeroptions.h"
#include "mainwindow.h"
#include "screenshotter.h"
#include "terminal/terminal.h"

#include <QApplication>
#include <QTextStream>

#include <cstdio>
#include <cstring>

namespace {

bool hasArgument(int argc, char* argv[], const char* name)
{
    const size_t n = std::strlen(name);
    for (int i = 1; i < argc; ++i)  // the option itself, or its --name=value form; never a longer option ("-hx")
        if (std::strncmp(argv[i], name, n) == 0 && (argv[i][n] == '\0' || argv[i][n] == '='))
            return true;
    return false;
}

int fail(const QString& message)
{
    QTextStream(gs::terminal(stderr)) << "gaitswarm: " << message << '\n';
    return 2;
}

}  // namespace

int main(int argc, char* argv[])
{
    // Decided before Qt starts: without a display, Qt's xcb plugin would abort the process.
    const bool screenshot = hasArgument(argc, argv, "--screenshot");
    const bool platformGiven = hasArgument(argc, argv, "-platform") || !qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM");
    if (!screenshot && !platformGiven && qEnvironmentVariableIsEmpty("DISPLAY") &&
        qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") && !hasArgument(argc, argv, "--help") &&
        !hasArgument(argc, argv, "-h") && !hasArgument(argc, argv, "--version")) {
        QTextStream(gs::terminal(stderr))
            << "gaitswarm: no display to open the window on (DISPLAY and WAYLAND_DISPLAY "
               "are not set): render it with --screenshot FILE.png, or use gaitswarm-cli\n";
        return 2;
    }
    if (screenshot && !platformGiven)
        qputenv("QT_QPA_PLATFORM", "offscreen");

    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("GaitSwarm"));
    QApplication::setOrganizationName(QStringLiteral("GaitSwarm"));
    QApplication::setApplicationVersion(QStringLiteral(GAITSWARM_VERSION));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/gaitswarm/icons/gaitswarm.svg")));

    const gs::DesignerCommandLine line = gs::parseDesignerCommandLine(QApplication::arguments());
    if (!line.options) {
        if (!line.error.isEmpty())
            return fail(line.error);
        QTextStream(gs::terminal(stdout)) << line.output;
        return line.exitCode;
    }
    const gs::DesignerOptions& o = *line.options;

    gs::MainWindow w(!screenshot);
    if (!o.project.isEmpty())
        if (const QString e = w.model()->open(o.project); !e.isEmpty())
            return fail(e);  // named file and field; nothing opened
    w.model()->setMode(o.mode);
    if (o.chain)
        w.ik()->setChain(*o.chain);
    if (o.target)
        w.ik()->setTarget(*o.target);
    if (o.trace)
        w.ik()->trace(gs::TracePath::SwingArc, o.trace);
    if (!screenshot) {
        w.show();
        return app.exec();
    }
    gs::Screenshotter shot(&w, o);
    QObject::connect(&shot, &gs::Screenshotter::finished, &app, &QCoreApplication::exit, Qt::QueuedConnection);
    shot.start();
    return app.exec();
}
