#include "tunedialog.h"

#include "fieldform.h"
#include "gait/gaitfields.h"
#include "plaintext.h"
#include "plotstyle.h"
#include "tune/tunereport.h"
#include "tunewalkview.h"
#include "walkcontroller.h"

#include "qcustomplotinclude.h"

#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace gs {

namespace {

/// A bound's box: it shows `value` as a person reads it (0.001, 1e+06; not 1000000.000) and keeps it exact until
/// edited (boundValue()).
QDoubleSpinBox* boundBox(const FieldInfo& f, double value)
{
    auto* b = new NumberBox;
    b->setRange(f.min, f.max);
    b->setSingleStep(std::isfinite(f.max - f.min) ? std::pow(10.0, std::floor(std::log10((f.max - f.min) / 100)))
                                                  : 1.0);
    b->setValue(value);
    b->setProperty("exact", value);
    b->setProperty("shown", b->value());
    b->setSuffix(*f.unit ? QStringLiteral(" ") + QLatin1String(f.unit) : QString());
    b->setFrame(false);
    return b;
}

/// What a bound's box says: the exact default while it still shows it, else the value typed.
double boundValue(const QDoubleSpinBox* b)
{
    return b->value() == b->property("shown").toDouble() ? b->property("exact").toDouble() : b->value();
}

QString number(double v) { return std::isfinite(v) ? QString::number(v, 'g', 4) : QStringLiteral("-"); }

QString bestCaption(double score, TuneObjective objective, bool feasible)
{
    return TuneDialog::tr("best so far: %1 %2%3")
        .arg(number(score), scoreUnit(objective), feasible ? QString() : TuneDialog::tr(", breaks a constraint"));
}

}  // namespace

TuneDialog::TuneDialog(WalkController* walk, QWidget* parent)
    : QDialog(parent)
    , m_model(walk->projectModel())
    , m_walkController(walk)
    , m_jobs(this)
    , m_finalWalk(this, 1)
{
    setWindowTitle(tr("Tune the walk"));
    setObjectName(QStringLiteral("tuneDialog"));
    buildForm();
    connect(&m_jobs, &TuneJobs::progress, this, &TuneDialog::onProgress);
    connect(&m_jobs, &TuneJobs::bestWalk, this, &TuneDialog::onBestWalk);
    connect(&m_jobs, &TuneJobs::finished, this, &TuneDialog::onFinished);
    connect(&m_finalWalk, &GaitJobs::finished, this, [this](const JobTicket& t, const GaitOutcome& o) {
        if (current(t) && o.gait && m_result)
            m_walk->setWalk(*o.gait,
                            bestCaption(m_result->best.score, m_result->settings.objective, m_result->best.feasible));
    });
    // An edit of the project makes a run of the old one stale: the run is discarded, a result can no longer be
    // applied.
    connect(m_model, &ProjectModel::projectChanged, this, [this] {
        if (running() && m_startedFrom != m_model->revision().project) {
            m_jobs.cancel();
            m_status->setText(tr("The project changed while tuning: the run was for the old project and was "
                                 "discarded. Start again to tune the project as it is now."));
        }
        updateButtons();
    });
    fillParameters();
    updateButtons();
}

TuneDialog::~TuneDialog()
{
    m_jobs.cancel();
    m_finalWalk.cancel();
}

void TuneDialog::buildForm()
{
    auto* top = new QHBoxLayout;
    top->addWidget(buildSettings(), 2);
    top->addWidget(buildResults(), 3);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top, 1);
    layout->addWidget(buildButtons());
    resize(960, 640);
}

