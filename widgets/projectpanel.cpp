#include "projectpanel.h"

#include "kinematics/robotvalidation.h"
#include "projectmodel.h"
#include "pso/psopresets.h"

#include <QComboBox>
#include <QScrollArea>
#include <QVBoxLayout>

namespace gs {

namespace {
FieldErrors robotAndGait(const Project& p)
{
    FieldErrors e = prefixed(validate(p.robot), QStringLiteral("robot"));
    if (e.empty())
        e = p.gait.validateFor(p.robot);
    return e;
}
}  // namespace

ProjectPanel::ProjectPanel(ProjectModel* model, Check check, QWidget* parent)
    : QWidget(parent)
    , m_model(model)
    , m_form(new FieldForm)
    , m_check(std::move(check))
{
    auto* box = new QVBoxLayout(this);
    box->setContentsMargins(0, 0, 0, 0);
    auto* scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(m_form);
    box->addWidget(scroll);
    connect(m_form, &FieldForm::edited, this, &ProjectPanel::apply);
    connect(model, &ProjectModel::projectChanged, this, &ProjectPanel::refresh);
}

void ProjectPanel::addField(const ProjectField& field)
{
    const int i = m_form->addField(field.info, field.path);
    m_fields.push_back(field);
    m_form->setValue(i, field.fileValue(m_model->project()));
}

void ProjectPanel::addFields(const std::vector<ProjectField>& fields)
{
    for (const ProjectField& f : fields)
        addField(f);
}

void ProjectPanel::refresh()
{
    for (size_t i = 0; i < m_fields.size(); ++i)
        m_form->setValue(int(i), m_fields[i].fileValue(m_model->project()));
}

void ProjectPanel::apply(int index, double fileValue, quint64 gesture)
{
    const ProjectField& f = m_fields[size_t(index)];
    // The core's own rules: refused, the old value stays.
    if (const QString e = m_model->editFieldChecked(f, fileValue * f.info.scale, gesture, m_check); !e.isEmpty()) {
        m_form->showMessage(e);
        m_form->setValue(index, f.fileValue(m_model->project()));
    }
}

namespace {
/// The paper's IK-PSO has no refinement and GaitSwarm's default has it: in this panel, whose settings drive the IK,
/// those two presets mean the whole method, refinement included. (A preset in a file or on the command line sets
/// only the swarm.) Nothing for the other presets.
std::optional<bool> refinementOfPreset(const QString& name)
{
    if (name == QLatin1String("paper"))
        return false;
    if (name == QLatin1String("gaitswarm"))
        return true;
    return std::nullopt;
}
}  // namespace

PsoPanel::PsoPanel(ProjectModel* model, QWidget* parent)
    : ProjectPanel(
          model, [](const Project& p) { return p.gait.ik.validate(); }, parent)
    , m_presets(new QComboBox)
{
    m_presets->addItem(tr("Apply a preset…"));
    for (const PsoPresetInfo& i : psoPresets()) {
        const QString label = i.name == QLatin1String("gaitswarm") ? tr("GaitSwarm default") : i.name;
        m_presets->addItem(label, i.name);
        QString tip = i.description;
        if (const std::optional<bool> refine = refinementOfPreset(i.name))
            tip +=
                *refine ? tr(" Turns the refinement on.") : tr(" Turns the refinement off: the paper's swarm alone.");
        m_presets->setItemData(m_presets->count() - 1, tip, Qt::ToolTipRole);
    }
    m_presets->setObjectName(QStringLiteral("presets"));
    static_cast<QVBoxLayout*>(layout())->insertWidget(0, m_presets);
    connect(m_presets, &QComboBox::activated, this, [this](int i) {
        if (i > 0)
            applyPreset(m_presets->itemData(i).toString());
        m_presets->setCurrentIndex(0);
    });
    addFields(psoPanelFields());
    connect(m_model, &ProjectModel::projectChanged, this, [this] {
        showActivePreset();
        enableUsedFields();
    });
    showActivePreset();
    enableUsedFields();
}

void PsoPanel::enableUsedFields()
{
    const IkSettings& ik = m_model->project().gait.ik;
    const PsoSettings& s = ik.pso;
    const std::pair<const char*, bool> used[] = {
        {"pso.w", s.inertia == InertiaMode::Constant},
        {"pso.inertia_start", s.inertia == InertiaMode::Linear},
        {"pso.inertia_end", s.inertia == InertiaMode::Linear},
        {"pso.chi", s.inertia == InertiaMode::Constriction},
        {"pso.ring_neighbours", s.topology == Topology::Ring},
        {"pso.refine_below", ik.refine},
        {"pso.refine_starts", ik.refine},
        {"pso.refine_every", ik.refine},
        {"pso.refine_iterations", ik.refine},
    };
    for (const auto& [path, on] : used)
        if (const int i = form()->indexOf(QLatin1String(path)); i >= 0)
            form()->editor(i)->setEnabled(on);
}

QString PsoPanel::activePreset() const
{
    const IkSettings& ik = m_model->project().gait.ik;
    for (const PsoPresetInfo& i : psoPresets()) {
        const std::optional<bool> refine = refinementOfPreset(i.name);
        if (withPsoPreset(i.name, ik.pso) == ik.pso && (!refine || *refine == ik.refine))
            return i.name;
    }
    return {};
}

void PsoPanel::showActivePreset()
{
    const QString name = activePreset();
    const int at = name.isEmpty() ? -1 : m_presets->findData(name);
    m_presets->setItemText(0, at > 0 ? tr("Preset: %1 (apply another…)").arg(m_presets->itemText(at))
                                     : tr("Preset: your own settings (apply one…)"));
}

bool PsoPanel::applyPreset(const QString& name)
{
    Project p = m_model->project();
    const std::optional<PsoSettings> s = withPsoPreset(name, p.gait.ik.pso);
    if (!s)
        return false;
    p.gait.ik.pso = *s;
    if (const std::optional<bool> refine = refinementOfPreset(name))
        p.gait.ik.refine = *refine;
    m_model->editProject(p, tr("Apply preset %1").arg(name));  // one step: every field the preset changed
    return true;
}

ProjectPanel* makeGaitPanel(ProjectModel* model, QWidget* parent)
{
    auto* panel = new ProjectPanel(
        model, [](const Project& p) { return p.gait.validateFor(p.robot); }, parent);
    panel->addFields(gaitPanelFields());
    return panel;
}

ProjectPanel* makeRobotPanel(ProjectModel* model, QWidget* parent)
{
    auto* panel = new ProjectPanel(model, &robotAndGait, parent);
    panel->addFields(robotPanelFields());
    return panel;
}

}  // namespace gs
