#include "app/gui/robot_dialog.hpp"

#include <QButtonGroup>
#include <algorithm>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "core/robot/endpoint.hpp"
#include "core/robot/protocol.hpp"

namespace wmr::gui {

using namespace wmr::pioneer;

namespace {
const QList<int> kBauds = {9600, 19200, 38400, 57600, 115200};  // what parseRobotEndpoint accepts
}

RobotConnectDialog::RobotConnectDialog(const QString& address, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Connect to robot"));
  setObjectName("robotConnectDialog");
  tcp_ = new QRadioButton(tr("TCP: pioneer-emu, MobileSim, AMRISim or a serial-to-network bridge"));
  serial_ = new QRadioButton(tr("Serial port: the robot controller's host port"));
  auto* group = new QButtonGroup(this);
  group->addButton(tcp_);
  group->addButton(serial_);
  host_ = new QLineEdit;
  host_->setObjectName("robotHost");
  host_->setToolTip(tr("Host name or address; an IPv6 address is put in brackets for you"));
  port_ = new QSpinBox;
  port_->setObjectName("robotPort");
  port_->setRange(1, 65535);
  port_->setToolTip(tr("8101: the first robot of pioneer-emu, MobileSim and AMRISim"));
  device_ = new QLineEdit;
  device_->setObjectName("robotDevice");
  device_->setToolTip(tr("The serial device, e.g. /dev/ttyS0 or /dev/ttyUSB0"));
  baud_ = new QComboBox;
  baud_->setObjectName("robotBaud");
  for (int b : kBauds) baud_->addItem(QString::number(b), b);
  baud_->setToolTip(tr("The rate the controller is set to (9600 is ARIA's default)"));

  grid_ = new QComboBox;
  grid_->setObjectName("robotGrid");
  grid_->addItem(tr("On packet arrival: every k-th SIP, k = dt / SIP period"), true);
  grid_->addItem(tr("Wall clock: every dt"), false);
  grid_->setToolTip(tr("When a step ends. On packet arrival every step sees the same number of new "
                       "SIPs and a pose a few ms old; on the wall clock a robot whose SIP period "
                       "drifts against dt makes a step see one SIP less now and then"));
  delayMode_ = new QComboBox;
  delayMode_->setObjectName("robotDelayMode");
  delayMode_->addItem(tr("The peer's default"), int(RobotTiming::Delay::Peer));
  delayMode_->addItem(tr("Fixed"), int(RobotTiming::Delay::Fixed));
  delayMode_->addItem(tr("Measure at connect"), int(RobotTiming::Delay::Measured));
  delayMode_->setToolTip(tr("The time from sending a command to the robot moving by it: the NMPC plans "
                            "from the pose predicted that far ahead. Peer: pioneer-emu 0 ms, "
                            "MobileSim/AMRISim 150 ms, a robot 100 ms. Measure: a step of 0.1 m/s at "
                            "rest is timed when the link comes up (the robot moves a few cm). 0 ms "
                            "turns the prediction off"));
  delay_ = new QDoubleSpinBox;
  delay_->setObjectName("robotDelay");
  delay_->setRange(0.0, 2000.0);
  delay_->setDecimals(0);
  delay_->setSingleStep(10.0);
  delay_->setSuffix(tr(" ms"));
  measured_ = new QLabel(tr("Measured delay: not measured yet"));
  measured_->setObjectName("robotMeasuredDelay");
  auto* timingForm = new QFormLayout;
  timingForm->addRow(tr("Control grid"), grid_);
  timingForm->addRow(tr("Command delay"), delayMode_);
  timingForm->addRow(tr("Fixed delay"), delay_);
  timingForm->addRow(QString(), measured_);
  auto* timingBox = new QGroupBox(tr("Timing of the link"));
  timingBox->setLayout(timingForm);
  connect(delayMode_, &QComboBox::currentIndexChanged, this,
          [this] { delay_->setEnabled(timing().delay == RobotTiming::Delay::Fixed); });
  setTiming(RobotTiming{});

  auto* tcpForm = new QFormLayout;
  tcpForm->addRow(tr("Host"), host_);
  tcpForm->addRow(tr("Port"), port_);
  auto* serialForm = new QFormLayout;
  serialForm->addRow(tr("Device"), device_);
  serialForm->addRow(tr("Baud rate"), baud_);
  preview_ = new QLabel;
  preview_->setObjectName("robotAddress");
  preview_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  error_ = new QLabel;
  error_->setObjectName("robotAddressError");
  error_->setWordWrap(true);
  error_->setStyleSheet("color: #b71c1c;");
  error_->hide();
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Connect"));
  connect(buttons, &QDialogButtonBox::accepted, this, &RobotConnectDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(tcp_);
  layout->addLayout(tcpForm);
  layout->addWidget(serial_);
  layout->addLayout(serialForm);
  layout->addWidget(timingBox);
  layout->addWidget(preview_);
  layout->addWidget(error_);
  layout->addWidget(buttons);
  setMinimumWidth(480);

  for (QLineEdit* e : {host_, device_}) connect(e, &QLineEdit::textChanged, this, &RobotConnectDialog::updatePreview);
  connect(port_, &QSpinBox::valueChanged, this, &RobotConnectDialog::updatePreview);
  connect(baud_, &QComboBox::currentIndexChanged, this, &RobotConnectDialog::updatePreview);
  connect(tcp_, &QRadioButton::toggled, this, &RobotConnectDialog::updatePreview);

  setTcp("127.0.0.1", kDefaultTcpPort);
  device_->setText("/dev/ttyS0");
  baud_->setCurrentIndex(int(kBauds.indexOf(int(kDefaultBaud))));
  try {
    const RobotEndpoint e = parseRobotEndpoint(address.toStdString());
    if (e.kind == RobotEndpoint::Kind::Tcp) setTcp(QString::fromStdString(e.host), e.port);
    else setSerial(QString::fromStdString(e.device), int(e.baud));
  } catch (const EndpointError&) {
    // No usable last address: the defaults above stand.
  }
}

void RobotConnectDialog::setTcp(const QString& host, int port) {
  host_->setText(host);
  port_->setValue(port);
  tcp_->setChecked(true);
  updatePreview();
}

void RobotConnectDialog::setTiming(const RobotTiming& t) {
  grid_->setCurrentIndex(t.packetGrid ? 0 : 1);
  delayMode_->setCurrentIndex(std::max(0, delayMode_->findData(int(t.delay))));
  delay_->setValue(t.fixedDelay * 1000.0);
  delay_->setEnabled(t.delay == RobotTiming::Delay::Fixed);
}

RobotTiming RobotConnectDialog::timing() const {
  RobotTiming t;
  t.packetGrid = grid_->currentData().toBool();
  t.delay = RobotTiming::Delay(delayMode_->currentData().toInt());
  t.fixedDelay = delay_->value() / 1000.0;
  return t;
}

void RobotConnectDialog::setMeasuredDelay(const QString& text) {
  measured_->setText(tr("Measured delay: %1").arg(text));
}

void RobotConnectDialog::setSerial(const QString& device, int baud) {
  device_->setText(device);
  const int i = int(kBauds.indexOf(baud));
  if (i >= 0) baud_->setCurrentIndex(i);
  serial_->setChecked(true);
  updatePreview();
}

QString RobotConnectDialog::address() const {
  if (serial_->isChecked())
    return QStringLiteral("serial:%1:%2").arg(device_->text().trimmed(), baud_->currentText());
  QString host = host_->text().trimmed();
  if (host.contains(':') && !host.startsWith('[')) host = '[' + host + ']';
  return QStringLiteral("tcp:%1:%2").arg(host).arg(port_->value());
}

QString RobotConnectDialog::error() const {
  try {
    parseRobotEndpoint(address().toStdString());
    return {};
  } catch (const EndpointError& e) {
    return QString::fromStdString(e.what());
  }
}

void RobotConnectDialog::accept() {
  const QString e = error();
  if (!e.isEmpty()) {
    error_->setText(e);
    error_->show();
    return;  // stays open with the reason, as parseRobotEndpoint() gives it
  }
  QDialog::accept();
}

void RobotConnectDialog::updatePreview() {
  const bool tcp = tcp_->isChecked();
  host_->setEnabled(tcp);
  port_->setEnabled(tcp);
  device_->setEnabled(!tcp);
  baud_->setEnabled(!tcp);
  preview_->setText(tr("Address: %1").arg(address()));
  error_->hide();
}

}  // namespace wmr::gui
