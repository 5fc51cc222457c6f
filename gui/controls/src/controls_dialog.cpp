#include "flightsim/controls/controls_dialog.h"

#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <map>
#include <set>

#include "device_list.h"
#include "flightsim/input/input_thread.h"
#include "keyboard_help.h"
#include "mapping_editor.h"

namespace flightsim::controls {
namespace {

constexpr int kRefreshMs = 33;  // 30 Hz: smooth bars, and status() is a short copy under a mutex

// One device model's mapping as the dialog found it and as the user has edited it.
struct Edit {
  input::DeviceMapping original;  // in use when the dialog first saw the device
  bool original_saved = false;    // from the mapping file (or set by the GUI), not the default
  input::DeviceMapping defaults;
  input::DeviceMapping mapping;   // being edited
  bool reset = false;             // "reset to defaults" was pressed

  bool changed() const { return mapping != original || (reset && original_saved); }
};

}  // namespace

struct ControlsDialog::Impl {
  explicit Impl(input::InputThread& in) : input(in) {}

  input::InputThread& input;
  QTimer timer;
  DeviceList* devices = nullptr;
  QLabel* empty = nullptr;
  QLabel* hint = nullptr;
  QLabel* warning = nullptr;
  QPushButton* reset = nullptr;
  MappingEditor editor;
  std::map<std::string, Edit> edits;  // by GUID: every device model seen while the dialog is open
  std::set<std::string> posted;       // GUIDs sent to the input thread by an OK whose save failed
  std::vector<input::DeviceView> views;
  std::optional<input::DeviceId> shown;

