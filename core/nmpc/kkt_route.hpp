#pragma once
// How core's KKT factorisation (kkt_ldl.hpp) reaches Ipopt. Each Ipopt version has its own
// documented route, so each has its own implementation file and CMake compiles the one for
// the version it found; nothing else in core/nmpc knows which it is.
//   Ipopt 3.11 (Debian 12), kkt_route_ipopt311.cpp: the HSL loader's MA27 hook, served
//     from Ipopt's own MA27 work arrays.
//   Ipopt 3.14 (Debian 13), kkt_route_ipopt314.cpp: an AlgorithmBuilder whose symmetric
//     linear solver is a SparseSymLinearSolverInterface over kkt_ldl, with
//     linear_solver = custom.
#include <IpIpoptApplication.hpp>
#include <memory>

#include "core/nmpc/ipopt_options.hpp"

namespace wmr::nmpc {

class KktRoute {
 public:
  // ldl: factor with kkt_ldl; otherwise Ipopt's own linear_solver option decides.
  explicit KktRoute(bool ldl);
  ~KktRoute();
  KktRoute(const KktRoute&) = delete;
  KktRoute& operator=(const KktRoute&) = delete;

  // The options this route needs (with ldl) and the ones only this version has.
  IpoptOptions options() const;
  // The wall-clock limit of one solve, where the version has one (beside the deadline
  // check of OcpNlp's intermediate callback, which every version has).
  IpoptOptions timeLimit(double seconds) const;
  // rebuild: build the algorithm from the current options (OptimizeTNLP); otherwise reuse
  // the one built last (ReOptimizeTNLP).
  Ipopt::ApplicationReturnStatus optimize(Ipopt::IpoptApplication& app,
                                          const Ipopt::SmartPtr<Ipopt::TNLP>& nlp, bool rebuild);

  // Whether Ipopt itself keeps two MUMPS solves from overlapping (3.14's interface has
  // a mutex); where it does not, core must.
  static bool ipoptSerializesMumps();
  // Whether a status means that a time limit stopped the solve.
  static bool isTimeLimit(Ipopt::ApplicationReturnStatus status);
  // The linear_solver value that this route uses for kkt_ldl.
  static const char* ldlSolverName();
  static const char* ipoptVersion();

 private:
  bool ldl_;
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace wmr::nmpc
