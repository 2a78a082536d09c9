#pragma once
// Client → robot commands as complete framed packets (§1-§3, §7 of docs/protocol.md),
// and the velocity quantisation of §3/§9: VEL carries whole mm/s, RVEL whole deg/s.
#include "core/model/types.hpp"
#include "core/problem/input_bounds.hpp"
#include "core/robot/packet.hpp"

namespace wmr::pioneer {

// A bare command: FA FB 03 ID CHK CHK.
Bytes bareCommand(Command c);
// A command with one integer argument; throws EncodeError when |value| > 32767.
Bytes intCommand(Command c, int value);

// §2 connection sequence.
Bytes sync0();
Bytes sync1();
Bytes sync2();
Bytes openCommand();                  // OPEN with int 1, as ARIA sends it
Bytes closeCommand();                 // CLOSE with int 1, as ARIA sends it
Bytes enableCommand(bool on);         // ENABLE 1 / ENABLE 0
Bytes configRequest();                // CONFIG 1
Bytes pulseCommand();                 // keep-alive
Bytes setOdometryCommand();           // SETO, no argument: odometry to 0, 0, 0

// §3 motion.
Bytes velCommand(int mmPerSecond);
Bytes rotVelCommand(int degPerSecond);
Bytes setVelMaxCommand(int mmPerSecond);        // SETV, magnitude
Bytes setRotVelMaxCommand(int degPerSecond);    // SETRV, magnitude
Bytes setAccelCommand(int mmPerSecond2);        // SETA: > 0 accel, < 0 decel
Bytes setRotAccelCommand(int degPerSecond2);    // SETRA: > 0 accel, < 0 decel
Bytes eStopCommand();

// The integers a VEL/RVEL pair carries.
struct VelocityCommand {
  int mmPerSecond = 0;
  int degPerSecond = 0;
  bool operator==(const VelocityCommand&) const = default;
  bool isZero() const { return mmPerSecond == 0 && degPerSecond == 0; }
  Control toControl() const;  // back to (m/s, rad/s)
};

// Rounds (never truncates, §9) to whole mm/s and deg/s. Non-finite input becomes 0;
// values are limited to what an int argument carries.
VelocityCommand quantizeVelocity(double v, double omega);

// As quantizeVelocity, but the result, read back in SI units, lies inside `bounds` (21):
// a rounded value that would leave the box is replaced by the nearest whole unit inside.
VelocityCommand quantizeWithin(const Control& u, const InputBounds& bounds);

}  // namespace wmr::pioneer
