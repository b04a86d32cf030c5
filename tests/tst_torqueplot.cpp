// The physics check's torque plot as a real widget under the offscreen platform: its curves against the simulation
// it shows, the weakest servo's stall lines, the palette followed at run time (a theme switch), and the buffer at
// the screen's device pixel ratio. Run again with QT_SCALE_FACTOR=2 (tst_torqueplot_dpr2) for high DPI.

#include "plotstyle.h"
#include "support/plotsupport.h"  // QCustomPlot, grabbed(), pixelAt(), darkPalette()
#include "torqueplot.h"

#include <QTest>

#include <cmath>

using namespace gs;
using namespace gs::plotsupport;

namespace {
/// Six joints' torques over 2 s, and stall torques of 0.3-0.8 N m.
SimResult madeUpSimulation()
{
    SimResult sim;
    for (int k = 0; k <= 200; ++k) {
        SimFrame f;
        f.time = 0.01 * k;
        for (int j = 0; j < 6; ++j)
            f.torques[j] = 0.25 * std::sin(f.time * (j + 1));
        sim.frames.push_back(f);
    }
    for (int j = 0; j < 6; ++j) {
        SimJointReport r;
        r.servo.joint = QStringLiteral("joint%1").arg(j);
        r.servo.stallTorque = 0.3 + 0.1 * j;
        sim.report.joints.push_back(r);
    }
    return sim;
}
}  // namespace

class TestTorquePlot : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void curvesAndStallLines()
    {
        const SimResult sim = madeUpSimulation();
        TorquePlot plot;
        plot.setSimulation(sim);
        QCustomPlot* p = plot.customPlot();
        QCOMPARE(p->graphCount(), 8);  // six joints, the stall torque both ways
        QCOMPARE(p->graph(2)->data()->size(), 201);
        QCOMPARE(p->graph(2)->data()->at(150)->value, sim.frames[150].torques[2]);
        QCOMPARE(p->graph(6)->data()->at(0)->value, 0.3);  // the weakest servo's
        QCOMPARE(p->graph(7)->data()->at(0)->value, -0.3);
        plot.setSimulation(std::nullopt);
        QCOMPARE(p->graphCount(), 0);
    }

    void followsThePaletteAndTheScreen()
    {
        TorquePlot plot;
        plot.resize(600, 300);
        plot.show();
        plot.setSimulation(madeUpSimulation());
        if (qEnvironmentVariable("QT_SCALE_FACTOR") == QStringLiteral("2"))
            QCOMPARE(plot.devicePixelRatioF(), 2.0);
        QCOMPARE(plot.customPlot()->bufferDevicePixelRatio(), plot.devicePixelRatioF());  // sharp on the screen
        const auto corner = [&] {
            plot.customPlot()->replot();
            return pixelAt(grabbed(plot), QPointF(plot.width() - 2, 2)).rgb();
        };
        QCOMPARE(corner(), plotstyle::background(plot.palette()).rgb());
        // A theme change at run time: the background and the axes follow.
        plot.setPalette(darkPalette());
        QCOMPARE(corner(), plotstyle::background(darkPalette()).rgb());
        QCOMPARE(plot.customPlot()->xAxis->tickLabelColor(), plotstyle::foreground(darkPalette()));
        QVERIFY(plotstyle::background(darkPalette()).rgb() != plotstyle::background(QPalette()).rgb());
    }
};

QTEST_MAIN(TestTorquePlot)
#include "tst_torqueplot.moc"
