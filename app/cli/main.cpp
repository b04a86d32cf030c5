// gaitswarm-cli: IK-PSO, gait generation and the physics check without a GUI.

#include "cli/capturecommand.h"
#include "cli/clioptions.h"
#include "cli/exportcommand.h"
#include "cli/fieldscommand.h"
#include "cli/gaitcommand.h"
#include "cli/importurdfcommand.h"
#include "cli/portscommand.h"
#include "cli/simulatecommand.h"
#include "cli/solvecommand.h"
#include "cli/streamcommand.h"
#include "cli/tunecommand.h"
#include "terminal/terminal.h"

#include <QCoreApplication>
#include <QTextStream>

int main(int argc, char* argv[])
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("gaitswarm-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(GAITSWARM_VERSION));
    const QStringList args = QCoreApplication::arguments();
    const QString command = args.size() > 1 ? args.at(1) : QString();
    QTextStream err(gs::terminal(stderr));
    const QString usage = QStringLiteral(
        "Usage: gaitswarm-cli COMMAND [options]\n\n"
        "Commands:\n"
        "  solve     inverse kinematics of one target (gaitswarm-cli solve --help)\n"
        "  gait      generate a walk of N steps and write it (gaitswarm-cli gait --help)\n"
        "  simulate  a gait on a simulated robot: walked or fell (gaitswarm-cli simulate --help)\n"
        "  tune      search the gait's fields in physics for the fastest walk that walks (gaitswarm-cli tune --help)\n"
        "  demo      the built-in walk on the default robot, printed (nothing written)\n"
        "  stream    stream a gait file to a servo controller (gaitswarm-cli stream --help)\n"
        "  ports     list the serial ports\n"
        "  capture   read the robot's present pose in joint degrees (gaitswarm-cli capture --help)\n"
        "  export    a gait as code for the robot's controller: sketch, script, header (gaitswarm-cli export --help)\n"
        "  import-urdf  a biped's URDF imported as a robot file (gaitswarm-cli import-urdf --help)\n"
        "  fields    every project/gait file field: default, range, unit, meaning (--markdown for tables)\n\n"
        "Exit codes: 0 success (converged, walked, streamed, read), 1 ran but not ok (not converged, fell, stopped "
        "early, read failed; the result still printed), 2 bad input.\n");
    try {
        if (command == QLatin1String("solve"))
            return gs::cli::runSolve(args);
        if (command == QLatin1String("gait"))
            return gs::cli::runGait(args);
        if (command == QLatin1String("simulate"))
            return gs::cli::runSimulate(args);
        if (command == QLatin1String("tune"))
            return gs::cli::runTune(args);
        if (command == QLatin1String("demo"))
            return gs::cli::runDemo(args);
        if (command == QLatin1String("stream"))
            return gs::cli::runStream(args);
        if (command == QLatin1String("ports"))
            return gs::cli::runPorts(args);
        if (command == QLatin1String("capture"))
            return gs::cli::runCapture(args);
        if (command == QLatin1String("export"))
            return gs::cli::runExport(args);
        if (command == QLatin1String("fields"))
            return gs::cli::runFields(args);
        if (command == QLatin1String("import-urdf"))
            return gs::cli::runImportUrdf(args);
        if (command.startsWith(QLatin1String("--help")) || command == QLatin1String("-h") ||
            command == QLatin1String("help")) {
            QTextStream(gs::terminal(stdout)) << usage;
            return 0;
        }
        if (command == QLatin1String("--version")) {
            QTextStream(gs::terminal(stdout)) << "gaitswarm-cli " << QCoreApplication::applicationVersion() << '\n';
            return 0;
        }
        err << (command.isEmpty() ? QStringLiteral("gaitswarm-cli: no command given\n\n")
                                  : QStringLiteral("gaitswarm-cli: unknown command \"%1\"\n\n").arg(command))
            << usage;
        return gs::cli::ExitBadInput;
    } catch (const gs::cli::BadInput& e) {
        for (const QString& line : e.message.split(u'\n'))  // every problem on its own line
            err << "gaitswarm-cli: " << line << '\n';
        return gs::cli::ExitBadInput;
    }
}
