#pragma once
// The tuning of the paper's designs: the stage cost's weights (13) and the terminal
// controller's gains (15).

namespace wmr {

// Q = diag(q11, q22, q33), R = diag(r11, r22), (13).
struct Weights {
  double q11 = 1.0, q22 = 1.0, q33 = 0.2;
  double r11 = 0.125, r22 = 0.8;
};

// alpha and beta of the terminal controller (15).
struct TerminalGains {
  double alpha = 4.0;
  double beta = 1.0;
};

}  // namespace wmr
