#include "qualitypanel.h"

#include "base/units.h"
#include "kinematics/modelfactory.h"

#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QTableWidget>
#include <QVBoxLayout>

namespace gs {

QualityPanel::QualityPanel(QWidget* parent)
    : QWidget(parent)
    , m_table(new QTableWidget(0, 2))
    , m_flagged(new QListWidget)
{
    m_table->setHorizontalHeaderLabels({tr("Measure"), tr("Value")});
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_flagged->setObjectName(QStringLiteral("flaggedFrames"));
    auto* box = new QVBoxLayout(this);
    box->addWidget(m_table, 3);
    box->addWidget(new QLabel(tr("Flagged frames (click to go there):")));
    box->addWidget(m_flagged, 2);
    connect(m_flagged, &QListWidget::itemClicked, this,
            [this](QListWidgetItem* item) { Q_EMIT frameActivated(item->data(Qt::UserRole).toInt()); });
}

std::vector<int> QualityPanel::flaggedFrames(const Gait& gait)
{
    std::vector<int> out;
    for (size_t i = 0; i < gait.frames.size(); ++i)
        if (gait.frames[i].status != StopReason::Converged || !gait.frames[i].stable())
            out.push_back(int(i));
    return out;
}

void QualityPanel::setGait(const std::optional<Gait>& gait, const QString& error)
{
    m_table->setRowCount(0);
    m_flagged->clear();
    const auto row = [&](const QString& name, const QString& value, bool bad = false) {
        const int r = m_table->rowCount();
        m_table->insertRow(r);
        m_table->setItem(r, 0, new QTableWidgetItem(name));
        auto* v = new QTableWidgetItem(value);
        if (bad)
            v->setForeground(QColor(220, 30, 30));
        m_table->setItem(r, 1, v);
    };
    if (!gait) {
        row(tr("walk"), error.isEmpty() ? tr("none") : error, !error.isEmpty());
        return;
    }
    const QualityReport& q = gait->quality;
    row(tr("result"), q.ok() ? tr("ok: every frame converged and stable") : tr("FLAGGED"), !q.ok());
    row(tr("converged"), tr("%1 of %2 frames").arg(q.frames - q.framesNotConverged).arg(q.frames),
        q.framesNotConverged > 0);
    row(tr("stable (COM over the support)"), tr("%1 of %2 frames").arg(q.frames - q.framesUnstable).arg(q.frames),
        q.framesUnstable > 0);
    row(tr("min COM margin"), tr("%1 mm").arg(q.minComMargin * 1000, 0, 'f', 1), q.minComMargin < 0);
    row(tr("min ZMP margin"),
        tr("%1 mm (%2 frames outside)").arg(q.minZmpMargin * 1000, 0, 'f', 1).arg(q.framesZmpOutside));
    row(tr("max COM error"), tr("%1 µm").arg(q.maxComError * 1e6, 0, 'g', 3));
    row(tr("max swing-foot error"), tr("%1 µm").arg(q.maxSwingError * 1e6, 0, 'g', 3));
    row(tr("max joint step"), tr("%1°").arg(radToDeg(q.maxJointStep), 0, 'f', 2));
    row(tr("max joint speed"),
        tr("%1°/s (%2 frames over the limit)").arg(radToDeg(q.maxJointSpeed), 0, 'f', 0).arg(q.framesOverSpeed),
        q.framesOverSpeed > 0);
    row(tr("re-rooting jump"), tr("%1 µm").arg(q.maxRerootJump * 1e6, 0, 'g', 3));
    const auto model = makeModel(gait->robot);
    for (size_t j = 0; j < q.limitHits.size() && j < model->joints().size(); ++j)
        if (q.limitHits[j] > 0)
            row(tr("on a limit: %1").arg(model->joints()[j].name), tr("%1 non-converged frames").arg(q.limitHits[j]),
                true);
    row(tr("solver"), tr("%1 FK evaluations, %2 ms").arg(q.evaluations).arg(q.timeMs, 0, 'f', 1));
    for (int f : flaggedFrames(*gait)) {
        const GaitFrame& fr = gait->frames[size_t(f)];
        auto* item = new QListWidgetItem(tr("frame %1 at %2 s: %3%4")
                                             .arg(f + 1)  // counted from 1, as the timeline counts them
                                             .arg(fr.time, 0, 'f', 2)
                                             .arg(nameOf(fr.status))
                                             .arg(fr.stable() ? QString() : tr(", unstable")));
        item->setData(Qt::UserRole, f);
        item->setForeground(QColor(220, 30, 30));
        m_flagged->addItem(item);
    }
    m_table->resizeColumnToContents(0);
}

}  // namespace gs
