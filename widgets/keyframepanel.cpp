#include "keyframepanel.h"

#include "fieldform.h"
#include "gait/gaitfields.h"
#include "walkcontroller.h"

#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace gs {

KeyframePanel::KeyframePanel(WalkController* walk, QWidget* parent)
    : QWidget(parent)
    , m_model(walk->projectModel())
    , m_walk(walk)
    , m_list(new QListWidget)
    , m_form(new FieldForm)
    , m_delete(new QPushButton(tr("Delete keyframe")))
{
    auto* box = new QVBoxLayout(this);
    auto* hint = new QLabel(tr("Drag the swing foot in the gait designer to add one; click a diamond on the timeline "
                               "to select it."));
    hint->setWordWrap(true);
    box->addWidget(hint);
    box->addWidget(m_list, 1);
    box->addWidget(m_form);
    box->addWidget(m_delete);
    m_list->setObjectName(QStringLiteral("keyframes"));
    for (const Field<SwingKeyframe>& f : swingKeyframeFields())
        m_form->addField(f.info, QStringLiteral("keyframe.%1").arg(QLatin1String(f.info.key)));
    connect(m_list, &QListWidget::currentRowChanged, this, &KeyframePanel::showSelected);
    connect(m_form, &FieldForm::edited, this, &KeyframePanel::apply);
    connect(m_delete, &QPushButton::clicked, this, &KeyframePanel::removeSelected);
    connect(m_model, &ProjectModel::projectChanged, this, &KeyframePanel::refresh);
    refresh();
}

int KeyframePanel::selected() const { return m_list->currentRow(); }
void KeyframePanel::select(int index) { m_list->setCurrentRow(index); }

void KeyframePanel::refresh()
{
    const int keep = m_list->currentRow();
    const QSignalBlocker block(m_list);
    m_list->clear();
    for (const SwingKeyframe& k : m_model->project().gait.keyframes)
        m_list->addItem(tr("%1, phase %2: forward %3 mm, up %4 mm")
                            .arg(k.step == SwingKeyframe::kEveryStep ? tr("every step") : tr("step %1").arg(k.step))
                            .arg(k.phase, 0, 'f', 3)
                            .arg(k.forward * 1000, 0, 'f', 1)
                            .arg(k.up * 1000, 0, 'f', 1));
    m_list->setCurrentRow(std::min(keep, m_list->count() - 1));
    showSelected();
}

void KeyframePanel::showSelected()
{
    const int i = selected();
    const auto& keys = m_model->project().gait.keyframes;
    const bool any = i >= 0 && i < int(keys.size());
    m_form->setEnabled(any);
    m_delete->setEnabled(any);
    if (!any)
        return;
    const auto table = swingKeyframeFields();
    for (size_t f = 0; f < table.size(); ++f)
        m_form->setValue(int(f), table[f].fileValue(keys[size_t(i)]));
    for (const auto& [frame, index] : m_walk->keyframeFrames())
        if (index == i) {
            Q_EMIT frameWanted(frame);
            break;
        }
}

void KeyframePanel::apply(int field, double fileValue, quint64 gesture)
{
    const int i = selected();
    if (i < 0 || i >= int(m_model->project().gait.keyframes.size()))
        return;
    const ProjectField f = keyframeField(i, field);
    if (const QString e = m_model->editFieldChecked(f, fileValue * f.info.scale, gesture); !e.isEmpty()) {
        m_form->showMessage(e);
        showSelected();  // the old values stay
    }
}

void KeyframePanel::removeSelected()
{
    const int i = selected();
    if (i < 0 || i >= int(m_model->project().gait.keyframes.size()))
        return;
    m_model->deleteKeyframe(i);
}

}  // namespace gs