QWidget* TuneDialog::buildSettings()
{
    auto* settings = new QGroupBox(tr("What to tune"));
    auto* form = new QFormLayout(settings);
    m_objective = new QComboBox;
    m_objective->setObjectName(QStringLiteral("objective"));
    m_objective->addItem(tr("Speed (fastest walk)"), QStringLiteral("speed"));
    m_objective->addItem(tr("Cost of transport (most efficient, at the project's step length)"),
                         QStringLiteral("cost_of_transport"));
    m_objective->addItem(tr("Margin (safest: ZMP margin and torque headroom)"), QStringLiteral("margin"));
    connect(m_objective, &QComboBox::currentIndexChanged, this, &TuneDialog::fillParameters);
    form->addRow(tr("Objective"), m_objective);
    const TuneSettings d;
    auto spin = [&](const char* name, int lo, int hi, int value, const QString& tip) {
        auto* s = new QSpinBox;
        s->setObjectName(QLatin1String(name));
        s->setRange(lo, hi);
        s->setValue(value);
        s->setToolTip(tip);
        return s;
    };
    m_steps = spin("steps", 1, 1000, d.steps, tr("Every candidate walks this many steps"));
    m_robust = spin("robust", 1, 32, d.robustness.worlds,
                    tr("Worlds each walk must walk in: friction x0.6-1.4, masses +-10%, stall torque -20% in the "
                       "worst (docs/tuning.md); 1 is the plain world"));
    m_evaluations = spin("evaluations", 1, 10000000, int(d.evaluations), tr("Candidate walks to judge"));
    m_threads = spin("threads", 0, 1024, 0, tr("Threads judging candidates"));
    m_threads->setSpecialValueText(tr("one per core"));
    m_seed = spin("seed", 0, 1000000000, int(d.seed), tr("The swarm's seed: the same seed, the same result"));
    m_timeBudget = new QDoubleSpinBox;
    m_timeBudget->setObjectName(QStringLiteral("timeBudget"));
    m_timeBudget->setRange(0, 1e6);
    m_timeBudget->setSuffix(tr(" s"));
    m_timeBudget->setSpecialValueText(tr("none"));
    form->addRow(tr("Steps"), m_steps);
    form->addRow(tr("Worlds"), m_robust);
    form->addRow(tr("Walks to judge"), m_evaluations);
    form->addRow(tr("Time budget"), m_timeBudget);
    form->addRow(tr("Threads"), m_threads);
    form->addRow(tr("Seed"), m_seed);
    m_parameters = new QTableWidget(0, 3);
    m_parameters->setObjectName(QStringLiteral("parameters"));
    m_parameters->setHorizontalHeaderLabels({tr("Vary"), tr("From"), tr("To")});
    m_parameters->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_parameters->verticalHeader()->hide();
    form->addRow(m_parameters);
    return settings;
}

QWidget* TuneDialog::buildResults()
{
    m_progress = new QProgressBar;
    m_progress->setObjectName(QStringLiteral("progress"));
    m_status = plainLabel(tr("Start runs the swarm: every candidate walk is generated and simulated in each world."));
    m_status->setWordWrap(true);
    m_plot = new QCustomPlot;
    m_plot->setMinimumHeight(140);
    m_plot->addGraph();
    m_plot->graph(0)->setLineStyle(QCPGraph::lsStepLeft);
    m_plot->graph(0)->setPen(QPen(plotstyle::kLeft, 2));
    m_plot->xAxis->setLabel(tr("walks judged"));
    m_plot->yAxis->setLabel(tr("best score"));
    plotstyle::applyPalette(*m_plot, palette());
    m_walk = new TuneWalkView;
    m_walk->setObjectName(QStringLiteral("bestWalk"));
    m_report = new QTableWidget(0, 4);
    m_report->setObjectName(QStringLiteral("report"));
    m_report->setHorizontalHeaderLabels({tr("Check"), tr("Start"), tr("Tuned"), tr("Limit")});
    m_report->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_report->verticalHeader()->hide();
    m_report->setEditTriggers(QAbstractItemView::NoEditTriggers);

    auto* results = new QWidget;
    auto* rl = new QVBoxLayout(results);
    rl->addWidget(m_progress);
    rl->addWidget(m_status);
    auto* split = new QSplitter(Qt::Vertical);
    split->addWidget(m_plot);
    split->addWidget(m_walk);
    split->addWidget(m_report);
    split->setStretchFactor(0, 2);
    split->setStretchFactor(1, 2);
    split->setStretchFactor(2, 3);
    rl->addWidget(split, 1);
    return results;
}

QWidget* TuneDialog::buildButtons()
{
    m_start = new QPushButton(tr("Start"));
    m_start->setObjectName(QStringLiteral("start"));
    m_cancel = new QPushButton(tr("Cancel"));
    m_cancel->setObjectName(QStringLiteral("cancel"));
    m_cancel->setToolTip(tr("Stop the run and keep the best walk so far"));
    m_apply = new QPushButton(tr("Apply"));
    m_apply->setObjectName(QStringLiteral("apply"));
    m_apply->setToolTip(tr("Put the tuned fields into the project (one undo step) and try the walk in physics"));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    buttons->addButton(m_start, QDialogButtonBox::ActionRole);
    buttons->addButton(m_cancel, QDialogButtonBox::ActionRole);
    buttons->addButton(m_apply, QDialogButtonBox::ApplyRole);
    connect(m_start, &QPushButton::clicked, this, &TuneDialog::start);
    connect(m_cancel, &QPushButton::clicked, this, &TuneDialog::stopRun);
    connect(m_apply, &QPushButton::clicked, this, &TuneDialog::apply);
    connect(buttons, &QDialogButtonBox::rejected, this, &TuneDialog::close);
    return buttons;
}

