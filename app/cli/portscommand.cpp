#include "cli/portscommand.h"

#include "cli/clioptions.h"
#include "terminal/terminal.h"

#include <QSerialPortInfo>
#include <QTextStream>

namespace gs::cli {

int runPorts(const QStringList& arguments)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        QStringLiteral("List the serial ports the system knows: one a line, the path, then what the port says it is. "
                       "Pseudo-terminals (/dev/pts/N) are never listed but work with --port all the same."));
    p.addPositionalArgument(QStringLiteral("ports"), QStringLiteral("The command."));
    if (!parseArguments(p, arguments))
        return ExitConverged;
    rejectExtraArguments(p);
    QTextStream out(terminal(stdout));
    const QList<QSerialPortInfo> ports = QSerialPortInfo::availablePorts();
    for (const QSerialPortInfo& i : ports) {
        QStringList what;
        if (!i.description().isEmpty())
            what << i.description();
        if (!i.manufacturer().isEmpty())
            what << i.manufacturer();
        if (i.hasVendorIdentifier() && i.hasProductIdentifier())
            what << QStringLiteral("%1:%2")
                        .arg(i.vendorIdentifier(), 4, 16, QLatin1Char('0'))
                        .arg(i.productIdentifier(), 4, 16, QLatin1Char('0'));
        if (!i.serialNumber().isEmpty())
            what << QStringLiteral("serial %1").arg(i.serialNumber());
        out << i.systemLocation()
            << (what.isEmpty() ? QString() : QStringLiteral("  ") + what.join(QStringLiteral(", "))) << '\n';
    }
    if (ports.isEmpty())
        QTextStream(terminal(stderr))
            << "no serial ports listed (pseudo-terminals never are: give their path to --port)\n";
    return ExitConverged;
}

}  // namespace gs::cli
