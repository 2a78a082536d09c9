#pragma once
// One Ipopt application as every solve of core needs it: the options of ipopt_options.hpp,
// set once at construction and per start, then the user's options file on top; never the
// working directory's ipopt.opt; the KKT solver handed over by kkt_route.hpp.
#include <IpIpoptApplication.hpp>
#include <memory>
#include <string>

#include "core/nmpc/ipopt_options.hpp"
#include "core/nmpc/kkt_route.hpp"

namespace wmr::nmpc {

class IpoptSolver {
 public:
  // Throws std::invalid_argument for an unknown KKT solver or a bad user options file.
  IpoptSolver(const SolverOptions& options, const IpoptSettings& ipopt);
  ~IpoptSolver();
  IpoptSolver(const IpoptSolver&) = delete;
  IpoptSolver& operator=(const IpoptSolver&) = delete;

  // Options for the next solves (core's own; the user's file wins over them).
  void set(const IpoptOptions& options);
  // The wall-clock limit of the next solves, s.
  void setTimeLimit(double seconds);
  // Never throws: an exception from Ipopt (or from anything it calls) becomes
  // Unrecoverable_Exception or NonIpopt_Exception_Thrown, with error() saying what it was.
  // rebuild: build Ipopt's algorithm anew (also done when the last solve may have left none).
  Ipopt::ApplicationReturnStatus optimize(const Ipopt::SmartPtr<Ipopt::TNLP>& nlp, bool rebuild);
  // What the last optimize() caught; empty when it caught nothing.
  const std::string& error() const { return error_; }
  // Iterations of the last solve (0 when it did not start).
  int iterations() const;
  // Whether the KKT solver actually in use is MUMPS (whatever chose it: the KKT setting or
  // the user's file), so that the caller takes the lock MUMPS needs.
  bool usesMumps() const { return usesMumps_; }
  Ipopt::IpoptApplication& app() { return *app_; }

 private:
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  std::unique_ptr<KktRoute> route_;
  IpoptOptions user_;
  bool usesMumps_ = false;
  bool built_ = false;  // whether Ipopt holds the algorithm of a previous solve
  std::string error_;
};

}  // namespace wmr::nmpc
