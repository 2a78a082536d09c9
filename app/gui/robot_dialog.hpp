#pragma once
// "Connect to robot…": TCP host and port (pioneer-emu, MobileSim, AMRISim, a serial bridge)
// or a serial device and baud rate. It builds the address string that
// core/robot/endpoint.hpp's parseRobotEndpoint() reads, and OK is accepted only when that
// parser accepts it; otherwise its message is shown in the dialog.
#include <QDialog>

#include "app/gui/robot_connection.hpp"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QRadioButton;
class QSpinBox;

namespace wmr::gui {

class RobotConnectDialog : public QDialog {
  Q_OBJECT
 public:
  // `address`: the last one used, to fill the fields; empty or malformed gives the defaults
  // (tcp:127.0.0.1:8101).
  explicit RobotConnectDialog(const QString& address = {}, QWidget* parent = nullptr);

  void setTcp(const QString& host, int port);
  void setSerial(const QString& device, int baud);
  // "tcp:HOST:PORT" (IPv6 hosts in brackets) or "serial:DEVICE:BAUD".
  QString address() const;
  // Why the address is refused (the parser's message); empty when it is accepted.
  QString error() const;

  // The link's timing for the runs (docs/robot.md, "Timing of the link"): the grid and
  // the delay of the prediction.
  void setTiming(const RobotTiming& t);
  RobotTiming timing() const;
  // What the last connection measured ("183 ms"), or why there is nothing to show.
  void setMeasuredDelay(const QString& text);

 public slots:
  void accept() override;

 private:
  void updatePreview();

  QRadioButton *tcp_ = nullptr, *serial_ = nullptr;
  QLineEdit *host_ = nullptr, *device_ = nullptr;
  QSpinBox* port_ = nullptr;
  QComboBox* baud_ = nullptr;
  QComboBox *grid_ = nullptr, *delayMode_ = nullptr;
  QDoubleSpinBox* delay_ = nullptr;
  QLabel *measured_ = nullptr;
  QLabel *preview_ = nullptr, *error_ = nullptr;
};

}  // namespace wmr::gui