void TuneDialog::fillParameters()
{
    const Project& pr = m_model->project();
    const TuneObjective objective =
        tuneObjectiveFromString(m_objective->currentData().toString()).value_or(TuneObjective::Speed);
    const std::vector<TuneParameter> defaults = defaultTuneParameters(objective, pr.robot, pr.gait);
    m_parameters->setRowCount(0);
    for (const QString& path : tunableGaitFields()) {
        const Field<GaitParameters>* f = findField(gaitFields(), path.mid(5));
        if (!f || f->info.type != FieldType::Real)
            continue;
        const TuneParameter range = defaultTuneRange(path, pr.robot, pr.gait);
        const bool ticked =
            std::any_of(defaults.begin(), defaults.end(), [&](const TuneParameter& p) { return p.path == path; });
        const int row = m_parameters->rowCount();
        m_parameters->insertRow(row);
        auto* item = new QTableWidgetItem(fieldLabel(path.mid(5)));  // words; the path (gait.key) in its data
        item->setData(Qt::UserRole, path);
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
        item->setCheckState(ticked ? Qt::Checked : Qt::Unchecked);
        item->setToolTip(QStringLiteral("%1\n%2").arg(QLatin1String(f->info.description), path));
        m_parameters->setItem(row, 0, item);
        m_parameters->setCellWidget(row, 1, boundBox(f->info, range.lo));
        m_parameters->setCellWidget(row, 2, boundBox(f->info, range.hi));
    }
    m_parameters->resizeColumnsToContents();
}

TuneSettings TuneDialog::settings() const
{
    TuneSettings s;
    s.objective = tuneObjectiveFromString(m_objective->currentData().toString()).value_or(TuneObjective::Speed);
    s.steps = m_steps->value();
    s.robustness.worlds = m_robust->value();
    s.evaluations = m_evaluations->value();
    s.timeBudget = m_timeBudget->value();
    s.threads = m_threads->value();
    s.seed = std::uint64_t(m_seed->value());
    for (int row = 0; row < m_parameters->rowCount(); ++row) {
        if (m_parameters->item(row, 0)->checkState() != Qt::Checked)
            continue;
        const auto* lo = static_cast<QDoubleSpinBox*>(m_parameters->cellWidget(row, 1));
        const auto* hi = static_cast<QDoubleSpinBox*>(m_parameters->cellWidget(row, 2));
        s.parameters.push_back(
            {m_parameters->item(row, 0)->data(Qt::UserRole).toString(), boundValue(lo), boundValue(hi)});
    }
    return s;
}

bool TuneDialog::running() const { return m_jobs.pending(); }

bool TuneDialog::current(const JobTicket& t) const { return t.from.project == m_model->revision().project; }

void TuneDialog::start()
{
    const TuneSettings s = settings();
    if (s.parameters.empty()) {
        m_status->setText(tr("Tick at least one field to vary."));
        return;
    }
    if (const FieldErrors e = validate(s); !e.empty()) {
        m_status->setText(formatErrors(e));
        return;
    }
    m_result.reset();
    m_walk->clear();
    m_plot->graph(0)->data()->clear();
    m_plot->replot();
    m_report->setRowCount(0);
    m_progress->setRange(0, int(std::min<long long>(s.evaluations, 1 << 30)));
    m_progress->setValue(0);
    m_progress->setFormat(QStringLiteral("%p%"));
    m_plot->yAxis->setLabel(tr("best %1 (%2)").arg(nameOf(s.objective), scoreUnit(s.objective)));
    m_finalWalk.cancel();
    m_status->setText(tr("Judging the starting walk..."));
    m_startedFrom = m_model->revision().project;
    m_jobs.start(m_model->revision(), m_model->project().robot, m_model->project().gait, s);
    updateButtons();
}

void TuneDialog::stopRun() { m_jobs.stop(); }

void TuneDialog::onProgress(const JobTicket& t, const TuneProgress& p)
{
    if (!current(t))
        return;
    m_progress->setValue(int(std::min(p.evaluations, p.budget)));
    m_status->setText(tr("%1 of %2 walks, best %3 %4%5, %6 walks/s, about %7 s left")
                          .arg(p.evaluations)
                          .arg(p.budget)
                          .arg(number(p.bestScore), scoreUnit(settings().objective))
                          .arg(p.bestFeasible ? QString() : tr(" (breaks a constraint)"))
                          .arg(p.rate, 0, 'f', 1)
                          .arg(p.timeLeft, 0, 'f', 0));
    if (p.bestFeasible && std::isfinite(p.bestScore)) {
        m_plot->graph(0)->addData(double(p.evaluations), p.bestScore);
        m_plot->rescaleAxes();
        m_plot->replot(QCustomPlot::rpQueuedReplot);
    }
}

void TuneDialog::onBestWalk(const JobTicket& t, const Gait& gait, double score, bool feasible)
{
    if (!current(t))
        return;
    m_walk->setWalk(gait, bestCaption(score, settings().objective, feasible));
}

