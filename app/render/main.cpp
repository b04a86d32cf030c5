// gaitswarm-render: a gait file (or the built-in walk) drawn to a PNG, without the designer window.

#include "bipedpainter.h"
#include "io/gaitfile.h"
#include "io/projectfile.h"
#include "pngfile.h"
#include "terminal/terminal.h"

#include <QCommandLineParser>
#include <QGuiApplication>
#include <QTextStream>

int main(int argc, char* argv[])
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");  // draws into an image: no display needed
    QGuiApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("gaitswarm-render"));
    QTextStream err(gs::terminal(stderr));
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Draw a walk to a PNG: stick figures along the ground, the COM path, and below, the COM, its reference and "
        "the ZMP against the support polygon over time. Exit codes: 0 written, 2 bad input."));
    const QCommandLineOption help = p.addHelpOption();
    p.addOptions({
        {QStringLiteral("gait"),
         QStringLiteral("Gait JSON file (gaitswarm-cli gait --out FILE.json). Default: the built-in walk."),
         QStringLiteral("FILE")},
        {QStringLiteral("out"), QStringLiteral("PNG file to write (required)."), QStringLiteral("FILE.png")},
        {QStringLiteral("every"), QStringLiteral("Draw every Nth frame (default 20)."), QStringLiteral("N"),
         QStringLiteral("20")},
        {QStringLiteral("size"), QStringLiteral("Image size in pixels (default 1200x600)."), QStringLiteral("WxH"),
         QStringLiteral("1200x600")},
    });
    if (!p.parse(QCoreApplication::arguments())) {
        err << "gaitswarm-render: " << p.errorText() << '\n';
        return 2;
    }
    if (p.isSet(help)) {
        QTextStream(gs::terminal(stdout)) << p.helpText();
        return 0;
    }
    const auto fail = [&](const QString& m) {
        err << "gaitswarm-render: " << m << '\n';
        return 2;
    };
    if (!p.isSet(QStringLiteral("out")))
        return fail(QStringLiteral("--out FILE.png is required"));
    bool okEvery = false;
    const int every = p.value(QStringLiteral("every")).toInt(&okEvery);
    if (!okEvery || every < 1)
        return fail(QStringLiteral("--every %1: must be a whole number >= 1").arg(p.value(QStringLiteral("every"))));
    const QStringList wh = p.value(QStringLiteral("size")).split(u'x');
    bool okW = false, okH = false;
    const QSize size(wh.value(0).toInt(&okW), wh.value(1).toInt(&okH));
    if (wh.size() != 2 || !okW || !okH || size.width() < 200 || size.height() < 150 || size.width() > 8000 ||
        size.height() > 8000)
        return fail(QStringLiteral("--size %1: expected WxH with 200 <= W <= 8000, 150 <= H <= 8000")
                        .arg(p.value(QStringLiteral("size"))));

    // The PNG never replaces the gait it draws, a device node or a folder; its folder must exist.
    std::vector<gs::LabelledPath> inputs;
    if (p.isSet(QStringLiteral("gait")))
        inputs.push_back({QStringLiteral("--gait"), p.value(QStringLiteral("gait"))});
    if (const QString e = gs::checkOutputs(inputs, {{QStringLiteral("--out"), p.value(QStringLiteral("out"))}});
        !e.isEmpty())
        return fail(e);

    gs::Gait gait;
    if (p.isSet(QStringLiteral("gait"))) {
        gs::GaitLoad l = gs::loadGaitJson(p.value(QStringLiteral("gait")));
        if (!l.gait)
            return fail(l.error);
        gait = std::move(*l.gait);
    } else {
        const gs::Project pr = gs::defaultProject();
        gs::GaitOutcome o = gs::generateGait(pr.robot, pr.gait);
        if (!o.gait)
            return fail(o.error);
        gait = std::move(*o.gait);
    }
    const QImage img = gs::renderGait(gait, size, every);
    const QString out = p.value(QStringLiteral("out"));
    // Encoded in memory, then a checked write through QSaveFile: a short write (full disk, file size limit) leaves
    // the old file as it was.
    if (const QString e = gs::savePngFile(img, out); !e.isEmpty())
        return fail(e);
    QTextStream(gs::terminal(stdout)) << "written     " << out << '\n';
    return 0;
}
