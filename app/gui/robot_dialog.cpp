#include "app/gui/robot_dialog.hpp"

#include <QButtonGroup>
#include <QComboBox>
#include <QDialogButtonBox>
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