void TuneDialog::onFinished(const JobTicket& t, const TuneOutcome& o)
{
    if (!current(t))
        return;  // never delivered after the cancel above; and a result of another project is never shown
    if (!o.result) {
        m_status->setText(o.error);
        updateButtons();
        return;
    }
    m_result = *o.result;
    const TuneResult& r = *m_result;
    m_status->setText(
        (r.ok() ? tr("Found a walk that meets every constraint in every world") : tr("No walk met every constraint")) +
        tr(": %1 %2 (the start: %3). %4 walks in %5 s%6.")
            .arg(number(r.best.score), scoreUnit(r.settings.objective), number(r.baseline.score))
            .arg(r.evaluations)
            .arg(r.timeS, 0, 'f', 1)
            .arg(r.cancelled ? tr(", stopped early: the best so far") : QString()));
    showEnd(r);
    showBestWalk(r);
    fillReport(r);
    updateButtons();
    Q_EMIT runFinished();
}

void TuneDialog::showEnd(const TuneResult& r)
{
    if (r.cancelled) {  // the walks judged of those asked for, and said so
        m_progress->setValue(int(std::min<long long>(r.evaluations, m_progress->maximum())));
        m_progress->setFormat(tr("stopped: %v of %m walks"));
    } else {  // done: the swarm may end short of the budget (it stalled, or a whole batch no longer fits)
        m_progress->setValue(m_progress->maximum());
        m_progress->setFormat(tr("done: %1 walks").arg(r.evaluations));
    }
}

void TuneDialog::showBestWalk(const TuneResult& r)
{
    const QString caption = bestCaption(r.best.score, r.settings.objective, r.best.feasible);
    if (m_walk->parameters() == r.tunedGait)
        m_walk->setCaption(caption);
    else  // the run ended while its best walk was being generated for drawing: generated here, then drawn
        m_finalWalk.start(m_model->revision(), m_model->project().robot, r.tunedGait);
}

void TuneDialog::fillReport(const TuneResult& r)
{
    m_report->setRowCount(0);
    auto row = [&](const QString& name, const QString& a, const QString& b, const QString& limit, bool met) {
        const int i = m_report->rowCount();
        m_report->insertRow(i);
        const QStringList cells{name, a, b, limit};
        for (int c = 0; c < 4; ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            if (!met)
                item->setForeground(plotstyle::kProblem);
            m_report->setItem(i, c, item);
        }
    };
    row(tr("verdict"), r.baseline.feasible ? tr("ok") : tr("not ok"), r.best.feasible ? tr("ok") : tr("not ok"),
        QString(), r.best.feasible);
    row(nameOf(r.settings.objective), number(r.baseline.score), number(r.best.score), scoreUnit(r.settings.objective),
        true);
    for (const TuneConstraint& c : r.best.constraints) {
        QString start;
        for (const TuneConstraint& b : r.baseline.constraints)
            if (b.name == c.name)
                start = number(b.value);
        row(c.name, start, number(c.value),
            QStringLiteral("%1 %2 %3")
                .arg(c.atMost ? QStringLiteral("<=") : QStringLiteral(">="), number(c.limit), c.unit),
            c.met);
    }
    for (size_t i = 0; i < r.parameters.size(); ++i)
        row(fieldLabel(r.parameters[i].path.section(u'.', 1)), number(r.before[i]), number(r.after[i]),
            QStringLiteral("%1 .. %2").arg(number(r.parameters[i].lo), number(r.parameters[i].hi)), true);
}

void TuneDialog::apply()
{
    if (!m_result || m_startedFrom != m_model->revision().project)
        return;
    Project p = m_model->project();
    p.gait = m_result->tunedGait;
    m_model->editProject(p, tr("Apply the tuned walk"));
    m_startedFrom = m_model->revision().project;  // the result is the project now: applying again changes nothing
    m_model->setMode(DesignMode::Gait);           // the walk, where its physics run is drawn
    m_walkController->simulate();
    updateButtons();
}

void TuneDialog::updateButtons()
{
    const bool run = running();
    m_start->setEnabled(!run);
    m_cancel->setEnabled(run);
    m_apply->setEnabled(!run && m_result && m_startedFrom == m_model->revision().project &&
                        m_result->tunedGait != m_model->project().gait);
    for (QWidget* w : std::initializer_list<QWidget*>{m_objective, m_steps, m_robust, m_evaluations, m_timeBudget,
                                                      m_threads, m_seed, m_parameters})
        w->setEnabled(!run);
}

void TuneDialog::closeEvent(QCloseEvent* e)
{
    m_jobs.cancel();  // closing discards the run
    updateButtons();
    QDialog::closeEvent(e);
}

}  // namespace gs
