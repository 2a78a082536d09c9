#pragma once
// Where everything sits in the NLP of direct multiple shooting, derived from the dims in this
// one place: the decision vector z = (u_0, x_1, u_1, x_2, ..., u_{N-1}, x_N) (x_0 is the
// measurement, not a variable) and the constraint vector g = (continuity rows of intervals
// 0 .. N-1, then the terminal ingredient's rows on x_N).

namespace wmr {

struct OcpDims {
  int N = 30;  // shooting intervals
  static constexpr int nx = 3;
  static constexpr int nu = 2;
};

class Layout {
 public:
  Layout(const OcpDims& d, int terminalRows) : N(d.N), terminalRows_(terminalRows) {}

  int N;
  static constexpr int nx = OcpDims::nx;
  static constexpr int nu = OcpDims::nu;
  // One stage's block (u_k, x_{k+1}): the stride of z, and the shift of a warm start.
  static constexpr int stage = nu + nx;

  int u(int k) const { return stage * k; }       // k = 0 .. N-1
  int x(int k) const { return stage * k - nx; }  // k = 1 .. N
  int variables() const { return stage * N; }

  int continuityRow(int k) const { return nx * k; }  // rows of interval k .. k+1
  int terminalRow(int i) const { return nx * N + i; }
  int terminalRows() const { return terminalRows_; }
  int constraints() const { return nx * N + terminalRows_; }

 private:
  int terminalRows_;
};

}  // namespace wmr
