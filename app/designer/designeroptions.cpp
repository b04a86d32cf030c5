#include "designeroptions.h"

#include <QCommandLineParser>
#include <QCoreApplication>

namespace gs {

namespace {

QCommandLineParser& describe(QCommandLineParser& p)
{
    p.setApplicationDescription(
        QStringLiteral("GaitSwarm, the biped gait designer. Opens PROJECT.json (default: the built-in project).\n"
                       "Exit codes: 0, 2 bad input (or no display without --screenshot)."));
    p.addHelpOption();
    p.addVersionOption();
    p.addPositionalArgument(QStringLiteral("project"), QStringLiteral("Project file (docs/project-file.md)."),
                            QStringLiteral("[PROJECT.json]"));
    p.addOptions({
        {QStringLiteral("mode"),
         QStringLiteral("Start in the IK playground (ik, default) or the gait designer (gait)."),
         QStringLiteral("ik|gait"), QStringLiteral("ik")},
        {QStringLiteral("screenshot"),
         QStringLiteral("Render the whole window, once the first solve or walk is done, to FILE.png and exit (no "
                        "display needed)."),
         QStringLiteral("FILE.png")},
        {QStringLiteral("size"), QStringLiteral("With --screenshot: the window size (default 1280x800)."),
         QStringLiteral("WxH"), QStringLiteral("1280x800")},
        {QStringLiteral("chain"),
         QStringLiteral(
             "The IK playground's chain: robot (default), free-arm (the paper's Fig. 5) or swing-leg (Fig. 6)."),
         QStringLiteral("NAME")},
        {QStringLiteral("target"), QStringLiteral("The IK playground's target, metres."), QStringLiteral("X,Y")},
        {QStringLiteral("trace"),
         QStringLiteral("Trace N poses along the swing arc to the target and keep them drawn (Fig. 6)."),
         QStringLiteral("N")},
        {QStringLiteral("view-only"), QStringLiteral("With --screenshot: the robot view alone, not the whole window.")},
        {QStringLiteral("frame"), QStringLiteral("The gait designer's frame to show (from 0)."), QStringLiteral("N")},
        {QStringLiteral("physics"),
         QStringLiteral("With --screenshot: try the walk in physics first (Try in physics).")},
        {QStringLiteral("swarm"),
         QStringLiteral(
             "With --screenshot: the paper's pure swarm after N iterations (eq. 9-10), every particle drawn, "
             "the best in red (Fig. 5)."),
         QStringLiteral("N")},
    });
    return p;
}

/// An integer option within [lo, hi]; empty when it is, else the refusal.
QString intOption(const QCommandLineParser& p, const QString& name, int lo, int hi, const QString& expected, int& out)
{
    if (!p.isSet(name))
        return QString();
    bool ok = false;
    out = p.value(name).toInt(&ok);
    if (!ok || out < lo || out > hi)
        return QStringLiteral("--%1 %2: expected %3").arg(name, p.value(name), expected);
    return QString();
}

/// The options after the parse; empty when all are good, else the first refusal.
QString check(const QCommandLineParser& p, DesignerOptions& o)
{
    const QString mode = p.value(QStringLiteral("mode"));
    if (mode != QLatin1String("ik") && mode != QLatin1String("gait"))
        return QStringLiteral("--mode %1: expected ik or gait").arg(mode);
    o.mode = mode == QLatin1String("gait") ? DesignMode::Gait : DesignMode::Ik;
    if (p.positionalArguments().size() > 1)
        return QStringLiteral("unexpected argument \"%1\" (one project at most)").arg(p.positionalArguments().at(1));
    o.project = p.positionalArguments().value(0);
    const QStringList wh = p.value(QStringLiteral("size")).split(u'x');
    bool okW = false, okH = false;
    o.size = QSize(wh.value(0).toInt(&okW), wh.value(1).toInt(&okH));
    if (wh.size() != 2 || !okW || !okH || o.size.width() < 400 || o.size.height() < 300 || o.size.width() > 8000 ||
        o.size.height() > 8000)
        return QStringLiteral("--size %1: expected WxH with 400 <= W <= 8000, 300 <= H <= 8000")
            .arg(p.value(QStringLiteral("size")));
    o.screenshot = p.value(QStringLiteral("screenshot"));
    if (p.isSet(QStringLiteral("screenshot")) && !o.screenshot.endsWith(QLatin1String(".png"), Qt::CaseInsensitive))
        return QStringLiteral("--screenshot %1: the file must end in .png").arg(o.screenshot);
    if (p.isSet(QStringLiteral("chain"))) {
        const QString c = p.value(QStringLiteral("chain"));
        if (c == QLatin1String("robot"))
            o.chain = IkChain::RobotLeg;
        else if (c == QLatin1String("free-arm"))
            o.chain = IkChain::FreeArm;
        else if (c == QLatin1String("swing-leg"))
            o.chain = IkChain::SwingLeg;
        else
            return QStringLiteral("--chain %1: expected robot, free-arm or swing-leg").arg(c);
    }
    if (p.isSet(QStringLiteral("target"))) {
        const QStringList xy = p.value(QStringLiteral("target")).split(u',');
        bool okX = false, okY = false;
        const Eigen::Vector2d t(xy.value(0).toDouble(&okX), xy.value(1).toDouble(&okY));
        if (xy.size() != 2 || !okX || !okY || !t.allFinite() || t.cwiseAbs().maxCoeff() > 100.0)
            return QStringLiteral("--target %1: expected X,Y in metres").arg(p.value(QStringLiteral("target")));
        o.target = t;
    }
    o.viewOnly = p.isSet(QStringLiteral("view-only"));
    o.physics = p.isSet(QStringLiteral("physics"));
    for (const QString& e :
         {intOption(p, QStringLiteral("swarm"), 0, 5000, QStringLiteral("0 to 5000 iterations"), o.swarm),
          intOption(p, QStringLiteral("frame"), 0, INT_MAX, QStringLiteral("a frame number from 0"), o.frame),
          intOption(p, QStringLiteral("trace"), 2, 200, QStringLiteral("2 to 200 poses"), o.trace)})
        if (!e.isEmpty())
            return e;
    return QString();
}

}  // namespace

DesignerCommandLine parseDesignerCommandLine(const QStringList& arguments)
{
    DesignerCommandLine out;
    QCommandLineParser p;
    describe(p);
    if (!p.parse(arguments)) {
        out.error = p.errorText();
        out.exitCode = 2;
        return out;
    }
    if (p.isSet(QStringLiteral("help"))) {
        out.output = p.helpText();
        return out;
    }
    if (p.isSet(QStringLiteral("version"))) {
        out.output = QStringLiteral("gaitswarm %1\n").arg(QCoreApplication::applicationVersion());
        return out;
    }
    DesignerOptions o;
    out.error = check(p, o);
    if (out.error.isEmpty())
        out.options = o;
    else
        out.exitCode = 2;
    return out;
}

}  // namespace gs
