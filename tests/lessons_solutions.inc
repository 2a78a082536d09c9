// The shipped checks' solutions, "lesson-id/step-id": {pass, fail}, each a change to the
// step's own settings; the figures are the runs' (sweep with the same settings, riccati).
// Included by tests/test_lessons_shipped.cpp.
// A start 1 m further back parks exactly too; an unchanged start is no change.
{"robot-and-error/your-start", {{{study::param("start_x"), -1.0}}, {}}},
// The baseline at forward-90: 38.1 mm at N = 30, 9.5 mm at N = 120, 7.6 mm at N = 150.
{"why-terminal-ingredients/long", {{{study::param("N"), 150}}, {}}},
// forward-90's equality design: every solve fails up to N = 16, parks from N = 17; N = 30
// parks too and so is not the smallest.
{"terminal-equality/find-n", {{{study::param("N"), 17}}, {}}},
// (17b) for q33 = 0.2, r22 = 0.8 holds for beta in [0.25, 1].
{"terminal-region/beta", {{{study::param("beta"), 0.5}}, {{study::param("beta"), 2.0}}}},
// parallel-0, region: 3.9 mm at q22 = 5; 128 mm at q33 = 1.
{"removing-the-stall/weights", {{{study::param("q22"), 5.0}}, {{study::param("q33"), 1.0}}}},
// 3.7 mm with (17a) and (17b) holding; q22 = 5 alone leaves (17a) without an admissible alpha.
{"removing-the-stall/guarantee",
 {{{study::param("q22"), 5.0}, {study::param("r11"), 0.03}, {study::param("alpha"), 10.0}}, {{study::param("q22"), 5.0}}}},
// beta = 7.9 is inside [0.0100, 7.9900]; r22 = 0.1 restores (17b) by changing R.
{"tracking/restore", {{{study::param("beta"), 7.9}}, {{study::param("r22"), 0.1}}}},
// With the delay: 0.9 mm at 0.3 m/s^2, 353 mm at the step's 0.1 m/s^2.
{"real-robot/find-accel", {{{study::param("accel"), 0.3}}, {}}},
// dt = 0.15 s: N = 60 parks (4e-6 mm); N = 30 (T = 4.5 s) fails every solve.
{"real-time/faster", {{{study::param("dt"), 0.15}, {study::param("N"), 60}}, {{study::param("dt"), 0.15}}}},