  const input::DeviceView* view(std::optional<input::DeviceId> id) const {
    for (const auto& v : views)
      if (id && v.id == *id) return &v;
    return nullptr;
  }
  QString mapping_state(const input::DeviceView& v) const {
    const Edit& e = edits.at(v.info.guid);
    if (e.changed()) return QObject::tr("edited");
    return e.original_saved ? QObject::tr("saved") : QObject::tr("default");
  }
  void show_selected();
  void show_warnings(const input::InputStatus& s);
  void reset_device();
  void post_edits();
  void restore();
};

void ControlsDialog::Impl::show_selected() {
  const auto id = devices->selected_id();
  const input::DeviceView* v = view(id);
  reset->setEnabled(v != nullptr);
  if (id != shown) {
    shown = v ? id : std::nullopt;
    editor.set_device(v ? &edits.at(v->info.guid).mapping : nullptr, v ? v->state : input::DeviceState{});
  } else if (v) {
    editor.live(v->state);
  }
}

void ControlsDialog::Impl::show_warnings(const input::InputStatus& s) {
  QStringList lines;
  if (!s.warning.empty()) lines << QString::fromStdString(s.warning);
  if (!s.mapping_error.empty()) {
    QString e = QObject::tr("The mapping file could not be read, so the defaults are in use: %1")
                    .arg(QString::fromStdString(s.mapping_error));
    if (!s.mapping_set_aside.empty())
      e += QObject::tr(" (the file was kept as %1)").arg(QString::fromStdString(s.mapping_set_aside.string()));
    lines << e;
  }
  warning->setText(lines.join(QLatin1Char('\n')));
  warning->setVisible(!lines.isEmpty());
}

void ControlsDialog::Impl::reset_device() {
  const input::DeviceView* v = view(shown);
  if (!v) return;
  Edit& e = edits.at(v->info.guid);
  e.mapping = e.defaults;
  e.reset = true;
  editor.set_device(&e.mapping, v->state);
  hint->setText(QObject::tr("%1: back to the default mapping (saved with OK).").arg(QString::fromStdString(v->info.name)));
}

void ControlsDialog::Impl::post_edits() {
  for (auto& [guid, e] : edits) {
    if (!e.changed()) continue;
    if (e.reset && e.mapping == e.defaults)
      input.reset_mapping(guid);  // not written to the file: future defaults apply
    else
      input.set_mapping(e.mapping);
    posted.insert(guid);
  }
}

void ControlsDialog::Impl::restore() {
  for (const std::string& guid : posted) {
    const Edit& e = edits.at(guid);
    if (e.original_saved)
      input.set_mapping(e.original);
    else
      input.reset_mapping(guid);
  }
  posted.clear();
}

ControlsDialog::ControlsDialog(input::InputThread& input, QWidget* parent)
    : QDialog(parent), impl_(std::make_unique<Impl>(input)) {
  setWindowTitle(tr("Controls"));
  setObjectName(QStringLiteral("controls_dialog"));
  Impl& d = *impl_;
  d.devices = new DeviceList;
  d.devices->setMaximumHeight(110);  // four devices without scrolling
  d.empty = new QLabel(tr("No joystick or game controller is connected. Plug one in and it appears here, "
                          "or fly with the keyboard (see Keyboard)."));
  d.empty->setObjectName(QStringLiteral("no_devices"));
  d.empty->setWordWrap(true);
  auto* tabs = new QTabWidget;
  tabs->setObjectName(QStringLiteral("tabs"));
  tabs->addTab(d.editor.axes_page(), tr("Axes"));
  tabs->addTab(d.editor.buttons_page(), tr("Buttons and hats"));
  auto* keys_page = new QWidget;
  auto* keys_layout = new QVBoxLayout(keys_page);
  auto* keys_note = new QLabel(tr("The keys follow FlightGear. They drive every control that no connected device "
                                  "drives; the ailerons and rudder recentre when the keys are released."));
  keys_note->setWordWrap(true);
  keys_layout->addWidget(keys_note);
  keys_layout->addWidget(new KeyboardHelp(input.levers()));
  tabs->addTab(keys_page, tr("Keyboard"));
  d.hint = new QLabel(tr("Choose a device, then click Assign beside a control and move the axis or press the "
                         "button you want for it."));
  d.hint->setObjectName(QStringLiteral("hint"));
  d.hint->setWordWrap(true);
  d.warning = new QLabel;
  d.warning->setObjectName(QStringLiteral("warning"));
  d.warning->setWordWrap(true);
  d.warning->setStyleSheet(QStringLiteral("color: #b00;"));
  d.warning->hide();
  d.reset = new QPushButton(tr("Reset to defaults"));
  d.reset->setObjectName(QStringLiteral("reset"));
  d.reset->setToolTip(tr("The chosen device's default mapping (its saved one is dropped when you click OK)"));
  auto* box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  box->setObjectName(QStringLiteral("buttons"));

  auto* bottom = new QHBoxLayout;
  bottom->addWidget(d.reset);
  bottom->addStretch(1);
  bottom->addWidget(box);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(d.empty);
  layout->addWidget(d.devices);
  layout->addWidget(tabs, 1);
  layout->addWidget(d.hint);
  layout->addWidget(d.warning);
  layout->addLayout(bottom);
  resize(1000, 640);

  d.editor.on_hint = [this](const QString& s) { impl_->hint->setText(s); };
  d.editor.on_edited = [this] { refresh(); };
  connect(d.devices, &QTableWidget::itemSelectionChanged, this, [this] { impl_->show_selected(); });
  connect(d.reset, &QPushButton::clicked, this, [this] { impl_->reset_device(); refresh(); });
  connect(box, &QDialogButtonBox::accepted, this, &ControlsDialog::accept);
  connect(box, &QDialogButtonBox::rejected, this, &ControlsDialog::reject);
  connect(&d.timer, &QTimer::timeout, this, &ControlsDialog::refresh);
  refresh();
}

ControlsDialog::~ControlsDialog() = default;

// Each showing starts from the mappings in use then (the window may keep the dialog and show it
// again), and the timer runs only while the dialog is shown.
void ControlsDialog::showEvent(QShowEvent* e) {
  Impl& d = *impl_;
  d.edits.clear();
  d.posted.clear();
  d.shown.reset();
  d.editor.set_device(nullptr, {});
  d.timer.start(kRefreshMs);
  refresh();
  QDialog::showEvent(e);
}

void ControlsDialog::hideEvent(QHideEvent* e) {
  impl_->timer.stop();
  impl_->editor.stop_modes();
  QDialog::hideEvent(e);
}

void ControlsDialog::refresh() {
  Impl& d = *impl_;
  const input::InputStatus s = d.input.status();
  d.views = s.devices;
  for (const auto& v : d.views)
    if (!d.edits.contains(v.info.guid))
      d.edits.emplace(v.info.guid, Edit{v.mapping, v.saved, input::default_mapping(v.info), v.mapping});
  d.empty->setVisible(d.views.empty());
  d.devices->show_devices(d.views, [&d](const input::DeviceView& v) { return d.mapping_state(v); });
  d.show_selected();
  d.show_warnings(s);
}

void ControlsDialog::accept() {
  Impl& d = *impl_;
  d.editor.stop_modes();
  d.post_edits();
  std::string error;
  if (d.input.save(&error)) {
    d.posted.clear();
    QDialog::accept();
    return;
  }
  auto* box = new QMessageBox(QMessageBox::Critical, tr("Controls not saved"),
                              tr("The mappings could not be saved: %1").arg(QString::fromStdString(error)),
                              QMessageBox::Ok, this);
  box->setObjectName(QStringLiteral("save_error"));
  box->setInformativeText(tr("They are in use until flightsim quits. Click OK to try again, or Cancel to go back "
                             "to the mappings you had."));
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();  // not exec(): the dialog keeps refreshing, and nothing waits on it
}

void ControlsDialog::reject() {
  impl_->editor.stop_modes();
  impl_->restore();
  QDialog::reject();
}

}  // namespace flightsim::controls
